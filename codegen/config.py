"""Configuration: the packaged defaults (Table I, Appendix A) merged with a user's TOML file.

The defaults file is the schema: every key it holds is a key a user may set, its
value's type is the type a user must give, and the comment beside it names the
unit.  The rules below (positivity, ordering of bounds) and those each force law
carries for its own section (models/law.py: positive, non_negative, ordered,
within) are the only other knowledge of the configuration in the code.  A law
whose section defaults.toml lacks brings it as TOML text (ForceLaw.defaults).
"""
from __future__ import annotations

import json
import math
import re
try:
    import tomllib
except ModuleNotFoundError:      # Python 3.10: the same parser from PyPI
    import tomli as tomllib
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

DEFAULTS_RESOURCE = "defaults.toml"


class ConfigError(ValueError):
    """A configuration that breaks a rule; the message names the key and the rule."""


# Keys that must be > 0 (masses, areas, volumes, bulk moduli, sample period, gains, ...);
# the force laws' sections: their own rules (ForceLaw.positive, ...).
POSITIVE = {
    "suspension": {"m_s", "m_us", "k_s", "k_us"},
    "actuator": {"A_p", "V", "beta", "k_as", "K_xd", "P_s", "tau", "K_sv", "x_sp_max", "dp_min"},
    "rig": {"beta", "substeps", "tau", "K_xd", "A_p", "V", "P_s", "k_as", "valve_zeta", "F_c_width"},
    "sample": {"T"},
    "limits": {"F_max", "v_max", "x_max", "a_max"},
    "mainloop": {"zeta_passive", "f_ideal"},
}
# Keys that must be >= 0.  r1, r2, r3 and Q, R are checked as matrices by
# codegen.mainloop (DesignError).
NON_NEGATIVE = {
    "suspension": {"c_s", "c_us"},
    "actuator": {"k_p"},
    "rig": {"k_f", "k_p", "valve_wn", "delay", "F_c"},
}

# [rig] keys that default to the value the controllers are designed with ([actuator]):
# each takes a number (the rig's own value, in the key's unit) or "nominal".
RIG_NOMINAL = ("tau", "K_xd", "A_p", "V", "P_s", "k_as", "k_p")
NOMINAL = "nominal"
# The transport delay is held in a buffer of past spool commands, one state of the
# generated rig each: at most this many sample periods.
DELAY_MAX_SAMPLES = 64
# A delay is a whole number of RK4 steps h = T / substeps, to this relative tolerance.
DELAY_TOLERANCE = 1e-6

# String keys and the values they may take.
CHOICES = {
    "mainloop.gain": ("published", "computed"),
    "mainloop.observer": ("published", "computed"),
    "codegen.systems": ("quarter", "car"),
}

# Bounds against values that make work explode or the numerics break, checked
# before any work starts (docs/trust.md, "Bounds").
#  * sample.T: the verification runs 2 s of samples (2 / T steps per loop) and
#    the RK4 rig needs T / substeps against its fastest mode: [1e-5, 1] s.
#  * rig.substeps: the rig's step is unrolled substeps times into the generated
#    C and the CasADi graph: [1, 100].
#  * any other number a factor MAX_FACTOR from the paper's value (keys with a
#    nonzero default), and every number at most MAX_ABS in magnitude, so that
#    products of a few of them stay far from overflow and underflow.
#  * rig.valve_zeta: a damping ratio between lightly damped and overdamped.
RANGES = {"sample.T": (1e-5, 1.0), "rig.substeps": (1, 100), "rig.valve_zeta": (0.05, 10.0)}
MAX_FACTOR = 1e6
MAX_ABS = 1e12
SHOW = 60          # characters of a value echoed in an error message


def show(value: Any) -> str:
    """repr of a value, abbreviated: an error line stays one short line."""
    r = repr(value)
    return r if len(r) <= SHOW else f"{r[:SHOW - 20]}... ({len(r)} characters)"


