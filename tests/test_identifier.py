"""The MARC identifier on the model it is designed for: it converges to the truth.

Ideal rig (no valve lag, no friction, no noise), a true bulk modulus 30 % above
the nominal one (theta_1 = 1.3), a rich force command; the estimate must approach
1.3 from below and from above.  With Appendix A.2's eps read in N^2/s (the
default) the robust gain keeps the regressor Omega small and convergence is slow;
read in kN^2/s it converges within the minute (docs/gaps.md).
"""
import numpy as np
import pytest
from scipy.signal import lfilter

from codegen import binding

THETA_TRUE = 1.3


def _estimate(ext, theta_hat0, eps_scale, duration=60.0, seed=0):
    sim = binding.ClosedLoop(ext, "marc")
    c, p = sim.controller.params, sim.plant.params
    c["theta_hat0"], c["k_f_hat0"], c["gamma_2"] = theta_hat0, 0.0, 0.0
    c["eps11"], c["eps12"] = c["eps11"] * eps_scale, c["eps12"] * eps_scale
    p["valve_lag"], p["k_f"], p["beta"] = 0.0, 0.0, THETA_TRUE * c["beta"]
    sim.reset()
    T = c["T"]
    n = int(duration / T)
    a = np.exp(-2 * np.pi * 10 * T)          # white noise through a 10 Hz low-pass
    E = np.zeros((n, len(sim.exo_names)))
    E[:, sim.exo_names.index("F_d")] = lfilter([1 - a], [1, -a], np.random.default_rng(seed).standard_normal(n)) * 3000
    log = sim.run(E)
    return log[:, sim.log_names.index("ctrl.theta_hat")]


@pytest.mark.parametrize("theta_hat0", [0.5, 1.8])
def test_marc_converges_to_the_true_parameter(ext, theta_hat0):
    th = _estimate(ext, theta_hat0, eps_scale=1e6)
    assert abs(th[-1] - THETA_TRUE) < 0.05 * THETA_TRUE
    # and it got there monotonically on average: the last quarter is closer than the first
    n = th.size
    assert abs(np.mean(th[-n // 4:]) - THETA_TRUE) < abs(np.mean(th[: n // 4]) - THETA_TRUE)


@pytest.mark.parametrize("theta_hat0", [0.5, 1.8])
def test_marc_moves_toward_the_truth_with_the_default_eps(ext, theta_hat0):
    th = _estimate(ext, theta_hat0, eps_scale=1.0)
    assert abs(th[-1] - THETA_TRUE) < 0.8 * abs(theta_hat0 - THETA_TRUE)


def test_two_sensor_marc_identifies_the_rig_friction(ext):
    """With the law on the fluid force and e_1 on the load cell (marc_pf), Eq. (19)-(23)
    hold as printed: k_f_hat converges to the rig's k_f, valve lag and noise included."""
    sim = binding.ClosedLoop(ext, "marc_pf")
    sim.reset()
    T = sim.controller.params["T"]
    n = int(20.0 / T)
    rng = np.random.default_rng(2)
    a = np.exp(-2 * np.pi * 10 * T)
    E = np.zeros((n, len(sim.exo_names)))
    col = sim.exo_names.index
    E[:, col("F_d")] = lfilter([1 - a], [1, -a], rng.standard_normal(n)) * 3000
    E[:, col("xr_dot")] = lfilter([1 - a], [1, -a], rng.standard_normal(n)) * 0.8
    for name, std in (("n_F", 5.0), ("n_Fm", 5.0), ("n_v", 1e-3)):
        E[:, col(name)] = std * rng.standard_normal(n)
    log = sim.run(E)
    k_f = sim.plant.params["k_f"]
    k_f_hat = log[:, sim.log_names.index("ctrl.k_f_hat")]
    assert k_f_hat[0] == sim.controller.params["k_f_hat0"] != k_f
    assert abs(k_f_hat[-1] - k_f) < 0.05 * k_f
