"""`marc-codegen bench`: every job for every controller, then the study, then the report."""
from __future__ import annotations

import contextlib
import json
import shutil
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .. import binding, config, generate, progress, toolchain
from . import hand, report
from .callgrind import callgrind_count
from .casadi_paths import casadi_paths
from .cffi_paths import cffi_paths
from .closed_loop import closed_loop, closed_loop_long
from . import floor as floor_job
from .common import BENCH_DIR, SIZES, STUDY_WORKERS, Sections, _Done, machine_info
from .cortex_m4f import m4_count, m4_runtime, missing_tools
from .host import HOST_CFLAGS, build_host_harness, host_c_timing
from .records import controller_record, stress_record, write_inputs
from .results import BenchResult, ControllerResult, Failed, HarnessTiming, PathTiming, Skipped
from . import study
from .study import study_speedup


# --quick's threads for the compilations and counting jobs (a subprocess each: the
# second core's work while the main thread runs the Python paths)
QUICK_THREADS = 2
CFFI_PATHS = ("cffi_step", "cffi_raw_step", "cffi_run")
CASADI_PATHS = ("casadi_call", "casadi_mapaccum", "casadi_jit_call", "casadi_jit_mapaccum")


def _each(result, keys) -> dict:
    """A job's paths, or its one Failed section for each of them."""
    return result if isinstance(result, dict) else {k: result for k in keys}


def _controller(sec: Sections, ext, files_d, files_f, block, sz, work: Path,
                harness_missing: str | None, m4_missing: str | None, built):
    """The jobs of one controller; returns what makes its ControllerResult once the
    counting jobs (Sections.later) are in.  built: the host harness's build (a section
    submitted by `measure`, or None when harness_missing says why not)."""
    name = block.name
    T = block.defaults()["T"]
    _, U = controller_record(ext, name, sz["rows"])
    inputs = work / f"inputs_{name}.bin"
    write_inputs(U, ext.dtype, inputs)
    # the Python paths first: the harness is being built meanwhile (--quick)
    paths = {**_each(sec(cffi_paths, ext, name, U, sz["py_steps"]), CFFI_PATHS),
             **_each(sec(casadi_paths, ext, name, U, sz["py_steps"], work, sz["jit"]), CASADI_PATHS)}
    exe = None
    if harness_missing:
        harness = Skipped(harness_missing)
    else:
        exe = built.result()
        if isinstance(exe, Failed):
            harness, exe = exe, None
        else:
            c = binding.Controller(ext, name)
            c.reset()
            harness = sec(host_c_timing, exe, inputs, sz["rows"], sz["passes"], c.run(U))
    # Ratios against the harness's throughput (median pass, ns/step), which is
    # what the other paths measure (time over a record / steps).
    base = harness.batch_ns if isinstance(harness, HarnessTiming) else None
    ratios = {k: v.ns_per_step / base for k, v in paths.items()
              if isinstance(v, PathTiming) and base}
    cg_in = work / f"inputs_{name}_cg.bin"
    if exe is None:
        cg = _done(Skipped("host harness not built (gcc not found or failed)"))
    else:
        write_inputs(U[:sz["cg_rows"]], ext.dtype, cg_in)
        cg = sec.later(callgrind_count, exe, name, cg_in, sz["cg_rows"], work)
    # the worst cases: projection tails and fault samples (stress_record)
    Us, theta = stress_record(block, U[:sz["m4_rows"]])
    m4 = _done(Skipped(m4_missing)) if m4_missing else sec.later(m4_count, files_f, name, U[:sz["m4_rows"]], T, work)
    m4s = (_done(Skipped(m4_missing)) if m4_missing else
           sec.later(m4_count, files_f, name, Us, T, work, theta=theta, tag="_stress"))
    floor = (_done(None) if hand.source(name) is None else   # no hand-written step: no section
             _done(Skipped("host harness not built")) if exe is None else
             sec.later(hand_floor, files_d, files_f, name, T, exe, inputs, sz["rows"], cg_in, sz["cg_rows"],
                       U[:sz["m4_rows"]], Us, theta, m4, m4s, work))
    closed = sec(closed_loop, ext, name, sz["cl_steps"], sz["cl_repeats"])
    closed_long = sec(closed_loop_long, ext, name, sz["cl_long"])
    return lambda: ControllerResult(
        sample_period_s=T, c_harness=harness, **paths, ratios_to_c=ratios,
        closed_loop=closed, closed_loop_long=closed_long, callgrind=cg.result(),
        cortex_m4f=m4.result(), cortex_m4f_stress=m4s.result(), hand=floor.result())


