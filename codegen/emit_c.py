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
from dataclasses import dataclass, field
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
    n_work: int               # work variables `lines` needs declared first (0: declared in place)
    used_inputs: set[int]     # indices of the function inputs that are read
    prepare: list[str] = field(default_factory=list)   # statements filling the derived values
    derived: list[str] = field(default_factory=list)   # lvalues the prepare statements assign


@dataclass
class _Node:
    op: int
    args: tuple[int, ...] = ()
    value: float = 0.0        # OP_CONST
    index: int = -1           # OP_INPUT: which function input
    boolean: bool = False     # its value is always +0 or 1 (set by _masks)


_FUSED = -1                    # if_else_zero(c, a) + if_else_zero(!c, b), printed as one conditional


def _graph(f: ca.Function) -> tuple[list[_Node], list[int]]:
    """f's algorithm as a DAG: one node per instruction (inputs and constants too)
    and, per output, the node it takes."""
    nodes: list[_Node] = []
    where: dict[int, int] = {}            # work variable -> node that last wrote it
    outs = [-1] * f.n_out()
    for k in range(f.n_instructions()):
        op = f.instruction_id(k)
        a = f.instruction_input(k)
        o = f.instruction_output(k)
        if op == ca.OP_OUTPUT:
            outs[o[0]] = where[a[0]]
            continue
        if op == ca.OP_INPUT:
            node = _Node(op, index=a[0])
        elif op == ca.OP_CONST:
            node = _Node(op, value=f.instruction_constant(k))
        elif op == ca.OP_ASSIGN:
            where[o[0]] = where[a[0]]
            continue
        else:
            node = _Node(op, tuple(where[i] for i in a))
        where[o[0]] = len(nodes)
        nodes.append(node)
    return nodes, outs


def _fuse_if_else(nodes: list[_Node]) -> None:
    """CasADi's if_else(c, a, b) is if_else_zero(c, a) + if_else_zero(!c, b); print it
    as one conditional.  The add maps -0 to +0 in the taken half; an add of +0 after
    the select keeps that (left out when both halves are constants)."""
    for n in nodes:
        if n.op != ca.OP_ADD:
            continue
        t, e = (nodes[i] for i in n.args)
        if t.op != ca.OP_IF_ELSE_ZERO or e.op != ca.OP_IF_ELSE_ZERO:
            continue
        inv = nodes[e.args[0]]
        if inv.op == ca.OP_NOT and inv.args[0] == t.args[0]:
            n.op, n.args = _FUSED, (t.args[0], t.args[1], e.args[1])
        elif nodes[t.args[0]].op == ca.OP_NOT and nodes[t.args[0]].args[0] == e.args[0]:
            n.op, n.args = _FUSED, (e.args[0], e.args[1], t.args[1])


def _is_bool_arg(nodes: list[_Node], k: int) -> bool:
    n = nodes[k]
    if n.op == ca.OP_CONST:
        return n.value == 1.0 or (n.value == 0.0 and math.copysign(1.0, n.value) > 0)
    return n.boolean


def _is_bool(nodes: list[_Node], n: _Node) -> bool:
    """n's value is always +0 or 1 (a test, a logical operation, a select or product
    of such values, 1 - such a value): never -0, never NaN."""
    op, a = n.op, n.args
    if op in _COMPARE or op in (ca.OP_NOT, ca.OP_AND, ca.OP_OR):
        return True
    b = [_is_bool_arg(nodes, i) for i in a]
    if op == ca.OP_IF_ELSE_ZERO:
        return b[1]
    if op == ca.OP_MUL:
        return b[0] and b[1]
    if op == ca.OP_SUB:
        return nodes[a[0]].op == ca.OP_CONST and nodes[a[0]].value == 1.0 and b[1]
    if op == _FUSED:
        return b[1] and b[2]
    return False


