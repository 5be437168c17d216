"""Every hand-written step (bench/hand/<ctrl>_hand.c: MARC, LQG-MARC), the bench's
floor, is the generated step bit for bit (outputs and next states; signed zeros and NaN) in
double and float: on the bench's closed-loop record, on its stress record (both
projection tails, faults), and on fuzzed inputs and states (NaN, +-inf, the
limits and just beyond, -0, subnormals, huge states that trip the identifier's
finiteness test, an unstarted state) and on an unprepared parameter struct."""
from __future__ import annotations

import math

import numpy as np
import pytest

from codegen import bench, generate
from codegen.bench import hand

NAMES = sorted(f.name[:-len("_hand.c")] for f in hand.HAND_DIR.glob("*_hand.c"))


def test_the_floor_covers_marc_and_lqg_marc():
    assert {"marc", "lqg_marc"} <= set(NAMES)


def _bits(a):
    a = np.asarray(a)
    return a.view(np.uint64 if a.dtype == np.float64 else np.uint32)


@pytest.fixture(scope="module", params=["double", "float"])
def files(request, model):
    return request.param, generate.render_files(model, generate.CBackend(precision=request.param))


@pytest.fixture(scope="module", params=NAMES)
def lib(request, files, tmp_path_factory):
    precision, f = files
    dtype = np.float64 if precision == "double" else np.float32
    return request.param, hand.pair_library(f, request.param, precision, tmp_path_factory.mktemp("hand")), dtype


def _fuzz(block, X, rng, n):
    d = block.defaults()
    lim = {nm: d[l] for nm, l in zip(block.guarded, block.guard_limits)}
    special = [0.0, -0.0, math.nan, math.inf, -math.inf, 5e-324, -5e-324]
    U = np.empty((n, len(block.inputs)))
    for j, nm in enumerate(block.names("inputs")):
        L = lim[nm]
        pick = rng.random(n)
        U[:, j] = rng.uniform(-0.3, 0.3, n) * L
        U[pick < 0.2, j] = rng.choice(special + [L, -L, 1.001 * L, -1.001 * L], int((pick < 0.2).sum()))
    X0 = X[rng.integers(0, len(X), n)].copy()
    names = block.names("state")
    for j, nm in enumerate(names):
        pick = rng.random(n)
        X0[pick < 0.05, j] = -0.0
        X0[(pick >= 0.05) & (pick < 0.08), j] = 0.0
        X0[(pick >= 0.08) & (pick < 0.1), j] = rng.choice([1e31, -1e31, 3e38, math.nan, math.inf], int(((pick >= 0.08) & (pick < 0.1)).sum()))
    th = names.index("theta_hat")
    lo, hi, delta = d["theta_1m"], d["theta_1M"], d["pi_delta"]
    pick = rng.random(n)
    X0[pick < 0.15, th] = rng.uniform(lo - 0.5 * delta, lo, int((pick < 0.15).sum()))
    X0[(pick >= 0.15) & (pick < 0.3), th] = rng.uniform(hi, hi + delta, int(((pick >= 0.15) & (pick < 0.3)).sum()))
    X0[:, names.index("started")] = rng.choice([0.0, 1.0], n, p=[0.15, 0.85])   # a uint32_t flag
    return U, X0


def _same(lib, block, U, X0=None, unsealed=False):
    _, so, dtype = lib
    Yg, Yh, Xg, Xh = hand.pair(so, dtype, block, U, X0, unsealed)
    for what, a, b in (("outputs", Yg, Yh), ("next state", Xg, Xh)):
        bad = np.argwhere(_bits(a) != _bits(b))
        assert bad.size == 0, f"{what} differ at (row, column) {bad[:5].tolist()}: {a[tuple(bad[0])]} vs {b[tuple(bad[0])]}"
    return Yg, Xg


def test_hand_step_is_the_generated_step_bit_for_bit(lib, ext, model):
    name = lib[0]
    block = model.block(name)
    _, U = bench.controller_record(ext, name, 2000)
    Y, X = _same(lib, block, U)                          # the closed-loop record
    assert np.isfinite(Y).all() and (Y[:, block.names("outputs").index("fault")] == 0).all()
    Us, theta = bench.stress_record(block, U)
    X0 = np.vstack([X[:1], X[:-1]])                      # states of the trajectory
    X0[:, block.names("state").index("theta_hat")] = theta
    Ys, _ = _same(lib, block, Us, X0)                     # the stress record: tails and faults
    pi = Ys[:, block.names("outputs").index("theta_hat_pi")]
    assert (pi[0::8] != theta[0::8]).all() and (Ys[5::8, block.names("outputs").index("fault")] != 0).all()
    rng = np.random.default_rng(11)
    Uf, Xf = _fuzz(block, X, rng, 20000)
    Yf, _ = _same(lib, block, Uf, Xf)
    fid = Yf[:, block.names("outputs").index("fault_id")]
    assert (fid == 1).sum() > 100 and (fid == 0).sum() > 100   # both branches of the identifier's test
    _same(lib, block, Uf[:2000], Xf[:2000], unsealed=True)     # a parameter fault
