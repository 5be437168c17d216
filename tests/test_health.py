"""Loop health (metrics.HealthMeter, the rule every verdict carries) and the ISO 2631-1
Wk weighting (metrics.wk_*, the ride index beside the plain RMS)."""
import math

import numpy as np
import pytest
from scipy import signal

from codegen import comfort
from codegen import exogenous as signals
from codegen.experiments import claims, estimation, metrics
from codegen.exogenous import disturbance, noise
from codegen.experiments.rig import Rig

# ISO 2631-1:1997 Table 3, principal weighting Wk (vertical, z axis), factors x 1000 at
# the one-third-octave nominal frequencies (Hz).
ISO_2631_WK = {0.1: 31.2, 0.25: 182, 0.5: 418, 1.0: 482, 2.0: 531, 4.0: 967, 5.0: 1039, 6.3: 1054,
               8.0: 1036, 12.5: 902, 16.0: 768, 31.5: 405, 63.0: 186, 80.0: 132}


def test_wk_matches_the_standards_factors():
    f = np.array(list(ISO_2631_WK))
    want = np.array(list(ISO_2631_WK.values())) / 1000
    # the table has three significant digits: half a unit in the last one is <= 0.4 %
    np.testing.assert_allclose(comfort.gain("Wk", f), want, rtol=5e-3)
    # the sampled filter the time-domain RMS uses, at the default and a slow sample period
    _, h = signal.sosfreqz(comfort.sos("Wk", 2e-4), worN=f, fs=5000.0)
    np.testing.assert_allclose(np.abs(h), want, rtol=5e-3)
    # at 1 kHz the bilinear transform's warping shows above 30 Hz: (pi f T)^2 / 3
    low = f <= 31.5
    _, h = signal.sosfreqz(comfort.sos("Wk", 1e-3), worN=f[low], fs=1000.0)
    assert np.all(np.abs(np.abs(h) / want[low] - 1) <= 5e-3 + (np.pi * f[low] * 1e-3) ** 2 / 3)


def test_weighted_rms_of_a_sine_is_its_rms_times_the_factor_and_chunks_do_not_matter():
    T, f, a = 2e-4, 4.0, 1.5
    t = np.arange(int(40 / T)) * T
    x = a * np.sin(2 * np.pi * f * t)
    skip = int(10 / T)                       # the filter's start-up left out
    whole = comfort.weighted_rms("Wk", x, T, skip)
    assert whole == pytest.approx(a / math.sqrt(2) * ISO_2631_WK[4.0] / 1000, rel=5e-3)
    w = comfort.Weighted("Wk", T, skip)
    for i in range(0, len(x), 4096):
        w.add(x[i:i + 4096])
    assert w.rms() == pytest.approx(whole, rel=1e-12)


def _windows_bad(n_windows, bad, T, n_w):
    rng = np.random.default_rng(1)
    z = 50 * rng.standard_normal(n_windows * n_w)
    F = 400 * rng.standard_normal(n_windows * n_w)
    x = np.clip(3e-4 * rng.standard_normal(n_windows * n_w), -1e-3, 1e-3)
    for i in bad:
        x[i * n_w:(i + 1) * n_w] = 1e-3       # saturated the whole window
    return z, F, x


