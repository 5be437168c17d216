"""Quarter-car suspension, Eq. (1)-(3).

State X = [x_r - x_w, x_w', x_w - x_c, x_c'] (tyre deflection, wheel velocity,
suspension stroke, body velocity); inputs the actuator force F and the road
velocity x_r'.  The linear matrices of Eq. (3) are jacobians of these
expressions, never written out a second time.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

STATE = ("x_r - x_w", "x_w'", "x_w - x_c", "x_c'")
# Measurements of the LQG design (Section 3.1): stroke, wheel and body acceleration.
OUTPUTS = ("x_w - x_c", "x_w''", "x_c''")


def accelerations(p, X, F, xr_dot):
    """Body and wheel accelerations (x_c'', x_w''), Eq. (1) and (2).

    F is the total force between the masses (the actuator's, and on the rig its
    friction too), positive when it extends the suspension.
    """
    tyre, v_w, stroke, v_c = X[0], X[1], X[2], X[3]
    spring = p["k_s"] * stroke + p["c_s"] * (v_w - v_c)
    acc_c = (spring + F) / p["m_s"]
    acc_w = (-spring - F + p["k_us"] * tyre + p["c_us"] * (xr_dot - v_w)) / p["m_us"]
    return acc_c, acc_w


def state_derivative(p, X, F, xr_dot):
    """X' of Eq. (3) as a list of four expressions."""
    acc_c, acc_w = accelerations(p, X, F, xr_dot)
    return [xr_dot - X[1], acc_w, X[1] - X[3], acc_c]


def measured(p, X, F, xr_dot):
    """Y = [x_w - x_c, x_w'', x_c''] of the LQG design."""
    acc_c, acc_w = accelerations(p, X, F, xr_dot)
    return [X[2], acc_w, acc_c]


def linear_matrices(p) -> dict[str, np.ndarray]:
    """A, B, G, C, D of Eq. (3) (X' = AX + BF + G x_r', Y = CX + DF), by differentiation."""
    X = ca.SX.sym("X", 4)
    F = ca.SX.sym("F")
    r = ca.SX.sym("xr_dot")
    xdot = ca.vertcat(*state_derivative(p, X, F, r))
    y = ca.vertcat(*measured(p, X, F, r))
    jac = ca.Function("linearised", [X, F, r], [ca.jacobian(xdot, X), ca.jacobian(xdot, F),
                                         ca.jacobian(xdot, r), ca.jacobian(y, X),
                                         ca.jacobian(y, F), ca.jacobian(y, r)])
    A, B, G, C, D, E = (np.array(m) for m in jac(np.zeros(4), 0.0, 0.0))
    return {"A": A, "B": B, "G": G, "C": C, "D": D, "E": E}
