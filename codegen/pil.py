"""Processor-in-the-loop: the float controller cross-compiled for a Cortex-M4F,
run bare-metal under QEMU (mps2-an386), against the host float build.

The generated controller (float precision) is compiled with arm-none-eabi-gcc
(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2
-ffp-contract=off) and linked with the bare-metal runtime of bench/target
(start-up code, linker script, semihosting); its sources are used in place,
the build goes to a temporary folder.  A replay log of controller inputs
(float32, row-major, one row per sample) is read by the target through
semihosting, every row is stepped, the outputs are written back as float32,
and the host compares them with the cffi float build on the same log, in ULP
(units in the last place of float32).

    python -m codegen.pil [--controller marc] [--steps 4000]
"""
from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import binding, config, generate, simulate, verify

ROOT = Path(__file__).resolve().parent.parent
RUNTIME = ROOT / "bench" / "target"
RUNTIME_SRCS = ("startup.c", "semihost.c", "syscalls.c", "bench.c")
ARCH = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16")
CFLAGS = ARCH + ("-O2", "-std=c99", "-ffp-contract=off", "-fno-fast-math", "-ffunction-sections",
                 "-fdata-sections", "-Wall", "-Wextra", "-Wdouble-promotion")
LDFLAGS = ARCH + ("-nostartfiles", "--specs=nano.specs", "-Wl,--gc-sections")
LDLIBS = ("-Wl,--start-group", "-lm", "-lc", "-lnosys", "-lgcc", "-Wl,--end-group")
CC, NM, QEMU = "arm-none-eabi-gcc", "arm-none-eabi-nm", "qemu-system-arm"
MAX_STEPS = 20000
ULP_TOL = 4     # stated bound: target vs host float build, per output sample


class PILError(RuntimeError):
    pass


def missing_tools() -> list[str]:
    """Names of the tools PIL needs that are not installed (empty: PIL can run)."""
    return [t for t in (CC, NM, QEMU) if shutil.which(t) is None] + (
        [] if (RUNTIME / "startup.c").exists() else [f"{RUNTIME}/startup.c"])


HARNESS = r"""
/* PIL harness: step {n} over a float32 replay log read through semihosting. */
#include <stddef.h>
#include <stdint.h>
#include "semihost.h"
#include "bench.h"
#include "{n}.h"

#define MAX_STEPS {max_steps}U
#define N_IN {n_in}U
#define N_OUT {n_out}U

static {n}_inputs_t u_log[MAX_STEPS];
static {n}_outputs_t y_log[MAX_STEPS];

int main(void)
{{
    {n}_params_t p;
    {n}_state_t x;
    long got = semihost_read_file("pil_in.bin", u_log, sizeof u_log);
    size_t count, k;
    if (got < 0 || ((size_t)got % sizeof u_log[0]) != 0U) {{
        semihost_write0("pil: cannot read pil_in.bin\n");
        return 2;
    }}
    count = (size_t)got / sizeof u_log[0];
    {n}_init(&p, &x);
    bench_start();
    for (k = 0U; k < count; ++k) {{
        {n}_step(&p, &x, &u_log[k], &y_log[k]);
    }}
    bench_stop();
    if (semihost_write_file("pil_out.bin", y_log, count * sizeof y_log[0]) < 0) {{
        return 3;
    }}
    semihost_write0("pil: steps=");
    semihost_put_u32((uint32_t)count);
    semihost_write0("\n");
    return 0;
}}
"""


