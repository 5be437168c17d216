"""Checks that make a Riccati problem well posed, with errors that name the matrix."""
from __future__ import annotations

import numpy as np

from ..config import ConfigError

# Relative tolerance of the symmetry / definiteness / rank tests.
TOL = 1e-10


class DesignError(ConfigError):
    """Weights or covariances that make a design ill posed; the CLI exits with 2.

    A ConfigError, because the matrices come from the configuration."""


def _symmetric(name: str, M: np.ndarray) -> tuple[np.ndarray, float]:
    """M square, finite and symmetric, else DesignError naming M; returns (M, scale)."""
    M = np.asarray(M, dtype=float)
    if M.ndim != 2 or M.shape[0] != M.shape[1]:
        raise DesignError(f"{name}: must be a square matrix, got shape {M.shape}")
    if not np.all(np.isfinite(M)):
        raise DesignError(f"{name}: must be finite")
    scale = max(float(np.max(np.abs(M), initial=0.0)), np.finfo(float).tiny)
    diff = np.abs(M - M.T)
    if float(np.max(diff, initial=0.0)) > TOL * scale:
        i, j = np.unravel_index(int(np.argmax(diff)), M.shape)
        raise DesignError(f"{name}: not symmetric ({name.split()[1] if ' ' in name else name}"
                          f"[{i}][{j}] = {M[i, j]:g} but [{j}][{i}] = {M[j, i]:g})")
    return M, scale


def symmetric_psd(name: str, M: np.ndarray) -> None:
    """M symmetric positive semidefinite, else DesignError naming M."""
    M, scale = _symmetric(name, M)
    lam = float(np.min(np.linalg.eigvalsh(M)))
    if lam < -TOL * scale:
        raise DesignError(f"{name}: not positive semidefinite (smallest eigenvalue {lam:.6g})")


def symmetric_pd(name: str, M: np.ndarray) -> None:
    """M symmetric positive definite, else DesignError naming M."""
    M, scale = _symmetric(name, M)
    lam = float(np.min(np.linalg.eigvalsh(M)))
    if lam <= TOL * scale:
        raise DesignError(f"{name}: not positive definite (smallest eigenvalue {lam:.6g}); "
                          "the Riccati equation needs its inverse")


def _uncontrollable(A: np.ndarray, B: np.ndarray, region) -> list[complex]:
    """Eigenvalues of A in `region` that B cannot move (PBH test: rank [A - lam I, B] < n)."""
    n = A.shape[0]
    scale = max(np.linalg.norm(A, 2), np.linalg.norm(B, 2), 1.0)
    bad = []
    for lam in np.linalg.eigvals(A):
        if not region(lam):
            continue
        s = np.linalg.svd(np.hstack([A - lam * np.eye(n), B]), compute_uv=False)
        if s[-1] <= 1e-9 * scale:
            bad.append(complex(lam))
    return bad


def _fmt(lams) -> str:
    return ", ".join(f"{z.real:.6g}{z.imag:+.6g}j" for z in lams)


def stabilisable(pair: str, A: np.ndarray, B: np.ndarray) -> None:
    """(A, B) stabilisable: every eigenvalue with Re >= 0 controllable."""
    bad = _uncontrollable(A, B, lambda z: z.real >= -TOL * max(1.0, abs(z)))
    if bad:
        raise DesignError(f"{pair}: not stabilisable (uncontrollable modes at {_fmt(bad)}); "
                          "the Riccati equation has no stabilising solution")


def detectable(pair: str, A: np.ndarray, C: np.ndarray) -> None:
    """(A, C) detectable: (A', C') stabilisable."""
    bad = _uncontrollable(A.T, C.T, lambda z: z.real >= -TOL * max(1.0, abs(z)))
    if bad:
        raise DesignError(f"{pair}: not detectable (unobservable modes at {_fmt(bad)}); "
                          "the Riccati equation has no stabilising solution")


def no_imaginary_axis_modes(pair: str, A: np.ndarray, B: np.ndarray, kind: str) -> None:
    """The second Riccati condition: no mode on the imaginary axis that the
    weight (LQ: Q^1/2 observing) or the noise (Kalman: Q^1/2 driving) misses."""
    on_axis = lambda z: abs(z.real) <= 1e-9 * max(1.0, abs(z))  # noqa: E731
    bad = _uncontrollable(A, B, on_axis)
    if bad:
        raise DesignError(f"{pair}: {kind} modes on the imaginary axis ({_fmt(bad)}); "
                          "the Riccati equation has no stabilising solution")


def sqrt_psd(M: np.ndarray) -> np.ndarray:
    """A square root S with S S' = M of a symmetric PSD matrix."""
    lam, V = np.linalg.eigh(np.asarray(M, dtype=float))
    return V @ np.diag(np.sqrt(np.clip(lam, 0.0, None)))
