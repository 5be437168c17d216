"""Closed-loop throughput: the generated simulator against CasADi's mapaccum of the loop."""
from __future__ import annotations

import time

import numpy as np

from .. import binding, simulate, verify
from .common import median_time
from .results import ClosedLoop, ClosedLoopLong


def closed_loop(ext, name: str, n: int, repeats: int = 3) -> ClosedLoop:
    """n steps of the loop, the median of `repeats` runs each (CasADi's: one above 10000 steps)."""
    sim = binding.ClosedLoop(ext, name)
    loop = sim.loop
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, n * T)[:n]

    def c_run():
        sim.reset()
        return sim.run(E)
    t_c = median_time(c_run, repeats)
    P, C = loop.plant, loop.controller
    pp, pc = sim.plant.params.as_dict(), sim.controller.params.as_dict()
    x0 = np.concatenate([simulate.initial_state(P, pp), simulate.initial_state(C, pc)])
    ppv = np.array([pp[k] for k in P.names("params")])
    pcv = np.array([pc[k] for k in C.names("params")])
    t0 = time.perf_counter()
    acc = simulate.loop_step(loop).mapaccum(n)
    t_build = time.perf_counter() - t0
    t_ca = median_time(lambda: acc(x0, ppv, pcv, E.T), 1 if n > 10000 else repeats)
    return ClosedLoop(steps=n, c_steps_per_s=n / t_c, casadi_steps_per_s=n / t_ca,
                      speedup=t_ca / t_c, casadi_build_s=t_build,
                      what="plant + controller: generated sim_<ctrl>_run via cffi vs "
                           "CasADi mapaccum of simulate.loop_step (MX)")


def closed_loop_long(ext, name: str, n: int) -> ClosedLoopLong:
    """A long closed-loop run: a fresh log per run (its pages first touched in the C
    loop) against ClosedLoop.run(E, out=log) reusing one log; median of 3 each."""
    sim = binding.ClosedLoop(ext, name)
    T = sim.loop.controller.defaults()["T"]
    E = verify.scenario(sim.loop, T, n * T)[:n]
    log = np.empty((n, len(sim.log_names)), dtype=ext.dtype)

    def fresh():
        sim.reset()
        sim.run(E)

    def reused():
        sim.reset()
        sim.run(E, out=log)
    reused()
    t_fresh, t_reused = median_time(fresh, 3), median_time(reused, 3)
    return ClosedLoopLong(steps=n, fresh_log_steps_per_s=n / t_fresh,
                          reused_log_steps_per_s=n / t_reused,
                          what="sim_<ctrl>_run through ClosedLoop.run, a fresh log per run vs out= reused")