def _done(value):
    return _Done(value)


def hand_floor(files_d, files_f, name, T, exe, inputs, rows, cg_in, cg_rows, U_m4, Us, theta, m4, m4s, work):
    """floor.hand_floor once the generated step's counts are in (m4, m4s: their sections)."""
    return floor_job.hand_floor(files_d, files_f, name, T, exe, inputs, rows, cg_in, cg_rows, U_m4, Us,
                                theta, m4.result(), m4s.result(), work)


def measure(quick: bool = False, cfg: config.Config | None = None) -> BenchResult:
    sz = SIZES[bool(quick)]
    t_start = time.perf_counter()
    # --quick: the compilations and the counting jobs (compilers, QEMU, valgrind) run
    # on two more threads beside the timed ones, and the study in a process of its own
    # from the start, its Python work on the second core (the counts do not depend on
    # the load; the quick timings are a smoke run); the full bench runs every job
    # alone, in turn.
    with tempfile.TemporaryDirectory(prefix="marc-bench.") as tmp, \
            ThreadPoolExecutor(QUICK_THREADS) if quick else contextlib.nullcontext() as pool, \
            contextlib.ExitStack() as stack:
        work = Path(tmp)
        background = None
        if quick:
            background = study.Background(sz["study_cases"], STUDY_WORKERS, sz["study_cpu_rounds"], work)
            stack.callback(background.stop)
        cfg = cfg or config.load()
        model = generate.build_model(cfg)
        files_d = generate.render_files(model)
        files_f = generate.render_files(model, generate.CBackend(precision="float"))
        ext = binding.load(model, files=files_d)
        harness_missing = (f"{BENCH_DIR / 'host_step.c'} not found (a broken install: reinstall marc-codegen)"
                           if not (BENCH_DIR / "host_step.c").is_file() else
                           None if shutil.which("gcc") else toolchain.missing_tool("gcc"))
        m4_missing = missing_tools()
        sec = Sections(pool)
        # every host harness first: the pool compiles them while the Python paths run
        built = {b.name: None if harness_missing else sec.later(build_host_harness, files_d, b.name, work)
                 for b in model.controllers}
        if not m4_missing:
            sec(m4_runtime, work)   # when it fails, every m4_count fails and says why
        pending = {}
        for block in progress.steps(model.controllers, "bench"):
            pending[block.name] = _controller(sec, ext, files_d, files_f, block, sz, work,
                                              harness_missing, m4_missing, built[block.name])
        progress.note(f"bench: study speed-up, {sz['study_cases']} cases, 1 and {STUDY_WORKERS} workers"
                      + (" (started beside the other jobs)" if background else ""))
        if background is None:
            speedup = sec(study_speedup, sz["study_cases"], STUDY_WORKERS, sz["study_cpu_rounds"])
        else:
            speedup = sec(background.study_speedup)
            sec.record("study_speedup", background.elapsed)
        controllers = {name: finish() for name, finish in pending.items()}
    return BenchResult(command="marc-codegen bench" + (" --quick" if quick else ""), quick=bool(quick),
                       sizes=dict(sz), machine=machine_info(), host_cflags=" ".join(HOST_CFLAGS),
                       controllers=controllers, elapsed_s=time.perf_counter() - t_start,
                       section_s=dict(sec.seconds), study_speedup=speedup)


def run(out: Path, quick: bool = False, cfg: config.Config | None = None) -> dict:
    """Measure, write OUT/bench.json and OUT/bench.md; returns the JSON form."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    res = measure(quick, cfg)
    data = res.to_json()
    # in the dataclasses' order, controllers in the model's: bench.md renders again from it
    (out / "bench.json").write_text(json.dumps(data, indent=2) + "\n")
    (out / "bench.md").write_text(report.markdown(res))
    return data
