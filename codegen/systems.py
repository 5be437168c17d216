"""The blocks the toolkit generates, assembled from the paper's equations.

- force-loop controllers: ARC (Eq. 7-9) and MARC (ARC law + identifier, Eq. 11-23),
  each with the command filter of Eq. (18);
- the PD force loop (the paper's benchmark) and the full systems: LQ or LQG main
  loop (Section 3.1) + ARC, MARC or PD force loop, one block each;
- the rig: quarter car (Eq. 1-3) + actuator (Eq. 4) + valve lag, friction, a true
  bulk modulus, a disturbance and the spool limit; simulation only.
"""
from __future__ import annotations

import casadi as ca

from .block import Block, Builder
from .config import Config
from .discretise import rk4
from .models import actuator, arc, command_filter, marc, projection, suspension

LAWS = ("arc", "marc")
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
    Pi_1 = s["Pi_1"] if s["Pi_1"] > 0 else s["theta_1M"] - s["theta_1m"]
    p["Pi_1"] = b.param("Pi_1", Pi_1, "1", DOCS["Pi_1"])
    if law == "marc":
        p |= b.params_from(s, cfg.units[law], MARC_ONLY, _docs(cfg, law))
    theta_hat0 = b.param("theta_hat0", s["theta_hat0"], "1", "theta_hat(t0)")

    # started = 0 until the first step: the command filter then starts at F_d(t0)
    # (no start-up transient) and Omega_0(t0) = -z1(t0) as Eq. (13) asks.
    started = b.state("started", 0.0, "-", "0 before the first step, 1 after")
    xf = b.state("x_f", 0.0, "N", "command filter state, Eq. (18)")
    theta_hat = b.state("theta_hat", theta_hat0, "1", "estimate of theta_1 = beta / beta_nom")
    xf_now = ca.if_else(started > 0.5, xf, F_d)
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
    sig["i_sv"] = x_sp / p["K_sv"]
    return sig


# The MARC identifier's states with their units and meaning (models/marc.py).
IDENTIFIER_STATES = ("theta_hat", "P1", "k_f_hat", "P2", "Omega", "Omega_0", "x_m")


