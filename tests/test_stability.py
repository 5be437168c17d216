"""The stability gate (codegen.mainloop.stability), loop by loop."""
import warnings

import numpy as np
import pytest

from codegen import config
from codegen.mainloop import stability

K = [7.074e4, -1.192e3, 4.876e3, 4.854e4]


def _cfg(**sections):
    return config.load_dict(sections)


def test_the_defaults_pass_silently():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        stability.gate(config.load())


def test_a_gain_stable_in_continuous_time_but_not_sampled_is_refused():
    k = list(K)
    k[3] *= 100                 # x_c' gain: continuous loop stable, sampled at T unstable
    cfg = _cfg(mainloop={"K": k})
    d = stability.lq.design(cfg)
    assert np.max(np.linalg.eigvals(d["A"] - d["B"] @ d["K"]).real) < 0
    with pytest.raises(config.ConfigError, match=r"^mainloop.K: .* sampled at T = 0.0002 s is unstable"):
        stability.gate(cfg)


def test_an_unstable_continuous_gain_is_refused_with_its_pole():
    k = list(K)
    k[3] = -k[3]
    with pytest.raises(config.ConfigError, match=r"^mainloop.K: .*pole eig\(A - B K\) at 127.266"):
        stability.gate(_cfg(mainloop={"K": k}))


def test_an_unstable_published_observer_is_refused():
    L = [[0.115, 2.22, 0.267], [-8.36, 2.79, 29.6], [1.9, 4.55e-4, -50.59], [2.29, -1.58, 1.96]]
    with pytest.raises(config.ConfigError, match=r"^mainloop.L: .*A - L C at 3106"):
        stability.gate(_cfg(mainloop={"observer": "published", "L": L}))


def test_published_numbers_on_another_rig_are_warned_about():
    with pytest.warns(stability.StabilityWarning, match=r"mainloop.gain: .*suspension.m_s"):
        stability.gate(_cfg(suspension={"m_s": 300.0}))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        stability.gate(_cfg(suspension={"m_s": 300.0}, mainloop={"gain": "computed"}))
