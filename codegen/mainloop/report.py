"""The `marc-codegen design` report: LQ gains, Kalman gains, poles and baselines."""
from __future__ import annotations

import json
import math

import numpy as np

from ..config import Config
from . import baselines, kalman, lq


def _poles(p) -> list[list[float]]:
    """Poles as [re, im], sorted by real part then imaginary part."""
    p = sorted(np.asarray(p, dtype=complex).ravel(), key=lambda z: (z.real, z.imag))
    return [[float(z.real), float(z.imag)] for z in p]


def _mat(M) -> list:
    return np.asarray(M, dtype=float).tolist()


def design_report(cfg: Config) -> dict:
    """Everything the design command prints, as plain data (what --json writes); with
    [codegen] systems = "car" also the full car's body loop (codegen.car.design)."""
    r = _quarter_report(cfg)
    if cfg["codegen"]["systems"] == "car":
        from ..car import design as car_design
        r["car"] = car_design.report(cfg)
    return r


def _quarter_report(cfg: Config) -> dict:
    m = cfg["mainloop"]
    d = lq.design(cfg)
    k = kalman.design(cfg)
    p = cfg["suspension"]
    T = cfg["sample"]["T"]
    Kc, Kp = d["computed"].K, d["K_published"]
    Lc, Lp = k["computed"].L, k["L_published"]
    return {
        "config": cfg.source,
        "lq": {
            "weights": {"r1": m["r1"], "r2": m["r2"], "r3": m["r3"]},
            "Q": _mat(d["Q"]), "R": _mat(d["R"]), "N": _mat(d["N"]),
            "K_computed": _mat(Kc)[0], "K_published": _mat(Kp)[0],
            "K_ratio_computed_over_published": (Kc / Kp).ravel().tolist(),
            "poles_open_loop": _poles(d["poles_open"]),
            "poles_computed": _poles(d["computed"].poles),
            "poles_published": _poles(d["poles_published"]),
            "stable_computed": bool(np.all(d["computed"].poles.real < 0)),
            "stable_published": bool(np.all(d["poles_published"].real < 0)),
            "used": m["gain"],
        },
        "kalman": {
            "G": "identity (Q is the covariance of noise entering each state)",
            "L_computed": _mat(Lc), "L_published": _mat(Lp),
            "max_rel_diff_computed_vs_published": float(np.max(np.abs(Lc - Lp) / np.abs(Lp))),
            "poles_computed": _poles(k["computed"].poles),
            "poles_published": _poles(k["poles_published"]),
            "used": m["observer"],
            "T": T,
            "discretisation": "exact ZOH of X_hat' = (A - L C) X_hat + (B - L D) F + L Y, inputs held over T",
            "Phi": _mat(k["sampled"].Phi), "Gam_F": _mat(k["sampled"].Gam_F[:, 0]),
            "L_discrete": _mat(k["sampled"].L_d),
            "poles_discrete_abs": sorted(float(abs(z)) for z in k["poles_sampled"]),
        },
        "baselines": {
            "zeta_rig": baselines.damping_ratio(p),
            "zeta_passive": m["zeta_passive"],
            "c_s_rig": p["c_s"],
            "c_s_passive": baselines.passive_c_s(p, m["zeta_passive"]),
            "poles_passive": _poles(baselines.passive(cfg).poles()),
            "f_ideal": m["f_ideal"],
            "poles_lq_ideal": _poles(baselines.lq_ideal(cfg, d["K"]).poles()),
        },
    }


def _fmt_vec(v) -> str:
    return "[" + ", ".join(f"{x: .4g}" for x in np.ravel(v)) + "]"


def _fmt_poles(ps) -> str:
    out = []
    for re, im in ps:
        if im < 0:
            continue          # conjugates: shown once as re +- im j
        wn = math.hypot(re, im)
        out.append(f"{re:.4g}" if im == 0 else
                   f"{re:.4g} +- {im:.4g}j ({wn / (2 * math.pi):.3g} Hz, zeta {-re / wn:.3g})")
    return ", ".join(out)


