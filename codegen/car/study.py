"""The full-car study: the car systems over a grid of ISO 8608 road classes and speeds,
each corner's rig drawn around the nominal one (per-corner parameter spread), on the
study engine's executors (serial, processes, Dask), one Parquet row per case and
controller, a summary and plots.

The file is an ordinary configuration (with [codegen] systems = "car" implied) plus

    [car_study]
    controllers = ["car_lq_marc", "car_sky_marc"]
    duration = 6.0          # s per case          skip = 1.0   # s left out of the metrics
    seed = 22               replicates = 2        # cases per (class, speed)
    road_class = ["B", "C", "D"]
    speed = [10.0, 20.0, 30.0]                    # m/s
    coherence = 0.0         # left/right tracks (codegen.exogenous.car_roads)

    [car_study.spread]      # each corner's true value = nominal x U(1 - s, 1 + s)
    beta = 0.3              # (keys: those [vehicle.corners.*] may override)

Case i is (class, speed, replicate) = the grid point i // replicates, then its
replicate; SeedSequence(seed, spawn_key=(i,)) gives it independent streams for the
spread, the road and the noise, so a row depends on nothing but (study, i).  The
controllers stay designed for the nominal corner (the spread is the rig's only).
`marc-codegen study run --config FILE` runs it (codegen.study.command hands a file with
[car_study] over to main() here).
"""
from __future__ import annotations

import hashlib
import itertools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import binding, config, exogenous, extension, generate, userfile
from ..config import ConfigError
from ..models.car import CORNERS
from . import metrics, vehicle
from .spec import BY_NAME, SYSTEMS

TABLE = "car_study"
KEYS = {"controllers", "duration", "skip", "seed", "replicates", "road_class", "speed", "coherence", "spread"}
MAX_DURATION = 200.0       # s: one FFT road record per case (exogenous.car_roads)
MAX_CASES = 100000
STREAMS = ("spread", "road", "noise")


@dataclass(frozen=True)
class CarStudy:
    text: str
    source: str
    base: config.Config
    controllers: tuple[str, ...]
    duration: float
    skip: float
    seed: int
    replicates: int
    road_classes: tuple[str, ...]
    speeds: tuple[float, ...]
    coherence: float
    spread: tuple[tuple[str, float], ...]

    @property
    def n(self) -> int:
        return len(self.road_classes) * len(self.speeds) * self.replicates

    @property
    def digest(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]

    @property
    def spread_keys(self) -> list[str]:
        """The result columns of the drawn factors: fl.beta, ..., rr.tau."""
        return [f"{c}.{k}" for c in CORNERS for k, _ in self.spread]


def _num(key, v, lo=None, positive=False):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ConfigError(f"{key}: must be a finite number, got {config.show(v)}")
    if positive and not v > 0:
        raise ConfigError(f"{key}: must be > 0, got {v!r}")
    if lo is not None and not v >= lo:
        raise ConfigError(f"{key}: must be >= {lo:g}, got {v!r}")
    return float(v)


def _int(key, v, lo):
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise ConfigError(f"{key}: must be an integer >= {lo}, got {config.show(v)}")
    return v


def _list(key, v, what):
    v = [v] if isinstance(v, (str, int, float)) and not isinstance(v, bool) else v
    if not isinstance(v, list) or not v or len(set(map(repr, v))) != len(v):
        raise ConfigError(f"{key}: must be a non-empty array of distinct {what}, got {config.show(v)}")
    return v


