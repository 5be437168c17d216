"""Main loop (Section 3.1, 4.2): LQ / LQG design, baselines, full systems in C.

Checked against facts that do not come from the code under test: Table I by
hand, the Riccati equations themselves, optimality against another gain, the
paper's printed L and damping ratio, an independent discretisation routine.
"""
import math

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

from codegen import binding, cli, config, linear, spec, verify
from codegen.mainloop import DesignError, baselines, kalman, lq
from codegen.models import suspension
from conftest import quarter_car_by_hand

FULL = [s.name for s in spec.FULL_SYSTEMS]

K_PAPER = np.array([[7.074e4, -1.192e3, 4.876e3, 4.854e4]])
L_PAPER = np.array([[0.115, 2.22, 0.267], [-8.36, 2.79, 29.6], [1.9, 4.55e-4, 0.59],
                    [2.29, -1.58, 1.96]])


def by_hand(p):
    A, B, _, C, D = quarter_car_by_hand(p)
    return A, B, C, D


@pytest.fixture(scope="module")
def lin(cfg):
    return suspension.linear_matrices(cfg["suspension"])


def test_published_gain_gives_a_stable_closed_loop(cfg):
    A, B, _, _ = by_hand(cfg["suspension"])
    assert np.all(np.linalg.eigvals(A - B @ K_PAPER).real < 0)
    np.testing.assert_array_equal(lq.design(cfg)["K_published"], K_PAPER)   # the default, as printed
    assert lq.design(cfg)["choice"] == "published"


def test_cost_matrices_reproduce_the_integrand_of_eq_5(cfg, lin):
    p = cfg["suspension"]
    r1, r2, r3 = 0.7, 1e-6, 1.3e-12
    Q, R, N = lq.cost_matrices(lin, r1, r2, r3)
    rng = np.random.default_rng(0)
    for _ in range(5):
        X, F = rng.normal(size=4) * [1e-2, 0.3, 1e-2, 0.3], rng.normal() * 500
        acc_c = (p["k_s"] * X[2] + p["c_s"] * (X[1] - X[3]) + F) / p["m_s"]      # Eq. (1)
        J = X[0] ** 2 + r1 * X[2] ** 2 + r2 * acc_c ** 2 + r3 * F ** 2
        assert X @ Q @ X + 2 * X @ N[:, 0] * F + R[0, 0] * F ** 2 == pytest.approx(J, rel=1e-12)
    assert np.any(N != 0)                    # the cross term is there


def test_lq_solution_satisfies_the_riccati_equation(cfg):
    d = lq.design(cfg)
    A, B, Q, R, N, P, K = d["A"], d["B"], d["Q"], d["R"], d["N"], d["computed"].P, d["computed"].K
    res = A.T @ P + P @ A - (P @ B + N) @ np.linalg.solve(R, B.T @ P + N.T) + Q
    assert np.max(np.abs(res)) <= 1e-9 * np.max(np.abs(A.T @ P))
    np.testing.assert_allclose(P, P.T, rtol=1e-12, atol=0)
    assert np.min(np.linalg.eigvalsh((P + P.T) / 2)) > 0
    np.testing.assert_allclose(K, np.linalg.solve(R, B.T @ P + N.T), rtol=1e-12)
    assert np.all(d["computed"].poles.real < 0)


def test_lq_gain_is_optimal_against_the_published_one(cfg):
    """J(K) = X0' P_K X0 with A_K' P_K + P_K A_K + M_K = 0: the computed K costs no more."""
    d = lq.design(cfg)
    m = cfg["mainloop"]
    lin = suspension.linear_matrices(cfg["suspension"])
    for K in (K_PAPER, 0.5 * d["computed"].K):
        AK = d["A"] - d["B"] @ K
        PK = scipy.linalg.solve_continuous_lyapunov(AK.T, -lq.cost_rate(K, lin, m["r1"], m["r2"], m["r3"]))
        assert np.min(np.linalg.eigvalsh(PK - d["computed"].P)) > -1e-9 * np.max(np.abs(PK))


