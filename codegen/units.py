"""SI base units of the units the configuration and the blocks write ("N", "m^5/(N s)",
"1/(N^2 s)"), through pint: FMI 2.0's <BaseUnit> of an FMU's unit definitions, so an
importer can convert.  A unit whose exponents are not whole (N^0.5) or that is not a
physical unit ("[X]/N": a state vector of mixed units) has none."""
from __future__ import annotations

from functools import lru_cache

# FMI 2.0 BaseUnit exponents, by pint's base unit name
FMI_BASE = {"kilogram": "kg", "meter": "m", "second": "s", "ampere": "A", "kelvin": "K", "mole": "mol",
            "candela": "cd", "radian": "rad"}
DIMENSIONLESS = ("-", "1")


@lru_cache(maxsize=1)
def _registry():
    import pint
    return pint.UnitRegistry()


@lru_cache(maxsize=256)
def base_unit(unit: str) -> tuple[tuple[str, int], ...] | None:
    """((FMI exponent attribute, exponent), ...) of a unit (empty: dimensionless), or
    None when it has no SI form with whole exponents."""
    if unit in DIMENSIONLESS:
        return ()
    if "[" in unit:
        return None
    ureg = _registry()
    try:
        q = ureg.Quantity(1.0, ureg.parse_units(unit.replace("^", "**"))).to_base_units()
    except Exception:          # pint raises its own errors for what it cannot parse
        return None
    if q.magnitude != 1.0:
        return None            # a scaled unit (none in the configuration): not written
    out = []
    for name, exp in q.units._units.items():
        if name not in FMI_BASE or float(exp) != int(exp):
            return None
        out.append((FMI_BASE[name], int(exp)))
    order = list(FMI_BASE.values())
    return tuple(sorted(out, key=lambda kv: order.index(kv[0])))