SHOW_PATH = 120    # characters of a path echoed in an error message


def show_path(path: Any) -> str:
    """A path for an error line: whole if short, else its end (the file's name) kept."""
    text = str(path)
    return text if len(text) <= SHOW_PATH else "..." + text[-(SHOW_PATH - 3):]


# key = value  # UNIT  description.  A unit is one word, except that brackets may
# hold spaces: "m^5/(N s)", "1/(N^2 s)", "[X]^2/s".
_UNIT = re.compile(r"^\s*(\w+)\s*=\s*[^#]*#\s*((?:[^\s(\[]|\([^)]*\)|\[[^\]]*\])+)\s*(.*?)\s*$")
# The C identifier rule of [codegen] prefix (C99 6.4.2; empty: no prefix).
C_IDENTIFIER = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)?$")


@dataclass(frozen=True)
class Config:
    """A validated configuration: ``cfg["arc"]["c1"]`` or ``cfg.get("arc.c1")``."""

    values: Mapping[str, Mapping[str, Any]]
    units: Mapping[str, Mapping[str, str]]
    source: str
    docs: Mapping[str, Mapping[str, str]]   # the description beside each key in defaults.toml
    laws: tuple | None = None               # the force laws whose rules apply; None: the packaged ones
    # the [rig] keys of RIG_NOMINAL given as "nominal": their value (in `values`) is
    # [actuator]'s, and follows it when an override changes [actuator]
    nominal: frozenset = frozenset()

    def __getitem__(self, section: str) -> Mapping[str, Any]:
        return self.values[section]

    def get(self, dotted: str) -> Any:
        section, key = dotted.split(".")
        return self.values[section][key]


def packaged_laws() -> tuple:
    """The force laws of codegen.models (their rules check their sections)."""
    from .models import LAWS
    return LAWS


def _defaults_text(laws=None) -> str:
    """defaults.toml, then the section of each law that brings its own."""
    text = resources.files("codegen").joinpath(DEFAULTS_RESOURCE).read_text(encoding="utf-8")
    have = set(re.findall(r"^\[(\w+)\]", text, flags=re.M))
    for law in laws or packaged_laws():
        if law.section not in have and law.defaults:
            text += f"\n[{law.section}]                # force law {law.name}\n{law.defaults.strip()}\n"
            have.add(law.section)
    return text


def _annotations(text: str) -> tuple[dict[str, dict[str, str]], dict[str, dict[str, str]]]:
    """({section: {key: unit}}, {section: {key: description}}) from the comments."""
    units: dict[str, dict[str, str]] = {}
    docs: dict[str, dict[str, str]] = {}
    section = ""
    for line in text.splitlines():
        head = re.match(r"^\[(\w+)\]", line)
        if head:
            section = head.group(1)
            units[section], docs[section] = {}, {}
            continue
        m = _UNIT.match(line)
        if m and section:
            units[section][m.group(1)] = m.group(2)
            docs[section][m.group(1)] = m.group(3)
    return units, docs


def _check_type(key: str, default: Any, value: Any) -> Any:
    # A table (default {}: [vehicle] corners): its entries are checked by the rules of
    # its section (codegen.car.vehicle), which know what it may hold.
    if isinstance(default, dict):
        if not isinstance(value, dict):
            raise ConfigError(f"{key}: must be a table, got {show(value)}")
        return value
    # Arrays (gains, covariance matrices): the default fixes the length of every
    # level; elements are checked against the default's element at that place.
    if isinstance(default, list):
        if not isinstance(value, list) or len(value) != len(default):
            raise ConfigError(f"{key}: must be an array of {len(default)} "
                              f"{'arrays' if default and isinstance(default[0], list) else 'numbers'}"
                              f", got {show(value)}")
        return [_check_type(f"{key}[{i}]", d, v) for i, (d, v) in enumerate(zip(default, value))]
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ConfigError(f"{key}: must be a string, got {show(value)}")
        return value
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ConfigError(f"{key}: must be a boolean (true/false), got {show(value)}")
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{key}: must be an integer, got {show(value)}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"{key}: must be a number, got {show(value)}")
    try:
        value = float(value)
    except OverflowError:
        raise ConfigError(f"{key}: must be a finite number, got an integer of "
                          f"{len(str(abs(value)))} digits") from None
    if not math.isfinite(value):
        raise ConfigError(f"{key}: must be finite, got {value!r}")
    if abs(value) > MAX_ABS:
        raise ConfigError(f"{key}: must be at most {MAX_ABS:g} in magnitude, got {value!r}")
    return value


