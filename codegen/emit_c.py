"""Print a CasADi SX function's algorithm as C99 statements.

CasADi builds, simplifies and orders the expression graph (its SX algorithm: one
instruction per scalar operation, work variables reused by liveness).  This
module prints that algorithm one statement per instruction, in CasADi's order,
so the compiled C performs exactly the operations of CasADi's own evaluator.
We print it ourselves rather than use casadi.CodeGenerator because the target
needs what that generator does not give: inputs and outputs that are fields of
typed structs (no arrays of pointers, no unused work arguments, no runtime API
symbols), and a real single-precision variant (float literals and sqrtf, expf,
... ; CasADi's casadi_real=float keeps double literals and double libm calls).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import casadi as ca
import numpy as np

PRECISIONS = ("double", "float")

_UNARY_FUN = {
    ca.OP_EXP: "exp", ca.OP_LOG: "log", ca.OP_SQRT: "sqrt", ca.OP_SIN: "sin", ca.OP_COS: "cos",
    ca.OP_TAN: "tan", ca.OP_ASIN: "asin", ca.OP_ACOS: "acos", ca.OP_ATAN: "atan",
    ca.OP_FLOOR: "floor", ca.OP_CEIL: "ceil", ca.OP_FABS: "fabs", ca.OP_TANH: "tanh",
    ca.OP_SINH: "sinh", ca.OP_COSH: "cosh", ca.OP_ERF: "erf", ca.OP_EXPM1: "expm1",
    ca.OP_LOG1P: "log1p", ca.OP_ASINH: "asinh", ca.OP_ACOSH: "acosh", ca.OP_ATANH: "atanh",
}
_BINARY_FUN = {
    ca.OP_POW: "pow", ca.OP_CONSTPOW: "pow", ca.OP_FMIN: "fmin", ca.OP_FMAX: "fmax",
    ca.OP_ATAN2: "atan2", ca.OP_COPYSIGN: "copysign", ca.OP_FMOD: "fmod", ca.OP_HYPOT: "hypot",
}
_BINARY_OP = {ca.OP_ADD: "+", ca.OP_SUB: "-", ca.OP_MUL: "*", ca.OP_DIV: "/"}
_COMPARE = {ca.OP_LT: "<", ca.OP_LE: "<=", ca.OP_EQ: "==", ca.OP_NE: "!="}


class EmitError(ValueError):
    pass


def literal(value: float, precision: str) -> str:
    """A C literal of the given precision that reads back as the same value."""
    if not math.isfinite(value):
        raise EmitError(f"non-finite constant {value!r} in the expression graph")
    if precision == "float":
        v = float(np.float32(value))
        text = f"{v:.9g}"
        suffix = "F"
    else:
        v = value
        text = repr(v)
        suffix = ""
    if "e" not in text and "." not in text and "inf" not in text:
        text += ".0"
    return text + suffix


@dataclass(frozen=True)
class Emitted:
    lines: list[str]          # statements, without indentation
    n_work: int               # number of work variables declared in `lines`
    used_inputs: set[int]     # indices of the function inputs that are read


def emit(f: ca.Function, inputs: Sequence[str], outputs: Sequence[str], precision: str = "double",
         real: str = "real_t", work: str = "w") -> Emitted:
    """Statements computing `outputs[i] = f(inputs)[i]` for a function of scalars.

    inputs: one C rvalue per function input; outputs: one C lvalue per output.
    """
    if precision not in PRECISIONS:
        raise EmitError(f"precision must be one of {PRECISIONS}, got {precision!r}")
    if not f.is_a("SXFunction"):
        raise EmitError(f"{f.name()}: only SX functions can be printed")
    for i in range(f.n_in()):
        if f.nnz_in(i) != 1:
            raise EmitError(f"{f.name()}: input {f.name_in(i)} is not a scalar")
    for i in range(f.n_out()):
        if f.nnz_out(i) != 1:
            raise EmitError(f"{f.name()}: output {f.name_out(i)} is not a scalar")
    if len(inputs) != f.n_in() or len(outputs) != f.n_out():
        raise EmitError(f"{f.name()}: {f.n_in()} inputs / {f.n_out()} outputs expected")

    sfx = "f" if precision == "float" else ""
    zero, one = literal(0.0, precision), literal(1.0, precision)

    def w(i: int) -> str:
        return f"{work}{i}"

    def lit(v: float) -> str:
        text = literal(v, precision)
        return f"({text})" if text.startswith("-") else text

    lines: list[str] = []
    used: set[int] = set()
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        a = f.instruction_input(k)
        o = f.instruction_output(k)
        if op == ca.OP_INPUT:
            used.add(a[0])
            rhs = inputs[a[0]]
        elif op == ca.OP_OUTPUT:
            lines.append(f"{outputs[o[0]]} = {w(a[0])};")
            continue
        elif op == ca.OP_CONST:
            rhs = lit(f.instruction_constant(k))
        elif op == ca.OP_ASSIGN:
            rhs = w(a[0])
        elif op in _BINARY_OP:
            rhs = f"{w(a[0])} {_BINARY_OP[op]} {w(a[1])}"
        elif op in _UNARY_FUN:
            rhs = f"{_UNARY_FUN[op]}{sfx}({w(a[0])})"
        elif op in _BINARY_FUN:
            rhs = f"{_BINARY_FUN[op]}{sfx}({w(a[0])}, {w(a[1])})"
        elif op in _COMPARE:
            rhs = f"({w(a[0])} {_COMPARE[op]} {w(a[1])}) ? {one} : {zero}"
        elif op == ca.OP_NEG:
            rhs = f"-{w(a[0])}"
        elif op == ca.OP_SQ:
            rhs = f"{w(a[0])} * {w(a[0])}"
        elif op == ca.OP_TWICE:
            rhs = f"{w(a[0])} + {w(a[0])}"
        elif op == ca.OP_INV:
            rhs = f"{one} / {w(a[0])}"
        elif op == ca.OP_SIGN:
            # CasADi's sign: -1, 1, or x itself for 0 (and NaN).
            rhs = (f"({w(a[0])} < {zero}) ? -{one} : (({w(a[0])} > {zero}) ? {one} : {w(a[0])})")
        elif op == ca.OP_NOT:
            rhs = f"({w(a[0])} == {zero}) ? {one} : {zero}"
        elif op == ca.OP_AND:
            rhs = f"(({w(a[0])} != {zero}) && ({w(a[1])} != {zero})) ? {one} : {zero}"
        elif op == ca.OP_OR:
            rhs = f"(({w(a[0])} != {zero}) || ({w(a[1])} != {zero})) ? {one} : {zero}"
        elif op == ca.OP_IF_ELSE_ZERO:
            rhs = f"({w(a[0])} != {zero}) ? {w(a[1])} : {zero}"
        else:
            raise EmitError(f"{f.name()}: CasADi operation {op} has no C form here")
        lines.append(f"{w(o[0])} = {rhs};")
    n_work = 1 + max((i for k in range(f.n_instructions()) if f.instruction_id(k) != ca.OP_OUTPUT
                      for i in f.instruction_output(k)[:1]), default=-1)
    return Emitted(lines=lines, n_work=n_work, used_inputs=used)


def declarations(n_work: int, real: str = "real_t", work: str = "w", per_line: int = 1) -> list[str]:
    """Declarations of the work variables; one per line by default (MISRA C:2012
    rule 12.3 as cppcheck reads it flags the comma of `real_t w0, w1;`)."""
    names = [f"{work}{i}" for i in range(n_work)]
    return [f"{real} {', '.join(names[i:i + per_line])};" for i in range(0, len(names), per_line)]
