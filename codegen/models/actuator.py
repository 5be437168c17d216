"""Electro-hydraulic actuator, Eq. (4), and the rig's behaviour beyond it.

Eq. (4): F_a' = beta [k1 (x_w' - x_c') - k2 F_a + k3 x_sp sqrt(P_s - sgn(x_sp) F_a / A_p)]
with k1 = k_as A_p^2 / V, k2 = k_p / (2 V), k3 = A_p K_xd / (sqrt(2) V).
"""
from __future__ import annotations

import casadi as ca


def coefficients(p):
    """(k1, k2, k3) of Eq. (4) from the physical parameters."""
    k1 = p["k_as"] * p["A_p"] ** 2 / p["V"]
    k2 = p["k_p"] / (2 * p["V"])
    k3 = p["A_p"] * p["K_xd"] / (ca.sqrt(2.0) * p["V"])
    return k1, k2, k3


def orifice_drop(p, F_a, x_sp):
    """P_s - sgn(x_sp) F_a / A_p: the pressure drop across the metering orifice."""
    return p["P_s"] - ca.sign(x_sp) * F_a / p["A_p"]


def force_rate(p, beta, v_rel, F_a, x_sp):
    """F_a' of Eq. (4).  The square root is guarded: when the drop is <= 0 no flow
    passes (the real valve cannot push against more than the supply pressure), so
    the plant never produces NaN."""
    k1, k2, k3 = coefficients(p)
    flow = k3 * x_sp * ca.sqrt(ca.fmax(orifice_drop(p, F_a, x_sp), 0.0))
    return beta * (k1 * v_rel - k2 * F_a + flow)


def spool_rate(p, x_sp, x_sp_cmd):
    """First-order servo valve (Table I's tau): x_sp' = (x_sp_cmd - x_sp) / tau."""
    return (x_sp_cmd - x_sp) / p["tau"]


def clip(x, limit):
    """Saturate x to [-limit, limit]."""
    return ca.fmin(ca.fmax(x, -limit), limit)


def valve_current(x_sp, K_sv):
    """The servo-valve current that commands spool position x_sp: i_sv = x_sp / K_sv."""
    return x_sp / K_sv