def _rule_sets(laws) -> tuple[dict[str, set], dict[str, set]]:
    """(positive, non-negative) keys by section: the fixed ones and each law's."""
    pos = {sec: set(keys) for sec, keys in POSITIVE.items()}
    nonneg = {sec: set(keys) for sec, keys in NON_NEGATIVE.items()}
    for law in laws:
        pos.setdefault(law.section, set()).update(law.positive)
        nonneg.setdefault(law.section, set()).update(law.non_negative)
    return pos, nonneg


def _check_ranges(values: dict[str, dict[str, Any]], defaults: Mapping[str, Mapping[str, Any]],
                  positive: Mapping[str, set]) -> None:
    for dotted, (lo, hi) in RANGES.items():
        section, key = dotted.split(".")
        v = values[section][key]
        if not lo <= v <= hi:
            raise ConfigError(f"{dotted}: must lie in [{lo:g}, {hi:g}], got {show(v)}")
    for section, keys in positive.items():
        for key in sorted(keys):
            d, v = defaults[section][key], values[section][key]
            if section == "rig" and key in RIG_NOMINAL:
                d = defaults["actuator"][key]        # the rig's value against the paper's
            if f"{section}.{key}" in RANGES or not d or isinstance(d, bool):
                continue
            lo, hi = d / MAX_FACTOR, d * MAX_FACTOR
            if v > 0 and not lo <= v <= hi:
                raise ConfigError(f"{section}.{key}: must lie within a factor {MAX_FACTOR:g} of the "
                                  f"paper's {d:g}, i.e. in [{lo:.4g}, {hi:.4g}], got {v!r}")


def _check_law(values: dict[str, dict[str, Any]], law) -> None:
    """A law's ordering rules on its section: lo < hi, then lo <= key <= hi."""
    sec = law.section
    s = values[sec]
    for lo, hi in law.ordered:
        if not s[lo] < s[hi]:
            raise ConfigError(f"{sec}.{lo}: must be < {sec}.{hi} ({s[lo]!r} >= {s[hi]!r})")
    for key, lo, hi in law.within:
        if not s[lo] <= s[key] <= s[hi]:
            raise ConfigError(f"{sec}.{key}: must lie in [{sec}.{lo}, {sec}.{hi}] = "
                              f"[{s[lo]!r}, {s[hi]!r}], got {s[key]!r}")


def _check_rules(values: dict[str, dict[str, Any]], defaults: Mapping[str, Mapping[str, Any]],
                 laws) -> None:
    positive, non_negative = _rule_sets(laws)
    for section, keys in positive.items():
        for key in sorted(keys):
            if not values[section][key] > 0:
                raise ConfigError(f"{section}.{key}: must be > 0, got {values[section][key]!r}")
    for section, keys in non_negative.items():
        for key in sorted(keys):
            if not values[section][key] >= 0:
                raise ConfigError(f"{section}.{key}: must be >= 0, got {values[section][key]!r}")
    _check_ranges(values, defaults, positive)
    for law in dict.fromkeys(laws):
        _check_law(values, law)
    check_prefix(values["codegen"]["prefix"], "codegen.prefix")
    if values["actuator"]["dp_min"] >= values["actuator"]["P_s"]:
        raise ConfigError("actuator.dp_min: must be < actuator.P_s")
    _check_rig(values)
    for key, allowed in CHOICES.items():
        section, name = key.split(".")
        if values[section][name] not in allowed:
            raise ConfigError(f"{key}: must be one of {', '.join(repr(a) for a in allowed)}, "
                              f"got {show(values[section][name])}")
    from .car import vehicle       # the full car's [vehicle] rules (geometry, rates, corners)
    vehicle.check(values, defaults)


