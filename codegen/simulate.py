"""Closed-loop simulation evaluated by CasADi from the symbolic blocks.

This is the reference the generated C is verified against: the same loop wiring
(loops.py) and the same block functions, evaluated by CasADi's own virtual
machine over a whole record with Function.mapaccum, in chunks of CHUNK samples
that carry the state from one to the next.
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


# Building mapaccum(n) grows faster than n (0.95 s for n = 10000, 0.003 s for n = 100
# on the marc loop), its evaluation linearly (about 20 us a sample, most of it the MX
# virtual machine in the guarded step's selects): a chunk evaluates the same operations on
# the same values as one mapaccum over the whole record, so the log is bit-identical
# (tests/test_simulate.py), at a fraction of the construction.
CHUNK = 250


def reference_inputs(loop: Loop, E, plant_params=None, ctrl_params=None) -> tuple:
    """(step, plant parameters, controller parameters, initial state, record) of a run:
    all that determines reference_run's log (refcache.key hashes them)."""
    P, C = loop.plant, loop.controller
    pp = P.defaults() | (plant_params or {})
    pc = C.defaults() | (ctrl_params or {})
    ppv = np.array([pp[n] for n in P.names("params")])
    pcv = np.array([pc[n] for n in C.names("params")])
    x0 = np.concatenate([initial_state(P, pp), initial_state(C, pc)])
    return loop_step(loop), ppv, pcv, x0, np.asarray(E, dtype=float)


def reference_run(loop: Loop, E: np.ndarray, plant_params: dict[str, float] | None = None,
                  ctrl_params: dict[str, float] | None = None, chunk: int = CHUNK,
                  inputs: tuple | None = None) -> np.ndarray:
    """The closed loop over the record E (rows: samples, columns: loop.exo), evaluated
    by CasADi; returns rows of loop.log_names().  inputs: reference_inputs of the same
    arguments, when the caller has them (the loop's function is then not made again)."""
    step, ppv, pcv, x0, E = inputs or reference_inputs(loop, E, plant_params, ctrl_params)
    n = E.shape[0]
    log = np.empty((n, len(loop.log_names())))
    x = x0
    for start in range(0, n, chunk):
        m = min(chunk, n - start)
        if start == 0 or m != chunk:
            run = _Chunk(step, m, ppv, pcv, x.size, log.shape[1])
        x = run(x, E[start:start + m], log[start:start + m])
    return log


class _Chunk:
    """mapaccum(m) of the loop evaluated through a FunctionBuffer: CasADi reads the
    inputs from and writes the outputs into numpy arrays (no DM conversions).  CasADi
    is column-major, so an (a x m) matrix is the row-major (m, a) array."""

    def __init__(self, step: ca.Function, m: int, ppv, pcv, nx: int, nlog: int):
        self.buf, self.ev = step.mapaccum(m).buffer()
        # mapaccum maps every input that is not accumulated: the parameters per sample
        self.args = [np.empty(nx), np.tile(ppv, m), np.tile(pcv, m), np.empty((m, step.size1_in(3)))]
        self.xs, self.rows = np.empty((m, nx)), np.empty((m, nlog))
        for i, a in enumerate(self.args):
            self.buf.set_arg(i, memoryview(a))
        self.buf.set_res(0, memoryview(self.xs))
        self.buf.set_res(1, memoryview(self.rows))

    def __call__(self, x: np.ndarray, E: np.ndarray, out: np.ndarray) -> np.ndarray:
        """m samples from state x with exogenous rows E, log rows into out; the last state."""
        self.args[0][:] = x
        self.args[3][:] = E
        self.ev()
        out[:] = self.rows
        return self.xs[-1].copy()
