"""The rig's own values and its features ([rig] of defaults.toml, issue 23).

- every new key at its default gives the rig of before, bit for bit (a trajectory
  recorded on the code before the keys existed);
- a [rig] change leaves every controller's generated C as it was;
- the transport delay delays by exactly the stated time, the second-order valve's step
  response is its analytic one, the Coulomb friction is the stated smoothed sign;
- every new key is checked like the others.
"""
from pathlib import Path

import math

import numpy as np
import pytest

from codegen import config, generate, systems
from codegen.config import ConfigError

DATA = Path(__file__).parent / "data"

# tests/data/rig_reference.npy: trajectory(config.load()) below, recorded on the code at
# 2af3013 (before [rig] had tau, K_xd, ..., delay, valve_wn, F_c).
EXPLICIT_DEFAULTS = {"tau": 0.0046, "K_xd": 0.0012, "A_p": 0.0011, "V": 1.16e-4, "P_s": 6894757.0,
                     "k_as": 0.7, "k_p": 0.0, "valve_wn": 0.0, "valve_zeta": 0.7, "delay": 0.0,
                     "F_c": 0.0, "F_c_width": 0.01}


def _run(P, params, n, cmd, road=None, d=None):
    """The rig block stepped n samples (CasADi); rows: next state, then the outputs."""
    road = np.zeros(n) if road is None else road
    d = np.zeros(n) if d is None else d
    pv = [params[k] for k in P.names("params")]
    x = [0.0] * len(P.names("state"))
    out = np.empty((n, len(x) + len(P.names("outputs"))))
    for k in range(n):
        y = [float(v) for v in P.output(*pv, *x, cmd[k], road[k], d[k])]
        x = [float(v) for v in P.update(*pv, *x, cmd[k], road[k], d[k])]
        out[k] = x + y
    return out


def trajectory(cfg, n=1500, seed=23):
    """A random spool command (reaching the stroke limit), road and disturbance."""
    P = systems.plant_block(cfg)
    rng = np.random.default_rng(seed)
    cmd = np.clip(np.cumsum(rng.standard_normal(n)) * 4e-5, -1.5e-3, 1.5e-3)
    road = 0.3 * rng.standard_normal(n)
    d = 40.0 * rng.standard_normal(n)
    return _run(P, P.defaults(), n, cmd, road, d)


@pytest.mark.parametrize("rig", [{}, EXPLICIT_DEFAULTS], ids=["nominal", "explicit"])
def test_new_keys_at_their_defaults_give_the_rig_of_before_bit_for_bit(rig):
    ref = np.load(DATA / "rig_reference.npy")
    assert np.mean(np.abs(ref[:, 5]) >= 0.999e-3) > 0.1          # the record reaches the stroke limit
    assert trajectory(config.load_dict({"rig": rig})).tobytes() == ref.tobytes()


def _controller_files(cfg):
    files = generate.render_files(generate.build_model(cfg))
    rig_files = {f"{systems.plant_block(cfg).name}.c", f"{systems.plant_block(cfg).name}.h", "sim.c", "sim.h"}
    return {k: v for k, v in files.items() if k.endswith((".c", ".h")) and k not in rig_files
            and k != "example_main.c"}


def test_a_rig_change_leaves_every_controllers_c_as_it_was():
    base = _controller_files(config.load())
    other = _controller_files(config.load_dict({"rig": {
        "beta": 3.0e7, "k_f": 2000.0, "tau": 0.006, "K_xd": 0.0011, "A_p": 0.00105, "V": 1.2e-4,
        "P_s": 7.5e6, "k_as": 0.72, "k_p": 1e-13, "valve_wn": 50.0, "valve_zeta": 0.5,
        "delay": 0.001, "F_c": 80.0, "F_c_width": 0.02, "valve_lag": True}}))
    assert set(base) == set(other) and len(base) >= 22       # 11 controllers, .c and .h
    for name in base:
        assert base[name] == other[name], name         # byte for byte, the banner too


