"""Sample-period check: is the configured T usable for the configured gains?

Called once per model (`check(cfg, laws)` from generate.build_model, laws: the
force laws of its systems that have the ARC law's sampled error loop,
ForceLaw.sample_checked); it raises
ConfigError when the discretised loop would be unstable and warns (SampleWarning,
with the numbers) when it would be a poor approximation of the continuous design.
The bounds (docs/embedded.md, "Sample-period check"):

Controller, per judged force law (its configuration section, e.g. [arc], [marc]),
T = [sample] T:
  * kappa caps the error gain per sample: with the control held over a sample,
    z1+ = (1 - theta_1 (c1 / theta_hat_pi + b s1) T) z1, and the law keeps
    theta_1M (c1 / theta_hat_pi + b s1) T <= kappa (s1 >= 0; the MARC filters
    Omega, Omega_0 are Euler with the same A_z).  Stable only below 2:
        kappa >= 2           -> error (unstable by construction)
        kappa > 1            -> warning (error changes sign every sample)
  * c1 alone is not capped: its worst gain per sample, with the truth at theta_1M
    and the estimate at the bottom of pi's range, g = theta_1M c1 T / pi_min:
        g >= 2               -> error (unstable whenever the estimate sits low)
        g > 1                -> warning (error changes sign every sample there)
    and at the initial estimate, theta_1M c1 T / theta_hat0 >= kappa -> warning
    (the robust term is switched off from the start).
  * the command filter is discretised exactly (ZOH) and stable for any T, but
    dF_df is its mean slope over the sample, (1 - exp(-a_f T)) / (a_f T) times
    the continuous one, i.e. about 1 - a_f T / 2:
        a_f T > 0.2          -> warning (dF_df more than 10 % low)
  * the rig's wheel-hop mode w_wh = sqrt((k_s + k_us) / m_us) must be sampled
    well: w_wh T > pi / 10 (fewer than 20 samples per period) -> warning.

Rig model (simulation only), RK4 with h = T / substeps:
  * RK4's stability interval on the negative real axis is h |lambda| < 2.785
    and on the imaginary axis h |lambda| < 2.828; we use 2.78 for both, with
    lambda the fastest modes (the rig's own values, [rig]): the valve lag 1 / tau
    (when valve_lag is on), or the second-order valve's 2 pi valve_wn (its faster
    pole when overdamped), the wheel hop (|lambda| = sqrt(k/m) for the lightly
    damped mode, and the damping rate (c_s + c_us) / m_us), the oil-column mode
    sqrt(beta k_as A_p^2 / V (1/m_us + 1/m_s)) and, with Coulomb friction, its
    smoothed sign's slope F_c / (F_c_width m_us).
        h |lambda| >= 2.78   -> error (the simulated rig diverges)
        h |lambda| > 0.5     -> warning (RK4 relative error per step > ~1e-3)
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

from .config import Config, ConfigError

RK4_STABLE = 2.78          # h |lambda| beyond which RK4 diverges on these modes
RK4_ACCURATE = 0.5         # h |lambda| up to which RK4 is accurate to ~1e-3 per step
KAPPA_STABLE = 2.0
KAPPA_MONOTONE = 1.0
FILTER_ACCURATE = 0.2
SAMPLES_PER_MODE = 20      # w T <= 2 pi / 20


class SampleWarning(UserWarning):
    """The sample period works but approximates the continuous design poorly."""


@dataclass(frozen=True)
class Finding:
    severity: str          # "error" or "warning"
    key: str               # what it concerns, e.g. "marc.kappa"
    message: str


def judged_laws(cfg: Config) -> tuple:
    """The configuration's force laws that the check judges (ForceLaw.sample_checked)."""
    from .config import packaged_laws
    return tuple(law for law in (cfg.laws or packaged_laws()) if law.sample_checked)


