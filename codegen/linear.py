"""Linear time-invariant systems on numpy / scipy: the one place for poles, frequency
responses, exact zero-order-hold sampling and the ideal first-order force loop.

The baselines built on it live in codegen.mainloop.baselines; python-control is not
needed at run time (the tests use it as an independent cross-check of the designs).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import expm


@dataclass(frozen=True)
class LinearSystem:
    """x' = A x + B u, y = C x + D u; outputs named by `outputs` (rows of C)."""
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    outputs: tuple[str, ...]
    name: str = ""

    def poles(self) -> np.ndarray:
        return np.linalg.eigvals(self.A)

    def frequency_response(self, f) -> dict[str, np.ndarray]:
        """Complex y/u of the (first) input at frequencies f (Hz), by output name."""
        f = np.atleast_1d(np.asarray(f, float))
        n = self.A.shape[0]
        H = np.array([self.C @ np.linalg.solve(2j * np.pi * fi * np.eye(n) - self.A, self.B) + self.D
                      for fi in f])[:, :, 0]
        return {name: H[:, i] for i, name in enumerate(self.outputs)}

    def zoh(self, T: float) -> tuple[np.ndarray, np.ndarray]:
        """(Phi, Gam) of the exact discretisation for u held over each sample of T."""
        n, m = self.B.shape
        M = expm(np.block([[self.A, self.B], [np.zeros((m, n + m))]]) * T)
        return M[:n, :n], M[:n, n:]

    def simulate(self, r: np.ndarray, T: float) -> dict[str, np.ndarray]:
        """Response from rest to a single input r held over each sample (exact ZOH),
        mode by mode (the modes of a stiff system are not mixed by the recursion)."""
        from scipy.signal import lfilter     # 1 s of imports: only here, not on every command
        n = self.A.shape[0]
        Ad, Gd = self.zoh(T)
        lam, V = np.linalg.eig(Ad)
        b = np.linalg.solve(V, Gd)[:, 0]
        r = np.asarray(r, float)
        # z_{k+1} = lam z_k + b r_k; x_k = V z_k (x_0 = 0)
        Z = np.array([lfilter([0.0, b[i]], [1.0, -lam[i]], r.astype(complex)) for i in range(n)])
        X = np.real(V @ Z)
        Y = self.C @ X + self.D @ r[None, :]
        return {name: Y[i] for i, name in enumerate(self.outputs)}


# --- the ideal first-order loop w / (s + w), w = 2 pi f_c ----------------------------
def first_order(f, f_c: float) -> np.ndarray:
    """Its frequency response 1 / (1 + j f / f_c) at f (Hz)."""
    return 1.0 / (1.0 + 1j * np.asarray(f, float) / f_c)


def first_order_response(u: np.ndarray, T: float, f_c: float, delay: bool = True) -> np.ndarray:
    """Its exact response to u held over each sample of T: x_{k+1} = e x_k + (1 - e) u_k,
    e = exp(-w T).  delay=True returns x_k (the state when u_k is applied), False x_{k+1}."""
    from scipy.signal import lfilter
    e = math.exp(-2 * math.pi * f_c * T)
    return lfilter([0.0, 1 - e] if delay else [1 - e], [1, -e], np.asarray(u, float))
