"""Running cases: what a worker does with plain data.

A worker imports the compiled extension the client built, by its digest-named
path in the extension cache (no CasADi model, no compiler); only when that file
is missing (a worker on another file system) does it build it from the
configuration, and it checks the digest matches.  The closed loop is driven through
the extension's own init/reset/run; long cases run in chunks of CHUNK samples
with the metrics accumulated, so memory per case is bounded by the exogenous record.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import binding
from ..experiments import signals
from ..experiments.rig import disturbance
from . import cases
from .spec import Study

CHUNK = 1 << 15        # samples per call into C
SAT = 0.999            # |x_sp| >= SAT x_sp_max counts as saturated


@dataclass(frozen=True)
class LoopSpec:
    """A compiled closed loop, as names: enough to drive it without the model."""
    module: str
    path: str
    loop: str
    plant: str
    controller: str
    exo: tuple[str, ...]
    log: tuple[str, ...]


@dataclass(frozen=True)
class Job:
    plan: cases.Plan
    loops: dict            # controller -> LoopSpec


def loop_spec(ext: binding.Extension, controller: str) -> LoopSpec:
    L = ext.model.loop(controller)
    return LoopSpec(ext.path.stem.split(".")[0], str(ext.path), L.name, L.plant.name, controller,
                    tuple(s.name for s in L.exo), tuple(L.log_names()))


_MODULES: dict = {}    # per process: module name -> imported extension module


def _module(spec: LoopSpec, study: Study):
    if spec.module not in _MODULES:
        if not Path(spec.path).exists():
            # a worker without the client's cache: build once here, same digest or fail
            from .. import generate
            ext = binding.load(generate.build_model(study.base))
            if ext.path.stem.split(".")[0] != spec.module:
                raise RuntimeError(f"worker built {ext.path.name}, the client {spec.module}: "
                                   "different compiler or Python; use one environment")
            path = ext.path
        else:
            path = Path(spec.path)
        _MODULES[spec.module] = binding.import_module(spec.module, path)
    return _MODULES[spec.module]


class Loop:
    """The generated <loop>_run with its four structs, filled from dicts."""

    def __init__(self, spec: LoopSpec, study: Study):
        mod = _module(spec, study)
        self.spec, self.ffi, self.lib = spec, mod.ffi, mod.lib
        f = self.ffi
        self.pp, self.px = f.new(f"{spec.plant}_params_t *"), f.new(f"{spec.plant}_state_t *")
        self.cp, self.cx = f.new(f"{spec.controller}_params_t *"), f.new(f"{spec.controller}_state_t *")
        getattr(self.lib, f"{spec.plant}_init")(self.pp, self.px)
        getattr(self.lib, f"{spec.controller}_init")(self.cp, self.cx)
        self._run = getattr(self.lib, f"{spec.loop}_run")

    def start(self, plant: dict, ctrl: dict) -> None:
        """Every parameter set (nothing left from a previous case), then reset."""
        for k, v in plant.items():
            setattr(self.pp, k, v)
        for k, v in ctrl.items():
            setattr(self.cp, k, v)
        getattr(self.lib, f"{self.spec.plant}_reset")(self.pp, self.px)
        getattr(self.lib, f"{self.spec.controller}_reset")(self.cp, self.cx)

    def run(self, E: np.ndarray) -> np.ndarray:
        """The log of len(E) samples (a buffer reused by the next call: copy to keep it)."""
        E = np.ascontiguousarray(E, dtype=np.float64)
        if getattr(self, "_buf", None) is None or self._buf.shape[0] < E.shape[0]:
            self._buf = np.empty((E.shape[0], len(self.spec.log)))
        log = self._buf[:E.shape[0]]                   # C writes every field of every row
        f, n = self.ffi, self.spec.loop
        self._run(self.pp, self.px, self.cp, self.cx, f.cast(f"{n}_exo_t *", f.from_buffer(E)),
                  f.cast(f"{n}_log_t *", f.from_buffer(log, require_writable=True)), E.shape[0])
        return log


_LOOPS: dict = {}


def _loop(job: Job, controller: str) -> Loop:
    spec = job.loops[controller]
    key = (spec.module, controller)
    if key not in _LOOPS:
        _LOOPS[key] = Loop(spec, job.plan.study)
    return _LOOPS[key]


_DIST: dict = {}       # per process: the disturbance record, the same for every case of a T


def _disturbance(T: float, n: int) -> np.ndarray:
    if (T, n) not in _DIST:
        if len(_DIST) > 8:
            _DIST.clear()
        _DIST[(T, n)] = disturbance(np.arange(n) * T)
        _DIST[(T, n)].flags.writeable = False
    return _DIST[(T, n)]


def exogenous(study: Study, i: int, T: float, n: int, names) -> dict[str, np.ndarray]:
    """Road, disturbance and sensor noise of case i (the same for every controller)."""
    ss = cases.streams(study, i)
    out = {}
    if study.road["kind"] == "iso8608":
        level = signals.iso8608_velocity_psd(study.road["class"], study.road["speed"])
        lo, hi = (b * study.road["speed"] for b in signals.ISO8608_BAND)
        out["xr_dot"] = signals.spectral_synthesis(lambda f: np.where((f >= lo) & (f <= hi), level, 0.0),
                                                   n, T, np.random.default_rng(ss["road"]))
    if study.disturbance:
        out["d"] = _disturbance(T, n)
    if study.noise:
        for name in names:
            s = signals.noise_for(name)
            if s is not None:
                # child k of the noise stream for NOISE_NAMES[k]: the same noise on a
                # sensor whichever controllers the study runs, drawn only when needed
                k = NOISE_NAMES.index(name)
                seq = np.random.SeedSequence(study.seed, spawn_key=ss["noise"].spawn_key + (k,))
                out[name] = s * np.random.default_rng(seq).standard_normal(n)
    return out


NOISE_NAMES = ("n_stroke", "n_acc_w", "n_acc_c", "n_F", "n_v", "n_X1", "n_X2", "n_X3", "n_X4")


class _Acc:
    """Running sums over the measured window [skip, n) and the whole run."""

    def __init__(self):
        self.ss = {"acc_c": 0.0, "tyre": 0.0, "ferr": 0.0}
        self.m = 0
        self.sat = 0
        self.faults = 0
        self.finite = True


def _sumsq(x: np.ndarray) -> float:
    """Sum of squares in a fixed order.  Not np.dot: BLAS picks its kernel by the
    array's alignment, so the last bit would depend on where the buffer lies."""
    return float(np.cumsum(x * x)[-1])


