"""The study engine's identifier map (issue 23): frozen runs, health and estimate
metrics, the sensor-noise scale, one way to say "the rig differs", rig features in a
study, and the packaged identifier_robustness study."""
import math

import numpy as np
import pytest

pytest.importorskip("pyarrow")

from codegen import comfort  # noqa: E402
from codegen.config import ConfigError  # noqa: E402
from codegen.experiments import metrics  # noqa: E402
from codegen.study import cases, engine, kernel, robustness, spec  # noqa: E402

MAP = """
[study]
controllers = ["lq_marc", "lq_arc"]
duration = 3.0
at = 1.5
skip = 0.5
seed = 5
n = 3
frozen = true
metrics = ["rms_acc_c", "rms_acc_c_wk", "healthy", "z1_ratio", "rms_z1", "onset_s", "theta_ratio", "k_f_ratio",
           "theta_ratio_at", "runoff", "excited_frac", "theta_sd", "sat_frac"]

[vary.rig.k_f]
dist = "uniform"
low = 1000.0
high = 8000.0

[vary.noise.scale]
dist = "uniform"
low = 0.5
high = 3.0
"""


def bits(r):
    return {k: np.float64(v).tobytes() if isinstance(v, float) else v for k, v in r.items()}


@pytest.fixture(scope="module")
def map_rows():
    s = spec.parse(MAP, "map.toml")
    return s, engine.run(s)


def test_frozen_runs_sit_beside_the_adaptive_ones_at_the_truth(map_rows):
    s, rows = map_rows
    marc = [r for r in rows if r["controller"] == "lq_marc"]
    assert sorted(r["frozen"] for r in marc) == [False] * 3 + [True] * 3
    assert [r["frozen"] for r in rows if r["controller"] == "lq_arc"] == [False] * 3   # ARC estimates nothing
    for r in marc:
        if r["frozen"]:
            # the estimates never moved from the truth: the ratios are 1 at the end and at `at`
            assert r["theta_ratio"] == pytest.approx(1.0, abs=1e-12) and r["k_f_ratio"] == pytest.approx(1.0)
            assert r["theta_ratio_at"] == pytest.approx(1.0, abs=1e-12) and r["runoff"] == 0.0
        assert isinstance(r["healthy"], bool) and r["z1_ratio"] > 0 and 0.0 <= r["excited_frac"] <= 1.0
        assert math.isnan(r["onset_s"]) or r["onset_s"] >= 0
    arc = [r for r in rows if r["controller"] == "lq_arc"]
    assert all(math.isnan(r["theta_ratio"]) and math.isnan(r["theta_sd"]) for r in arc)


def test_the_kernels_metrics_are_the_experiments_on_the_replayed_log(map_rows):
    """The chunked health, ratio and Wk metrics equal experiments.metrics on the case's full log."""
    s, rows = map_rows
    plan = cases.probe(s)
    job, _ = engine.prepare(s, plan)
    row, log = kernel.run_case(job, "lq_marc", 1, keep_log=True)
    stored = next(r for r in rows if r["case"] == 1 and r["controller"] == "lq_marc" and not r["frozen"])
    assert bits(row) == bits(stored)
    col = {n: j for j, n in enumerate(job.loops["lq_marc"].log)}
    plant_p, ctrl_p = cases.params(plan, "lq_marc", cases.values(s, 1))
    T = ctrl_p["T"]
    h = metrics.health(log[:, col["ctrl.z1"]], log[:, col["plant.F_m"]], log[:, col["ctrl.x_sp"]], T,
                       plant_p["x_sp_max"], ctrl_p["F_max"], log[:, col["ctrl.fault"]])
    assert row["healthy"] == h["healthy"] and row["z1_ratio"] == pytest.approx(h["rms_z1_over_rms_F_m"], rel=1e-12)
    assert row["rms_z1"] == pytest.approx(h["rms_z1_N"], rel=1e-12)
    skip = int(round(s.skip / T))
    assert row["rms_acc_c_wk"] == pytest.approx(comfort.weighted_rms("Wk", log[:, col["plant.acc_c"]], T, skip), rel=1e-12)
    truth = plant_p["beta"] / ctrl_p["beta"]
    assert row["theta_ratio"] == log[-1, col["ctrl.theta_hat"]] / truth
    k_at = int(round(s.at / T)) - 1
    assert row["theta_ratio_at"] == log[k_at, col["ctrl.theta_hat"]] / truth
    assert row["theta_sd"] == log[-1, col["ctrl.theta_sd"]]