def _nan_free(nodes: list[_Node]) -> list[bool]:
    """Nodes that are never NaN: constants (finite), tests and logical values, fmin /
    fmax with one such argument (C99: a NaN argument gives the other), selects of such
    values.  Computed in the graph's (topological) order."""
    free = [False] * len(nodes)
    for k, n in enumerate(nodes):
        op, a = n.op, n.args
        if op == ca.OP_CONST or op in _COMPARE or op in (ca.OP_NOT, ca.OP_AND, ca.OP_OR):
            free[k] = True
        elif op in (ca.OP_FMIN, ca.OP_FMAX):
            free[k] = free[a[0]] or free[a[1]]
        elif op == ca.OP_IF_ELSE_ZERO:
            free[k] = free[a[1]]
        elif op == _FUSED:
            free[k] = free[a[1]] and free[a[2]]
    return free


def _compare(op: int, ab: tuple[float, float]) -> bool:
    a, b = ab
    return {ca.OP_LT: a < b, ca.OP_LE: a <= b, ca.OP_EQ: a == b, ca.OP_NE: a != b}[op]


def _masks(nodes: list[_Node], printed: list[int], outs: set[int]) -> frozenset:
    """The boolean nodes printed as unsigned char 0U/1U masks: every use is a
    condition (of a select) or an operand of another boolean node (a comparison
    only against a constant), and one use is such an operand or one argument a
    mask.  Not an output; not in the parameter-only part."""
    for n in nodes:                      # topological order: arguments first
        n.boolean = _is_bool(nodes, n)
    users: dict[int, list[tuple[int, int]]] = {}
    for j in printed:
        for pos, a in enumerate(nodes[j].args):
            users.setdefault(a, []).append((j, pos))

    def friendly(j: int, pos: int) -> bool:
        n = nodes[j]
        if n.op in (ca.OP_IF_ELSE_ZERO, _FUSED) and pos == 0:
            return True
        if not n.boolean:
            return False
        if n.op in _COMPARE:
            return nodes[n.args[1 - pos]].op == ca.OP_CONST
        return not (n.op == ca.OP_SUB and pos == 0)
    printed_set = set(printed)
    masks: set[int] = set()
    for k in printed:
        # a test used only as a select's condition stays real (a register of the FPU,
        # which the float step has more of); a mask where tests combine
        if nodes[k].boolean and k not in outs and users.get(k) \
                and all(j in printed_set and friendly(j, pos) for j, pos in users[k]) \
                and (any(nodes[j].boolean for j, _ in users[k]) or any(a in masks for a in nodes[k].args)):
            masks.add(k)
    return frozenset(masks)


def _live(nodes: list[_Node], roots: Sequence[int]) -> list[bool]:
    live = [False] * len(nodes)
    for r in roots:
        live[r] = True
    for k in range(len(nodes) - 1, -1, -1):
        if live[k]:
            for a in nodes[k].args:
                live[a] = True
    return live


