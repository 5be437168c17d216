"""Figures (matplotlib's object API: a Figure rendered to PNG by Agg, no display, no
pyplot state and no backend chosen for the whole process)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

STYLE = {"ideal 10 Hz": dict(color="k", lw=2), "LQ-ideal": dict(color="k", lw=2),
         "passive": dict(color="0.4", ls="--", lw=1.5)}


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def _subplots(nrows: int, ncols: int, figsize, **kw):
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(nrows, ncols, **kw)


def bode(path: Path, f, gains: dict, phases: dict | None, title: str, ref: str | None = None) -> Path:
    rows = 2 if phases else 1
    fig, ax = _subplots(rows, 1, figsize=(7, 6 if phases else 4), sharex=True, squeeze=False)
    for k, g in gains.items():
        ax[0, 0].semilogx(f, 20 * np.log10(g), marker=None if k in STYLE else "o", ms=3,
                          label=k, **STYLE.get(k, {}))
        if phases:
            ax[1, 0].semilogx(f, phases[k], marker=None if k in STYLE else "o", ms=3, **STYLE.get(k, {}))
    if ref:
        ax[0, 0].semilogx(f, 20 * np.log10(gains[ref]) - 3, color="k", lw=0.8, ls=":", label=f"{ref} - 3 dB")
    ax[0, 0].axhline(-3, color="r", lw=0.6, ls=":")
    ax[0, 0].set_ylabel("gain (dB)")
    ax[0, 0].set_title(title)
    ax[0, 0].legend(fontsize=8)
    ax[0, 0].grid(True, which="both", alpha=0.3)
    if phases:
        ax[1, 0].set_ylabel("phase (deg)")
        ax[1, 0].grid(True, which="both", alpha=0.3)
    ax[-1, 0].set_xlabel("frequency (Hz)")
    return _save(fig, path)


def tracking(path: Path, recs: dict, n_show: int, title: str) -> Path:
    fig, ax = _subplots(len(recs), 1, figsize=(7, 2.6 * len(recs)), sharex=True, squeeze=False)
    for a, (k, r) in zip(ax[:, 0], recs.items()):
        t = r["t"][-n_show:] - r["t"][-n_show]
        a.plot(t, r["u"][-n_show:], "k", lw=1, label="F_d")
        if k == "ARC":
            a.plot(t, r["F_df"][-n_show:], "k:", lw=1, label="F_df (10 Hz filter)")
        a.plot(t, r["F_m"][-n_show:], "C0" if k == "ARC" else "C1", lw=1.2, label=f"F_m ({k})")
        a.set_ylabel("force (N)")
        a.legend(fontsize=8, loc="upper right")
        a.grid(alpha=0.3)
    ax[0, 0].set_title(title)
    ax[-1, 0].set_xlabel("time (s)")
    return _save(fig, path)


def gains_two(path: Path, f, panels: dict[str, dict], title: str) -> Path:
    """Side-by-side gain plots, panels {ylabel: {curve: gain}}."""
    fig, ax = _subplots(1, len(panels), figsize=(6 * len(panels), 4.2), squeeze=False)
    for a, (lab, curves) in zip(ax[0], panels.items()):
        for k, g in curves.items():
            a.semilogx(f, 20 * np.log10(g), marker=None if k in STYLE else "o", ms=3,
                       label=k, **STYLE.get(k, {}))
        a.set_xlabel("frequency (Hz)")
        a.set_ylabel(lab)
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(title)
    return _save(fig, path)


def histories(path: Path, t, series: dict[str, dict], title: str,
              lines: dict[str, dict] | None = None, marks: dict[str, float] | None = None) -> Path:
    """Stacked time histories, series {ylabel: {curve: samples}}; lines {ylabel: {label:
    value}} are dashed horizontal references (bounds, the truth), marks {label: time}
    vertical ones on every panel (an onset)."""
    lines, marks = lines or {}, marks or {}
    fig, ax = _subplots(len(series), 1, figsize=(8, 2.4 * len(series)), sharex=True, squeeze=False)
    for a, (lab, curves) in zip(ax[:, 0], series.items()):
        for k, y in curves.items():
            a.plot(t[:len(y)], y, lw=0.9, label=k)
        for i, (k, v) in enumerate(lines.get(lab, {}).items()):
            a.axhline(v, color=("k", "r", "0.5", "g")[i % 4], lw=0.8, ls="--", label=k)
        for i, (k, v) in enumerate(marks.items()):
            if v is not None:
                a.axvline(v, color=("m", "c", "y")[i % 3], lw=1.0, ls=":", label=k if a is ax[0, 0] else None)
        a.set_ylabel(lab)
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper right")
    ax[0, 0].set_title(title)
    ax[-1, 0].set_xlabel("time (s)")
    return _save(fig, path)
