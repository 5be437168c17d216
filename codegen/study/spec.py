"""The study file: an ordinary configuration plus [study], [vary.*] and [grid.*].

    [study]   controllers, duration, skip, seed, n, batch, metrics, [study.road], [study.sine]
    [vary.SECTION.KEY]  dist = "uniform" | "loguniform" | "normal" | "relative"
    [grid.SECTION.KEY]  values = [...] | linspace = [lo, hi, k] | logspace = [lo, hi, k]
    [grid] replicates = R

Everything is checked here, before anything runs; a broken rule raises
config.ConfigError naming the key (the CLI prints it and exits 2).
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .. import config, spec as systems_spec, userfile
from ..config import ConfigError

STUDY_SECTIONS = ("study", "vary", "grid")
DISTS = {"uniform": ("low", "high"), "loguniform": ("low", "high"),
         "normal": ("mean", "std"), "relative": ()}
SCOPES = ("all", "rig")
# What the force laws estimate (ForceLaw.estimates: est_err, est_kf_err), once each;
# a row of a law that does not estimate one has NaN there.
ESTIMATION_METRICS = tuple(dict.fromkeys(e.metric for law in systems_spec.LAWS for e in law.estimates))
METRICS = (("rms_acc_c", "rms_tyre", "rms_force_err", "sat_frac") + ESTIMATION_METRICS
           + ("faults", "stable", "rms_track_err", "gain_db", "phase_deg"))


def ratio_metric(estimate) -> str:
    """The study's name for an estimate over its truth at the end: theta_hat -> theta_ratio."""
    return estimate.output.removesuffix("_hat") + "_ratio"


# Issue 23: ride as ISO 2631-1 weights it; the loop's health (metrics.HEALTH_RULE); each
# estimate over its truth at the end and at [study] at; a run-off (the normalised
# estimate ended below its start); the estimator's excitation (theta_sd, excited).
RATIO_METRICS = tuple(dict.fromkeys(ratio_metric(e) for law in systems_spec.LAWS for e in law.estimates))
HEALTH_METRICS = ("healthy", "z1_ratio", "onset_s", "rms_z1")
METRICS += (("rms_acc_c_wk",) + HEALTH_METRICS + RATIO_METRICS + tuple(m + "_at" for m in RATIO_METRICS)
            + ("runoff", "excited_frac", "theta_sd"))
SINE_METRICS = ("gain_db", "phase_deg")       # of the output's fitted sinusoid against the sine
DEFAULT_METRICS = METRICS[:8]
ROAD_KINDS = ("iso8608", "none")
ROAD_CLASSES = tuple("ABCDEFGH")
STUDY_KEYS = {"controllers", "duration", "skip", "seed", "n", "batch", "metrics", "road", "noise",
              "disturbance", "sine", "frozen", "at"}
SINE_KEYS = {"input", "output", "amplitude", "f"}
# keys of the case that are not configuration keys: the sine's frequency (a grid or [vary]
# axis) and the sensor noise's scale (1: the experiments' levels)
SIGNAL_KEYS = ("sine.f", "noise.scale")
ROAD_KEYS = {"kind", "class", "speed"}
# Sizes a study file or --n may give, checked before anything is allocated or
# enumerated: every case is checked first (~3 ms each), then run (~20 ms each per
# controller); a case's log (study replay) holds every sample.
MAX_CASES = 100_000         # cases of one study (n, grid points x replicates)
MAX_AXIS = 10_000           # values of one grid axis (linspace / logspace k)
MAX_SAMPLES = 5_000_000     # samples of one case: duration / T (1000 s at T = 0.2 ms)


@dataclass(frozen=True)
class Vary:
    key: str                 # "section.name"
    dist: str
    a: float                 # low / mean / factor low
    b: float                 # high / std / factor high
    scope: str               # "all": the whole case configuration; "rig": the plant only
    clip: tuple[float, float] | None = None


@dataclass(frozen=True)
class Axis:
    key: str
    values: tuple[float, ...]
    scope: str


