"""The rig's exogenous signals, for the experiments and the studies alike: roads
(ISO 8608, the paper's filtered white noise, long records chunk by chunk), the
disturbance on F_a' and sensor noise at the nominal levels of codegen.spec.EXOGENOUS.

Conventions: one-sided power spectral densities (a signal's variance is the
integral of its PSD over 0..fs/2), SI units, samples at a fixed period T.
"""
from __future__ import annotations

import functools
import math
from typing import Callable

import numpy as np

from .spec import SENSOR_NOISE, noise_std


# --- roads --------------------------------------------------------------------------
# ISO 8608 road classes: displacement PSD G_d(n0) at n0 = 0.1 cycle/m (geometric
# mean of each class), waviness w = 2.
ISO8608_GD0 = {"A": 16e-6, "B": 64e-6, "C": 256e-6, "D": 1024e-6, "E": 4096e-6,
               "F": 16384e-6, "G": 65536e-6, "H": 262144e-6}
ISO8608_N0 = 0.1          # cycle/m
ISO8608_BAND = (0.011, 2.83)   # cycle/m, the spatial band the standard classifies


def iso8608_velocity_psd(road_class: str = "C", speed: float = 20.0) -> float:
    """One-sided PSD of the road velocity x_r' in the time domain, (m/s)^2/Hz.

    G_d(n) = G_d(n0) (n/n0)^-2 in space; at speed V, x_r(t) has the temporal PSD
    G_d(f/V)/V and x_r' = (2 pi f)^2 times that: 4 pi^2 G_d(n0) n0^2 V, white.
    """
    return 4 * np.pi ** 2 * ISO8608_GD0[road_class] * ISO8608_N0 ** 2 * speed


def spectral_synthesis(psd: Callable[[np.ndarray], np.ndarray], n: int, T: float,
                       rng: np.random.Generator) -> np.ndarray:
    """A real signal of n samples whose one-sided PSD is psd(f): each FFT bin gets
    amplitude sqrt(2 psd df) and a uniform random phase."""
    return np.fft.irfft(_phasors(psd, n, T, rng), n)


def _phasors(psd: Callable[[np.ndarray], np.ndarray], n: int, T: float,
             rng: np.random.Generator) -> np.ndarray:
    """spectral_synthesis's rfft bins: amplitude sqrt(2 psd df), uniform random phase."""
    f = np.fft.rfftfreq(n, T)
    df = 1.0 / (n * T)
    amp = np.sqrt(2 * psd(f) * df)
    amp[0] = 0.0
    if n % 2 == 0:
        amp[-1] = 0.0
    phase = rng.random(f.size)
    X = np.zeros(f.size, dtype=complex)
    on = np.flatnonzero(amp)          # a band-limited PSD: the phasor only where it counts
    X[on] = 0.5 * n * amp[on] * np.exp(2j * np.pi * phase[on])
    return X


def iso8608_velocity(duration: float, T: float, road_class: str = "C", speed: float = 20.0,
                     seed: int = 0, band: tuple[float, float] = ISO8608_BAND) -> np.ndarray:
    """Road velocity record x_r'(t) of an ISO 8608 road driven at `speed` (m/s):
    white at iso8608_velocity_psd within the standard's spatial band times the speed
    (0.22-57 Hz at 20 m/s), zero outside it."""
    n = int(round(duration / T))
    level = iso8608_velocity_psd(road_class, speed)
    lo, hi = band[0] * speed, band[1] * speed
    return spectral_synthesis(lambda f: np.where((f >= lo) & (f <= hi), level, 0.0), n, T,
                              np.random.default_rng(seed))


def iso8608_band(road_class: str, speed: float, band: tuple[float, float] = ISO8608_BAND):
    """The ISO 8608 road velocity's PSD as a function of f (Hz): white at
    iso8608_velocity_psd within the spatial band times the speed, zero outside."""
    level = iso8608_velocity_psd(road_class, speed)
    lo, hi = band[0] * speed, band[1] * speed
    return lambda f: np.where((f >= lo) & (f <= hi), level, 0.0)


