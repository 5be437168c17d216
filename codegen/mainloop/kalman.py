"""LQG observer of Section 3.1: Kalman filter with the paper's Q and R, and the
sampled observer the generated code runs.

Model:  X' = A X + B F + w,   Y = C X + D F + v,   Y = [x_w - x_c, x_w'', x_c'']
with E[w w'] = Q delta, E[v v'] = R delta.  The paper gives Q as a 4 x 4 matrix
on the states, so the noise input matrix is G = I (process noise enters every
state directly); with that G the computed L reproduces the paper's L to its
printed digits.  F (the measured force) is a known input: it enters through B
and the feedthrough D.  The road velocity is not measured; its effect is what
Q stands for.

Sampled observer (what the C step computes), exact for inputs held over the
sample period T (zero-order hold), of the continuous observer

    X_hat' = (A - L C) X_hat + (B - L D) F + L Y,

    X_hat[k+1] = Phi X_hat[k] + Gam_F F[k] + L_d Y[k],
    Phi = expm((A - L C) T),  [Gam_F, L_d] = int_0^T expm((A - L C) s) ds [B - L D, L],

both from one matrix exponential of the augmented matrix, at 50 digits and
correctly rounded (precise.zoh_observer: no scipy version in the last bit).
This is exact for any stable A - L C; the paper's L has a pole near -1.0e4 rad/s,
|lambda T| ~ 2 at 5 kHz, where an Euler or innovation-held update would be unstable.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..config import Config
from . import checks, precise
from .checks import DesignError
from .lq import plant


@dataclass(frozen=True)
class Kalman:
    L: np.ndarray        # (4, 3) continuous gain
    P: np.ndarray        # error covariance (filter Riccati solution)
    poles: np.ndarray    # eig(A - L C)


def gain(A, C, Q, R, G=None) -> Kalman:
    """Continuous (Kalman-Bucy) gain L = P C' R^-1, with the well-posedness checks."""
    A, C, Q, R = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, C, Q, R))
    G = np.eye(A.shape[0]) if G is None else np.asarray(G, dtype=float)
    checks.symmetric_psd("Kalman Q (process noise covariance)", Q)
    checks.symmetric_pd("Kalman R (measurement noise covariance)", R)
    checks.detectable("Kalman pair (A, C)", A, C)
    checks.no_imaginary_axis_modes("Kalman pair (A, G Q^1/2)", A, G @ checks.sqrt_psd(Q),
                                   "noise-free")
    try:
        # The filter Riccati equation is the control one of the dual pair (A', C').
        P = scipy.linalg.solve_continuous_are(A.T, C.T, G @ Q @ G.T, R)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"Kalman Riccati equation: no stabilising solution ({exc})") from None
    L, P = precise.kalman_gain(A, C, G @ Q @ G.T, R, P)     # correctly rounded (precise.py)
    return Kalman(L=L, P=P, poles=np.linalg.eigvals(A - L @ C))


@dataclass(frozen=True)
class Sampled:
    Phi: np.ndarray      # (4, 4)
    Gam_F: np.ndarray    # (4, 1)
    L_d: np.ndarray      # (4, 3)


def discretise(A, B, C, D, L, T: float) -> Sampled:
    """Exact ZOH of the continuous observer with inputs [F, Y] held over T."""
    Phi, Gam_F, L_d = precise.zoh_observer(A, B, C, D, L, T)   # correctly rounded
    return Sampled(Phi=Phi, Gam_F=Gam_F, L_d=L_d)


def design(cfg: Config) -> dict:
    m = cfg["mainloop"]
    lin = plant(cfg)
    computed = gain(lin["A"], lin["C"], np.array(m["Q"]), np.array(m["R"]))
    L_pub = np.array(m["L"], dtype=float)
    used = L_pub if m["observer"] == "published" else computed.L
    T = cfg["sample"]["T"]
    sampled = discretise(lin["A"], lin["B"], lin["C"], lin["D"], used, T)
    return {"A": lin["A"], "C": lin["C"], "computed": computed, "L_published": L_pub,
            "poles_published": np.linalg.eigvals(lin["A"] - L_pub @ lin["C"]),
            "L": used, "choice": m["observer"], "T": T, "sampled": sampled,
            "poles_sampled": np.linalg.eigvals(sampled.Phi)}
