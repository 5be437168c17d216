"""What every benchmark job shares: sizes, subprocess and timing helpers, the machine."""
from __future__ import annotations

import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import threading
import time
from importlib import resources
from types import MappingProxyType
from pathlib import Path

import casadi as ca
import numpy as np

from .. import __version__
from .results import Failed

# bench/ and bench/target/ of the source tree, installed as codegen.harness(.target).
BENCH_DIR = Path(str(resources.files("codegen.harness")))

SIZES = MappingProxyType({
    # rows of the input record, host passes, Python per-call steps,
    # closed-loop steps, callgrind rows, Cortex-M4F rows, long closed-loop steps,
    # study cases (serial and on 2 workers); jit: whether CasADi's JIT paths are
    # measured (a gcc run of about a second per function: the full bench only);
    # cl_repeats: runs of the closed loop (median); study_cpu_rounds: rounds of 10
    # cases for the CPU per case (the least)
    True: MappingProxyType(dict(rows=1000, passes=5, py_steps=200, cl_steps=2000, cg_rows=200, m4_rows=100,
               cl_long=20000, study_cases=8, jit=False, cl_repeats=1, study_cpu_rounds=1)),
    False: MappingProxyType(dict(rows=5000, passes=40, py_steps=3000, cl_steps=25000, cg_rows=2000, m4_rows=1000,
                cl_long=300000, study_cases=40, jit=True, cl_repeats=3, study_cpu_rounds=3)),
})
STUDY_WORKERS = 2


def write_sources(files: dict[str, str], gen: Path) -> Path:
    """The C sources and headers of a render (file name -> text) written into gen."""
    gen.mkdir(parents=True, exist_ok=True)
    for f, text in files.items():
        if f.endswith((".c", ".h")):
            path = gen / f
            data = text.encode("utf-8")
            if path.is_file() and path.read_bytes() == data:
                continue          # a compiler on another thread may be reading it
            tmp = path.with_name(f".{f}.{threading.get_ident()}.tmp")
            tmp.write_bytes(data)
            os.replace(tmp, path)  # whole or not at all, for a reader on another thread
    return gen


def run_cmd(cmd, **kw) -> subprocess.CompletedProcess:
    kw.setdefault("timeout", 600)
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, **kw)


def _version(cmd: list[str]) -> str | None:
    if shutil.which(cmd[0]) is None:
        return None
    try:
        out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             universal_newlines=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return out.strip().splitlines()[0] if out.strip() else None


def machine_info() -> dict:
    info = {"platform": platform.platform(), "python": sys.version.split()[0],
            "casadi": ca.__version__, "numpy": np.__version__, "marc_codegen": __version__,
            "libc": " ".join(platform.libc_ver()), "cpus": os.cpu_count()}
    try:
        lscpu = subprocess.run(["lscpu"], stdout=subprocess.PIPE, universal_newlines=True,
                               timeout=30).stdout
        for key in ("Model name", "Hypervisor vendor", "L1d cache", "L2 cache", "L3 cache"):
            m = re.search(rf"^{key}:\s*(.+)$", lscpu, re.M)
            if m:
                info[key.lower().replace(" ", "_")] = m.group(1).strip()
    except (OSError, subprocess.SubprocessError):
        info["model_name"] = platform.processor() or "unknown"
    for name, cmd in (("gcc", ["gcc", "--version"]), ("valgrind", ["valgrind", "--version"]),
                      ("qemu", ["qemu-system-arm", "--version"]),
                      ("arm_gcc", ["arm-none-eabi-gcc", "--version"])):
        info[name] = _version(cmd) or "not found"
    return info


def median_time(fn, repeats: int) -> float:
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def chunked(step, n: int, chunk: int = 20) -> float:
    """ns per call of step(k) for k in range(n): the median over chunks of `chunk`
    consecutive calls, so that a chunk hit by preemption does not count."""
    per = []
    for k0 in range(0, n - chunk + 1, chunk):
        t0 = time.perf_counter()
        for k in range(k0, k0 + chunk):
            step(k)
        per.append((time.perf_counter() - t0) / chunk * 1e9)
    return statistics.median(per)


class Sections:
    """Runs the jobs: a job that raises becomes a `Failed` section (recorded, reported,
    visible in the table), and its time is added to `seconds[job name]`, which travels
    in the result (bench.json's section_s)."""

    def __init__(self, pool=None) -> None:
        self.seconds: dict[str, float] = {}
        self.pool = pool              # an Executor for `later`, or None: everything in turn
        self._lock = threading.Lock()

    def later(self, fn, *args, **kw):
        """A job that only counts (instructions, sizes: nothing the load changes): on
        the pool beside the timed jobs when there is one; its section by `.result()`."""
        if self.pool is None:
            return _Done(self(fn, *args, **kw))
        return self.pool.submit(self, fn, *args, **kw)

    def record(self, name: str, seconds: float) -> None:
        """The time of a job that ran in another process (its own wall time, not the wait)."""
        with self._lock:
            self.seconds[name] = seconds

    def __call__(self, fn, *args, **kw):
        t0 = time.perf_counter()
        try:
            return fn(*args, **kw)
        except subprocess.CalledProcessError as exc:
            return Failed(f"{' '.join(map(str, exc.cmd))[:300]} failed ({exc.returncode}): "
                          f"{(exc.stderr or '')[-800:]}")
        except Exception as exc:
            return Failed(f"{type(exc).__name__}: {exc}")
        finally:
            with self._lock:
                self.seconds[fn.__name__] = self.seconds.get(fn.__name__, 0.0) + time.perf_counter() - t0


class _Done:
    """A section already computed, with a Future's `result`."""

    def __init__(self, value) -> None:
        self.value = value

    def result(self):
        return self.value
