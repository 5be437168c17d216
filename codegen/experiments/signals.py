"""Signals of the experiments: sinusoid fit and frequency sweep (the rig's own
signals, roads, disturbance and sensor noise, are codegen.exogenous: the study's too).

Conventions: one-sided power spectral densities (a signal's variance is the
integral of its PSD over 0..fs/2), SI units, samples at a fixed period T.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np


# --- least-squares sinusoid --------------------------------------------------------
@dataclass(frozen=True)
class SineFit:
    amplitude: float     # A of A sin(2 pi f t + phase) + offset
    phase: float         # rad
    offset: float
    rms_residual: float  # RMS of what the sinusoid does not explain

    @property
    def complex(self) -> complex:
        """Phasor A e^{j phase} (sine reference)."""
        return self.amplitude * complex(math.cos(self.phase), math.sin(self.phase))


def _design(t: np.ndarray, f: float) -> np.ndarray:
    w = 2 * np.pi * f
    return np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)])


def sine_fit(t: np.ndarray, y: np.ndarray, f: float, M: np.ndarray | None = None) -> SineFit:
    """The least-squares sinusoidal equivalent at frequency f of a response y(t):
    y ~ a sin(w t) + b cos(w t) + c, amplitude sqrt(a^2 + b^2), phase atan2(b, a).
    M: the design matrix of (t, f), if already built (the same for every output)."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    if M is None:
        M = _design(t, f)
    (a, b, c), *_ = np.linalg.lstsq(M, y, rcond=None)
    res = y - M @ np.array([a, b, c])
    return SineFit(float(math.hypot(a, b)), float(math.atan2(b, a)), float(c),
                   float(np.sqrt(np.mean(res ** 2))))


def _phasor(M: np.ndarray, y: np.ndarray) -> complex:
    """sine_fit(t, y, f, M).complex, without the residual (what a sweep needs).  One
    lstsq per signal: a batch of right-hand sides differs in the last bits."""
    (a, b, _c), *_ = np.linalg.lstsq(M, y, rcond=None)
    return SineFit(float(math.hypot(a, b)), float(math.atan2(b, a)), 0.0, 0.0).complex


def _ratio_gain_phase(pu: complex, py: complex) -> tuple[float, float]:
    ratio = py / pu
    return abs(ratio), math.degrees(math.atan2(ratio.imag, ratio.real))


def _gain_phase(fu: SineFit, fy: SineFit) -> tuple[float, float]:
    return _ratio_gain_phase(fu.complex, fy.complex)


def gain_phase(t, u, y, f: float) -> tuple[float, float]:
    """Gain |Y|/|U| and phase angle(Y/U) in degrees (-180, 180] of the fitted sinusoids."""
    return _gain_phase(sine_fit(t, u, f), sine_fit(t, y, f))


# --- frequency sweep ----------------------------------------------------------------
@dataclass
class Sweep:
    """Gains and phases (deg, unwrapped over frequency) of named outputs vs frequency."""
    freqs: np.ndarray
    gain: dict[str, np.ndarray] = field(default_factory=dict)
    phase: dict[str, np.ndarray] = field(default_factory=dict)
    records: dict[float, dict[str, np.ndarray]] = field(default_factory=dict)  # kept on request


def sweep_window(f: float, T: float, settle_periods: float = 3, measure_periods: float = 4,
                 min_settle: float = 1.0, min_measure: float = 0.5) -> tuple[int, int]:
    """(samples to settle, samples to measure) at frequency f: whole periods, at least
    min_settle / min_measure seconds."""
    per = 1.0 / f
    settle = max(settle_periods, math.ceil(min_settle / per)) * per
    measure = max(measure_periods, math.ceil(min_measure / per)) * per
    return int(round(settle / T)), int(round(measure / T))


def frequency_sweep(simulate: Callable[[np.ndarray, np.ndarray], Mapping[str, np.ndarray]],
                    freqs: Sequence[float], T: float, amplitude: float, *,
                    settle_periods: float = 3, measure_periods: float = 4,
                    min_settle: float = 1.0, min_measure: float = 0.5,
                    keep: Sequence[float] = (), progress: Callable[[str], None] | None = None) -> Sweep:
    """Drive simulate(t, u) with u = amplitude sin(2 pi f t) from rest at each frequency;
    simulate returns {output name: samples}.  Each output's steady part (after the
    settling window) is replaced by its least-squares sinusoid against u's.
    keep: frequencies whose whole records are kept in Sweep.records."""
    freqs = np.asarray(freqs, float)
    out = Sweep(freqs)
    gains: dict[str, list] = {}
    phases: dict[str, list] = {}
    for f in freqs:
        ns, nm = sweep_window(f, T, settle_periods, measure_periods, min_settle, min_measure)
        t = np.arange(ns + nm) * T
        u = amplitude * np.sin(2 * np.pi * f * t)
        ys = simulate(t, u)
        M = _design(t[ns:], f)          # built and u fitted once for all outputs
        pu = _phasor(M, u[ns:])
        for name, y in ys.items():
            y = np.asarray(y, float)
            if not np.all(np.isfinite(y[ns:])):
                g, p = float("nan"), float("nan")
            else:
                g, p = _ratio_gain_phase(pu, _phasor(M, y[ns:]))
            gains.setdefault(name, []).append(g)
            phases.setdefault(name, []).append(p)
        if any(abs(f - k) < 1e-9 for k in keep):
            out.records[float(f)] = {"t": t, "u": u, **{k: np.asarray(v) for k, v in ys.items()}}
        if progress:
            progress(f"{f:.3g} Hz")
    for name in gains:
        out.gain[name] = np.array(gains[name])
        ph = np.array(phases[name])
        ok = np.isfinite(ph)
        ph[ok] = np.degrees(np.unwrap(np.radians(ph[ok])))
        out.phase[name] = ph
    return out


def sweep_frequencies(f_lo: float, f_hi: float, n: int, include: Sequence[float] = ()) -> np.ndarray:
    """n log-spaced frequencies with the given ones added (sorted, unique)."""
    f = np.concatenate([np.geomspace(f_lo, f_hi, n), np.asarray(include, float)])
    return np.unique(np.round(f, 6))
