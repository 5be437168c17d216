"""Figures (matplotlib's object API: a Figure rendered to PNG by Agg, no display, no
pyplot state and no backend chosen for the whole process).

matplotlib (the `plots` extra) is imported at the first figure drawn, so that
`experiments --no-plots` runs without it: configure(figures=False) makes every
figure function draw nothing (it returns the path it would have written; the
runner then lists no figures).  configure(quick=True) marks the figures of a
--quick run as such (their points are few: each is drawn as a marker and the
title says so).
"""
from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

_MODE = {"figures": True, "quick": False}


def configure(figures: bool = True, quick: bool = False) -> None:
    _MODE.update(figures=figures, quick=quick)


def _figure(fn):
    """Draws only when figures are on (matplotlib is imported by the first one drawn)."""
    @functools.wraps(fn)
    def draw(*args, **kwargs):
        if not _MODE["figures"]:
            return Path(args[0] if args else kwargs["path"])
        return fn(*args, **kwargs)
    return draw


def _quick_title(title: str, n_points: int) -> str:
    if not _MODE["quick"]:
        return title
    return f"{title}\nQUICK RUN (--quick): {n_points} frequencies only, straight lines between the points"

STYLE = {"ideal 10 Hz": dict(color="k", lw=2), "LQ-ideal": dict(color="k", lw=2),
         "passive": dict(color="0.4", ls="--", lw=1.5)}


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def _subplots(nrows: int, ncols: int, figsize, **kw):
    from matplotlib.figure import Figure
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(nrows, ncols, **kw)


@_figure
def bode(path: Path, f, gains: dict, phases: dict | None, title: str, ref: str | None = None) -> Path:
    rows = 2 if phases else 1
    fig, ax = _subplots(rows, 1, figsize=(7, 6 if phases else 4), sharex=True, squeeze=False)
    for k, g in gains.items():
        # every curve of a quick run shows its few points, the analytic ideal's too
        mark = "o" if _MODE["quick"] or k not in STYLE else None
        ax[0, 0].semilogx(f, 20 * np.log10(g), marker=mark, ms=3, label=k, **STYLE.get(k, {}))
        if phases:
            ax[1, 0].semilogx(f, phases[k], marker=mark, ms=3, **STYLE.get(k, {}))
    if ref:
        ax[0, 0].semilogx(f, 20 * np.log10(gains[ref]) - 3, color="k", lw=0.8, ls=":", label=f"{ref} - 3 dB")
    ax[0, 0].axhline(-3, color="r", lw=0.6, ls=":")
    ax[0, 0].set_ylabel("gain (dB)")
    ax[0, 0].set_title(_quick_title(title, len(f)), fontsize=10 if _MODE["quick"] else None)
    ax[0, 0].legend(fontsize=8)
    ax[0, 0].grid(True, which="both", alpha=0.3)
    if phases:
        ax[1, 0].set_ylabel("phase (deg)")
        ax[1, 0].grid(True, which="both", alpha=0.3)
    ax[-1, 0].set_xlabel("frequency (Hz)")
    return _save(fig, path)


@_figure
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


@_figure
def gains_two(path: Path, f, panels: dict[str, dict], title: str) -> Path:
    """Side-by-side gain plots, panels {ylabel: {curve: gain}}."""
    fig, ax = _subplots(1, len(panels), figsize=(6 * len(panels), 4.2), squeeze=False)
    for a, (lab, curves) in zip(ax[0], panels.items()):
        for k, g in curves.items():
            mark = "o" if _MODE["quick"] or k not in STYLE else None
            a.semilogx(f, 20 * np.log10(g), marker=mark, ms=3, label=k, **STYLE.get(k, {}))
        a.set_xlabel("frequency (Hz)")
        a.set_ylabel(lab)
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle(_quick_title(title, len(f)))
    return _save(fig, path)


@_figure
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
