"""Loop-timing benchmark (`marc-codegen bench [--out DIR] [--quick]`).

Measures, in one run and side by side, every controller of the model
(model.controllers, so a new block is picked up without changes here):

host timing   the generated step in a C harness (bench/host_step.c: median and
              99th percentile ns/step, per-step clock_gettime, inputs from a
              closed-loop record, outputs stored and checksummed), the cffi
              binding per call and in batch, CasADi from Python (a call per
              step, Function.mapaccum over the record), CasADi's JIT of the
              same function (per call and mapaccum), as ratios to the C harness;
              closed-loop throughput (C simulator vs CasADi mapaccum of the loop).
counts        callgrind instructions per step on the host (inclusive cost of
              <ctrl>_step, glibc CPU tunables pinned), and on an emulated
              Cortex-M4F (the one M4 harness, templates/m4_main.c.jinja, under qemu-system-arm -M mps2-an386
              with bench/target's insn_count plugin): instructions per step,
              .text size, stack usage, CPU load at the configured sample rate.

Results go to OUT/bench.json and OUT/bench.md.  A tool that is missing makes
its section "skipped" with the reason (the tool and its Debian package);
nothing is left out silently.  The harness sources (bench/*.c) and the
bare-metal runtime (bench/target) are package data (codegen.harness), so a
plain `pip install .` runs every section.

floor         the hand-written step of bench/hand/<ctrl>_hand.c (marc), measured by
              the same harnesses on the same records (callgrind, Cortex-M4F mean
              and stress worst, step size, stack) beside the generated step, with
              its outputs compared byte for byte (floor.py, hand.py).

study         the study engine on the same cases serially and on 2 worker processes
              (bench/study_speedup.py's `measure`): wall times and their ratio.

One module per job (host, cffi_paths, casadi_paths, closed_loop, callgrind,
cortex_m4f, floor, study); results.py holds their frozen result dataclasses (the JSON
keys are their field names), runner.py runs the jobs, report.py renders
templates/bench.md.jinja from the results.
"""
from .common import BENCH_DIR, SIZES
from .records import controller_record, stress_record
from .report import markdown
from .results import BenchResult
from .runner import measure, run

__all__ = ["BENCH_DIR", "SIZES", "BenchResult", "controller_record", "markdown", "measure", "run",
           "stress_record"]
