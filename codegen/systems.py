"""The blocks the toolkit generates, assembled from the paper's equations.

- force-loop controllers: ARC (Eq. 7-9) and MARC (ARC law + identifier, Eq. 11-23),
  each with the command filter of Eq. (18);
- the PD force loop (the paper's benchmark) and the full systems: LQ or LQG main
  loop (Section 3.1) + ARC, MARC or PD force loop, one block each;
- the rig: quarter car (Eq. 1-3) + actuator (Eq. 4) + valve lag, friction, a true
  bulk modulus, a disturbance and the spool limit; simulation only.

Which systems exist, and what each one's inputs are, is codegen.spec's data; this
module only declares each block's parameters, states, inputs, outputs, guards and
rules, and calls the maths of codegen/models for everything it computes.
"""
from __future__ import annotations

import dataclasses

import casadi as ca

from . import spec
from .block import Block, Builder
from .config import Config
from .discretise import rk4
from .models import actuator, arc, command_filter, main_loop, marc, pd, projection
from .models import rig as rig_model
from .spec import SystemSpec

LAWS = spec.ADAPTIVE_LAWS      # the force laws with the ARC control law
ACTUATOR_NOMINAL = ("A_p", "V", "beta", "k_as", "k_p", "K_xd", "P_s", "K_sv", "x_sp_max", "dp_min")
LAW_COMMON = ("c1", "eps11", "eps12", "d_M", "theta_1m", "theta_1M", "a_f", "gamma_1", "pi_delta",
              "kappa")
MARC_ONLY = ("gamma_2", "p_1", "p_2", "m_1", "k_f_m", "k_f_M")

DOCS = {
    "beta": "nominal bulk modulus beta_nom; theta_1 = beta_true / beta_nom",
    "T": "sample period",
    "adapt": "1: adaptation on, 0: estimates frozen",
    "Pi_1": "bound |theta_1 - pi(theta_hat)| < Pi_1 used by u_1s",
}


def _docs(cfg: Config, section: str) -> dict[str, str]:
    """The descriptions of defaults.toml, with the C-side wording of DOCS where it differs."""
    return {**cfg.docs[section], **DOCS}


def _flag(value) -> float:
    return 1.0 if value else 0.0


def pi_1(law_section) -> float:
    """Pi_1 of a law's configuration section: 0 means the whole range theta_1M - theta_1m."""
    s = law_section
    return s["Pi_1"] if s["Pi_1"] > 0 else s["theta_1M"] - s["theta_1m"]


