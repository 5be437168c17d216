"""Case i of a study: its sampled values, and the block parameters they make.

values(study, i) is a pure function of (study, i): numpy's SeedSequence(seed,
spawn_key=(i,)) gives the case three independent streams (parameters, road,
noise), so a case does not depend on how many cases, workers or batches there are.

Parameters: a varied key is probed once (Effects.probe) by building the rig and
controller blocks with it changed.  If only the parameter of the same name moves,
to the key's value, the key is *direct*: a case sets that parameter.  If others
move too (T and the LQG's sampled observer, the masses and a computed Kalman
gain, theta bounds and Pi_1), the key is *derived*: a case rebuilds the block's
parameters from the case's configuration with the code that generates them
(codegen.systems, codegen.mainloop), so they never go stale.  A key that changes
the generated C itself (rig.substeps) is refused: that needs another extension.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .. import config, sample_check, spec, systems
from ..config import ConfigError
from ..memo import Memo
from .spec import SIGNAL_KEYS, Study

STREAMS = ("params", "road", "noise")


def streams(study: Study, i: int) -> dict[str, np.random.SeedSequence]:
    ss = np.random.SeedSequence(study.seed, spawn_key=(i,))
    return dict(zip(STREAMS, ss.spawn(len(STREAMS))))


def values(study: Study, i: int) -> dict[str, float]:
    """The sampled parameters of case i, {"section.key": value}, grid axes first."""
    out: dict[str, float] = {}
    if study.grid:
        point = i // study.replicates
        for axis in reversed(study.grid):        # last axis varies fastest
            point, j = divmod(point, len(axis.values))
            out[axis.key] = axis.values[j]
        out = {a.key: out[a.key] for a in study.grid}
    rng = np.random.default_rng(streams(study, i)["params"])
    for v in study.vary:                         # one draw each, in file order
        u = rng.random() if v.dist != "normal" else rng.standard_normal()
        if v.dist == "uniform":
            x = v.a + (v.b - v.a) * u
        elif v.dist == "loguniform":
            x = math.exp(math.log(v.a) + (math.log(v.b) - math.log(v.a)) * u)
        elif v.dist == "normal":
            x = v.a + v.b * u
        else:
            x = base_value(study.base, v.key) * (v.a + (v.b - v.a) * u)
        if v.clip:
            x = min(max(x, v.clip[0]), v.clip[1])
        out[v.key] = float(x)
    return out


def base_value(cfg: config.Config, key: str) -> float:
    return cfg.get(key)


def with_values(cfg: config.Config, vals: dict[str, float]) -> config.Config:
    """cfg with the given keys set, checked by the configuration's rules (the signal
    keys, e.g. sine.f, are no configuration keys: left out)."""
    over: dict[str, dict] = {}
    for k, v in vals.items():
        if k in SIGNAL_KEYS:
            continue
        s, n = k.split(".")
        d = cfg.values[s][n]
        over.setdefault(s, {})[n] = int(round(v)) if isinstance(d, int) and not isinstance(d, bool) else v
    return config.override(cfg, over)


def controller_block(cfg: config.Config, name: str):
    return systems.controller_block(cfg, spec.get(name))


def _signature(block) -> tuple:
    """What the generated C of a block depends on besides parameter values."""
    return (tuple(block.names(g) for g in ("params", "state", "inputs", "outputs")),
            block.step.serialize(), block.reset.serialize())


@dataclass(frozen=True)
class Effect:
    """How one varied key reaches one block: ("direct", (param, ...)), ("derived",) or None."""
    kind: str
    names: tuple[str, ...] = ()


def _effect(base: dict[str, float], probes: list[tuple[float, dict[str, float]]], key: str) -> Effect | None:
    name = key.split(".")[1]
    changed = set()
    direct = True
    for v, p in probes:
        moved = {k for k in p if p[k] != base[k]}
        changed |= moved
        if moved and (moved != {name} or p[name] != float(v)):
            direct = False
    if not changed:
        return None
    return Effect("direct", (name,)) if direct else Effect("derived")


def _probe_values(study: Study, key: str) -> list[float]:
    x = next(x for x in study.grid + study.vary if x.key == key)
    base = base_value(study.base, key)
    if hasattr(x, "values"):
        cands = list(x.values)
    elif x.dist == "relative":
        cands = [base * x.a, base * x.b, base * 0.5 * (x.a + x.b)]
    elif x.dist == "normal":
        cands = [x.a - x.b, x.a + x.b, x.a]
        if x.clip:
            cands = [min(max(c, x.clip[0]), x.clip[1]) for c in cands]
    else:
        cands = [x.a, x.b, 0.5 * (x.a + x.b)]
    out = []
    for c in cands:
        if c != base and c not in out:
            out.append(float(c))
    return out[:2]


@dataclass(frozen=True)
class Plan:
    """Plain data for the workers: base parameters and how each key reaches each block."""
    study: Study
    base_plant: dict
    base_ctrl: dict                              # controller -> params
    plant_effect: dict                           # key -> Effect | None
    ctrl_effect: dict                            # controller -> key -> Effect | None


_PLANS = Memo(8, "(study digest, controllers, grid, vary) -> what probe() found")


def probe(study: Study) -> Plan:
    """Classify every varied key (direct / derived), refusing keys that change the C
    or reach nothing.  Costs a few block builds per key, once per study and process."""
    key = (study.digest, study.controllers, study.grid, study.vary)
    return dataclasses.replace(_PLANS.get(key, lambda: _probe(study)), study=study)


def plant_block(study: Study, cfg: config.Config):
    """A case's rig: built as the study's base rig (its features: second-order valve,
    Coulomb friction, delay buffer), with cfg's values."""
    return systems.plant_block(cfg, features=systems.rig_features(study.base))


