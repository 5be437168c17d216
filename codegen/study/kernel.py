"""Running cases: what a worker does with plain data.

A worker imports the compiled extension the client built, by its digest-named
path in the extension cache (no CasADi model, no compiler); only when that file
is missing (a worker on another file system) does it build it from the
configuration, and it checks the digest matches.  The closed loop is driven
through the extension's own init/reset/run by binding.ChunkedLoop, from names
alone; long cases run in chunks of CHUNK samples with the metrics accumulated and
buffers reused, so memory per case is bounded (the road is one FFT record only in
studies up to ROAD_FFT_SECONDS long).  What a controller's law estimates (its
estimation metrics) comes with its loop's names from the client (LoopSpec).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import binding, comfort, extension, spec as systems_spec
from .. import exogenous as rig_signals   # (kernel.exogenous is this module's function)
from ..memo import Memo
from ..models.law import Estimate
from ..experiments import metrics as exp_metrics
from . import cases
from .spec import ESTIMATION_METRICS, HEALTH_METRICS, RATIO_METRICS, SINE_METRICS, Study, ratio_metric

CHUNK = binding.CHUNK
SAT = 0.999            # |x_sp| >= SAT x_sp_max counts as saturated
# The noise of every rig sensor, numbered once (child k of a case's noise stream is
# the sensor SENSOR_NOISE[k]'s, whichever controllers the study runs).
NOISE_NAMES = systems_spec.SENSOR_NOISE


@dataclass(frozen=True)
class LoopSpec(binding.LoopNames):
    """A compiled closed loop as names (binding.LoopNames), the extension module that
    holds it, and what its controller's law estimates: enough for a worker."""
    module: str = ""
    path: str = ""
    estimates: tuple[Estimate, ...] = ()


@dataclass(frozen=True)
class Job:
    plan: cases.Plan
    loops: dict            # controller -> LoopSpec


def loop_spec(ext: extension.Extension, controller: str) -> LoopSpec:
    L = ext.model.loop(controller)
    law = ext.model.block(controller).spec.law
    return LoopSpec(loop=L.name, plant=L.plant.name, controller=controller,
                    exo=tuple(s.name for s in L.exo), log=tuple(L.log_names()),
                    module=ext.path.stem.split(".")[0], path=str(ext.path), estimates=law.estimates)


# Per process, bounded: the imported extension modules, the chunk records shared by
# loops of the same exogenous inputs, and the loops themselves.
_MODULES = Memo(4, "module name -> imported extension module")
_EXO = Memo(16, "(module, exogenous names) -> the chunk record")
_LOOPS = Memo(64, "(module, controller) -> Loop")


def _module(spec: LoopSpec, study: Study):
    def load():
        if not Path(spec.path).exists():
            # a worker without the client's cache: build once here, same digest or fail
            from .. import generate
            ext = extension.load(generate.build_model(study.base))
            if ext.path.stem.split(".")[0] != spec.module:
                raise RuntimeError(f"worker built {ext.path.name}, the client {spec.module}: "
                                   "different compiler or Python; use one environment")
            path = ext.path
        else:
            path = Path(spec.path)
        return extension.import_module(spec.module, path)
    return _MODULES.get(spec.module, load)


class Loop:
    """A case's closed loop on a worker: the generated loop driven chunk by chunk
    (binding.ChunkedLoop; loops with the same exogenous inputs share one chunk
    record, filled once a chunk), and the columns its metrics read."""

    def __init__(self, spec: LoopSpec, study: Study):
        mod = _module(spec, study)
        self.spec, self.ffi, self.lib = spec, mod.ffi, mod.lib
        E = _EXO.get((spec.module, spec.exo), lambda: np.zeros((CHUNK, len(spec.exo))))
        self.chunked = binding.ChunkedLoop(mod.ffi, mod.lib, spec, E=E)
        self.pp, self.px, self.cp, self.cx = (self.chunked.pp, self.chunked.px,
                                              self.chunked.cp, self.chunked.cx)
        self.E, self.log = self.chunked.E, self.chunked.L
        self.col = {nm: j for j, nm in enumerate(spec.log)}
        self.T = math.nan                  # the case's sample period, set by start()
        # the columns the metrics read; the rig's state, where a diverging loop shows first.
        # A force loop alone has no ctrl.F_d: its command is the exogenous F_d.
        self.metric_src = [(False, self.col[c]) if c in self.col else (True, spec.exo.index(c.split(".")[1]))
                           for c in METRIC_COLUMNS]
        xs = [j for j, c in enumerate(spec.log) if c.startswith("x.")]
        self.state_cols = slice(xs[0], xs[-1] + 1) if xs == list(range(xs[0], xs[-1] + 1)) else xs
        self.G = np.empty((len(METRIC_COLUMNS), CHUNK))    # metric columns gathered, a row each

    def start(self, plant: dict, ctrl: dict) -> None:
        """Every parameter set (nothing left from a previous case), then reset."""
        binding.configure(self.lib, [(self.spec.plant, self.pp, self.px, plant),
                                     (self.spec.controller, self.cp, self.cx, ctrl)], self.ffi)
        self.T = float(plant["T"])

    def run(self, m: int) -> np.ndarray:
        """The log of the first m rows of self.E (a view of self.log, overwritten by
        the next call: copy to keep it)."""
        return self.chunked.run(m)


