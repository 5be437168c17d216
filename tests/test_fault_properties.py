"""Fault handling of every generated controller, from its block metadata (hypothesis).

For each controller the model builds (eleven today, and any added), the guarded
inputs and their bits are read from the block's metadata (Block.guarded: bit i is
guarded[i]), each input's limit from its spec (codegen.spec: Measured.limit) and
the block's parameters.
For any sequence of rows, each input good (within half its limit, so other inputs
keep the law's output away from 0) or bad (NaN, +-inf, beyond the limit):
  * on a row with a bad input: fault = the bits of exactly those inputs, and every
    spool output (x_sp, i_sv) is 0 -- removing a controller's spool-on-fault rule
    makes this fail (.ci/mutation_check.py);
  * the state is held over a bad row;
  * every output is finite, |x_sp| <= x_sp_max.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from codegen import binding, config, generate, spec

SPOOL = ("x_sp", "i_sv")


def guarded(block) -> list[tuple[str, int]]:
    """(input, bit of the `fault` output)."""
    return [(n, 2 ** i) for i, n in enumerate(block.guarded)]


def limits(block) -> dict[str, float]:
    d = block.defaults()
    return {m.name: d[m.limit] for m in block.spec.inputs}


CONTROLLERS = [s.name for s in spec.SYSTEMS]   # from the spec: no model built at collection


@pytest.fixture(scope="module")
def ext(model):
    return binding.load(model)


def test_every_controller_declares_its_guards_and_spool_rule(model):
    assert len(CONTROLLERS) >= 9
    for c in model.controllers:
        g = guarded(c)
        assert [n for n, _ in g] == c.names("inputs"), c.name
        doc = next(s.doc for s in c.outputs if s.name == "fault")     # what the C header says
        assert all(f"{b}={n}" in doc for n, b in g) and f"{c.param_fault_bit}=parameters" in doc, doc
        assert {"x_sp", "fault"} <= set(c.names("outputs")), c.name


def _rows(block):
    lim = limits(block)

    def cell(name):
        L = lim[name]
        good = st.floats(-0.5 * L, 0.5 * L, allow_nan=False, allow_infinity=False)
        bad = st.sampled_from([math.nan, math.inf, -math.inf, 1e30, -1e30, 1.001 * L, -1.001 * L])
        return st.one_of(good, good, good, bad)

    return st.lists(st.tuples(*[cell(n) for n in block.names("inputs")]), min_size=1, max_size=40)


def _check(model, ext, name, rows):
    block = model.block(name)
    c = binding.Controller(ext, name)
    lim = limits(block)
    out = {n: j for j, n in enumerate(c.output_names)}
    x_sp_max = block.defaults()["x_sp_max"]
    bits = dict(guarded(block))
    for row in rows:
        before = c.state
        y = c.step(np.array(row, dtype=float))
        bad = [n for n, v in zip(c.input_names, row) if not abs(v) <= lim[n]]
        assert int(y[out["fault"]]) == sum(bits[n] for n in bad), (row, y[out["fault"]])
        assert np.all(np.isfinite(y)), row
        assert abs(y[out["x_sp"]]) <= x_sp_max
        if bad:
            for s in SPOOL:
                if s in out:
                    assert y[out[s]] == 0.0, (name, s, row)
            assert c.state == before, (name, row)


@pytest.mark.parametrize("name", CONTROLLERS)
def test_fault_properties(model, ext, name):
    block = model.block(name)

    @settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(_rows(block))
    def prop(rows):
        _check(model, ext, name, rows)

    prop()


@pytest.mark.parametrize("name", CONTROLLERS)
def test_a_bad_input_beside_good_ones_zeroes_a_spool_that_would_move(model, ext, name):
    """Deterministic companion: with the other inputs at typical values the law's
    spool command is not 0, so x_sp = 0 on the fault is the rule, not a coincidence."""
    block = model.block(name)
    lim = limits(block)
    c = binding.Controller(ext, name)
    x_sp = c.output_names.index("x_sp")
    typical = np.array([0.3 * lim[n] * (-1) ** i for i, n in enumerate(c.input_names)])
    for i in range(len(typical)):
        c.reset()
        c.step(typical)                   # one good sample first (observer, filters start)
        sanitised = typical.copy()
        sanitised[i] = 0.0                # what the law sees of a bad input
        assert c.step(sanitised)[x_sp] != 0.0, (name, c.input_names[i])
        c.reset()
        c.step(typical)
        bad = typical.copy()
        bad[i] = math.nan
        assert c.step(bad)[x_sp] == 0.0, (name, c.input_names[i])
