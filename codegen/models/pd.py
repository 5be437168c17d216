"""The paper's PD force loop (the benchmark of Section 4.1), in sampled form.

    e = F_d - F,  x_sp = clip(k_p e + k_d D, x_sp_max),  D = e s / (tau_d s + 1)

D by backward Euler: D = (tau_d D_prev + e - e_prev) / (tau_d + T); tau_d = 0 is
the plain backward difference.  On the first step e_prev = e, so a nonzero start
does not kick the spool.
"""
from __future__ import annotations

import casadi as ca

from . import actuator
from ..block import WORD
from .law import ForceLaw


def step(kp, kd, tau_d, T, x_sp_max, F_d, F, started, e_prev, D_prev) -> dict:
    """x_sp and the law's signals e, de (= D, also the next D state)."""
    e = F_d - F
    e_last = ca.if_else(started > 0.5, e_prev, e)
    de = (tau_d * D_prev + e - e_last) / (tau_d + T)
    x_sp = actuator.clip(kp * e + kd * de, x_sp_max)
    return {"x_sp": x_sp, "e": e, "de": de}


# --- the law as a value: its declarations for a block (codegen/models/law.py) -------

OUTPUTS = (
    ("x_sp", "m", "spool position command"),
    ("i_sv", "A", "servo-valve current command, x_sp / K_sv"),
    ("e", "N", "force error F_d - F"),
    ("de", "N/s", "its filtered rate D"),
    ("z1", "N", "force tracking error F - F_df"),
    ("F_df", "N", "the force command it tracks: F_d itself (no command filter)"),
)


def declare(b, cfg, F_d, F, v_rel, F_m=None) -> dict:
    """The PD force loop: its gains (in [mainloop], with the main loop they serve),
    filter and states.  v_rel is not read."""
    s, units = cfg[LAW.section], cfg.units[LAW.section]
    kp = b.param("kp", s["kp"], units["kp"], "PD proportional gain")
    kd = b.param("kd", s["kd"], units["kd"], "PD derivative gain")
    tau_d = b.param("tau_d", s["tau_d"], units["tau_d"], "PD derivative filter time constant")
    p = b.params_from(cfg["actuator"], cfg.units["actuator"], ("x_sp_max", "K_sv"), cfg.docs["actuator"])
    T = b.param("T", cfg["sample"]["T"], "s", "sample period")
    started = b.state("started", 0.0, "-", "0 before the first step, 1 after", ctype=WORD)
    e_prev = b.state("e_prev", 0.0, "N", "force error of the previous step")
    D_prev = b.state("D", 0.0, "N/s", "filtered force-error rate")
    sig = step(kp, kd, tau_d, T, p["x_sp_max"], F_d, F, started, e_prev, D_prev)
    b.next("started", 1.0)
    b.next("e_prev", sig["e"])
    b.next("D", sig["de"])
    return sig | {"i_sv": actuator.valve_current(sig["x_sp"], p["K_sv"]), "z1": F - F_d, "F_df": F_d}


LAW = ForceLaw(name="pd", title="PD", section="mainloop", declare=declare, outputs=OUTPUTS,
               non_negative=("kp", "kd", "tau_d"))
