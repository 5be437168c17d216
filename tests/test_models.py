"""The symbolic models against derivations by hand from the paper's equations."""
import math

import casadi as ca
import numpy as np
import pytest

from codegen.models import actuator, command_filter, projection, suspension
from conftest import quarter_car_by_hand


def test_linear_matrices_match_hand_derivation(cfg):
    A, B, G, C, D = quarter_car_by_hand(cfg["suspension"])
    m = suspension.linear_matrices(cfg["suspension"])
    assert m["A"][3, 2] == pytest.approx(17756 / 285)          # k_s / m_s, Table I
    assert m["A"][1, 0] == pytest.approx(190125 / 40.8)        # k_us / m_us
    for name, M in (("A", A), ("B", B), ("G", G), ("C", C), ("D", D)):
        np.testing.assert_allclose(m[name], M, rtol=1e-14, atol=1e-14, err_msg=name)


def test_passive_quarter_car_modes_are_where_the_textbook_puts_them(cfg):
    # Body bounce near sqrt(k_s k_us / (k_s + k_us) / m_s), wheel hop near sqrt((k_s + k_us) / m_us).
    s = cfg["suspension"]
    w = np.sort(np.abs(np.linalg.eigvals(suspension.linear_matrices(s)["A"])))
    body = math.sqrt(s["k_s"] * s["k_us"] / (s["k_s"] + s["k_us"]) / s["m_s"])
    hop = math.sqrt((s["k_s"] + s["k_us"]) / s["m_us"])
    assert abs(w[0] - body) / body < 0.05
    assert abs(w[-1] - hop) / hop < 0.05


def test_actuator_force_rate_is_eq4_with_table1_numbers(cfg):
    a = cfg["actuator"]
    k1 = 0.7 * 0.0011 ** 2 / 1.16e-4          # k_as A_p^2 / V
    k3 = 0.0011 * 0.0012 / (math.sqrt(2) * 1.16e-4)
    beta, v, F, x_sp = 4.4e7, 0.1, 2000.0, 2e-4
    expected = beta * (k1 * v + k3 * x_sp * math.sqrt(6894757.0 - F / 0.0011))
    got = float(actuator.force_rate(a, beta, v, F, x_sp))
    assert got == pytest.approx(expected, rel=1e-12)
    # Negative spool: the drop is P_s + F / A_p (flow from the other chamber).
    expected_neg = beta * (k1 * v - k3 * x_sp * math.sqrt(6894757.0 + F / 0.0011))
    assert float(actuator.force_rate(a, beta, v, F, -x_sp)) == pytest.approx(expected_neg, rel=1e-12)


def test_actuator_never_nan_beyond_stall(cfg):
    a = cfg["actuator"]
    stall = a["A_p"] * a["P_s"]
    for F in (stall * 1.5, stall * 10):
        r = float(actuator.force_rate(a, a["beta"], 0.0, F, 1e-3))
        assert math.isfinite(r) and r == 0.0     # no flow once the drop is <= 0


def test_command_filter_unit_dc_gain_and_exact_zoh():
    a_f, T = 62.0, 2e-4
    x = 0.0
    for _ in range(20000):
        x = float(command_filter.zoh_step(a_f, T, x, 1000.0))
    assert x == pytest.approx(1000.0, rel=1e-9)
    # One step against the analytic solution of x' = a_f (F_d - x).
    x1 = float(command_filter.zoh_step(a_f, T, 100.0, 500.0))
    assert x1 == pytest.approx(500.0 + (100.0 - 500.0) * math.exp(-a_f * T), rel=1e-14)
    F_df, dF_df = command_filter.outputs(a_f, T, 100.0, 500.0)
    assert float(dF_df) * T == pytest.approx(x1 - 100.0, rel=1e-12)
    assert float(dF_df) == pytest.approx(a_f * 400.0, rel=a_f * T)   # -> a_f (F_d - x) as T -> 0


@pytest.mark.parametrize("lo,hi,delta", [(0.9, 1.1, 0.05), (0.1, 2.0, 0.05), (0.02, 0.5, 0.3)])
def test_smooth_projection_properties(lo, hi, delta):
    th = ca.SX.sym("th")
    f = ca.Function("pi", [th], [projection.pi_smooth(th, lo, hi, delta)])
    df = ca.Function("dpi", [th], [ca.jacobian(projection.pi_smooth(th, lo, hi, delta), th)])
    xs = np.linspace(lo - 10, hi + 10, 4001)
    ys = np.array([float(f(x)) for x in xs])
    inside = (xs >= lo) & (xs <= hi)
    np.testing.assert_array_equal(ys[inside], xs[inside])          # identity on the bounds
    assert np.all(np.diff(ys) >= 0)                                 # non-decreasing
    assert ys.min() > 0 and ys.min() > lo - delta - 1e-12 and ys.max() < hi + delta + 1e-12
    for x0 in (lo, hi):                                             # C1 at the junctions
        assert float(df(x0 - 1e-9)) == pytest.approx(1.0, abs=1e-6)
        assert float(df(x0 + 1e-9)) == pytest.approx(1.0, abs=1e-6)


def test_mu_saturation_and_phi():
    assert float(projection.mu(0.5, 0.9, 1.1)) == pytest.approx(0.4)
    assert float(projection.mu(1.0, 0.9, 1.1)) == 0.0
    assert float(projection.mu(1.5, 0.9, 1.1)) == pytest.approx(-0.4)
    assert float(projection.saturate(3.0, 2.0)) == 2.0
    assert float(projection.saturate(-3.0, 2.0)) == -2.0
    assert float(projection.saturate(1.5, 2.0)) == 1.5
    assert float(projection.phi(1.0, 2.0)) == 1.0
    assert float(projection.phi(-8.0, 2.0)) == 0.25
    assert float(projection.phi(0.0, 2.0)) == 1.0
    # Theta(x) = phi(x) x: saturation keeps the direction.
    for x in (-9.0, -1.0, 0.5, 7.0):
        assert float(projection.saturate(x, 2.0)) == pytest.approx(float(projection.phi(x, 2.0)) * x)