def add_force_loop(b: Builder, cfg: Config, law: str, F_d, F, v_rel, F_m=None) -> dict[str, ca.SX]:
    """Add an ARC or MARC force loop to a builder; returns its signals by name.

    F is the force the law acts on.  With one sensor it is the load cell's F_m =
    F_a + k_f v_rel (F_m=None).  With two (MARC only), F is the fluid force (e.g.
    A_p times the chamber pressure difference) and F_m the load cell, which only the
    identifier's e_1 reads: then Eq. (19) and (21) hold as printed, with regressor
    v_rel; with one sensor the friction regressor is zeta (models/marc.py).
    """
    if law not in LAWS:
        raise ValueError(f"unknown force law {law!r} (known: {', '.join(LAWS)})")
    s = cfg[law]
    p = b.params_from(cfg["actuator"], cfg.units["actuator"], ACTUATOR_NOMINAL, _docs(cfg, "actuator"))
    p |= b.params_from(s, cfg.units[law], LAW_COMMON, _docs(cfg, law))
    p["T"] = b.param("T", cfg["sample"]["T"], "s", DOCS["T"])
    p["adapt"] = b.param("adapt", _flag(s["adapt"]), "-", DOCS["adapt"])
    p["Pi_1"] = b.param("Pi_1", pi_1(s), "1", DOCS["Pi_1"])
    if law == "marc":
        p |= b.params_from(s, cfg.units[law], MARC_ONLY, _docs(cfg, law))
    theta_hat0 = b.param("theta_hat0", s["theta_hat0"], "1", "theta_hat(t0)")

    # started = 0 until the first step: the command filter then starts at F_d(t0)
    # (no start-up transient) and Omega_0(t0) = -z1(t0) as Eq. (13) asks.
    started = b.state("started", 0.0, "-", "0 before the first step, 1 after")
    xf = b.state("x_f", 0.0, "N", "command filter state, Eq. (18)")
    theta_hat = b.state("theta_hat", theta_hat0, "1", "estimate of theta_1 = beta / beta_nom")
    xf_now = command_filter.started_state(started, xf, F_d)
    F_df, dF_df = command_filter.outputs(p["a_f"], p["T"], xf_now, F_d)

    theta_pi = projection.pi_smooth(theta_hat, p["theta_1m"], p["theta_1M"], p["pi_delta"])
    c = arc.control(p, theta_pi, F_df, dF_df, F, v_rel)
    x_sp, u_applied = arc.spool(p, c["u"], F)

    b.next("started", 1.0)
    b.next("x_f", command_filter.zoh_step(p["a_f"], p["T"], xf_now, F_d))
    sig = {"x_sp": x_sp, "u": c["u"], "u_applied": u_applied, "u1a": c["u1a"], "u1s": c["u1s"],
           "F_df": F_df, "dF_df": dF_df, "z1": c["z1"], "theta_hat": theta_hat, "theta_hat_pi": theta_pi}

    if law == "arc":
        b.next("theta_hat", arc.update(p, theta_hat, c["z1"], c["phi1"], p["adapt"]))
    else:
        sig |= _add_identifier(b, cfg, p, c, s, started, theta_hat, theta_pi, dF_df, x_sp, F, v_rel, F_m)
    sig["i_sv"] = actuator.valve_current(x_sp, p["K_sv"])
    return sig


def _add_identifier(b: Builder, cfg: Config, p, c, s, started, theta_hat, theta_pi, dF_df, x_sp,
                    F, v_rel, F_m) -> dict[str, ca.SX]:
    """The MARC identifier's parameters and states; its maths is marc.identify
    (Eq. 11-23 with docs/identifier.md's changes)."""
    units = cfg.units["marc"]
    P1_0 = b.param("P1_0", s["P1_0"], units["P1_0"], "P_1(t0)")
    P2_0 = b.param("P2_0", s["P2_0"], units["P2_0"], "P_2(t0)")
    k_f_hat0 = b.param("k_f_hat0", s["k_f_hat0"], "N/(m/s)", "k_f_hat(t0)")
    p["tau"] = b.param("tau", cfg["actuator"]["tau"], "s", "valve time constant the identifier assumes")
    st = {"theta_hat": theta_hat,
          "P1": b.state("P1", P1_0, units["P1_0"], "covariance of theta_hat, Eq. (22)"),
          "Omega": b.state("Omega", 0.0, "N", "regressor filter, Eq. (12)"),
          "Omega_0": b.state("Omega_0", 0.0, "N", "filter of Eq. (13), open-loop input"),
          "k_f_hat": b.state("k_f_hat", k_f_hat0, "N/(m/s)", "friction estimate, Eq. (21)"),
          "P2": b.state("P2", P2_0, units["P2_0"], "covariance of k_f_hat, Eq. (23)"),
          "x_m": b.state("x_m", 0.0, "m", "spool position of the identifier's valve model")}
    if F_m is None:
        st["psi"] = b.state("psi", 0.0, "m/s", "friction regressor filter, zeta = v_rel + psi")
        st["chi"] = b.state("chi", 0.0, "m/s", "friction-through-the-orifice regressor filter")
    r = marc.identify(p, st, started, c, theta_pi, dF_df, x_sp, F, v_rel, F_m)
    for name, e in r["next"].items():
        b.next(name, e)
    return {"e1": r["e1"], "k_f_hat": st["k_f_hat"], "P1": st["P1"], "Omega": st["Omega"],
            "zeta": r["zeta"], "fault_id": r["fault_id"]}