def _add_identifier(b: Builder, cfg: Config, p, c, s, started, theta_hat, theta_pi, dF_df, x_sp,
                    F, v_rel, F_m) -> dict[str, ca.SX]:
    """The MARC identifier of models/marc.py (Eq. 11-23 with docs/identifier.md's changes)."""
    units = cfg.units["marc"]
    P1_0 = b.param("P1_0", s["P1_0"], units["P1_0"], "P_1(t0)")
    P2_0 = b.param("P2_0", s["P2_0"], units["P2_0"], "P_2(t0)")
    k_f_hat0 = b.param("k_f_hat0", s["k_f_hat0"], "N/(m/s)", "k_f_hat(t0)")
    tau = b.param("tau", cfg["actuator"]["tau"], "s", "valve time constant the identifier assumes")
    one = F_m is None
    st = {"theta_hat": theta_hat,
          "P1": b.state("P1", P1_0, units["P1_0"], "covariance of theta_hat, Eq. (22)"),
          "Omega": b.state("Omega", 0.0, "N", "regressor filter, Eq. (12)"),
          "Omega_0": b.state("Omega_0", 0.0, "N", "filter of Eq. (13), open-loop input"),
          "k_f_hat": b.state("k_f_hat", k_f_hat0, "N/(m/s)", "friction estimate, Eq. (21)"),
          "P2": b.state("P2", P2_0, units["P2_0"], "covariance of k_f_hat, Eq. (23)"),
          "x_m": b.state("x_m", 0.0, "m", "spool position of the identifier's valve model")}
    # At t0: Omega_0 = -z1 (Eq. 13), so e1 = 0 (one sensor).
    Omega_0 = ca.if_else(started > 0.5, st["Omega_0"], -c["z1"])
    Az = marc.A_z(p, theta_pi, c["b"], c["s1"])
    x_mean = marc.valve_mean(p["T"], tau, st["x_m"], x_sp)
    if one:
        psi = b.state("psi", 0.0, "m/s", "friction regressor filter, zeta = v_rel + psi")
        chi = b.state("chi", 0.0, "m/s", "friction-through-the-orifice regressor filter")
        psi_now = ca.if_else(started > 0.5, psi, -v_rel)     # zeta(t0) = 0
        F_a_hat = F - st["k_f_hat"] * v_rel                    # estimated fluid force
        w1, g = marc.flow_term(p, F_a_hat, v_rel, x_mean)
        zeta_e = v_rel + psi_now       # k_f's signature in z1 (e_1 at k_f_tilde = 0)
        zeta = zeta_e + chi            # the regressor of k_f_tilde (chi: through the orifice)
        z1_id = c["z1"]
    else:
        w1, g = marc.flow_term(p, F, v_rel, x_mean)           # F is the fluid force
        zeta = zeta_e = v_rel                                # Eq. (19), (21) as printed
        z1_id = c["z1"] + F_m - F                           # F_m - F_df
    e1 = marc.prediction_error(z1_id, st["Omega"], Omega_0, theta_hat, st["k_f_hat"], zeta_e)
    new = marc.update(p, st, e1, zeta, p["adapt"])
    new |= {"Omega": marc.filter_step(Az, p["T"], st["Omega"], w1),
            "Omega_0": marc.filter_step(Az, p["T"], Omega_0, marc.open_loop_input(dF_df, Az, c["z1"])),
            "x_m": marc.valve_step(p["T"], tau, st["x_m"], x_sp)}
    held = {n: st[n] for n in IDENTIFIER_STATES}
    if one:
        new |= {"psi": marc.friction_filter_step(Az, p["T"], psi_now, v_rel),
                "chi": marc.orifice_friction_step(Az, p["T"], chi, theta_pi, g, v_rel)}
        held |= {"psi": psi, "chi": chi}
    # A non-finite candidate (overflowing filters, a NaN covariance) is not taken:
    # the identifier's state is held and fault_id says so, as for a bad measurement.
    ok = marc.all_finite(list(new.values()) + [e1])
    for name, e in new.items():
        b.next(name, ca.if_else(ok > 0.5, e, held[name]))
    return {"e1": e1, "k_f_hat": st["k_f_hat"], "P1": st["P1"], "Omega": st["Omega"], "zeta": zeta,
            "fault_id": 1.0 - ok}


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


def add_param_rules(b: Builder, law: str) -> None:
    """Ranges checked at run time by NAME_check_params (a bad value set from the
    application must not become a saturated spool command)."""
    b.require("T", ">", 0.0, "sample period T > 0")
    b.require("x_sp_max", ">", 0.0, "spool limit x_sp_max > 0")
    b.require("K_sv", "!=", 0.0, "valve gain K_sv != 0 (i_sv = x_sp / K_sv)")
    if law in LAWS:
        b.require("theta_1m", "<", "theta_1M", "bound order theta_1m < theta_1M")
        b.require("pi_delta", ">", 0.0, "projection width pi_delta > 0")


def add_limits(b: Builder, cfg: Config, names) -> dict[str, ca.SX]:
    """Plausibility limits of measurements (config [limits]) as parameters."""
    return b.params_from(cfg["limits"], cfg.units["limits"], names,
                         {n: "largest plausible |measurement|; beyond it, a fault" for n in names})


TWO_SENSOR_SUFFIX = "_pf"    # marc_pf: the law on the pressure (fluid) force, e_1 on the load cell


