"""MARC identifier, Eq. (11)-(17), in the paper's modified form (19)-(23), with the
changes a realistic rig needs (docs/identifier.md: derivation and why).

The control law is the ARC law (Section 3.2.2); only the identifier differs.

The swapping construction.  With the ARC law, u = u_1a + u_1s and
theta_pi (a + b u_1a) = dF_df - c1 z1, the tracking error of the law's force obeys

    z1' = A_z z1 + theta_1 w_1 - q + k_f v_rel'      (the last term: one sensor only)

with A_z of Eq. (11), w_1 = a(F_a) + b x_sp sqrt(P_s - sgn(x_sp) F_a / A_p) the flow
term the *rig* sees (true fluid force F_a, real spool position) and q = dF_df + A_z z1
the open-loop input of the law (= theta_pi (a + b u) before the stroke limit).  Filters
driven by each term give e_1 = Omega theta_tilde + k_f_tilde zeta_f + (small):
- Omega' = A_z Omega + w_1_hat                 (Eq. 12)
- Omega_0' = A_z Omega_0 + q                   (Eq. 13 with the open-loop input: the
  identity stays exact when the spool saturates, the stroke limit is then in w_1)
- zeta' = A_z zeta + v_rel'                    (one sensor: the friction k_f v_rel is in
  the measured force the law acts on; realised as zeta = v_rel + psi)
- chi' = A_z chi - theta_pi g v_rel            (one sensor: the friction also changes the
  orifice drop; w_1(F_a) ~ w_1(F_a_hat) - g k_f_tilde v_rel, g = dw_1/dF, with
  F_a_hat = F_m - k_f_hat v_rel; the rest is bilinear in the two errors)
  zeta_f = zeta + chi.  With two sensors (fluid force measured) zeta_f = v_rel, Eq. (19).
w_1_hat uses the known first-order valve (tau) run inside the identifier, x_m, and the
spool's mean position over the sample.  Deviations from Eq. (13), (19)-(21); with
gamma_2 = 0, k_f = 0, no lag and no saturation they reduce to them.

Discretisation over one sample period T, with the coefficients held:
- Omega, Omega_0, psi, chi: Euler, x+ = x + T (A_z x + input), because with the control
  held over a sample the tracking error obeys z1+ = z1 + T (A_z z1 + theta_1 mean(w_1) - q)
  + k_f (v_rel+ - v_rel) exactly (stable only while |A_z| T < 2; sample-period check).
- P_1, P_2 (22), (23): the exact solution of P' = -P^2 c, P+ = P / (1 + T c P).
- theta_hat, k_f_hat (20), (21): Euler, each kept in its bounds.
"""
from __future__ import annotations

import casadi as ca

from . import actuator, arc, projection
from ..block import WORD
from .law import Estimate, ForceLaw

# |x| beyond this is treated as not finite: no physical identifier state comes near
# it, it is representable in single precision (the float build), overflow on the way
# to inf is caught early, and NaN fails every comparison.
FINITE_LIMIT = 1e30


def A_z(p, theta_hat_pi, b, s1):
    """A_z of Eq. (11)."""
    return -p["c1"] - theta_hat_pi * b * s1


def filter_step(Az, T, x, inp):
    """One sample of x' = A_z x + inp, as the sampled loop of z1 evolves."""
    return x + T * (Az * x + inp)


def valve_step(T, tau, x_m, x_cmd):
    """The identifier's copy of the first-order valve, exact for a held command:
    x_m+ = x_m + (1 - exp(-T / tau)) (x_cmd - x_m)."""
    return x_m - ca.expm1(-T / tau) * (x_cmd - x_m)


def valve_mean(T, tau, x_m, x_cmd):
    """Mean spool position over the coming sample: x_cmd + (x_m - x_cmd) (tau / T)(1 - e^(-T/tau))."""
    return x_cmd + (x_m - x_cmd) * (-ca.expm1(-T / tau)) * tau / T


def flow_term(p, F, v_rel, x_sp):
    """(w_1, g): w_1 = a(F) + b x_sp sqrt(P_s - sgn(x_sp) F / A_p) (normalised Eq. 6,
    as the rig's flow, no flow without a positive drop) and g = dw_1/dF.  In g the drop
    is floored at dp_min (as in the law's inversion) so that it stays finite at stall."""
    k1, k2, k3 = actuator.coefficients(p)
    a = p["beta"] * (k1 * v_rel - k2 * F)
    b = p["beta"] * k3
    drop = actuator.orifice_drop(p, F, x_sp)
    w1 = a + b * x_sp * ca.sqrt(ca.fmax(drop, 0.0))
    # fabs: the same value for dp_min > 0, and it lets a C compiler drop sqrt's errno call
    g = -p["beta"] * k2 - b * ca.fabs(x_sp) / (2 * p["A_p"] * ca.sqrt(ca.fabs(ca.fmax(drop, p["dp_min"]))))
    return w1, g


