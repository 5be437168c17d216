"""The binding's view of the generated structs: rows of marc_real_t.

The generated structs mix marc_real_t with integer fields (fault words and flags,
block.WORD), so they are not arrays of reals (types differ; in double precision a
uint32_t field is padded).  numpy sees one row of reals per struct: this module
writes, for the cffi extension only (never into generated/), C functions that copy
a row into an inputs struct and an outputs (or closed-loop log) struct into a row,
each field converted by C's own cast (the integer fields hold small whole numbers:
exact).  `NAME_run_flat` and `LOOP_run_flat` drive the generated NAME_step and
LOOP_run through them.
"""
from __future__ import annotations

FILE, HEADER = "marc_flat.c", "marc_flat.h"


def _cast(s, value: str, to_real: bool) -> str:
    if not s.is_int:
        return value
    return f"(marc_real_t){value}" if to_real else f"({s.ctype}){value}"


def _block(b) -> tuple[list[str], list[str]]:
    n, nu, ny = b.name, len(b.inputs), len(b.outputs)
    sig = (f"void {n}_run_flat(const {n}_params_t *p, {n}_state_t *x, const marc_real_t *u, "
           f"marc_real_t *y, size_t count)")
    body = [sig, "{", "    size_t k;", "    for (k = 0U; k < count; ++k) {",
            f"        const marc_real_t *s = &u[k * {nu}U];", f"        marc_real_t *d = &y[k * {ny}U];",
            f"        {n}_inputs_t ui;", f"        {n}_outputs_t yo;"]
    body += [f"        ui.{s.name} = {_cast(s, f's[{i}]', False)};" for i, s in enumerate(b.inputs)]
    body += [f"        {n}_step(p, x, &ui, &yo);"]
    body += [f"        d[{i}] = {_cast(s, f'yo.{s.name}', True)};" for i, s in enumerate(b.outputs)]
    return body + ["    }", "}", ""], [sig + ";"]


def _loop(L) -> tuple[list[str], list[str]]:
    n, P, C = L.name, L.plant, L.controller
    sig = (f"void {n}_run_flat(const {P.name}_params_t *pp, {P.name}_state_t *px, "
           f"const {C.name}_params_t *cp, {C.name}_state_t *cx, const marc_real_t *exo, "
           f"marc_real_t *log, size_t count)")
    ne, nl = len(L.exo), len(L.log_names())
    body = [sig, "{", "    size_t k;", "    for (k = 0U; k < count; ++k) {",
            f"        const marc_real_t *s = &exo[k * {ne}U];", f"        marc_real_t *d = &log[k * {nl}U];",
            f"        {n}_exo_t e;", f"        {n}_log_t r;"]
    body += [f"        e.{s.name} = {_cast(s, f's[{i}]', False)};" for i, s in enumerate(L.exo)]
    body += [f"        {n}_run(pp, px, cp, cx, &e, &r, 1U);"]
    i = 0
    for src, sigs in (("r.x.", P.state), ("r.xc.", C.state), ("r.plant.", P.outputs), ("r.ctrl.", C.outputs)):
        for s in sigs:
            body.append(f"        d[{i}] = {_cast(s, src + s.name, True)};")
            i += 1
    assert i == nl
    return body + ["    }", "}", ""], [sig + ";"]


def header(model) -> str:
    """Their declarations, the header the extension's module includes too."""
    lines = ["/* The cffi binding's flat entry points (codegen/flat.py): not part of the",
             " * generated sources. */", "#ifndef MARC_FLAT_H", "#define MARC_FLAT_H",
             "#include <stddef.h>", "#include <stdint.h>"]
    lines += [f'#include "{b.name}.h"' for b in model.blocks] + ['#include "sim.h"']
    return "\n".join(lines) + "\n" + decls(model) + "#endif\n"


def source(model) -> str:
    """The C of the flat entry points of every block and loop of the model: each
    struct field converted with an explicit cast."""
    lines = [f'#include "{HEADER}"', ""]
    for b in model.blocks:
        lines += _block(b)[0]
    for L in model.loops:
        lines += _loop(L)[0]
    return "\n".join(lines) + "\n"


def decls(model) -> str:
    """Their declarations for cffi's cdef."""
    return "\n".join([d for b in model.blocks for d in _block(b)[1]]
                     + [d for L in model.loops for d in _loop(L)[1]]) + "\n"
