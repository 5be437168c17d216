"""Print a CasADi SX function's algorithm as C99 statements.

CasADi builds and simplifies the expression graph; `graph` takes it after CasADi's
CSE (identical subexpressions built separately become one node) as a DAG in
CasADi's order, and every operation is printed as one `const` statement of its own
(no work array and no reuse of variables by liveness: gcc allocates registers
better from single assignments), so the compiled C performs exactly the operations
of CasADi's own evaluator.  Between the graph and the printing, passes that a test
can run one by one decide where each statement goes, never what it computes:

  hoisting            parameter-only values -> NAME_prepare, read back from p->d
  masks               tests that combine -> unsigned char 0U/1U masks
  lazy_branches       a select's halves that hold a library call or a division
                      -> an if/else computing only the taken half
  guarded_next_state  values only the next state needs -> under `if (bad == 0U)`

We print it ourselves rather than use casadi.CodeGenerator because the target
needs what that generator does not give: inputs and outputs that are fields of
typed structs (no arrays of pointers, no unused work arguments, no runtime API
symbols), and a real single-precision variant (float literals and sqrtf, expf,
... ; CasADi's casadi_real=float keeps double literals and double libm calls).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Sequence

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
    lines: list[str]          # statements, without indentation (each declares its value)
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
    scales: tuple = ()        # _FINITE: the overflow scale K_i of each argument


_FUSED = -1                    # if_else_zero(c, a) + if_else_zero(!c, b), printed as one conditional
_FINITE = -2                   # AND of |v_i| <= C_i over its arguments v_i, as one sum (finite_sums)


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
    if op in _COMPARE or op in (ca.OP_NOT, ca.OP_AND, ca.OP_OR, _FINITE):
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
        if op == ca.OP_CONST or op in _COMPARE or op in (ca.OP_NOT, ca.OP_AND, ca.OP_OR, _FINITE):
            free[k] = True
        elif op in (ca.OP_FMIN, ca.OP_FMAX):
            free[k] = free[a[0]] or free[a[1]]
        elif op == ca.OP_IF_ELSE_ZERO:
            free[k] = free[a[1]]
        elif op == _FUSED:
            free[k] = free[a[1]] and free[a[2]]
    return free


def _no_minus_zero(nodes: list[_Node]) -> list[bool]:
    """Nodes whose printed value is never -0, so that adding +0 (what maps if_else's
    -0 to +0) is the identity on them: positive constants and +0, tests, selects
    (printed with that add), |x|, x*x, and a sum or difference whose first term (of a
    sum: either) is such a value (round to nearest: a + b is -0 only if a and b are)."""
    safe = [False] * len(nodes)
    for k, n in enumerate(nodes):
        op, a = n.op, n.args
        if op == ca.OP_CONST:
            safe[k] = n.value != 0.0 or math.copysign(1.0, n.value) > 0
        elif op in _COMPARE or op in (ca.OP_NOT, ca.OP_AND, ca.OP_OR, _FINITE, ca.OP_FABS, ca.OP_SQ):
            safe[k] = True
        elif op == _FUSED:
            safe[k] = any(nodes[i].op != ca.OP_CONST for i in a[1:]) or (safe[a[1]] and safe[a[2]])
        elif op == ca.OP_IF_ELSE_ZERO:
            safe[k] = safe[a[1]]
        elif op == ca.OP_ADD:
            safe[k] = safe[a[0]] or safe[a[1]]
        elif op in (ca.OP_SUB, ca.OP_TWICE):
            safe[k] = safe[a[0]]
    return safe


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
        if not n.boolean or n.op == _FINITE:      # _FINITE's arguments are reals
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


# --- the passes, each a function of the graph a test can call on its own -----------------

@dataclass
class Graph:
    """A function's algorithm after CSE: nodes in topological order, the node of each
    output, the nodes the outputs need."""
    name: str
    nodes: list[_Node]
    outs: list[int]
    live: list[bool]


def graph(f: ca.Function, precision: str = "double") -> Graph:
    """f after CasADi's CSE (identical subexpressions built separately become one
    node), as a DAG with if_else's two halves fused into one select and the chains
    of finiteness tests as sums (finite_sums)."""
    f = ca.Function(f.name(), f.sx_in(), ca.cse(f.call(f.sx_in())), {"live_variables": False})
    nodes, outs = _graph(f)
    _fuse_if_else(nodes)
    g = Graph(f.name(), nodes, outs, _live(nodes, outs))
    finite_sums(g, precision)
    return g


def overflow_scale(bound: float, precision: str) -> float | None:
    """K > 0 such that v * K is finite exactly for |v| <= bound (in that precision,
    rounding to nearest) and +-inf beyond: then `v * K - v * K` is 0 for |v| <= bound
    and NaN for a larger |v|, an infinity or a NaN.  None if no such K exists."""
    dt = np.float32 if precision == "float" else np.float64
    c = dt(bound)
    if not (np.isfinite(c) and c > 0):
        return None
    above = np.nextafter(c, dt(np.inf))
    with np.errstate(over="ignore"):
        k = dt(np.finfo(dt).max) / c
        if not np.isfinite(k):
            return None
        for _ in range(64):        # the first candidates around max / bound
            if np.isfinite(c * k) and np.isinf(above * k):
                return float(k)
            k = np.nextafter(k, dt(0.0)) if np.isinf(c * k) else np.nextafter(k, dt(np.inf))
            if not np.isfinite(k):
                return None
    return None


_AND = (ca.OP_AND, ca.OP_MUL, ca.OP_IF_ELSE_ZERO)


def finite_sums(g: Graph, precision: str) -> set[int]:
    """The finite-sums pass: a tree of ANDs (and, products, if_else_zero of tests)
    whose leaves are tests |v_i| <= C_i becomes one node _FINITE(v_1, ..., v_n),
    printed as sum_i (v_i K_i - v_i K_i) == 0 (overflow_scale): the same 0/1 for every
    input, NaN and infinities included, with one multiply, subtract and add per test
    instead of an abs, a compare, a flag transfer and an AND.  Only trees of two or
    more tests; the inner ANDs must have no other use.  Rewrites g in place; returns
    the roots rewritten."""
    nodes = g.nodes
    users: dict[int, int] = {}
    for j, n in enumerate(nodes):
        if g.live[j]:
            for a in n.args:
                users[a] = users.get(a, 0) + 1
    outs = set(g.outs)

    def leaf(k: int):
        n = nodes[k]
        if n.op != ca.OP_LE or nodes[n.args[0]].op != ca.OP_FABS or nodes[n.args[1]].op != ca.OP_CONST:
            return None
        scale = overflow_scale(nodes[n.args[1]].value, precision)
        return None if scale is None else (nodes[n.args[0]].args[0], scale)

    def tree(k: int, root: bool):
        """The leaves (v, K) of an AND tree at k, or None."""
        n = nodes[k]
        if n.op == ca.OP_CONST:
            return [] if n.value != 0.0 else None          # an AND with a true constant
        found = leaf(k)
        if found is not None:
            return [found]
        if n.op not in _AND or (not root and (users.get(k, 0) != 1 or k in outs)):
            return None
        if n.op == ca.OP_IF_ELSE_ZERO:
            parts = [tree(n.args[0], False), tree(n.args[1], False)]
        else:
            parts = [tree(a, False) for a in n.args]
        if any(p is None for p in parts):
            return None
        return [x for p in parts for x in p]

    roots: set[int] = set()
    absorbed: set[int] = set()
    for k in range(len(nodes) - 1, -1, -1):          # users first: the largest trees
        if not g.live[k] or k in absorbed or nodes[k].op not in _AND:
            continue
        leaves = tree(k, True)
        if leaves is None or len(leaves) < 2:
            continue
        todo = list(nodes[k].args)
        while todo:                                   # the inner ANDs go with the tree
            a = todo.pop()
            if nodes[a].op in _AND and leaf(a) is None:
                absorbed.add(a)
                todo.extend(nodes[a].args)
        nodes[k].op, nodes[k].args = _FINITE, tuple(v for v, _ in leaves)
        nodes[k].scales = tuple(s for _, s in leaves)
        roots.add(k)
    if roots:
        g.live = _live(nodes, g.outs)
    return roots


@dataclass(frozen=True)
class Hoisted:
    """The hoisting pass: which values the prepare statements compute."""
    slow: list[bool]        # computed from hoisted inputs and constants only
    roots: list[int]        # the parameter-only values read by the step (or outputs): derived j = roots[j]
    live: list[bool]        # every node the prepare statements compute (roots and their arguments)
    inputs: frozenset       # the hoisted input indices

    def in_step(self, g: Graph) -> list[bool]:
        """The live nodes the step itself evaluates (all of them with nothing hoisted)."""
        return [g.live[k] and not (self.inputs and self.slow[k]) for k in range(len(g.nodes))]


def hoisting(g: Graph, hoist: Sequence[int] = ()) -> Hoisted:
    """Values computed from the inputs `hoist` (parameters) and constants alone that
    the rest of the step reads (or that are outputs) are computed once, by prepare."""
    nodes, live = g.nodes, g.live
    inputs = frozenset(hoist)
    slow = [False] * len(nodes)
    for k, n in enumerate(nodes):
        slow[k] = (n.index in inputs) if n.op == ca.OP_INPUT else all(slow[a] for a in n.args)
    fast_use: set[int] = set()             # read by a live node that is not parameter-only
    for j, n in enumerate(nodes):
        if live[j] and not slow[j]:
            fast_use.update(n.args)
    outs = set(g.outs)
    roots = [k for k, n in enumerate(nodes)
             if live[k] and slow[k] and n.op not in (ca.OP_INPUT, ca.OP_CONST) and (k in outs or k in fast_use)]
    return Hoisted(slow, roots, _live(nodes, roots) if roots else [False] * len(nodes), inputs)


def printed_nodes(g: Graph, hoisted: Hoisted) -> list[int]:
    """The nodes the step prints a statement for (in order)."""
    in_step = hoisted.in_step(g)
    derived = set(hoisted.roots)
    return [k for k in range(len(g.nodes)) if in_step[k] and k not in derived
            and g.nodes[k].op not in (ca.OP_INPUT, ca.OP_CONST)]


def masks(g: Graph, printed: list[int]) -> frozenset:
    """The masks pass (see _masks): boolean nodes printed as unsigned char 0U/1U."""
    return _masks(g.nodes, printed, set(g.outs))


def lazy_branches(g: Graph, printed: list[int], mask_set: frozenset = frozenset()) -> tuple[dict, set[int]]:
    """The lazy-branches pass (see _branches): owner of each printed node, lazy selects."""
    return _branches(g.nodes, printed, set(g.outs), mask_set)


def guarded_next_state(g: Graph, printed: list[int], owner: dict, guarded: Sequence[int]) -> set[int]:
    """The guarded-next-state pass (see _late): the top-level nodes computed under the
    guard because only the guarded outputs need them."""
    cond = set(guarded)
    return _late(g.nodes, printed, owner, {k for i, k in enumerate(g.outs) if i not in cond},
                 {k for i, k in enumerate(g.outs) if i in cond})


# --- printing --------------------------------------------------------------------------

class _Printer:
    """C expressions of nodes: operands by name (inputs, constants, work variables,
    derived values), masks as unsigned char."""

    def __init__(self, g: Graph, inputs: Sequence[str], precision: str, real: str, work: str,
                 mask_set: frozenset, names: dict[int, str]):
        self.g, self.nodes, self.inputs = g, g.nodes, inputs
        self.precision, self.real, self.work = precision, real, work
        self.masks, self.names = mask_set, names
        self.sfx = "f" if precision == "float" else ""
        self.zero, self.one = literal(0.0, precision), literal(1.0, precision)
        self.nan_free = _nan_free(g.nodes)
        self.no_minus_zero = _no_minus_zero(g.nodes)

    def lit(self, v: float) -> str:
        text = literal(v, self.precision)
        return f"({text})" if text.startswith("-") else text

    def ref(self, k: int) -> str:
        n = self.nodes[k]
        if n.op == ca.OP_INPUT:
            return self.inputs[n.index]
        if n.op == ca.OP_CONST:
            return self.lit(n.value)
        return self.names[k]

    def cond(self, a: int) -> str:
        """The C condition `a != 0` (a mask or a real)."""
        return f"({self.names[a]} != 0U)" if a in self.masks else f"({self.ref(a)} != {self.zero})"

    def mask_of(self, a: int) -> str:
        """a as a 0U/1U operand of a mask expression."""
        if a in self.masks:
            return self.names[a]
        if self.nodes[a].op == ca.OP_CONST:
            return "1U" if self.nodes[a].value != 0.0 else "0U"
        return f"({self.cond(a)} ? 1U : 0U)"

    def mask_rhs(self, n: _Node) -> str:
        """A boolean node as a 0U/1U expression of unsigned char operands (one AND per
        test, no branch; MISRA-clean, unlike & on C's Booleans)."""
        nodes, op, a = self.nodes, n.op, n.args
        m = [self.mask_of(i) for i in a]
        if op in _COMPARE:
            for i in (0, 1):
                if a[i] in self.masks and nodes[a[1 - i]].op == ca.OP_CONST:
                    # a mask against a constant: a function of the mask's two values
                    c = nodes[a[1 - i]].value
                    vals = [_compare(op, (b, c) if i == 0 else (c, b)) for b in (0.0, 1.0)]
                    return {(False, True): m[i], (True, False): f"{m[i]} ^ 1U",
                            (True, True): "1U", (False, False): "0U"}[tuple(vals)]
            return f"({self.ref(a[0])} {_COMPARE[op]} {self.ref(a[1])}) ? 1U : 0U"
        if op in (ca.OP_NOT, ca.OP_SUB):       # !x, 1 - b
            return f"{m[-1]} ^ 1U"
        if op in (ca.OP_AND, ca.OP_MUL, ca.OP_IF_ELSE_ZERO):
            return f"{m[0]} & {m[1]}"
        if op == ca.OP_OR:
            return f"{m[0]} | {m[1]}"
        return f"{self.cond(a[0])} ? {m[1]} : {m[2]}"    # _FUSED

    def rhs(self, n: _Node) -> str:
        zero, one, sfx = self.zero, self.one, self.sfx
        if any(a in self.masks for a in n.args) and _is_bool(self.nodes, n):
            m = self.mask_rhs(n)
            return f"({m if m.isidentifier() else '(' + m + ')'} != 0U) ? {one} : {zero}"
        r = [self.ref(a) for a in n.args]
        op = n.op
        if op in _BINARY_OP:
            return f"{r[0]} {_BINARY_OP[op]} {r[1]}"
        if op in _UNARY_FUN:
            return f"{_UNARY_FUN[op]}{sfx}({r[0]})"
        if op in (ca.OP_FMIN, ca.OP_FMAX):
            # C99 fmin/fmax inline: a NaN argument yields the other one; on a tie
            # (+0, -0) the first, as CasADi's evaluator (glibc's fmin gives the second).
            cmp = "<=" if op == ca.OP_FMIN else ">="
            if self.nan_free[n.args[1]]:      # the NaN test of a second argument that is never NaN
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
            return f"{self.cond(n.args[0])} ? {r[1]} : {zero}"
        if op == _FUSED:
            return f"{self.cond(n.args[0])} ? {r[1]} : {r[2]}"
        raise EmitError(f"{self.g.name}: CasADi operation {op} has no C form here")

    def finite_sum(self, k: int, pad: str, lines: list[str]) -> str:
        """The statements of _FINITE node k's sum; returns its test `sum == 0`."""
        n, name = self.nodes[k], f"{self.work}{k}"
        terms = []
        for i, (a, scale) in enumerate(zip(n.args, n.scales)):
            lines.append(f"{pad}const {self.real} {name}p{i} = {self.ref(a)} * {self.lit(scale)};")
            terms.append(f"({name}p{i} - {name}p{i})")
        lines.append(f"{pad}const {self.real} {name}f = {' + '.join(terms)};")
        return f"({name}f == {self.zero})"

    def assign(self, k: int, pad: str, lines: list[str], zero_safe: bool = False) -> None:
        """`const real wK = ...;`.  A fused select whose halves are not all constants
        gets its own add of +0 (the taken half's add maps -0 to +0), as a separate
        statement (MISRA 12.1 as cppcheck reads it); zero_safe: not for a 0/1 select,
        which is never -0."""
        n, name = self.nodes[k], f"{self.work}{k}"
        self.names[k] = name
        if n.op == _FINITE:
            lines.append(f"{pad}const {self.real} {name} = {self.finite_sum(k, pad, lines)} ? {self.one} : {self.zero};")
            return
        if n.op == _FUSED and not all(self.no_minus_zero[i] for i in n.args[1:]) \
                and not (zero_safe and _is_bool(self.nodes, n)):
            lines.append(f"{pad}const {self.real} {name}s = {self.rhs(n)};")
            lines.append(f"{pad}const {self.real} {name} = {name}s + {self.zero};")
            return
        lines.append(f"{pad}const {self.real} {name} = {self.rhs(n)};")


def _prepare(g: Graph, hoisted: Hoisted, inputs: Sequence[str], precision: str, real: str,
             work: str, derived: str) -> tuple[list[str], list[str], dict[int, str]]:
    """The prepare statements (every parameter-only value in graph order, then the
    stores of the roots into f"{derived}{j}"), the derived lvalues, and the name the
    step reads each root by."""
    if not hoisted.roots:
        return [], [], {}
    pr = _Printer(g, inputs, precision, real, work, frozenset(), {})
    lines: list[str] = []
    for k, n in enumerate(g.nodes):
        if hoisted.live[k] and n.op not in (ca.OP_INPUT, ca.OP_CONST):
            pr.assign(k, "", lines)
    names = {}
    for j, k in enumerate(hoisted.roots):
        lines.append(f"{derived}{j} = {pr.names[k]};")
        names[k] = f"{derived}{j}"
    return lines, [f"{derived}{j}" for j in range(len(hoisted.roots))], names


class _StepWriter:
    """The step's statements in graph order: the top level, the lazy selects' if/else
    blocks, the masks printed just before their first use, each output stored as soon
    as it is computed, and the guarded outputs with their own values under the guard."""

    def __init__(self, pr: _Printer, printed: list[int], owner: dict, lazy: set[int], late: set[int],
                 outputs: Sequence[str], guarded: set[int], casts: Mapping[int, str] = {}):
        self.pr, self.nodes, self.printed = pr, pr.nodes, printed
        self.owner, self.lazy, self.late = owner, lazy, late
        self.outputs, self.guarded, self.casts = outputs, guarded, casts
        self.stored_at: dict[int, list[int]] = {}
        for i, k in enumerate(pr.g.outs):
            self.stored_at.setdefault(k, []).append(i)
        self.done: set[int] = set()       # outputs stored
        # A mask of the top level is printed just before its first use (the tests of a
        # chain next to the chain): its core register is not held across the step.
        self.pending: set[int] = set()

    def put(self, k: int, pad: str, lines: list[str]) -> None:
        pr, n = self.pr, self.nodes[k]
        if k in pr.masks:
            pr.names[k] = f"{pr.work}{k}"
            rhs = f"{pr.finite_sum(k, pad, lines)} ? 1U : 0U" if n.op == _FINITE else pr.mask_rhs(n)
            lines.append(f"{pad}const unsigned char {pr.names[k]} = {rhs};")
            return
        if k in self.lazy:
            # only the taken branch's own terms are computed (a projection tail's
            # tanh, say); the add of if_else's halves (+0 maps -0 to +0) kept
            name = pr.names[k] = f"{pr.work}{k}"
            arms = [(1, n.args[1]), (2, n.args[2] if n.op == _FUSED else None)]
            lines.append(f"{pad}{pr.real} {name};")
            lines.append(f"{pad}if {pr.cond(n.args[0])} {{")
            for i, (branch, arg) in enumerate(arms):
                self.region(k, branch, pad + "    ", lines)
                if arg is None:
                    value = pr.zero
                elif n.op == _FUSED and not pr.no_minus_zero[arg]:
                    value = f"{pr.ref(arg)} + {pr.zero}"
                else:
                    value = pr.ref(arg)
                lines.append(f"{pad}    {name} = {value};")
                lines.append(f"{pad}}} else {{" if i == 0 else f"{pad}}}")
            return
        pr.assign(k, pad, lines, zero_safe=True)

    def flush(self, k: int | None, pad: str, lines: list[str]) -> None:
        """Print the pending masks node k needs (all of them for None or a lazy select)."""
        if k is None or k in self.lazy:
            need = set(self.pending)
        else:
            need, todo = set(), [a for a in self.nodes[k].args if a in self.pending]
            while todo:
                m = todo.pop()
                if m not in need:
                    need.add(m)
                    todo.extend(a for a in self.nodes[m].args if a in self.pending)
        for m in sorted(need):
            self.pending.discard(m)
            self.put(m, pad, lines)

    def region(self, sel: int | None, branch: int, pad: str, lines: list[str], in_cond: bool = False) -> None:
        """The nodes owned by (sel, branch), or the top level (sel None: those computed
        before the guard, or under it with in_cond)."""
        want = None if sel is None else (sel, branch)
        for k in self.printed:
            if self.owner[k] != want or (sel is None and (k in self.late) != in_cond):
                continue
            if sel is None and k in self.pr.masks:
                self.pending.add(k)
                continue
            if sel is None:
                self.flush(k, pad, lines)
            self.put(k, pad, lines)
            if sel is None:
                # each output stored as soon as its value is computed: its register
                # is free for the rest of the step
                for i in self.stored_at.get(k, ()):
                    if i in self.guarded and not in_cond:
                        continue           # stored under the guard
                    lines.append(self.store(i, k, pad))
                    self.done.add(i)

    def store(self, i: int, k: int, pad: str) -> str:
        """`output_i = node k;`: into an integer field (casts[i], a fault word or flag)
        with an explicit conversion, a constant as an integer literal."""
        ctype = self.casts.get(i)
        if ctype is None:
            return f"{pad}{self.outputs[i]} = {self.pr.ref(k)};"
        n = self.nodes[k]
        if n.op == ca.OP_CONST:
            if not (n.value >= 0 and float(n.value).is_integer()):
                raise EmitError(f"{self.pr.g.name}: {self.outputs[i]} is {ctype} but takes {n.value!r}")
            return f"{pad}{self.outputs[i]} = {int(n.value)}U;"
        return f"{pad}{self.outputs[i]} = ({ctype}){self.pr.ref(k)};"

    def store_rest(self, pad: str, lines: list[str], skip: set[int] = frozenset()) -> None:
        """The outputs not stored yet (inputs, constants, derived values), but `skip`."""
        for i, k in enumerate(self.pr.g.outs):
            if i not in self.done and i not in skip:
                lines.append(self.store(i, k, pad))
                self.done.add(i)


def emit(f: ca.Function, inputs: Sequence[str], outputs: Sequence[str], precision: str = "double",
         real: str = "real_t", work: str = "w", hoist: Sequence[int] = (),
         derived: str = "d", guard: str | None = None,
         guarded: Sequence[int] = (), guard_head: Sequence[str] = (),
         guard_tail: Sequence[str] = (), casts: Mapping[int, str] | None = None) -> Emitted:
    """Statements computing `outputs[i] = f(inputs)[i]` for a function of scalars.

    inputs: one C rvalue per function input; outputs: one C lvalue per output.
    hoist: indices of inputs that change rarely (parameters).  Every value computed
    from them alone is then computed by the `prepare` statements into the lvalues
    f"{derived}{j}" (listed in `derived`) and read back by `lines`.
    guard: a C condition; the outputs listed in `guarded` (the next state) are then
    stored only inside `if (guard) { ... }`, which starts with the lines guard_head
    (declarations), ends with the lines guard_tail and
    also computes every value only those outputs need (guarded_next_state).
    casts: {output index: C integer type} for outputs stored into integer fields
    (converted explicitly; the caller casts such inputs to real in their rvalues).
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

    g = graph(f, precision)
    hoisted = hoisting(g, hoist)
    prepare, derived_names, names = _prepare(g, hoisted, inputs, precision, real, work, derived)
    printed = printed_nodes(g, hoisted)
    mask_set = masks(g, printed)
    owner, lazy = lazy_branches(g, printed, mask_set)
    cond_set = set(guarded) if guard is not None else set()
    late = guarded_next_state(g, printed, owner, sorted(cond_set))

    pr = _Printer(g, inputs, precision, real, work, mask_set, names)
    w = _StepWriter(pr, printed, owner, lazy, late, outputs, cond_set, casts or {})
    lines: list[str] = []
    w.region(None, 0, "", lines)
    w.flush(None, "", lines)
    w.store_rest("", lines, skip=cond_set)
    if guard is not None:
        lines.append(f"if ({guard}) {{")
        lines.extend(f"    {t}" for t in guard_head)
        w.region(None, 0, "    ", lines, in_cond=True)
        w.flush(None, "    ", lines)
        w.store_rest("    ", lines)
        lines.extend(f"    {t}" for t in guard_tail)
        lines.append("}")
    in_step = hoisted.in_step(g)
    used_by_step: set[int] = set()
    for j, n in enumerate(g.nodes):
        if in_step[j]:
            used_by_step.update(n.args)
    outs = set(g.outs)
    used = {n.index for k, n in enumerate(g.nodes) if n.op == ca.OP_INPUT and (k in outs or k in used_by_step)}
    if hoisted.roots:
        used |= hoisted.inputs     # read through the derived values
    return Emitted(lines=lines, used_inputs=used, prepare=prepare, derived=derived_names)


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
