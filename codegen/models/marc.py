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
k_f = 0, no lag and no saturation they reduce to them.

A rig that is not its model (issue 23, docs/identifier.md, "The estimator"): with one
sensor the orifice flow's own gain is estimated beside theta and k_f (lam_hat:
F_a' = theta w_1 + lam b x sqrt(drop), regressor Omega_b); both sides of the regression
y = phi' vartheta are low-passed at f_e (the noise on v_rel and F is white, the
regression is not); Eq. (20)-(23) are replaced by recursive least squares with its full
covariance P (the Kalman filter of a random-walk parameter vector): P(t0) the prior of a
parameter uniform over its bounds, the residual's variance estimated (R_hat, floored at
sigma_e^2), a random walk Q = P(t0) / tau_forget, P capped at P(t0).  theta_sd =
sqrt(P_11) is the estimate's excitation: near its prior when the rig does not excite
the identifier (then the gain P phi / (phi' P phi + R) is small and the estimate holds).

Discretisation over one sample period T, with the coefficients held:
- Omega, Omega_b, Omega_0, psi, chi: Euler, x+ = x + T (A_z x + input), because with the
  control held over a sample the tracking error obeys z1+ = z1 + T (A_z z1 + theta_1
  mean(w_1) - q) + k_f (v_rel+ - v_rel) exactly (stable only while |A_z| T < 2;
  sample-period check).
- the low-passes: exact for a held input, x+ = x + (1 - exp(-2 pi f_e T)) (u - x).
- the estimates: one measurement update of the Kalman filter a sample, each estimate
  then kept in its bounds.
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
    """One sample of x' = A_z x + inp, as the sampled loop of z1 evolves (Euler).

    Written x (1 + T A_z) + T inp, x once: interval reasoning (codegen/eva.py) then
    sees the contraction 0 < 1 + T A_z < 1, which x + T (A_z x + inp) hides."""
    return x * (1 + T * Az) + T * inp


def valve_step(T, tau, x_m, x_cmd):
    """The identifier's copy of the first-order valve, exact for a held command:
    x_m+ = x_m + (1 - exp(-T / tau)) (x_cmd - x_m)."""
    return x_m * (1 + ca.expm1(-T / tau)) - ca.expm1(-T / tau) * x_cmd     # x_m once (see filter_step)


def valve_mean(T, tau, x_m, x_cmd):
    """Mean spool position over the coming sample: x_cmd + (x_m - x_cmd) (tau / T)(1 - e^(-T/tau))."""
    k = -ca.expm1(-T / tau) * tau / T           # in (0, 1): a convex combination, each once
    return x_cmd * (1 - k) + x_m * k


def flow_term(p, F, v_rel, x_sp):
    """(w_1, g, f_b): w_1 = a(F) + f_b, f_b = b x_sp sqrt(P_s - sgn(x_sp) F / A_p) the
    orifice flow (normalised Eq. 6, as the rig's flow, no flow without a positive
    drop), and g = dw_1/dF.  In g the drop
    is floored at dp_min (as in the law's inversion) so that it stays finite at stall."""
    k1, k2, k3 = actuator.coefficients(p)
    a = p["beta"] * (k1 * v_rel - k2 * F)
    b = p["beta"] * k3
    drop = actuator.orifice_drop(p, F, x_sp)
    f_b = b * x_sp * ca.sqrt(ca.fmax(drop, 0.0))
    w1 = a + f_b
    # fabs: the same value for dp_min > 0, and it lets a C compiler drop sqrt's errno call
    g = -p["beta"] * k2 - b * ca.fabs(x_sp) / (2 * p["A_p"] * ca.sqrt(ca.fabs(ca.fmax(drop, p["dp_min"]))))
    return w1, g, f_b


def valve_time_term(p, F, x_mean, x_cmd):
    """f_t = -b sqrt(P_s - sgn(x) F / A_p) (x_cmd - x_mean) / tau: the orifice flow's
    change per second of valve time constant.  A valve slower by d_tau than the model
    has its spool behind by d_tau times its velocity, (x_cmd - x_mean) / tau over the
    sample, to first order: F_a' = theta (w_1 + d_tau f_t)."""
    k1, k2, k3 = actuator.coefficients(p)
    drop = actuator.orifice_drop(p, F, x_mean)
    return -p["beta"] * k3 * ca.sqrt(ca.fmax(drop, 0.0)) * (x_cmd - x_mean) / p["tau"]


def open_loop_input(dF_df, Az, z1):
    """q = dF_df + A_z z1, what drives Omega_0 (= theta_pi (a + b u) before the stroke limit)."""
    return dF_df + Az * z1


def prediction_error(z1, Omega, Omega_0, theta_hat, k_f_hat, zeta):
    """e_1 of Eq. (19) with the friction regressor zeta: e_1 = Omega theta_tilde
    + k_f_tilde zeta + e_tilde."""
    return z1 - Omega * theta_hat + Omega_0 - k_f_hat * zeta


def friction_filter_step(Az, T, psi, v_rel):
    """psi at the next sample (Euler, like Omega): zeta = v_rel + psi."""
    return psi * (1 + T * Az) + T * Az * v_rel       # psi once (see filter_step)


def orifice_friction_step(Az, T, chi, theta_hat_pi, g, v_rel):
    """chi at the next sample: the friction's path through the orifice drop."""
    return filter_step(Az, T, chi, -theta_hat_pi * g * v_rel)


def estimated(one: bool) -> tuple[str, ...]:
    """The estimated parameters, in the order of P: with one sensor theta, the flow
    gain lam, the valve time-constant error mu and k_f; with two theta, mu and k_f
    (the flow gain is not identifiable there: docs/identifier.md)."""
    return ("theta_hat", "lam_hat", "mu_hat", "k_f_hat") if one else ("theta_hat", "mu_hat", "k_f_hat")


def covariance_names(m: int) -> tuple[tuple[str, int, int], ...]:
    """(name, i, j) of the stored upper triangle of the m x m covariance P."""
    return tuple((f"P{i + 1}{j + 1}", i, j) for i in range(m) for j in range(i, m))


def prior_variances(p, one: bool) -> tuple:
    """P(t0), a rule (not tuned): each parameter uniform over its admissible range,
    variance range^2 / 12 (theta_hat in [theta_1m, theta_1M], lam_hat in [-kappa_d,
    kappa_d] and mu_hat in [-tau_d tau, tau_d tau] at theta = 1, k_f_hat in [k_f_m, k_f_M])."""
    th = (p["theta_1M"] - p["theta_1m"]) ** 2 / 12
    mu = (2 * p["tau_d"] * p["tau"]) ** 2 / 12
    kf = (p["k_f_M"] - p["k_f_m"]) ** 2 / 12
    return (th, (2 * p["kappa_d"]) ** 2 / 12, mu, kf) if one else (th, mu, kf)


def lowpass_step(alpha, x, u):
    """x at the next sample of the first-order low-pass x' = w (u - x), u held:
    alpha = 1 - exp(-w T).  x once (see filter_step)."""
    return x * (1 - alpha) + alpha * u


def update(p, s, one: bool, e, phi, R, adapt) -> dict:
    """The estimates and P at the next sample (replacing Eq. 20-23): with P phi = P phi,
    K = P phi / (phi' P phi + R), estimates + K e, P - K (P phi)' + Q T, Q = P(t0) /
    tau_forget (adapt = 0: nothing changes).  P is then capped at P(t0) by the
    congruence D P D, D = diag(min(1, sqrt(P(t0)_ii / P_ii))): it stays symmetric
    positive definite and no variance exceeds its prior.  Each estimate is kept in its
    bounds: theta_hat in pi's range, |lam_hat| <= kappa_d theta_hat, k_f_hat in [k_f_m, k_f_M].

    Three guards change nothing for a positive semi-definite P (exact arithmetic) and
    make the box 0 <= P_ii <= P(t0)_ii, |P_ij| <= sqrt(P(t0)_ii P(t0)_jj) invariant
    under one step for interval reasoning (Frama-C EVA, codegen/eva.py), which cannot
    know that P is positive definite: phi' P phi >= 0 in the denominator (so it is at
    least R > 0), P_ii >= 0 (Cauchy-Schwarz: (P phi)_i^2 <= P_ii phi' P phi), and
    |P_ij| <= (P_ii / c + c P_jj) / 2 with c = sqrt(P(t0)_ii / P(t0)_jj), which
    sqrt(P_ii P_jj) never exceeds (AM-GM) and which is sqrt(P(t0)_ii P(t0)_jj) at the
    prior: no square root and no division per step (c and 1 / c are prepared)."""
    names = estimated(one)
    m = len(names)
    cov = covariance_names(m)
    P = [[None] * m for _ in range(m)]
    for n, i, j in cov:
        P[i][j] = P[j][i] = s[n]
    Pphi = [sum(P[i][k] * phi[k] for k in range(m)) for i in range(m)]
    den = ca.fmax(sum(phi[i] * Pphi[i] for i in range(m)), 0.0) + R
    gain = [adapt * v / den for v in Pphi]
    P0 = prior_variances(p, one)
    Pn = {n: P[i][j] - gain[i] * Pphi[j] + (adapt * p["T"] * P0[i] / p["tau_forget"] if i == j else 0.0)
          for n, i, j in cov}
    diag = [Pn[f"P{i + 1}{i + 1}"] for i in range(m)]
    D = [ca.fmin(1.0, ca.sqrt(P0[i] / ca.fmax(diag[i], P0[i] * 1e-300))) for i in range(m)]
    var = [ca.fmax(ca.fmin(Pn[f"P{i + 1}{i + 1}"] * D[i] * D[i], P0[i]), 0.0) for i in range(m)]
    out = {}
    for n, i, j in cov:
        if i == j:
            out[n] = var[i]
        else:
            # c and 1 / c each their own prepared square root: no division per step
            lim = 0.5 * (var[i] * ca.sqrt(P0[j] / P0[i]) + ca.sqrt(P0[i] / P0[j]) * var[j])
            out[n] = ca.fmin(ca.fmax(Pn[n] * D[i] * D[j], -lim), lim)
    est = {n: s[n] + g * e for n, g in zip(names, gain)}
    # theta_hat never leaves the range of pi(.), where it would no longer change the law
    lo = p["theta_1m"] - projection.lower_tail_width(p["theta_1m"], p["pi_delta"])
    hi = p["theta_1M"] + p["pi_delta"]
    out["theta_hat"] = ca.fmin(ca.fmax(est["theta_hat"], lo), hi)
    if one:
        bound = p["kappa_d"] * out["theta_hat"]
        out["lam_hat"] = ca.fmin(ca.fmax(est["lam_hat"], -bound), bound)
    bound = p["tau_d"] * p["tau"] * out["theta_hat"]
    out["mu_hat"] = ca.fmin(ca.fmax(est["mu_hat"], -bound), bound)
    # k_f_hat enters F_a_hat: projected onto its physical range
    out["k_f_hat"] = ca.fmin(ca.fmax(est["k_f_hat"], p["k_f_m"]), p["k_f_M"])
    return out


def all_finite(values):
    """1 when every value is finite (|x| <= FINITE_LIMIT; false for NaN and inf)."""
    ok = ca.SX(1.0)
    for v in values:
        ok = ok * ca.if_else(ca.fabs(v) <= FINITE_LIMIT, 1.0, 0.0)
    return ok


# The identifier's filter states besides the estimates and P (one sensor also psi,
# chi, Omega_b and its low-passed copy Ob_f).
FILTERS = ("Omega", "Omega_t", "Omega_0", "x_m", "R_hat", "y_f", "Om_f", "Ot_f", "zf_f")
FILTERS_ONE = ("psi", "chi", "Omega_b", "Ob_f")


def states(one: bool) -> tuple[str, ...]:
    """Every identifier state (held together on a non-finite candidate)."""
    names = estimated(one)
    return names + tuple(n for n, _, _ in covariance_names(len(names))) + FILTERS + (FILTERS_ONE if one else ())


def identify(p, st, started, c, theta_pi, dF_df, x_sp, F, v_rel, F_m=None) -> dict:
    """One sample of the whole identifier: the next states (key "next") and its signals.

    st: the states of states(one); c: the ARC law's signals (arc.control: z1, b, s1);
    p: the law's parameters with tau, the valve time constant the identifier assumes.
    One sensor (F_m None): F is the load cell, the fluid force is estimated as
    F - k_f_hat v_rel, the friction regressor is zeta = v_rel + psi + chi and the
    orifice flow's gain lam is estimated.  Two: F is the fluid force, F_m the load
    cell, the regressor of k_f is v_rel (Eq. 19, 21 as printed).

    The regression (docs/identifier.md): y = theta Omega + lam Omega_b + k_f zeta with
    y = z1 + Omega_0 + k_f_hat chi (one sensor) or z1 + F_m - F + Omega_0 (two), both
    sides low-passed at f_e.  A non-finite candidate (overflowing filters, a NaN
    covariance) is not taken: every state is held and fault_id = 1.
    """
    one = F_m is None
    z1 = c["z1"]
    T = p["T"]
    # At t0: Omega_0 = -z1 (Eq. 13), so e1 = 0 (one sensor); the low-passes start at their input.
    first = started <= 0.5
    Omega_0 = ca.if_else(first, -z1, st["Omega_0"])
    Az = A_z(p, theta_pi, c["b"], c["s1"])
    x_mean = valve_mean(T, p["tau"], st["x_m"], x_sp)
    if one:
        psi_now = ca.if_else(first, -v_rel, st["psi"])           # zeta(t0) = 0
        F_a_hat = F - st["k_f_hat"] * v_rel                       # estimated fluid force
        w1, g, f_b = flow_term(p, F_a_hat, v_rel, x_mean)
        f_t = valve_time_term(p, F_a_hat, x_mean, x_sp)
        zeta_e = v_rel + psi_now       # k_f's signature in z1 (e_1 at k_f_tilde = 0)
        zeta = zeta_e + st["chi"]      # the regressor of k_f (chi: through the orifice)
        y = z1 + Omega_0 + st["k_f_hat"] * st["chi"]
        e1 = prediction_error(z1, st["Omega"], Omega_0, st["theta_hat"], st["k_f_hat"], zeta_e) \
            - st["lam_hat"] * st["Omega_b"] - st["mu_hat"] * st["Omega_t"]
        regs = {"Om_f": st["Omega"], "Ob_f": st["Omega_b"], "Ot_f": st["Omega_t"], "zf_f": zeta}
    else:
        w1, g, f_b = flow_term(p, F, v_rel, x_mean)         # F is the fluid force
        f_t = valve_time_term(p, F, x_mean, x_sp)
        zeta = v_rel                                        # Eq. (19), (21) as printed
        y = z1 + F_m - F + Omega_0
        e1 = prediction_error(z1 + F_m - F, st["Omega"], Omega_0, st["theta_hat"], st["k_f_hat"], zeta) \
            - st["mu_hat"] * st["Omega_t"]
        regs = {"Om_f": st["Omega"], "Ot_f": st["Omega_t"], "zf_f": zeta}
    alpha = -ca.expm1(-2 * ca.pi * p["f_e"] * T)
    y_f = ca.if_else(first, y, st["y_f"])
    low = {n: ca.if_else(first, u, st[n]) for n, u in regs.items()}
    phi = [low[n] for n in regs]
    names = estimated(one)
    e_f = y_f - sum(st[n] * f for n, f in zip(names, phi))
    R = ca.fmax(st["R_hat"], p["sigma_e"] ** 2)
    new = update(p, st, one, e_f, phi, R, p["adapt"])
    new |= {"Omega": filter_step(Az, T, st["Omega"], w1),
            "Omega_t": filter_step(Az, T, st["Omega_t"], f_t),
            "Omega_0": filter_step(Az, T, Omega_0, open_loop_input(dF_df, Az, z1)),
            "x_m": valve_step(T, p["tau"], st["x_m"], x_sp),
            "R_hat": lowpass_step(-ca.expm1(-T / p["tau_R"]), st["R_hat"], e_f * e_f),
            "y_f": lowpass_step(alpha, y_f, y)}
    new |= {n: lowpass_step(alpha, low[n], u) for n, u in regs.items()}
    if one:
        new |= {"psi": friction_filter_step(Az, T, psi_now, v_rel),
                "chi": orifice_friction_step(Az, T, st["chi"], theta_pi, g, v_rel),
                "Omega_b": filter_step(Az, T, st["Omega_b"], f_b)}
    ok = all_finite(list(new.values()) + [e1])
    theta_sd = ca.sqrt(st["P11"])
    return {"next": {n: ca.if_else(ok > 0.5, e, st[n]) for n, e in new.items()},
            "e1": e1, "zeta": zeta, "fault_id": 1.0 - ok, "theta_sd": theta_sd,
            "excited": ca.if_else(theta_sd <= p["sd_excited"], 1.0, 0.0),
            "lam_hat": st["lam_hat"] if one else ca.SX(0.0)}


# --- the law as a value: its declarations for a block (codegen/models/law.py) -------

# The identifier's keys in [marc], beside the ARC law's (gamma_1 among those is the ARC
# law's Eq. (9) rate: MARC's estimator does not read it).
IDENTIFIER_KEYS = ("k_f_m", "k_f_M", "kappa_d", "tau_d", "sigma_e", "tau_R", "tau_forget", "f_e", "sd_excited")
OUTPUTS = arc.OUTPUTS + (
    ("e1", "N", "prediction error, Eq. (19) (with the flow gain's term, one sensor)"),
    ("k_f_hat", "N/(m/s)", "friction estimate"),
    ("lam_hat", "1", "orifice flow gain estimate, F_a' = theta w_1 + lam flow (one sensor; 0 with two)"),
    ("tau_hat", "s", "valve time constant estimate, tau + mu_hat / theta_hat"),
    ("theta_sd", "1", "excitation: sqrt(P_11), the standard deviation of theta_hat (its prior when unexcited)"),
    ("excited", "-", "1: theta_sd <= sd_excited (the estimate is excited); 0: it holds or moves slowly", WORD),
    ("zeta", "m/s", "friction regressor of Eq. (21): zeta + chi with one sensor, v_rel with two"),
    ("fault_id", "-", "1: the identifier's next state was not finite; its state held", WORD),
)
ESTIMATE_UNITS = {"theta_hat": "1", "lam_hat": "1", "mu_hat": "s", "k_f_hat": "N s/m"}
STATE_DOCS = {
    "lam_hat": ("1", "orifice flow gain estimate (one sensor)"),
    "Omega": ("N", "regressor filter, Eq. (12)"),
    "Omega_b": ("N", "regressor filter of the orifice flow (one sensor)"),
    "Omega_t": ("N/s", "regressor filter of the valve time constant's error"),
    "Ot_f": ("N/s", "low-passed regression: Omega_t"),
    "Omega_0": ("N", "filter of Eq. (13), open-loop input"),
    "x_m": ("m", "spool position of the identifier's valve model"),
    "R_hat": ("N^2", "running variance of the low-passed prediction error"),
    "y_f": ("N", "low-passed regression: y"),
    "Om_f": ("N", "low-passed regression: Omega"),
    "Ob_f": ("N", "low-passed regression: Omega_b"),
    "zf_f": ("m/s", "low-passed regression: the friction regressor"),
    "psi": ("m/s", "friction regressor filter, zeta = v_rel + psi"),
    "chi": ("m/s", "friction-through-the-orifice regressor filter"),
}


def declare(b, cfg, F_d, F, v_rel, F_m=None) -> dict:
    """MARC, Appendix A.2: the ARC law (arc.declare_law) and the identifier of
    identify(), its parameters and states.  F_m: the load cell when F is the fluid
    force (two sensors), None with one sensor (F is the load cell)."""
    section = LAW.section
    one = F_m is None
    law = arc.declare_law(b, cfg, section, F_d, F, v_rel, extra_keys=IDENTIFIER_KEYS)
    p, s = law["p"], cfg[section]
    k_f_hat0 = b.param("k_f_hat0", s["k_f_hat0"], "N/(m/s)", "k_f_hat(t0)")
    p["tau"] = b.param("tau", cfg["actuator"]["tau"], "s", "valve time constant the identifier assumes")
    st = {"theta_hat": law["theta_hat"],
          "k_f_hat": b.state("k_f_hat", k_f_hat0, "N/(m/s)", "friction estimate")}
    if one:
        st["lam_hat"] = b.state("lam_hat", 0.0, *STATE_DOCS["lam_hat"])
    st["mu_hat"] = b.state("mu_hat", 0.0, "s", "theta times the valve time constant's error")
    P0 = prior_variances(p, one)
    names = estimated(one)
    for n, i, j in covariance_names(len(names)):
        a, c = ESTIMATE_UNITS[names[i]], ESTIMATE_UNITS[names[j]]
        unit = "1" if a == c == "1" else f"({a})^2" if i == j else a if c == "1" else c if a == "1" else f"{a} {c}"
        st[n] = b.state(n, P0[i] if i == j else 0.0, unit,
                        f"covariance of ({names[i]}, {names[j]}); P(t0) the prior")
    for n in FILTERS + (FILTERS_ONE if one else ()):
        st[n] = b.state(n, 0.0, *STATE_DOCS[n])
    r = identify(p, st, law["started"], law["c"], law["theta_pi"], law["dF_df"], law["x_sp"], F, v_rel, F_m)
    for name, e in r["next"].items():
        b.next(name, e)
    sig = law["sig"] | {"e1": r["e1"], "k_f_hat": st["k_f_hat"], "lam_hat": r["lam_hat"],
                        "tau_hat": p["tau"] + st["mu_hat"] / law["theta_pi"],
                        "theta_sd": r["theta_sd"], "excited": r["excited"], "Omega": st["Omega"],
                        "zeta": r["zeta"], "fault_id": r["fault_id"]}
    sig["i_sv"] = actuator.valve_current(law["x_sp"], p["K_sv"])
    return sig


LAW = ForceLaw(
    name="marc", title="MARC", section="marc", declare=declare, outputs=OUTPUTS,
    positive=arc.POSITIVE + ("kappa_d", "tau_d", "sigma_e", "tau_R", "tau_forget", "f_e", "sd_excited"),
    non_negative=arc.NON_NEGATIVE + ("k_f_m",),
    ordered=arc.ORDERED + (("k_f_m", "k_f_M"),),
    within=arc.WITHIN + (("k_f_hat0", "k_f_m", "k_f_M"),),
    runtime_rules=arc.RUNTIME_RULES + (("tau_forget", ">", 0.0, "forgetting time tau_forget > 0"),
                                       ("tau_R", ">", 0.0, "residual averaging time tau_R > 0"),
                                       ("k_f_m", "<", "k_f_M", "bound order k_f_m < k_f_M")),
    sample_checked=True, two_sensors=True,
    # theta_1 = beta_rig / beta_nom (normalised, Eq. 6) and the rig's friction k_f
    estimates=(Estimate("est_err", "theta_hat", rig="beta", nominal="beta"),
               Estimate("est_kf_err", "k_f_hat", rig="k_f")))
