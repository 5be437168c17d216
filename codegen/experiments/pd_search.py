"""The PD benchmark's gain search (Section 4.1): brute force over (kp, kd) on the
force loop alone whose law is PD (codegen.spec), cells on any executor.

The law is the toolkit's (models/pd.py, the one lq_pd / lqg_pd use):
    e = F_d - F,  x_sp = clip(k_p e + k_d D, x_sp_max),  D = e s / (tau_d s + 1)
by backward Euler, so a searched (kp, kd, tau_d) applies to the main-loop PD as is.
"""
from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
from dataclasses import dataclass

import numpy as np

from .. import config, exogenous, linear, spec
from ..config import Config
from ..memo import Memo
from ..study.engine import batches
from .rig import Rig

LAW = spec.PD
# The loop a search runs: the force loop alone with the PD law.
SYSTEM = next(s for s in spec.FORCE_LOOPS if s.law is LAW)
NAME = SYSTEM.name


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


_RIGS = Memo(2, "configuration digest -> Rig (compiled loops)")
_SETUPS = Memo(1, "Problem digest -> (exo, F_ideal) of the search in progress")


def _config_digest(values: dict, source: str) -> str:
    text = json.dumps([values, source], sort_keys=True, default=list)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _rig(p: Problem) -> Rig:
    def make() -> Rig:
        cfg = config.from_table(p.config, p.source)
        if {k: dict(v) for k, v in cfg.values.items()} != p.config:
            raise RuntimeError("pd_search: the configuration did not rebuild to the same values")
        return Rig.load(cfg)
    return _RIGS.get(_config_digest(p.config, p.source), make)


def _setup(p: Problem, rig: Rig):
    """The exogenous record and F_ideal every cell of a search shares (drawn once)."""
    def make():
        T = rig.T
        t = np.arange(p.n) * T
        F_d = multisine(t, p.freqs, p.amp, p.fd_seed)
        nz, _ = exogenous.noise(rig.sim(NAME).exo_names, p.n, p.noise_seed, p.noise_scale, cfg=rig.cfg)
        return ({"F_d": F_d, "d": exogenous.disturbance(t), **nz},
                linear.first_order_response(F_d, T, float(rig.cfg["mainloop"]["f_ideal"])))
    return _SETUPS.get(p.digest, make)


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
                      plant_params=plant, reuse=True, columns=("F_m", "x_sp", "fault"))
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
        _RIGS.get(_config_digest(p.config, p.source), lambda: rig)
    cells = [(i, j, float(kp), float(kd)) for (i, kp), (j, kd)
             in itertools.product(enumerate(kp_grid), enumerate(kd_grid))]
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
