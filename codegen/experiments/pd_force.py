"""The PD force loop on its own, the paper's benchmark (Section 4.1), and its gain search.

The law is the toolkit's (systems.add_pd_force_loop, the one lq_pd / lqg_pd use):
    e = F_d - F,  x_sp = clip(k_p e + k_d D, x_sp_max),  D = e s / (tau_d s + 1)
by backward Euler, so a searched (kp, kd, tau_d) applies to the main-loop PD as is.
The block is named "pd_force"; it has the ARC/MARC inputs so that it runs in the
same force-loop simulator.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from ..block import Block, Builder
from ..config import Config
from ..systems import add_limits, add_pd_force_loop

NAME = "pd_force"


def pd_force_block(cfg: Config) -> Block:
    b = Builder(NAME, "PD force-loop controller (benchmark of Section 4.1)")
    F_d = b.input("F_d", "N", "desired force")
    F = b.input("F", "N", "measured force")
    b.input("v_rel", "m/s", "suspension deflection rate (unused; same wiring as ARC/MARC)")
    lim = add_limits(b, cfg, ("F_max",))
    sig = add_pd_force_loop(b, cfg, F_d, F)
    b.output("x_sp", sig["x_sp"], "m", "spool position command")
    b.output("i_sv", sig["i_sv"], "A", "servo-valve current command")
    b.output("z1", F - F_d, "N", "force error F - F_d")
    b.output("F_df", F_d, "N", "command (no filter)")
    b.guard("F_d", lim["F_max"])
    b.guard("F", lim["F_max"])
    b.on_fault("x_sp", 0.0)
    b.on_fault("i_sv", 0.0)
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
