"""The full car: a rigid body (heave, pitch, roll) on four corners, each corner the
paper's quarter car Eq. (1)-(3) and actuator Eq. (4) (with the rig's valve lag and
friction, models/rig.py), written once here on top of those functions.

Coordinates (small angles, deviations from static equilibrium, as the quarter car's):
the body heaves by z (up) at its centre of gravity, pitches by theta (front up) and
rolls by phi (left up).  Corner i sits at (x_i, y_i) from the CG (x forward, y left);
the body moves there by

    z_i = z + x_i theta + y_i phi,     so  v_c_i = v_z + x_i w_pitch + y_i w_roll,

and the forces f_i the four struts put on the body (spring + damper + load-cell force,
the numerator of Eq. (1)) give

    M v_z' = sum f_i,   I_pitch w_pitch' = sum x_i f_i,   I_roll w_roll' = sum y_i f_i.

Each corner keeps the quarter car's own state (x_r - x_w, x_w', x_w - x_c, and on the
rig F_a, x_sp) with x_c its body point: Eq. (2) is unchanged, and Eq. (1) with a unit
mass is the strut force f_i (rig.state_derivative with m_s = 1, so that no equation of
the corner is written a second time).  With the road velocities as inputs the state
(per corner x_r - x_w, x_w', x_w - x_c; body v_z, w_pitch, w_roll) is minimal: the
four strokes are independent (their warp is the wheels' warp, which the rigid body
does not follow).

A body whose mass is four point masses at the corners (M = 4 m_s with the CG in the
middle, I_pitch = M a b, I_roll = M (t/2)^2) and four identical corners on identical
roads moves in heave only, every corner exactly as the quarter car (the correctness
anchor, tests/test_car.py).

The body loop's modal commands u = (heave force, pitch moment, roll moment) are
distributed to the corners by D, the minimum-norm solution of G D = I (G: the
generalised forces of the corner forces, rows 1, x_i, y_i): no warp.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from . import main_loop, rig, suspension

CORNERS = ("fl", "fr", "rl", "rr")              # front left, front right, rear left, rear right
FRONT = {"fl": True, "fr": True, "rl": False, "rr": False}
LEFT = {"fl": True, "fr": False, "rl": True, "rr": False}
BODY = ("v_z", "w_pitch", "w_roll")             # body velocities, the last three states
MODES = ("heave", "pitch", "roll")              # the body loop's commands u, in this order
# A corner's design state (the quarter car's X without x_c', which is the body's).
CORNER_STATE = ("tyre", "v_w", "stroke")
# A corner's rig state: the design state then the actuator's (rig.state_derivative's order).
CORNER_RIG_STATE = CORNER_STATE + ("F_a", "x_sp")


def lever_arms(g) -> tuple[list, list]:
    """(x_i, y_i) of each corner (CORNERS order) from the CG, for the geometry g:
    wheelbase, cg_x (front axle to CG), track_front, track_rear, cg_y (CG left of the
    centre line).  Numbers or CasADi expressions."""
    a, b = g["cg_x"], g["wheelbase"] - g["cg_x"]
    xs, ys = [], []
    for c in CORNERS:
        t = g["track_front"] if FRONT[c] else g["track_rear"]
        xs.append(a if FRONT[c] else -b)
        ys.append((t / 2 if LEFT[c] else -t / 2) - g["cg_y"])
    return xs, ys


def body_point(xs, ys, i: int, heave, pitch, roll):
    """The body's vertical motion at corner i from its heave, pitch and roll (velocity
    from velocities, acceleration from accelerations)."""
    return heave + xs[i] * pitch + ys[i] * roll


def body_accelerations(g, f) -> tuple:
    """(v_z', w_pitch', w_roll') from the four strut forces f on the body."""
    xs, ys = lever_arms(g)
    acc_z = sum(f) / g["M"]
    acc_p = sum(x * fi for x, fi in zip(xs, f)) / g["I_pitch"]
    acc_r = sum(y * fi for y, fi in zip(ys, f)) / g["I_roll"]
    return acc_z, acc_p, acc_r


def _unit_mass(p):
    """A corner's parameters with m_s = 1: Eq. (1)'s x_c'' is then the strut force."""
    return {**p, "m_s": 1.0}


def rig_derivative(corners, g, x, cmd, xr_dot, d) -> list:
    """x' of the car rig.  corners: each corner's rig parameters (rig.state_derivative's
    keys, m_s not needed); x: per corner CORNER_RIG_STATE, then BODY; cmd, xr_dot, d:
    per corner (spool command, clipped and held; road velocity; disturbance on F_a')."""
    n = len(CORNER_RIG_STATE)
    v = x[4 * n:]
    xs, ys = lever_arms(g)
    out, f = [], []
    for i in range(4):
        tyre, v_w, stroke, F_a, x_sp = x[i * n:(i + 1) * n]
        v_c = body_point(xs, ys, i, *v)
        dx = rig.state_derivative(_unit_mass(corners[i]), [tyre, v_w, stroke, v_c, F_a, x_sp],
                                  cmd[i], xr_dot[i], d[i])
        out += dx[:3] + dx[4:]
        f.append(dx[3])
    return out + list(body_accelerations(g, f))


def rig_measured(corners, g, x, xr_dot) -> dict:
    """What each corner's sensors see (rig.measured: F_m, v_rel, acc_w) and the body's
    motion (acc_c, v_c at each corner; the body's accelerations), by corner."""
    n = len(CORNER_RIG_STATE)
    v = x[4 * n:]
    xs, ys = lever_arms(g)
    per, f = [], []
    for i in range(4):
        tyre, v_w, stroke, F_a, x_sp = x[i * n:(i + 1) * n]
        v_c = body_point(xs, ys, i, *v)
        y = rig.measured(_unit_mass(corners[i]), [tyre, v_w, stroke, v_c, F_a, x_sp], xr_dot[i])
        per.append({"F_m": y["F_m"], "v_rel": y["v_rel"], "acc_w": y["acc_w"], "v_c": v_c})
        f.append(y["acc_c"])              # the strut force (unit mass)
    acc = body_accelerations(g, f)
    for i, y in enumerate(per):
        y["acc_c"] = body_point(xs, ys, i, *acc)
    return {"corners": per, "body": dict(zip(("acc_z", "acc_pitch", "acc_roll"), acc))}


# --- the design model: ideal corner forces (Section 3.1's assumption), no actuator ----
def design_derivative(corners, g, X, F, xr_dot) -> list:
    """X' of the car with the actuator forces F (per corner) as inputs: X per corner
    CORNER_STATE, then BODY (15 states); suspension.state_derivative at each corner."""
    n = len(CORNER_STATE)
    v = X[4 * n:]
    xs, ys = lever_arms(g)
    out, f = [], []
    for i in range(4):
        v_c = body_point(xs, ys, i, *v)
        dX = suspension.state_derivative(_unit_mass(corners[i]), list(X[i * n:(i + 1) * n]) + [v_c],
                                         F[i], xr_dot[i])
        out += dX[:3]
        f.append(dX[3])
    return out + list(body_accelerations(g, f))


def design_outputs(corners, g, X, F) -> dict:
    """The cost's and the ride's signals of the design model: per corner tyre, stroke,
    body acceleration at the corner; the body's accelerations."""
    n = len(CORNER_STATE)
    dX = design_derivative(corners, g, X, F, [0.0] * 4)
    xs, ys = lever_arms(g)
    acc = dX[4 * n:]
    return {"tyre": [X[i * n] for i in range(4)], "stroke": [X[i * n + 2] for i in range(4)],
            "acc_c": [body_point(xs, ys, i, *acc) for i in range(4)],
            "acc_z": acc[0], "acc_pitch": acc[1], "acc_roll": acc[2]}


def linear_matrices(corners, g) -> dict[str, np.ndarray]:
    """A (15 x 15), B (15 x 4, corner forces), G (15 x 4, road velocities) and the
    output matrices of design_outputs (C_name, D_name: rows per corner or one row), by
    differentiation of design_derivative (nothing written out a second time)."""
    n = 4 * len(CORNER_STATE) + len(BODY)
    X, F, r = ca.SX.sym("X", n), ca.SX.sym("F", 4), ca.SX.sym("r", 4)
    Xl, Fl, rl = [X[i] for i in range(n)], [F[i] for i in range(4)], [r[i] for i in range(4)]
    xdot = ca.vertcat(*design_derivative(corners, g, Xl, Fl, rl))
    y = design_outputs(corners, g, Xl, Fl)
    rows = {k: ca.vertcat(*(v if isinstance(v, list) else [v])) for k, v in y.items()}
    outs = [ca.jacobian(xdot, X), ca.jacobian(xdot, F), ca.jacobian(xdot, r)]
    for k in rows:
        outs += [ca.jacobian(rows[k], X), ca.jacobian(rows[k], F)]
    vals = [np.array(m) for m in ca.Function("car_linear", [X, F, r], outs)(np.zeros(n), np.zeros(4),
                                                                                np.zeros(4))]
    m = {"A": vals[0], "B": vals[1], "G": vals[2]}
    for j, k in enumerate(rows):
        m[f"C_{k}"], m[f"D_{k}"] = vals[3 + 2 * j], vals[4 + 2 * j]
    return m


def state_names() -> list[str]:
    """The design state's names, corner-prefixed (fl_tyre, ...), then BODY."""
    return [f"{c}_{s}" for c in CORNERS for s in CORNER_STATE] + list(BODY)


# --- the body loop -------------------------------------------------------------------
def generalised(g) -> np.ndarray:
    """G (3 x 4): heave force, pitch and roll moments of unit corner forces."""
    xs, ys = lever_arms(g)
    return np.array([[1.0] * 4, [float(x) for x in xs], [float(y) for y in ys]])


def distribution(g) -> np.ndarray:
    """D (4 x 3), F_corners = D u: the minimum-norm corner forces that give the modal
    commands u exactly (G D = I), i.e. no warp: D = G' (G G')^-1."""
    Gm = generalised(g)
    return Gm.T @ np.linalg.inv(Gm @ Gm.T)


def corner_forces(D, u) -> list:
    """F_i = sum_j D_ij u_j: the force command of each corner."""
    return [sum(D[i][j] * u[j] for j in range(len(u))) for i in range(len(D))]


def modal_lq(K, X) -> list:
    """u = -K X (Eq. 5's law, main_loop.force_demand, once per mode)."""
    return [main_loop.force_demand(K[j], X) for j in range(len(K))]


def skyhook(c, v) -> list:
    """Modal skyhook: each mode's command opposes its absolute velocity, u_j = -c_j v_j."""
    return [-cj * vj for cj, vj in zip(c, v)]


def sample_hold(phase, new, held) -> list:
    """The rate transition of a body loop that runs every n-th force-loop sample: at
    phase 0 the new body command, else the one of the last body sample (a hold)."""
    fresh = phase < 0.5
    return [ca.if_else(fresh, a, h) for a, h in zip(new, held)]


def next_phase(phase, n):
    """phase + 1, back to 0 after n - 1: the body loop runs when it is 0."""
    return ca.if_else(phase + 1.0 > n - 0.5, 0.0, phase + 1.0)
