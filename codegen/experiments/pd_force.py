"""A PD force-loop controller, the paper's benchmark (Section 4.1), and its gain search.

Built here from the Builder because the toolkit's own blocks are the ARC/MARC laws;
it is named "pd_force" so that it cannot collide with a main-loop PD block.

    e = F_d - F
    x_sp = clip(k_p e + k_d D, x_sp_max),   D = filtered de/dt:  tau_d D' + D = e'
discretised by backward Euler: D_k = (tau_d D_{k-1} + e_k - e_{k-1}) / (tau_d + T).
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..block import Block, Builder
from ..config import Config
from ..models import actuator
from ..systems import add_limits

NAME = "pd_force"


def pd_force_block(cfg: Config, kp: float = 1e-7, kd: float = 0.0, tau_d: float = 1e-3) -> Block:
    b = Builder(NAME, "PD force-loop controller (benchmark of Section 4.1)")
    F_d = b.input("F_d", "N", "desired force")
    F = b.input("F", "N", "measured force")
    b.input("v_rel", "m/s", "suspension deflection rate (unused; same wiring as ARC/MARC)")
    lim = add_limits(b, cfg, ("F_max",))
    k_p = b.param("kp", kp, "m/N", "proportional gain")
    k_d = b.param("kd", kd, "m s/N", "derivative gain")
    t_d = b.param("tau_d", tau_d, "s", "derivative filter time constant")
    x_max = b.param("x_sp_max", cfg["actuator"]["x_sp_max"], "m", "spool stroke limit")
    T = b.param("T", cfg["sample"]["T"], "s", "sample period")
    started = b.state("started", 0.0, "-", "0 before the first step")
    e_prev = b.state("e_prev", 0.0, "N", "previous error")
    D = b.state("D", 0.0, "N/s", "filtered error rate")
    e = F_d - F
    e_last = ca.if_else(started > 0.5, e_prev, e)
    D_now = (t_d * D + e - e_last) / (t_d + T)
    x_sp = actuator.clip(k_p * e + k_d * D_now, x_max)
    b.next("started", 1.0)
    b.next("e_prev", e)
    b.next("D", D_now)
    b.output("x_sp", x_sp, "m", "spool position command")
    b.output("z1", F - F_d, "N", "force error F - F_d")
    b.output("F_df", F_d, "N", "command (no filter)")
    b.guard("F_d", lim["F_max"])
    b.guard("F", lim["F_max"])
    b.on_fault("x_sp", 0.0)
    return b.build()


@dataclass(frozen=True)
class SearchResult:
    kp: float
    kd: float
    tau_d: float
    cost: float
    grid: dict           # {"kp": [...], "kd": [...], "cost": [[...]]} (inf: unstable)
    criterion: str


def multisine(t: np.ndarray, freqs, amplitude: float, seed: int = 3) -> np.ndarray:
    phases = np.random.default_rng(seed).random(len(freqs)) * 2 * np.pi
    return amplitude * sum(np.sin(2 * np.pi * f * t + p) for f, p in zip(freqs, phases))


SEARCH_FREQS = (0.5, 1.0, 2.0, 3.0, 5.0, 7.0, 10.0)
CRITERION = ("RMS of F_m - F_ideal over the last {measure:g} s of a {duration:g} s multisine "
             "F_d (components at {freqs} Hz, {amp:g} N each, random phases), F_ideal the ideal "
             "10 Hz first-order response to F_d; rig with noise and disturbance as in the sweep; "
             "a run that faults, saturates the spool more than 5% of the time or is not finite "
             "is rejected (cost inf)")


def search(run, T: float, x_sp_max: float, kp_grid, kd_grid, tau_d: float = 1e-3,
           duration: float = 6.0, measure: float = 4.0, amp: float = 250.0,
           ideal=None) -> SearchResult:
    """Brute-force search of (kp, kd) on a grid.

    run(kp, kd, tau_d, F_d) -> log dict with "F_m", "x_sp", "fault" (closed loop in C).
    ideal(F_d) -> the ideal force response.
    """
    n = int(round(duration / T))
    t = np.arange(n) * T
    F_d = multisine(t, SEARCH_FREQS, amp)
    F_ideal = ideal(F_d)
    m0 = n - int(round(measure / T))
    cost = np.full((len(kp_grid), len(kd_grid)), np.inf)
    for (i, kp), (j, kd) in itertools.product(enumerate(kp_grid), enumerate(kd_grid)):
        log = run(kp, kd, tau_d, F_d)
        F_m, x_sp = log["F_m"][m0:], log["x_sp"][m0:]
        if not np.all(np.isfinite(F_m)) or np.any(log["fault"] != 0):
            continue
        if np.mean(np.abs(x_sp) >= 0.999 * x_sp_max) > 0.05:
            continue
        cost[i, j] = float(np.sqrt(np.mean((F_m - F_ideal[m0:]) ** 2)))
    i, j = np.unravel_index(np.argmin(cost), cost.shape)
    crit = CRITERION.format(measure=measure, duration=duration,
                            freqs=", ".join(f"{f:g}" for f in SEARCH_FREQS), amp=amp)
    return SearchResult(float(kp_grid[i]), float(kd_grid[j]), tau_d, float(cost[i, j]),
                        {"kp": [float(k) for k in kp_grid], "kd": [float(k) for k in kd_grid],
                         "cost": [[c if math.isfinite(c) else None for c in row] for row in cost]},
                        crit)