def open_loop_input(dF_df, Az, z1):
    """q = dF_df + A_z z1, what drives Omega_0 (= theta_pi (a + b u) before the stroke limit)."""
    return dF_df + Az * z1


def prediction_error(z1, Omega, Omega_0, theta_hat, k_f_hat, zeta):
    """e_1 of Eq. (19) with the friction regressor zeta: e_1 = Omega theta_tilde
    + k_f_tilde zeta + e_tilde."""
    return z1 - Omega * theta_hat + Omega_0 - k_f_hat * zeta


def friction_filter_step(Az, T, psi, v_rel):
    """psi at the next sample (Euler, like Omega): zeta = v_rel + psi."""
    return psi + T * Az * (v_rel + psi)


def orifice_friction_step(Az, T, chi, theta_hat_pi, g, v_rel):
    """chi at the next sample: the friction's path through the orifice drop."""
    return filter_step(Az, T, chi, -theta_hat_pi * g * v_rel)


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
    # Projection of k_f_hat onto [k_f_m, k_f_M] (the discontinuous one of Eq. (9)):
    # the estimate enters F_a_hat, so it must stay physical.
    k_f_hat = ca.fmin(ca.fmax(k_f_hat, p["k_f_m"]), p["k_f_M"])
    P2 = s["P2"] / (1 + adapt * T * s["P2"] * zeta ** 2)
    return {"theta_hat": theta_hat, "P1": P1, "k_f_hat": k_f_hat, "P2": P2}


def all_finite(values):
    """1 when every value is finite (|x| <= FINITE_LIMIT; false for NaN and inf)."""
    ok = ca.SX(1.0)
    for v in values:
        ok = ok * ca.if_else(ca.fabs(v) <= FINITE_LIMIT, 1.0, 0.0)
    return ok


# The identifier's states held on a non-finite candidate (with psi, chi: one sensor).
STATES = ("theta_hat", "P1", "k_f_hat", "P2", "Omega", "Omega_0", "x_m")


def identify(p, st, started, c, theta_pi, dF_df, x_sp, F, v_rel, F_m=None) -> dict:
    """One sample of the whole identifier: the next states (key "next") and its signals.

    st: the states of STATES (+ psi, chi when F_m is None: one sensor); c: the ARC
    law's signals (arc.control: z1, b, s1); p: the law's parameters with tau, the
    valve time constant the identifier assumes.  One sensor (F_m None): F is the load
    cell, the fluid force is estimated as F - k_f_hat v_rel and the friction
    regressor is zeta = v_rel + psi + chi.  Two: F is the fluid force, F_m the load
    cell, and e_1, Eq. (19), (21) are as printed (regressor v_rel).  A non-finite
    candidate (overflowing filters, a NaN covariance) is not taken: every state is
    held and fault_id = 1, as for a bad measurement.
    """
    one = F_m is None
    z1 = c["z1"]
    # At t0: Omega_0 = -z1 (Eq. 13), so e1 = 0 (one sensor).
    Omega_0 = ca.if_else(started > 0.5, st["Omega_0"], -z1)
    Az = A_z(p, theta_pi, c["b"], c["s1"])
    x_mean = valve_mean(p["T"], p["tau"], st["x_m"], x_sp)
    if one:
        psi_now = ca.if_else(started > 0.5, st["psi"], -v_rel)     # zeta(t0) = 0
        F_a_hat = F - st["k_f_hat"] * v_rel                          # estimated fluid force
        w1, g = flow_term(p, F_a_hat, v_rel, x_mean)
        zeta_e = v_rel + psi_now       # k_f's signature in z1 (e_1 at k_f_tilde = 0)
        zeta = zeta_e + st["chi"]      # the regressor of k_f_tilde (chi: through the orifice)
        z1_id = z1
    else:
        w1, g = flow_term(p, F, v_rel, x_mean)           # F is the fluid force
        zeta = zeta_e = v_rel                            # Eq. (19), (21) as printed
        z1_id = z1 + F_m - F                             # F_m - F_df
    e1 = prediction_error(z1_id, st["Omega"], Omega_0, st["theta_hat"], st["k_f_hat"], zeta_e)
    new = update(p, st, e1, zeta, p["adapt"])
    new |= {"Omega": filter_step(Az, p["T"], st["Omega"], w1),
            "Omega_0": filter_step(Az, p["T"], Omega_0, open_loop_input(dF_df, Az, z1)),
            "x_m": valve_step(p["T"], p["tau"], st["x_m"], x_sp)}
    held = {n: st[n] for n in STATES}
    if one:
        new |= {"psi": friction_filter_step(Az, p["T"], psi_now, v_rel),
                "chi": orifice_friction_step(Az, p["T"], st["chi"], theta_pi, g, v_rel)}
        held |= {"psi": st["psi"], "chi": st["chi"]}
    ok = all_finite(list(new.values()) + [e1])
    return {"next": {n: ca.if_else(ok > 0.5, e, held[n]) for n, e in new.items()},
            "e1": e1, "zeta": zeta, "fault_id": 1.0 - ok}


