"""Ride comfort after ISO 2631-1:1997: frequency-weighted RMS accelerations.

The weightings are the standard's Annex A realisations, with the parameters as ISO
8041 tabulates them (f in Hz; an infinite frequency drops its factor):

    weighting  f1    f2    f3    f4    Q4    f5    Q5    f6    Q6    use
    Wk         0.4   100   12.5  12.5  0.63  2.37  0.91  3.35  0.91  vertical (z), seated
    We         0.4   100   1     1     0.63  inf   -     inf   -     rotational (roll, pitch, yaw)

each the product of a band limitation (high pass f1 and low pass f2, Butterworth,
Q = 1/sqrt 2), an acceleration-velocity transition (1 + s/w3) / (1 + s/(Q4 w4) +
s^2/w4^2) and an upward step (s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2), gain 1.

Comfort (clause 8, seated, the seat surface): the vibration total value combines the
weighted RMS values with the multiplying factors k: z 1.0 (m/s^2), roll 0.63 m/rad
and pitch 0.40 m/rad (rad/s^2 times m/rad), a_v = sqrt(sum (k a_w)^2).  Here the
accelerations are the car body's at its centre of gravity: no seat, no cushion.

The one implementation of the weightings: the quarter car's ride (experiments.metrics,
the study kernel) and the car's comfort (codegen/car/metrics.py) both use it.
"""
from __future__ import annotations

import math

import numpy as np

INF = math.inf
WEIGHTINGS = {
    "Wk": dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, Q4=0.63, f5=2.37, Q5=0.91, f6=3.35, Q6=0.91),
    "We": dict(f1=0.4, f2=100.0, f3=1.0, f4=1.0, Q4=0.63, f5=INF, Q5=1.0, f6=INF, Q6=1.0),
}
Q_BAND = 1 / math.sqrt(2)
# The seat surface's multiplying factors for comfort (ISO 2631-1, clause 8).
SEAT_FACTORS = {"z": 1.0, "roll": 0.63, "pitch": 0.40}
AXIS_WEIGHTING = {"z": "Wk", "roll": "We", "pitch": "We"}


def analog(name: str) -> tuple[np.ndarray, np.ndarray]:
    """(b, a) of the weighting as polynomials in s (highest power first)."""
    p = WEIGHTINGS[name]
    w = {k: 2 * math.pi * p[k] for k in ("f1", "f2", "f3", "f4", "f5", "f6")}
    parts = [([1.0, 0.0, 0.0], [1.0, w["f1"] / Q_BAND, w["f1"] ** 2]),          # high pass
             ([w["f2"] ** 2], [1.0, w["f2"] / Q_BAND, w["f2"] ** 2])]           # low pass
    if math.isfinite(w["f4"]):                                                    # a-v transition
        num = [1 / w["f3"], 1.0] if math.isfinite(w["f3"]) else [1.0]
        parts.append((num, [1 / w["f4"] ** 2, 1 / (p["Q4"] * w["f4"]), 1.0]))
    if math.isfinite(w["f5"]):                                                    # upward step
        parts.append(([1.0, w["f5"] / p["Q5"], w["f5"] ** 2], [1.0, w["f6"] / p["Q6"], w["f6"] ** 2]))
    b, a = np.array([1.0]), np.array([1.0])
    for pb, pa in parts:
        b, a = np.polymul(b, pb), np.polymul(a, pa)
    return b, a


def gain(name: str, f) -> np.ndarray:
    """|W(j 2 pi f)| at the frequencies f (Hz)."""
    b, a = analog(name)
    s = 2j * np.pi * np.asarray(f, float)
    return np.abs(np.polyval(b, s) / np.polyval(a, s))


def sos(name: str, T: float) -> np.ndarray:
    """The weighting sampled at period T (bilinear transform), second-order sections.
    Frequency warping moves the response at f by about (pi f T)^2 / 3 in frequency, so
    the gain by at most (pi f T)^2 relative: 2.5e-3 at 80 Hz, 6e-6 at 4 Hz at 5 kHz
    (tests/test_comfort.py)."""
    from scipy import signal
    b, a = analog(name)
    z, p, k = signal.tf2zpk(b, a)
    zd, pd, kd = signal.bilinear_zpk(z, p, k, 1.0 / T)
    return signal.zpk2sos(zd, pd, kd)


class Weighted:
    """A weighting run over a record chunk by chunk (the filter state carried): the
    sum of squares of the weighted signal from sample `skip` on."""

    def __init__(self, name: str, T: float, skip: int = 0):
        self.sos = sos(name, T)
        self.zi = np.zeros((len(self.sos), 2))
        self.skip, self.k, self.ss, self.m = skip, 0, 0.0, 0

    def add(self, x: np.ndarray) -> None:
        from scipy.signal import sosfilt
        y, self.zi = sosfilt(self.sos, np.asarray(x, float), zi=self.zi)
        w0 = max(self.skip - self.k, 0)
        if w0 < len(y):
            self.ss += float(np.add.reduce(np.square(y[w0:])))
            self.m += len(y) - w0
        self.k += len(y)

    def rms(self) -> float:
        return math.sqrt(self.ss / self.m) if self.m else float("nan")


def weighted_rms(name: str, x: np.ndarray, T: float, skip: int = 0) -> float:
    w = Weighted(name, T, skip)
    w.add(x)
    return w.rms()


def total_value(a_w: dict[str, float]) -> float:
    """a_v = sqrt(sum over the axes of (k a_w)^2), a_w by axis ("z", "roll", "pitch")."""
    return math.sqrt(sum((SEAT_FACTORS[axis] * v) ** 2 for axis, v in a_w.items()))
