"""The blocks the toolkit generates, assembled from the paper's equations.

- a force loop alone: the spec's force law (models/: ARC, MARC, PD, ...) fed F_d;
- a full system: LQ or LQG main loop (Section 3.1) + the spec's force law, one block;
- the rig: quarter car (Eq. 1-3) + actuator (Eq. 4) + valve lag, friction, a true
  bulk modulus, a disturbance and the spool limit; simulation only.

Which systems exist, and what each one's inputs are, is codegen.spec's data; what
a law declares is the law's own (ForceLaw.declare, models/law.py).  This module
declares the rest of each block (inputs, limits, main loop, outputs, guards, rules)
and calls the maths of codegen/models for everything it computes.
"""
from __future__ import annotations

import dataclasses

import casadi as ca

from . import spec
from .block import WORD, Block, Builder
from .config import Config
from .discretise import rk4
from .models import actuator, main_loop
from .models import rig as rig_model
from .models.arc import DOCS
from .models.law import ForceLaw, flag as _flag
from .spec import SystemSpec


def add_param_rules(b: Builder, law: ForceLaw) -> None:
    """Ranges checked at run time by NAME_check_params (a bad value set from the
    application must not become a saturated spool command): those of every force
    loop, then the law's own."""
    b.require("T", ">", 0.0, "sample period T > 0")
    b.require("x_sp_max", ">", 0.0, "spool limit x_sp_max > 0")
    b.require("K_sv", "!=", 0.0, "valve gain K_sv != 0 (i_sv = x_sp / K_sv)")
    for lhs, rel, rhs, doc in law.runtime_rules:
        b.require(lhs, rel, rhs, doc)


def add_limits(b: Builder, cfg: Config, names) -> dict[str, ca.SX]:
    """Plausibility limits of measurements (config [limits]) as parameters."""
    return b.params_from(cfg["limits"], cfg.units["limits"], names,
                         {n: "largest plausible |measurement|; beyond it, a fault" for n in names})


def _declare_inputs(b: Builder, system: SystemSpec) -> dict[str, ca.SX]:
    return {m.name: b.input(m.name, m.unit, m.doc) for m in system.inputs}


def _limit_names(cfg: Config, system: SystemSpec) -> tuple[str, ...]:
    """The [limits] keys guarding the system's inputs, in the order of [limits]."""
    used = {m.limit for m in system.inputs}
    return tuple(k for k in cfg["limits"] if k in used)


def _finish(b: Builder, system: SystemSpec, lim: dict[str, ca.SX]) -> Block:
    """Guards on every input, the spool centred on a fault, the parameter rules."""
    for m in system.inputs:
        b.guard(m.name, lim[m.limit])
    b.on_fault("x_sp", 0.0)
    b.on_fault("i_sv", 0.0)
    add_param_rules(b, system.law)
    for n in lim:
        b.require(n, ">", 0.0, f"limit {n} > 0")
    return dataclasses.replace(b.build(), spec=system)


def _law_outputs(b: Builder, system: SystemSpec, sig: dict[str, ca.SX]) -> None:
    for name, unit, doc, *ctype in system.law.outputs:
        b.output(name, sig[name], unit, doc, *ctype)


def _law_signals(b: Builder, cfg: Config, system: SystemSpec, F_d, u: dict[str, ca.SX]) -> dict:
    """The law declared on the system's measurements (SystemSpec.force_inputs): with
    two sensors it acts on the fluid force and its identifier's e_1 on the load cell
    (Eq. 19-23 as printed); with one, everything on the load cell."""
    force, cell = system.force_inputs
    return system.law.declare(b, cfg, F_d, u[force], u["v_rel"], None if cell is None else u[cell])


def force_loop_block(cfg: Config, system: SystemSpec) -> Block:
    """A force loop alone (a spec without main loop): its law fed the command F_d."""
    if system.full:
        raise ValueError(f"{system.name}: has a main loop; full_system_block declares it")
    law = system.law
    b = Builder(system.name, f"{law.title} force-loop controller (Chantranuwathana & Peng 2004)"
                + (", two force sensors (fluid force for the law, load cell for e_1)"
                   if system.two_sensors else ""))
    u = _declare_inputs(b, system)
    lim = add_limits(b, cfg, _limit_names(cfg, system))
    _law_outputs(b, system, _law_signals(b, cfg, system, u["F_d"], u))
    return _finish(b, system, lim)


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