def parse(text: str, source: str = "<car study>") -> CarStudy:
    raw = userfile.parse_toml(text, config.show_path(source), ConfigError, config.show)
    st = raw.pop(TABLE, None)
    if not isinstance(st, dict):
        raise ConfigError(f"{TABLE}: missing table [{TABLE}]")
    raw.setdefault("codegen", {})
    if isinstance(raw["codegen"], dict):
        raw["codegen"].setdefault("systems", "car")
    base = config.from_table(raw, source)
    if base["codegen"]["systems"] != "car":
        raise ConfigError(f"codegen.systems: a car study runs the car systems, got {base['codegen']['systems']!r}")
    for k in st:
        if k not in KEYS:
            raise ConfigError(f"{TABLE}.{k}: unknown key (known: {', '.join(sorted(KEYS))})")
    ctrls = _list(f"{TABLE}.controllers", st.get("controllers", ["car_lq_marc", "car_sky_marc"]), "names")
    for c in ctrls:
        if c not in BY_NAME:
            raise ConfigError(f"{TABLE}.controllers: {config.show(c)} is not a car system (known: "
                              f"{', '.join(BY_NAME)})")
    duration = _num(f"{TABLE}.duration", st.get("duration", 6.0), positive=True)
    if duration > MAX_DURATION:
        raise ConfigError(f"{TABLE}.duration: at most {MAX_DURATION:g} s (one FFT road record per case), "
                          f"got {duration!r}")
    skip = _num(f"{TABLE}.skip", st.get("skip", min(1.0, 0.2 * duration)), lo=0.0)
    if not skip < duration:
        raise ConfigError(f"{TABLE}.skip: must be < {TABLE}.duration ({skip!r} >= {duration!r})")
    classes = _list(f"{TABLE}.road_class", st.get("road_class", ["C"]), "classes")
    for c in classes:
        if c not in exogenous.ISO8608_GD0:
            raise ConfigError(f"{TABLE}.road_class: {config.show(c)} is not an ISO 8608 class (A..H)")
    speeds = [_num(f"{TABLE}.speed", v, positive=True) for v in
              _list(f"{TABLE}.speed", st.get("speed", [20.0]), "speeds")]
    coherence = _num(f"{TABLE}.coherence", st.get("coherence", 0.0), lo=0.0)
    if coherence > 1:
        raise ConfigError(f"{TABLE}.coherence: must lie in [0, 1], got {coherence!r}")
    spread = st.get("spread", {})
    if not isinstance(spread, dict):
        raise ConfigError(f"{TABLE}.spread: must be a table, got {config.show(spread)}")
    for k, s in spread.items():
        if k not in vehicle.OVERRIDABLE:
            raise ConfigError(f"{TABLE}.spread.{config.show(k)[1:-1]}: not a corner value (known: "
                              f"{', '.join(vehicle.OVERRIDABLE)})")
        s = _num(f"{TABLE}.spread.{k}", s, lo=0.0)
        if not s < 1:
            raise ConfigError(f"{TABLE}.spread.{k}: must be < 1 (factor 1 +- s stays positive), got {s!r}")
    study = CarStudy(text=text, source=source, base=base, controllers=tuple(ctrls), duration=duration,
                     skip=skip, seed=_int(f"{TABLE}.seed", st.get("seed", 0), 0),
                     replicates=_int(f"{TABLE}.replicates", st.get("replicates", 1), 1),
                     road_classes=tuple(classes), speeds=tuple(speeds), coherence=coherence,
                     spread=tuple((k, float(s)) for k, s in spread.items()))
    if study.n > MAX_CASES:
        raise ConfigError(f"{TABLE}.replicates: {study.n} cases, at most {MAX_CASES}")
    return study


def _read(path) -> str:
    return userfile.read_text(Path(path), "--config", "study file", config.MAX_FILE, ConfigError,
                              config.show_path(path), why=" (TOML is UTF-8)")


def is_car_study(path) -> bool:
    """Whether the study file at path is a car study (has a [car_study] table); a file
    that cannot be read or parsed is the quarter car's study reader's to refuse."""
    if path is None:
        return False
    try:
        return TABLE in userfile.parse_toml(_read(path), config.show_path(path), ConfigError)
    except ConfigError:
        return False


def load(path=None) -> CarStudy:
    if path is None:
        from importlib import resources
        res = resources.files("codegen").joinpath("studies/car_roads.toml")
        return parse(res.read_text(encoding="utf-8"), "car_roads.toml (packaged)")
    return parse(_read(path), str(path))


# --- a case -------------------------------------------------------------------------------
def streams(study: CarStudy, i: int) -> dict[str, np.random.SeedSequence]:
    return dict(zip(STREAMS, np.random.SeedSequence(study.seed, spawn_key=(i,)).spawn(len(STREAMS))))


def values(study: CarStudy, i: int) -> dict:
    """Case i: its road class, speed, replicate and each corner's spread factor."""
    point, rep = divmod(i, study.replicates)
    cls, speed = list(itertools.product(study.road_classes, study.speeds))[point]
    out = {"road_class": cls, "speed": speed, "replicate": rep}
    rng = np.random.default_rng(streams(study, i)["spread"])
    for c in CORNERS:
        for k, s in study.spread:
            out[f"{c}.{k}"] = float(1.0 + s * (2.0 * rng.random() - 1.0))
    return out


