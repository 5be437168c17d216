"""MARC identifier, Eq. (11)-(17), in the paper's modified form (19)-(23).

The control law is the ARC law (Section 3.2.2); only the identifier differs.

Friction (Section 4.3): the load cell reads F_m = F_a + k_f v_rel and the law acts
on that measured force, so the tracking error the filters model is z1 = F_m - F_df.
Carrying the friction through the swapping construction, its signature in e_1 is
not k_f v_rel, as Eq. (19) prints, but k_f zeta with

    zeta' = A_z zeta + v_rel'      (zeta = v_rel filtered by s / (s - A_z)),

realised without differentiating as zeta = v_rel + psi, psi' = A_z (v_rel + psi).
Eq. (19) is the special case of a law acting on the fluid force alone; with the
regressor v_rel of the printed (21) the estimate converges to the wrong value in
simulation (docs/gaps.md).  So:
    e_1 = z1 - Omega theta_hat + Omega_0 - k_f_hat zeta,
    k_f_hat' = gamma_2 (P_2 + p_2) zeta e_1,   P_2' = -P_2^2 zeta^2.
With gamma_1 = 1, p_1 = 0, gamma_2 = 0 and k_f_hat(t0) = 0 the modified form is
Eq. (14), (16), (17) exactly.

Discretisation over one sample period T, with the coefficients held:
- Omega, Omega_0 (12), (13): Euler, x+ = x + T (A_z x + input).  Not the exact
  exponential: the swapping identity e_1 = Omega theta_tilde + e_tilde needs the
  filters to have the dynamics z1 really has, and with the control held over a
  sample the tracking error obeys z1+ = z1 + T (A_z z1 + theta_tilde_pi w1).
  (Both are stable only while |A_z| T < 2; see the sample-period check.)
- P_1, P_2 (22), (23): the exact solution of P' = -P^2 c, P+ = P / (1 + T c P),
  which stays positive and non-increasing for any T.
- theta_hat, k_f_hat (20), (21): Euler.
"""
from __future__ import annotations

import casadi as ca

from . import projection


def A_z(p, theta_hat_pi, b, s1):
    """A_z of Eq. (11)."""
    return -p["c1"] - theta_hat_pi * b * s1


def filter_step(Az, T, x, inp):
    """One sample of x' = A_z x + inp, as the sampled loop of z1 evolves."""
    return x + T * (Az * x + inp)


def prediction_error(z1, Omega, Omega_0, theta_hat, k_f_hat, zeta):
    """e_1 of Eq. (19) with the friction regressor zeta: e_1 = Omega theta_tilde
    + k_f_tilde zeta + e_tilde."""
    return z1 - Omega * theta_hat + Omega_0 - k_f_hat * zeta


def friction_filter_step(Az, T, psi, v_rel):
    """psi at the next sample (Euler, like Omega): zeta = v_rel + psi."""
    return psi + T * Az * (v_rel + psi)


def update(p, s, e1, zeta, adapt):
    """theta_hat, P_1, k_f_hat, P_2 at the next sample, Eq. (20)-(23)."""
    T = p["T"]
    Oe = s["Omega"] * e1
    rate = p["gamma_1"] * (s["P1"] + p["p_1"]) * (
        projection.mu(s["theta_hat"], p["theta_1m"], p["theta_1M"]) + projection.saturate(Oe, p["m_1"]))
    theta_hat = s["theta_hat"] + adapt * T * rate
    # Safety net: the estimate never leaves the range of pi(.), where it would no
    # longer change the control law; an outlier cannot push it to absurd values.
    lo = p["theta_1m"] - projection.lower_tail_width(p["theta_1m"], p["pi_delta"])
    hi = p["theta_1M"] + p["pi_delta"]
    theta_hat = ca.fmin(ca.fmax(theta_hat, lo), hi)
    P1 = s["P1"] / (1 + adapt * T * s["P1"] * s["Omega"] ** 2 * projection.phi(Oe, p["m_1"]))
    k_f_hat = s["k_f_hat"] + adapt * T * p["gamma_2"] * (s["P2"] + p["p_2"]) * zeta * e1
    P2 = s["P2"] / (1 + adapt * T * s["P2"] * zeta ** 2)
    return {"theta_hat": theta_hat, "P1": P1, "k_f_hat": k_f_hat, "P2": P2}