# --- the law as a value: its declarations for a block (codegen/models/law.py) -------

# The identifier's gains and bounds in [marc], beside the ARC law's keys.
IDENTIFIER_KEYS = ("gamma_2", "p_1", "p_2", "m_1", "k_f_m", "k_f_M")
OUTPUTS = arc.OUTPUTS + (
    ("e1", "N", "prediction error, Eq. (19)"),
    ("k_f_hat", "N/(m/s)", "friction estimate"),
    ("P1", "1/(N^2 s)", "covariance of theta_hat"),
    ("zeta", "m/s", "friction regressor of Eq. (21): zeta + chi with one sensor, v_rel with two"),
    ("fault_id", "-", "1: the identifier's next state was not finite; its state held", WORD),
)


def declare(b, cfg, F_d, F, v_rel, F_m=None) -> dict:
    """MARC, Appendix A.2: the ARC law (arc.declare_law) and the identifier of
    identify(), its parameters and states.  F_m: the load cell when F is the fluid
    force (two sensors), None with one sensor (F is the load cell)."""
    section = LAW.section
    law = arc.declare_law(b, cfg, section, F_d, F, v_rel, extra_keys=IDENTIFIER_KEYS)
    p, s, units = law["p"], cfg[section], cfg.units[section]
    P1_0 = b.param("P1_0", s["P1_0"], units["P1_0"], "P_1(t0)")
    P2_0 = b.param("P2_0", s["P2_0"], units["P2_0"], "P_2(t0)")
    k_f_hat0 = b.param("k_f_hat0", s["k_f_hat0"], "N/(m/s)", "k_f_hat(t0)")
    p["tau"] = b.param("tau", cfg["actuator"]["tau"], "s", "valve time constant the identifier assumes")
    st = {"theta_hat": law["theta_hat"],
          "P1": b.state("P1", P1_0, units["P1_0"], "covariance of theta_hat, Eq. (22)"),
          "Omega": b.state("Omega", 0.0, "N", "regressor filter, Eq. (12)"),
          "Omega_0": b.state("Omega_0", 0.0, "N", "filter of Eq. (13), open-loop input"),
          "k_f_hat": b.state("k_f_hat", k_f_hat0, "N/(m/s)", "friction estimate, Eq. (21)"),
          "P2": b.state("P2", P2_0, units["P2_0"], "covariance of k_f_hat, Eq. (23)"),
          "x_m": b.state("x_m", 0.0, "m", "spool position of the identifier's valve model")}
    if F_m is None:
        st["psi"] = b.state("psi", 0.0, "m/s", "friction regressor filter, zeta = v_rel + psi")
        st["chi"] = b.state("chi", 0.0, "m/s", "friction-through-the-orifice regressor filter")
    r = identify(p, st, law["started"], law["c"], law["theta_pi"], law["dF_df"], law["x_sp"], F, v_rel, F_m)
    for name, e in r["next"].items():
        b.next(name, e)
    sig = law["sig"] | {"e1": r["e1"], "k_f_hat": st["k_f_hat"], "P1": st["P1"], "Omega": st["Omega"],
                        "zeta": r["zeta"], "fault_id": r["fault_id"]}
    sig["i_sv"] = actuator.valve_current(law["x_sp"], p["K_sv"])
    return sig


LAW = ForceLaw(
    name="marc", title="MARC", section="marc", declare=declare, outputs=OUTPUTS,
    positive=arc.POSITIVE + ("P1_0", "P2_0", "m_1"),
    non_negative=arc.NON_NEGATIVE + ("gamma_2", "p_1", "p_2", "k_f_m"),
    ordered=arc.ORDERED + (("k_f_m", "k_f_M"),),
    within=arc.WITHIN + (("k_f_hat0", "k_f_m", "k_f_M"),),
    runtime_rules=arc.RUNTIME_RULES, sample_checked=True, two_sensors=True,
    # theta_1 = beta_rig / beta_nom (normalised, Eq. 6) and the rig's friction k_f
    estimates=(Estimate("est_err", "theta_hat", rig="beta", nominal="beta"),
               Estimate("est_kf_err", "k_f_hat", rig="k_f")))