def run_case(job: Job, controller: str, i: int, keep_log: bool = False, exo: dict | None = None):
    """One case under one controller: (row, full log or None).  exo: the case's
    exogenous records if already drawn (they are the same for every controller)."""
    plan = job.plan
    study = plan.study
    vals = cases.values(study, i)
    plant_p, ctrl_p = cases.params(plan, controller, vals)
    T = plant_p["T"]
    n = int(round(study.duration / T))
    skip = int(round(study.skip / T))
    loop = _loop(job, controller)
    spec = loop.spec
    if exo is None:
        exo = case_exogenous(job, i, T, n)
    E = np.zeros((n, len(spec.exo)))
    for j, name in enumerate(spec.exo):
        if name in exo:
            E[:, j] = exo[name]
    col = {nm: j for j, nm in enumerate(spec.log)}
    # the columns the metrics read, gathered once per chunk into contiguous rows;
    # the rig's state: a diverging loop shows there first (NaN or inf)
    want = ["plant.acc_c", "plant.tyre", "plant.F_m", "ctrl.F_d", "ctrl.x_sp", "ctrl.fault"]
    idx = [col[c] for c in want] + [j for j, c in enumerate(spec.log) if c.startswith("x.")]
    x_lim = SAT * plant_p["x_sp_max"]
    loop.start(plant_p, ctrl_p)
    acc = _Acc()
    logs = []
    last = None
    for a in range(0, n, CHUNK):
        log = loop.run(E[a:a + CHUNK])
        if keep_log:
            logs.append(log.copy())
        g = np.ascontiguousarray(log[:, idx].T)
        acc_c, tyre, F_m, F_d, x_sp, fault = g[:6]
        acc.finite &= bool(np.isfinite(g).all())
        acc.faults += int(np.count_nonzero(fault))
        w = slice(max(skip - a, 0), None)
        if len(acc_c[w]):
            fe = F_m[w] - F_d[w]
            acc.ss["acc_c"] += _sumsq(acc_c[w])
            acc.ss["tyre"] += _sumsq(tyre[w])
            acc.ss["ferr"] += _sumsq(fe)
            acc.sat += int(np.count_nonzero(np.abs(x_sp[w]) >= x_lim))
            acc.m += len(acc_c[w])
        last = log[-1].copy()
    row = {"case": i, "controller": controller, **vals}
    m = max(acc.m, 1)
    row["rms_acc_c"] = (acc.ss["acc_c"] / m) ** 0.5
    row["rms_tyre"] = (acc.ss["tyre"] / m) ** 0.5
    row["rms_force_err"] = (acc.ss["ferr"] / m) ** 0.5
    row["sat_frac"] = acc.sat / m
    if controller.endswith("marc"):
        # theta_1 = beta_true / beta_nom and k_f of the rig: what MARC estimates
        theta_1 = plant_p["beta"] / ctrl_p["beta"]
        row["est_err"] = abs(float(last[col["ctrl.theta_hat"]]) - theta_1)
        row["est_kf_err"] = abs(float(last[col["ctrl.k_f_hat"]]) - plant_p["k_f"])
    else:
        row["est_err"] = row["est_kf_err"] = float("nan")
    row["faults"] = acc.faults
    row["stable"] = bool(acc.finite and acc.faults == 0)
    row = {k: v for k, v in row.items() if k in ("case", "controller", *vals) or k in study.metrics}
    return row, (np.concatenate(logs) if keep_log else None)


def case_exogenous(job: Job, i: int, T: float, n: int) -> dict[str, np.ndarray]:
    names = sorted({e for spec in job.loops.values() for e in spec.exo if e in NOISE_NAMES})
    return exogenous(job.plan.study, i, T, n, names)


def run_batch(job: Job, batch: list[int]) -> list[dict]:
    """The task a worker runs: every controller on every case of the batch."""
    study = job.plan.study
    rows = []
    for i in batch:
        T = cases.params(job.plan, study.controllers[0], cases.values(study, i))[0]["T"]
        exo = case_exogenous(job, i, T, int(round(study.duration / T)))
        rows += [run_case(job, c, i, exo=exo)[0] for c in study.controllers]
    return rows