@dataclass(frozen=True)
class LoopSpec(binding.LoopNames):
    module: str = ""
    path: str = ""


@dataclass(frozen=True)
class Job:
    """Plain data for a worker: the study, the loops and the rig's nominal values."""
    study: CarStudy
    loops: dict                 # controller -> LoopSpec
    plant: dict                 # the car rig's configured parameters
    corners: dict               # corner -> its nominal rig values (vehicle.corner_rig)
    static_mass: dict           # corner -> the body mass it carries
    T: float


def plant_params(job: Job, vals: dict) -> dict:
    p = dict(job.plant)
    for c in CORNERS:
        for k, _ in job.study.spread:
            p[f"{c}_{k}"] = job.corners[c][k] * vals[f"{c}.{k}"]
    return p


def exogenous_record(job: Job, i: int, exo: tuple[str, ...], n: int) -> dict[str, np.ndarray]:
    """Roads, disturbance and sensor noise of case i (the same for every controller)."""
    study, vals = job.study, values(job.study, i)
    ss = streams(study, i)
    road_seed = int(ss["road"].generate_state(1)[0])
    roads = exogenous.car_roads(study.duration, job.T, vals["road_class"], vals["speed"],
                                float(study.base["vehicle"]["wheelbase"]), study.coherence, road_seed)
    out = {f"xr_dot_{c}": roads[c] for c in CORNERS}
    d = exogenous.disturbance(np.arange(n) * job.T)
    out |= {f"d_{c}": d for c in CORNERS}
    # every car system's nominal noise (spec.Exo.std; the LQ's states are fed the truth),
    # numbered once: a sensor's noise does not depend on the study's controllers
    specs = {e.name: e for s in BY_NAME.values() for e in s.exo}
    noise = sorted(e for e in specs if specs[e].std is not None)
    for k, name in enumerate(noise):
        rng = np.random.default_rng(np.random.SeedSequence(study.seed, spawn_key=ss["noise"].spawn_key + (k,)))
        out[name] = specs[name].std * rng.standard_normal(n)
    return {k: v for k, v in out.items() if k in exo}


_MODULES: dict = {}


def _lib(spec: LoopSpec):
    if spec.module not in _MODULES:
        _MODULES.clear()                    # one extension per study: bounded
        _MODULES[spec.module] = extension.import_module(spec.module, Path(spec.path))
    return _MODULES[spec.module]


def run_case(job: Job, i: int, controllers, keep_log: bool = False) -> list:
    """Case i under each controller: [(row, log or None)]."""
    study = job.study
    vals = values(study, i)
    n = int(round(study.duration / job.T))
    skip = int(round(study.skip / job.T))
    p = plant_params(job, vals)
    k_us = {c: p[f"{c}_k_us"] for c in CORNERS}
    mass = {c: job.static_mass[c] + p[f"{c}_m_us"] for c in CORNERS}
    out = []
    names = tuple(dict.fromkeys(e for c in controllers for e in job.loops[c].exo))
    sig_all = exogenous_record(job, i, names, n)
    for c in controllers:
        spec = job.loops[c]
        mod = _lib(spec)
        loop = binding.ChunkedLoop(mod.ffi, mod.lib, spec)
        binding.configure(mod.lib, [(spec.plant, loop.pp, loop.px, p), (spec.controller, loop.cp, loop.cx, {})], mod.ffi)
        col = {name: j for j, name in enumerate(spec.log)}
        meter = metrics.CarMeter(job.T, skip, k_us, mass, p["x_sp_max"])
        need = {name: col[name] for name in metrics.columns()}
        states = [j for j, name in enumerate(spec.log) if name.startswith("x.")]
        logs = []
        for a in range(0, n, binding.CHUNK):
            m = min(binding.CHUNK, n - a)
            binding.exogenous_matrix(spec.exo, {k: v[a:a + m] for k, v in sig_all.items()}, m, out=loop.E[:m])
            log = loop.run(m)
            meter.add(log, need, states)
            if keep_log:
                logs.append(log.copy())
        row = {"case": i, "controller": c, **vals, **meter.result()}
        out.append((row, np.concatenate(logs) if keep_log else None))
    return out


def run_batch(job: Job, batch: list[int]) -> list[dict]:
    return [row for i in batch for row, _ in run_case(job, i, job.study.controllers)]


