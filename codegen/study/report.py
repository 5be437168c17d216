"""A study's summary (Markdown) and plots (matplotlib, when installed)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from . import results, robustness
from .spec import Study

LABEL = {"rms_acc_c": "RMS body acceleration (m/s^2)", "rms_tyre": "RMS tyre deflection (m)",
         "rms_force_err": "RMS force error F_m - F_d (N)", "sat_frac": "spool saturation fraction",
         "est_err": "|theta_hat - theta_1| at the end", "est_kf_err": "|k_f_hat - k_f| at the end (N s/m)",
         "faults": "fault count", "stable": "stable"}


UNIT = {"rms_acc_c": "m/s^2", "rms_tyre": "m", "rms_force_err": "N", "sat_frac": "-", "est_err": "-",
        "est_kf_err": "N s/m", "faults": "samples", "stable": "-", "rms_track_err": "N", "gain_db": "dB",
        "phase_deg": "deg", "rms_acc_c_wk": "m/s^2", "healthy": "fraction", "z1_ratio": "-", "rms_z1": "N",
        "onset_s": "s", "theta_ratio": "-", "k_f_ratio": "-", "theta_ratio_at": "-", "k_f_ratio_at": "-",
        "runoff": "fraction", "excited_frac": "-", "theta_sd": "-"}


def key_label(study: Study, key: str) -> str:
    """A varied key with its unit (from defaults.toml; the sine's frequency in Hz)."""
    if key == "sine.f":
        return "sine.f (Hz)"
    section, name = key.split(".")
    unit = study.base.units.get(section, {}).get(name, "-")
    return key if unit in ("-", "") else f"{key} ({unit})"


def _save(fig, p: Path) -> None:
    try:
        fig.savefig(p, dpi=100)
    except OSError as exc:          # a full disk: the figure's path is named
        p.unlink(missing_ok=True)
        raise OSError(exc.errno, f"cannot write it ({exc.strerror or exc})", str(p)) from None


def _num_metrics(study: Study) -> list[str]:
    return [m for m in study.metrics if m not in ("stable",)]


def _labels(cols: dict) -> np.ndarray:
    """Each row's controller, "(frozen)" added for a run with the estimates frozen at the truth."""
    ctrl = np.array(cols["controller"], dtype=object)
    if "frozen" in cols:
        ctrl = np.array([c + " (frozen)" if f else c for c, f in zip(ctrl, cols["frozen"])], dtype=object)
    return ctrl


def _controllers(study: Study, ctrl) -> list[str]:
    return [c for s in study.controllers for c in (s, s + " (frozen)") if c in set(ctrl)]


def summary(study: Study, table, digest: str) -> str:
    cols = table.to_pydict()
    ctrl = _labels(cols)
    n_cases = len(set(cols["case"]))
    lines = [f"# Study {study.source}", "",
             f"{n_cases} cases x {len(study.controllers)} controllers"
             + (" (those that estimate also with the estimates frozen at the truth)" if study.frozen else "")
             + f", {study.duration:g} s each "
             f"(first {study.skip:g} s left out), seed {study.seed}, extension {digest}.", "",
             "Varied: " + (", ".join(key_label(study, k) for k in study.keys) or "nothing (road and noise only)")
             + ".", "",
             "| controller | metric | unit | mean | median | p95 | max | worst case |",
             "|---|---|---|---|---|---|---|---|"]
    for c in _controllers(study, ctrl):
        sel = ctrl == c
        case = np.array(cols["case"])[sel]
        for m in _num_metrics(study):
            x = np.array(cols[m], dtype=float)[sel]
            if not np.isfinite(x).any():
                continue
            k = int(np.nanargmax(x))
            lines.append(f"| {c} | {m} | {UNIT.get(m, '-')} | {np.nanmean(x):.4g} | {np.nanmedian(x):.4g} | "
                         f"{np.nanpercentile(x, 95):.4g} | {x[k]:.4g} | {case[k]} |")
        if "stable" in cols:
            s = np.array(cols["stable"])[sel]
            lines.append(f"| {c} | stable | fraction | {s.mean():.3f} of cases | | | | |")
    if study.grid:
        lines += grid_table(study, cols)
    if robustness.applies(study):
        lines += robustness.section(study, cols)
    return "\n".join(lines) + "\n"


def grid_table(study: Study, cols: dict, metric: str = "rms_acc_c") -> list[str]:
    """Mean of a metric over the replicates of each grid point, per controller, and
    the best point (the gain search's answer)."""
    if metric not in cols:
        return []
    keys = [a.key for a in study.grid]
    ctrl = np.array(cols["controller"])
    x = np.array(cols[metric], dtype=float)
    pts = sorted({tuple(cols[k][j] for k in keys) for j in range(len(ctrl))})
    lines = ["", f"Mean {metric} ({UNIT.get(metric, '-')}) over the replicates of each grid point:", "",
             "| " + " | ".join([key_label(study, k) for k in keys] + list(study.controllers)) + " |",
             "|" + "---|" * (len(keys) + len(study.controllers))]
    best = {}
    for p in pts:
        at = np.all([np.array(cols[k]) == v for k, v in zip(keys, p)], axis=0)
        means = []
        for c in study.controllers:
            m = float(np.mean(x[at & (ctrl == c)]))
            means.append(m)
            if c not in best or m < best[c][0]:
                best[c] = (m, p)
        lines.append("| " + " | ".join([f"{v:.4g}" for v in p] + [f"{m:.4g}" for m in means]) + " |")
    lines.append("")
    for c, (m, p) in best.items():
        lines.append(f"Lowest mean {metric} for {c}: at " + ", ".join(f"{k} = {v:.4g}" for k, v in zip(keys, p))
                     + f" (mean {metric} {m:.4g}).")
    return lines


def plots(out: Path, study: Study, table) -> list[Path]:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ModuleNotFoundError:
        return []
    cols = table.to_pydict()
    ctrl = _labels(cols)
    written = robustness.plots(out, study, cols) if robustness.applies(study) else []
    for m in _num_metrics(study):
        x = np.array(cols[m], dtype=float)
        if not np.isfinite(x).any():
            continue
        fig, ax = plt.subplots(figsize=(6, 3.5))
        for c in _controllers(study, ctrl):
            v = x[(ctrl == c) & np.isfinite(x)]
            if len(v):
                ax.hist(v, bins=30, alpha=0.6, label=c)
        ax.set_xlabel(LABEL.get(m, m))
        ax.set_ylabel("cases")
        ax.legend()
        fig.tight_layout()
        p = out / f"hist_{m}.png"
        _save(fig, p)
        plt.close(fig)
        written.append(p)
        if study.keys:
            fig, axes = plt.subplots(1, len(study.keys), figsize=(3.2 * len(study.keys), 3), squeeze=False)
            for ax, k in zip(axes[0], study.keys):
                for c in _controllers(study, ctrl):
                    sel = ctrl == c
                    ax.plot(np.array(cols[k])[sel], x[sel], ".", ms=3, label=c)
                ax.set_xlabel(key_label(study, k))
            axes[0][0].set_ylabel(LABEL.get(m, m))
            axes[0][0].legend(fontsize=7)
            fig.tight_layout()
            p = out / f"vs_{m}.png"
            _save(fig, p)
            plt.close(fig)
            written.append(p)
    return written


def worst_title(study: Study, case: int, controller: str, values: dict, width: int = 110) -> str:
    """The worst case's title, wrapped to lines of at most `width` characters (an 8 x 6 in
    figure holds about 120 characters of 8 pt text a line), values with units."""
    import textwrap
    parts = [f"{key_label(study, k).split(' (')[0]} = {v:.4g}"
             + (f" {key_label(study, k).split(' (')[1][:-1]}" if " (" in key_label(study, k) else "")
             for k, v in values.items()]
    text = f"worst case {case} ({controller}): " + ", ".join(parts)
    return "\n".join(textwrap.wrap(text, width)) or text


def worst_figure(out: Path, study: Study, table) -> Path | None:
    """The case with the largest RMS body acceleration, replayed, as a figure."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ModuleNotFoundError:
        return None
    cols = table.to_pydict()
    if "rms_acc_c" not in cols:
        return None
    x = np.array(cols["rms_acc_c"], dtype=float)
    if not np.isfinite(x).any():
        return None
    k = int(np.nanargmax(x))
    case = int(cols["case"][k])
    from .rerun import replay
    logs = replay(study, case)
    fig, axes = plt.subplots(3, 1, figsize=(8, 6), sharex=True)
    for c, (row, log, names) in logs.items():
        T = study.duration / len(log)
        t = np.arange(len(log)) * T
        col = {n: j for j, n in enumerate(names)}
        axes[0].plot(t, log[:, col["plant.acc_c"]], lw=0.6, label=c)
        axes[1].plot(t, 1e3 * log[:, col["ctrl.x_sp"]], lw=0.6, label=c)
        axes[2].plot(t, log[:, col["plant.F_m"]] - log[:, col["ctrl.F_d"]], lw=0.6, label=c)
    axes[0].set_ylabel("x_c'' (m/s^2)")
    axes[1].set_ylabel("x_sp (mm)")
    axes[2].set_ylabel("F_m - F_d (N)")
    axes[2].set_xlabel("t (s)")
    axes[0].legend(fontsize=7)
    axes[0].set_title(worst_title(study, case, cols["controller"][k], {key: cols[key][k] for key in study.keys}),
                      fontsize=8)
    fig.tight_layout()
    p = out / "worst_case.png"
    _save(fig, p)
    plt.close(fig)
    return p


def write(out: Path, study: Study, figures: bool = True) -> str:
    out = Path(out)
    table = results.read(out)
    digest = results.read_meta(results.parts(out)[0]).get("model_digest", "?")
    text = summary(study, table, digest)
    if figures:
        figs = plots(out, study, table)
        w = worst_figure(out, study, table)
        figs += [w] if w else []
        if figs:
            text += "\nFigures: " + ", ".join(p.name for p in figs) + "\n"
    results.write_text(out / "summary.md", text)
    return text