FORCE_LOOP_OUTPUTS = (
    ("x_sp", "m", "spool position command"),
    ("i_sv", "A", "servo-valve current command, x_sp / K_sv"),
    ("u", "N^0.5", "virtual control u = u_1a + u_1s, Eq. (7)-(8)"),
    ("F_df", "N", "filtered force command, Eq. (18)"),
    ("dF_df", "N/s", "its rate: mean slope over the coming sample, -> a_f (F_d - x) as T -> 0"),
    ("z1", "N", "force tracking error F - F_df"),
    ("theta_hat", "1", "estimate of theta_1 (state at the start of the step)"),
    ("theta_hat_pi", "1", "pi(theta_hat), used by the control law"),
)
MARC_OUTPUTS = (
    ("e1", "N", "prediction error, Eq. (19)"),
    ("k_f_hat", "N/(m/s)", "friction estimate"),
    ("P1", "1/(N^2 s)", "covariance of theta_hat"),
    ("zeta", "m/s", "friction regressor of Eq. (21): zeta + chi with one sensor, v_rel with two"),
    ("fault_id", "-", "1: the identifier's next state was not finite; its state held"),
)


def add_param_rules(b: Builder, law_rules: bool) -> None:
    """Ranges checked at run time by NAME_check_params (a bad value set from the
    application must not become a saturated spool command); law_rules: those of the
    ARC law's projection too."""
    b.require("T", ">", 0.0, "sample period T > 0")
    b.require("x_sp_max", ">", 0.0, "spool limit x_sp_max > 0")
    b.require("K_sv", "!=", 0.0, "valve gain K_sv != 0 (i_sv = x_sp / K_sv)")
    if law_rules:
        b.require("theta_1m", "<", "theta_1M", "bound order theta_1m < theta_1M")
        b.require("pi_delta", ">", 0.0, "projection width pi_delta > 0")


def add_limits(b: Builder, cfg: Config, names) -> dict[str, ca.SX]:
    """Plausibility limits of measurements (config [limits]) as parameters."""
    return b.params_from(cfg["limits"], cfg.units["limits"], names,
                         {n: "largest plausible |measurement|; beyond it, a fault" for n in names})


def _declare_inputs(b: Builder, system: SystemSpec) -> dict[str, ca.SX]:
    return {m.name: b.input(m.name, m.unit, m.doc) for m in system.inputs}


def _guard_inputs(b: Builder, system: SystemSpec, lim: dict[str, ca.SX]) -> None:
    for m in system.inputs:
        b.guard(m.name, lim[m.limit])


def _built(b: Builder, system: SystemSpec) -> Block:
    return dataclasses.replace(b.build(), spec=system)


def force_loop_block(cfg: Config, law: str | SystemSpec, two_sensors: bool = False) -> Block:
    """ARC or MARC force loop (a spec of SYSTEMS, or its law and sensors).  Two
    sensors (MARC): the law acts on the fluid force F (A_p times the chamber pressure
    difference) and the identifier's e_1 on the load cell's F_m, the arrangement in
    which Eq. (19)-(23) hold as printed."""
    system = law if isinstance(law, SystemSpec) else next(
        (s for s in spec.FORCE_LOOPS if s.law == law and s.two_sensors == two_sensors), None)
    if system is None or system.full:
        raise ValueError(f"no force loop {law!r} with {2 if two_sensors else 1} sensor(s) "
                         f"(known: {', '.join(s.name for s in spec.FORCE_LOOPS)})")
    law, two = system.law, system.two_sensors
    b = Builder(system.name, f"{law.upper()} force-loop controller (Chantranuwathana & Peng 2004)"
                + (", two force sensors (fluid force for the law, load cell for e_1)" if two else ""))
    u = _declare_inputs(b, system)
    lim = add_limits(b, cfg, ("F_max", "v_max"))
    sig = add_force_loop(b, cfg, law, u["F_d"], u["F"], u["v_rel"], F_m=u["F_m"] if two else None)
    for out, unit, doc in FORCE_LOOP_OUTPUTS + (MARC_OUTPUTS if system.identifier else ()):
        b.output(out, sig[out], unit, doc)
    _guard_inputs(b, system, lim)
    b.on_fault("x_sp", 0.0)
    b.on_fault("i_sv", 0.0)
    add_param_rules(b, True)
    for n in ("F_max", "v_max"):
        b.require(n, ">", 0.0, f"limit {n} > 0")
    return _built(b, system)


