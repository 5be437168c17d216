"""The identifier's map (issue 23): a study run with [study] frozen = true gives, per
case and estimating controller, the adaptive run and the run with the estimates
frozen at the truth.  The goals are judged on the region where the frozen loop is
healthy (metrics.HEALTH_RULE): outside it the rig cannot follow the road even with
perfect estimates, which is the rig's limit, not the identifier's.

Goals (docs/identifier.md, "The map"): no run-off on a healthy rig; theta_hat within
THETA_TOL and k_f_hat within KF_TOL (KF_ABS where k_f < KF_SMALL) at the end on at
least GOAL_FRACTION of the region.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

THETA_TOL = 0.05
KF_TOL = 0.10
KF_ABS = 500.0           # N s/m: the friction tolerance where k_f < KF_SMALL
KF_SMALL = 5000.0
GOAL_FRACTION = 0.95


def applies(study) -> bool:
    return bool(study.frozen) and {"healthy", "theta_ratio"} <= set(study.metrics)


def _pairs(cols: dict, controller: str):
    """{case: (adaptive row index, frozen row index)} of a controller."""
    ctrl, frozen, case = (np.array(cols[k]) for k in ("controller", "frozen", "case"))
    a = {int(c): j for j, c in enumerate(case) if ctrl[j] == controller and not frozen[j]}
    f = {int(c): j for j, c in enumerate(case) if ctrl[j] == controller and frozen[j]}
    return {c: (a[c], f[c]) for c in sorted(a) if c in f}


def judge(cols: dict, controller: str, at: bool = False) -> dict:
    """The goals on the frozen-healthy region of one controller (at: at [study] at
    instead of the end)."""
    pairs = _pairs(cols, controller)
    sfx = "_at" if at else ""
    region, fails = [], []
    runoff = theta_ok = kf_ok = both = healthy = unexcited = 0
    for case, (ja, jf) in pairs.items():
        if not cols["healthy"][jf]:
            continue
        region.append(case)
        th = cols["theta_ratio" + sfx][ja]
        kfr = cols["k_f_ratio" + sfx][ja]
        k_f = cols["rig.k_f"][ja] if "rig.k_f" in cols else float("nan")
        ok_t = abs(th - 1) <= THETA_TOL
        ok_k = (abs(kfr * k_f - k_f) <= KF_ABS) if k_f < KF_SMALL else abs(kfr - 1) <= KF_TOL
        ro = bool(cols["runoff"][ja]) if "runoff" in cols else False
        theta_ok += ok_t
        kf_ok += ok_k
        both += ok_t and ok_k
        runoff += ro
        healthy += bool(cols["healthy"][ja])
        exc = cols["theta_sd"][ja] if "theta_sd" in cols else float("nan")
        if not (ok_t and ok_k) or ro:
            fails.append(case)
        unexcited += bool(np.isfinite(exc) and exc > 0.025)
    n = len(region)
    return {"controller": controller, "cases": len(pairs), "region": n, "runoff": runoff,
            "theta_ok": theta_ok, "kf_ok": kf_ok, "both_ok": both, "adaptive_healthy": healthy,
            "unexcited_at_end": unexcited, "fails": fails,
            "met": n > 0 and runoff == 0 and both >= GOAL_FRACTION * n}


def drivers(study, cols: dict, controller: str) -> dict | None:
    """What the end error of theta_hat follows on the region: the least-squares fit of
    log(theta_ratio) on 1, log(key / nominal) of each varied rig key with a nominal
    ([actuator] or [rig] value of the base configuration), the noise scale and k_f / 1e4.
    Returns the coefficients, the fit's R^2, and the share of the region within
    THETA_TOL once the fitted mismatch terms are taken out (what the rest: noise,
    excitation, would leave)."""
    pairs = _pairs(cols, controller)
    ja = [a for a, f in pairs.values() if cols["healthy"][f]]
    if len(ja) < 8:
        return None
    y = np.log(np.array([cols["theta_ratio"][j] for j in ja], float))
    names, X, mismatch = ["1"], [np.ones(len(ja))], []
    base = study.base
    for k in study.keys:
        section, _, name = k.partition(".")
        if section == "rig" and name in base["actuator"] and name != "beta":
            X.append(np.log(np.array([cols[k][j] for j in ja], float) / base["actuator"][name]))
            names.append(f"log {k}")
            mismatch.append(len(X) - 1)
        elif k in ("noise.scale",):
            X.append(np.array([cols[k][j] for j in ja], float))
            names.append(k)
        elif k == "rig.k_f":
            X.append(np.array([cols[k][j] for j in ja], float) / 1e4)
            names.append("k_f / 1e4")
    A = np.array(X).T
    b, *_ = np.linalg.lstsq(A, y, rcond=None)
    fit = A @ b
    r2 = 1 - float(np.sum((y - fit) ** 2) / np.sum((y - y.mean()) ** 2))
    rest = y - A[:, mismatch] @ b[mismatch]
    return {"coefficients": dict(zip(names, (float(v) for v in b))), "r2": r2,
            "within_without_mismatch": float(np.mean(np.abs(np.exp(rest) - 1) <= THETA_TOL)), "n": len(ja)}


def section(study, cols: dict) -> list[str]:
    """The Markdown of the map: one row per estimating controller, at the end and at `at`."""
    ctrls = [c for c in study.controllers if _pairs(cols, c)]
    if not ctrls:
        return []
    at = study.at if study.at is not None else 0.5 * study.duration
    lines = ["", "## The identifier on the frozen-healthy region", "",
             f"A case is in the region of a controller when its run with the estimates frozen at the truth "
             f"is healthy. Goals: no run-off; theta within {100 * THETA_TOL:g} % and k_f within "
             f"{100 * KF_TOL:g} % ({KF_ABS:g} N s/m where k_f < {KF_SMALL:g}) on >= {100 * GOAL_FRACTION:g} % "
             "of the region.", "",
             "| controller | at (s) | cases | region | run-offs | theta ok | k_f ok | both ok | adaptive healthy | "
             "unexcited (theta_sd > 0.025) | goal met |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in ctrls:
        for t, j in ((at, judge(cols, c, at=True)), (study.duration, judge(cols, c))):
            n = max(j["region"], 1)
            lines.append(f"| {c} | {t:g} | {j['cases']} | {j['region']} | {j['runoff']} | "
                         f"{j['theta_ok']} ({100 * j['theta_ok'] / n:.0f} %) | {j['kf_ok']} ({100 * j['kf_ok'] / n:.0f} %) | "
                         f"{j['both_ok']} ({100 * j['both_ok'] / n:.0f} %) | {j['adaptive_healthy']} | "
                         f"{j['unexcited_at_end']} | {'yes' if j['met'] else 'no'} |")
    lines += ["", "What theta_hat's error at the end follows on the region: the least-squares fit of "
              "log(theta_ratio) on the log of each rig value over its nominal, the noise scale and k_f / 1e4 "
              "(d log theta_ratio / d term), and the share within the goal once the fitted mismatch terms are "
              "taken out:", ""]
    for c in ctrls:
        d = drivers(study, cols, c)
        if d:
            lines.append(f"- {c} ({d['n']} cases, R^2 {d['r2']:.2f}): "
                         + ", ".join(f"{k} {v:+.2f}" for k, v in d["coefficients"].items() if k != "1")
                         + f"; within {100 * THETA_TOL:g} % without the mismatch terms: "
                           f"{100 * d['within_without_mismatch']:.0f} %")
    lines += ["", "Cases of the region where a goal fails at the end (theta_ratio, k_f_ratio, theta_sd; the "
              "varied keys):", ""]
    keys = list(study.keys)
    for c in ctrls:
        j = judge(cols, c)
        pairs = _pairs(cols, c)
        for case in j["fails"]:
            ja = pairs[case][0]
            lines.append(f"- {c} case {case}: theta {cols['theta_ratio'][ja]:.3f}, k_f {cols['k_f_ratio'][ja]:.3f}, "
                         f"theta_sd {cols['theta_sd'][ja]:.3f}; "
                         + ", ".join(f"{k} = {cols[k][ja]:.4g}" for k in keys))
    return lines


def plots(out: Path, study, cols: dict) -> list[Path]:
    """theta_ratio - 1 against each varied key (region: filled; outside: hollow), and
    the frozen-healthy region over k_f and theta_1."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        from matplotlib.figure import Figure
    except ModuleNotFoundError:
        return []
    ctrls = [c for c in study.controllers if _pairs(cols, c)]
    if not ctrls:
        return []
    keys = list(study.keys)
    written = []
    fig = Figure(figsize=(3.0 * len(keys), 2.6 * len(ctrls)))
    axes = fig.subplots(len(ctrls), len(keys), squeeze=False)
    for r, c in enumerate(ctrls):
        pairs = _pairs(cols, c)
        ja = np.array([a for a, _ in pairs.values()])
        inside = np.array([bool(cols["healthy"][f]) for _, f in pairs.values()])
        err = np.array(cols["theta_ratio"], float)[ja] - 1
        for k, ax in zip(keys, axes[r]):
            x = np.array(cols[k], float)[ja]
            ax.plot(x[inside], err[inside], "o", ms=3, label="frozen healthy")
            ax.plot(x[~inside], err[~inside], "o", ms=3, mfc="none", alpha=0.5, label="frozen unhealthy")
            ax.axhspan(-THETA_TOL, THETA_TOL, color="0.9", zorder=0)
            ax.set_ylim(-0.6, 0.6)
            if r == len(ctrls) - 1:
                ax.set_xlabel(k, fontsize=8)
        axes[r][0].set_ylabel(f"{c}\ntheta_ratio - 1", fontsize=8)
    axes[0][0].legend(fontsize=6)
    fig.tight_layout()
    p = out / "map_theta_error.png"
    fig.savefig(p, dpi=90)
    written.append(p)

    flow = [k for k in ("rig.K_xd", "rig.A_p", "rig.P_s") if k in keys]
    if flow:
        # the orifice flow's lumped gain against the nominal: K_xd A_p sqrt(P_s)
        act = study.base["actuator"]
        fig = Figure(figsize=(3.2 * len(ctrls), 3.0))
        axes = fig.subplots(1, len(ctrls), squeeze=False)[0]
        for ax, c in zip(axes, ctrls):
            pairs = _pairs(cols, c)
            ja = np.array([a for a, _ in pairs.values()])
            inside = np.array([bool(cols["healthy"][f]) for _, f in pairs.values()])
            kappa = np.ones(len(ja))
            for k in flow:
                r = np.array(cols[k], float)[ja] / act[k.split(".")[1]]
                kappa *= np.sqrt(r) if k == "rig.P_s" else r
            th = np.array(cols["theta_ratio"], float)[ja]
            ax.plot(kappa[inside], th[inside], "o", ms=3, label="frozen healthy")
            ax.plot(kappa[~inside], th[~inside], "o", ms=3, mfc="none", alpha=0.4, label="frozen unhealthy")
            ax.plot([0.8, 1.2], [0.8, 1.2], "k:", lw=0.8, label="theta_ratio = flow gain")
            ax.axhspan(1 - THETA_TOL, 1 + THETA_TOL, color="0.9", zorder=0)
            ax.set_xlabel(" ".join(k.split(".")[1] for k in flow) + " over nominal (P_s: sqrt)", fontsize=7)
            ax.set_ylim(0.6, 1.4)
            ax.set_title(c, fontsize=8)
        axes[0].set_ylabel("theta_ratio at the end", fontsize=8)
        axes[0].legend(fontsize=6)
        fig.tight_layout()
        p = out / "map_flow_gain.png"
        fig.savefig(p, dpi=90)
        written.append(p)

    if {"rig.k_f", "rig.beta"} <= set(keys):
        fig = Figure(figsize=(3.2 * len(ctrls), 3.0))
        axes = fig.subplots(1, len(ctrls), squeeze=False)[0]
        beta0 = study.base["actuator"]["beta"]
        for ax, c in zip(axes, ctrls):
            pairs = _pairs(cols, c)
            ja = np.array([a for a, _ in pairs.values()])
            inside = np.array([bool(cols["healthy"][f]) for _, f in pairs.values()])
            ok = np.abs(np.array(cols["theta_ratio"], float)[ja] - 1) <= THETA_TOL
            kf = np.array(cols["rig.k_f"], float)[ja]
            th1 = np.array(cols["rig.beta"], float)[ja] / beta0
            ax.plot(kf[~inside], th1[~inside], "x", color="0.6", ms=4, label="frozen unhealthy")
            ax.plot(kf[inside & ok], th1[inside & ok], "o", ms=4, label="region, theta ok")
            ax.plot(kf[inside & ~ok], th1[inside & ~ok], "s", ms=4, mfc="none", color="C3", label="region, theta off")
            ax.set_xlabel("rig k_f (N s/m)", fontsize=8)
            ax.set_title(c, fontsize=8)
        axes[0].set_ylabel("theta_1 = rig beta / nominal", fontsize=8)
        axes[0].legend(fontsize=6)
        fig.tight_layout()
        p = out / "map_region.png"
        fig.savefig(p, dpi=90)
        written.append(p)
    return written