def _loop(job: Job, controller: str, variant: str = "") -> Loop:
    """The loop of a controller (variant "frozen": a second instance, its own structs)."""
    spec = job.loops[controller]
    return _LOOPS.get((spec.module, controller, variant), lambda: Loop(spec, job.plan.study))


def frozen_params(spec: LoopSpec, plant: dict, ctrl: dict) -> dict:
    """A controller's parameters with its estimates frozen at the rig's truth: each
    estimate's initial value (<output>0, e.g. theta_hat0, k_f_hat0) set to the truth
    and the adaptation off."""
    p = dict(ctrl)
    for e in spec.estimates:
        if e.output + "0" in p:
            p[e.output + "0"] = e.truth(plant, ctrl)
    if "adapt" in p:
        p["adapt"] = 0.0
    return p


_DIST = Memo(8, "(T, n) -> the disturbance record, the same for every case of a T")
DIST_CACHE = 1 << 20   # samples: longer records are computed chunk by chunk (memory bounded)


def _disturbance(T: float, n: int, a: int, m: int) -> np.ndarray:
    """Samples a..a+m of the disturbance (the same values whether cached or not)."""
    if n > DIST_CACHE:
        return rig_signals.disturbance(np.arange(a, a + m) * T)

    def make() -> np.ndarray:
        d = rig_signals.disturbance(np.arange(n) * T)
        d.flags.writeable = False
        return d
    return _DIST.get((T, n), make)[a:a + m]


# The road of a study of up to ROAD_FFT_SECONDS: one FFT per case, exact band edges
# (8 bytes a sample, about three times that while it is made: 8 MB at 5 kHz); longer
# studies: the band-pass filtered white noise of rig_signals.BandWhite, chunk by chunk
# (memory bounded).  Decided by the duration, not the sample count, so the cases of
# one study (a grid of T included) all have the same road model.
ROAD_FFT_SECONDS = 200.0