def _spool(cfg, n, cmd, params=None):
    P = systems.plant_block(cfg)
    log = _run(P, P.defaults() | (params or {}), n, cmd)
    return log[:, P.names("state").index("x_sp")], P


@pytest.mark.parametrize("delay_samples", [2.5, 3.0])
def test_the_delay_delays_by_exactly_the_stated_time(delay_samples):
    """A step of the spool command: x_sp(kT) = a (1 - exp(-(kT - D) / tau)) after D, 0
    before, at every sample (a delay off by one RK4 step, 50 us, would be off by about
    h / tau = 1 % of a)."""
    T = 2e-4
    D = delay_samples * T
    cfg = config.load_dict({"rig": {"delay": D}})
    n, a = 60, 2e-4
    x, P = _spool(cfg, n, np.full(n, a))
    assert "delay" in P.names("params")
    t = (np.arange(n) + 1) * T                       # x after sample k is x((k + 1) T)
    want = np.where(t > D, a * -np.expm1(-(t - D) / cfg["rig"]["tau"]), 0.0)
    np.testing.assert_allclose(x, want, rtol=0, atol=1e-9 * a)
    # without the delay the same rig is the undelayed response
    x0, _ = _spool(cfg, n, np.full(n, a), {"delay": 0.0})
    np.testing.assert_allclose(x0, a * -np.expm1(-t / cfg["rig"]["tau"]), rtol=0, atol=1e-9 * a)


def test_a_whole_sample_delay_is_the_undelayed_run_shifted_bit_for_bit():
    T = 2e-4
    cfg = config.load_dict({"rig": {"delay": 4 * T}})
    n = 300
    rng = np.random.default_rng(2)
    cmd = np.concatenate([np.zeros(5), np.cumsum(rng.standard_normal(n - 5)) * 3e-5])
    P = systems.plant_block(cfg)
    delayed = _run(P, P.defaults(), n, cmd)
    P0 = systems.plant_block(config.load())
    undelayed = _run(P0, P0.defaults(), n, cmd)
    k = len(systems.PLANT_STATE)           # the physical state (not the delay buffer)
    assert not delayed[:4, :k].any()
    assert delayed[4:, :k].tobytes() == undelayed[:-4, :k].tobytes()


@pytest.mark.parametrize("wn, zeta", [(50.0, 0.7), (30.0, 0.3), (80.0, 1.6)])
def test_second_order_valve_step_response_is_the_analytic_one(wn, zeta):
    cfg = config.load_dict({"rig": {"valve_wn": wn, "valve_zeta": zeta}})
    n, a = 400, 2e-4
    x, P = _spool(cfg, n, np.full(n, a))
    assert "v_sp" in P.names("state")
    t = (np.arange(n) + 1) * cfg["sample"]["T"]
    w = 2 * math.pi * wn
    if zeta < 1:
        wd = w * math.sqrt(1 - zeta ** 2)
        want = a * (1 - np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2) * np.sin(wd * t)))
    else:
        r = w * math.sqrt(zeta ** 2 - 1)
        p1, p2 = -zeta * w + r, -zeta * w - r
        want = a * (1 + (p2 * np.exp(p1 * t) - p1 * np.exp(p2 * t)) / (p1 - p2))
    np.testing.assert_allclose(x, want, rtol=0, atol=1e-7 * a)
    # valve_wn = 0 at run time: the first-order valve of the rig without the feature, bit for bit
    x1, _ = _spool(cfg, n, np.full(n, a), {"valve_wn": 0.0})
    x0, _ = _spool(config.load(), n, np.full(n, a))
    assert x1.tobytes() == x0.tobytes()