def force_loop_block(cfg: Config, law: str, two_sensors: bool = False) -> Block:
    """ARC or MARC force loop.  two_sensors (MARC): the law acts on the fluid force F
    (A_p times the chamber pressure difference) and the identifier's e_1 on the load
    cell's F_m, the arrangement in which Eq. (19)-(23) hold as printed."""
    if two_sensors and law != "marc":
        raise ValueError("two force sensors only change the MARC identifier")
    name = law + (TWO_SENSOR_SUFFIX if two_sensors else "")
    b = Builder(name, f"{law.upper()} force-loop controller (Chantranuwathana & Peng 2004)"
                + (", two force sensors (fluid force for the law, load cell for e_1)" if two_sensors else ""))
    F_d = b.input("F_d", "N", "desired force from the main loop")
    if two_sensors:
        F = b.input("F", "N", "fluid force A_p (P_u - P_l) from the chamber pressures")
        F_m = b.input("F_m", "N", "load-cell force F_a + k_f v_rel (identifier only)")
    else:
        F = b.input("F", "N", "measured actuator force (load cell)")
        F_m = None
    v_rel = b.input("v_rel", "m/s", "suspension deflection rate x_w' - x_c'")
    lim = add_limits(b, cfg, ("F_max", "v_max"))
    sig = add_force_loop(b, cfg, law, F_d, F, v_rel, F_m=F_m)
    for out, unit, doc in FORCE_LOOP_OUTPUTS + (MARC_OUTPUTS if law == "marc" else ()):
        b.output(out, sig[out], unit, doc)
    for inp in b.names_of_inputs():
        b.guard(inp, lim["v_max"] if inp == "v_rel" else lim["F_max"])
    b.on_fault("x_sp", 0.0)
    b.on_fault("i_sv", 0.0)
    add_param_rules(b, law)
    for n in ("F_max", "v_max"):
        b.require(n, ">", 0.0, f"limit {n} > 0")
    return b.build()


PLANT_STATE = (
    ("tyre", "m", "x_r - x_w, tyre deflection"),
    ("v_w", "m/s", "x_w', wheel velocity"),
    ("stroke", "m", "x_w - x_c, suspension stroke"),
    ("v_c", "m/s", "x_c', body velocity"),
    ("F_a", "N", "actuator (fluid) force"),
    ("x_sp", "m", "spool position"),
)


def plant_block(cfg: Config) -> Block:
    """The rig, for simulation only: integrated by RK4 with sub-steps, inputs held."""
    b = Builder("plant", "quarter-car rig with electro-hydraulic actuator (simulation only)")
    p = b.params_from(cfg["suspension"], cfg.units["suspension"], cfg["suspension"].keys(),
                      cfg.docs["suspension"])
    p |= b.params_from(cfg["actuator"], cfg.units["actuator"],
                       ("A_p", "V", "k_as", "k_p", "K_xd", "P_s", "tau", "x_sp_max"), cfg.docs["actuator"])
    p["beta"] = b.param("beta", cfg["rig"]["beta"], "Pa", "true bulk modulus of the rig")
    p["k_f"] = b.param("k_f", cfg["rig"]["k_f"], "N/(m/s)", "friction, F_m = F_a + k_f v_rel")
    p["valve_lag"] = b.param("valve_lag", _flag(cfg["rig"]["valve_lag"]), "-", "1: spool lags by tau")
    T = b.param("T", cfg["sample"]["T"], "s", DOCS["T"])
    X = [b.state(n, 0.0, u, d) for n, u, d in PLANT_STATE]
    x_sp_cmd = b.input("x_sp_cmd", "m", "spool command")
    xr_dot = b.input("xr_dot", "m/s", "road velocity x_r'")
    d = b.input("d", "N/s", "additive disturbance on F_a'")

    cmd = actuator.clip(x_sp_cmd, p["x_sp_max"])
    lag = p["valve_lag"]

    def rhs(x):
        v_rel = x[1] - x[3]
        x_sp = lag * x[5] + (1 - lag) * cmd
        F_m = x[4] + p["k_f"] * v_rel
        dX = suspension.state_derivative(p, x[:4], F_m, xr_dot)
        return dX + [actuator.force_rate(p, p["beta"], v_rel, x[4], x_sp) + d,
                     lag * actuator.spool_rate(p, x[5], cmd)]

    b.require("T", ">", 0.0, "sample period T > 0")
    x_next = rk4(rhs, X, T, cfg["rig"]["substeps"])
    for (n, _, _), e in zip(PLANT_STATE, x_next):
        b.next(n, e)

    v_rel = X[1] - X[3]
    F_m = X[4] + p["k_f"] * v_rel
    acc_c, acc_w = suspension.accelerations(p, X[:4], F_m, xr_dot)
    for name, e, unit, doc in (
            ("F_m", F_m, "N", "force between the masses, what the load cell reads"),
            ("v_rel", v_rel, "m/s", "x_w' - x_c'"),
            ("stroke", X[2], "m", "x_w - x_c"),
            ("acc_w", acc_w, "m/s^2", "x_w''"),
            ("acc_c", acc_c, "m/s^2", "x_c''"),
            ("tyre", X[0], "m", "x_r - x_w"),
            ("F_a", X[4], "N", "fluid force"),
            ("v_w", X[1], "m/s", "x_w', wheel velocity (full state for the LQ main loop)"),
            ("v_c", X[3], "m/s", "x_c', body velocity (full state for the LQ main loop)")):
        b.output(name, e, unit, doc)
    return b.build()