def findings(cfg: Config, laws=None) -> list[Finding]:
    """All problems of the configuration's sample period, errors and warnings.
    laws: the force laws to judge (default: every judged law of the configuration)."""
    T = float(cfg["sample"]["T"])
    out: list[Finding] = []
    err = lambda k, m: out.append(Finding("error", k, m))      # noqa: E731
    warn = lambda k, m: out.append(Finding("warning", k, m))   # noqa: E731

    for law in (judged_laws(cfg) if laws is None else laws):
        law = law.section               # messages and keys name the law's section
        s = cfg[law]
        kappa, c1, a_f = float(s["kappa"]), float(s["c1"]), float(s["a_f"])
        if kappa >= KAPPA_STABLE:
            err(f"{law}.kappa", f"{law}.kappa = {kappa:g} >= {KAPPA_STABLE:g}: the sampled error loop "
                "z1+ = (1 - (c1 + theta b s1) T) z1 is unstable at that gain per sample")
        elif kappa > KAPPA_MONOTONE:
            warn(f"{law}.kappa", f"{law}.kappa = {kappa:g} > {KAPPA_MONOTONE:g}: the tracking error "
                 "changes sign every sample (stable, but not a continuous-time-like response)")
        th_M, th0 = float(s["theta_1M"]), float(s["theta_hat0"])
        pi_min = float(s["theta_1m"]) - min(float(s["pi_delta"]), 0.5 * float(s["theta_1m"]))
        g = th_M * c1 * T / pi_min
        if g >= KAPPA_STABLE:
            err(f"{law}.c1", f"{law}: theta_1M c1 T / pi_min = {th_M:g} * {c1:g} * {T:g} / {pi_min:.4g} "
                f"= {g:.4g} >= {KAPPA_STABLE:g}: the sampled loop is unstable when the estimate sits at "
                f"the bottom of pi's range (need T < {KAPPA_STABLE * pi_min / (th_M * c1):.4g} s)")
        elif g > KAPPA_MONOTONE:
            warn(f"{law}.c1", f"{law}: theta_1M c1 T / pi_min = {g:.4g} > {KAPPA_MONOTONE:g}: the "
                 "tracking error alternates in sign when the estimate sits at the bottom of pi's range")
        if th_M * c1 * T / th0 >= kappa:
            warn(f"{law}.c1", f"{law}: theta_1M c1 T / theta_hat0 = {th_M * c1 * T / th0:.4g} >= kappa = "
                 f"{kappa:g}: c1 uses the whole per-sample budget, the robust term u_1s is off")
        if a_f * T > FILTER_ACCURATE:
            warn(f"{law}.a_f", f"{law}.a_f * T = {a_f * T:.4g} > {FILTER_ACCURATE:g}: the command "
                 f"filter's dF_df is {100 * (1 - (-math.expm1(-a_f * T)) / (a_f * T)):.1f} % below "
                 "its continuous value")

    sus, rig = cfg["suspension"], cfg["rig"]
    m_us, m_s = float(sus["m_us"]), float(sus["m_s"])
    w_wh = math.sqrt((float(sus["k_s"]) + float(sus["k_us"])) / m_us)
    if w_wh * T > 2 * math.pi / SAMPLES_PER_MODE:
        warn("sample.T", f"wheel hop {w_wh / (2 * math.pi):.3g} Hz is sampled {2 * math.pi / (w_wh * T):.3g} "
             f"times per period (< {SAMPLES_PER_MODE}) at T = {T:g} s")

    # the rig's own actuator values ([rig], each the nominal one unless set); each mode
    # with the key that sets it (a rig feature's mode is that feature's fault)
    modes = {
        "wheel hop sqrt((k_s + k_us) / m_us)": (w_wh, "rig.substeps"),
        "wheel damping (c_s + c_us) / m_us": ((float(sus["c_s"]) + float(sus["c_us"])) / m_us, "rig.substeps"),
        "oil column sqrt(beta k_as A_p^2 / V (1/m_us + 1/m_s))":
            (math.sqrt(float(rig["beta"]) * float(rig["k_as"]) * float(rig["A_p"]) ** 2 / float(rig["V"])
                       * (1 / m_us + 1 / m_s)), "rig.substeps"),
    }
    if rig["valve_lag"] and rig["valve_wn"] > 0:
        # the second-order valve's faster pole: w (zeta + sqrt(zeta^2 - 1)) when overdamped, else w
        w, z = 2 * math.pi * float(rig["valve_wn"]), float(rig["valve_zeta"])
        modes["second-order valve 2 pi valve_wn (zeta + sqrt(zeta^2 - 1))"] = (
            w * (z + math.sqrt(max(z * z - 1, 0.0))), "rig.valve_wn")
    elif rig["valve_lag"]:
        modes["valve lag 1 / tau"] = (1.0 / float(rig["tau"]), "rig.substeps")
    if rig["F_c"] > 0:
        # the smoothed sign's slope F_c / F_c_width acts as a damper between the masses
        modes["Coulomb friction slope F_c / (F_c_width m_us)"] = (
            float(rig["F_c"]) / (float(rig["F_c_width"]) * m_us), "rig.F_c_width")
    h = T / int(rig["substeps"])
    for name, (lam, key) in modes.items():
        x = h * lam
        who = "" if key == "rig.substeps" else f"{key}: "
        if x >= RK4_STABLE:
            err(key, f"{who}rig RK4 step h = T / substeps = {h:.3g} s against the {name} mode "
                f"|lambda| = {lam:.4g} 1/s: h |lambda| = {x:.3g} >= {RK4_STABLE} (RK4 unstable); "
                f"use substeps >= {math.ceil(T * lam / RK4_ACCURATE)}")
        elif x > RK4_ACCURATE:
            warn(key, f"{who}rig RK4 step h = {h:.3g} s against the {name} mode |lambda| = "
                 f"{lam:.4g} 1/s: h |lambda| = {x:.3g} > {RK4_ACCURATE} (inaccurate simulation)")
    return out


def check(cfg: Config, laws=None) -> list[Finding]:
    """Raise ConfigError listing every error; warn once per warning; return the findings."""
    found = findings(cfg, laws)
    errors = [f for f in found if f.severity == "error"]
    if errors:
        raise ConfigError("sample period: " + "; ".join(f.message for f in errors))
    for f in found:
        warnings.warn(f.message, SampleWarning, stacklevel=2)
    return found
