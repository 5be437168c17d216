"""Closed-loop simulation evaluated by CasADi from the symbolic blocks.

This is the reference the generated C is verified against: the same loop wiring
(loops.py) and the same block functions, evaluated by CasADi's own virtual
machine over a whole record with Function.mapaccum.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from .block import Block
from .loops import Loop, Term


def _call(f: ca.Function, *groups: list) -> list:
    args = [a for g in groups for a in g]
    out = f(*args)
    return list(out) if isinstance(out, (list, tuple)) else [out]


def loop_step(loop: Loop) -> ca.Function:
    """One closed-loop sample: (xp, xc, pp, pc, e) -> (xp+, xc+, log row)."""
    P, C = loop.plant, loop.controller
    xp = ca.MX.sym("xp", len(P.state))
    xc = ca.MX.sym("xc", len(C.state))
    pp = ca.MX.sym("pp", len(P.params))
    pc = ca.MX.sym("pc", len(C.params))
    e = ca.MX.sym("e", len(loop.exo))
    exo = {s.name: e[i] for i, s in enumerate(loop.exo)}
    split = lambda v, n: [v[i] for i in range(n)]  # noqa: E731

    def plant_u(ctrl_y: dict | None) -> list:
        vals = []
        for name in P.names("inputs"):
            t = dict(loop.plant_inputs)[name]
            vals.append(exo[t.name] if t.source == "exo" else (ctrl_y[t.name] if ctrl_y else 0.0))
        return vals

    ppv, xpv = split(pp, len(P.params)), split(xp, len(P.state))
    py = dict(zip(P.names("outputs"), _call(P.output, ppv, xpv, plant_u(None))))

    def value(t: Term):
        return exo[t.name] if t.source == "exo" else py[t.name]

    wiring = dict(loop.controller_inputs)
    cu = []
    for name in C.names("inputs"):
        terms = wiring[name]
        acc = value(terms[0])
        for t in terms[1:]:
            acc = acc + value(t)
        cu.append(acc)
    res = _call(C.step, split(pc, len(C.params)), split(xc, len(C.state)), cu)
    ny = len(C.outputs)
    cy = dict(zip(C.names("outputs"), res[:ny]))
    xc_next = ca.vertcat(*res[ny:])
    xp_next = ca.vertcat(*_call(P.update, ppv, xpv, plant_u(cy)))
    log = ca.vertcat(xp, xc, *py.values(), *cy.values())
    return ca.Function(f"{loop.name}_ref", [ca.vertcat(xp, xc), pp, pc, e],
                       [ca.vertcat(xp_next, xc_next), log])


def initial_state(block: Block, params: dict[str, float]) -> np.ndarray:
    # .call: a list of outputs even for a block of one state (a plain call returns a bare DM)
    return np.array([float(v) for v in block.reset.call([params[n] for n in block.names("params")])]).ravel()


def reference_run(loop: Loop, E: np.ndarray, plant_params: dict[str, float] | None = None,
                  ctrl_params: dict[str, float] | None = None) -> np.ndarray:
    """The closed loop over the record E (rows: samples, columns: loop.exo), evaluated
    by CasADi; returns rows of loop.log_names()."""
    P, C = loop.plant, loop.controller
    pp = P.defaults() | (plant_params or {})
    pc = C.defaults() | (ctrl_params or {})
    ppv = np.array([pp[n] for n in P.names("params")])
    pcv = np.array([pc[n] for n in C.names("params")])
    x0 = np.concatenate([initial_state(P, pp), initial_state(C, pc)])
    E = np.asarray(E, dtype=float)
    acc = loop_step(loop).mapaccum(E.shape[0])
    _, log = acc(x0, ppv, pcv, E.T)
    return np.array(log).T
