"""Baselines of Section 4.2, as linear systems from the road velocity x_r'.

- passive: the rig's suspension with the damping ratio raised from 12 % to 35 %.
  Damping ratio = sprung-mass ratio zeta = c_s / (2 sqrt(k_s m_s)) (Table I gives
  535 / (2 sqrt(17756 * 285)) = 0.119, the paper's "12 %"), so c_s = 2 zeta sqrt(k_s m_s).
- LQ-ideal: the ideal force loop F' = w (F_d - F), w = 2 pi f_ideal (10 Hz), under the
  main-loop command F_d = -K X; the reference the paper's LQ-ARC is measured against.
- LQG-ideal: the same with F_d = -K X_hat from the continuous observer.

Outputs of all: OUTPUTS = [x_c'', x_r - x_w, x_w - x_c, F] (ride comfort, handling,
stroke, force); the first two are the transfer functions of Figures 9 and 10.
This is the one place that builds them (design report, experiments, tests).
"""
from __future__ import annotations

import math

import numpy as np

from ..config import Config
from ..linear import LinearSystem
from ..models import suspension

OUTPUTS = ("acc_c", "tyre", "stroke", "F")


def damping_ratio(p) -> float:
    """zeta = c_s / (2 sqrt(k_s m_s))."""
    return p["c_s"] / (2.0 * math.sqrt(p["k_s"] * p["m_s"]))


def passive_c_s(p, zeta: float) -> float:
    """c_s that gives the sprung-mass damping ratio zeta."""
    return 2.0 * zeta * math.sqrt(p["k_s"] * p["m_s"])


def _system(A, G, i_F: int | None, name: str) -> LinearSystem:
    """Outputs OUTPUTS of a state that starts with the quarter car's X (suspension.STATE)."""
    n = A.shape[0]
    C, D = np.zeros((4, n)), np.zeros((4, 1))
    C[0], D[0] = A[3], G[3]         # acc_c = x_c'' = d/dt of the state x_c'
    C[1, suspension.STATE.index("x_r - x_w")] = 1.0
    C[2, suspension.STATE.index("x_w - x_c")] = 1.0
    if i_F is not None:
        C[3, i_F] = 1.0
    return LinearSystem(A, G, C, D, OUTPUTS, name)


def _f_ideal(cfg: Config, f_ideal: float | None) -> float:
    return cfg["mainloop"]["f_ideal"] if f_ideal is None else f_ideal


def passive(cfg: Config, zeta: float | None = None) -> LinearSystem:
    """The passive suspension (F = 0) with c_s set for zeta (default [mainloop] zeta_passive)."""
    p = dict(cfg["suspension"])
    zeta = cfg["mainloop"]["zeta_passive"] if zeta is None else zeta
    p["c_s"] = passive_c_s(p, zeta)
    m = suspension.linear_matrices(p)
    return _system(m["A"], m["G"], None, f"passive (zeta={zeta})")


def lq_ideal(cfg: Config, K, f_ideal: float | None = None) -> LinearSystem:
    """Quarter car + ideal first-order force loop + F_d = -K X; state [X, F].

    f_ideal = inf gives the infinite-bandwidth loop the LQ design assumes (F = -K X)."""
    m = suspension.linear_matrices(dict(cfg["suspension"]))
    A4, B4, G4 = m["A"], m["B"], m["G"]
    K = np.asarray(K, float).reshape(1, 4)
    f = _f_ideal(cfg, f_ideal)
    if math.isinf(f):
        s = _system(A4 - B4 @ K, G4, None, "LQ-ideal (infinite bandwidth)")
        C = s.C.copy()
        C[3] = -K[0]
        return LinearSystem(s.A, s.B, C, s.D, OUTPUTS, s.name)
    w = 2 * math.pi * f
    A = np.block([[A4, B4], [-w * K, -w * np.ones((1, 1))]])
    G = np.vstack([G4, [[0.0]]])
    return _system(A, G, 4, f"LQ-ideal ({f:g} Hz force loop)")


def lqg_ideal(cfg: Config, K, L, f_ideal: float | None = None) -> LinearSystem:
    """The LQG main loop (continuous observer gain L on Y = [x_w - x_c, x_w'', x_c''],
    the force known to it) with the same ideal force loop: F' = w (-K X_hat - F).
    Linear and noise-free: what the observer alone does to the ride (C5's baseline)."""
    m = suspension.linear_matrices(dict(cfg["suspension"]))
    A4, B4, G4, C4, E4 = m["A"], m["B"], m["G"], m["C"], m["E"]
    f = _f_ideal(cfg, f_ideal)
    w = 2 * math.pi * f
    K = np.asarray(K, float).reshape(1, 4)
    L = np.asarray(L, float).reshape(4, 3)
    Z, z = np.zeros((4, 4)), np.zeros((1, 4))
    # z = [X, X_hat, F]; X_hat' = A X_hat + B F + L (Y - C X_hat - D F), Y = C X + D F + E r
    A = np.block([[A4, Z, B4], [L @ C4, A4 - L @ C4, B4], [z, -w * K, -w * np.ones((1, 1))]])
    G = np.vstack([G4, L @ E4, [[0.0]]])
    return _system(A, G, 8, f"LQG-ideal ({f:g} Hz force loop)")