def test_health_rule_onset_and_thresholds():
    T = 2e-4
    n_w = int(round(metrics.WINDOW_S / T))
    z, F, x = _windows_bad(200, [], T, n_w)
    h = metrics.health(z, F, x, T, 1e-3, 15000.0)
    assert h["healthy"] and h["onset_s"] is None
    # a rough patch (a few bad windows) is no onset, but more spool at the limit than allowed
    z, F, x = _windows_bad(200, [40, 41, 90], T, n_w)
    h = metrics.health(z, F, x, T, 1e-3, 15000.0)
    assert h["onset_s"] is None and h["saturated_fraction"] == pytest.approx(3 / 200, abs=1e-3)
    # from window 100 on every other window bad: more than half of each 5 s stretch -> onset
    z, F, x = _windows_bad(200, list(range(100, 200, 2)) + list(range(101, 200, 4)), T, n_w)
    h = metrics.health(z, F, x, T, 1e-3, 15000.0)
    assert not h["healthy"] and 20.0 <= h["onset_s"] <= 25.0 and "instability onset" in h["unhealthy_because"]
    # a large tracking error alone
    z, F, x = _windows_bad(200, [], T, n_w)
    h = metrics.health(3 * z * 400 / 50, F, x, T, 1e-3, 15000.0)
    assert not h["healthy"] and h["unhealthy_because"] == [f"RMS z1 > {metrics.Z1_FRACTION:g} RMS F_m"]
    # fed in chunks: the same result
    m = metrics.HealthMeter(T, 1e-3, 15000.0)
    z, F, x = _windows_bad(200, list(range(100, 200, 2)) + list(range(101, 200, 4)), T, n_w)
    for i in range(0, len(z), 4096):
        m.add(z[i:i + 4096], F[i:i + 4096], x[i:i + 4096])
    assert m.result()["onset_s"] == metrics.health(z, F, x, T, 1e-3, 15000.0)["onset_s"]


def test_the_health_rule_fails_a_run_that_loses_stability_that_c7_called_reproduced(cfg, ext):
    """LQ-MARC with its estimates at the truth, at T = 0.4 ms (twice the default): the
    estimates are exact, so C7's former rule (within 5 % at the end) calls the run
    reproduced, yet the loop loses stability within seconds (the sampled error loop at
    that T).  The health rule fails it, and C7 is then not reproduced."""
    rig = Rig(cfg, ext)
    T, dur = 4e-4, 20.0
    n = int(dur / T)
    road = signals.paper_road_velocity(dur, T, seed=9)
    exo = {"xr_dot": road, "d": disturbance(np.arange(n) * T)}
    exo |= noise(rig.sim("lq_marc").exo_names, n, 31, cfg=cfg)[0]
    k_f = float(cfg["rig"]["k_f"])
    params = {"theta_hat0": 1.0, "k_f_hat0": k_f, "adapt": 0.0, "T": T}
    log = rig.run("lq_marc", exo, n, ctrl_params=params, plant_params={"T": T},
                  columns=estimation.FIGURE_COLUMNS + estimation.SUMMARY_COLUMNS)
    r = estimation._summary(log, params, {"T": T}, 1.0, k_f, cfg, T, {})
    assert abs(r["theta_ratio"] - 1) <= 0.05 and abs(r["k_f_ratio"] - 1) <= 0.05
    assert r["lost_stability_at_s"] is not None and not r["healthy"]
    c7 = {lab: {"all_within_5pct": True, "unhealthy_seeds": [9]} for lab in ("LQ-MARC", "LQ-MARC two sensors")}
    assert claims.c7_verdict(c7)[0] == claims.NOT
    # the same runs healthy: reproduced (the rule is not stuck)
    c7 = {lab: {"all_within_5pct": True, "unhealthy_seeds": []} for lab in ("LQ-MARC", "LQ-MARC two sensors")}
    assert claims.c7_verdict(c7)[0] == claims.REPRODUCED


def test_the_default_rig_at_the_truth_is_healthy(cfg, ext):
    """The same run at the default T = 0.2 ms: healthy (RMS z1 about 0.3 RMS F_m)."""
    rig = Rig(cfg, ext)
    T, dur = rig.T, 20.0
    n = int(dur / T)
    exo = {"xr_dot": signals.paper_road_velocity(dur, T, seed=9), "d": disturbance(np.arange(n) * T)}
    exo |= noise(rig.sim("lq_marc").exo_names, n, 31, cfg=cfg)[0]
    k_f = float(cfg["rig"]["k_f"])
    log = rig.run("lq_marc", exo, n, ctrl_params={"theta_hat0": 1.0, "k_f_hat0": k_f, "adapt": 0.0},
                  columns=estimation.FIGURE_COLUMNS + estimation.SUMMARY_COLUMNS)
    h = metrics.health(log["z1"], log["F_m"], log["x_sp"], T, cfg["actuator"]["x_sp_max"], cfg["limits"]["F_max"],
                       log["fault"])
    assert h["healthy"], h
    assert 0.15 <= h["rms_z1_over_rms_F_m"] <= 0.45