@dataclass(frozen=True)
class Study:
    """Plain data (pickles): what every case of the study is made of."""
    text: str                               # the file as given (in the results' metadata)
    source: str
    base: config.Config                     # the ordinary configuration
    controllers: tuple[str, ...]
    duration: float
    skip: float
    seed: int
    n: int
    batch: int                              # 0: automatic
    metrics: tuple[str, ...]
    road: dict = field(default_factory=dict)
    noise: bool = True
    disturbance: bool = True
    vary: tuple[Vary, ...] = ()
    grid: tuple[Axis, ...] = ()
    replicates: int = 1
    sine: dict | None = None                # input = amplitude sin(2 pi f t); f may be the axis sine.f
    frozen: bool = False                    # each estimating controller also run with its estimates at the truth
    at: float | None = None                 # s: the time of the *_ratio_at metrics (default: half the duration)

    @property
    def keys(self) -> list[str]:
        """The sampled parameters (result columns), grid axes first."""
        return [a.key for a in self.grid] + [v.key for v in self.vary]

    @property
    def n_grid(self) -> int:
        return math.prod(len(a.values) for a in self.grid) if self.grid else 0

    @property
    def digest(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]

    def scope(self, key: str) -> str:
        return next(x.scope for x in self.grid + self.vary if x.key == key)


