#!/usr/bin/env python3
"""Mutation check: the tests must notice a broken fault rule, printer, template or equation.

Each mutant is a scratch copy of the project with one small, named piece of text
changed; the tests that guard that piece run against the copy and must fail.

  kind      what is patched (file: text)                                     tests
  fault     codegen/systems.py: b.on_fault("x_sp"|"i_sv", 0.0) skipped for   test_fault_properties, that
            one controller (its spool is not zeroed on a fault)              controller's tests only
  guard     templates/block.c.jinja: `bad |= {{ 2 ** loop.index0 }}U;` left  test_fault_properties, that
            out for one controller (a bad input raises no fault bit)         controller's tests only
  hold      codegen/generate.py: guard="bad == 0U" becomes "1U" for one      test_fault_properties, that
            controller (the state learns from a bad sample)                  controller's tests only
  nan       codegen/emit_c.py: ` || (isnan({r[1]}) != 0)` removed from the   test_emit_c (every operation
            fmin/fmax print (a NaN second argument wins)                     against CasADi)
  tie       codegen/emit_c.py: cmp = "<=" / ">=" of fmin/fmax becomes "<" /  test_emit_c
            ">" (a tie of +0 and -0 gives the second)
  plus0     codegen/emit_c.py: every ` + {self.zero}` / ` + {pr.zero}`       test_emit_c, test_guards'
            removed (a select passes -0 on where CasADi's add of the halves  signed-zero test
            gives +0)
  coeff     codegen/models/actuator.py: ca.sqrt(2.0) in k3 of Eq. (4)        test_models' Eq. (4) by hand
            becomes ca.sqrt(2.2)

A controller's tests are picked by their parameter id exactly (`[marc]` is not
`[lqg_marc]`): the node ids are collected, filtered and passed to pytest, and their
number is printed.  Exit 0 if every mutant is killed, 1 if one survives or a patch
finds no text to patch (named).

Usage: python .ci/mutation_check.py [--kinds fault,guard,...] [--controllers arc,marc,...] [--jobs N]
  (default: every kind; fault for every controller, guard and hold for one controller
  of each kind of block: a force loop, the two-sensor MARC, a full LQG system)
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FAULT_TESTS = ["tests/test_fault_properties.py"]
KINDS = ("fault", "guard", "hold", "nan", "tie", "plus0", "coeff")
PER_CONTROLLER = ("fault", "guard", "hold")
DEFAULT_GUARD_HOLD = ("arc", "marc_pf", "lqg_marc")


@dataclass(frozen=True)
class Mutant:
    kind: str
    controller: str | None     # None: not one controller's (every test listed runs)
    path: str                  # file patched, relative to the copy
    what: str                  # the text patched, as the report names it
    tests: tuple[str, ...]     # test files or node ids

    @property
    def name(self) -> str:
        return self.kind + (f":{self.controller}" if self.controller else "")

    def patch(self, text: str) -> tuple[str, int]:
        c = self.controller
        if self.kind == "fault":
            rule = re.compile(r'^(\s*)b\.on_fault\("(x_sp|i_sv)", 0\.0\)$', re.M)
            return rule.subn(lambda m: f'{m.group(1)}if b.name != "{c}":\n{m.group(1)}    '
                                       f'b.on_fault("{m.group(2)}", 0.0)', text)
        if self.kind == "guard":
            old = "        bad |= {{ 2 ** loop.index0 }}U;"
            return text.replace(old, f'        {{% if n != "{c}" %}}bad |= {{{{ 2 ** loop.index0 }}}}U;{{% endif %}}'), \
                text.count(old)
        if self.kind == "hold":
            old = 'guard="bad == 0U"'
            return text.replace(old, f'guard=("1U" if state_type == "{c}_state_t" else "bad == 0U")'), text.count(old)
        if self.kind == "nan":
            old = " || (isnan({r[1]}) != 0)"
            return text.replace(old, ""), text.count(old)
        if self.kind == "tie":
            old = 'cmp = "<=" if op == ca.OP_FMIN else ">="'
            return text.replace(old, 'cmp = "<" if op == ca.OP_FMIN else ">"'), text.count(old)
        if self.kind == "plus0":
            return re.subn(r" \+ \{(?:self\.|pr\.)?zero\}", "", text)
        if self.kind == "coeff":
            old = 'k3 = p["A_p"] * p["K_xd"] / (ca.sqrt(2.0) * p["V"])'
            return text.replace(old, old.replace("2.0", "2.2")), text.count(old)
        raise ValueError(self.kind)


def mutants(kinds, controllers, guard_hold) -> list[Mutant]:
    out = []
    for kind in kinds:
        if kind == "fault":
            out += [Mutant(kind, c, "codegen/systems.py", 'b.on_fault("x_sp"|"i_sv", 0.0)', tuple(FAULT_TESTS))
                    for c in controllers]
        elif kind == "guard":
            out += [Mutant(kind, c, "codegen/templates/block.c.jinja", "bad |= {{ 2 ** loop.index0 }}U;",
                           tuple(FAULT_TESTS)) for c in guard_hold]
        elif kind == "hold":
            out += [Mutant(kind, c, "codegen/generate.py", 'guard="bad == 0U"', tuple(FAULT_TESTS))
                    for c in guard_hold]
        elif kind in ("nan", "tie"):
            what = " || (isnan({r[1]}) != 0)" if kind == "nan" else 'cmp = "<=" if op == ca.OP_FMIN else ">="'
            out.append(Mutant(kind, None, "codegen/emit_c.py", what,
                              ("tests/test_emit_c.py::test_every_operation_evaluates_as_casadi_does",)))
        elif kind == "plus0":
            out.append(Mutant(kind, None, "codegen/emit_c.py", " + {self.zero}, + {pr.zero}",
                              ("tests/test_emit_c.py::test_every_operation_evaluates_as_casadi_does",
                               "tests/test_guards.py::test_signed_zero_outputs_and_held_states_are_exact")))
        elif kind == "coeff":
            out.append(Mutant(kind, None, "codegen/models/actuator.py", "ca.sqrt(2.0) in k3",
                              ("tests/test_models.py::test_actuator_force_rate_is_eq4_with_table1_numbers",)))
    return out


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
    shutil.copy(ROOT / "pyproject.toml", dest / "pyproject.toml")


def exactly(controller: str, node_ids: list[str]) -> list[str]:
    """The node ids whose parameter id is the controller, or has it as one dash-separated
    part: test_x[marc] and test_x[marc-0.5], never test_x[lqg_marc]."""
    pick = []
    for n in node_ids:
        m = re.search(r"\[(.*)\]$", n)
        if m and controller in m.group(1).split("-"):
            pick.append(n)
    return pick


def select(work: Path, env: dict, m: Mutant) -> list[str]:
    if m.controller is None:
        return list(m.tests)
    r = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider",
                        "-n", "0", "-m", "", *m.tests], cwd=work, env=env, capture_output=True, text=True)
    ids = [ln.strip() for ln in r.stdout.splitlines() if "::" in ln]
    return exactly(m.controller, ids)


def run_one(m: Mutant, tmp: Path, cache: Path) -> tuple[bool, str]:
    work = tmp / m.name.replace(":", "-")
    scratch_copy(work)
    target = work / m.path
    new, n = m.patch(target.read_text())
    if n == 0:
        return False, f"no text to patch in {m.path} ({m.what}): update .ci/mutation_check.py"
    target.write_text(new)
    env = {**os.environ, "MARC_CODEGEN_CACHE": str(cache), "PYTHONPATH": str(work)}
    env.pop("MARC_CODEGEN_NO_SKIPS", None)
    if m.controller is not None:
        # the session model (tests/conftest.py) of that controller alone: one controller
        # compiled per mutant, the selected tests are that controller's anyway
        env["MARC_CODEGEN_SYSTEMS"] = m.controller
    probe = subprocess.run([sys.executable, "-c", "import codegen; print(codegen.__file__)"],
                           cwd=work, env=env, capture_output=True, text=True)
    assert probe.stdout.startswith(str(work)), probe.stdout + probe.stderr
    tests = select(work, env, m)
    if not tests:
        return False, f"no test selected for {m.name}"
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", "-n", "0",
                        "-m", "", *tests], cwd=work, env=env, capture_output=True, text=True)
    shutil.rmtree(work, ignore_errors=True)
    failed = re.search(r"(\d+) failed", r.stdout)
    killed = r.returncode == 1 and failed is not None
    last = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr.strip()[-200:]
    return killed, f"{len(tests)} tests selected, {n} place(s) patched: {last}"


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--kinds", default=",".join(KINDS), help=f"comma-separated, of {', '.join(KINDS)}")
    ap.add_argument("--controllers", help="fault mutants of these controllers (default: every one)")
    ap.add_argument("--guard-hold", default=",".join(DEFAULT_GUARD_HOLD),
                    help=f"guard and hold mutants of these controllers (default: {','.join(DEFAULT_GUARD_HOLD)})")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="mutants run at a time (default: one per CPU)")
    a = ap.parse_args(argv)
    kinds = [k for k in a.kinds.split(",") if k]
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        ap.error(f"unknown kind {bad[0]} (known: {', '.join(KINDS)})")
    names = a.controllers.split(",") if a.controllers else controllers()
    todo = mutants(kinds, names, [c for c in a.guard_hold.split(",") if c])
    t0 = time.perf_counter()
    survivors = []
    # Mutants are independent scratch copies (each its own extension cache entry):
    # one per CPU at a time, reported in the order of the list.
    with tempfile.TemporaryDirectory(prefix="marc-mutants-") as tmp, \
            cf.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        cache = Path(tmp) / "cache"
        runs = [pool.submit(run_one, m, Path(tmp), cache) for m in todo]
        for m, run in zip(todo, runs):
            killed, detail = run.result()
            print(f"mutant {m.name:18s} ({m.path}: {m.what}): {'killed' if killed else 'SURVIVED'} ({detail})",
                  flush=True)
            if not killed:
                survivors.append(m.name)
    print(f"mutation check: {len(todo) - len(survivors)} of {len(todo)} mutants killed "
          f"in {time.perf_counter() - t0:.0f} s" + (f"; survived: {', '.join(survivors)}" if survivors else ""))
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
