"""Deterministic host counts: callgrind instructions per step of the C harness."""
from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

from .. import toolchain
from .common import run_cmd
from .results import Callgrind, Skipped

# glibc chooses libm variants (FMA, AVX2) by CPU; pin them for callgrind.
GLIBC_TUNABLES = "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX512F"


def callgrind_count(exe: Path, name: str, inputs: Path, rows: int, work: Path,
                    step: str | None = None):
    """Ir per step of `step` (default <name>_step) in the harness exe."""
    step = step or f"{name}_step"
    if shutil.which("valgrind") is None:
        return Skipped(toolchain.missing_tool("valgrind"))
    out = work / f"callgrind.{step}.out"
    # LD_BIND_NOW: resolve libm symbols at start-up, so the first call of each
    # libm function does not count the dynamic linker's lazy binding.
    env = dict(os.environ, GLIBC_TUNABLES=GLIBC_TUNABLES, LD_BIND_NOW="1")
    run_cmd(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
             f"--toggle-collect={step}", str(exe), "count", str(inputs), str(rows), "1"], env=env)
    text = out.read_text()
    m = re.search(r"^(?:summary|totals):\s*(\d+)", text, re.M)
    if not m:
        raise RuntimeError(f"no totals in {out}")
    ir = int(m.group(1))
    return Callgrind(instructions_total=ir, steps=rows, instructions_per_step=ir / rows,
                     collect=f"--toggle-collect={step} (inclusive: step and its libm calls)",
                     env={"GLIBC_TUNABLES": GLIBC_TUNABLES, "LD_BIND_NOW": "1"})
