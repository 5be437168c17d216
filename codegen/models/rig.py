"""The rig beyond Eq. (1)-(4), simulation only: the spool lags its command by the
valve's time constant (optional), the actuator's friction adds k_f v_rel to the
force between the masses, a disturbance d adds to F_a' (Eq. 4), and the rig's own
bulk modulus beta replaces the nominal one.

State x = (x_r - x_w, x_w', x_w - x_c, x_c', F_a, x_sp), suspension's four first.
"""
from __future__ import annotations

from . import actuator, suspension


def load_cell(F_a, k_f, v_rel):
    """F_m = F_a + k_f v_rel: what the load cell between the masses reads."""
    return F_a + k_f * v_rel


def state_derivative(p, x, cmd, xr_dot, d) -> list:
    """x' with the spool command cmd (already clipped) held; p["valve_lag"] in {0, 1}."""
    lag = p["valve_lag"]
    v_rel = x[1] - x[3]
    x_sp = lag * x[5] + (1 - lag) * cmd
    F_m = load_cell(x[4], p["k_f"], v_rel)
    dX = suspension.state_derivative(p, x[:4], F_m, xr_dot)
    return dX + [actuator.force_rate(p, p["beta"], v_rel, x[4], x_sp) + d,
                 lag * actuator.spool_rate(p, x[5], cmd)]


def measured(p, x, xr_dot) -> dict:
    """What the rig's sensors see at state x: F_m, v_rel and the accelerations."""
    v_rel = x[1] - x[3]
    F_m = load_cell(x[4], p["k_f"], v_rel)
    acc_c, acc_w = suspension.accelerations(p, x[:4], F_m, xr_dot)
    return {"F_m": F_m, "v_rel": v_rel, "acc_c": acc_c, "acc_w": acc_w}
