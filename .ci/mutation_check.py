#!/usr/bin/env python3
"""Mutation check: the fault tests must notice a controller that lost its
spool-on-fault rule.

For each controller of the model, a scratch copy of the project is made in
which that one controller's `b.on_fault("x_sp", 0.0)` and `b.on_fault("i_sv",
0.0)` are skipped (codegen/systems.py); the fault tests are run against the copy
for that controller and must fail.  Exit 0 if every mutant is killed, 1 if one
survives (named).  Usage: python .ci/mutation_check.py [NAME ...]
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RULE = re.compile(r'^(\s*)b\.on_fault\("(x_sp|i_sv)", 0\.0\)$', re.M)
TESTS = ["tests/test_fault_properties.py"]


def controllers() -> list[str]:
    out = subprocess.run([sys.executable, "-c", "from codegen import config, generate; "
                          "print(' '.join(c.name for c in generate.build_model(config.load()).controllers))"],
                         cwd=ROOT, capture_output=True, text=True, check=True)
    return out.stdout.split()


def scratch_copy(dest: Path) -> None:
    ignore = shutil.ignore_patterns(".venv", ".git", ".cache-marc", "__pycache__", "*.egg-info",
                                    ".pytest_cache", "experiments", "bench")
    for part in ("codegen", "tests", "templates", "generated"):
        shutil.copytree(ROOT / part, dest / part, ignore=ignore)
    # The package maps codegen.templates to templates/; a plain copy needs it in place.
    shutil.copytree(ROOT / "templates", dest / "codegen" / "templates", ignore=ignore)


def mutate(systems: Path, name: str) -> int:
    text = systems.read_text()
    new, n = RULE.subn(lambda m: f'{m.group(1)}if b.name != "{name}":\n{m.group(1)}    '
                                 f'b.on_fault("{m.group(2)}", 0.0)', text)
    systems.write_text(new)
    return n


def main(argv: list[str]) -> int:
    names = argv or controllers()
    t0 = time.perf_counter()
    survivors = []
    with tempfile.TemporaryDirectory(prefix="marc-mutants-") as tmp:
        cache = Path(tmp) / "cache"
        for name in names:
            work = Path(tmp) / name
            scratch_copy(work)
            n = mutate(work / "codegen" / "systems.py", name)
            if n == 0:
                print(f"mutation check: no spool-on-fault rule found in codegen/systems.py", file=sys.stderr)
                return 1
            env = {**os.environ, "MARC_CODEGEN_CACHE": str(cache), "PYTHONPATH": str(work)}
            probe = subprocess.run([sys.executable, "-c", "import codegen; print(codegen.__file__)"],
                                   cwd=work, env=env, capture_output=True, text=True)
            assert probe.stdout.startswith(str(work)), probe.stdout + probe.stderr
            r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                                *TESTS, "-k", f"{name}]"],
                               cwd=work, env=env, capture_output=True, text=True)
            failed = re.search(r"(\d+) failed", r.stdout)
            killed = r.returncode == 1 and failed is not None
            print(f"mutant {name:10s} (spool-on-fault rule removed, {n} lines): "
                  f"{'killed' if killed else 'SURVIVED'} ({r.stdout.strip().splitlines()[-1]})")
            if not killed:
                survivors.append(name)
            shutil.rmtree(work, ignore_errors=True)
    print(f"mutation check: {len(names) - len(survivors)} of {len(names)} mutants killed "
          f"in {time.perf_counter() - t0:.0f} s")
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