# --- PD force loop and the full systems (main loop + force loop) -------------------

FORCE_LAWS = LAWS + ("pd",)
MAIN_LOOPS = ("lq", "lqg")
# marc_pf: the two-sensor MARC (law on the fluid force F_p, e_1 on the load cell F)
FULL_FORCE_LAWS = ("arc", "marc", "marc" + TWO_SENSOR_SUFFIX, "pd")
FULL_SYSTEMS = tuple(f"{m}_{f}" for m in MAIN_LOOPS for f in FULL_FORCE_LAWS)


def add_pd_force_loop(b: Builder, cfg: Config, F_d, F) -> dict[str, ca.SX]:
    """The paper's PD benchmark: x_sp = kp e + kd D, e = F_d - F, within the stroke limit.

    D is the filtered rate of e, s / (tau_d s + 1) discretised by backward Euler:
    D = (tau_d D_prev + e - e_prev) / (tau_d + T); tau_d = 0 is the plain backward
    difference.  e_prev = e on the first step, so a nonzero start does not kick the
    spool.  (Same law and parameter names as experiments/pd_force.py, so a searched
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
    e = F_d - F
    e_last = ca.if_else(started > 0.5, e_prev, e)
    de = (tau_d * D_prev + e - e_last) / (tau_d + T)
    x_sp = actuator.clip(kp * e + kd * de, p["x_sp_max"])
    b.next("started", 1.0)
    b.next("e_prev", e)
    b.next("D", de)
    return {"x_sp": x_sp, "i_sv": x_sp / p["K_sv"], "e": e, "de": de}


PD_OUTPUTS = (
    ("x_sp", "m", "spool position command"),
    ("i_sv", "A", "servo-valve current command, x_sp / K_sv"),
    ("e", "N", "force error F_d - F"),
    ("de", "N/s", "its filtered rate D"),
)

# Measurements of the rig (Section 3.1, 4.2) and the limit that guards each.
MEASUREMENTS = (
    ("stroke", "m", "suspension stroke x_w - x_c", "x_max"),
    ("acc_w", "m/s^2", "wheel acceleration x_w''", "a_max"),
    ("acc_c", "m/s^2", "body acceleration x_c''", "a_max"),
    ("F", "N", "measured actuator force (load cell)", "F_max"),
    ("v_rel", "m/s", "suspension deflection rate x_w' - x_c'", "v_max"),
)
# The fluid force, an input of the two-sensor (marc_pf) variants only.
FLUID_FORCE = (("F_p", "N", "fluid force A_p (P_u - P_l) from the chamber pressures", "F_max"),)
# The full state X of Eq. (3), an input of the LQ variants only.
FULL_STATE = (
    ("X1", "m", "X1 = x_r - x_w, tyre deflection", "x_max"),
    ("X2", "m/s", "X2 = x_w', wheel velocity", "v_max"),
    ("X3", "m", "X3 = x_w - x_c, suspension stroke", "x_max"),
    ("X4", "m/s", "X4 = x_c', body velocity", "v_max"),
)


def full_system_block(cfg: Config, name: str, lq_design: dict | None = None,
                      observer: dict | None = None) -> Block:
    """Measurements -> LQ or LQG main loop -> F_d = -K X (or -K X_hat) -> force loop -> spool.

    The gains are runtime parameters (scalars K1..K4; for LQG the sampled observer
    Phi, Gam_F, L_d of codegen.mainloop.kalman).  lq_design / observer: lq.design(cfg)
    and kalman.design(cfg) when the caller has them (build_model designs once for all
    full systems); computed here from the configuration otherwise.
    """
    from .mainloop import kalman, lq   # numpy/scipy design; only the numbers enter the block
    main, law = name.split("_", 1)
    if main not in MAIN_LOOPS or law not in FULL_FORCE_LAWS:
        raise ValueError(f"unknown full system {name!r} (known: {', '.join(FULL_SYSTEMS)})")
    b = Builder(name, f"{main.upper()} main loop + {law.upper()} force loop "
                      "(Chantranuwathana & Peng 2004, Section 3.1 and 4.2)")
    two = law.endswith(TWO_SENSOR_SUFFIX)
    inputs = MEASUREMENTS + (FULL_STATE if main == "lq" else ()) + (FLUID_FORCE if two else ())
    u = {n: b.input(n, unit, doc) for n, unit, doc, _ in inputs}
    lim = add_limits(b, cfg, ("F_max", "v_max", "x_max", "a_max"))

    K_used = (lq_design or lq.design(cfg))["K"].ravel()
    K = [b.param(f"K{i + 1}", K_used[i], "N/[X]", f"main-loop gain, F_d = -K X ({cfg['mainloop']['gain']})")
         for i in range(4)]
    if main == "lq":
        X = [u[n] for n, *_ in FULL_STATE]
    else:
        obs = (observer or kalman.design(cfg))["sampled"]
        Phi = [[b.param(f"Phi{i + 1}{j + 1}", obs.Phi[i, j], "-",
                        "sampled observer: expm((A - L C) T)") for j in range(4)] for i in range(4)]
        GF = [b.param(f"GF{i + 1}", obs.Gam_F[i, 0], "[X]/N",
                      "sampled observer: force input, ZOH of B - L D") for i in range(4)]
        Ld = [[b.param(f"Ld{i + 1}{j + 1}", obs.L_d[i, j], "[X]/[Y]",
                       "sampled observer: measurement input, ZOH of L (discrete L)")
               for j in range(3)] for i in range(4)]
        X = [b.state(f"X_hat{i + 1}", 0.0, unit, "estimate of " + doc)
             for i, (_, unit, doc, _) in enumerate(FULL_STATE)]
        Y = [u["stroke"], u["acc_w"], u["acc_c"]]       # order of suspension.OUTPUTS
        for i in range(4):
            b.next(f"X_hat{i + 1}", sum(Phi[i][j] * X[j] for j in range(4)) + GF[i] * u["F"]
                   + sum(Ld[i][j] * Y[j] for j in range(3)))
    F_d = -sum(K[i] * X[i] for i in range(4))

    if law == "pd":
        sig = add_pd_force_loop(b, cfg, F_d, u["F"])
        outs = PD_OUTPUTS
    elif two:       # the law on the fluid force, e_1 on the load cell (Eq. 19-23 as printed)
        sig = add_force_loop(b, cfg, "marc", F_d, u["F_p"], u["v_rel"], F_m=u["F"])
        outs = FORCE_LOOP_OUTPUTS + MARC_OUTPUTS
    else:
        sig = add_force_loop(b, cfg, law, F_d, u["F"], u["v_rel"])
        outs = FORCE_LOOP_OUTPUTS + (MARC_OUTPUTS if law == "marc" else ())
    for n, unit, doc in outs:
        b.output(n, sig[n], unit, doc)
    b.output("F_d", F_d, "N", "desired force of the main loop, -K X" + ("_hat" if main == "lqg" else ""))
    if main == "lqg":
        for i in range(4):
            b.output(f"X_hat{i + 1}", X[i], FULL_STATE[i][1], "state estimate at the start of the step")
    for n, _, _, limit in inputs:
        b.guard(n, lim[limit])
    b.on_fault("x_sp", 0.0)
    b.on_fault("i_sv", 0.0)
    add_param_rules(b, law)
    for n in ("F_max", "v_max", "x_max", "a_max"):
        b.require(n, ">", 0.0, f"limit {n} > 0")
    return b.build()
