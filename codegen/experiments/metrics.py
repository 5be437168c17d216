"""Performance indices and frequency-response comparisons."""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

G = 9.81


def rms(x) -> float:
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x ** 2)))


def ride_indices(acc_c, stroke, tyre, k_us: float, m_s: float, m_us: float) -> dict[str, float]:
    """The suspension's three goals on a record:
    ride (RMS body acceleration x_c''), packaging (RMS and peak suspension travel
    x_w - x_c) and road holding (dynamic tyre-load ratio RMS(k_us (x_r - x_w)) / the
    static wheel load (m_s + m_us) g).  The signals are deviations from static
    equilibrium, as the models' states are."""
    stroke = np.asarray(stroke, float)
    return {"rms_acc_c": rms(acc_c),
            "rms_travel": rms(stroke),
            "peak_travel": float(np.max(np.abs(stroke))),
            "dtl_ratio": rms(k_us * np.asarray(tyre, float)) / ((m_s + m_us) * G)}


def db(x) -> np.ndarray:
    return 20 * np.log10(np.asarray(x, float))


def _crossing(f0, f1, q0, q1) -> float:
    """Where q (linear in log f between two points) crosses zero."""
    if q0 == q1:
        return float(f0)
    s = q0 / (q0 - q1)
    return float(math.exp(math.log(f0) + s * (math.log(f1) - math.log(f0))))


def bands_where(f: Sequence[float], q: Sequence[float]) -> list[tuple[float, float]]:
    """The frequency intervals where q >= 0, edges interpolated linearly in log f.
    A NaN counts as outside."""
    f = np.asarray(f, float)
    q = np.asarray(q, float)
    inside = np.isfinite(q) & (q >= 0)
    bands, start = [], None
    for i in range(len(f)):
        if inside[i] and start is None:
            start = f[0] if i == 0 else (_crossing(f[i - 1], f[i], q[i - 1], q[i])
                                         if np.isfinite(q[i - 1]) else f[i])
        if not inside[i] and start is not None:
            end = _crossing(f[i - 1], f[i], q[i - 1], q[i]) if np.isfinite(q[i]) else f[i - 1]
            bands.append((float(start), float(end)))
            start = None
    if start is not None:
        bands.append((float(start), float(f[-1])))
    return bands


def bandwidth_3db(f, gain, ref: float = 1.0) -> float | None:
    """The -3 dB bandwidth: the lowest frequency at which the gain falls below
    ref / sqrt(2) (interpolated in log f and dB); None if it never does in f."""
    q = db(gain) - (db(ref) - 20 * math.log10(math.sqrt(2)))
    f = np.asarray(f, float)
    for i in range(len(f)):
        if not (np.isfinite(q[i]) and q[i] >= 0):
            if i == 0:
                return float(f[0])
            return _crossing(f[i - 1], f[i], q[i - 1], q[i]) if np.isfinite(q[i]) else float(f[i - 1])
    return None


def within_db(f, gain, ref_gain, tol_db: float = 3.0) -> list[tuple[float, float]]:
    """Bands where |20 log10(gain / ref_gain)| <= tol_db."""
    return bands_where(f, tol_db - np.abs(db(gain) - db(ref_gain)))


def below(f, gain, other_gain) -> list[tuple[float, float]]:
    """Bands where gain <= other_gain (the response beats the other one)."""
    return bands_where(f, db(other_gain) - db(gain))


def fmt_bands(bands: list[tuple[float, float]]) -> str:
    if not bands:
        return "nowhere"
    return ", ".join(f"{a:.3g}-{b:.3g} Hz" for a, b in bands)


def upper_3db(f, gain, ref: float = 1.0) -> float | None:
    """The highest frequency at which the gain falls below ref / sqrt(2) for good:
    the end of the last band where it is >= ref / sqrt(2) (None if that band reaches
    the end of f).  Unlike bandwidth_3db it passes over notches at lower frequencies."""
    q = db(gain) - (db(ref) - 20 * math.log10(math.sqrt(2)))
    b = bands_where(f, q)
    if not b or b[-1][1] >= float(np.asarray(f)[-1]):
        return None
    return b[-1][1]
