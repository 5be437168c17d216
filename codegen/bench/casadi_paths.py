"""CasADi from Python on the same step: a call per step, mapaccum, and CasADi's JIT."""
from __future__ import annotations

import os
import shutil
import time
from pathlib import Path

import casadi as ca
import numpy as np

from .. import binding, simulate, toolchain
from .common import chunked, median_time
from .results import PathTiming, Skipped



def jit_opts() -> dict:
    """CasADi's JIT options (a fresh dict: CasADi takes it as it is)."""
    return {"jit": True, "compiler": "shell",
            "jit_options": {"compiler": "gcc", "flags": ["-O2"], "verbose": False},
            "jit_temp_suffix": True, "jit_cleanup": True}


def _split_step(block) -> ca.Function:
    """block.step as (x, p, u) -> (x+, y) on vectors, the form mapaccum wants."""
    x = ca.SX.sym("x", len(block.state))
    p = ca.SX.sym("p", len(block.params))
    u = ca.SX.sym("u", len(block.inputs))
    res = block.step(*[p[i] for i in range(p.numel())], *[x[i] for i in range(x.numel())],
                     *[u[i] for i in range(u.numel())])
    ny = len(block.outputs)
    return ca.Function(f"{block.name}_xpu", [x, p, u], [ca.vertcat(*res[ny:]), ca.vertcat(*res[:ny])])


JIT_QUICK = "--quick: measured by the full bench only"


def casadi_paths(ext, name: str, U: np.ndarray, py_steps: int, work: Path, jit: bool = True) -> dict:
    """The CasADi paths; the mapaccum outputs are compared with the generated C's
    (`max_abs_diff_vs_c`) on the same record.  jit=False: the JIT paths are recorded
    as skipped (bench --quick)."""
    block = ext.model.block(name)
    ny = len(block.outputs)
    Up = U[:py_steps]
    c = binding.Controller(ext, name)
    c.reset()
    Yc = c.run(U)
    f = block.step
    pv = [c.params[n] for n in block.names("params")]
    x0 = [float(v) for v in simulate.initial_state(block, c.params.as_dict())]

    def per_call(fn):
        xs = list(x0)

        def one(k):
            out = fn(*pv, *xs, *Up[k])
            xs[:] = [float(v) for v in out[ny:]]
        return chunked(one, py_steps)
    res = {"casadi_call": PathTiming(per_call(f), py_steps,
                                     "block.step(*p, *x, *u) from Python (SX virtual machine)")}

    F = _split_step(block)
    acc = F.mapaccum(len(U))
    pcol, ucols = np.array(pv), U.T

    def run_acc(fn):
        return fn(np.array(x0), pcol, ucols)
    _, Ym = run_acc(acc)
    res["casadi_mapaccum"] = PathTiming(
        median_time(lambda: run_acc(acc), 3) / len(U) * 1e9, len(U), "Function.mapaccum over the record",
        max_abs_diff_vs_c=float(np.max(np.abs(np.array(Ym).T - Yc))))

    # CasADi's JIT of the same functions (shell compiler, gcc -O2).
    if not jit:
        res["casadi_jit_call"] = res["casadi_jit_mapaccum"] = Skipped(JIT_QUICK)
        return res
    if shutil.which("gcc") is None:
        res["casadi_jit_call"] = res["casadi_jit_mapaccum"] = Skipped(toolchain.missing_tool("gcc"))
        return res
    cwd = os.getcwd()
    os.chdir(work)   # the shell compiler writes its temporaries to the cwd
    try:
        t0 = time.perf_counter()
        fj = ca.Function(f"{name}_step_jit", f.sx_in(), f.call(f.sx_in()), jit_opts())
        t_jit = time.perf_counter() - t0
        t0 = time.perf_counter()
        Fj = ca.Function(f"{name}_xpu_jit", F.sx_in(), F.call(F.sx_in()), jit_opts())
        accj = Fj.mapaccum(len(U))
        t_jit2 = time.perf_counter() - t0
    finally:
        os.chdir(cwd)
    res["casadi_jit_call"] = PathTiming(per_call(fj), py_steps,
                                        "jit=True (shell, gcc -O2) of block.step, a call per step",
                                        compile_s=t_jit)
    _, Yj = run_acc(accj)
    res["casadi_jit_mapaccum"] = PathTiming(
        median_time(lambda: run_acc(accj), 3) / len(U) * 1e9, len(U), "mapaccum of the JIT-compiled step",
        compile_s=t_jit2, max_abs_diff_vs_c=float(np.max(np.abs(np.array(Yj).T - Yc))))
    return res