class Exogenous:
    """Road, disturbance and sensor noise of case i (the same for every controller),
    chunk by chunk: the noise is drawn as it is used (one generator per sensor, so a
    chunk's draw continues the sensor's stream); the road is synthesised whole by
    one FFT in studies up to ROAD_FFT_SECONDS long, beyond drawn chunk by chunk too
    (rig_signals.BandWhite, its filter state carried): memory per case is bounded."""

    def __init__(self, study: Study, i: int, T: float, n: int, names, f: float | None = None,
                 noise_scale: float = 1.0):
        ss = cases.streams(study, i)
        self.study, self.T, self.n = study, T, n
        # [study.sine]: input += amplitude sin(w t), and sin(w t), cos(w t) kept per
        # chunk for the fit (f: the case's sine.f, else the study's)
        self.sine = None
        if study.sine is not None:
            f = study.sine.get("f") if f is None else f
            self.sine = (study.sine["input"], study.sine["amplitude"], 2 * np.pi * f)
        self.basis = None
        self.road = self.road_gen = None
        if study.road["kind"] == "iso8608":
            level = rig_signals.iso8608_velocity_psd(study.road["class"], study.road["speed"])
            lo, hi = (b * study.road["speed"] for b in rig_signals.ISO8608_BAND)
            rng = np.random.default_rng(ss["road"])
            if study.duration <= ROAD_FFT_SECONDS:
                self.road = rig_signals.spectral_synthesis(lambda f: np.where((f >= lo) & (f <= hi), level, 0.0),
                                                       n, T, rng)
            else:
                self.road_gen = rig_signals.BandWhite(level, lo, hi, T, rng)
        self.noise = []
        if study.noise:
            for name in names:
                s = rig_signals.noise_for(name, study.base)     # the study's [mainloop] R
                if s is not None:
                    s = s * noise_scale                         # a case's noise.scale (1: as is)
                    # child k of the noise stream for NOISE_NAMES[k]: the same noise on a
                    # sensor whichever controllers the study runs, drawn only when needed
                    k = NOISE_NAMES.index(name)
                    seq = np.random.SeedSequence(study.seed, spawn_key=ss["noise"].spawn_key + (k,))
                    self.noise.append((name, s, np.random.default_rng(seq), np.empty(CHUNK)))

    def chunk(self, a: int, m: int) -> dict[str, np.ndarray]:
        """Samples a..a+m (chunks in order: the noise streams advance)."""
        out = {}
        if self.road is not None:
            out["xr_dot"] = self.road[a:a + m]
        elif self.road_gen is not None:
            out["xr_dot"] = self.road_gen.next(m)
        if self.sine is not None:
            name, amp, w = self.sine
            wt = w * (np.arange(a, a + m) * self.T)
            s = np.sin(wt)
            self.basis = (s, np.cos(wt))
            out[name] = amp * s if name not in out else out[name] + amp * s
        if self.study.disturbance:
            out["d"] = _disturbance(self.T, self.n, a, m)
        for name, s, rng, buf in self.noise:
            x = rng.standard_normal(m, out=buf[:m])
            x *= s
            out[name] = x
        return out


def exogenous(study: Study, i: int, T: float, n: int, names, f: float | None = None,
              noise_scale: float = 1.0) -> dict[str, np.ndarray]:
    """The whole exogenous records of case i (what the chunks are slices of)."""
    ex = Exogenous(study, i, T, n, names, f, noise_scale)
    # (a chunk's noise lies in a buffer the next chunk overwrites: copied)
    parts = [{k: v.copy() for k, v in ex.chunk(a, min(CHUNK, n - a)).items()} for a in range(0, n, CHUNK)]
    return {k: np.concatenate([p[k] for p in parts]) for k in (parts[0] if parts else {})}


METRIC_COLUMNS = ("plant.acc_c", "plant.tyre", "plant.F_m", "ctrl.F_d", "ctrl.x_sp", "ctrl.fault")