def replay_log(ext: binding.Extension, controller: str, steps: int, bad_every: int = 0) -> np.ndarray:
    """Controller inputs recorded from the verification scenario's closed loop
    (CasADi reference), as float32; optionally a NaN/inf/absurd value every
    bad_every samples, cycling through the inputs, to run the fault path too."""
    loop = ext.model.loop(controller)
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, duration=steps * T)
    log = simulate.reference_run(loop, E)
    col = {n: j for j, n in enumerate(loop.log_names())}
    exo = {s.name: j for j, s in enumerate(loop.exo)}
    U = np.zeros((E.shape[0], len(loop.controller.inputs)), dtype=np.float32)
    for i, (name, terms) in enumerate(dict(loop.controller_inputs).items()):
        acc = np.zeros(E.shape[0])
        for t in terms:
            acc += E[:, exo[t.name]] if t.source == "exo" else log[:, col[f"plant.{t.name}"]]
        U[:, loop.controller.names("inputs").index(name)] = acc
    if bad_every:
        bad = (np.nan, np.inf, -np.inf, 1e30)
        for j, k in enumerate(range(bad_every, U.shape[0], bad_every)):
            U[k, j % U.shape[1]] = bad[(j // U.shape[1]) % len(bad)]
    return U


def ulp_distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b| in float32 ULP (ordered-integer distance; equal NaNs are 0 apart)."""
    def ordered(x):
        i = np.ascontiguousarray(x, dtype=np.float32).view(np.int32).astype(np.int64)
        return np.where(i < 0, -(i & 0x7FFFFFFF), i)
    d = np.abs(ordered(a) - ordered(b))
    both_nan = np.isnan(a) & np.isnan(b)
    return np.where(both_nan, 0, d)


@dataclass(frozen=True)
class PILResult:
    controller: str
    steps: int
    max_ulp: int
    worst_signal: str
    per_signal: dict[str, int]
    target: np.ndarray
    host: np.ndarray
    stdout: str

    @property
    def ok(self) -> bool:
        return self.max_ulp <= ULP_TOL


def _run(cmd: list[str], cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout)
    if r.returncode != 0:
        raise PILError(f"{' '.join(cmd)}: exit {r.returncode}\n{r.stdout}\n{r.stderr}")
    return r


def build_elf(files: dict[str, str], controller: str, n_in: int, n_out: int, work: Path,
              max_steps: int = MAX_STEPS) -> Path:
    """Write the generated sources and the harness into work/ and link pil.elf."""
    for name, text in files.items():
        (work / name).write_text(text, encoding="utf-8")
    (work / "pil_main.c").write_text(HARNESS.format(n=controller, n_in=n_in, n_out=n_out,
                                                    max_steps=max_steps), encoding="utf-8")
    srcs = [str(RUNTIME / s) for s in RUNTIME_SRCS] + [str(work / f"{controller}.c"),
                                                       str(work / "pil_main.c")]
    objs = []
    for s in srcs:
        o = work / (Path(s).stem + ".o")
        _run([CC, *CFLAGS, f"-I{RUNTIME}", f"-I{work}", "-c", s, "-o", str(o)], work)
        objs.append(str(o))
    undefined = _run([NM, "-u", str(work / f"{controller}.o")], work).stdout
    if "__aeabi_d" in undefined:
        raise PILError(f"{controller}.o calls soft-double helpers:\n{undefined}")
    elf = work / "pil.elf"
    _run([CC, *LDFLAGS, f"-T{RUNTIME / 'mps2_an386.ld'}", "-o", str(elf), *objs, *LDLIBS], work)
    return elf


def run_pil(controller: str = "marc", steps: int = 4000, bad_every: int = 97,
            cfg: config.Config | None = None, keep: Path | None = None) -> PILResult:
    missing = missing_tools()
    if missing:
        raise PILError("PIL needs " + ", ".join(missing))
    if steps > MAX_STEPS:
        raise PILError(f"at most {MAX_STEPS} steps")
    model = generate.build_model(cfg or config.load())
    backend = generate.CBackend("float")
    files = generate.render_files(model, backend)
    ext = binding.load(model, backend, files=files)
    block = model.block(controller)
    U = replay_log(ext, controller, steps, bad_every)
    host = binding.Controller(ext, controller).run(U)
    work = Path(tempfile.mkdtemp(prefix="marc-pil.")) if keep is None else Path(keep)
    work.mkdir(parents=True, exist_ok=True)
    try:
        elf = build_elf({n: t for n, t in files.items() if n.endswith((".c", ".h"))},
                        controller, len(block.inputs), len(block.outputs), work)
        (work / "pil_in.bin").write_bytes(np.ascontiguousarray(U, dtype="<f4").tobytes())
        r = _run(["timeout", "--kill-after=5", "300", QEMU, "-M", "mps2-an386", "-nographic",
                  "-semihosting-config", "enable=on,target=native", "-kernel", str(elf)], work)
        out = np.frombuffer((work / "pil_out.bin").read_bytes(), dtype="<f4")
        target = out.reshape(-1, len(block.outputs))
        if target.shape != host.shape:
            raise PILError(f"target wrote {target.shape[0]} rows, expected {host.shape[0]}")
        d = ulp_distance(target, host)
        per = {n: int(d[:, j].max()) for j, n in enumerate(block.names("outputs"))}
        worst = max(per, key=per.get)
        return PILResult(controller, U.shape[0], per[worst], worst, per, target, host,
                         r.stdout + r.stderr)
    finally:
        if keep is None:
            shutil.rmtree(work, ignore_errors=True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m codegen.pil", description=__doc__.split("\n")[0])
    ap.add_argument("--controller", default="marc")
    ap.add_argument("--steps", type=int, default=4000)
    ap.add_argument("--bad-every", type=int, default=97, help="a bad sample every N (0: none)")
    ap.add_argument("--keep", metavar="DIR", help="build and run in DIR and keep it")
    a = ap.parse_args(argv)

    def bad(msg: str) -> int:
        print(f"marc-codegen: error: {msg}"[:300], file=sys.stderr)
        return 2

    if not 1 <= a.steps <= MAX_STEPS:
        return bad(f"--steps: must lie in [1, {MAX_STEPS}], got {a.steps}")
    if a.bad_every < 0:
        return bad(f"--bad-every: must be >= 0 (0: no bad samples), got {a.bad_every}")
    known = [c.name for c in generate.build_model(config.load()).controllers]
    if a.controller not in known:
        return bad(f"--controller: unknown controller {a.controller[:60]!r} (known: {', '.join(known)})")
    if a.keep and Path(a.keep).exists() and not Path(a.keep).is_dir():
        return bad(f"--keep: {a.keep} exists and is not a folder")
    missing = missing_tools()
    if missing:
        print(f"pil: skipped, missing {', '.join(missing)} (Debian: apt-get install gcc-arm-none-eabi "
              "libnewlib-arm-none-eabi qemu-system-arm)")
        return 0
    r = run_pil(a.controller, a.steps, a.bad_every, keep=Path(a.keep) if a.keep else None)
    print(f"pil: {r.controller}, {r.steps} steps on qemu mps2-an386 (Cortex-M4F) vs host float build: "
          f"max {r.max_ulp} ULP ({r.worst_signal}), bound {ULP_TOL} -> {'OK' if r.ok else 'FAIL'}")
    for n, v in r.per_signal.items():
        print(f"  {n:<14}{v:>6} ULP")
    return 0 if r.ok else 1


if __name__ == "__main__":
    sys.exit(main())
