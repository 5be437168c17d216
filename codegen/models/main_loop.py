"""The main loop as the controller runs it (Section 3.1): F_d = -K X (Eq. 5's LQ
gain, designed in codegen/mainloop/lq.py) on the measured full state or on the
estimate of the sampled Kalman observer (codegen/mainloop/kalman.py):

    X_hat+ = Phi X_hat + Gam_F F + L_d Y,   Y = (stroke, x_w'', x_c'')

Phi = expm((A - L C) T), Gam_F and L_d the zero-order holds of B - L D and L.
"""
from __future__ import annotations


def force_demand(K, X):
    """F_d = -K X."""
    return -sum(K[i] * X[i] for i in range(len(X)))


def observer_step(Phi, GF, Ld, X, F, Y) -> list:
    """X_hat at the next sample."""
    n, m = len(X), len(Y)
    return [sum(Phi[i][j] * X[j] for j in range(n)) + GF[i] * F + sum(Ld[i][j] * Y[j] for j in range(m))
            for i in range(n)]
