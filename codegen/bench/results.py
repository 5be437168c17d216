"""The benchmark's results as frozen dataclasses, and their JSON form.

Every section is its measurement dataclass, or `Skipped` (a tool is missing: the
reason names it and its Debian package) or `Failed` (the error).  Field names are
the JSON keys of bench.json; optional fields a section did not measure are left
out of the JSON rather than written as null.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType

from ..jsondata import from_json, omit as _omit, to_json  # the one convention (codegen/jsondata.py)


@dataclass(frozen=True)
class Skipped:
    skipped: str


@dataclass(frozen=True)
class Failed:
    error: str


@dataclass(frozen=True)
class HarnessTiming:
    """bench/host_step.c's JSON ('time' mode), plus the cross-check with the binding."""
    controller: str
    mode: str
    steps: int
    median_ns: float
    p99_ns: float
    min_ns: float
    max_ns: float
    batch_ns: float
    timer_overhead_ns: float
    checksum: float
    checksum_matches_cffi: bool | None = _omit()


@dataclass(frozen=True)
class PathTiming:
    """One Python-side path (cffi or CasADi): ns per step over `steps` steps."""
    ns_per_step: float
    steps: int
    what: str
    compile_s: float | None = _omit()
    max_abs_diff_vs_c: float | None = _omit()


@dataclass(frozen=True)
class ClosedLoop:
    steps: int
    c_steps_per_s: float
    casadi_steps_per_s: float
    speedup: float
    casadi_build_s: float
    what: str


@dataclass(frozen=True)
class ClosedLoopLong:
    steps: int
    fresh_log_steps_per_s: float
    reused_log_steps_per_s: float
    what: str


@dataclass(frozen=True)
class Callgrind:
    instructions_total: int
    steps: int
    instructions_per_step: float
    collect: str
    env: dict


@dataclass(frozen=True)
class StackUse:
    bytes: int
    kind: str


@dataclass(frozen=True)
class CortexM4F:
    steps: int
    flags: str
    harness: str
    insns_per_step_mean: float
    insns_per_step_median: float
    insns_per_step_min: float
    insns_per_step_max: float
    insns_total: int
    text_bytes: int
    undefined_symbols: list
    double_helpers: list
    stack: dict          # function -> StackUse
    step_stack_bytes: int | None
    sample_period_s: float
    clock_hz: float
    cpi_floor: float
    cpi_assumed: float
    load_worst_cpi_floor: float
    load_worst_cpi_assumed: float
    load_mean_cpi_assumed: float
    console: str
    step_text_bytes: int | None = _omit()   # the step function alone (arm-none-eabi-nm -S)
    # the cycle estimate (codegen/bench/m4_cycles.py): per step, without wait states and
    # with `flash_wait_states` on every fetch from a new address; its share of T at clock_hz
    cycles_per_step_mean: float | None = _omit()
    cycles_per_step_max: float | None = _omit()
    cycles_flash_per_step_mean: float | None = _omit()
    cycles_flash_per_step_max: float | None = _omit()
    flash_wait_states: int | None = _omit()
    branch_refill_cycles: int | None = _omit()
    load_worst_cycles: float | None = _omit()        # cycles_per_step_max / (clock_hz T)
    load_worst_cycles_flash: float | None = _omit()
    # the step's outputs on the record (m4_out.bin): compared, never written to the JSON
    outputs: bytes | None = field(default=None, repr=False, compare=False, metadata={"omit": True})

    def step_stack(self) -> StackUse | None:
        return next((v for k, v in self.stack.items() if k.endswith("_step")), None)


@dataclass(frozen=True)
class HandFloor:
    """The hand-written step (bench/hand/<ctrl>_hand.c) measured as the generated one
    is, on the same records; `identical`: its outputs equal the generated step's
    byte for byte (host double checksum, Cortex-M4F float outputs of both records)."""
    source: str
    callgrind_ir_per_step: float
    m4_mean: float
    m4_stress_mean: float
    m4_stress_worst: float
    m4_text_bytes: int          # the hand-written object's .text (the step alone)
    m4_step_text_bytes: int
    m4_step_stack_bytes: int
    identical_host: bool
    identical_m4: bool
    identical_m4_stress: bool


@dataclass(frozen=True)
class StudySpeedup:
    """The study engine on the same cases serially and on `workers` processes."""
    study: str
    cases: int
    controllers: list
    duration_s: float
    extension: str
    cpu_ms_per_case: float
    c_ms_per_case: float
    serial_s: float
    parallel_s: float
    workers: int
    scheduler: str
    speedup: float
    rows_identical: bool
    cpus: int
    load_average: float


# the sections of a controller, in the JSON, and their measurement type
TIMED_PATHS = ("cffi_step", "cffi_raw_step", "cffi_run", "casadi_call", "casadi_mapaccum",
               "casadi_jit_call", "casadi_jit_mapaccum")
SECTION_TYPES = MappingProxyType({
    "c_harness": HarnessTiming, **{k: PathTiming for k in TIMED_PATHS},
    "closed_loop": ClosedLoop, "closed_loop_long": ClosedLoopLong,
    "callgrind": Callgrind, "cortex_m4f": CortexM4F, "cortex_m4f_stress": CortexM4F,
    "hand": HandFloor})


@dataclass(frozen=True)
class ControllerResult:
    sample_period_s: float
    c_harness: object
    cffi_step: object
    cffi_raw_step: object
    cffi_run: object
    casadi_call: object
    casadi_mapaccum: object
    casadi_jit_call: object
    casadi_jit_mapaccum: object
    ratios_to_c: dict       # path -> its ns per step / the harness's batch ns
    closed_loop: object
    closed_loop_long: object
    callgrind: object
    cortex_m4f: object
    cortex_m4f_stress: object
    hand: object = _omit()  # HandFloor | Skipped | Failed; absent before it existed

    def sections(self):
        """(key, section) for every measured section."""
        return [(k, getattr(self, k)) for k in SECTION_TYPES if getattr(self, k) is not None]


@dataclass(frozen=True)
class BenchResult:
    command: str
    quick: bool
    sizes: dict
    machine: dict
    host_cflags: str
    controllers: dict       # name -> ControllerResult, in the model's order
    elapsed_s: float
    section_s: dict         # job -> seconds spent in it (summed over controllers)
    study_speedup: object = _omit()   # StudySpeedup | Skipped | Failed; absent before it existed

    def to_json(self) -> dict:
        return to_json(self)

    @classmethod
    def from_json(cls, d: dict) -> "BenchResult":
        ctrl = {name: from_json(ControllerResult, r, **{k: (lambda v, t=t: section_from_json(t, v))
                                                        for k, t in SECTION_TYPES.items()})
                for name, r in d["controllers"].items()}
        return from_json(cls, d, controllers=lambda _: ctrl,
                         study_speedup=lambda ss: None if ss is None else section_from_json(StudySpeedup, ss))


def section_from_json(cls, d: dict):
    if "skipped" in d:
        return Skipped(d["skipped"])
    if "error" in d:
        return Failed(d["error"])
    if cls is CortexM4F:
        return from_json(cls, d, stack=lambda s: {k: from_json(StackUse, v) for k, v in s.items()})
    return from_json(cls, d)