def test_noise_scale_scales_every_sensors_noise():
    s = spec.parse(MAP, "map.toml")
    names = ["n_F", "n_v"]
    a = kernel.exogenous(s, 0, 2e-4, 2000, names, noise_scale=1.0)
    b = kernel.exogenous(s, 0, 2e-4, 2000, names, noise_scale=2.5)
    for n in names:
        np.testing.assert_allclose(b[n], 2.5 * a[n], rtol=1e-15)


@pytest.mark.parametrize("extra, key, rule", [
    ("[vary.actuator.tau]\ndist = 'relative'\nspread = 0.2\nscope = 'rig'\n", "vary.actuator.tau.scope",
     "vary rig.tau instead"),
    ("[study]\ncontrollers = ['lq_marc']\nfrozen = 1\n", "study.frozen", "must be a boolean"),
    ("[study]\ncontrollers = ['lq_marc']\nduration = 2.0\nat = 3.0\n", "study.at", "must be <="),
    ("[study]\ncontrollers = ['lq_marc']\nnoise = false\n[vary.noise.scale]\ndist = 'uniform'\nlow = 1.0\nhigh = 2.0\n",
     "vary.noise.scale", "needs study.noise = true"),
])
def test_bad_identifier_study_keys_are_refused(extra, key, rule):
    text = extra if extra.startswith("[study]") else "[study]\ncontrollers = ['lq_marc']\n" + extra
    with pytest.raises(ConfigError) as e:
        spec.parse(text, "bad.toml")
    assert str(e.value).startswith(key) and rule in str(e.value)


def test_a_rig_feature_a_case_needs_must_be_built_into_the_studys_rig():
    base = "[study]\ncontrollers = ['marc']\nduration = 1.0\n[study.sine]\namplitude = 100.0\nf = 2.0\n"
    grid = "[grid.rig.delay]\nvalues = [0.0005, 0.001]\n"
    with pytest.raises(ConfigError) as e:
        s = spec.parse(base + grid, "delay.toml")
        cases.check_cases(s, range(2))
        cases.probe(s)
    assert "rig.delay" in str(e.value) and "set its [rig] delay to the largest delay" in str(e.value)
    # with the study's rig built for the largest delay, both run on one extension
    s = spec.parse(base + "[rig]\ndelay = 0.001\n" + grid, "delay.toml")
    cases.check_cases(s, range(2))
    plan = cases.probe(s)
    assert plan.plant_effect["rig.delay"].kind == "direct"
    assert [cases.params(plan, "marc", cases.values(s, i))[0]["delay"] for i in range(2)] == [0.0005, 0.001]


def test_the_packaged_identifier_study_is_the_issues_box():
    from importlib import resources
    text = resources.files("codegen").joinpath("studies/identifier_robustness.toml").read_text()
    s = spec.parse(text, "identifier_robustness.toml")
    assert s.n >= 200 and s.frozen and s.duration == 120.0 and s.at == 60.0
    assert {"lq_marc", "lqg_marc", "lq_marc_pf", "lqg_marc_pf", "lq_arc", "lq_pd"} == set(s.controllers)
    box = {v.key: (v.dist, v.a, v.b) for v in s.vary}
    assert box == {"rig.tau": ("relative", 0.8, 1.2), "rig.K_xd": ("relative", 0.9, 1.1),
                   "rig.A_p": ("relative", 0.95, 1.05), "rig.P_s": ("relative", 0.9, 1.1),
                   "rig.k_f": ("uniform", 0.0, 20000.0), "rig.beta": ("relative", 0.6, 1.3),
                   "noise.scale": ("uniform", 0.5, 3.0)}
    assert all(v.scope == "all" for v in s.vary)       # [rig] keys: the rig only anyway
    assert robustness.applies(s)
    # held out: the study's seed is none of the experiments' (9..13, 20..24) nor the research's
    assert s.seed not in range(0, 30)


def test_the_map_judges_on_the_frozen_healthy_region():
    cols = {"case": [0, 0, 1, 1, 2, 2], "controller": ["m"] * 6, "frozen": [False, True] * 3,
            "healthy": [True, True, True, False, True, True], "theta_ratio": [1.02, 1.0, 0.5, 1.0, 0.93, 1.0],
            "k_f_ratio": [1.0, 1.0, 1.0, 1.0, 1.0, 1.0], "rig.k_f": [6000.0] * 6, "runoff": [0.0, 0.0, 1.0, 0, 0, 0],
            "theta_sd": [0.01] * 6}
    j = robustness.judge(cols, "m")
    # case 1 is outside the region (its frozen run is unhealthy): its run-off does not count
    assert (j["region"], j["runoff"], j["theta_ok"], j["fails"]) == (2, 0, 1, [2])
    assert not j["met"]
