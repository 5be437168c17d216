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


# --- loop health ------------------------------------------------------------------
# A run is *healthy* when its force loop still does its job (issue 23): no instability
# onset, RMS z1 at most Z1_FRACTION of the RMS measured force, and the spool at its
# stroke limit on at most SATURATION_FRACTION of the samples.
#  * Z1_FRACTION = 0.5: a tracking error of half the force it tracks (-6 dB) is a loop
#    that no longer delivers its command; the default rig runs at 0.26-0.30 (LQ-MARC,
#    60 s, the paper's road, seeds 9..12), 0.28-0.49 with two sensors, a loop that has
#    lost stability at 1-4.
#  * SATURATION_FRACTION = 0.1: beyond it the stroke limit, not the law, sets the force
#    for a tenth of the time.  Measured: the default rig's two-sensor loops run at
#    0.03-0.065 (seeds 9..13), one sensor at 0.01-0.06; loops that lose stability on the
#    rigs of issue 23's box at 0.10-0.97 (docs/identifier.md).
#  * the onset: the start of the first ONSET_SPAN_S stretch in which more than half of
#    the WINDOW_S windows are bad (spool saturated more than WINDOW_SATURATION of the
#    window, |F_m| > F_max, a fault or a value that is not finite): a rough patch of
#    road is one bad window, a loop that has lost stability stays bad.
WINDOW_S = 0.25
ONSET_SPAN_S = 5.0
WINDOW_SATURATION = 0.2
Z1_FRACTION = 0.5
SATURATION_FRACTION = 0.1
SATURATED = 0.999          # |x_sp| >= SATURATED x_sp_max counts as at the limit


class HealthMeter:
    """The health of one run, from its samples fed in order, in chunks of any size
    (add); memory: a few numbers per 0.25 s window.  result() applies the rule."""

    def __init__(self, T: float, x_sp_max: float, F_max: float):
        self.T, self.x_lim, self.F_max = T, SATURATED * x_sp_max, F_max
        self.n_w = max(1, int(round(WINDOW_S / T)))
        self.k = 0                       # samples seen
        self.ss_z = self.ss_F = 0.0
        self.sat = 0
        self.w_sat: list[int] = []       # per window: saturated samples
        self.w_bad_other: list[bool] = []  # per window: |F_m| > F_max, a fault, not finite

    def add(self, z1, F_m, x_sp, fault=None) -> None:
        z1, F_m, x_sp = (np.asarray(v, float) for v in (z1, F_m, x_sp))
        m = len(z1)
        if not m:
            return
        sat = np.abs(x_sp) >= self.x_lim
        other = (np.abs(F_m) > self.F_max) | ~np.isfinite(F_m) | ~np.isfinite(z1)
        if fault is not None:
            other |= np.asarray(fault) != 0
        # numpy's pairwise sums: the same bits whatever the buffer's address
        self.ss_z += float(np.add.reduce(np.square(z1)))
        self.ss_F += float(np.add.reduce(np.square(F_m)))
        self.sat += int(np.count_nonzero(sat))
        w = (self.k + np.arange(m)) // self.n_w
        first = int(w[0])
        counts = np.bincount(w - first, weights=sat, minlength=int(w[-1]) - first + 1)
        bad = np.bincount(w - first, weights=other, minlength=int(w[-1]) - first + 1) > 0
        for j, (c, b) in enumerate(zip(counts, bad)):
            i = first + j
            if i < len(self.w_sat):
                self.w_sat[i] += int(c)
                self.w_bad_other[i] |= bool(b)
            else:
                self.w_sat.append(int(c))
                self.w_bad_other.append(bool(b))
        self.k += m

    def bad_windows(self) -> np.ndarray:
        """One flag per whole window (an unfinished last window is left out)."""
        k = self.k // self.n_w
        sat = np.asarray(self.w_sat[:k], float) / self.n_w
        return (sat > WINDOW_SATURATION) | np.asarray(self.w_bad_other[:k], bool)

    def onset_s(self) -> float | None:
        bad = self.bad_windows()
        span = int(round(ONSET_SPAN_S / WINDOW_S))
        i = next((i for i in range(len(bad) - span + 1) if np.mean(bad[i:i + span]) > 0.5), None)
        return None if i is None else i * WINDOW_S

    def result(self) -> dict:
        n = max(self.k, 1)
        rz, rf = math.sqrt(self.ss_z / n), math.sqrt(self.ss_F / n)
        ratio = rz / rf if rf > 0 else math.inf
        sat = self.sat / n
        onset = self.onset_s()
        finite = math.isfinite(rz) and math.isfinite(rf)
        why = [w for w, bad in (("instability onset", onset is not None),
                                (f"RMS z1 > {Z1_FRACTION:g} RMS F_m", not ratio <= Z1_FRACTION),
                                (f"spool at its limit > {SATURATION_FRACTION:g} of the samples",
                                 sat > SATURATION_FRACTION), ("not finite", not finite)) if bad]
        return {"healthy": not why, "unhealthy_because": why, "onset_s": onset,
                "rms_z1_over_rms_F_m": ratio if finite else None, "saturated_fraction": sat,
                "rms_z1_N": rz}


HEALTH_RULE = (f"healthy: no instability onset (the first {ONSET_SPAN_S:g} s with more than half of the "
               f"{WINDOW_S:g} s windows bad: spool at its limit > {WINDOW_SATURATION:g} of the window, "
               f"|F_m| > F_max, a fault or a value not finite), RMS z1 <= {Z1_FRACTION:g} RMS F_m and the "
               f"spool at its limit on <= {SATURATION_FRACTION:g} of the samples")


def health(z1, F_m, x_sp, T: float, x_sp_max: float, F_max: float, fault=None) -> dict:
    """The health rule on a whole run's samples (HealthMeter fed once)."""
    h = HealthMeter(T, x_sp_max, F_max)
    h.add(z1, F_m, x_sp, fault)
    return h.result()
