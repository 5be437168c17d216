"""bench.md from a BenchResult, through templates/bench.md.jinja (the one render helper).

The helpers below make each cell: a number formatted as every table of the project
formats it, or the section's status (`skipped: <reason>`, `ERROR: <error>`).
"""
from __future__ import annotations

from .. import render
from .callgrind import GLIBC_TUNABLES
from . import m4_cycles
from .common import STUDY_WORKERS
from .cortex_m4f import CPI_ASSUMED, CPI_FLOOR, M4_FLAGS
from .results import BenchResult, CortexM4F, Failed, PathTiming, Skipped

TIMED_ROWS = (("cffi_run", "cffi, batch `Controller.run`"),
              ("cffi_raw_step", "cffi, raw `lib.<ctrl>_step` per call"),
              ("cffi_step", "cffi, `Controller.step` per call"),
              ("casadi_jit_mapaccum", "CasADi JIT, mapaccum"),
              ("casadi_mapaccum", "CasADi, mapaccum"),
              ("casadi_jit_call", "CasADi JIT, call per step"),
              ("casadi_call", "CasADi, call per step"))


def fmt(v, digits=3) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        if v == 0:
            return "0"
        a = abs(v)
        if a >= 1e5:
            return f"{v:.3g}"
        if a >= 100:
            return f"{v:.0f}"
        return f"{v:.{digits}g}"
    return str(v)


def status(section) -> str | None:
    if isinstance(section, Skipped):
        return f"skipped: {section.skipped}"
    if isinstance(section, Failed):
        return f"ERROR: {section.error}"
    return None


def value(section, field: str, digits: int = 3, scale: float | None = None, suffix: str = "") -> str:
    s = status(section)
    if s:
        return s
    v = getattr(section, field)
    return fmt(v if scale is None else v * scale, digits) + suffix


def cycles_pair(section, mean: str, worst: str) -> str:
    s = status(section)
    if s:
        return s
    if getattr(section, mean, None) is None:
        return "-"
    return f"{fmt(getattr(section, mean), 5)} / {fmt(getattr(section, worst), 5)}"


def shares(section) -> str:
    s = status(section)
    if s:
        return s
    if getattr(section, "load_worst_cycles", None) is None:
        return "-"
    return f"{fmt(section.load_worst_cycles * 100, 3)} % / {fmt(section.load_worst_cycles_flash * 100, 3)} %"


def timed(c, key: str) -> str:
    d = getattr(c, key)
    s = status(d)
    if s:
        return s
    ratio = c.ratios_to_c.get(key)
    return f"{fmt(d.ns_per_step)} (x{fmt(ratio)})" if ratio else fmt(d.ns_per_step)


def ratio(a, b) -> str:
    if not (isinstance(a, PathTiming) and isinstance(b, PathTiming)):
        return "-"
    return fmt(a.ns_per_step / b.ns_per_step)


def min_max(d) -> str:
    return status(d) or f"{fmt(d.insns_per_step_min)} / {fmt(d.insns_per_step_max)}"


def stack(d) -> str:
    if not isinstance(d, CortexM4F):
        return status(d) or "-"
    st = d.step_stack()
    return f"{st.bytes} ({st.kind})" if st else "-"


def helpers(d) -> str:
    return status(d) or (", ".join(d.double_helpers) or "none")


# (label, HandFloor field, the generated figure from a ControllerResult)
HAND_ROWS = (
    ("host x86-64, callgrind Ir per step (double)", "callgrind_ir_per_step",
     lambda c: c.callgrind.instructions_per_step),
    ("Cortex-M4F, mean (float)", "m4_mean", lambda c: c.cortex_m4f.insns_per_step_mean),
    ("Cortex-M4F, stress record, mean", "m4_stress_mean", lambda c: c.cortex_m4f_stress.insns_per_step_mean),
    ("Cortex-M4F, stress record, worst step", "m4_stress_worst", lambda c: c.cortex_m4f_stress.insns_per_step_max),
    ("Cortex-M4F, step function [bytes]", "m4_step_text_bytes", lambda c: c.cortex_m4f.step_text_bytes),
    ("Cortex-M4F, step stack [bytes]", "m4_step_stack_bytes", lambda c: c.cortex_m4f.step_stack_bytes),
)


def hand_cells(c, field: str, generated) -> list[str]:
    """generated, hand-written, generated / hand-written; or the section's status."""
    s = status(c.hand) or status(c.cortex_m4f) or status(c.cortex_m4f_stress) or status(c.callgrind)
    if s:
        return [s, "-", "-"]
    g, h = generated(c), getattr(c.hand, field)
    if g is None or h is None:
        return ["-", fmt(h), "-"]
    return [fmt(float(g), 5), fmt(float(h), 5), f"{g / h:.2f}"]


def markdown(res: BenchResult) -> str:
    C = list(res.controllers.values())
    hands = [(n, c) for n, c in res.controllers.items() if c.hand is not None]
    return render.render(
        "bench.md.jinja", r=res, m=res.machine, names=list(res.controllers), C=C,
        periods=sorted({c.sample_period_s for c in C}), timed_rows=TIMED_ROWS,
        value=value, timed=timed, ratio=ratio, min_max=min_max, stack=stack, helpers=helpers,
        status=status, fmt=fmt, hands=hands, hand_rows=HAND_ROWS, hand_cells=hand_cells, g=lambda x: format(x, "g"), workers=STUDY_WORKERS,
        cpi_floor=CPI_FLOOR, cpi_assumed=CPI_ASSUMED, glibc_tunables=GLIBC_TUNABLES, m4_flags=M4_FLAGS,
        cycles_pair=cycles_pair, shares=shares, flash_ws=m4_cycles.FLASH_WAIT_STATES, refill=m4_cycles.REFILL)