def features_missing(features: dict, cfg: Config) -> str | None:
    """What cfg's rig needs that a rig built with `features` lacks (None: it fits):
    a study's cases run on the one rig its base configuration builds."""
    need = rig_features(cfg)
    if need["second_order"] and not features["second_order"]:
        return "rig.valve_wn: > 0, but the study's rig was built without the second-order valve (its [rig] valve_wn = 0)"
    if need["coulomb"] and not features["coulomb"]:
        return "rig.F_c: > 0, but the study's rig was built without Coulomb friction (its [rig] F_c = 0)"
    if need["delay_slots"] > features["delay_slots"]:
        return (f"rig.delay: needs {need['delay_slots']} sample(s) of command buffer, the study's rig has "
                f"{features['delay_slots']} (set its [rig] delay to the largest delay)")
    return None


def plant_block(cfg: Config, features: dict | None = None) -> Block:
    """The rig (models/rig.py), for simulation only: integrated by RK4 with sub-steps,
    inputs held.  features: what it is built with (rig_features of another configuration,
    e.g. a study's base: its cases set the values at run time); default cfg's own."""
    b = Builder("plant", "quarter-car rig with electro-hydraulic actuator (simulation only)")
    rig = cfg["rig"]
    feat = features or rig_features(cfg)
    p = b.params_from(cfg["suspension"], cfg.units["suspension"], cfg["suspension"].keys(),
                      cfg.docs["suspension"])
    p |= b.params_from(rig, cfg.units["actuator"], RIG_ACTUATOR, cfg.docs["actuator"])
    p |= b.params_from(cfg["actuator"], cfg.units["actuator"], ("x_sp_max",), cfg.docs["actuator"])
    p["beta"] = b.param("beta", rig["beta"], "Pa", "true bulk modulus of the rig")
    p["k_f"] = b.param("k_f", rig["k_f"], "N/(m/s)", "friction, F_m = F_a + k_f v_rel")
    p["valve_lag"] = b.param("valve_lag", _flag(rig["valve_lag"]), "-", "1: spool lags by tau", ctype=WORD)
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


# --- the full systems (main loop + force loop) ----------------------------------

def full_system_block(cfg: Config, system: SystemSpec, lq_design: dict | None = None,
                      observer: dict | None = None) -> Block:
    """Measurements -> LQ or LQG main loop -> F_d = -K X (or -K X_hat) -> force loop -> spool.

    The gains are runtime parameters (scalars K1..K4; for LQG the sampled observer
    Phi, Gam_F, L_d of codegen.mainloop.kalman).  lq_design / observer: lq.design(cfg)
    and kalman.design(cfg) when the caller has them (build_model designs once per
    configuration); computed here from the configuration otherwise.
    """
    from .mainloop import kalman, lq   # numpy/scipy design; only the numbers enter the block
    if not system.full:
        raise ValueError(f"{system.name}: has no main loop; force_loop_block declares it")
    label = system.law.title.upper() + ("_PF" if system.two_sensors else "")
    b = Builder(system.name, f"{system.main.upper()} main loop + {label} force loop "
                             "(Chantranuwathana & Peng 2004, Section 3.1 and 4.2)")
    u = _declare_inputs(b, system)
    lim = add_limits(b, cfg, _limit_names(cfg, system))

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

    _law_outputs(b, system, _law_signals(b, cfg, system, F_d, u))
    b.output("F_d", F_d, "N", "desired force of the main loop, -K X" + ("_hat" if system.observer else ""))
    if system.observer:
        for i, m in enumerate(spec.FULL_STATE):
            b.output(f"X_hat{i + 1}", X[i], m.unit, "state estimate at the start of the step")
    return _finish(b, system, lim)


def controller_block(cfg: Config, system: SystemSpec | str, designs=None) -> Block:
    """The block of one system (a spec, or the name of one of spec.SYSTEMS); designs:
    mainloop.designs.Designs of this configuration (computed here when a full system
    needs them and none is given)."""
    system = spec.get(system) if isinstance(system, str) else system
    if not system.full:
        return force_loop_block(cfg, system)
    return full_system_block(cfg, system, designs and designs.lq, designs and designs.observer)
