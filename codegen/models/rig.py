"""The rig beyond Eq. (1)-(4), simulation only: the rig's own actuator values ([rig]:
tau, K_xd, A_p, V, P_s, k_as, k_p, beta, each the nominal one unless set), the spool
lagging its command (first order with tau, or second order with valve_wn, valve_zeta),
a transport delay of the spool command, the actuator's friction (viscous k_f v_rel and
Coulomb F_c tanh(v_rel / F_c_width)) in the force between the masses, and a disturbance d
added to F_a' (Eq. 4).

State x = (x_r - x_w, x_w', x_w - x_c, x_c', F_a, x_sp[, v_sp]), suspension's four
first; v_sp (the spool velocity) only in a rig built with the second-order valve.
"""
from __future__ import annotations

import casadi as ca

from . import actuator, suspension


def load_cell(F_a, k_f, v_rel):
    """F_m = F_a + k_f v_rel: what the load cell between the masses reads."""
    return F_a + k_f * v_rel


def coulomb(F_c, width, v_rel):
    """Coulomb friction with a smoothed sign, F_c tanh(v_rel / width): within 1 % of
    F_c sgn(v_rel) beyond |v_rel| = 2.65 width, slope F_c / width at rest."""
    return F_c * ca.tanh(v_rel / width)


def _force_between_masses(p, F_a, v_rel, features):
    """F_m: the fluid force, the viscous friction and (where built) the Coulomb part."""
    F_m = load_cell(F_a, p["k_f"], v_rel)
    if features.get("coulomb"):
        F_m = F_m + coulomb(p["F_c"], p["F_c_width"], v_rel)
    return F_m


def valve_rates(p, x_sp, v_sp, cmd, second_order: bool) -> list:
    """(x_sp', v_sp'): the first-order valve x_sp' = (cmd - x_sp) / tau, or, where the
    rig has the second-order valve and valve_wn > 0 (Hz),
    x_sp'' = w^2 (cmd - x_sp) - 2 zeta w x_sp', w = 2 pi valve_wn."""
    first = actuator.spool_rate(p, x_sp, cmd)
    if not second_order:
        return [first]
    w = 2 * ca.pi * p["valve_wn"]
    on = p["valve_wn"] > 0
    return [ca.if_else(on, v_sp, first),
            ca.if_else(on, w * w * (cmd - x_sp) - 2 * p["valve_zeta"] * w * v_sp, 0.0)]


def state_derivative(p, x, cmd, xr_dot, d, features=None) -> list:
    """x' with the spool command cmd (already clipped) held; p["valve_lag"] in {0, 1}.
    features: what the rig was built with ({"second_order": bool, "coulomb": bool})."""
    features = features or {}
    second = bool(features.get("second_order"))
    lag = p["valve_lag"]
    v_rel = x[1] - x[3]
    x_sp = lag * x[5] + (1 - lag) * cmd
    F_m = _force_between_masses(p, x[4], v_rel, features)
    dX = suspension.state_derivative(p, x[:4], F_m, xr_dot)
    valve = valve_rates(p, x[5], x[6] if second else None, cmd, second)
    return dX + [actuator.force_rate(p, p["beta"], v_rel, x[4], x_sp) + d] + [lag * r for r in valve]


def delayed_commands(delay, h, substeps: int, cmd, past: list) -> list:
    """The spool command each of the sample's RK4 sub-steps sees, with a transport
    delay of `delay` seconds: N = round(delay / h) whole sub-steps h = T / substeps
    (the configuration only allows whole numbers; at run time it is rounded and held
    within the buffer), N = n substeps + j.  The controller's command is held over a
    sample, so the delayed one is too, switching j sub-steps into the sample: sub-steps
    s < j see the command of n + 1 samples ago, the others that of n samples ago.
    Exact for a piecewise-constant command (no interpolation).  past: the commands of
    1, 2, ..., M samples ago (the rig's buffer states)."""
    M = len(past)
    S = float(substeps)
    N = ca.fmin(ca.fmax(ca.floor(delay / h + 0.5), 0.0), M * S)
    n = ca.floor(N / S)
    j = N - n * S
    hist = [cmd] + list(past)

    def ago(k):
        """hist[k] for the symbolic sample count k in 0..M."""
        out = hist[0]
        for i in range(1, M + 1):
            out = ca.if_else(k == i, hist[i], out)
        return out

    now, before = ago(n), ago(ca.fmin(n + 1, M))
    return [ca.if_else(s < j, before, now) for s in range(substeps)]


def measured(p, x, xr_dot, features=None) -> dict:
    """What the rig's sensors see at state x: F_m, v_rel and the accelerations."""
    features = features or {}
    v_rel = x[1] - x[3]
    F_m = _force_between_masses(p, x[4], v_rel, features)
    acc_c, acc_w = suspension.accelerations(p, x[:4], F_m, xr_dot)
    return {"F_m": F_m, "v_rel": v_rel, "acc_c": acc_c, "acc_w": acc_w}
