"""Host timing: the generated step in the C harness bench/host_step.c."""
from __future__ import annotations

import json
import re
from pathlib import Path

from .. import toolchain
from . import hand
from .common import BENCH_DIR, run_cmd, write_sources
from .results import HarnessTiming

# The C harness is compiled exactly as the cffi binding is.
HOST_CFLAGS = tuple(toolchain.HOST)


def build_host_harness(files: dict[str, str], name: str, work: Path,
                       hand_written: bool = False) -> Path:
    """The harness for the generated step, or (hand_written) for the step of
    bench/hand/<name>_hand.c linked next to the generated <name>.c."""
    gen = write_sources(files, work / "gen_double")
    tag = f"{name}{'_hand' if hand_written else ''}"
    # host_fields.h is the controller's own: a folder per harness, since harnesses of
    # different controllers compile side by side (bench --quick) and share gen_double
    own = work / f"fields_{tag}"
    own.mkdir(parents=True, exist_ok=True)
    (own / "host_fields.h").write_text(output_sum_macro(files, name), encoding="utf-8")
    exe = work / f"host_step_{tag}"
    extra = ([f"-DCTRL_STEP={hand.step_symbol(name)}", str(hand.source(name))]
             if hand_written else [])
    run_cmd([*toolchain.compiler(), *HOST_CFLAGS, "-g", f"-DCTRL={name}", f"-I{own}", f"-I{gen}", "-o", str(exe),
             str(BENCH_DIR / "host_step.c"), str(gen / f"{name}.c"), *extra, "-lm"])
    return exe


_OUTPUTS = re.compile(r"typedef struct \{\n([^{}]*)\n\} (\w+)_outputs_t;")
_FIELD = re.compile(r"^\s+\w+ (\w+);", re.M)


def output_sum_macro(files: dict[str, str], name: str) -> str:
    """host_step.c's OUTPUT_SUM: the fields of NAME_outputs_t as the generated header
    declares them, in order (the binding's row order), each added as a double."""
    body = next((m.group(1) for m in _OUTPUTS.finditer(files[f"{name}.h"]) if m.group(2) == name), None)
    if body is None:
        raise RuntimeError(f"{name}.h: no {name}_outputs_t")
    terms = " ".join(f"(s) += (double)(y).{f};" for f in _FIELD.findall(body))
    return f"#define OUTPUT_SUM(s, y) do {{ {terms} }} while (0)\n"


def host_checksum(exe: Path, inputs: Path, rows: int) -> float:
    """The harness's checksum of one pass over the record (its 'count' mode)."""
    return json.loads(run_cmd([str(exe), "count", str(inputs), str(rows), "1"]).stdout)["checksum"]


def host_c_timing(exe: Path, inputs: Path, rows: int, passes: int,
                  cffi_output=None) -> HarnessTiming:
    """Median and p99 ns per step, and the median pass; with `cffi_output` (the binding's
    outputs on the same record) the harness's checksum is compared with it, summed in
    the harness's order: the harness must compute what the binding computes."""
    d = json.loads(run_cmd([str(exe), "time", str(inputs), str(rows), str(passes)]).stdout)
    if cffi_output is not None:
        s = 0.0
        for v in cffi_output.ravel().tolist():
            s += v
        d["checksum_matches_cffi"] = s == d["checksum"]
    return HarnessTiming(**d)
