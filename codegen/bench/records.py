"""The input records every job steps through: closed-loop inputs and the stress record."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import binding, verify


def controller_record(ext, name: str, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(E, U): an exogenous record and the inputs the controller saw in the generated
    closed loop on it (so every step follows a realistic state trajectory)."""
    sim = binding.ClosedLoop(ext, name)
    loop = sim.loop
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, n * T)[:n]
    sim.reset()
    log = sim.run(E)
    col = {c: i for i, c in enumerate(loop.log_names())}
    exo = {s.name: i for i, s in enumerate(loop.exo)}
    wiring = dict(loop.controller_inputs)
    U = np.zeros((n, len(loop.controller.inputs)))
    for j, inp in enumerate(loop.controller.names("inputs")):
        for t in wiring[inp]:
            U[:, j] += E[:, exo[t.name]] if t.source == "exo" else log[:, col[f"plant.{t.name}"]]
    return E, U


def stress_record(block, U: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """The record U with the worst cases mixed in, by row k mod 8: theta_hat set into the
    lower (0, 1) and upper (2, 3) tanh tail of the projection, in range (4), a NaN
    input (5), an infinite input (6), nominal (7).  Returns (U, theta_hat per row or
    None for a block without theta_hat); the harness sets x.theta_hat before each step."""
    d = block.defaults()
    U = np.array(U, dtype=float)
    theta = None
    if "theta_hat" in block.names("state"):
        lo, hi, delta = d["theta_1m"], d["theta_1M"], d["pi_delta"]
        in_range = 0.5 * (lo + hi)
        tails = {0: lo - 0.5 * min(delta, 0.5 * lo), 1: lo - 0.25 * min(delta, 0.5 * lo),
                 2: hi + 0.5 * delta, 3: hi + 0.25 * delta}
        theta = np.array([tails.get(k % 8, in_range) for k in range(len(U))])
    U[5::8, 0] = np.nan
    U[6::8, -1] = np.inf
    return U, theta


def write_inputs(U: np.ndarray, dtype, path: Path) -> None:
    np.ascontiguousarray(U, dtype=dtype).tofile(path)