def prepare(study: CarStudy) -> tuple[Job, str]:
    """Client side, once: the model, its extension (compiled or from the cache)."""
    # in SYSTEMS order: all four give the default car build's very files (one cache entry)
    model = generate.build_model(study.base, tuple(s for s in SYSTEMS if s.name in study.controllers))
    ext = extension.load(model)
    loops = {}
    for c in study.controllers:
        L = model.loop(c)
        loops[c] = LoopSpec(loop=L.name, plant=L.plant.name, controller=c, exo=tuple(s.name for s in L.exo),
                            log=tuple(L.log_names()), module=ext.path.stem.split(".")[0], path=str(ext.path))
    cfg = study.base
    job = Job(study=study, loops=loops, plant=model.plant.defaults(),
              corners={c: vehicle.corner_rig(cfg, c) for c in CORNERS},
              static_mass={c: vehicle.static_mass(cfg, c) for c in CORNERS}, T=float(cfg["sample"]["T"]))
    return job, ext.path.stem.split(".")[0]


# --- results ------------------------------------------------------------------------------
def schema(study: CarStudy, digest: str):
    import json
    from ..study import results
    pa, _ = results._pa()
    fields = [pa.field("case", pa.int64()), pa.field("controller", pa.string()),
              pa.field("road_class", pa.string()), pa.field("speed", pa.float64()),
              pa.field("replicate", pa.int64())]
    fields += [pa.field(k, pa.float64()) for k in study.spread_keys]
    fields += [pa.field(m, pa.int64() if m == "faults" else pa.bool_() if m == "stable" else pa.float64())
               for m in metrics.METRICS]
    meta = results.metadata(study, digest)
    return pa.schema(fields, metadata={results.META: json.dumps(meta, sort_keys=True)})