def _probe(study: Study) -> Plan:
    cfg = study.base
    plant0 = systems.plant_block(cfg)
    ctrl0 = {c: controller_block(cfg, c) for c in study.controllers}
    sig_p = _signature(plant0)
    sig_c = {c: _signature(b) for c, b in ctrl0.items()}
    plant_eff, ctrl_eff = {}, {c: {} for c in study.controllers}
    for key in study.keys:
        if key in SIGNAL_KEYS:                   # reaches the exogenous record only
            plant_eff[key] = None
            for c in study.controllers:
                ctrl_eff[c][key] = None
            continue
        scope = study.scope(key)
        where = ("grid." if any(a.key == key for a in study.grid) else "vary.") + key
        vals = _probe_values(study, key)
        if not vals:
            raise ConfigError(f"{where}: every value equals the configured {base_value(cfg, key)!r}; "
                              "nothing to vary")
        probes_p, probes_c = [], {c: [] for c in study.controllers}
        for v in vals:
            try:
                pc = with_values(cfg, {key: v})
            except ConfigError as exc:
                raise ConfigError(f"{where}: the value {v!r} breaks a rule: {exc}") from None
            missing = systems.features_missing(systems.rig_features(cfg), pc)
            if missing:
                raise ConfigError(f"{where}: the value {v!r}: {missing}"[:300])
            pb = plant_block(study, pc)
            if _signature(pb) != sig_p:
                raise ConfigError(f"{where}: changes the generated C of the rig (a compile-time value); "
                                  "it cannot be varied within one study")
            probes_p.append((v, pb.defaults()))
            if scope == "all":
                for c in study.controllers:
                    cb = controller_block(pc, c)
                    if _signature(cb) != sig_c[c]:
                        raise ConfigError(f"{where}: changes the generated C of {c} (a compile-time "
                                          "value); it cannot be varied within one study")
                    probes_c[c].append((v, cb.defaults()))
        plant_eff[key] = _effect(plant0.defaults(), probes_p, key)
        for c in study.controllers:
            ctrl_eff[c][key] = _effect(ctrl0[c].defaults(), probes_c[c], key) if scope == "all" else None
        if scope == "rig" and plant_eff[key] is None:
            raise ConfigError(f"{where}.scope: 'rig', but the rig does not read {key}")
        if plant_eff[key] is None and not any(ctrl_eff[c][key] for c in study.controllers):
            raise ConfigError(f"{where}: has no effect on the rig or on {', '.join(study.controllers)}")
    return Plan(study, plant0.defaults(), {c: b.defaults() for c, b in ctrl0.items()}, plant_eff, ctrl_eff)


