"""The paper's PD force loop (the benchmark of Section 4.1), in sampled form.

    e = F_d - F,  x_sp = clip(k_p e + k_d D, x_sp_max),  D = e s / (tau_d s + 1)

D by backward Euler: D = (tau_d D_prev + e - e_prev) / (tau_d + T); tau_d = 0 is
the plain backward difference.  On the first step e_prev = e, so a nonzero start
does not kick the spool.
"""
from __future__ import annotations

import casadi as ca

from . import actuator


def step(kp, kd, tau_d, T, x_sp_max, F_d, F, started, e_prev, D_prev) -> dict:
    """x_sp and the law's signals e, de (= D, also the next D state)."""
    e = F_d - F
    e_last = ca.if_else(started > 0.5, e_prev, e)
    de = (tau_d * D_prev + e - e_last) / (tau_d + T)
    x_sp = actuator.clip(kp * e + kd * de, x_sp_max)
    return {"x_sp": x_sp, "e": e, "de": de}