# --- the four wheels of a car --------------------------------------------------------
# Two tracks (left, right), each an ISO 8608 road; the rear wheels run on the front
# wheels' track wheelbase / speed later.  Coherence model (stated, not from ISO 8608,
# which classifies one track): each frequency bin of the right track is c times the
# left's plus sqrt(1 - c^2) times an independent track's (same PSD), so both tracks
# have the class's PSD (in expectation) and their correlation coefficient per
# frequency is c: c = 0 independent tracks (the default, conservative: it excites
# roll the most), c = 1 one track under both wheels.
def car_roads(duration: float, T: float, road_class: str = "C", speed: float = 20.0,
              wheelbase: float = 2.7, coherence: float = 0.0, seed: int = 0,
              band: tuple[float, float] = ISO8608_BAND) -> dict[str, np.ndarray]:
    """Road velocity records under the wheels fl, fr, rl, rr (see above).  The rear
    delay is a phase shift of every bin (exact for the record, which is periodic:
    the rear's first wheelbase / speed seconds are the end of the front's record)."""
    if not 0.0 <= coherence <= 1.0:
        raise ValueError(f"coherence must lie in [0, 1], got {coherence!r}")
    n = int(round(duration / T))
    rng = np.random.default_rng(seed)
    psd = iso8608_band(road_class, speed, band)
    left = _phasors(psd, n, T, rng)
    other = _phasors(psd, n, T, rng)
    right = coherence * left + math.sqrt(1.0 - coherence * coherence) * other
    delay = np.exp(-2j * np.pi * np.fft.rfftfreq(n, T) * (wheelbase / speed))
    return {"fl": np.fft.irfft(left, n), "fr": np.fft.irfft(right, n),
            "rl": np.fft.irfft(left * delay, n), "rr": np.fft.irfft(right * delay, n)}


# Long records chunk by chunk (the study kernel's road past its FFT limit): white
# Gaussian noise through a Butterworth band-pass, the filter state carried from one
# chunk to the next and drawn at the start from the filter's stationary distribution,
# so the record is stationary from its first sample and no chunk holds more than itself.
BANDPASS_ORDER = 4        # per edge: an 8th-order band-pass, 4 second-order sections


def bandpass_sos(lo: float, hi: float, T: float, order: int = BANDPASS_ORDER) -> np.ndarray:
    """Butterworth band-pass lo..hi Hz (-3 dB at both edges), second-order sections."""
    from scipy.signal import butter
    return butter(order, [lo, hi], btype="bandpass", fs=1.0 / T, output="sos")


def _sos_state_space(sos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) of the cascade's state as scipy.signal.sosfilt keeps it (its zi, direct
    form II transposed per section, flattened): z[k+1] = A z[k] + B w[k]."""
    S = len(sos)
    A, B = np.zeros((2 * S, 2 * S)), np.zeros(2 * S)
    cu, du = np.zeros(2 * S), 1.0                      # the section's input u = cu.z + du w
    for s, (b0, b1, b2, _a0, a1, a2) in enumerate(sos):
        i1, i2 = 2 * s, 2 * s + 1
        e1 = np.zeros(2 * S)
        e1[i1] = 1.0
        cy, dy = b0 * cu + e1, b0 * du                 # y = b0 u + z1
        A[i1] = b1 * cu - a1 * cy
        A[i1, i2] += 1.0                               # z1' = b1 u - a1 y + z2
        B[i1] = b1 * du - a1 * dy
        A[i2] = b2 * cu - a2 * cy                      # z2' = b2 u - a2 y
        B[i2] = b2 * du - a2 * dy
        cu, du = cy, dy
    return A, B


def stationary_state_root(sos: np.ndarray) -> np.ndarray:
    """R with R R^T the covariance of the cascade's state for unit white input."""
    from scipy.linalg import solve_discrete_lyapunov
    A, B = _sos_state_space(sos)
    P = solve_discrete_lyapunov(A, np.outer(B, B))
    w, V = np.linalg.eigh(0.5 * (P + P.T))
    return V * np.sqrt(np.clip(w, 0.0, None))


