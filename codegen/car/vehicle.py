"""The [vehicle] table: its rules (checked with every other configuration rule, before
any work), the body's geometry, the body loop's rate and each corner's rig values.

Each corner is the quarter car's rig ([suspension], [actuator], [rig]) unless
[vehicle.corners.NAME] overrides some of its true values (the rig only: the
controllers stay designed for the nominal corner):

    [vehicle.corners.rr]
    beta = 3.5e7        # this corner's oil is softer
    k_f = 14000.0       # and its seals rub more
"""
from __future__ import annotations

import math

from ..config import MAX_ABS, MAX_FACTOR, ConfigError, show
from ..models.car import CORNERS, FRONT, LEFT

# Keys that must be > 0 (lengths, mass, inertias, rates), >= 0 (cost factors).
POSITIVE = ("M", "wheelbase", "track_front", "track_rear", "I_pitch", "I_roll", "w_max", "T_body",
            "zeta_sky")
NON_NEGATIVE = ("ride_heave", "ride_pitch", "ride_roll")
GEOMETRY = ("M", "wheelbase", "cg_x", "cg_y", "track_front", "track_rear", "I_pitch", "I_roll")
# What a corner may override: the configuration section of its nominal value, and
# whether it must be > 0 (else >= 0).  The valve (tau, K_xd) is the rig's [actuator] value.
OVERRIDABLE = {"m_us": ("suspension", True), "k_s": ("suspension", True), "c_s": ("suspension", False),
               "k_us": ("suspension", True), "c_us": ("suspension", False), "beta": ("rig", True),
               "k_f": ("rig", False), "tau": ("actuator", True), "K_xd": ("actuator", True)}
MAX_BODY_DIVISOR = 1000      # T_body / T: a body loop slower than 1000 force samples is a mistake
RATE_TOL = 1e-9              # relative: T_body / T this close to an integer is that integer


def _rel(v: float, d: float) -> bool:
    return d / MAX_FACTOR <= v <= d * MAX_FACTOR


def check(values, defaults) -> None:
    """Every [vehicle] rule; a broken one raises ConfigError naming the key."""
    v = values["vehicle"]
    for k in POSITIVE:
        if not v[k] > 0:
            raise ConfigError(f"vehicle.{k}: must be > 0, got {v[k]!r}")
        d = defaults["vehicle"][k]
        if not _rel(v[k], d):
            raise ConfigError(f"vehicle.{k}: must lie within a factor {MAX_FACTOR:g} of the default "
                              f"{d:g}, got {v[k]!r}")
    for k in NON_NEGATIVE:
        if not v[k] >= 0:
            raise ConfigError(f"vehicle.{k}: must be >= 0, got {v[k]!r}")
    if not 0 < v["cg_x"] < v["wheelbase"]:
        raise ConfigError(f"vehicle.cg_x: the centre of gravity must lie between the axles, "
                          f"0 < cg_x < vehicle.wheelbase = {v['wheelbase']!r} m, got {v['cg_x']!r}")
    half = min(v["track_front"], v["track_rear"]) / 2
    if not abs(v["cg_y"]) < half:
        raise ConfigError(f"vehicle.cg_y: the centre of gravity must lie between the wheels, "
                          f"|cg_y| < min(track_front, track_rear) / 2 = {half!r} m, got {v['cg_y']!r}")
    if values["codegen"]["systems"] == "car":     # a quarter car's T need not suit a body loop
        body_divisor(v["T_body"], values["sample"]["T"])
    corners = v["corners"]
    for c, table in corners.items():
        if c not in CORNERS:
            raise ConfigError(f"vehicle.corners.{show(c)[1:-1]}: no such corner (the corners are "
                              f"{', '.join(CORNERS)})")
        if not isinstance(table, dict):
            raise ConfigError(f"vehicle.corners.{c}: must be a table [vehicle.corners.{c}], got {show(table)}")
        for k, x in table.items():
            where = f"vehicle.corners.{c}.{show(k)[1:-1]}"
            if k not in OVERRIDABLE:
                raise ConfigError(f"{where}: not a value a corner can override (known: "
                                  f"{', '.join(OVERRIDABLE)})")
            section, positive = OVERRIDABLE[k]
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise ConfigError(f"{where}: must be a finite number, got {show(x)}")
            if abs(x) > MAX_ABS:
                raise ConfigError(f"{where}: must be at most {MAX_ABS:g} in magnitude, got {x!r}")
            if positive and not x > 0:
                raise ConfigError(f"{where}: must be > 0, got {x!r}")
            if not positive and not x >= 0:
                raise ConfigError(f"{where}: must be >= 0, got {x!r}")
            d = defaults[section][k]
            if x > 0 and d > 0 and not _rel(x, d):
                raise ConfigError(f"{where}: must lie within a factor {MAX_FACTOR:g} of the paper's "
                                  f"{section}.{k} = {d:g}, got {x!r}")


def body_divisor(T_body: float, T: float) -> int:
    """n = T_body / T, the force-loop samples per body sample; refused unless an integer."""
    ratio = T_body / T
    n = round(ratio)
    if not (n >= 1 and abs(ratio - n) <= RATE_TOL * ratio):
        raise ConfigError(f"vehicle.T_body: must be an integer multiple of sample.T = {T!r} s (the body "
                          f"loop runs every n-th force-loop sample), got {T_body!r} s = {ratio:.6g} T")
    if n > MAX_BODY_DIVISOR:
        raise ConfigError(f"vehicle.T_body: at most {MAX_BODY_DIVISOR} force-loop samples per body "
                          f"sample, got {n}")
    return int(n)


def divisor(cfg) -> int:
    return body_divisor(cfg["vehicle"]["T_body"], cfg["sample"]["T"])


def geometry(cfg) -> dict[str, float]:
    """The body: mass, inertias and where the corners are (models.car.lever_arms' keys)."""
    return {k: float(cfg["vehicle"][k]) for k in GEOMETRY}


# The rig's values of one corner: the quarter car's rig (systems.plant_block's sources).
SUSPENSION = ("m_us", "k_s", "c_s", "k_us", "c_us")
RIG_ACTUATOR = ("A_p", "V", "k_as", "k_p", "K_xd", "P_s", "tau", "x_sp_max")


def corner_rig(cfg, corner: str) -> dict[str, float]:
    """Corner `corner`'s true rig values: the quarter car's rig with the corner's overrides."""
    p = {k: float(cfg["suspension"][k]) for k in SUSPENSION}
    p |= {k: float(cfg["actuator"][k]) for k in RIG_ACTUATOR}
    p |= {"beta": float(cfg["rig"]["beta"]), "k_f": float(cfg["rig"]["k_f"])}
    p |= {k: float(x) for k, x in cfg["vehicle"]["corners"].get(corner, {}).items()}
    return p


def static_mass(cfg, corner: str) -> float:
    """The body mass corner `corner` carries at rest (its static load / g), from the
    lever rule on the CG's position: M b / L front, M a / L rear, split by the track."""
    g = geometry(cfg)
    L, a = g["wheelbase"], g["cg_x"]
    front = FRONT[corner]
    axle = g["M"] * ((L - a) / L if front else a / L)
    t = g["track_front"] if front else g["track_rear"]
    y = g["cg_y"]
    return axle * ((t / 2 + y) / t if LEFT[corner] else (t / 2 - y) / t)