def _check_rig(values: dict[str, dict[str, Any]]) -> None:
    """The rig features' rules: a delay the RK4 step resolves, a valve model that exists."""
    rig, T = values["rig"], values["sample"]["T"]
    h = T / rig["substeps"]
    steps = rig["delay"] / h
    if abs(steps - round(steps)) > DELAY_TOLERANCE * max(1.0, steps):
        raise ConfigError(f"rig.delay: must be a whole number of the rig's RK4 steps h = T / substeps = "
                          f"{h:.6g} s (got {rig['delay']!r} = {steps:.6g} h)")
    if rig["delay"] > DELAY_MAX_SAMPLES * T * (1 + DELAY_TOLERANCE):
        raise ConfigError(f"rig.delay: must be at most {DELAY_MAX_SAMPLES} sample periods "
                          f"({DELAY_MAX_SAMPLES * T:.6g} s at T = {T:g} s), got {rig['delay']!r}")
    if rig["valve_wn"] > 0 and not rig["valve_lag"]:
        raise ConfigError("rig.valve_wn: a second-order valve (valve_wn > 0) needs rig.valve_lag = true")


def delay_slots(values: Mapping[str, Mapping[str, Any]]) -> int:
    """Past spool commands the rig keeps for its transport delay: ceil(delay / T)."""
    samples = values["rig"]["delay"] / values["sample"]["T"]
    return math.ceil(samples - DELAY_TOLERANCE * max(1.0, samples))


def _rig_value(key: str, value: Any) -> Any:
    """A [rig] key of RIG_NOMINAL: "nominal" or a number."""
    if value == NOMINAL:
        return value
    if isinstance(value, str):
        raise ConfigError(f"rig.{key}: must be a number or \"nominal\" (the [actuator] value), got {show(value)}")
    return _check_type(f"rig.{key}", 0.0, value)


def _resolve(values: dict[str, dict[str, Any]], nominal: set[str]) -> frozenset:
    """Replace "nominal" in [rig] by [actuator]'s value; returns the keys that follow it."""
    for key in RIG_NOMINAL:
        if values["rig"][key] == NOMINAL:
            nominal.add(key)
        if key in nominal:
            values["rig"][key] = values["actuator"][key]
    return frozenset(nominal)


def check_prefix(value: str, key: str) -> str:
    """A symbol prefix is a C identifier (or empty: none)."""
    if not C_IDENTIFIER.match(value):
        raise ConfigError(f"{key}: must be a C identifier ([A-Za-z_][A-Za-z0-9_]*) or empty, "
                          f"got {value[:80]!r}")
    return value


def merge(defaults: Mapping[str, Mapping[str, Any]], user: Mapping[str, Any], *,
          inherit: bool = True) -> dict[str, dict[str, Any]]:
    """Merge a user's table into the defaults, checking keys and types."""
    merged = {s: dict(v) for s, v in defaults.items()}
    for section, table in user.items():
        if section == "inherit":
            continue
        if section not in defaults:
            raise ConfigError(f"{show(section)[1:-1]}: unknown section (known: {', '.join(defaults)})")
        if not isinstance(table, dict):
            raise ConfigError(f"{section}: must be a table [{section}], got {show(table)}")
        for key, value in table.items():
            if key not in defaults[section]:
                raise ConfigError(f"{section}.{show(key)[1:-1]}: unknown key (known in [{section}]: "
                                  f"{', '.join(defaults[section])})")
            if section == "rig" and key in RIG_NOMINAL:
                merged[section][key] = _rig_value(key, value)
            else:
                merged[section][key] = _check_type(f"{section}.{key}", defaults[section][key], value)
    if not inherit:
        for section, table in defaults.items():
            for key in table:
                if key not in user.get(section, {}):
                    raise ConfigError(f"{section}.{key}: missing key (the file sets inherit = false, "
                                      "so every key must be given)")
    return merged