def check_cases(study: Study, cases) -> None:
    """Every case's configuration must pass the configuration's rules and the
    sample-period check's errors; checked for all cases before any runs."""
    laws = spec.laws_of(spec.get(c) for c in study.controllers)
    def where(key: str) -> str:
        return ("grid." if any(a.key == key for a in study.grid) else "vary.") + key

    for i in cases:
        vals = values(study, i)
        label = ", ".join(f"{k} = {v:.6g}" for k, v in vals.items())
        try:
            cfg = with_values(study.base, vals)
        except ConfigError as exc:
            # the rule names its key; a varied key it names is the one to blame
            named = str(exc).split(":", 1)[0]
            key = named if named in vals else next(iter(vals))
            raise ConfigError(f"{where(key)}: case {i} ({label}) breaks a rule: {exc}"[:300]) from None
        f = vals.get("sine.f", (study.sine or {}).get("f"))
        if f is not None and not f < 0.5 / cfg["sample"]["T"]:
            key = "sine.f" if "sine.f" in vals else "sample.T"
            where_ = where(key) if key in vals else "study.sine.f"
            raise ConfigError(f"{where_}: case {i} ({label}): {f:g} Hz is at or above the Nyquist "
                              f"frequency of T = {cfg['sample']['T']:g} s"[:300])
        missing = systems.features_missing(systems.rig_features(study.base), cfg)
        if missing:
            key = missing.split(":", 1)[0]
            key = key if key in vals else next(iter(vals))
            raise ConfigError(f"{where(key)}: case {i} ({label}): {missing}"[:300])
        errors = [f.message for f in sample_check.findings(cfg, laws) if f.severity == "error"]
        if errors:
            # the check judges T against the gains: blame T if it is varied
            key = "sample.T" if "sample.T" in vals else next(iter(vals))
            raise ConfigError(f"{where(key)}: case {i} ({label}) fails the sample-period "
                              f"check: {errors[0]}"[:300])


_REBUILT = Memo(256, "(study digest, block, derived values) -> the block's parameters")


def _rebuilt(plan: Plan, block: str, vals: dict[str, float]) -> dict:
    def build() -> dict:
        cfg = with_values(plan.study.base, vals)
        b = plant_block(plan.study, cfg) if block == "plant" else controller_block(cfg, block)
        return b.defaults()
    return _REBUILT.get((plan.study.digest, block, tuple(sorted(vals.items()))), build)


def _params(plan: Plan, block: str, base: dict, effects: dict, vals: dict[str, float]) -> dict:
    derived = {k: v for k, v in vals.items() if effects.get(k) and effects[k].kind == "derived"}
    p = dict(_rebuilt(plan, block, derived) if derived else base)
    for k, v in vals.items():
        e = effects.get(k)
        if e and e.kind == "direct":
            for name in e.names:
                p[name] = float(v)
    return p


def params(plan: Plan, controller: str, vals: dict[str, float]) -> tuple[dict, dict]:
    """(rig parameters, controller parameters) of a case: the rig sees every varied
    key, the controller only those of scope 'all' (it stays designed for the rest)."""
    study = plan.study
    ctrl_vals = {k: v for k, v in vals.items() if study.scope(k) == "all"}
    return (_params(plan, "plant", plan.base_plant, plan.plant_effect, vals),
            _params(plan, controller, plan.base_ctrl[controller], plan.ctrl_effect[controller], ctrl_vals))
