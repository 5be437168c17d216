"""Statement and branch coverage of each generated step (gcc --coverage, gcovr) under
the verification vectors: the controller inputs of the `verify` closed loop (its
scenario, 2 s), a NaN, an infinity or an absurd value every 97 samples cycling
through the inputs (pil.replay_log), then one step with unprepared parameters and
one with a parameter out of its rule.  Every branch of the fault guards must be
taken (the input guards, the seal, the held state, the spool on fault)."""
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

import numpy as np

from .. import pil, toolchain

FLAGS = ("-std=c99", "-O0", "--coverage") + toolchain.BITEXACT
STEPS = 10000
BAD_EVERY = 97
GUARD = re.compile(r"^\s*if \((!\(fabsf?\(u_in->|p->d\.sealed != |bad [!=]= 0U\))")


def harness(n: str, first_param: str) -> str:
    return f'''/* Coverage driver of {n}_step, written by `marc-codegen evidence`. */
#include <stdio.h>
#include "{n}.h"

int main(int argc, char **argv)
{{
    {n}_params_t p;
    {n}_state_t x;
    {n}_inputs_t u;
    {n}_outputs_t y;
    FILE *f;
    if (argc != 2 || (f = fopen(argv[1], "rb")) == NULL) {{
        return 2;
    }}
    {n}_init(&p, &x);
    while (fread(&u, sizeof u, 1, f) == 1U) {{
        {n}_step(&p, &x, &u, &y);
    }}
    p.d.sealed = 0U;                     /* never prepared */
    {n}_step(&p, &x, &u, &y);
    {n}_init(&p, &x);
    p.T = -1.0;                          /* a rule broken: prepare seals nothing */
    (void){n}_prepare(&p);
    {n}_step(&p, &x, &u, &y);
    (void)fclose(f);
    return 0;
}}
'''


def step_lines(text: str, n: str) -> tuple[int, int]:
    """First and last line (1-based) of NAME_step in NAME.c."""
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith(f"void {n}_step("))
    end = next(i for i in range(start, len(lines)) if lines[i] == "}")
    return start + 1, end + 1


def measure(ext, files: dict[str, str], controller: str, work: Path, gcovr: str = "gcovr") -> dict:
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    for name, t in files.items():
        if name.endswith((".c", ".h")):
            (work / name).write_text(t, encoding="utf-8")
    block = ext.model.block(controller)
    (work / f"cov_{controller}.c").write_text(harness(controller, block.params[0].name), encoding="utf-8")
    U = pil.replay_log(ext, controller, STEPS, BAD_EVERY).astype(ext.dtype)
    (work / "vectors.bin").write_bytes(np.ascontiguousarray(U).tobytes())
    exe = work / f"cov_{controller}"
    subprocess.run(["cc", *FLAGS, f"-I{work}", f"cov_{controller}.c", f"{controller}.c", "-lm", "-o", exe.name],
                   cwd=work, check=True, capture_output=True, timeout=600)
    subprocess.run([str(exe), "vectors.bin"], cwd=work, check=True, capture_output=True, timeout=600)
    out = work / "gcovr.json"
    subprocess.run([gcovr, "--json", str(out), "-r", str(work), "--filter", f".*{controller}\\.c$",
                    "--exclude", ".*cov_.*"], cwd=work, check=True, capture_output=True, timeout=600)
    data = json.loads(out.read_text())
    text = files[f"{controller}.c"]
    src = text.splitlines()
    first, last = step_lines(text, controller)
    entry = next(f for f in data["files"] if Path(f["file"]).name == f"{controller}.c")
    lines = [ln for ln in entry["lines"] if first <= ln["line_number"] <= last]
    stmts = len(lines)
    hit = sum(1 for ln in lines if ln["count"] > 0)
    br = [(ln["line_number"], b) for ln in lines for b in ln.get("branches", [])]
    br_hit = sum(1 for _, b in br if b["count"] > 0)
    guards = [(ln["line_number"], b) for ln in lines for b in ln.get("branches", [])
              if GUARD.match(src[ln["line_number"] - 1])]
    guard_hit = sum(1 for _, b in guards if b["count"] > 0)
    missed_lines = [ln["line_number"] for ln in lines if ln["count"] == 0]
    missed_branches = sorted({n for n, b in br if b["count"] == 0})
    return dict(controller=controller, vectors=int(U.shape[0]), statements=stmts, statements_hit=hit,
                branches=len(br), branches_hit=br_hit, guard_branches=len(guards), guard_branches_hit=guard_hit,
                missed_lines=missed_lines,
                missed_branch_lines=[(n, src[n - 1].strip()) for n in missed_branches],
                step_lines=[first, last])
