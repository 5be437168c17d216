"""Processor-in-the-loop: the float controller cross-compiled for a Cortex-M4F,
run bare-metal under QEMU (mps2-an386), against the host float build.

The generated controller (float precision) and the one M4 harness
(templates/m4_main.c.jinja, shared with the benchmark) are built by the one bare-metal build path
(codegen/baremetal.py: bench/target's Makefile and runtime, the flags of
codegen/toolchain.py) into a temporary folder.  A replay log of controller inputs
(float32, row-major, one row per sample) is read by the target through
semihosting, every row is stepped, the outputs are written back as float32,
and the host compares them with the cffi float build on the same log, in ULP
(units in the last place of float32).

    marc-codegen pil [--controller marc] [--steps 4000]    (or python -m codegen.pil)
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

from . import baremetal, binding, config, generate, simulate, verify

NM = "arm-none-eabi-nm"
MAX_STEPS = 20000
ULP_TOL = 4     # stated bound: target vs host float build, per output sample


class PILError(RuntimeError):
    pass


BOARD_RAM = 4 << 20          # mps2-an386 (bench/target/mps2_an386.ld)
RAM_RESERVED = 64 << 10      # stack, .data and the runtime's own


def missing_tools() -> list[str]:
    """One line per missing tool PIL needs, naming its Debian package (empty: PIL can run)."""
    m = baremetal.missing()
    return [m] if m else []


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


def build_elf(files: dict[str, str], controller: str, work: Path, max_steps: int = MAX_STEPS) -> Path:
    """The one M4 harness for `controller` in work/ (baremetal.controller_elf), checked
    for soft-double helper calls."""
    elf = baremetal.controller_elf(files, controller, work, max_steps)
    undefined = _run([NM, "-u", str(baremetal.object_of(work, controller))], work).stdout
    if "__aeabi_d" in undefined:
        raise PILError(f"{controller}.o calls soft-double helpers:\n{undefined}")
    return elf


def run_pil(controller: str = "marc", steps: int = 4000, bad_every: int = 97,
            cfg: config.Config | None = None, keep: Path | None = None) -> PILResult:
    missing = missing_tools()
    if missing:
        raise PILError("; ".join(missing))
    if steps > MAX_STEPS:
        raise PILError(f"at most {MAX_STEPS} steps")
    model = generate.build_model(cfg or config.load())
    backend = generate.CBackend("float")
    files = generate.render_files(model, backend)
    ext = binding.load(model, backend, files=files)
    block = model.block(controller)
    # the harness keeps every input and output row on the board (float): the full car's
    # 83 fields a row fill its 4 MiB RAM at about 12000 steps
    need = steps * 4 * (len(block.inputs) + len(block.outputs))
    if need > BOARD_RAM - RAM_RESERVED:
        raise config.ConfigError(f"--steps: {steps} steps of {controller} need {need / 2 ** 20:.2f} MiB of "
                                 f"the board's {BOARD_RAM >> 20} MiB RAM; at most "
                                 f"{(BOARD_RAM - RAM_RESERVED) // (4 * (len(block.inputs) + len(block.outputs)))}")
    U = replay_log(ext, controller, steps, bad_every)
    host = binding.Controller(ext, controller).run(U)
    work = Path(tempfile.mkdtemp(prefix="marc-pil.")) if keep is None else Path(keep)
    work.mkdir(parents=True, exist_ok=True)
    try:
        elf = build_elf(files, controller, work, max_steps=steps)
        (work / baremetal.IN_FILE).write_bytes(np.ascontiguousarray(U, dtype="<f4").tobytes())
        r = _run(["timeout", "--kill-after=5", "300", *baremetal.QEMU, "-kernel", str(elf)], work)
        raw = (work / baremetal.OUT_FILE).read_bytes()
        # float build: every field 4 bytes (float32, or uint32 for a fault word or flag)
        out = np.frombuffer(raw, dtype="<f4").reshape(-1, len(block.outputs)).copy()
        words = np.frombuffer(raw, dtype="<u4").reshape(-1, len(block.outputs))
        for j, s in enumerate(block.outputs):
            if s.is_int:
                out[:, j] = words[:, j].astype(np.float32)
        target = out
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


def add_arguments(ap: argparse.ArgumentParser) -> None:
    ap.add_argument("--controller", default="marc", metavar="NAME",
                    help="force-loop controller or full system (default: marc)")
    ap.add_argument("--steps", type=int, default=4000, metavar="N",
                    help=f"samples replayed, 1 .. {MAX_STEPS} (default: 4000)")
    ap.add_argument("--bad-every", type=int, default=97, metavar="N",
                    help="a bad sample (NaN, inf, beyond its limit) every N samples; 0: none (default: 97)")
    ap.add_argument("--keep", metavar="DIR", help="build and run in DIR and keep it (default: a "
                    "temporary folder, removed)")


def command(a, cfg: config.Config | None = None) -> int:
    """Run PIL and print the result; exit 2 on bad arguments (checked first), 1 when a
    tool is missing (one line naming its Debian package) or when the bound is exceeded."""
    if not 1 <= a.steps <= MAX_STEPS:
        raise config.ConfigError(f"--steps: must lie in [1, {MAX_STEPS}], got {a.steps}")
    if a.bad_every < 0:
        raise config.ConfigError(f"--bad-every: must be >= 0 (0: no bad samples), got {a.bad_every}")
    if a.keep and Path(a.keep).exists() and not Path(a.keep).is_dir():
        raise config.ConfigError(f"--keep: {a.keep} exists and is not a folder")
    cfg = cfg or config.load()
    known = [s.name for s in generate.default_systems(cfg)]     # the car's with [codegen] systems = "car"
    if a.controller not in known:
        raise config.ConfigError(f"--controller: unknown controller {config.show(a.controller)} "
                                 f"(known: {', '.join(known)})")
    missing = missing_tools()
    if missing:
        print(f"marc-codegen: pil: cannot run: {missing[0]}", file=sys.stderr)
        return 1
    r = run_pil(a.controller, a.steps, a.bad_every, cfg=cfg, keep=Path(a.keep) if a.keep else None)
    print(f"pil: {r.controller}, {r.steps} steps on qemu mps2-an386 (Cortex-M4F) vs host float build: "
          f"max {r.max_ulp} ULP ({r.worst_signal}), bound {ULP_TOL} -> {'OK' if r.ok else 'FAIL'}")
    for n, v in r.per_signal.items():
        print(f"  {n:<14}{v:>6} ULP")
    return 0 if r.ok else 1


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m codegen.pil", description=__doc__.split("\n")[0])
    add_arguments(ap)
    try:
        return command(ap.parse_args(argv))
    except config.ConfigError as exc:
        print(f"marc-codegen: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
