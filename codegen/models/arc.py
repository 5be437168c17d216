"""ARC force law, Eq. (6)-(9), with the estimated parameter normalised.

Eq. (6) with theta_1 = beta / beta_nom:  F' = theta_1 (a + b u) + d,
    a = beta_nom (k1 v_rel - k2 F),  b = beta_nom k3,
so that the regressor phi_1 = a + b u_1a is in N/s and theta_1 is near 1.
"""
from __future__ import annotations

import casadi as ca

from . import actuator, command_filter, projection
from ..block import WORD
from .law import ForceLaw, docs, flag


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


# --- the law as a value: its declarations for a block (codegen/models/law.py) -------

# The nominal actuator parameters the ARC law inverts Eq. (4) with.
ACTUATOR_NOMINAL = ("A_p", "V", "beta", "k_as", "k_p", "K_xd", "P_s", "K_sv", "x_sp_max", "dp_min")
# The ARC law's own keys (its section: [arc], or [marc] for MARC's law).
LAW_KEYS = ("c1", "eps11", "eps12", "d_M", "theta_1m", "theta_1M", "a_f", "gamma_1", "pi_delta", "kappa")
# The C-side wording of a parameter where it differs from defaults.toml's description.
DOCS = {
    "beta": "nominal bulk modulus beta_nom; theta_1 = beta_true / beta_nom",
    "T": "sample period",
    "adapt": "1: adaptation on, 0: estimates frozen",
    "Pi_1": "bound |theta_1 - pi(theta_hat)| < Pi_1 used by u_1s",
}
OUTPUTS = (
    ("x_sp", "m", "spool position command"),
    ("i_sv", "A", "servo-valve current command, x_sp / K_sv"),
    ("u", "N^0.5", "virtual control u = u_1a + u_1s, Eq. (7)-(8)"),
    ("F_df", "N", "filtered force command, Eq. (18)"),
    ("dF_df", "N/s", "its rate: mean slope over the coming sample, -> a_f (F_d - x) as T -> 0"),
    ("z1", "N", "force tracking error F - F_df"),
    ("theta_hat", "1", "estimate of theta_1 (state at the start of the step)"),
    ("theta_hat_pi", "1", "pi(theta_hat), used by the control law"),
)
# Configuration rules of an ARC-law section, and what NAME_check_params checks at run time.
POSITIVE = ("c1", "eps11", "eps12", "theta_1m", "theta_1M", "a_f", "pi_delta", "kappa")
NON_NEGATIVE = ("d_M", "gamma_1", "Pi_1")
ORDERED = (("theta_1m", "theta_1M"),)
WITHIN = (("theta_hat0", "theta_1m", "theta_1M"),)
RUNTIME_RULES = (("theta_1m", "<", "theta_1M", "bound order theta_1m < theta_1M"),
                 ("pi_delta", ">", 0.0, "projection width pi_delta > 0"))


def pi_1(section) -> float:
    """Pi_1 of a law's configuration section: 0 means the whole range theta_1M - theta_1m."""
    return section["Pi_1"] if section["Pi_1"] > 0 else section["theta_1M"] - section["theta_1m"]


def declare_law(b, cfg, section: str, F_d, F, v_rel, extra_keys=()) -> dict:
    """The ARC control law with its command filter, Eq. (7), (8), (18), declared in
    b from configuration section `section` (plus its `extra_keys`, declared before
    theta_hat0: MARC's identifier gains).  Returns the parameters (key "p"), the
    law's signals (arc.control's, key "c"), the states and the block's signals by
    name (key "sig"); the caller adds theta_hat's update."""
    s, units = cfg[section], cfg.units[section]
    p = b.params_from(cfg["actuator"], cfg.units["actuator"], ACTUATOR_NOMINAL, docs(cfg, "actuator", DOCS))
    p |= b.params_from(s, units, LAW_KEYS, docs(cfg, section, DOCS))
    p["T"] = b.param("T", cfg["sample"]["T"], "s", DOCS["T"])
    p["adapt"] = b.param("adapt", flag(s["adapt"]), "-", DOCS["adapt"], ctype=WORD)
    p["Pi_1"] = b.param("Pi_1", pi_1(s), "1", DOCS["Pi_1"])
    p |= b.params_from(s, units, extra_keys, docs(cfg, section, DOCS))
    theta_hat0 = b.param("theta_hat0", s["theta_hat0"], "1", "theta_hat(t0)")

    # started = 0 until the first step: the command filter then starts at F_d(t0)
    # (no start-up transient) and Omega_0(t0) = -z1(t0) as Eq. (13) asks.
    started = b.state("started", 0.0, "-", "0 before the first step, 1 after", ctype=WORD)
    xf = b.state("x_f", 0.0, "N", "command filter state, Eq. (18)")
    theta_hat = b.state("theta_hat", theta_hat0, "1", "estimate of theta_1 = beta / beta_nom")
    xf_now = command_filter.started_state(started, xf, F_d)
    F_df, dF_df = command_filter.outputs(p["a_f"], p["T"], xf_now, F_d)

    theta_pi = projection.pi_smooth(theta_hat, p["theta_1m"], p["theta_1M"], p["pi_delta"])
    c = control(p, theta_pi, F_df, dF_df, F, v_rel)
    x_sp, u_applied = spool(p, c["u"], F)

    b.next("started", 1.0)
    b.next("x_f", command_filter.zoh_step(p["a_f"], p["T"], xf_now, F_d))
    sig = {"x_sp": x_sp, "u": c["u"], "u_applied": u_applied, "u1a": c["u1a"], "u1s": c["u1s"],
           "F_df": F_df, "dF_df": dF_df, "z1": c["z1"], "theta_hat": theta_hat, "theta_hat_pi": theta_pi}
    return {"p": p, "c": c, "started": started, "theta_hat": theta_hat, "theta_pi": theta_pi,
            "dF_df": dF_df, "x_sp": x_sp, "sig": sig}


def declare(b, cfg, F_d, F, v_rel, F_m=None) -> dict:
    """ARC, Appendix A.1: the law and Eq. (9)'s adaptation (off by default)."""
    law = declare_law(b, cfg, LAW.section, F_d, F, v_rel)
    p, c, sig = law["p"], law["c"], law["sig"]
    b.next("theta_hat", update(p, law["theta_hat"], c["z1"], c["phi1"], p["adapt"]))
    sig["i_sv"] = actuator.valve_current(law["x_sp"], p["K_sv"])
    return sig


LAW = ForceLaw(name="arc", title="ARC", section="arc", declare=declare, outputs=OUTPUTS,
               positive=POSITIVE, non_negative=NON_NEGATIVE, ordered=ORDERED, within=WITHIN,
               runtime_rules=RUNTIME_RULES, sample_checked=True)