class _Acc:
    """Running sums of one controller's run over the measured window [skip, n)."""

    def __init__(self, loop: Loop, skip: int, x_lim: float, metrics=(), fit: str | None = None,
                 F_max: float = math.inf):
        self.loop, self.skip, self.x_lim = loop, skip, x_lim
        self.ss = [0.0, 0.0, 0.0]          # acc_c, tyre, F_m - F_d
        self.m = 0
        self.sat = 0
        self.faults = 0
        self.finite = True
        # what only some studies ask for: F_m - F_df (the law's tracking of its filtered
        # command) and the sums of the sine fit's normal equations (sin, cos, 1 against y)
        self.track = (loop.col["plant.F_m"], loop.col["ctrl.F_df"]) if "rms_track_err" in metrics else None
        self.ss_track = 0.0
        self.fit = loop.col[fit] if fit is not None else None
        self.fs = np.zeros(9)              # ss sc s cc c 1 sy cy y
        self.buf = np.empty(CHUNK) if self.track or self.fit is not None else None
        # issue 23: ride as ISO 2631-1 weights it, the loop's health (the whole run), the
        # estimator's excitation
        want = set(metrics)
        T = loop.T
        self.wk = comfort.Weighted("Wk", T, skip) if "rms_acc_c_wk" in want else None
        self.health = None
        if want & set(HEALTH_METRICS):
            self.health = exp_metrics.HealthMeter(T, x_lim / SAT, F_max)
            self.h_cols = [loop.col[c] for c in ("ctrl.z1", "plant.F_m", "ctrl.x_sp", "ctrl.fault")]
        self.exc = loop.col.get("ctrl.excited") if "excited_frac" in want else None
        self.exc_sum = 0.0

    def add(self, log: np.ndarray, a: int, basis=None) -> None:
        """A chunk's log (rows a.. of the run); basis: the chunk's (sin w t, cos w t)."""
        L, m = self.loop, len(log)
        G = L.G[:, :m]
        for r, (from_exo, c) in enumerate(L.metric_src):
            G[r] = L.E[:m, c] if from_exo else log[:, c]
        # the rig's state cannot come back from inf or NaN (every RK4 stage adds the
        # state to itself), so its last row tells for the whole chunk
        self.finite &= bool(np.isfinite(G).all()) and bool(np.isfinite(log[-1, L.state_cols]).all())
        self.faults += int(np.count_nonzero(G[5]))
        if self.wk is not None:
            self.wk.add(G[0])
        if self.health is not None:
            self.health.add(*(log[:, c] for c in self.h_cols))
        w0 = max(self.skip - a, 0)
        if self.exc is not None and w0 < m:
            self.exc_sum += float(np.add.reduce(log[w0:, self.exc]))
        if w0 >= m:
            return
        W = G[:, w0:]
        np.subtract(W[2], W[3], out=W[2])
        np.square(W[:3], out=W[:3])
        # numpy's pairwise sum: a fixed order whatever the buffer's address (tested);
        # not np.dot, whose BLAS kernel depends on the alignment and the thread count
        for r, s in enumerate(np.add.reduce(W[:3], axis=1)):
            self.ss[r] += float(s)
        np.abs(W[4], out=W[4])
        self.sat += int(np.count_nonzero(W[4] >= self.x_lim))
        self.m += m - w0
        if self.track:
            e = np.subtract(log[w0:, self.track[0]], log[w0:, self.track[1]], out=self.buf[:m - w0])
            np.square(e, out=e)
            self.ss_track += float(np.add.reduce(e))
        if self.fit is not None:
            y = self.buf[:m - w0]
            y[:] = log[w0:, self.fit]
            sn, cs = basis[0][w0:], basis[1][w0:]
            self.fs += [np.add.reduce(sn * sn), np.add.reduce(sn * cs), np.add.reduce(sn),
                        np.add.reduce(cs * cs), np.add.reduce(cs), m - w0,
                        np.add.reduce(sn * y), np.add.reduce(cs * y), np.add.reduce(y)]

    def sine_fit(self) -> tuple[float, float]:
        """(amplitude, phase rad) of the least-squares a sin + b cos + c of the output
        over the window: experiments.signals.sine_fit's model, by its normal equations."""
        ss, sc, s, cc, c, n, sy, cy, y = self.fs
        a, b, _ = np.linalg.solve([[ss, sc, s], [sc, cc, c], [s, c, n]], [sy, cy, y])
        return math.hypot(a, b), math.atan2(b, a)