def emit(f: ca.Function, inputs: Sequence[str], outputs: Sequence[str], precision: str = "double",
         real: str = "real_t", work: str = "w", hoist: Sequence[int] = (),
         derived: str = "d", early_stores: bool = True, guard: str | None = None,
         guarded: Sequence[int] = (), guard_head: Sequence[str] = (),
         guard_tail: Sequence[str] = ()) -> Emitted:
    """Statements computing `outputs[i] = f(inputs)[i]` for a function of scalars.

    inputs: one C rvalue per function input; outputs: one C lvalue per output.
    hoist: indices of inputs that change rarely (parameters).  Every value computed
    from them alone is then computed by the `prepare` statements into the lvalues
    f"{derived}{j}" (listed in `derived`) and read back by `lines`.
    guard: a C condition; the outputs listed in `guarded` (the next state) are then
    stored only inside `if (guard) { ... }`, which starts with the lines guard_head
    (declarations), ends with the lines guard_tail and
    also computes every value only those outputs need (see _late).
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

    # Identical subexpressions built separately become one node; one work variable
    # per operation (gcc allocates registers better than a reused work array).
    f = ca.Function(f.name(), f.sx_in(), ca.cse(f.call(f.sx_in())), {"live_variables": False})
    nodes, outs = _graph(f)
    _fuse_if_else(nodes)
    live = _live(nodes, outs)

    sfx = "f" if precision == "float" else ""
    zero, one = literal(0.0, precision), literal(1.0, precision)
    hoist = set(hoist)
    slow = [False] * len(nodes)           # computed from hoisted inputs and constants only
    for k, n in enumerate(nodes):
        slow[k] = (n.index in hoist) if n.op == ca.OP_INPUT else all(slow[a] for a in n.args)
    names: dict[int, str] = {}
    derived_names: list[str] = []
    prep_roots = []
    for k, n in enumerate(nodes):
        if live[k] and slow[k] and n.op not in (ca.OP_INPUT, ca.OP_CONST) and (
                k in outs or any(live[j] and not slow[j] and k in nodes[j].args
                                 for j in range(k + 1, len(nodes)))):
            prep_roots.append(k)
    prep_live = _live(nodes, prep_roots) if prep_roots else [False] * len(nodes)

    masks: frozenset = frozenset()        # set below, for the step's statements
    nan_free = _nan_free(nodes)

    def lit(v: float) -> str:
        text = literal(v, precision)
        return f"({text})" if text.startswith("-") else text

    def ref(k: int, names: dict[int, str]) -> str:
        n = nodes[k]
        if n.op == ca.OP_INPUT:
            return inputs[n.index]
        if n.op == ca.OP_CONST:
            return lit(n.value)
        return names[k]

    def cond(a: int, names: dict[int, str]) -> str:
        """The C condition `a != 0` (a mask or a real)."""
        return f"({names[a]} != 0U)" if a in masks else f"({ref(a, names)} != {zero})"

    def mask_of(a: int, names: dict[int, str]) -> str:
        """a as a 0U/1U operand of a mask expression."""
        if a in masks:
            return names[a]
        if nodes[a].op == ca.OP_CONST:
            return "1U" if nodes[a].value != 0.0 else "0U"
        return f"({cond(a, names)} ? 1U : 0U)"

    def mask_rhs(n: _Node, names: dict[int, str]) -> str:
        """A boolean node as a 0U/1U expression of unsigned char operands (one AND per
        test, no branch; MISRA-clean, unlike & on C's Booleans)."""
        op, a = n.op, n.args
        m = [mask_of(i, names) for i in a]
        if op in _COMPARE:
            for i in (0, 1):
                if a[i] in masks and nodes[a[1 - i]].op == ca.OP_CONST:
                    # a mask against a constant: a function of the mask's two values
                    c = nodes[a[1 - i]].value
                    vals = [_compare(op, (b, c) if i == 0 else (c, b)) for b in (0.0, 1.0)]
                    return {(False, True): m[i], (True, False): f"{m[i]} ^ 1U",
                            (True, True): "1U", (False, False): "0U"}[tuple(vals)]
            return f"({ref(a[0], names)} {_COMPARE[op]} {ref(a[1], names)}) ? 1U : 0U"
        if op in (ca.OP_NOT, ca.OP_SUB):       # !x, 1 - b
            return f"{m[-1]} ^ 1U"
        if op in (ca.OP_AND, ca.OP_MUL, ca.OP_IF_ELSE_ZERO):
            return f"{m[0]} & {m[1]}"
        if op == ca.OP_OR:
            return f"{m[0]} | {m[1]}"
        return f"{cond(a[0], names)} ? {m[1]} : {m[2]}"    # _FUSED

    def rhs(n: _Node, names: dict[int, str]) -> str:
        if any(a in masks for a in n.args) and _is_bool(nodes, n):
            m = mask_rhs(n, names)
            return f"({m if m.isidentifier() else '(' + m + ')'} != 0U) ? {one} : {zero}"
        r = [ref(a, names) for a in n.args]
        op = n.op
        if op in _BINARY_OP:
            return f"{r[0]} {_BINARY_OP[op]} {r[1]}"
        if op in _UNARY_FUN:
            return f"{_UNARY_FUN[op]}{sfx}({r[0]})"
        if op in (ca.OP_FMIN, ca.OP_FMAX):
            # C99 fmin/fmax inline: a NaN argument yields the other one; on a tie
            # (+0, -0) the first, as CasADi's evaluator (glibc's fmin gives the second).
            cmp = "<=" if op == ca.OP_FMIN else ">="
            if nan_free[n.args[1]]:      # the NaN test of a second argument that is never NaN
                return f"({r[0]} {cmp} {r[1]}) ? {r[0]} : {r[1]}"
            return f"(({r[0]} {cmp} {r[1]}) || (isnan({r[1]}) != 0)) ? {r[0]} : {r[1]}"
        if op in _BINARY_FUN:
            return f"{_BINARY_FUN[op]}{sfx}({r[0]}, {r[1]})"
        if op in _COMPARE:
            return f"({r[0]} {_COMPARE[op]} {r[1]}) ? {one} : {zero}"
        if op == ca.OP_NEG:
            return f"-{r[0]}"
        if op == ca.OP_SQ:
            return f"{r[0]} * {r[0]}"
        if op == ca.OP_TWICE:
            return f"{r[0]} + {r[0]}"
        if op == ca.OP_INV:
            return f"{one} / {r[0]}"
        if op == ca.OP_SIGN:
            # CasADi's sign: -1, 1, or x itself for 0 (and NaN).
            return f"({r[0]} < {zero}) ? -{one} : (({r[0]} > {zero}) ? {one} : {r[0]})"
        if op == ca.OP_NOT:
            return f"({r[0]} == {zero}) ? {one} : {zero}"
        if op == ca.OP_AND:
            return f"(({r[0]} != {zero}) && ({r[1]} != {zero})) ? {one} : {zero}"
        if op == ca.OP_OR:
            return f"(({r[0]} != {zero}) || ({r[1]} != {zero})) ? {one} : {zero}"
        if op == ca.OP_IF_ELSE_ZERO:
            return f"{cond(n.args[0], names)} ? {r[1]} : {zero}"
        if op == _FUSED:
            return f"{cond(n.args[0], names)} ? {r[1]} : {r[2]}"
        raise EmitError(f"{f.name()}: CasADi operation {op} has no C form here")

    def statements(which: list[bool], names: dict[int, str], skip: list[bool]) -> list[str]:
        lines = []
        for k, n in enumerate(nodes):
            if which[k] and not skip[k] and n.op not in (ca.OP_INPUT, ca.OP_CONST):
                names[k] = f"{work}{k}"
                if n.op == _FUSED and any(nodes[i].op != ca.OP_CONST for i in n.args[1:]):
                    # the taken half's add maps -0 to +0: one add after the select
                    # (a separate statement: MISRA 12.1 as cppcheck reads it)
                    lines.append(f"const {real} {names[k]}s = {rhs(n, names)};")
                    lines.append(f"const {real} {names[k]} = {names[k]}s + {zero};")
                    continue
                lines.append(f"const {real} {names[k]} = {rhs(n, names)};")
        return lines

    never = [False] * len(nodes)
    prepare: list[str] = []
    if prep_roots:
        pnames: dict[int, str] = {}
        prepare = statements(prep_live, pnames, never)
        for j, k in enumerate(prep_roots):
            derived_names.append(f"{derived}{j}")
            prepare.append(f"{derived}{j} = {pnames[k]};")
            names[k] = f"{derived}{j}"
    hoisted = [k in names for k in range(len(nodes))]
    in_step = [live[k] and not (hoist and slow[k]) for k in range(len(nodes))]
    printed = [k for k in range(len(nodes)) if in_step[k] and not hoisted[k]
               and nodes[k].op not in (ca.OP_INPUT, ca.OP_CONST)]
    masks = _masks(nodes, printed, set(outs))
    owner, branchy = _branches(nodes, printed, set(outs), masks)
    cond_set = set(guarded) if guard is not None else set()
    late = _late(nodes, printed, owner, {k for i, k in enumerate(outs) if i not in cond_set},
                 {k for i, k in enumerate(outs) if i in cond_set})

    def put(k: int, pad: str, lines: list[str]) -> None:
        n = nodes[k]
        names[k] = f"{work}{k}"
        if k in masks:
            lines.append(f"{pad}const unsigned char {names[k]} = {mask_rhs(n, names)};")
            return
        if k in branchy:
            # only the taken branch's own terms are computed (a projection tail's
            # tanh, say); the add of if_else's halves (+0 maps -0 to +0) kept
            arms = [(1, n.args[1]), (2, n.args[2] if n.op == _FUSED else None)]
            lines.append(f"{pad}{real} {names[k]};")
            lines.append(f"{pad}if {cond(n.args[0], names)} {{")
            for i, (branch, arg) in enumerate(arms):
                region(k, branch, pad + "    ", lines)
                if arg is None:
                    value = zero
                elif n.op == _FUSED and nodes[arg].op != ca.OP_CONST:
                    value = f"{ref(arg, names)} + {zero}"
                else:
                    value = ref(arg, names)
                lines.append(f"{pad}    {names[k]} = {value};")
                lines.append(f"{pad}}} else {{" if i == 0 else f"{pad}}}")
            return
        if n.op == _FUSED and any(nodes[i].op != ca.OP_CONST for i in n.args[1:]) \
                and not _is_bool(nodes, n):
            # the taken half's add maps -0 to +0: one add after the select
            # (a separate statement: MISRA 12.1 as cppcheck reads it); a 0/1
            # select is never -0
            lines.append(f"{pad}const {real} {names[k]}s = {rhs(n, names)};")
            lines.append(f"{pad}const {real} {names[k]} = {names[k]}s + {zero};")
            return
        lines.append(f"{pad}const {real} {names[k]} = {rhs(n, names)};")

    # Each output is stored as soon as its value is computed (at the top level), so
    # its register is free for the rest of the step; outputs that are inputs,
    # constants or derived values are stored at the end.
    stored_at: dict[int, list[int]] = {}
    for i, k in enumerate(outs):
        stored_at.setdefault(k, []).append(i)
    done: set[int] = set()

    # A mask of the top level is printed just before its first use (the tests of a
    # chain next to the chain): its core register is not held across the step.
    pending: set[int] = set()

    def flush(k: int | None, pad: str, lines: list[str]) -> None:
        """Print the pending masks node k needs (all of them for None or a lazy select)."""
        if k is None or k in branchy:
            need = set(pending)
        else:
            need, todo = set(), [a for a in nodes[k].args if a in pending]
            while todo:
                m = todo.pop()
                if m not in need:
                    need.add(m)
                    todo.extend(a for a in nodes[m].args if a in pending)
        for m in sorted(need):
            pending.discard(m)
            put(m, pad, lines)

    def region(sel: int | None, branch: int, pad: str, lines: list[str], in_cond: bool = False) -> None:
        want = None if sel is None else (sel, branch)
        for k in printed:
            if owner[k] == want and (sel is not None or (k in late) == in_cond):
                if sel is None and k in masks:
                    pending.add(k)
                    continue
                if sel is None:
                    flush(k, pad, lines)
                put(k, pad, lines)
                if sel is None and early_stores:
                    for i in stored_at.get(k, ()):
                        if i in cond_set and not in_cond:
                            continue           # stored under the guard
                        lines.append(f"{pad}{outputs[i]} = {ref(k, names)};")
                        done.add(i)

    lines: list[str] = []
    region(None, 0, "", lines)
    flush(None, "", lines)
    for i, k in enumerate(outs):
        if i not in done and i not in cond_set:
            lines.append(f"{outputs[i]} = {ref(k, names)};")
            done.add(i)
    if guard is not None:
        lines.append(f"if ({guard}) {{")
        lines.extend(f"    {t}" for t in guard_head)
        region(None, 0, "    ", lines, in_cond=True)
        flush(None, "    ", lines)
        for i, k in enumerate(outs):
            if i not in done:
                lines.append(f"    {outputs[i]} = {ref(k, names)};")
                done.add(i)
        lines.extend(f"    {t}" for t in guard_tail)
        lines.append("}")
    used = {n.index for k, n in enumerate(nodes) if n.op == ca.OP_INPUT and (
        k in outs or any(in_step[j] and k in nodes[j].args for j in range(len(nodes))))}
    if prep_roots:
        used |= hoist     # read through the derived values
    for i, k in enumerate(outs):
        if i not in done:
            lines.append(f"{outputs[i]} = {ref(k, names)};")
    return Emitted(lines=lines, n_work=0, used_inputs=used, prepare=prepare, derived=derived_names)


def _late(nodes: list[_Node], printed: list[int], owner: dict, eager: set[int],
          conditional: set[int]) -> set[int]:
    """The top-level nodes that only the conditional outputs need (directly, through
    other such nodes, or through the branches of a lazy select that is one).  They are
    computed inside the `if`: else gcc sinks their arithmetic into the branch that
    stores the next state but leaves the loads of p and x above it, all live at once
    (the LQG observer's gains: lqg_arc 144 -> 104 bytes of stack)."""
    def root(j: int) -> int:
        while owner[j] is not None:
            j = owner[j][0]
        return j
    users: dict[int, set[int]] = {}
    for j in printed:
        r = root(j)
        for a in nodes[j].args:
            users.setdefault(a, set()).add(r)
    late: set[int] = set()
    for k in reversed(printed):          # users first
        if owner[k] is None and k not in eager and (k in conditional or users.get(k)) \
                and all(u in late for u in users.get(k, ())):
            late.add(k)
    return late


def _branches(nodes: list[_Node], printed: list[int], outs: set[int],
              masks: frozenset = frozenset()) -> tuple[dict, set[int]]:
    """Where each printed node is computed: None (always) or (select node, branch 1|2)
    when only that branch of a select (if_else, if_else_zero) needs it.  A select
    gets branches only if one holds a library call or a division (else a branch
    costs more than computing both halves)."""
    costly = {ca.OP_DIV, ca.OP_SQRT, ca.OP_POW, ca.OP_CONSTPOW} | (set(_UNARY_FUN) - {ca.OP_FABS})
    sel = {k for k in printed if nodes[k].op in (_FUSED, ca.OP_IF_ELSE_ZERO) and k not in masks}
    while True:
        owner: dict[int, tuple | None] = {}
        users: dict[int, list[tuple[int, int]]] = {}
        for j in printed:
            for pos, a in enumerate(nodes[j].args):
                users.setdefault(a, []).append((j, pos))

        def chain(ctx):
            path = []
            while ctx is not None:
                path.append(ctx)
                ctx = owner[ctx[0]]
            return path[::-1]

        for k in reversed(printed):
            if k in outs:
                owner[k] = None
                continue
            ctxs = [(j, pos) if (j in sel and pos >= 1) else owner[j]
                    for j, pos in users.get(k, ()) if j in owner]
            common = None
            if ctxs:
                paths = [chain(c) for c in ctxs]
                for level in zip(*paths):
                    if all(c == level[0] for c in level):
                        common = level[0]
                    else:
                        break
                # a use at the top level (None) has an empty chain: zip stops at once
                if any(c is None for c in ctxs):
                    common = None
            owner[k] = common
        worth = {j for j in sel if any(owner[k] is not None and owner[k][0] == j
                                       and nodes[k].op in costly for k in printed)}
        if worth == sel:
            return owner, sel
        sel = worth


def declarations(n_work: int, real: str = "real_t", work: str = "w", per_line: int = 1) -> list[str]:
    """Declarations of the work variables; one per line by default (MISRA C:2012
    rule 12.3 as cppcheck reads it flags the comma of `real_t w0, w1;`)."""
    names = [f"{work}{i}" for i in range(n_work)]
    return [f"{real} {', '.join(names[i:i + per_line])};" for i in range(0, len(names), per_line)]