MAX_FILE = 1 << 20     # a configuration is a few kB; a larger file is a mistake


def _read_user(path: Path) -> dict:
    """The user's TOML table; every way the file can be unusable is a ConfigError."""
    from .userfile import parse_toml, read_text
    name = show_path(path)
    text = read_text(path, "--config", "configuration file", MAX_FILE, ConfigError, name,
                     why=" (TOML is UTF-8)")
    return parse_toml(text, f"--config: {name}", ConfigError, show)


def load(path: str | Path | None = None, overrides: Mapping[str, Any] | None = None,
         laws: tuple | None = None) -> Config:
    """Load the defaults, then a user's file (if any), then in-memory overrides (if any).
    laws: the force laws whose sections and rules apply (None: the packaged ones; a
    law declared outside the package brings its section's defaults)."""
    if path is None:
        cfg = from_table({}, "defaults", laws)
    else:
        cfg = from_table(_read_user(Path(path)), str(path), laws)
    return override(cfg, overrides) if overrides else cfg


def _schema(laws) -> tuple[str, dict]:
    text = _defaults_text(laws)
    return text, tomllib.loads(text)


def from_table(user: Mapping[str, Any], source: str, laws: tuple | None = None) -> Config:
    """The defaults overridden by a user's parsed TOML table (honours `inherit`), checked."""
    text, defaults = _schema(laws)
    inherit = user.get("inherit", True)
    if not isinstance(inherit, bool):
        raise ConfigError(f"inherit: must be a boolean (true/false), got {show(inherit)}")
    values = merge(defaults, user, inherit=inherit)
    nominal = _resolve(values, set())
    _check_rules(values, defaults, laws or packaged_laws())
    units, docs = _annotations(text)
    return Config(values=values, units=units, source=source, docs=docs,
                  laws=None if laws is None else tuple(laws), nominal=nominal)


def override(cfg: Config, over: Mapping[str, Any]) -> Config:
    """cfg with some keys replaced, checked by every rule again."""
    values = merge(cfg.values, over)
    # a [rig] key set here leaves the nominal ones (or joins them, as "nominal")
    nominal = _resolve(values, set(cfg.nominal) - set((over.get("rig") or {})))
    _check_rules(values, _schema(cfg.laws)[1], cfg.laws or packaged_laws())
    return replace(cfg, values=values, nominal=nominal)


def load_dict(user: Mapping[str, Any], laws: tuple | None = None) -> Config:
    """Defaults overridden by a table given in memory (tests, experiments)."""
    return load(None, user, laws)


def toml_value(value: Any) -> str:
    """A configuration value as TOML (the types defaults.toml uses)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)          # a TOML basic string for these values
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    if isinstance(value, dict):           # an inline table ([vehicle] corners)
        return "{" + ", ".join(f"{k} = {toml_value(v)}" for k, v in value.items()) + "}"
    return repr(value)                    # int, or a finite float (repr round-trips)


def toml_sections(cfg: Config) -> list[dict[str, Any]]:
    """Every key of the effective configuration, in defaults.toml's order, as
    rows for templates/config.toml.jinja: key, TOML value, unit, description."""
    def shown(section, key, value):
        return toml_value(NOMINAL if section == "rig" and key in cfg.nominal else value)
    return [dict(name=section, rows=[dict(key=key, value=shown(section, key, value), unit=cfg.units[section][key],
                                          doc=cfg.docs[section][key]) for key, value in table.items()])
            for section, table in cfg.values.items()]
