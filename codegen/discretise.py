"""Discretisation helpers shared by the blocks.

The controllers' own filters are discretised exactly where they are defined
(models/command_filter.py, models/marc.py); this module holds the fixed-step
integrator of the simulated rig.
"""
from __future__ import annotations

from typing import Callable, Sequence

import casadi as ca


def rk4(rhs: Callable[[list], list] | Sequence[Callable[[list], list]], x: Sequence, T,
        substeps: int) -> list:
    """x after T by `substeps` classical Runge-Kutta steps, inputs held constant
    (rhs one function, or one per sub-step: inputs held over each sub-step).

    Unrolled symbolically, so that the generated C and the symbolic reference
    perform the same operations in the same order.  Divisions by terms that do
    not depend on the state (1 / m_s, 1 / tau, ...: 4 per stage, 16 stages) are
    multiplications by one reciprocal each (see reciprocal_divisions).
    """
    if substeps < 1:
        raise ValueError("substeps must be >= 1")
    rhs_of = list(rhs) if not callable(rhs) else [rhs] * substeps
    if len(rhs_of) != substeps:
        raise ValueError("one right-hand side per sub-step")
    h = T / substeps
    x0 = list(x)
    x = list(x)
    for rhs in rhs_of:
        k1 = rhs(x)
        k2 = rhs([xi + h / 2 * ki for xi, ki in zip(x, k1)])
        k3 = rhs([xi + h / 2 * ki for xi, ki in zip(x, k2)])
        k4 = rhs([xi + h * ki for xi, ki in zip(x, k3)])
        x = [xi + h / 6 * (a + 2 * b + 2 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]
    if all(isinstance(e, ca.SX) for e in x) and all(isinstance(s, ca.SX) and s.is_symbolic() for s in x0):
        return reciprocal_divisions(x, x0)
    return x


def reciprocal_divisions(exprs: list, varying: Sequence) -> list:
    """exprs with each a / b, a depending on `varying` and b not, written a r with
    r = 0.5 (2 / b) = 1 / b: one reciprocal per distinct b, then a multiplication.

    A division costs several multiplications (latency 13-20 cycles on x86, 14 on
    the M4F), and the rig divides by the masses, A_p and tau in every stage.  The
    result differs from a / b by at most one rounding (the reciprocal's); the C and
    the CasADi reference are both printed from this graph, so they stay bit-identical.
    Why 0.5 (2 / b): CasADi folds a * (1 / b) back into a / b whenever a graph is
    rebuilt (ca.substitute), but not a product with 0.5 (2 / b); scaling by powers
    of two is exact, so r is 1 / b rounded (outside the subnormal range).
    """
    out = ca.vertcat(*exprs)
    syms = ca.symvar(out)
    if not syms:
        return list(exprs)
    arg = ca.vertcat(*syms)
    var = ca.vertcat(*varying)
    f = ca.Function("f", [arg], [out])
    work: dict[int, ca.SX] = {}
    res = [None] * out.numel()
    recip: dict[int, ca.SX] = {}           # instruction that defined b -> 1 / b
    born: dict[int, int] = {}              # work slot -> instruction that last wrote it
    for k in range(f.n_instructions()):
        op, i, o = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_INPUT:
            work[o[0]] = syms[i[1]]
        elif op == ca.OP_CONST:
            work[o[0]] = ca.SX(f.instruction_constant(k))
        elif op == ca.OP_OUTPUT:
            res[o[1]] = work[i[0]]
            continue
        elif op == ca.OP_DIV:
            a, b = work[i[0]], work[i[1]]
            if ca.depends_on(a, var) and not ca.depends_on(b, var):
                key = born[i[1]]
                if key not in recip:
                    recip[key] = 0.5 * (2.0 / b)
                work[o[0]] = a * recip[key]
            else:
                work[o[0]] = a / b
        elif len(i) == 1:
            work[o[0]] = ca.SX.unary(op, work[i[0]])
        else:
            work[o[0]] = ca.SX.binary(op, work[i[0]], work[i[1]])
        born[o[0]] = k
    return res
