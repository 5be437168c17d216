"""Back-to-back: the compiled generated C against CasADi's evaluation of the same
blocks in closed loop (codegen/verify.py, the `verify` scenario), double and float;
and processor in the loop (codegen/pil.py): the float step on an emulated Cortex-M4F
against the host float build, in ULP."""
from __future__ import annotations

from .. import extension, generate, pil, verify


def closed_loop(model, precision: str, files: dict[str, str]) -> list[dict]:
    """One row per controller: steps, worst |C - CasADi| and relative, the tolerance."""
    backend = generate.CBackend(precision)
    ext = extension.load(model, backend, files=files)
    rows = []
    for c in model.controllers:
        rep = verify.verify_loop(ext, c.name)
        worst_abs = max(r.max_abs for r in rep.rows)
        rows.append(dict(controller=c.name, precision=precision, steps=rep.steps, signals=len(rep.rows),
                         worst_abs=worst_abs, worst_rel=rep.worst_rel, tolerance=rep.tolerance,
                         bit_exact=worst_abs == 0.0, ok=rep.ok,
                         worst_signal=max(rep.rows, key=lambda r: r.max_rel).signal))
    return rows


def processor_in_the_loop(model, cfg, steps: int, bad_every: int = 97) -> list[dict]:
    """One row per controller; a missing tool gives one row saying which."""
    missing = pil.missing_tools()
    if missing:
        return [dict(controller=c.name, skipped=missing[0]) for c in model.controllers]
    rows = []
    for c in model.controllers:
        r = pil.run_pil(c.name, steps, bad_every, cfg=cfg)
        rows.append(dict(controller=c.name, steps=r.steps, max_ulp=r.max_ulp, worst_signal=r.worst_signal,
                         bound=pil.ULP_TOL, ok=r.ok, bad_every=bad_every))
    return rows
