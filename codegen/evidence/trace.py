"""The trace from each equation of the paper to its function in codegen/models (the
index in codegen/models/__init__.py), the generated C functions whose code it becomes
(found by recording which model functions each block's declaration calls), and the
tests that name it."""
from __future__ import annotations

import functools
import importlib
import inspect
import re
from pathlib import Path

from .. import models, spec, systems

ROOT = Path(__file__).resolve().parents[2]
_ENTRY = re.compile(r"^- (.+?) \.{2,} (.+)$")
# the pytest checks of generated C steps against CasADi's evaluation of their block
CLOSED_LOOP = ("test_closed_loop_c_matches_casadi", "test_step_and_batch_agree_with_casadi_step")


def closed_loop_tests() -> dict[str, list[str]]:
    """{controller: [test ids]} of CLOSED_LOOP, from their parametrize lists."""
    path = ROOT / "tests" / "test_binding_verify.py"
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    out: dict[str, list[str]] = {}
    for name in CLOSED_LOOP:
        m = re.search(r'@pytest\.mark\.parametrize\("law", \[([^\]]*)\]\)\ndef ' + name + r"\(", text)
        for law in re.findall(r'"(\w+)"', m.group(1)) if m else []:
            out.setdefault(law, []).append(f"tests/test_binding_verify.py::{name}[{law}]")
    return out


def index() -> list[tuple[str, list[str]]]:
    """[(equation, ["module.function", ...])] from the models package's index."""
    doc = models.__doc__.split("Index, paper equation -> function")[1]
    entries: list[tuple[str, str]] = []
    for line in doc.splitlines():
        if line.startswith("- "):
            entries.append([line, ""])
        elif line.startswith("  ") and entries:
            entries[-1][0] += " " + line.strip()
    out = []
    for text, _ in entries:
        m = _ENTRY.match(" ".join(text.split()))
        if not m:
            continue
        label, targets = m.group(1).strip(), m.group(2)
        funcs, module = [], None
        for tok in re.findall(r"(?<![\w/])(\w+)?\.(\w+)", targets):
            mod, fn = tok
            if mod:
                module = mod
            if module and fn not in ("py",) and _resolve(module, fn) is not None:
                funcs.append(f"{module}.{fn}")
        out.append((label, funcs))
    return out


def _resolve(module: str, fn: str):
    try:
        mod = importlib.import_module(f"codegen.models.{module}")
    except ImportError:
        return None
    f = getattr(mod, fn, None)
    return f if callable(f) else None


def users(cfg, designs=None) -> dict[str, list[str]]:
    """{"module.function": [blocks whose declaration calls it]}, by recording calls while
    every system's block and the rig's are declared."""
    names = sorted({f for _, fs in index() for f in fs})
    seen: dict[str, set[str]] = {n: set() for n in names}
    current = {"block": ""}
    patched = []
    for n in names:
        module, fn = n.split(".")
        mod = importlib.import_module(f"codegen.models.{module}")
        orig = getattr(mod, fn)

        def wrap(orig=orig, n=n):
            @functools.wraps(orig)
            def f(*a, **k):
                seen[n].add(current["block"])
                return orig(*a, **k)
            return f
        setattr(mod, fn, wrap())
        patched.append((mod, fn, orig))
    try:
        current["block"] = "design"
        if designs is None:
            from ..mainloop import designs as main_designs
            designs = main_designs.compute(cfg)
        current["block"] = "plant"
        systems.plant_block(cfg)
        for s in spec.SYSTEMS:
            current["block"] = s.name
            systems.controller_block(cfg, s, designs)
    finally:
        for mod, fn, orig in patched:
            setattr(mod, fn, orig)
    order = ["design", "plant"] + [s.name for s in spec.SYSTEMS]
    return {n: sorted(v, key=order.index) for n, v in seen.items()}


def tests_naming(func: str) -> list[str]:
    """tests/FILE.py::test_name of each test whose source names module.function."""
    module, fn = func.split(".")
    hits = []
    for path in sorted((ROOT / "tests").glob("test_*.py")):
        text = path.read_text(encoding="utf-8")
        # module.function, or the bare name in a file that imports it from its module
        pat = re.compile(rf"\b{module}\.{fn}\b" + (rf"|\b{fn}\(" if re.search(
            rf"from codegen\.models\.{module} import [^\n]*\b{fn}\b", text) else ""))
        if not pat.search(text):
            continue
        for m in re.finditer(r"^def (test_\w+)\(.*?(?=^def |\Z)", text, flags=re.S | re.M):
            if pat.search(m.group(0)):
                hits.append(f"{path.relative_to(ROOT)}::{m.group(1)}")
    return hits


def where(func: str) -> str:
    module, fn = func.split(".")
    f = _resolve(module, fn)
    line = inspect.getsourcelines(inspect.unwrap(f))[1]
    return f"codegen/models/{module}.py:{line}"


def rows(cfg, designs=None) -> list[dict]:
    """One row per (equation, function): where, the C steps it is in, the tests naming it,
    the pytest closed-loop checks of those steps (every step: the back-to-back section)."""
    used = users(cfg, designs)
    loop_tests = closed_loop_tests()
    out = []
    for label, funcs in index():
        for f in funcs:
            blocks = used.get(f, [])
            c = [("plant_output, plant_update (sim only)" if b == "plant" else f"{b}_step")
                 for b in blocks if b != "design"]
            # the rig is in every closed loop
            checks = sorted({t for b in blocks for t in (sum(loop_tests.values(), []) if b == "plant"
                                                           else loop_tests.get(b, []))})
            out.append(dict(equation=label, function=f, where=where(f), design="design" in blocks, c=c,
                            tests=tests_naming(f), closed_loop=checks))
    return out