# Units of the gains, from X = [x_r - x_w, x_w', x_w - x_c, x_c'] (m, m/s, m, m/s) and
# Y = [x_w - x_c, x_w'', x_c''] (m, m/s^2, m/s^2): K is N per unit of X; L maps Y to X'
# (row i: unit(X_i)/s per unit of Y_j); the discrete L maps Y to X_hat per sample.
K_UNITS = "[N/m, N s/m, N/m, N s/m]"
L_UNITS = "[[1/s, s, s], [1/s^2, -, -], [1/s, s, s], [1/s^2, -, -]]"
L_DISCRETE_UNITS = "[[-, s^2, s^2], [1/s, s, s], [-, s^2, s^2], [1/s, s, s]]"


def format_report(r: dict) -> str:
    q, k, b = r["lq"], r["kalman"], r["baselines"]
    w = q["weights"]
    lines = [f"design from the {r['config']} configuration",
             "",
             f"LQ main loop, Eq. (5): r1 = {w['r1']:g}, r2 = {w['r2']:g}, r3 = {w['r3']:g} "
             "(cross terms from x_c'' = C_c X + D_c F included)",
             f"  K in {K_UNITS}, F = -K X with X = [x_r - x_w (m), x_w' (m/s), x_w - x_c (m), x_c' (m/s)]",
             f"  K computed   {_fmt_vec(q['K_computed'])}",
             f"  K published  {_fmt_vec(q['K_published'])}",
             f"  ratio        {_fmt_vec(q['K_ratio_computed_over_published'])}",
             f"  poles open loop      {_fmt_poles(q['poles_open_loop'])}",
             f"  poles A-BK computed  {_fmt_poles(q['poles_computed'])}"
             f"  -> {'stable' if q['stable_computed'] else 'UNSTABLE'}",
             f"  poles A-BK published {_fmt_poles(q['poles_published'])}"
             f"  -> {'stable' if q['stable_published'] else 'UNSTABLE'}",
             f"  generated code uses the {q['used']} gain",
             "",
             "Kalman filter, Y = [x_w - x_c, x_w'', x_c''], F known, G = I",
             f"  L in X'/Y by row and column: {L_UNITS}",
             "  L computed                         L published"]
    for rc, rp in zip(k["L_computed"], k["L_published"]):
        lines.append(f"  {_fmt_vec(rc):<35}{_fmt_vec(rp)}")
    lines += [f"  max relative difference {k['max_rel_diff_computed_vs_published']:.3g}",
              f"  poles A-LC computed  {_fmt_poles(k['poles_computed'])}",
              f"  poles A-LC published {_fmt_poles(k['poles_published'])}",
              f"  generated code uses the {k['used']} L, sampled at T = {k['T']:g} s "
              f"({k['discretisation']})",
              f"  discrete L (Y -> X_hat per sample), in X/Y: {L_DISCRETE_UNITS}"]
    for row in k["L_discrete"]:
        lines.append(f"    {_fmt_vec(row)}")
    lines += [f"  |eig(Phi)| = {_fmt_vec(k['poles_discrete_abs'])}",
              "",
              "Baselines (Section 4.2)",
              f"  rig damping ratio c_s / (2 sqrt(k_s m_s)) = {b['zeta_rig']:.4g} (c_s = {b['c_s_rig']:g} N s/m)",
              f"  passive at zeta = {b['zeta_passive']:g}: c_s = {b['c_s_passive']:.6g} N s/m; "
              f"poles {_fmt_poles(b['poles_passive'])}",
              f"  LQ + ideal {b['f_ideal']:g} Hz force loop: poles {_fmt_poles(b['poles_lq_ideal'])}"]
    if "car" in r:
        from ..car import design as car_design
        lines += car_design.format_report(r["car"])
    return "\n".join(lines)


def to_json(r: dict) -> str:
    return json.dumps(r, indent=2)
