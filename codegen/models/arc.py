"""ARC force law, Eq. (6)-(9), with the estimated parameter normalised.

Eq. (6) with theta_1 = beta / beta_nom:  F' = theta_1 (a + b u) + d,
    a = beta_nom (k1 v_rel - k2 F),  b = beta_nom k3,
so that the regressor phi_1 = a + b u_1a is in N/s and theta_1 is near 1.
"""
from __future__ import annotations

import casadi as ca

from . import actuator


def plant_terms(p, F, v_rel):
    """(a, b) of the normalised Eq. (6)."""
    k1, k2, k3 = actuator.coefficients(p)
    return p["beta"] * (k1 * v_rel - k2 * F), p["beta"] * k3


def control(p, theta_hat_pi, F_df, dF_df, F, v_rel):
    """u = u_1a + u_1s of Eq. (8) and the pieces the identifier reuses."""
    a, b = plant_terms(p, F, v_rel)
    z1 = F - F_df
    u1a = (-a + (dF_df - p["c1"] * z1) / theta_hat_pi) / b
    phi1 = a + b * u1a                      # k1 v - k2 F + k3 u_1a, times beta_nom
    s1 = (p["Pi_1"] ** 2 * phi1 ** 2 / p["eps11"] + p["d_M"] ** 2 / p["eps12"]) / (4 * p["theta_1m"] * b)
    # Sampled-data limit (not in the paper).  With the control held over a sample the
    # error obeys z1+ = z1 - T theta_1 (c1 / theta_hat_pi + b s1) z1 + ..., unstable once
    # that gain exceeds 2; Appendix A.2's robust term alone reaches ~1e5 /s.  The true
    # theta_1 is unknown, so the cap takes its upper bound theta_1M:
    #     theta_1M (c1 / theta_hat_pi + b s1) T <= kappa.
    # When the estimate is far below the truth the c1 term alone may use the budget;
    # s1 is then 0 (never negative).
    s1_cap = p["kappa"] / (p["theta_1M"] * b * p["T"]) - p["c1"] / (theta_hat_pi * b)
    s1 = ca.fmin(s1, ca.fmax(s1_cap, 0.0))
    u1s = -z1 * s1
    return {"z1": z1, "u1a": u1a, "u1s": u1s, "u": u1a + u1s, "phi1": phi1, "s1": s1, "a": a, "b": b}


def spool(p, u, F):
    """Invert Eq. (7) for the spool position, sgn(x_sp) = sgn(u), within the stroke limit.

    The orifice drop is floored at dp_min so that the inversion stays finite when F
    approaches the stall force; u_applied is Eq. (7) evaluated at the limited spool
    position, i.e. the virtual control the plant actually receives.
    """
    drop = actuator.orifice_drop(p, F, u)
    # fabs: the same value for dp_min > 0, and it lets a C compiler drop sqrt's errno call
    x_sp = actuator.clip(u / ca.sqrt(ca.fabs(ca.fmax(drop, p["dp_min"]))), p["x_sp_max"])
    u_applied = x_sp * ca.sqrt(ca.fmax(actuator.orifice_drop(p, F, x_sp), 0.0))
    return x_sp, u_applied


def update(p, theta_hat, z1, phi1, adapt):
    """Eq. (9), theta_hat' = gamma_1 z1 phi_1, Euler over one sample and kept in
    [theta_1m, theta_1M] (the discontinuous projection of the original ARC)."""
    step = adapt * p["T"] * p["gamma_1"] * z1 * phi1
    return ca.fmin(ca.fmax(theta_hat + step, p["theta_1m"]), p["theta_1M"])
