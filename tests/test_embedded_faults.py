"""Bad measurements through the binding: property tests with hypothesis.

For any sequence of measurements, each either good, extreme-but-plausible, or bad
(NaN, +-inf, absurd, just beyond the [limits]), in double and float builds:
  * the spool command is finite and within +-x_sp_max; i_sv finite;
  * on a bad sample: fault bit i set for exactly the bad inputs, x_sp = i_sv = 0;
  * theta_hat stays in the projection range; P1, P2 stay in (0, P_0];
    every state stays finite;
  * recovery is exact: the state is held on a bad sample, so the outputs of the
    good samples equal, bit for bit, those of a run that never saw the bad ones.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from codegen import binding, config, generate, spec

CFG = config.load()
LIMITS = {"F_d": CFG["limits"]["F_max"], "F": CFG["limits"]["F_max"], "v_rel": CFG["limits"]["v_max"]}
TYPICAL = {"F_d": 3000.0, "F": 3000.0, "v_rel": 0.5}


@pytest.fixture(scope="module", params=["double", "float"])
def ext(request, model):
    return binding.load(model, generate.CBackend(request.param))


def measurement(name: str):
    lim, typ = LIMITS[name], TYPICAL[name]
    good = st.floats(-typ, typ, allow_nan=False, width=32)
    extreme = st.floats(-lim, lim, allow_nan=False, width=32) | st.sampled_from([lim, -lim, 0.0, -0.0])
    bad = st.sampled_from([math.nan, math.inf, -math.inf, 1e30, -1e30, 3.0e38, lim * 1.001, -lim * 1.001])
    return st.one_of(good, good, good, extreme, bad)


def rows(inputs):
    return st.lists(st.tuples(*[measurement(n) for n in inputs]), min_size=1, max_size=80)


def is_bad(v: float, name: str, dtype) -> bool:
    v = dtype(v)
    return not (abs(float(v)) <= float(dtype(LIMITS[name])))


def theta_range(law: str) -> tuple[float, float]:
    s = CFG[law]
    return s["theta_1m"] - min(s["pi_delta"], s["theta_1m"] / 2), s["theta_1M"] + s["pi_delta"]


def _check_run(ext, law: str, U: np.ndarray) -> None:
    c = binding.Controller(ext, law)
    names = c.input_names
    out = {n: j for j, n in enumerate(c.output_names)}
    lo, hi = theta_range(law)
    eps = 1e-6 if ext.dtype == np.float32 else 0.0
    xmax = float(ext.dtype(c.params["x_sp_max"]))
    # the estimator's variances stay in (0, P(t0)]: the prior of a parameter uniform in its bounds
    pr = c.params
    P0 = {"P11": (pr["theta_1M"] - pr["theta_1m"]) ** 2 / 12, "P22": (2 * pr["kappa_d"]) ** 2 / 12,
          "P33": (pr["k_f_M"] - pr["k_f_m"]) ** 2 / 12} if law == "marc" else {}
    good_rows, Y = [], []
    for k, u in enumerate(U):
        y = c.step(u)
        Y.append(y)
        x = c.state
        assert np.isfinite(y[out["x_sp"]]) and abs(y[out["x_sp"]]) <= xmax, (k, u, y)
        assert np.isfinite(y[out["i_sv"]])
        assert all(np.isfinite(v) for v in x.values()), (k, u, x)
        assert lo - eps <= x["theta_hat"] <= hi + eps, (k, u, x)
        for n, p0 in P0.items():
            assert 0.0 < x[n] <= p0 * (1 + max(eps, 1e-15)), (k, n, x[n])
        bits = sum(2 ** i for i, n in enumerate(names) if is_bad(u[i], n, ext.dtype))
        assert y[out["fault"]] == bits, (k, u, y[out["fault"]])
        if bits:
            assert y[out["x_sp"]] == 0.0 and y[out["i_sv"]] == 0.0
        else:
            good_rows.append(k)
    # Recovery: a run that never saw the bad samples gives the same outputs, bit for bit.
    if good_rows:
        clean = binding.Controller(ext, law).run(U[good_rows])
        np.testing.assert_array_equal(np.array(Y)[good_rows], clean)


@pytest.mark.parametrize("law", ["arc", "marc"])
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_bad_measurements_never_poison(model, ext, law, data):
    names = model.block(law).names("inputs")
    U = np.array(data.draw(rows(names)), dtype=ext.dtype)
    _check_run(ext, law, U)


@pytest.mark.parametrize("law", ["arc", "marc"])
def test_each_input_each_bad_value_raises_its_bit(ext, law):
    c = binding.Controller(ext, law)
    names = c.input_names
    fault = c.output_names.index("fault")
    for i, n in enumerate(names):
        for bad in (math.nan, math.inf, -math.inf, 1e30, LIMITS[n] * 1.001):
            u = [100.0, 120.0, 0.01]
            u[i] = bad
            before = c.state
            y = c.step(u)
            assert y[fault] == 2 ** i and y[0] == 0.0
            assert c.state == before, "state held on a fault"


def test_after_a_long_outage_and_during_tracking(ext):
    """A realistic record with a burst of NaNs on F mid-run: the run matches the run
    without the burst, and the estimate keeps converging afterwards."""
    T = CFG["sample"]["T"]
    t = np.arange(3000) * T
    U = np.column_stack([800 * np.sin(2 * np.pi * 2 * t), 800 * np.sin(2 * np.pi * 2 * t - 0.1),
                         0.05 * np.sin(2 * np.pi * 3 * t)]).astype(ext.dtype)
    Ub = U.copy()
    Ub[1000:1200, 1] = np.nan
    Yb = binding.Controller(ext, "marc").run(Ub)
    keep = np.r_[0:1000, 1200:3000]
    np.testing.assert_array_equal(Yb[keep], binding.Controller(ext, "marc").run(U[keep]))
    assert np.all(Yb[1000:1200, 0] == 0.0) and np.all(Yb[1000:1200, -1] == 2.0)
