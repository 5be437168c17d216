"""The fault guards live in the C template, not in the expression graph; the
reference (Block.step) applies the same semantics with exact selects.

Bit for bit (signed zeros and NaN included), for every controller: the C step
against Block.step on rows mixing good values, signed zeros and bad inputs
(NaN, +-inf, beyond the limit), and on a parameter fault.  A select of the SX
simplifier (if_else_zero halves and an add) maps -0 to +0, so a reference built
that way fails here (on -0 inputs, held -0 states, x_sp = -0).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from codegen import binding, config, generate, simulate, spec

CONTROLLERS = [s.name for s in spec.SYSTEMS]   # from the spec: no model built at collection


def _bits(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float64).view(np.uint64)


def _reference_step(block, params, x, u):
    res = block.step(*[params[n] for n in block.names("params")], *x, *u)
    v = np.array([float(r) for r in res])
    ny = len(block.outputs)
    return v[:ny], v[ny:]


def _rows(block, rng, n):
    d = block.defaults()
    lim = {name: d[lim] for name, lim in zip(block.guarded, block.guard_limits)}
    rows = []
    for _ in range(n):
        row = []
        for name in block.names("inputs"):
            L = lim[name]
            r = rng.random()
            if r < 0.15:
                row.append(rng.choice([-0.0, 0.0]))
            elif r < 0.25:
                row.append(rng.choice([math.nan, math.inf, -math.inf, 1.001 * L, -1.001 * L]))
            else:
                row.append(rng.uniform(-0.3, 0.3) * L)
        rows.append(row)
    return rows


@pytest.fixture(scope="module")
def ext(model):
    return binding.load(model)


@pytest.mark.parametrize("name", CONTROLLERS)
def test_c_step_equals_the_reference_bit_for_bit(model, ext, name):
    block = model.block(name)
    c = binding.Controller(ext, name)
    p = c.params.as_dict()
    x = np.array(simulate.initial_state(block, p))
    rng = np.random.default_rng(11)
    faults = 0
    for k, u in enumerate(_rows(block, rng, 120)):
        y_ref, x_ref = _reference_step(block, p, x, u)
        y = c.step(np.array(u))
        assert np.array_equal(_bits(y), _bits(y_ref)), (name, k, u, y, y_ref)
        assert np.array_equal(_bits(list(c.state.values())), _bits(x_ref)), (name, k, u)
        faults += y[c.output_names.index("fault")] != 0
        x = x_ref
    assert 10 < faults < 110, faults          # both kinds of sample were exercised


def test_signed_zero_outputs_and_held_states_are_exact(model, ext):
    """The cases an SX select gets wrong: x_sp = -0 (F_d = F = v_rel = -0 at start),
    a -0 in the state held over a fault, a -0 input the law reads as given."""
    for name in ("arc", "marc", "lqg_marc"):
        block = model.block(name)
        c = binding.Controller(ext, name)
        p = c.params.as_dict()
        x = np.array(simulate.initial_state(block, p))
        n = len(block.inputs)
        for u in ([-0.0] * n, [math.nan] + [-0.0] * (n - 1), [-0.0] * n):
            y_ref, x_ref = _reference_step(block, p, x, u)
            y = c.step(np.array(u))
            assert np.array_equal(_bits(y), _bits(y_ref)), (name, u)
            assert np.array_equal(_bits(list(c.state.values())), _bits(x_ref)), (name, u)
            x = x_ref
        # every state -0, then a bad sample: held bit for bit (an SX select gives +0)
        # (a flag, started, is a uint32_t: 0, it has no sign)
        for s in block.state:
            setattr(c._x, s.name, 0 if s.is_int else -0.0)
        x = np.array([0.0 if s.is_int else -0.0 for s in block.state])
        u = [math.nan] + [0.0] * (n - 1)
        y_ref, x_ref = _reference_step(block, p, x, u)
        y = c.step(np.array(u))
        assert np.array_equal(_bits(y), _bits(y_ref)), (name, u)
        assert np.array_equal(_bits(list(c.state.values())), _bits(x_ref)), name
        assert np.array_equal(_bits(x_ref), _bits(x)), name


@pytest.mark.parametrize("name", ["arc", "marc", "lqg_marc"])
@pytest.mark.parametrize("key, value", [("x_sp_max", -1.0), ("c1", math.nan), ("F_max", math.inf)])
def test_parameter_fault_in_the_reference(model, ext, name, key, value):
    """A parameter out of range or not finite: the reference sets the parameter bit,
    zeroes the spool and holds the state, like the C."""
    block = model.block(name)
    c = binding.Controller(ext, name)
    d = block.defaults()
    u = [0.2 * d[lim] * (-1) ** i for i, lim in enumerate(block.guard_limits)]
    for _ in range(3):
        c.step(np.array(u))
    x = np.array(list(c.state.values()))
    key = key if key in block.names("params") else "x_sp_max"
    c.params[key] = value
    assert c.param_fault != 0
    p = c.params.as_dict()
    y_ref, x_ref = _reference_step(block, p, x, u)
    y = c.step(np.array(u))
    assert y_ref[block.names("outputs").index("fault")] == block.param_fault_bit
    assert np.array_equal(_bits(x_ref), _bits(x))
    # outputs computed from a NaN parameter are NaN on both sides (payloads may differ)
    same = (_bits(y) == _bits(y_ref)) | (np.isnan(y) & np.isnan(y_ref))
    assert same.all(), (name, key, y, y_ref)


def test_a_guard_limit_must_be_a_parameter():
    """The template compares with p->LIMIT: a limit that is not a parameter is refused."""
    from codegen.block import Builder
    b = Builder("t")
    b.input("u")
    lim = b.param("u_max", 1.0)
    b.guard("u", lim)
    with pytest.raises(ValueError, match="must be a parameter"):
        b.guard("u", 2.0)
    with pytest.raises(ValueError, match="must be a parameter"):
        b.guard("u", 2 * lim)