def test_coulomb_friction_is_the_smoothed_sign_in_the_load_cell():
    cfg = config.load_dict({"rig": {"F_c": 120.0, "F_c_width": 0.02}})
    P = systems.plant_block(cfg)
    p = P.defaults()
    x = dict.fromkeys(P.names("state"), 0.0) | {"v_w": 0.013, "v_c": -0.004, "F_a": 250.0}
    y = dict(zip(P.names("outputs"), (float(v) for v in P.output(*[p[k] for k in P.names("params")],
                                                                    *x.values(), 0.0, 0.0, 0.0))))
    v = 0.013 + 0.004
    assert y["F_m"] == pytest.approx(250.0 + 10000.0 * v + 120.0 * math.tanh(v / 0.02), rel=1e-14)
    y0 = dict(zip(P.names("outputs"), (float(e) for e in P.output(
        *[(p | {"F_c": 0.0})[k] for k in P.names("params")], *x.values(), 0.0, 0.0, 0.0))))
    assert y0["F_m"] == 250.0 + 10000.0 * v


def test_nominal_keys_follow_the_actuator_until_set():
    c = config.load_dict({"actuator": {"tau": 0.003}})
    assert c["rig"]["tau"] == 0.003                       # README's "faster valve": the rig's too
    c = config.override(c, {"actuator": {"tau": 0.005}})
    assert c["rig"]["tau"] == 0.005
    c = config.override(c, {"rig": {"tau": 0.006}})
    c = config.override(c, {"actuator": {"tau": 0.007}})
    assert (c["actuator"]["tau"], c["rig"]["tau"]) == (0.007, 0.006)
    assert config.override(c, {"rig": {"tau": "nominal"}})["rig"]["tau"] == 0.007
    shown = {r["key"]: r["value"] for s in config.toml_sections(config.load()) if s["name"] == "rig"
             for r in s["rows"]}
    assert shown["tau"] == '"nominal"' and shown["beta"] == "44000000.0"


@pytest.mark.parametrize("rig, key, rule", [
    ({"tau": "fast"}, "rig.tau", 'must be a number or "nominal"'),
    ({"tau": True}, "rig.tau", "must be a number"),
    ({"K_xd": -1.0}, "rig.K_xd", "must be > 0"),
    ({"P_s": 1e20}, "rig.P_s", "at most"),
    ({"k_p": -1e-12}, "rig.k_p", "must be >= 0"),
    ({"A_p": 1e-12}, "rig.A_p", "within a factor"),
    ({"delay": -1e-4}, "rig.delay", "must be >= 0"),
    ({"delay": 1.2e-4}, "rig.delay", "whole number of the rig's RK4 steps h = T / substeps = 5e-05 s"),
    ({"delay": 0.1}, "rig.delay", "at most 64 sample periods"),
    ({"valve_wn": -3.0}, "rig.valve_wn", "must be >= 0"),
    ({"valve_wn": 50.0, "valve_lag": False}, "rig.valve_wn", "needs rig.valve_lag = true"),
    ({"valve_zeta": 0.0}, "rig.valve_zeta", "must be > 0"),
    ({"valve_zeta": 20.0}, "rig.valve_zeta", "must lie in"),
    ({"F_c": -5.0}, "rig.F_c", "must be >= 0"),
    ({"F_c_width": 0.0}, "rig.F_c_width", "must be > 0"),
])
def test_bad_rig_values_are_refused_naming_the_key(rig, key, rule):
    with pytest.raises(ConfigError) as e:
        config.load_dict({"rig": rig})
    msg = str(e.value)
    assert msg.startswith(key + ":") and rule in msg and len(msg) <= 300 and "\n" not in msg


@pytest.mark.parametrize("rig, key", [({"valve_wn": 20000.0}, "rig.valve_wn"),
                                      ({"F_c": 2000.0, "F_c_width": 1e-4}, "rig.F_c_width")])
def test_a_feature_the_rk4_step_cannot_resolve_is_refused_with_the_step(rig, key):
    from codegen import sample_check
    with pytest.raises(ConfigError) as e:
        sample_check.check(config.load_dict({"rig": rig}))
    assert f"{key}: rig RK4 step h = T / substeps = 5e-05 s" in str(e.value)