class BandWhite:
    """A stationary band-limited white signal, one-sided PSD `level` inside lo..hi Hz
    (times the band-pass's |H|^2), drawn chunk by chunk: next(m) continues it."""

    def __init__(self, level: float, lo: float, hi: float, T: float, rng: np.random.Generator,
                 order: int = BANDPASS_ORDER):
        self.sos, root = _band(lo, hi, T, order)
        self.sigma = math.sqrt(level / (2 * T))           # white: one-sided PSD 2 sigma^2 T
        self.rng = rng
        self.zi = (self.sigma * (root @ rng.standard_normal(root.shape[1]))).reshape(len(self.sos), 2)

    def next(self, m: int) -> np.ndarray:
        from scipy.signal import sosfilt
        w = self.rng.standard_normal(m)
        w *= self.sigma
        y, self.zi = sosfilt(self.sos, w, zi=self.zi)
        return y


@functools.lru_cache(maxsize=8)
def _band(lo: float, hi: float, T: float, order: int) -> tuple[np.ndarray, np.ndarray]:
    """(sos, stationary state root) of a band: the same for every case of a study."""
    sos = bandpass_sos(lo, hi, T, order)
    return sos, stationary_state_root(sos)


def lowpass_mean_gain2(fc: float, band: tuple[float, float] = (1.0, 10.0)) -> float:
    """Mean over band (linear in f) of |1 / (1 + j f/fc)|^2."""
    a, b = band
    return fc * (math.atan(b / fc) - math.atan(a / fc)) / (b - a)


def paper_road_velocity(duration: float, T: float, cutoff: float = 10.0,
                        level: float | None = None, seed: int = 0,
                        band: tuple[float, float] = (1.0, 10.0)) -> np.ndarray:
    """The road of Section 4.3: Gaussian white noise through a first-order low-pass
    (cut-off 10 Hz), read as the road velocity x_r'.

    Power: the paper sets it so that the PSD "around 1-10 Hz is close to that of a
    medium-roughness highway".  We take the medium-roughness highway to be ISO 8608
    class C at 20 m/s (white road velocity, iso8608_velocity_psd) and scale the white
    noise so that the mean of the filtered PSD over 1-10 Hz equals that level
    (the PSD at DC is then 1/0.762 of it, +1.2 dB, and -1.8 dB at 10 Hz).
    """
    if level is None:
        level = iso8608_velocity_psd("C", 20.0)
    n = int(round(duration / T))
    dc = level / lowpass_mean_gain2(cutoff, band)      # one-sided PSD at DC
    sigma = math.sqrt(dc / (2 * T))                     # white: PSD = 2 sigma^2 T
    w = np.random.default_rng(seed).standard_normal(n) * sigma
    # Exact discretisation of x' = wc (w - x) with w held over a sample.
    from .linear import first_order_response
    return first_order_response(w, T, cutoff, delay=False)


def psd(x: np.ndarray, T: float, nperseg: int = 2 ** 14) -> tuple[np.ndarray, np.ndarray]:
    """One-sided Welch PSD (Hann window)."""
    from scipy.signal import welch
    return welch(x, fs=1.0 / T, nperseg=min(nperseg, len(x)))


# --- disturbance --------------------------------------------------------------------
# Disturbance on F_a' (N/s): small and unmodelled, within A.1's bound d_M = 50 N/s.
DISTURBANCE = ((30.0, 1.3), (20.0, 4.7))     # (amplitude N/s, frequency Hz)


def disturbance(t: np.ndarray) -> np.ndarray:
    return sum(a * np.sin(2 * np.pi * f * t) for a, f in DISTURBANCE)


# --- sensor noise -------------------------------------------------------------------
def noise_for(exo_name: str, cfg=None) -> float | None:
    """The nominal noise std of an exogenous noise input (e.g. n_F, n_acc_c), None if
    it has none: codegen.spec.EXOGENOUS, the one table (R's from [mainloop] R of cfg,
    default the packaged configuration)."""
    return noise_std(exo_name, cfg)


def noise(exo_names, n: int, seed: int, scale: float = 1.0, cfg=None
          ) -> tuple[dict[str, np.ndarray], dict]:
    """White sensor noise for every exogenous noise input with a known std (the
    R-derived ones from cfg's [mainloop] R, default the packaged one), one generator
    drawn in the order of exo_names; returns (records, {noise input: std used or None})."""
    rng = np.random.default_rng(seed)
    out, used = {}, {}
    for en in exo_names:
        if en not in SENSOR_NOISE:
            continue
        s = noise_for(en, cfg)
        used[en] = s
        if s is not None:
            out[en] = scale * s * rng.standard_normal(n)
    return out, used