def run(study: CarStudy, n: int | None = None, executor=None, *, out=None, resume: bool = False,
        progress: bool = False) -> list[dict]:
    """Cases 0..n-1 (default all), batches on the executor (None: serial); each finished
    batch a Parquet part in out (if given).  Rows sorted by case, then controller."""
    from ..study import engine, results
    n = study.n if n is None else n
    if not 1 <= n <= study.n:
        raise ConfigError(f"--n: must be in 1..{study.n} (the grid's cases), got {n}")
    done: set[int] = set()
    if out is not None:
        out = Path(out)
        if results.parts(out):
            if not resume:
                raise ConfigError(f"--out: {out} already holds results; pass --resume or another folder")
            done = results.done(out, study)
    job, digest = prepare(study)
    todo = [i for i in range(n) if i not in done]
    sch = None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        sch = schema(study, digest)
    rows: list[dict] = []
    bar = engine._bar(len(todo), progress)

    def finished(batch_rows):
        if out is not None and batch_rows:
            results.write_part(out, batch_rows, sch)
        rows.extend(batch_rows)
        bar.update(len(batch_rows) // len(study.controllers))
    try:
        parts = engine.batches(todo, max(1, min(8, math.ceil(len(todo) / 8))))
        if executor is None:
            for b in parts:
                finished(run_batch(job, b))
        else:
            futures = [executor.submit(run_batch, job, b) for b in parts]
            import concurrent.futures as cf
            for f in cf.as_completed(futures):
                finished(f.result())
    finally:
        bar.close()
    order = {c: k for k, c in enumerate(study.controllers)}
    return sorted(rows, key=lambda r: (r["case"], order[r["controller"]]))


SUMMARY_METRICS = ("a_v", "a_wz", "a_w_pitch", "a_w_roll", "peak_travel", "rms_force_err", "sat_frac")


def summary(study: CarStudy, table, digest: str) -> str:
    cols = table.to_pydict()
    ctrl = np.array(cols["controller"])
    lines = [f"# Car study {study.source}", "",
             f"{len(set(cols['case']))} cases x {len(study.controllers)} controllers, {study.duration:g} s each "
             f"(first {study.skip:g} s left out), seed {study.seed}, extension {digest}; roads ISO 8608 "
             f"{', '.join(study.road_classes)} at {', '.join(f'{v:g}' for v in study.speeds)} m/s, "
             f"left/right coherence {study.coherence:g}; per-corner spread "
             + (", ".join(f"{k} +-{100 * s:g} %" for k, s in study.spread) or "none") + ".", "",
             "| controller | metric | mean | median | p95 | max |", "|---|---|---|---|---|---|"]
    dtl = [f"dtl_{c}" for c in CORNERS]
    for c in study.controllers:
        sel = ctrl == c
        for m in SUMMARY_METRICS + ("dtl_worst",):
            x = (np.max([np.array(cols[k], float) for k in dtl], axis=0) if m == "dtl_worst"
                 else np.array(cols[m], float))[sel]
            lines.append(f"| {c} | {m} | {np.mean(x):.4g} | {np.median(x):.4g} | "
                         f"{np.percentile(x, 95):.4g} | {np.max(x):.4g} |")
        lines.append(f"| {c} | stable | {np.mean(np.array(cols['stable'])[sel]):.3f} of cases | | | |")
    lines += ["", "Mean a_v (m/s^2) per road class and speed:", "",
              "| class | speed (m/s) | " + " | ".join(study.controllers) + " |",
              "|---|---|" + "---|" * len(study.controllers)]
    cls, spd = np.array(cols["road_class"]), np.array(cols["speed"], float)
    av = np.array(cols["a_v"], float)
    for rc in study.road_classes:
        for v in study.speeds:
            at = (cls == rc) & (spd == v)
            if at.any():
                lines.append(f"| {rc} | {v:g} | " + " | ".join(
                    f"{np.mean(av[at & (ctrl == c)]):.4g}" for c in study.controllers) + " |")
    return "\n".join(lines) + "\n"


def plots(out: Path, study: CarStudy, table) -> list[Path]:
    try:
        import matplotlib
        matplotlib.use("Agg")
        from matplotlib.figure import Figure
    except ModuleNotFoundError:
        return []
    cols = table.to_pydict()
    ctrl, cls = np.array(cols["controller"]), np.array(cols["road_class"])
    spd = np.array(cols["speed"], float)
    written = []
    for m in ("a_v", "peak_travel", "dtl_worst"):
        x = (np.max([np.array(cols[f"dtl_{c}"], float) for c in CORNERS], axis=0) if m == "dtl_worst"
             else np.array(cols[m], float))
        fig = Figure(figsize=(6.5, 3.8))
        ax = fig.subplots()
        for c in study.controllers:
            for rc in study.road_classes:
                means = [np.mean(x[(ctrl == c) & (cls == rc) & (spd == v)]) for v in study.speeds]
                ax.plot(study.speeds, means, "o-", label=f"{c}, class {rc}")
        ax.set_xlabel("speed (m/s)")
        ax.set_ylabel(metrics.LABEL.get(m, "dynamic tyre load ratio, worst corner"))
        ax.legend(fontsize=7)
        fig.tight_layout()
        p = out / f"car_{m}_vs_speed.png"
        fig.savefig(p, dpi=100)
        written.append(p)
    if study.spread:
        k = study.spread[0][0]
        fig = Figure(figsize=(6.5, 3.8))
        ax = fig.subplots()
        for c in study.controllers:
            sel = ctrl == c
            f = np.array(cols[f"rr.{k}"], float)[sel]
            ax.plot(f, np.array(cols["dtl_rr"], float)[sel], ".", label=c)
        ax.set_xlabel(f"rear-right {k}, factor on the nominal")
        ax.set_ylabel(metrics.LABEL["dtl_rr"])
        ax.legend(fontsize=7)
        fig.tight_layout()
        p = out / f"car_dtl_rr_vs_{k}.png"
        fig.savefig(p, dpi=100)
        written.append(p)
    return written


def write_report(out: Path, study: CarStudy, figures: bool = True) -> str:
    from ..study import results
    table = results.read(out)
    digest = results.read_meta(results.parts(out)[0]).get("model_digest", "?")
    text = summary(study, table, digest)
    if figures:
        figs = plots(out, study, table)
        if figs:
            text += "\nFigures: " + ", ".join(p.name for p in figs) + "\n"
    results.write_text(out / "summary.md", text)
    return text


def main(args) -> int:
    """`marc-codegen study run --config CAR_STUDY.toml` (replay of a case is the quarter
    car's study's only)."""
    from ..study import engine
    study = load(args.config)
    if getattr(args, "study_command", "run") == "replay":
        raise ConfigError("study replay: not available for a car study (run it with --n to the case "
                          "and read its row)")
    out = Path(args.out)
    with engine.executor_for(args.scheduler) as ex:
        rows = run(study, args.n, ex, out=out, resume=args.resume, progress=True)
    print(f"{len(rows)} rows ({len(study.controllers)} controllers) written to {out}/")
    print(write_report(out, study, figures=not args.no_plots))
    return 0
