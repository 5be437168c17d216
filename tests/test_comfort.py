"""ISO 2631-1 comfort weightings (codegen.comfort) and the car's roads (codegen.exogenous)."""
import math

import numpy as np
import pytest
from scipy import signal

from codegen import comfort, exogenous

# ISO 2631-1:1997 Table 3, Wk (x 1000, three digits) at its one-third-octave frequencies
WK_TABLE3 = {0.5: 418, 1.0: 482, 2.0: 531, 4.0: 967, 8.0: 1036, 16.0: 768, 31.5: 405, 63.0: 186}
# ISO 8041's reference values at 100 rad/s (15.915 Hz)
AT_100_RAD_S = {"Wk": 0.7718, "We": 0.06287}


@pytest.mark.parametrize("f,want", sorted(WK_TABLE3.items()))
def test_wk_is_the_standards_table(f, want):
    """At the nominal frequencies, within one unit of the table's third digit."""
    assert abs(1000 * float(comfort.gain("Wk", f)) - want) <= 1.0


@pytest.mark.parametrize("name", ["Wk", "We"])
def test_reference_value_at_100_rad_s(name):
    assert float(comfort.gain(name, 100 / (2 * math.pi))) == pytest.approx(AT_100_RAD_S[name], abs=5e-5)


def test_we_is_band_limiting_times_the_1_hz_transition():
    """We has no upward step: its a-v transition (1 + s/w) / (1 + s/(0.63 w) + (s/w)^2)
    at w = 2 pi 1 Hz, within the 0.4-100 Hz band limitation."""
    f = np.array([0.8, 1.0, 2.0, 5.0, 10.0])
    s = 2j * np.pi * f
    w = 2 * np.pi
    band = np.abs(comfort.gain("Wk", f) / np.abs(
        (1 + s / (2 * np.pi * 12.5)) / (1 + s / (0.63 * 2 * np.pi * 12.5) + (s / (2 * np.pi * 12.5)) ** 2)
        * (s ** 2 + s * 2 * np.pi * 2.37 / 0.91 + (2 * np.pi * 2.37) ** 2)
        / (s ** 2 + s * 2 * np.pi * 3.35 / 0.91 + (2 * np.pi * 3.35) ** 2)))
    transition = np.abs((1 + s / w) / (1 + s / (0.63 * w) + (s / w) ** 2))
    np.testing.assert_allclose(comfort.gain("We", f), band * transition, rtol=1e-12)


@pytest.mark.parametrize("name", ["Wk", "We"])
def test_the_sampled_weighting_follows_the_analog_one(name):
    T = 2e-4
    f = np.array([0.5, 1.0, 4.0, 16.0, 80.0])
    _, h = signal.sosfreqz(comfort.sos(name, T), worN=f, fs=1 / T)
    # warping shifts f by ~(pi f T)^2 / 3; the gain moves by that times its log-log
    # slope (at most 3 here, above the 100 Hz low pass): (pi f T)^2 bounds it
    bound = (np.pi * f * T) ** 2 + 1e-9
    np.testing.assert_array_less(np.abs(np.abs(h) / comfort.gain(name, f) - 1), bound)


def test_chunks_give_the_whole_record():
    x = np.random.default_rng(0).standard_normal(10007)
    w = comfort.Weighted("Wk", 1e-3, skip=500)
    for a in range(0, len(x), 999):
        w.add(x[a:a + 999])
    assert w.rms() == pytest.approx(comfort.weighted_rms("Wk", x, 1e-3, skip=500), rel=1e-12)


def test_a_4_hz_sine_weighted():
    T = 1e-3
    t = np.arange(int(20 / T)) * T
    a = comfort.weighted_rms("Wk", np.sin(2 * np.pi * 4 * t), T, skip=int(5 / T))
    assert a == pytest.approx(0.967 / math.sqrt(2), rel=2e-3)


def test_total_value_uses_the_seat_factors():
    assert comfort.total_value({"z": 0.3, "roll": 0.2, "pitch": 0.1}) == pytest.approx(
        math.sqrt(0.3 ** 2 + (0.63 * 0.2) ** 2 + (0.4 * 0.1) ** 2))


# --- roads under four wheels ----------------------------------------------------------------
def test_rear_wheels_run_on_the_front_wheels_track_later():
    T, L, V = 1e-3, 2.7, 20.0            # L / V = 135 samples exactly
    r = exogenous.car_roads(30.0, T, "C", V, L, 0.3, seed=2)
    d = round(L / V / T)
    for front, rear in (("fl", "rl"), ("fr", "rr")):
        np.testing.assert_allclose(r[rear][d:], r[front][:-d], atol=1e-12 * np.max(np.abs(r[front])))
    np.testing.assert_array_equal(r["fl"], exogenous.iso8608_velocity(30.0, T, "C", V, seed=2))


@pytest.mark.parametrize("c", [0.0, 0.6, 1.0])
def test_left_right_coherence(c):
    r = exogenous.car_roads(200.0, 2e-3, "C", 20.0, 2.7, c, seed=3)
    rho = np.corrcoef(r["fl"], r["fr"])[0, 1]
    assert rho == pytest.approx(c, abs=0.03)
    level = exogenous.iso8608_velocity_psd("C", 20.0)
    band = (0.011 * 20.0, 2.83 * 20.0)
    # each track carries the class's power in its band (variance = level x bandwidth)
    for k in ("fl", "fr"):
        assert np.var(r[k]) == pytest.approx(level * (band[1] - band[0]), rel=0.05)


def test_coherence_outside_0_1_is_refused():
    with pytest.raises(ValueError, match="coherence"):
        exogenous.car_roads(1.0, 1e-3, coherence=1.5)
