"""The linear quarter car of Eq. (3): passive and LQ-with-ideal-force-loop baselines.

Both are linear by construction (the paper simulates them too): their transfer
functions are exact, and their time responses are computed by the exact
zero-order-hold discretisation, mode by mode.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm
from scipy.signal import lfilter

from ..mainloop.baselines import passive_c_s
from ..models import suspension

OUTPUTS = ("acc_c", "tyre", "stroke", "F")


@dataclass(frozen=True)
class LinearSystem:
    """x' = A x + G r, y = C x + E r, with r = x_r' (road velocity); outputs OUTPUTS."""
    name: str
    A: np.ndarray
    G: np.ndarray
    C: np.ndarray
    E: np.ndarray

    def frequency_response(self, f) -> dict[str, np.ndarray]:
        """Complex y/r at frequencies f (Hz)."""
        f = np.atleast_1d(np.asarray(f, float))
        n = self.A.shape[0]
        H = np.array([self.C @ np.linalg.solve(2j * np.pi * fi * np.eye(n) - self.A, self.G) + self.E
                      for fi in f])[:, :, 0]
        return {name: H[:, i] for i, name in enumerate(OUTPUTS)}

    def simulate(self, r: np.ndarray, T: float) -> dict[str, np.ndarray]:
        """Response from rest to r held over each sample (exact ZOH), mode by mode."""
        n = self.A.shape[0]
        M = expm(np.block([[self.A, self.G], [np.zeros((1, n + 1))]]) * T)
        Ad, Gd = M[:n, :n], M[:n, n:]
        lam, V = np.linalg.eig(Ad)
        b = np.linalg.solve(V, Gd)[:, 0]
        r = np.asarray(r, float)
        # z_{k+1} = lam z_k + b r_k; x_k = V z_k (x_0 = 0)
        Z = np.array([lfilter([0.0, b[i]], [1.0, -lam[i]], r.astype(complex)) for i in range(n)])
        X = np.real(V @ Z)
        Y = self.C @ X + self.E @ r[None, :]
        return {name: Y[i] for i, name in enumerate(OUTPUTS)}


def _output_rows(A, B, G):
    """Rows of (C, E) for OUTPUTS, state of the quarter car first."""
    n = A.shape[0]
    e = np.zeros((4, n))
    e[1, 0] = 1.0       # tyre = x_r - x_w
    e[2, 2] = 1.0       # stroke = x_w - x_c
    return e, np.zeros((4, 1))


def passive(cfg_suspension, zeta: float | None) -> LinearSystem:
    """The passive quarter car (F = 0); zeta: body damping ratio of Section 4.2 (35%),
    None for the rig's own c_s."""
    p = dict(cfg_suspension)
    if zeta is not None:
        p["c_s"] = passive_c_s(p, zeta)
    m = suspension.linear_matrices(p)
    A, G = m["A"], m["G"]
    C, E = _output_rows(A, m["B"], G)
    C[0], E[0] = A[3], G[3]         # acc_c = x_c''
    return LinearSystem(f"passive (zeta={zeta})", A, G, C, E)


def lq_ideal(cfg_suspension, K, bandwidth_hz: float) -> LinearSystem:
    """The LQ main loop with an ideal first-order force loop of the given bandwidth:
    F' = wc (-K X - F), F acting on the suspension as in Eq. (1)-(2)."""
    m = suspension.linear_matrices(dict(cfg_suspension))
    A4, B4, G4 = m["A"], m["B"], m["G"]
    wc = 2 * math.pi * bandwidth_hz
    K = np.asarray(K, float).reshape(1, 4)
    A = np.block([[A4, B4], [-wc * K, -wc * np.ones((1, 1))]])
    G = np.vstack([G4, [[0.0]]])
    C, E = _output_rows(A, None, G)
    C[0] = A[3]
    E[0] = G[3]
    C[3, 4] = 1.0                   # F
    return LinearSystem(f"LQ-ideal ({bandwidth_hz:g} Hz force loop)", A, G, C, E)


def lqg_ideal(cfg_suspension, K, L, bandwidth_hz: float) -> LinearSystem:
    """The LQG main loop (continuous observer gain L on Y = [x_w - x_c, x_w'', x_c''],
    the force known to it) with the same ideal force loop: F' = wc (-K X_hat - F).
    Linear and noise-free: what the observer alone does to the ride (C5's baseline)."""
    m = suspension.linear_matrices(dict(cfg_suspension))
    A4, B4, G4, C4, D4, E4 = m["A"], m["B"], m["G"], m["C"], m["D"], m["E"]
    wc = 2 * math.pi * bandwidth_hz
    K = np.asarray(K, float).reshape(1, 4)
    L = np.asarray(L, float).reshape(4, 3)
    Z, z = np.zeros((4, 4)), np.zeros((1, 4))
    # z = [X, X_hat, F]; X_hat' = A X_hat + B F + L (Y - C X_hat - D F), Y = C X + D F + E r
    A = np.block([[A4, Z, B4], [L @ C4, A4 - L @ C4, B4], [z, -wc * K, -wc * np.ones((1, 1))]])
    G = np.vstack([G4, L @ E4, [[0.0]]])
    C, E = _output_rows(A, None, G)
    C[0], E[0] = A[3], G[3]         # acc_c = x_c''
    C[3, 8] = 1.0                   # F
    return LinearSystem(f"LQG-ideal ({bandwidth_hz:g} Hz force loop)", A, G, C, E)


def first_order(f, bandwidth_hz: float = 10.0) -> np.ndarray:
    """The ideal force loop F/F_d = 1 / (1 + j f / f_c)."""
    return 1.0 / (1.0 + 1j * np.asarray(f, float) / bandwidth_hz)


def first_order_response(u: np.ndarray, T: float, bandwidth_hz: float = 10.0) -> np.ndarray:
    """Time response of the ideal force loop (exact for u held over a sample)."""
    e = math.exp(-2 * math.pi * bandwidth_hz * T)
    return lfilter([0.0, 1 - e], [1, -e], np.asarray(u, float))