PLANT_STATE = (
    ("tyre", "m", "x_r - x_w, tyre deflection"),
    ("v_w", "m/s", "x_w', wheel velocity"),
    ("stroke", "m", "x_w - x_c, suspension stroke"),
    ("v_c", "m/s", "x_c', body velocity"),
    ("F_a", "N", "actuator (fluid) force"),
    ("x_sp", "m", "spool position"),
)
# The rig's own actuator values: [rig] (each the [actuator] one unless set), under the
# names and descriptions the controllers' nominal ones have.
RIG_ACTUATOR = ("A_p", "V", "k_as", "k_p", "K_xd", "P_s", "tau")


def rig_features(cfg: Config) -> dict:
    """What the generated rig contains beyond Eq. (1)-(4) and the first-order valve: the
    second-order valve (an extra state), the Coulomb friction, the delay buffer (its
    length).  Compiled in when the configuration turns them on; their values are
    runtime parameters then (0 turns each off again, bit for bit)."""
    from .config import delay_slots
    r = cfg["rig"]
    return {"second_order": r["valve_wn"] > 0, "coulomb": r["F_c"] > 0,
            "delay_slots": delay_slots(cfg.values)}


def plant_block(cfg: Config) -> Block:
    """The rig (models/rig.py), for simulation only: integrated by RK4 with sub-steps, inputs held."""
    b = Builder("plant", "quarter-car rig with electro-hydraulic actuator (simulation only)")
    rig = cfg["rig"]
    feat = rig_features(cfg)
    p = b.params_from(cfg["suspension"], cfg.units["suspension"], cfg["suspension"].keys(),
                      cfg.docs["suspension"])
    p |= b.params_from(rig, cfg.units["actuator"], RIG_ACTUATOR, cfg.docs["actuator"])
    p |= b.params_from(cfg["actuator"], cfg.units["actuator"], ("x_sp_max",), cfg.docs["actuator"])
    p["beta"] = b.param("beta", rig["beta"], "Pa", "true bulk modulus of the rig")
    p["k_f"] = b.param("k_f", rig["k_f"], "N/(m/s)", "friction, F_m = F_a + k_f v_rel")
    p["valve_lag"] = b.param("valve_lag", _flag(rig["valve_lag"]), "-", "1: spool lags by tau")
    if feat["second_order"]:
        p["valve_wn"] = b.param("valve_wn", rig["valve_wn"], "Hz", "second-order valve natural frequency; 0: first order")
        p["valve_zeta"] = b.param("valve_zeta", rig["valve_zeta"], "1", "second-order valve damping ratio")
    if feat["coulomb"]:
        p["F_c"] = b.param("F_c", rig["F_c"], "N", "Coulomb friction, F_c tanh(v_rel / F_c_width) in F_m")
        p["F_c_width"] = b.param("F_c_width", rig["F_c_width"], "m/s", "width of the Coulomb friction's smoothed sign")
    M = feat["delay_slots"]
    if M:
        p["delay"] = b.param("delay", rig["delay"], "s",
                             f"transport delay of the spool command (whole RK4 steps, at most {M} samples)")
    T = b.param("T", cfg["sample"]["T"], "s", DOCS["T"])
    state = PLANT_STATE + ((("v_sp", "m/s", "spool velocity (second-order valve)"),)
                           if feat["second_order"] else ())
    state += tuple((f"cmd{i}", "m", f"spool command {i} sample(s) ago (transport delay)")
                   for i in range(1, M + 1))
    X = [b.state(n, 0.0, u, d) for n, u, d in state]
    x_sp_cmd = b.input("x_sp_cmd", "m", "spool command")
    xr_dot = b.input("xr_dot", "m/s", "road velocity x_r'")
    d = b.input("d", "N/s", "additive disturbance on F_a'")

    cmd = actuator.clip(x_sp_cmd, p["x_sp_max"])
    b.require("T", ">", 0.0, "sample period T > 0")
    n_phys = len(state) - M        # the buffer is not integrated: it shifts by one sample
    S = rig["substeps"]
    if M:
        cmds = rig_model.delayed_commands(p["delay"], T / S, S, cmd, X[n_phys:])
        rhs = [lambda x, c=c: rig_model.state_derivative(p, x, c, xr_dot, d, feat) for c in cmds]
    else:
        rhs = lambda x: rig_model.state_derivative(p, x, cmd, xr_dot, d, feat)   # noqa: E731
    x_next = rk4(rhs, X[:n_phys], T, S)
    x_next += [cmd] + X[n_phys:-1] if M else []
    for (n, _, _), e in zip(state, x_next):
        b.next(n, e)

    y = rig_model.measured(p, X, xr_dot, feat)
    for name, e, unit, doc in (
            ("F_m", y["F_m"], "N", "force between the masses, what the load cell reads"),
            ("v_rel", y["v_rel"], "m/s", "x_w' - x_c'"),
            ("stroke", X[2], "m", "x_w - x_c"),
            ("acc_w", y["acc_w"], "m/s^2", "x_w''"),
            ("acc_c", y["acc_c"], "m/s^2", "x_c''"),
            ("tyre", X[0], "m", "x_r - x_w"),
            ("F_a", X[4], "N", "fluid force"),
            ("v_w", X[1], "m/s", "x_w', wheel velocity (full state for the LQ main loop)"),
            ("v_c", X[3], "m/s", "x_c', body velocity (full state for the LQ main loop)")):
        b.output(name, e, unit, doc)
    return b.build()


