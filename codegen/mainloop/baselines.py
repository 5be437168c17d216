"""Baselines of Section 4.2, as linear systems from the road velocity x_r'.

- passive: the rig's suspension with the damping ratio raised from 12 % to 35 %.
  Damping ratio = sprung-mass ratio zeta = c_s / (2 sqrt(k_s m_s)) (Table I gives
  535 / (2 sqrt(17756 * 285)) = 0.119, the paper's "12 %"), so c_s = 2 zeta sqrt(k_s m_s).
- ideal force loop: F_a / F_d = w / (s + w), w = 2 pi f_ideal (10 Hz), under the
  main-loop command F_d = -K X; the reference the paper's LQ-ARC is measured against.

Outputs of both: [x_c'', x_r - x_w] (ride comfort, handling), the two transfer
functions of Figures 9 and 10.
"""
from __future__ import annotations

import math

import control
import numpy as np

from ..config import Config
from ..models import suspension

OUTPUTS = ("x_c''", "x_r - x_w")


def damping_ratio(p) -> float:
    """zeta = c_s / (2 sqrt(k_s m_s))."""
    return p["c_s"] / (2.0 * math.sqrt(p["k_s"] * p["m_s"]))


def passive_c_s(p, zeta: float) -> float:
    """c_s that gives the sprung-mass damping ratio zeta."""
    return 2.0 * zeta * math.sqrt(p["k_s"] * p["m_s"])


def _perf_rows(lin):
    i_acc = suspension.OUTPUTS.index("x_c''")
    e = np.eye(lin["A"].shape[0])[suspension.STATE.index("x_r - x_w")]
    C = np.vstack([lin["C"][i_acc], e])
    D = np.array([[lin["D"][i_acc, 0]], [0.0]])
    E = np.array([[lin["E"][i_acc, 0]], [0.0]])
    return C, D, E


def passive(cfg: Config, zeta: float | None = None) -> control.StateSpace:
    """The passive suspension (F_a = 0) with c_s set for zeta (default [mainloop] zeta_passive)."""
    p = dict(cfg["suspension"])
    p["c_s"] = passive_c_s(p, cfg["mainloop"]["zeta_passive"] if zeta is None else zeta)
    lin = suspension.linear_matrices(p)
    C, _, E = _perf_rows(lin)
    return control.ss(lin["A"], lin["G"], C, E, inputs=["xr_dot"], outputs=list(OUTPUTS))


def ideal_force_loop(f_ideal: float) -> control.StateSpace:
    """F_a / F_d = w / (s + w), w = 2 pi f_ideal."""
    w = 2.0 * math.pi * f_ideal
    return control.ss([[-w]], [[w]], [[1.0]], [[0.0]], inputs=["F_d"], outputs=["F_a"])


def lq_ideal(cfg: Config, K, f_ideal: float | None = None) -> control.StateSpace:
    """Quarter car + ideal first-order force loop + F_d = -K X; state [X, F_a].

    f_ideal = inf gives the infinite-bandwidth loop the LQ design assumes (F_a = -K X)."""
    lin = suspension.linear_matrices(cfg["suspension"])
    A, B, G = lin["A"], lin["B"], lin["G"]
    K = np.atleast_2d(np.asarray(K, dtype=float))
    C, D, E = _perf_rows(lin)
    f = cfg["mainloop"]["f_ideal"] if f_ideal is None else f_ideal
    if math.isinf(f):
        return control.ss(A - B @ K, G, C - D @ K, E, inputs=["xr_dot"], outputs=list(OUTPUTS))
    w = 2.0 * math.pi * f
    Aa = np.block([[A, B], [-w * K, -w * np.ones((1, 1))]])
    Ga = np.vstack([G, [[0.0]]])
    Ca = np.hstack([C, D])
    return control.ss(Aa, Ga, Ca, E, inputs=["xr_dot"], outputs=list(OUTPUTS))
