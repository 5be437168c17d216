"""LQ main loop of Section 3.1: F_a = -K X minimising Eq. (5).

    J = int (x_r - x_w)^2 + r1 (x_w - x_c)^2 + r2 x_c''^2 + r3 F_a^2 dt

x_c'' is not a state: x_c'' = C_c X + D_c F_a (Eq. 1), so with the performance
output z = [x_r - x_w, x_w - x_c, x_c''] = C_z X + D_z F and W = diag(1, r1, r2)

    J = int X' Q X + 2 X' N F + F' R F dt,
    Q = C_z' W C_z,  N = C_z' W D_z,  R = D_z' W D_z + r3 = r2 / m_s^2 + r3.

The cross term N is what the body acceleration weight brings; dropping it would
change the problem.  The Riccati equation is scipy's (solve_continuous_are with
s = N), refined to a correctly rounded solution by precise.lq_gain.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..config import Config
from ..models import suspension
from . import checks, precise
from .checks import DesignError


def plant(cfg: Config) -> dict[str, np.ndarray]:
    """A, B, G, C, D of Eq. (3) at the configured (nominal) suspension parameters."""
    return suspension.linear_matrices(cfg["suspension"])


def cost_matrices(lin: dict[str, np.ndarray], r1: float, r2: float, r3: float):
    """(Q, R, N) of Eq. (5) written on X and F."""
    W = np.diag([1.0, float(r1), float(r2)])
    checks.symmetric_psd("LQ weights W = diag(1, r1, r2) of Eq. (5)", W)
    n = lin["A"].shape[0]
    e = np.eye(n)
    i_acc = suspension.OUTPUTS.index("x_c''")
    Cz = np.vstack([e[suspension.STATE.index("x_r - x_w")], e[suspension.STATE.index("x_w - x_c")],
                    lin["C"][i_acc]])
    Dz = np.vstack([[0.0], [0.0], lin["D"][i_acc]])
    Q = Cz.T @ W @ Cz
    N = Cz.T @ W @ Dz
    R = Dz.T @ W @ Dz + float(r3) * np.eye(1)
    return Q, R, N


@dataclass(frozen=True)
class LQ:
    K: np.ndarray        # (1, 4), F_a = -K X
    P: np.ndarray        # Riccati solution
    poles: np.ndarray    # eig(A - B K)


def gain(A, B, Q, R, N=None) -> LQ:
    """The LQ gain for J = int X'QX + 2X'NF + F'RF, with the well-posedness checks."""
    A, B, Q, R = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, Q, R))
    N = np.zeros((A.shape[0], B.shape[1])) if N is None else np.asarray(N, dtype=float)
    checks.symmetric_pd("LQ R (= r2 D_c^2 + r3, the weight on F_a)", R)
    # The joint weight [[Q, N], [N', R]] must be PSD, i.e. Q - N R^-1 N' PSD.
    Rinv_Nt = np.linalg.solve(R, N.T)
    Q_ = Q - N @ Rinv_Nt
    checks.symmetric_psd("LQ Q (state weight of Eq. (5), less its cross term N R^-1 N')", Q_)
    checks.stabilisable("LQ pair (A, B)", A, B)
    checks.no_imaginary_axis_modes("LQ pair (A - B R^-1 N', Q^1/2)", (A - B @ Rinv_Nt).T,
                                   checks.sqrt_psd(Q_), "unweighted")
    try:
        P = scipy.linalg.solve_continuous_are(A, B, Q, R, s=N)
    except (np.linalg.LinAlgError, ValueError) as exc:
        raise DesignError(f"LQ Riccati equation: no stabilising solution ({exc})") from None
    # scipy's P is only the start: the constants are refined at 50 digits and
    # rounded once, so they do not depend on the scipy version (precise.py).
    K, P = precise.lq_gain(A, B, Q, R, N, P)
    return LQ(K=K, P=P, poles=np.linalg.eigvals(A - B @ K))


def design(cfg: Config) -> dict:
    """Computed and published gains, their closed-loop poles, and the one in use."""
    m = cfg["mainloop"]
    lin = plant(cfg)
    Q, R, N = cost_matrices(lin, m["r1"], m["r2"], m["r3"])
    computed = gain(lin["A"], lin["B"], Q, R, N)
    K_pub = np.array([m["K"]], dtype=float)
    poles_pub = np.linalg.eigvals(lin["A"] - lin["B"] @ K_pub)
    used = K_pub if m["gain"] == "published" else computed.K
    return {"A": lin["A"], "B": lin["B"], "Q": Q, "R": R, "N": N, "computed": computed,
            "K_published": K_pub, "poles_published": poles_pub,
            "poles_open": np.linalg.eigvals(lin["A"]), "K": used, "choice": m["gain"]}


def cost_rate(K: np.ndarray, lin, r1, r2, r3) -> np.ndarray:
    """Integrand matrix of Eq. (5) under F = -K X: X' M X."""
    Q, R, N = cost_matrices(lin, r1, r2, r3)
    return Q - N @ K - K.T @ N.T + K.T @ R @ K