def _num(key: str, v: Any, *, positive=False, nonneg=False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ConfigError(f"{key}: must be a finite number, got {config.show(v)}")
    if positive and not v > 0:
        raise ConfigError(f"{key}: must be > 0, got {v!r}")
    if nonneg and not v >= 0:
        raise ConfigError(f"{key}: must be >= 0, got {v!r}")
    return float(v)


def _int(key: str, v: Any, lo: int, hi: int | None = None) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or v < lo:
        raise ConfigError(f"{key}: must be an integer >= {lo}, got {config.show(v)}")
    if hi is not None and v > hi:
        raise ConfigError(f"{key}: must be at most {hi} (the stated bound, docs/study.md), got {v}")
    return v


def _str(key: str, v: Any, allowed) -> str:
    """A string among `allowed` (checked as a string first: a list or table is no key)."""
    if not isinstance(v, str) or v not in allowed:
        raise ConfigError(f"{key}: must be one of {', '.join(map(repr, allowed))}, got {config.show(v)}")
    return v


def _table(key: str, v: Any) -> dict:
    if not isinstance(v, dict):
        raise ConfigError(f"{key}: must be a table [{key}], got {config.show(v)}")
    return v


def _param_key(where: str, dotted: str, base: config.Config, sine: dict | None = None,
               noise: bool = True) -> str:
    if dotted == "sine.f":
        if sine is None:
            raise ConfigError(f"{where}.{dotted}: needs a [study.sine] table (input, amplitude)")
        return dotted
    if dotted == "noise.scale":
        if not noise:
            raise ConfigError(f"{where}.{dotted}: needs study.noise = true")
        return dotted
    section, _, name = dotted.partition(".")
    if section not in base.values or not name or "." in name:
        raise ConfigError(f"{where}.{dotted}: not a configuration key (SECTION.KEY, sections: "
                          f"{', '.join(base.values)})")
    if name not in base.values[section]:
        raise ConfigError(f"{where}.{dotted}: unknown key (known in [{section}]: "
                          f"{', '.join(base.values[section])})")
    v = base.values[section][name]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ConfigError(f"{where}.{dotted}: only number keys can be varied, it is {type(v).__name__}")
    return dotted


def _flatten(where: str, table: Any) -> dict[str, dict]:
    """[vary.rig.k_f] and [vary."rig.k_f"] both give {"rig.k_f": {...}}."""
    _table(where, table)
    out = {}
    for k, v in table.items():
        if not isinstance(v, dict):
            raise ConfigError(f"{where}.{k}: must be a table, got {config.show(v)}")
        if "." in k:
            out[k] = v
            continue
        for name, sub in v.items():
            if not isinstance(sub, dict):
                raise ConfigError(f"{where}.{k}.{name}: must be a table, got {config.show(sub)}")
            out[f"{k}.{name}"] = sub
    return out


def _scope(where: str, t: dict) -> str:
    s = _str(f"{where}.scope", t.get("scope", "all"), SCOPES)
    if s == "rig" and where.endswith("sample.T"):
        raise ConfigError(f"{where}.scope: must be 'all': the rig and the controller share the "
                          "sample period")
    return s


def _vary(key: str, t: dict, base: config.Config) -> Vary:
    where = f"vary.{key}"
    dist = _str(f"{where}.dist", t.get("dist"), tuple(DISTS))
    allowed = {"dist", "scope", "clip"} | set(DISTS[dist]) | ({"spread", "factor"} if dist == "relative" else set())
    for k in t:
        if k not in allowed:
            raise ConfigError(f"{where}.{k}: unknown key for dist = {dist!r} (known: {', '.join(sorted(allowed))})")
    scope = _scope(where, t)
    if key in SIGNAL_KEYS and dist == "relative":
        raise ConfigError(f"{where}.dist: {key} is no configuration key: give low/high or mean/std")
    clip = None
    if "clip" in t:
        c = t["clip"]
        if not isinstance(c, list) or len(c) != 2:
            raise ConfigError(f"{where}.clip: must be [low, high], got {c!r}")
        clip = (_num(f"{where}.clip", c[0]), _num(f"{where}.clip", c[1]))
        if not clip[0] < clip[1]:
            raise ConfigError(f"{where}.clip: low must be < high, got {c!r}")
    if dist == "relative":
        if ("spread" in t) == ("factor" in t):
            raise ConfigError(f"{where}: relative needs exactly one of spread = s (factor 1 +- s) "
                              "or factor = [low, high]")
        if "spread" in t:
            s = _num(f"{where}.spread", t["spread"], nonneg=True)
            a, b = 1.0 - s, 1.0 + s
        else:
            f = t["factor"]
            if not isinstance(f, list) or len(f) != 2:
                raise ConfigError(f"{where}.factor: must be [low, high], got {f!r}")
            a, b = _num(f"{where}.factor", f[0]), _num(f"{where}.factor", f[1])
        if not a < b:
            raise ConfigError(f"{where}: the factor range must not be empty, got [{a!r}, {b!r}]")
        return Vary(key, dist, a, b, scope, clip)
    for k in DISTS[dist]:
        if k not in t:
            raise ConfigError(f"{where}.{k}: missing (dist = {dist!r} needs {', '.join(DISTS[dist])})")
    a, b = (_num(f"{where}.{k}", t[k]) for k in DISTS[dist])
    if dist == "normal":
        _num(f"{where}.std", b, positive=True)
    else:
        if not a < b:
            raise ConfigError(f"{where}.high: must be > low ({b!r} <= {a!r})")
        if dist == "loguniform" and not a > 0:
            raise ConfigError(f"{where}.low: must be > 0 for loguniform, got {a!r}")
    return Vary(key, dist, a, b, scope, clip)


def _axis(key: str, t: dict) -> Axis:
    where = f"grid.{key}"
    forms = [k for k in ("values", "linspace", "logspace") if k in t]
    extra = [k for k in t if k not in ("values", "linspace", "logspace", "scope")]
    if extra:
        raise ConfigError(f"{where}.{extra[0]}: unknown key (known: values, linspace, logspace, scope)")
    if len(forms) != 1:
        raise ConfigError(f"{where}: needs exactly one of values = [...], linspace = [lo, hi, k], "
                          "logspace = [lo, hi, k]")
    f = forms[0]
    v = t[f]
    if not isinstance(v, list) or not v:
        raise ConfigError(f"{where}.{f}: must be a non-empty array, got {config.show(v)}")
    if f == "values":
        vals = tuple(_num(f"{where}.values", x) for x in v)
    else:
        if len(v) != 3:
            raise ConfigError(f"{where}.{f}: must be [lo, hi, k], got {v!r}")
        lo, hi = _num(f"{where}.{f}", v[0]), _num(f"{where}.{f}", v[1])
        k = _int(f"{where}.{f}[2]", v[2], 1, MAX_AXIS)
        if f == "logspace" and not (lo > 0 and hi > 0):
            raise ConfigError(f"{where}.logspace: lo and hi must be > 0, got {v!r}")
        vals = tuple(float(x) for x in (np.geomspace(lo, hi, k) if f == "logspace" else np.linspace(lo, hi, k)))
    return Axis(key, vals, _scope(where, t))


def parse(text: str, source: str = "<study>") -> Study:
    raw = userfile.parse_toml(text, config.show_path(source), ConfigError, config.show)
    for k in STUDY_SECTIONS:       # each a table, before any of its values is read
        if k in raw:
            _table(k, raw[k])
    ordinary = {k: v for k, v in raw.items() if k not in STUDY_SECTIONS}
    # the configuration part goes through config's own checks (keys, types, rules);
    # the source names the extension's banner: an unchanged rig shares the default build
    base = config.from_table(ordinary, source)
    if base["codegen"]["systems"] != "quarter":
        raise ConfigError("codegen.systems: a [study] file runs the quarter car's systems; the full "
                          "car's study is a [car_study] file (docs/car.md)")
    if base.values == config.load().values:
        base = config.load()

    st = raw.get("study")
    if not isinstance(st, dict):
        raise ConfigError("study: missing table [study] (controllers, duration, seed, n)")
    for k in st:
        if k not in STUDY_KEYS:
            raise ConfigError(f"study.{k}: unknown key (known: {', '.join(sorted(STUDY_KEYS))})")
    ctrls = st.get("controllers", ["lqg_marc"])
    if isinstance(ctrls, str):
        ctrls = [ctrls]
    if (not isinstance(ctrls, list) or not ctrls or not all(isinstance(c, str) for c in ctrls)
            or len(set(ctrls)) != len(ctrls)):
        raise ConfigError(f"study.controllers: must be a non-empty array of distinct names, "
                          f"got {config.show(ctrls)}")
    for c in ctrls:
        # full systems on a road, or a force loop alone (fed F_d: [study.sine])
        if c not in systems_spec.BY_NAME:
            raise ConfigError(f"study.controllers: {c!r} is not a closed loop of the model (known: "
                              f"{', '.join(systems_spec.BY_NAME)})")
    duration = _num("study.duration", st.get("duration", 10.0), positive=True)
    skip = _num("study.skip", st.get("skip", min(2.0, 0.2 * duration)), nonneg=True)
    if not skip < duration:
        raise ConfigError(f"study.skip: must be < study.duration ({skip!r} >= {duration!r})")
    seed = _int("study.seed", st.get("seed", 0), 0)
    batch = _int("study.batch", st.get("batch", 0), 0)
    metrics = st.get("metrics", list(DEFAULT_METRICS))
    if not isinstance(metrics, list) or not metrics:
        raise ConfigError(f"study.metrics: must be a non-empty array, got {config.show(metrics)}")
    for m in metrics:
        if not isinstance(m, str) or m not in METRICS:
            raise ConfigError(f"study.metrics: unknown metric {config.show(m)} (known: {', '.join(METRICS)})")
    road = _table("study.road", st.get("road", {}))
    for k in road:
        if k not in ROAD_KEYS:
            raise ConfigError(f"study.road.{k}: unknown key (known: {', '.join(sorted(ROAD_KEYS))})")
    road = {"kind": road.get("kind", "iso8608"), "class": road.get("class", "C"),
            "speed": road.get("speed", 20.0)}
    _str("study.road.kind", road["kind"], ROAD_KINDS)
    if not isinstance(road["class"], str) or road["class"] not in ROAD_CLASSES:
        raise ConfigError(f"study.road.class: must be one of A..H, got {config.show(road['class'])}")
    road["speed"] = _num("study.road.speed", road["speed"], positive=True)
    flags = {}
    for k in ("noise", "disturbance"):
        flags[k] = st.get(k, True)
        if not isinstance(flags[k], bool):
            raise ConfigError(f"study.{k}: must be a boolean (true/false), got {flags[k]!r}")

    sine = _sine(st.get("sine"), ctrls)
    if sine is None and any(m in SINE_METRICS for m in metrics):
        raise ConfigError(f"study.metrics: {', '.join(SINE_METRICS)} need a [study.sine] table")

    vary = tuple(_vary(_param_key("vary", k, base, sine, flags["noise"]), t, base)
                 for k, t in _flatten("vary", raw.get("vary", {})).items())
    g = dict(raw.get("grid", {}))
    replicates = _int("grid.replicates", g.pop("replicates", 1), 1, MAX_CASES)
    grid = tuple(_axis(_param_key("grid", k, base, sine, flags["noise"]), t) for k, t in _flatten("grid", g).items())
    seen = set()
    for x in grid + vary:
        # the rig's own value of a nominal actuator parameter is a [rig] key: one way to
        # say "the rig differs" (scope "all" on [actuator] changes the design, and the rig
        # with it while [rig] follows the nominal)
        section, _, name = x.key.partition(".")
        if x.scope == "rig" and section == "actuator" and name in config.RIG_NOMINAL:
            where = ("grid." if x in grid else "vary.") + x.key
            raise ConfigError(f"{where}.scope: 'rig' on a nominal value: the rig's own {name} is rig.{name}; "
                              f"vary rig.{name} instead")
        if x.key == "sine.f" and "f" in sine:
            raise ConfigError(f"study.sine.f: given, and {x.key} varied too: give one of them")
        if x.key in seen:
            raise ConfigError(f"vary.{x.key}: varied twice (in [grid] and [vary])")
        seen.add(x.key)
    n_grid = math.prod(len(a.values) for a in grid) if grid else 0
    if grid:
        if "n" not in st and n_grid * replicates > MAX_CASES:
            raise ConfigError(f"grid: {n_grid} points x {replicates} replicates = {n_grid * replicates} "
                              f"cases; at most {MAX_CASES} (give study.n to run the first n)")
        n = _int("study.n", st.get("n", n_grid * replicates), 1, MAX_CASES)
        if n > n_grid * replicates:
            raise ConfigError(f"study.n: the grid has {n_grid} points x {replicates} replicates = "
                              f"{n_grid * replicates} cases, got {n}")
    else:
        if "replicates" in raw.get("grid", {}) and replicates != 1:
            raise ConfigError("grid.replicates: needs at least one grid axis")
        n = _int("study.n", st.get("n", 100), 1, MAX_CASES)
    if sine is not None and "f" not in sine and "sine.f" not in seen:
        raise ConfigError("study.sine.f: missing (a number, or a [grid.sine.f] / [vary.sine.f] axis)")
    for x in grid:
        if x.key == "sine.f" and not min(x.values) > 0:
            raise ConfigError(f"grid.sine.f: frequencies must be > 0, got {config.show(list(x.values))}")
    _check_samples(duration, base, grid, vary)
    frozen = st.get("frozen", False)
    if not isinstance(frozen, bool):
        raise ConfigError(f"study.frozen: must be a boolean (true/false), got {frozen!r}")
    at = _num("study.at", st["at"], positive=True) if "at" in st else None
    if at is not None and not at <= duration:
        raise ConfigError(f"study.at: must be <= study.duration ({at!r} > {duration!r})")
    return Study(text=text, source=source, base=base, controllers=tuple(ctrls), duration=duration,
                 skip=skip, seed=seed, n=n, batch=batch, metrics=tuple(metrics), road=road,
                 noise=flags["noise"], disturbance=flags["disturbance"], vary=vary, grid=grid,
                 replicates=replicates, sine=sine, frozen=frozen, at=at)


def _check_samples(duration: float, base: config.Config, grid, vary) -> None:
    """duration / T against MAX_SAMPLES, at the smallest T a case can have (the
    configuration's own range of sample.T where a normal draw is not clipped)."""
    lo_T = config.RANGES["sample.T"][0]
    T = base["sample"]["T"]
    for x in grid:
        if x.key == "sample.T":
            T = min(x.values)
    for v in vary:
        if v.key == "sample.T":
            if v.clip:
                T = v.clip[0]
            elif v.dist in ("uniform", "loguniform"):
                T = v.a
            elif v.dist == "relative":
                T = T * v.a
            else:
                T = lo_T
    T = max(T, lo_T)
    if duration / T > MAX_SAMPLES:
        raise ConfigError(f"study.duration: {duration:g} s at T = {T:g} s is {duration / T:.4g} samples per "
                          f"case; at most {MAX_SAMPLES:g} (a replayed case keeps every sample)")


def _sine(t: Any, controllers) -> dict | None:
    """[study.sine]: input (an exogenous input of every controller's loop, default F_d),
    output (a log column, default plant.F_m), amplitude, f (Hz; or the axis sine.f)."""
    if t is None:
        return None
    _table("study.sine", t)
    for k in t:
        if k not in SINE_KEYS:
            raise ConfigError(f"study.sine.{k}: unknown key (known: {', '.join(sorted(SINE_KEYS))})")
    out = {"input": t.get("input", "F_d"), "output": t.get("output", "plant.F_m")}
    for k in ("input", "output"):
        if not isinstance(out[k], str):
            raise ConfigError(f"study.sine.{k}: must be a string, got {config.show(out[k])}")
    for c in controllers:
        exo = [e.name for e in systems_spec.BY_NAME[c].exo]
        if out["input"] not in exo:
            raise ConfigError(f"study.sine.input: {out['input']!r} is not an input of {c}'s loop "
                              f"(its inputs: {', '.join(exo)})")
    if "amplitude" not in t:
        raise ConfigError("study.sine.amplitude: missing (the sine's amplitude, in the input's unit)")
    out["amplitude"] = _num("study.sine.amplitude", t["amplitude"], positive=True)
    if "f" in t:
        out["f"] = _num("study.sine.f", t["f"], positive=True)
    return out


def load(path: str | Path | None = None) -> Study:
    """A study file, or the packaged example (rig robustness) when path is None."""
    if path is None:
        from importlib import resources
        res = resources.files("codegen").joinpath("studies/rig_robustness.toml")
        return parse(res.read_text(encoding="utf-8"), "rig_robustness.toml (packaged)")
    from ..userfile import read_text
    path = Path(path)
    text = read_text(path, "--config", "study file", config.MAX_FILE, ConfigError,
                     config.show_path(path), why=" (TOML is UTF-8)")
    return parse(text, str(path))