def test_heavy_force_weight_approaches_the_passive_suspension(cfg, lin):
    Q, R, N = lq.cost_matrices(lin, 0.0, 1e-6, 1e3)
    g = lq.gain(lin["A"], lin["B"], Q, R, N)
    assert np.max(np.abs(g.K)) < 1e-6                  # N per state unit: nothing
    np.testing.assert_allclose(np.sort_complex(g.poles), np.sort_complex(np.linalg.eigvals(lin["A"])),
                               rtol=1e-6)
    # and its response to the road is the rig's passive one (zeta = the rig's own)
    f = np.logspace(-1, 1.5, 30)
    active = baselines.lq_ideal(cfg, g.K, math.inf).frequency_response(f)
    rig = baselines.passive(cfg, baselines.damping_ratio(cfg["suspension"])).frequency_response(f)
    for o in ("acc_c", "tyre", "stroke"):
        np.testing.assert_allclose(np.abs(active[o]), np.abs(rig[o]), rtol=1e-5)


def test_designs_agree_with_python_control(cfg):
    """python-control's lqr / lqe (its own Riccati path, in the test extra only) as an
    independent cross-check of lq.gain (with the cross term N) and kalman.gain (G = I)."""
    import control
    d, k, m = lq.design(cfg), kalman.design(cfg), cfg["mainloop"]
    K, _, _ = control.lqr(d["A"], d["B"], d["Q"], d["R"], d["N"])
    np.testing.assert_allclose(d["computed"].K, K, rtol=1e-8)
    L, _, _ = control.lqe(k["A"], np.eye(4), k["C"], np.array(m["Q"]), np.array(m["R"]))
    np.testing.assert_allclose(k["computed"].L, L, rtol=1e-8)


def test_kalman_gain_reproduces_the_papers_L_and_is_stable(cfg):
    k = kalman.design(cfg)
    # the paper prints three significant digits
    np.testing.assert_allclose(k["computed"].L, L_PAPER, rtol=6e-3)
    A, C = k["A"], k["C"]
    for L in (k["computed"].L, L_PAPER):
        assert np.all(np.linalg.eigvals(A - L @ C).real < 0)
    P, Q, R = k["computed"].P, np.array(cfg["mainloop"]["Q"]), np.array(cfg["mainloop"]["R"])
    res = A @ P + P @ A.T - P @ C.T @ np.linalg.solve(R, C @ P) + Q
    assert np.max(np.abs(res)) <= 1e-9 * np.max(np.abs(A @ P))


