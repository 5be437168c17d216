"""Closed-loop verification: the compiled generated C against CasADi's evaluation
of the symbolic blocks, on the same scenario."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import simulate, spec
from .binding import ClosedLoop, Extension
from .loops import Loop

# Double precision: the C performs CasADi's operations in CasADi's order with
# -ffp-contract=off, so anything beyond the last bits is a defect.
# Single precision (the whole loop, rig model included, in float) against the
# double symbolic model: max |error| / max |reference| per logged signal over the
# scenario below.  Measured worst 8.6e-5 (sim_marc, 2 s = 10000 steps; printed by
# `marc-codegen build --precision float`), about 1450 float epsilons (2^-24).  The bound does not
# grow with the horizon: the sampled error loop contracts by (1 - kappa) per
# sample (kappa = 0.5 caps (c1 + theta b s1) T) and the rig is damped, so each
# rounding error is forgotten within a few samples instead of accumulating.
# The tolerance keeps a margin of ~11x over the measurement (docs/embedded.md).
REL_TOL = {"double": 1e-12, "float": 1e-3}


def scenario(loop: Loop, T: float, duration: float = 2.0, seed: int = 1) -> np.ndarray:
    """A force command, a road input, a disturbance and sensor noise (fixed seed): every
    noise input at its check level of spec.EXOGENOUS, drawn in that table's order.
    A loop with a scenario of its own (the full car's four corners) draws that."""
    if loop.scenario is not None:
        return loop.scenario(loop, T, duration, seed)
    n = int(round(duration / T))
    t = np.arange(n) * T
    rng = np.random.default_rng(seed)
    cols = {
        "F_d": 800 * np.sin(2 * np.pi * 2 * t) + 400 * np.sin(2 * np.pi * 7 * t) + 300 * (t > 0.5 * duration),
        "xr_dot": 0.08 * np.sin(2 * np.pi * 1.5 * t) + 0.03 * np.sin(2 * np.pi * 11 * t),
        "d": 50 * np.sin(2 * np.pi * 3 * t),
    }
    for e in spec.EXOGENOUS:
        if e.name not in cols:
            cols[e.name] = e.check_std() * rng.standard_normal(n)
    return np.column_stack([cols[s.name] for s in loop.exo])


@dataclass(frozen=True)
class Row:
    signal: str
    max_ref: float
    max_abs: float
    max_rel: float
    unit: str = "-"          # of max |ref| and max abs diff ("-": dimensionless)


@dataclass(frozen=True)
class Report:
    loop: str
    precision: str
    steps: int
    rows: tuple[Row, ...]
    tolerance: float

    @property
    def worst_rel(self) -> float:
        return max(r.max_rel for r in self.rows)

    @property
    def ok(self) -> bool:
        return all(np.isfinite(r.max_rel) and r.max_rel <= self.tolerance for r in self.rows)


def compare(names: list[str], c: np.ndarray, ref: np.ndarray) -> tuple[Row, ...]:
    rows = []
    for j, name in enumerate(names):
        a, r = c[:, j].astype(float), ref[:, j]
        scale = float(np.max(np.abs(r)))
        err = float(np.max(np.abs(a - r))) if np.all(np.isfinite(a)) else float("inf")
        rows.append(Row(name, scale, err, err / scale if scale > 0 else (0.0 if err == 0 else float("inf"))))
    return tuple(rows)


def compare_params(sim: ClosedLoop) -> Row:
    """The C's initial parameters against the symbolic model's values: the closed
    loop below runs CasADi at the C's parameters, so a constant edited in the C
    (c1 = 999 instead of 140) is caught here, not there.  One row: the worst."""
    worst = Row("params", 0.0, 0.0, 0.0)
    for part, ctl in (("plant", sim.plant), ("ctrl", sim.controller)):
        unit = {p.name: p.unit or "-" for p in ctl.block.params}
        for name, want in ctl.block.defaults().items():
            got = ctl.params[name]
            err = abs(got - want) if np.isfinite(got) else float("inf")
            rel = err / abs(want) if want else (0.0 if err == 0 else float("inf"))
            if rel > worst.max_rel or worst.signal == "params":
                worst = Row(f"params ({part}.{name})", abs(want), err, rel, unit.get(name, "-"))
    return worst


def units(loop: Loop) -> dict[str, str]:
    """The unit of every logged signal, from the blocks' declarations."""
    out = {}
    for prefix, b, group in (("x", loop.plant, "state"), ("xc", loop.controller, "state"),
                             ("plant", loop.plant, "outputs"), ("ctrl", loop.controller, "outputs")):
        for sig in getattr(b, group):
            out[f"{prefix}.{sig.name}"] = sig.unit or "-"
    return out


def reference(loop: Loop, E: np.ndarray, pp: dict, pc: dict, c: np.ndarray) -> np.ndarray:
    """CasADi's log of the loop; or c itself when c hashes to the digest kept from
    CasADi's run of this very function and input (refcache): then c is that log, bit for
    bit.  Any other c gets CasADi's run, whose digest is then kept."""
    from . import refcache
    inputs = simulate.reference_inputs(loop, E, pp, pc)
    k = refcache.key(*inputs)
    if c.dtype == np.float64 and refcache.known(k) == refcache.digest(c):
        return c
    ref = simulate.reference_run(loop, E, pp, pc, inputs=inputs)
    refcache.remember(k, refcache.digest(ref))
    return ref


def verify_loop(ext: Extension, controller: str, duration: float = 2.0) -> Report:
    sim = ClosedLoop(ext, controller)
    loop = sim.loop
    T = loop.controller.defaults()["T"]
    E = scenario(loop, T, duration)
    sim.reset()
    c = sim.run(E)
    ref = reference(loop, E, sim.plant.params.as_dict(), sim.controller.params.as_dict(), c)
    prec = ext.backend.precision
    unit = units(loop)
    rows = tuple(Row(r.signal, r.max_ref, r.max_abs, r.max_rel, unit.get(r.signal, "-"))
                 for r in compare(loop.log_names(), c, ref)) + (compare_params(sim),)
    return Report(loop.name, prec, E.shape[0], rows, REL_TOL.get(prec, 0.0))


def format_report(rep: Report) -> str:
    lines = [f"{rep.loop}: generated C ({rep.precision}) vs CasADi, {rep.steps} steps "
             f"-> {'OK' if rep.ok else 'MISMATCH'} (worst relative {rep.worst_rel:.3g}, "
             f"tolerance {rep.tolerance:g})",
             f"  {'signal':<22}{'max |ref|':>14}{'max abs diff':>16}{'max rel diff':>16}  unit"]
    for r in rep.rows:
        lines.append(f"  {r.signal:<22}{r.max_ref:>14.6g}{r.max_abs:>16.3g}{r.max_rel:>16.3g}  {r.unit}")
    return "\n".join(lines)
