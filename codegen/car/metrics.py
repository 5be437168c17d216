"""What a full-car run is judged by, accumulated chunk by chunk over a closed-loop log:

- comfort (ISO 2631-1, codegen.comfort): Wk-weighted RMS heave acceleration a_wz and
  We-weighted RMS pitch and roll accelerations at the centre of gravity, and their
  vibration total value a_v with the seat's factors;
- per corner: RMS and peak suspension travel (x_w - x_c), and the dynamic tyre load
  ratio RMS(k_us (x_r - x_w)) / the corner's static wheel load (body share + m_us) g,
  the quarter car's ride_indices per corner;
- the force loops: RMS F_m - F_d over the corners, the spool at its limit (fraction of
  samples, worst corner), faults, and whether the run stayed finite without a fault.

Every sum runs from sample `skip` on (the start-up left out); the filters see the
whole record.
"""
from __future__ import annotations

import math

import numpy as np

from .. import comfort
from ..models.car import CORNERS

G = 9.81
SAT = 0.999            # |x_sp| >= SAT x_sp_max counts as at the limit
METRICS = (("a_wz", "a_w_pitch", "a_w_roll", "a_v", "rms_acc_z")
           + tuple(f"travel_{c}" for c in CORNERS) + ("peak_travel",)
           + tuple(f"dtl_{c}" for c in CORNERS)
           + ("rms_force_err", "sat_frac", "faults", "stable"))
LABEL = {"a_wz": "Wk-weighted RMS heave acceleration (m/s^2)",
         "a_w_pitch": "We-weighted RMS pitch acceleration (rad/s^2)",
         "a_w_roll": "We-weighted RMS roll acceleration (rad/s^2)",
         "a_v": "ISO 2631-1 vibration total value (m/s^2)", "rms_acc_z": "RMS heave acceleration (m/s^2)",
         "peak_travel": "peak suspension travel, worst corner (m)", "rms_force_err": "RMS F_m - F_d (N)",
         "sat_frac": "spool at its limit, worst corner (fraction)", "faults": "fault count",
         **{f"travel_{c}": f"RMS suspension travel {c} (m)" for c in CORNERS},
         **{f"dtl_{c}": f"dynamic tyre load ratio {c}" for c in CORNERS}}


def columns() -> list[str]:
    """The log columns the meter reads."""
    cols = ["plant.acc_z", "plant.acc_pitch", "plant.acc_roll", "ctrl.fault"]
    for c in CORNERS:
        cols += [f"plant.{c}_stroke", f"plant.{c}_tyre", f"plant.{c}_F_m", f"ctrl.{c}_F_d", f"ctrl.{c}_x_sp"]
    return cols


class CarMeter:
    """The metrics of one run; add() each chunk of its log (columns by name in col)."""

    def __init__(self, T: float, skip: int, k_us: dict[str, float], wheel_mass: dict[str, float],
                 x_sp_max: float):
        self.skip, self.k = skip, 0
        self.w = {"z": comfort.Weighted("Wk", T, skip), "pitch": comfort.Weighted("We", T, skip),
                  "roll": comfort.Weighted("We", T, skip)}
        self.k_us, self.mass, self.x_lim = k_us, wheel_mass, SAT * x_sp_max
        self.ss = {k: 0.0 for k in ["acc_z", "force"] + [f"s_{c}" for c in CORNERS] + [f"t_{c}" for c in CORNERS]}
        self.peak = 0.0
        self.sat = {c: 0 for c in CORNERS}
        self.m = 0
        self.faults = 0
        self.finite = True

    def add(self, log: np.ndarray, col: dict[str, int], state_cols) -> None:
        get = lambda name: log[:, col[name]]       # noqa: E731
        for axis, name in (("z", "plant.acc_z"), ("pitch", "plant.acc_pitch"), ("roll", "plant.acc_roll")):
            self.w[axis].add(get(name))
        self.faults += int(np.count_nonzero(get("ctrl.fault")))
        self.finite &= bool(np.isfinite(log[-1, state_cols]).all()) and bool(np.isfinite(log[:, list(col.values())]).all())
        w0 = max(self.skip - self.k, 0)
        self.k += len(log)
        if w0 >= len(log):
            return
        win = slice(w0, None)
        sq = lambda x: float(np.add.reduce(np.square(x)))   # noqa: E731  (pairwise: address-independent)
        self.ss["acc_z"] += sq(get("plant.acc_z")[win])
        for c in CORNERS:
            s = get(f"plant.{c}_stroke")[win]
            self.ss[f"s_{c}"] += sq(s)
            self.peak = max(self.peak, float(np.max(np.abs(s))))
            self.ss[f"t_{c}"] += sq(self.k_us[c] * get(f"plant.{c}_tyre")[win])
            self.ss["force"] += sq(get(f"plant.{c}_F_m")[win] - get(f"ctrl.{c}_F_d")[win])
            self.sat[c] += int(np.count_nonzero(np.abs(get(f"ctrl.{c}_x_sp")[win]) >= self.x_lim))
        self.m += len(log) - w0

    def result(self) -> dict:
        m = max(self.m, 1)
        a_w = {axis: w.rms() for axis, w in self.w.items()}
        out = {"a_wz": a_w["z"], "a_w_pitch": a_w["pitch"], "a_w_roll": a_w["roll"],
               "a_v": comfort.total_value(a_w), "rms_acc_z": math.sqrt(self.ss["acc_z"] / m)}
        for c in CORNERS:
            out[f"travel_{c}"] = math.sqrt(self.ss[f"s_{c}"] / m)
        out["peak_travel"] = self.peak
        for c in CORNERS:
            out[f"dtl_{c}"] = math.sqrt(self.ss[f"t_{c}"] / m) / (self.mass[c] * G)
        out["rms_force_err"] = math.sqrt(self.ss["force"] / (4 * m))
        out["sat_frac"] = max(self.sat.values()) / m
        out["faults"] = self.faults
        out["stable"] = bool(self.finite and self.faults == 0)
        return out