def run_cases(job: Job, i: int, controllers, keep_log: bool = False) -> list:
    """Case i under each controller, chunk by chunk (a chunk's exogenous record is
    drawn once and run by every controller): [(row, full log or None)].  A
    controller's row depends only on the case, not on the others run beside it."""
    plan = job.plan
    study = plan.study
    vals = cases.values(study, i)
    setup = [(c, *cases.params(plan, c, vals)) for c in controllers]
    T = setup[0][1]["T"]
    if any(p["T"] != T for _, p, _ in setup):
        raise ValueError("the controllers of a case share the sample period")
    n = int(round(study.duration / T))
    skip = int(round(study.skip / T))
    k_at = min(n, max(1, int(round((study.at if study.at is not None else 0.5 * study.duration) / T)))) - 1
    ex = Exogenous(study, i, T, n, _noise_names(job), vals.get("sine.f"), vals.get("noise.scale", 1.0))
    fit = study.sine["output"] if study.sine and any(m in study.metrics for m in SINE_METRICS) else None
    # each controller, and with [study] frozen = true those that estimate also with their
    # estimates frozen at the truth (a second loop instance)
    variants = [(c, "", plant_p, ctrl_p) for c, plant_p, ctrl_p in setup]
    if study.frozen:
        variants += [(c, "frozen", plant_p, frozen_params(job.loops[c], plant_p, ctrl_p))
                     for c, plant_p, ctrl_p in setup if job.loops[c].estimates]
    runs = []
    for c, variant, plant_p, ctrl_p in variants:
        loop = _loop(job, c, variant)
        loop.start(plant_p, ctrl_p)
        runs.append((loop, _Acc(loop, skip, SAT * plant_p["x_sp_max"], study.metrics, fit,
                                float(ctrl_p.get("F_max", math.inf))),
                     [] if keep_log else None))
    last, at = {}, {}
    for a in range(0, n, CHUNK):
        m = min(CHUNK, n - a)
        sig = ex.chunk(a, m)
        filled = set()
        for loop, acc, logs in runs:
            if id(loop.E) not in filled:
                binding.exogenous_matrix(loop.spec.exo, sig, m, out=loop.E[:m])
                filled.add(id(loop.E))
            log = loop.run(m)
            acc.add(log, a, ex.basis)
            if logs is not None:
                logs.append(log.copy())
            last[id(loop)] = log[-1].copy()
            if a <= k_at < a + m:
                at[id(loop)] = log[k_at - a].copy()
    out = []
    for (c, variant, plant_p, ctrl_p), (loop, acc, logs) in zip(variants, runs):
        row = {"case": i, "controller": c, **vals}
        if study.frozen:
            row["frozen"] = variant == "frozen"
        m = max(acc.m, 1)
        row["rms_acc_c"], row["rms_tyre"], row["rms_force_err"] = ((s / m) ** 0.5 for s in acc.ss)
        row["sat_frac"] = acc.sat / m
        row["rms_track_err"] = (acc.ss_track / m) ** 0.5
        if fit is not None:
            amp, ph = acc.sine_fit()
            row["gain_db"] = float(20 * np.log10(amp / study.sine["amplitude"]))
            row["phase_deg"] = float(np.degrees(ph))
        for metric in ESTIMATION_METRICS:       # NaN for a law that does not estimate it
            row[metric] = float("nan")
        for metric in RATIO_METRICS + tuple(r + "_at" for r in RATIO_METRICS) + ("runoff", "excited_frac",
                                                                                   "theta_sd"):
            row[metric] = float("nan")
        end = last[id(loop)]
        for e in loop.spec.estimates:           # what the law estimates, against the rig's truth
            col = loop.col["ctrl." + e.output]
            truth = e.truth(plant_p, ctrl_p)
            row[e.metric] = abs(float(end[col]) - truth)
            r = ratio_metric(e)
            row[r] = float(end[col]) / truth if truth else float("nan")
            row[r + "_at"] = float(at[id(loop)][col]) / truth if truth else float("nan")
            if e.nominal and e.output + "0" in ctrl_p:
                # a run-off: the normalised estimate ended below where it started
                row["runoff"] = float(end[col] < ctrl_p[e.output + "0"])
        if acc.exc is not None:
            row["excited_frac"] = acc.exc_sum / m
        if "ctrl.theta_sd" in loop.col:
            row["theta_sd"] = float(end[loop.col["ctrl.theta_sd"]])
        row["rms_acc_c_wk"] = acc.wk.rms() if acc.wk is not None else float("nan")
        if acc.health is not None:
            h = acc.health.result()
            row["healthy"] = bool(h["healthy"])
            row["z1_ratio"] = float("nan") if h["rms_z1_over_rms_F_m"] is None else h["rms_z1_over_rms_F_m"]
            row["onset_s"] = float("nan") if h["onset_s"] is None else h["onset_s"]
            row["rms_z1"] = h["rms_z1_N"]
        row["faults"] = acc.faults
        row["stable"] = bool(acc.finite and acc.faults == 0)
        row = {k: v for k, v in row.items()
               if k in ("case", "controller", "frozen", *vals) or k in study.metrics}
        out.append((row, np.concatenate(logs) if logs is not None else None))
    return out


def run_case(job: Job, controller: str, i: int, keep_log: bool = False):
    """One case under one controller: (row, full log or None), the row run_batch gives."""
    return run_cases(job, i, [controller], keep_log)[0]


def _noise_names(job: Job) -> list[str]:
    return sorted({e for spec in job.loops.values() for e in spec.exo if e in NOISE_NAMES})


def run_batch(job: Job, batch: list[int]) -> list[dict]:
    """The task a worker runs: every controller on every case of the batch."""
    return [row for i in batch for row, _ in run_cases(job, i, job.plan.study.controllers)]