def test_sampled_observer_matches_an_independent_zoh(cfg):
    k = kalman.design(cfg)
    lin = suspension.linear_matrices(cfg["suspension"])
    A, B, C, D, L, T = lin["A"], lin["B"], lin["C"], lin["D"], k["L"], cfg["sample"]["T"]
    Ad, Bd, *_ = scipy.signal.cont2discrete((A - L @ C, np.hstack([B - L @ D, L]), np.eye(4),
                                             np.zeros((4, 4))), T, method="zoh")
    s = k["sampled"]
    np.testing.assert_allclose(s.Phi, Ad, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(np.hstack([s.Gam_F, s.L_d]), Bd, rtol=1e-10, atol=1e-16)
    # each continuous pole lambda maps to exp(lambda T): inside the unit circle
    z = np.sort_complex(np.linalg.eigvals(s.Phi))
    np.testing.assert_allclose(z, np.sort_complex(np.exp(np.linalg.eigvals(A - L @ C) * T)), rtol=1e-9)
    assert np.all(np.abs(z) < 1)


def test_passive_baseline_has_35_percent_damping(cfg):
    p = cfg["suspension"]
    assert baselines.damping_ratio(p) == pytest.approx(0.12, abs=0.005)    # the paper's "12 %"
    c_s = baselines.passive_c_s(p, 0.35)
    assert c_s / (2 * math.sqrt(17756 * 285)) == pytest.approx(0.35, rel=1e-12)
    assert np.all(baselines.passive(cfg).poles().real < 0)


def test_ideal_force_loop_is_first_order_10_hz(cfg):
    f_c = cfg["mainloop"]["f_ideal"]
    assert abs(linear.first_order(10.0, f_c)[()]) == pytest.approx(1 / math.sqrt(2), rel=1e-12)
    assert abs(linear.first_order(0.0, f_c)[()]) == pytest.approx(1.0)
    # its sampled response is the exact ZOH of w / (s + w): a unit step reaches 1 - exp(-w k T)
    T = 1e-3
    x = linear.first_order_response(np.ones(50), T, f_c)
    k = np.arange(50)
    np.testing.assert_allclose(x, 1 - np.exp(-2 * np.pi * f_c * k * T), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(linear.first_order_response(np.ones(50), T, f_c, delay=False), x[1:].tolist()
                               + [1 - math.exp(-2 * math.pi * f_c * 50 * T)], rtol=1e-12)


def test_lq_ideal_baseline_matches_its_closed_loop(cfg):
    """The one LQ-ideal system: its poles are those of the quarter car under F' = w (-K X - F),
    and at infinite bandwidth those of A - B K."""
    d = lq.design(cfg)
    A, B, K = d["A"], d["B"], d["K"]
    np.testing.assert_allclose(np.sort_complex(baselines.lq_ideal(cfg, K, math.inf).poles()),
                               np.sort_complex(np.linalg.eigvals(A - B @ K)), rtol=1e-12)
    w = 2 * np.pi * cfg["mainloop"]["f_ideal"]
    s = baselines.lq_ideal(cfg, K)
    # F = w / (s + w) F_d with F_d = -K X: at any s, F = -K X w / (s + w) on the same state
    f = 3.0
    H = s.frequency_response([f])
    X = np.linalg.solve(2j * np.pi * f * np.eye(5) - s.A, s.B)[:, 0]
    assert H["F"][0] == pytest.approx((-K @ X[:4])[0] * w / (2j * np.pi * f + w), rel=1e-9)


def test_lq_gain_rejects_an_unstabilisable_pair():
    A = np.diag([1.0, -1.0])          # the unstable mode is not driven by B
    B = np.array([[0.0], [1.0]])
    with pytest.raises(DesignError, match=r"\(A, B\).*not stabilisable"):
        lq.gain(A, B, np.eye(2), np.eye(1))


# --- bad input through the command line: exit 2, the matrix named -----------------------

ZERO4 = "[[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]"
BAD = {
    "kalman R not PD": ("[mainloop]\nR = [[1.2e-4, 0.0, 0.0], [0.0, -0.2, 0.0], [0.0, 0.0, 0.02]]\n",
                        r"Kalman R .*not positive definite"),
    "LQ R not PD": ("[mainloop]\nr2 = 0.0\nr3 = 0.0\n", r"LQ R .*not positive definite"),
    "Q not symmetric": ("[mainloop]\nQ = [[1.0, 3.0, 0.0, 0.0], [2.0, 18.0, 0.0, 0.0], "
                        "[0.0, 0.0, 0.01, 0.0], [0.0, 0.0, 0.0, 0.5]]\n", r"Kalman Q .*not symmetric"),
    "Q not PSD": ("[mainloop]\nQ = [[1.0, 2.0, 0.0, 0.0], [2.0, 1.0, 0.0, 0.0], "
                  "[0.0, 0.0, 0.01, 0.0], [0.0, 0.0, 0.0, 0.5]]\n", r"Kalman Q .*not positive semidefinite"),
    "LQ weight negative": ("[mainloop]\nr1 = -1.0\n", r"LQ weights .*not positive semidefinite"),
    "noise misses undamped modes": ("[suspension]\nc_s = 0.0\nc_us = 0.0\n[mainloop]\nQ = " + ZERO4 + "\n",
                                    r"Kalman pair \(A, G Q\^1/2\).*imaginary axis"),
    "K wrong length": ("[mainloop]\nK = [1.0, 2.0]\n", r"mainloop.K: must be an array of 4 numbers"),
    "unknown gain choice": ('[mainloop]\ngain = "optimal"\n', r"mainloop.gain: must be one of"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_design_input_exits_2_naming_the_matrix(tmp_path, capsys, case):
    text, message = BAD[case]
    f = tmp_path / "bad.toml"
    f.write_text(text)
    assert cli.main(["design", "--config", str(f)]) == 2
    err = capsys.readouterr().err
    assert __import__("re").search(message, err), err


def test_bad_design_input_also_stops_a_build(tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text(BAD["Q not symmetric"][0])
    assert cli.main(["build", "--config", str(f), "--out", str(tmp_path / "out")]) == 2
    assert not (tmp_path / "out").exists()


def test_design_command_prints_both_gains(capsys):
    assert cli.main(["design"]) == 0
    out = capsys.readouterr().out
    assert "K published  [ 7.074e+04, -1192,  4876,  4.854e+04]" in out
    assert "c_s = 1574.68" in out


def test_design_json(capsys):
    import json
    assert cli.main(["design", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["lq"]["K_published"] == K_PAPER.ravel().tolist()
    assert r["lq"]["stable_published"] and r["lq"]["stable_computed"]
    assert np.array(r["kalman"]["L_discrete"]).shape == (4, 3)


def test_config_arrays_and_choices(tmp_path):
    c = config.load_dict({"mainloop": {"K": [1, 2, 3, 4], "gain": "computed"}})
    assert c["mainloop"]["K"] == [1.0, 2.0, 3.0, 4.0]
    with pytest.raises(config.ConfigError, match=r"mainloop.Q\[1\]"):
        config.load_dict({"mainloop": {"Q": [[1.0, 0, 0, 0], [0, 1.0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]]}})
    with pytest.raises(config.ConfigError, match=r"mainloop.L\[0\]\[1\]: must be a number"):
        config.load_dict({"mainloop": {"L": [[0.1, "x", 0.2], [0, 0, 0], [0, 0, 0], [0, 0, 0]]}})


# --- the full systems in generated C ---------------------------------------------------

@pytest.mark.parametrize("name", FULL)
def test_full_system_C_matches_casadi_in_closed_loop(ext, name):
    rep = verify.verify_loop(ext, name, duration=1.0)
    assert rep.ok, verify.format_report(rep)
    assert rep.worst_rel <= 1e-12


def test_every_full_system_is_generated_and_verified(model):
    names = [c.name for c in model.controllers]
    assert set(FULL) <= set(names)
    assert {L.controller.name for L in model.loops} == set(names)


@pytest.mark.parametrize("name", FULL)
def test_full_system_interface(model, name):
    b, s = model.block(name), spec.get(name)
    assert b.spec is s
    inputs = b.names("inputs")
    assert inputs[:5] == ["stroke", "acc_w", "acc_c", "F", "v_rel"]
    assert (inputs[-1] == "F_p") == (s.sensors == 2)        # the fluid force, two sensors
    inputs = [n for n in inputs if n != "F_p"]
    assert (inputs[5:] == ["X1", "X2", "X3", "X4"]) == (s.main == "lq")
    assert all(f"K{i}" in b.names("params") for i in range(1, 5))
    if s.main == "lqg":
        assert [n for n in b.names("state") if n.startswith("X_hat")] == [f"X_hat{i}" for i in range(1, 5)]
        assert {"Ld11", "Ld43", "Phi44", "GF4"} <= set(b.names("params"))
    assert {"x_sp", "i_sv", "F_d", "fault"} <= set(b.names("outputs"))


def test_lq_desired_force_is_minus_K_X(ext, cfg):
    c = binding.Controller(ext, "lq_arc")
    X = np.array([1e-3, 0.05, -2e-3, 0.02])
    y = c.step(np.concatenate([[X[2], 0.0, 0.0, 0.0, 0.0], X]))
    assert y[c.output_names.index("F_d")] == pytest.approx(float((-K_PAPER @ X)[0]), rel=1e-12)
    c.params["K1"] = 0.0
    c.reset()
    y = c.step(np.concatenate([[X[2], 0.0, 0.0, 0.0, 0.0], X]))
    assert y[c.output_names.index("F_d")] == pytest.approx(float(-K_PAPER[0, 1:] @ X[1:]), rel=1e-12)


def test_lqg_observer_converges_on_the_linear_model(ext, cfg):
    """Fed with measurements of the linear model of Eq. (3) (sampled exactly, F known),
    the generated observer's estimate converges to the true state from X_hat = 0."""
    c = binding.Controller(ext, "lqg_pd")
    lin = suspension.linear_matrices(cfg["suspension"])
    T, n = cfg["sample"]["T"], 60000                       # 12 s: the slowest pole is -0.8 /s
    Ad, Bd, *_ = scipy.signal.cont2discrete((lin["A"], lin["B"], lin["C"], lin["D"]), T, method="zoh")
    F = 300 * np.sin(2 * np.pi * 3 * np.arange(n) * T)
    x = np.zeros((n, 4))
    x[0] = [2e-3, -0.1, 5e-3, 0.05]
    for k in range(n - 1):
        x[k + 1] = Ad @ x[k] + Bd[:, 0] * F[k]
    Y = x @ lin["C"].T + np.outer(F, lin["D"][:, 0])
    out = c.run(np.column_stack([Y, F, x[:, 1] - x[:, 3]]))
    x_hat = out[:, [c.output_names.index(f"X_hat{i}") for i in range(1, 5)]]
    err0 = np.abs(x_hat[0] - x[0])
    err = np.max(np.abs(x_hat[-5000:] - x[-5000:]), axis=0)
    scale = np.max(np.abs(x[-5000:]), axis=0)
    assert np.all(err < 0.02 * np.maximum(scale, err0)), (err, scale, err0)


@pytest.mark.parametrize("name", FULL)
def test_bad_measurement_zeroes_the_spool(ext, name):
    # Other inputs at nonzero values after one good sample: the law's x_sp is then
    # not 0 (checked on the sanitised row), so x_sp = 0 below is the fault rule
    # (all-zero inputs gave x_sp = 0 with the rule removed, too).
    c = binding.Controller(ext, name)
    n_in = len(c.input_names)
    typical = np.array([(0.01 if i % 2 else -0.02) * (100.0 if n == "F" else 1.0)
                        for i, n in enumerate(c.input_names)])
    x_sp = c.output_names.index("x_sp")
    for i in range(n_in):
        c.reset()
        c.step(typical)
        u = typical.copy()
        u[i] = 0.0
        assert c.step(u)[x_sp] != 0.0
        c.reset()
        c.step(typical)
        u[i] = np.nan
        y = c.step(u)
        assert y[x_sp] == 0.0
        assert int(y[c.output_names.index("fault")]) == 2 ** i


def test_pd_force_loop_law(ext, cfg):
    """x_sp = kp e + kd D with D the backward-Euler s / (tau_d s + 1) of e; 0 on the first step."""
    c = binding.Controller(ext, "lq_pd", params={"kp": 2e-7, "kd": 1e-10, "tau_d": 0.0})
    T = cfg["sample"]["T"]
    X = np.zeros(4)
    x_sp = c.output_names.index("x_sp")
    e = []
    for F in (100.0, 40.0, 10.0):
        e.append(0.0 - F)           # F_d = -K X = 0
        y = c.step(np.concatenate([[0.0, 0.0, 0.0, F, 0.0], X]))
        de = 0.0 if len(e) == 1 else (e[-1] - e[-2]) / T
        assert y[x_sp] == pytest.approx(2e-7 * e[-1] + 1e-10 * de, rel=1e-12)