# --- PD force loop and the full systems (main loop + force loop) -------------------

def add_pd_force_loop(b: Builder, cfg: Config, F_d, F) -> dict[str, ca.SX]:
    """The paper's PD benchmark (models/pd.py): its gains, filter and states.

    (Same law and parameter names as experiments/pd_force.py, so a searched
    (kp, kd, tau_d) applies to lq_pd / lqg_pd as it is.)
    """
    s, units = cfg["mainloop"], cfg.units["mainloop"]
    kp = b.param("kp", s["kp"], units["kp"], "PD proportional gain")
    kd = b.param("kd", s["kd"], units["kd"], "PD derivative gain")
    tau_d = b.param("tau_d", s["tau_d"], units["tau_d"], "PD derivative filter time constant")
    p = b.params_from(cfg["actuator"], cfg.units["actuator"], ("x_sp_max", "K_sv"), cfg.docs["actuator"])
    T = b.param("T", cfg["sample"]["T"], "s", DOCS["T"])
    started = b.state("started", 0.0, "-", "0 before the first step, 1 after")
    e_prev = b.state("e_prev", 0.0, "N", "force error of the previous step")
    D_prev = b.state("D", 0.0, "N/s", "filtered force-error rate")
    sig = pd.step(kp, kd, tau_d, T, p["x_sp_max"], F_d, F, started, e_prev, D_prev)
    b.next("started", 1.0)
    b.next("e_prev", sig["e"])
    b.next("D", sig["de"])
    return sig | {"i_sv": actuator.valve_current(sig["x_sp"], p["K_sv"])}


PD_OUTPUTS = (
    ("x_sp", "m", "spool position command"),
    ("i_sv", "A", "servo-valve current command, x_sp / K_sv"),
    ("e", "N", "force error F_d - F"),
    ("de", "N/s", "its filtered rate D"),
)


