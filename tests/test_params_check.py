"""Runtime parameters: NAME_check_params, NAME_prepare and the step's parameter fault.

The step reads parameter-only terms from p->d (filled by NAME_prepare), so these
tests check both halves of the contract: a parameter changed through the binding
is prepared (the step then matches CasADi evaluated with the new value), and bad
or unprepared parameters give spool 0, the parameter fault bit and a held state.
"""
import math

import numpy as np
import pytest

from codegen import binding, simulate

U_OK = {"F_d": 800.0, "F": 500.0, "F_m": 520.0, "F_p": 480.0, "v_rel": 0.05, "stroke": 0.01, "acc_w": 1.0,
        "acc_c": 0.5, "X1": 0.001, "X2": 0.02, "X3": 0.01, "X4": 0.01}


def _controllers(model):
    return [c.name for c in model.controllers]


def _u(block):
    return [U_OK[n] for n in block.names("inputs")]


def _rule_bit(block, lhs, rel):
    k = next(i for i, r in enumerate(block.rules) if r.lhs == lhs and r.rel == rel)
    return 2 ** (k + 1)


def _casadi_step(block, params, x, u):
    res = block.step(*[params[n] for n in block.names("params")], *x, *u)
    return np.array([float(v) for v in res]).ravel()


def test_configured_parameters_pass_the_check(ext, model):
    for name in _controllers(model) + [model.plant.name]:
        c = binding.Controller(ext, name)
        assert c.param_fault == 0, name


@pytest.mark.parametrize("value, bits", [(0.0, "T"), (-1e-4, "T"), (math.nan, "T+finite"),
                                         (math.inf, "finite")])
def test_bad_sample_period_is_a_parameter_fault(ext, model, value, bits):
    for name in _controllers(model):
        c = binding.Controller(ext, name)
        b = c.block
        for _ in range(3):                      # move the state off its initial value
            c.step(_u(b))
        x0 = c.state
        c.params["T"] = value
        want = (_rule_bit(b, "T", ">") if "T" in bits.split("+") else 0) | (1 if "finite" in bits else 0)
        assert c.param_fault == want, (name, c.param_fault, want)
        y = dict(zip(c.output_names, c.step(_u(b))))
        assert y["x_sp"] == 0.0 and y["i_sv"] == 0.0, (name, y)
        assert y["fault"] == b.param_fault_bit, (name, y["fault"])
        assert c.state == x0, name              # state held


def test_bound_order_and_recovery(ext, model):
    # every controller with the projection's bounds checks their order (the two-sensor
    # full systems once lacked the rule)
    with_bounds = [c.name for c in model.controllers if "theta_1m" in c.names("params")]
    assert len(with_bounds) == 9
    for name in with_bounds:
        c = binding.Controller(ext, name)
        b = c.block
        lo, hi = c.params["theta_1m"], c.params["theta_1M"]
        c.params["theta_1m"] = hi
        assert c.param_fault == _rule_bit(b, "theta_1m", "<")
        assert c.step(_u(b))[b.names("outputs").index("fault")] == b.param_fault_bit
        c.params["theta_1m"] = lo
        assert c.param_fault == 0
        c.reset()
        fresh = binding.Controller(ext, name)
        assert np.array_equal(c.step(_u(b)), fresh.step(_u(b)))


@pytest.mark.parametrize("key, factor", [("c1", 1.7), ("a_f", 0.5), ("T", 0.5), ("theta_1m", 0.9)])
def test_a_changed_parameter_is_prepared(ext, model, key, factor):
    """The derived terms follow the change: the C step equals CasADi's with the new value."""
    for name in ("arc", "marc", "lqg_marc"):
        c = binding.Controller(ext, name)
        b = c.block
        x = list(c.state.values())
        assert x == list(simulate.initial_state(b, c.params.as_dict()))
        c.params[key] = c.params[key] * factor   # no reset: the write itself prepares
        p = c.params.as_dict()
        assert list(c.state.values()) == x       # the state stays as the reset left it
        for k in range(4):
            u = [v * (1 + 0.3 * k) for v in _u(b)]
            ref = _casadi_step(b, p, x, u)
            ny = len(b.outputs)
            got = c.step(u)
            assert np.array_equal(got, ref[:ny]), (name, key, k)
            x = list(ref[ny:])
            assert list(c.state.values()) == x


def test_unprepared_parameters_are_a_fault(ext, model):
    """A struct filled field by field without NAME_prepare (p->d zeroed) is detected."""
    for name in ("arc", "marc", "lqg_marc"):
        c = binding.Controller(ext, name)
        ffi = ext.ffi
        raw = ffi.new(f"{name}_params_t *")
        ints = binding.int_fields(ffi, raw)          # adapt: a uint32_t flag
        for n in c.block.names("params"):
            binding.set_field(raw, n, c.params[n], ints)
        y = ffi.new(f"{name}_outputs_t *")
        u = ffi.new(f"{name}_inputs_t *")
        for n, v in zip(c.input_names, _u(c.block)):
            setattr(u, n, v)
        x0 = dict(c.state)
        c._step(raw, c._x, u, y)
        assert y.x_sp == 0.0 and y.fault == c.block.param_fault_bit
        assert c.state == x0
        getattr(ext.lib, f"{name}_prepare")(raw)
        c._step(raw, c._x, u, y)
        assert y.fault == 0.0 and y.x_sp != 0.0


def test_step_outputs_are_not_overwritten_by_later_steps(ext):
    """step() writes into preallocated rows: each returned array stays what it was,
    across the block boundary, and the sequence equals run() over the same inputs."""
    c = binding.Controller(ext, "marc")
    rng = np.random.default_rng(3)
    U = np.column_stack([rng.normal(0, 800, 2100), rng.normal(0, 800, 2100), rng.normal(0, 0.1, 2100)])
    ys = [c.step(u) for u in U]
    kept = [y.copy() for y in ys]
    c.reset()
    Y = c.run(U)
    assert all(np.array_equal(a, b) for a, b in zip(ys, kept))
    assert np.array_equal(np.array(ys), Y)
