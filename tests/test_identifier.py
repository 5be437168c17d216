"""The MARC identifier on the model it is designed for: it converges to the truth.

Ideal rig (no valve lag, no friction, no noise), a true bulk modulus 30 % above
the nominal one (theta_1 = 1.3), a rich force command; the estimate must approach
1.3 from below and from above.  With Appendix A.2's eps read in N^2/s (the
default) the robust gain keeps the regressor Omega small and convergence is slow;
read in kN^2/s it converges within the minute (README, "Gaps in the paper").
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