def full_system_block(cfg: Config, name: str | SystemSpec, lq_design: dict | None = None,
                      observer: dict | None = None) -> Block:
    """Measurements -> LQ or LQG main loop -> F_d = -K X (or -K X_hat) -> force loop -> spool.

    The gains are runtime parameters (scalars K1..K4; for LQG the sampled observer
    Phi, Gam_F, L_d of codegen.mainloop.kalman).  lq_design / observer: lq.design(cfg)
    and kalman.design(cfg) when the caller has them (build_model designs once per
    configuration); computed here from the configuration otherwise.
    """
    from .mainloop import kalman, lq   # numpy/scipy design; only the numbers enter the block
    system = name if isinstance(name, SystemSpec) else spec.BY_NAME.get(name)
    if system is None or not system.full:
        raise ValueError(f"unknown full system {name!r} (known: "
                         f"{', '.join(s.name for s in spec.FULL_SYSTEMS)})")
    main, law = system.main, system.law
    label = law.upper() + ("_PF" if system.two_sensors else "")
    b = Builder(system.name, f"{main.upper()} main loop + {label} force loop "
                             "(Chantranuwathana & Peng 2004, Section 3.1 and 4.2)")
    u = _declare_inputs(b, system)
    lim = add_limits(b, cfg, ("F_max", "v_max", "x_max", "a_max"))

    K_used = (lq_design or lq.design(cfg))["K"].ravel()
    K = [b.param(f"K{i + 1}", K_used[i], "N/[X]", f"main-loop gain, F_d = -K X ({cfg['mainloop']['gain']})")
         for i in range(4)]
    if not system.observer:
        X = [u[m.name] for m in spec.FULL_STATE]
    else:
        obs = (observer or kalman.design(cfg))["sampled"]
        Phi = [[b.param(f"Phi{i + 1}{j + 1}", obs.Phi[i, j], "-",
                        "sampled observer: expm((A - L C) T)") for j in range(4)] for i in range(4)]
        GF = [b.param(f"GF{i + 1}", obs.Gam_F[i, 0], "[X]/N",
                      "sampled observer: force input, ZOH of B - L D") for i in range(4)]
        Ld = [[b.param(f"Ld{i + 1}{j + 1}", obs.L_d[i, j], "[X]/[Y]",
                       "sampled observer: measurement input, ZOH of L (discrete L)")
               for j in range(3)] for i in range(4)]
        X = [b.state(f"X_hat{i + 1}", 0.0, m.unit, "estimate of " + m.doc)
             for i, m in enumerate(spec.FULL_STATE)]
        Y = [u["stroke"], u["acc_w"], u["acc_c"]]       # order of suspension.OUTPUTS
        for i, e in enumerate(main_loop.observer_step(Phi, GF, Ld, X, u["F"], Y)):
            b.next(f"X_hat{i + 1}", e)
    F_d = main_loop.force_demand(K, X)

    if law == "pd":
        sig = add_pd_force_loop(b, cfg, F_d, u["F"])
        outs = PD_OUTPUTS
    elif system.two_sensors:   # the law on the fluid force, e_1 on the load cell (Eq. 19-23 as printed)
        sig = add_force_loop(b, cfg, law, F_d, u["F_p"], u["v_rel"], F_m=u["F"])
        outs = FORCE_LOOP_OUTPUTS + MARC_OUTPUTS
    else:
        sig = add_force_loop(b, cfg, law, F_d, u["F"], u["v_rel"])
        outs = FORCE_LOOP_OUTPUTS + (MARC_OUTPUTS if system.identifier else ())
    for n, unit, doc in outs:
        b.output(n, sig[n], unit, doc)
    b.output("F_d", F_d, "N", "desired force of the main loop, -K X" + ("_hat" if system.observer else ""))
    if system.observer:
        for i, m in enumerate(spec.FULL_STATE):
            b.output(f"X_hat{i + 1}", X[i], m.unit, "state estimate at the start of the step")
    _guard_inputs(b, system, lim)
    b.on_fault("x_sp", 0.0)
    b.on_fault("i_sv", 0.0)
    add_param_rules(b, law in LAWS)
    for n in ("F_max", "v_max", "x_max", "a_max"):
        b.require(n, ">", 0.0, f"limit {n} > 0")
    return _built(b, system)


def controller_block(cfg: Config, system: SystemSpec | str, designs=None) -> Block:
    """The block of one system of spec.SYSTEMS; designs: mainloop.designs.Designs of
    this configuration (computed here when a full system needs them and none is given)."""
    system = spec.get(system) if isinstance(system, str) else system
    if not system.full:
        return force_loop_block(cfg, system)
    return full_system_block(cfg, system, designs and designs.lq, designs and designs.observer)
