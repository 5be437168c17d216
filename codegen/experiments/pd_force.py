"""The PD force loop on its own, the paper's benchmark (Section 4.1), and its gain search.

The law is the toolkit's (systems.add_pd_force_loop, the one lq_pd / lqg_pd use):
    e = F_d - F,  x_sp = clip(k_p e + k_d D, x_sp_max),  D = e s / (tau_d s + 1)
by backward Euler, so a searched (kp, kd, tau_d) applies to the main-loop PD as is.
The block is named "pd_force"; it has the ARC/MARC inputs so that it runs in the
same force-loop simulator.
"""
from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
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


@dataclass(frozen=True)
class Problem:
    """One gain search as plain data (it pickles: a worker process rebuilds the
    closed loop from it; cffi objects and closures do not cross processes)."""
    config: dict                 # the configuration's values, {section: {key: value}}
    source: str                  # its source (named in the generated C: part of its digest)
    n: int                       # samples of a run
    m0: int                      # first sample of the measured window
    amp: float                   # N, each multisine component
    freqs: tuple = SEARCH_FREQS
    fd_seed: int = 3             # multisine phases
    noise_seed: int = 11
    noise_scale: float = 1.0
    plant: tuple = ()            # ((name, value), ...): plant runtime parameters
    tau_d: float = 1e-3

    @property
    def digest(self) -> str:
        text = json.dumps(dataclasses.asdict(self), sort_keys=True, default=list)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def problem(cfg: Config, duration: float, measure: float, amp: float = 250.0, tau_d: float = 1e-3,
            noise_seed: int = 11, noise_scale: float = 1.0, plant_params=None) -> Problem:
    T = float(cfg["sample"]["T"])
    n = int(round(duration / T))
    return Problem({k: dict(v) for k, v in cfg.values.items()}, cfg.source, n,
                   n - int(round(measure / T)), float(amp), noise_seed=int(noise_seed),
                   noise_scale=float(noise_scale), plant=tuple(sorted((plant_params or {}).items())),
                   tau_d=float(tau_d))


_RIGS: dict = {}       # per process: configuration digest -> Rig (compiled loops)
_SETUPS: dict = {}     # per process: Problem digest -> (exo, F_ideal); the last one only


def _config_digest(values: dict, source: str) -> str:
    text = json.dumps([values, source], sort_keys=True, default=list)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _rig(p: Problem):
    from .rig import Rig         # rig imports this module
    key = _config_digest(p.config, p.source)
    if key not in _RIGS:
        from .. import config as config_mod
        cfg = config_mod.from_table(p.config, p.source)
        if {k: dict(v) for k, v in cfg.values.items()} != p.config:
            raise RuntimeError("pd_force: the configuration did not rebuild to the same values")
        _RIGS[key] = Rig.load(cfg)
    return _RIGS[key]


def _setup(p: Problem, rig):
    """The exogenous record and F_ideal every cell of a search shares (drawn once)."""
    from .. import linear
    from .rig import disturbance, noise
    key = p.digest
    if key not in _SETUPS:
        T = rig.T
        t = np.arange(p.n) * T
        F_d = multisine(t, p.freqs, p.amp, p.fd_seed)
        nz, _ = noise(rig.sim(NAME).exo_names, p.n, p.noise_seed, p.noise_scale, cfg=rig.cfg)
        _SETUPS.clear()
        _SETUPS[key] = ({"F_d": F_d, "d": disturbance(t), **nz},
                        linear.first_order_response(F_d, T, float(rig.cfg["mainloop"]["f_ideal"])))
    return _SETUPS[key]


def cell_costs(p: Problem, cells) -> list[tuple[int, int, float]]:
    """A batch of cells (i, j, kp, kd) -> [(i, j, cost)]; cost inf: rejected.
    Module level and plain data in and out: any executor can run it."""
    rig = _rig(p)
    exo, F_ideal = _setup(p, rig)
    x_sp_max = float(rig.cfg["actuator"]["x_sp_max"])
    plant = dict(p.plant) or None
    out = []
    for i, j, kp, kd in cells:
        log = rig.run(NAME, exo, p.n, ctrl_params={"kp": kp, "kd": kd, "tau_d": p.tau_d},
                      plant_params=plant, reuse=True, columns=("F_m", "x_sp", "fault"), record=False)
        F_m, x_sp = log["F_m"][p.m0:], log["x_sp"][p.m0:]
        cost = math.inf
        if (np.all(np.isfinite(F_m)) and not np.any(log["fault"] != 0)
                and np.mean(np.abs(x_sp) >= 0.999 * x_sp_max) <= 0.05):
            cost = float(np.sqrt(np.mean((F_m - F_ideal[p.m0:]) ** 2)))
        out.append((i, j, cost))
    return out


def search(cfg: Config, kp_grid, kd_grid, tau_d: float = 1e-3, duration: float = 6.0,
           measure: float = 4.0, amp: float = 250.0, noise_seed: int = 11, noise_scale: float = 1.0,
           plant_params=None, executor=None, rig=None, batch: int | None = None) -> SearchResult:
    """Brute-force search of (kp, kd) on a grid, every cell on the same F_d and noise.

    executor: a concurrent.futures executor (study.engine.executor_for); None: serial
    here.  rig: this process's compiled loops of cfg, used rather than loading again.
    Which executor ran a cell changes nothing in its cost."""
    p = problem(cfg, duration, measure, amp, tau_d, noise_seed, noise_scale, plant_params)
    if rig is not None:
        _RIGS.setdefault(_config_digest(p.config, p.source), rig)
    cells = [(i, j, float(kp), float(kd)) for (i, kp), (j, kd)
             in itertools.product(enumerate(kp_grid), enumerate(kd_grid))]
    from ..study.engine import batches
    size = batch or max(1, math.ceil(len(cells) / 8))
    cost = np.full((len(kp_grid), len(kd_grid)), np.inf)
    if executor is None:
        done = [cell_costs(p, b) for b in batches(cells, len(cells))]
    else:
        futures = [executor.submit(cell_costs, p, b) for b in batches(cells, size)]
        try:
            done = [f.result() for f in futures]
        except BaseException:
            for f in futures:
                f.cancel()
            raise
    for part in done:
        for i, j, c in part:
            cost[i, j] = c
    i, j = np.unravel_index(np.argmin(cost), cost.shape)
    crit = CRITERION.format(measure=measure, duration=duration,
                            freqs=", ".join(f"{f:g}" for f in SEARCH_FREQS), amp=amp)
    return SearchResult(float(kp_grid[i]), float(kd_grid[j]), tau_d, float(cost[i, j]),
                        {"kp": [float(k) for k in kp_grid], "kd": [float(k) for k in kd_grid],
                         "cost": [[c if math.isfinite(c) else None for c in row] for row in cost]},
                        crit)
