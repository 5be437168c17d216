"""Correctly rounded main-loop constants: the numbers that go into generated/ must
not depend on the scipy or numpy version (their expm and Riccati solvers differ
in the last bits between releases).

Every constant is computed with mpmath at DPS = 50 significant digits from the
exact binary values of the double inputs, then rounded once to double:

* Riccati equations: Newton-Kleinman iteration (each step a Lyapunov equation,
  solved as a 16 x 16 linear system) started from scipy's solution, which only
  has to be stabilising; the iteration converges quadratically to the unique
  stabilising solution, so the start (and with it the scipy version) drops out.
* Zero-order hold: mpmath's expm of the augmented matrix at 50 digits.

tests/test_precise.py checks both against independent computations (the stable
invariant subspace of the Hamiltonian, a Taylor series with scaling and squaring).
"""
from __future__ import annotations

import functools

import mpmath as mp
import numpy as np

from ..memo import Memo

DPS = 50
TOL = mp.mpf(10) ** (-(DPS - 5))

# A 50-digit design takes about 0.3 s of mpmath; a process asks for the same one again
# and again (a study's probe builds its controllers for every varied value, most of
# which do not reach the main loop; lqg_marc and lqg_arc share one design).
_DESIGNS = Memo(64, "(function, exact bytes of the double inputs) -> correctly rounded constants")


def _key(a):
    if a is None:
        return None
    if isinstance(a, (int, float)):
        return ("scalar", float(a).hex())
    a = np.atleast_2d(np.asarray(a, dtype=float))
    return (a.shape, a.tobytes())


def _memoised(fn):
    """fn's results kept by the exact bits of its inputs (a pure function of them); each
    caller gets its own copies of the arrays."""
    @functools.wraps(fn)
    def wrapper(*args, **kw):
        key = (fn.__name__, *map(_key, args), *((k, _key(v)) for k, v in sorted(kw.items())))
        out = _DESIGNS.get(key, lambda: fn(*args, **kw))
        return tuple(o.copy() for o in out) if isinstance(out, tuple) else out.copy()
    return wrapper


def _mat(a) -> mp.matrix:
    a = np.atleast_2d(np.asarray(a, dtype=float))
    return mp.matrix([[mp.mpf(float(x)) for x in row] for row in a])


def _np(m: mp.matrix) -> np.ndarray:
    """Round each entry once to the nearest double."""
    return np.array([[float(m[i, j]) for j in range(m.cols)] for i in range(m.rows)])


def _lyap(M: mp.matrix, W: mp.matrix) -> mp.matrix:
    """X with M' X + X M + W = 0 (vec form: (I kron M' + M' kron I) vec X = -vec W)."""
    n = M.rows
    K = mp.zeros(n * n, n * n)
    for i in range(n):
        for j in range(n):
            row = i * n + j                       # X[i, j], row-major vec
            for k in range(n):
                K[row, k * n + j] += M[k, i]      # (M' X)[i, j] = sum_k M[k, i] X[k, j]
                K[row, i * n + k] += M[k, j]      # (X M)[i, j]  = sum_k X[i, k] M[k, j]
    w = mp.matrix([-W[i, j] for i in range(n) for j in range(n)])
    x = mp.lu_solve(K, w)
    return mp.matrix([[x[i * n + j] for j in range(n)] for i in range(n)])


@_memoised
def care(A, B, Q, R, N=None, P0=None) -> np.ndarray:
    """Stabilising solution of A'P + PA - (PB + N) R^-1 (B'P + N') + Q = 0, correctly
    rounded.  P0: a stabilising start (scipy's solution)."""
    with mp.workdps(DPS):
        return _np(_refined(A, B, Q, R, N, P0))


@_memoised
def lq_gain(A, B, Q, R, N, P0) -> tuple[np.ndarray, np.ndarray]:
    """(K, P) of the LQ problem, K = R^-1 (B'P + N'), both correctly rounded."""
    with mp.workdps(DPS):
        P = _refined(A, B, Q, R, N, P0)
        K = mp.inverse(_mat(R)) * (_mat(B).T * P + _mat(N).T)
        return _np(K), _np(P)


@_memoised
def kalman_gain(A, C, Qw, R, P0) -> tuple[np.ndarray, np.ndarray]:
    """(L, P) of the filter Riccati equation (dual pair A', C'), L = P C' R^-1."""
    with mp.workdps(DPS):
        P = _refined(np.asarray(A).T, np.asarray(C).T, Qw, R, None, P0)
        L = P * _mat(C).T * mp.inverse(_mat(R))
        return _np(L), _np(P)


def _refined(A, B, Q, R, N, P0) -> mp.matrix:
    """The Newton-Kleinman solution at DPS digits (not rounded)."""
    A_, B_, Q_, R_ = _mat(A), _mat(B), _mat(Q), _mat(R)
    N_ = mp.zeros(A_.rows, B_.cols) if N is None else _mat(N)
    Ri = mp.inverse(R_)
    Ab, Qb = A_ - B_ * Ri * N_.T, Q_ - N_ * Ri * N_.T
    P = _mat(P0)
    for _ in range(60):
        K = Ri * (B_.T * P)
        P_new = _lyap(Ab - B_ * K, Qb + K.T * R_ * K)
        P_new = (P_new + P_new.T) / 2
        done = mp.mnorm(P_new - P, 1) <= TOL * mp.mnorm(P_new, 1)
        P = P_new
        if done:
            return P
    raise ArithmeticError("Newton-Kleinman iteration did not converge")


@_memoised
def expm(M) -> np.ndarray:
    """expm of a double matrix, correctly rounded."""
    with mp.workdps(DPS):
        return _np(mp.expm(_mat(M)))


@_memoised
def zoh_observer(A, B, C, D, L, T: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(Phi, Gam_F, L_d) of the observer X' = (A - L C) X + (B - L D) F + L Y held over T:
    expm([[A_o T, B_o T], [0, 0]]) with A_o, B_o formed at DPS digits too (a BLAS
    product in double would differ between numpy builds)."""
    with mp.workdps(DPS):
        A_, B_, C_, D_, L_ = (_mat(m) for m in (A, B, C, D, L))
        T_ = mp.mpf(float(T))
        A_o, B_F = A_ - L_ * C_, B_ - L_ * D_
        n, m = A_.rows, 1 + L_.cols
        M = mp.zeros(n + m, n + m)
        for i in range(n):
            for j in range(n):
                M[i, j] = A_o[i, j] * T_
            M[i, n] = B_F[i, 0] * T_
            for j in range(L_.cols):
                M[i, n + 1 + j] = L_[i, j] * T_
        E = _np(mp.expm(M))
    return E[:n, :n], E[:n, n:n + 1], E[:n, n + 1:]
