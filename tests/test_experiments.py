"""The experiment building blocks (fit, sweep, roads, indices) and a quick end-to-end run."""
import json
import math

import numpy as np
import pytest

from codegen import binding, exogenous, linear
from codegen.experiments import metrics, signals
from codegen.mainloop import baselines


def test_sine_fit_recovers_gain_and_phase_from_noisy_sine():
    rng = np.random.default_rng(0)
    T, f = 1e-3, 3.7
    t = np.arange(int(2.0 / T)) * T
    u = 2.0 * np.sin(2 * np.pi * f * t)
    y = 0.6 * np.sin(2 * np.pi * f * t - math.radians(40)) + 0.3 + 0.2 * rng.standard_normal(t.size)
    g, p = signals.gain_phase(t, u, y, f)
    assert g == pytest.approx(0.3, rel=0.02)
    assert p == pytest.approx(-40.0, abs=1.5)
    fit = signals.sine_fit(t, y, f)
    assert fit.offset == pytest.approx(0.3, abs=0.02)
    assert fit.rms_residual == pytest.approx(0.2, rel=0.1)


def test_sweep_of_linear_passive_model_matches_analytic_transfer_function(cfg):
    sys_ = baselines.passive(cfg, 0.35)
    T = 1e-3
    freqs = np.array([0.5, 1.3, 4.0, 11.0, 20.0])

    def simulate(t, u):
        y = sys_.simulate(u, T)
        return {"acc_c": y["acc_c"], "tyre": y["tyre"]}

    sw = signals.frequency_sweep(simulate, freqs, T, 0.05, settle_periods=20, min_settle=6.0)
    H = sys_.frequency_response(freqs)
    for o in ("acc_c", "tyre"):
        np.testing.assert_allclose(sw.gain[o], np.abs(H[o]), rtol=0.02)
        ph = np.degrees(np.angle(H[o]))
        # sampled input: half a sample of delay at most
        d = (sw.phase[o] - ph + 180) % 360 - 180
        assert np.all(np.abs(d) < 360 * freqs * T + 0.5)


def _band_mean(f, P, lo, hi):
    m = (f >= lo) & (f <= hi)
    return float(np.mean(P[m]))


def test_iso8608_road_psd_has_the_class_level():
    T = 2e-3
    x = exogenous.iso8608_velocity(200.0, T, "C", 20.0, seed=1)
    f, P = exogenous.psd(x, T, 2 ** 12)
    level = exogenous.iso8608_velocity_psd("C", 20.0)
    assert level == pytest.approx(4 * math.pi ** 2 * 256e-6 * 0.01 * 20)
    assert _band_mean(f, P, 1.0, 40.0) == pytest.approx(level, rel=0.05)
    assert _band_mean(f, P, 80.0, 200.0) < 0.01 * level      # band-limited at 2.83 cycle/m


def test_paper_road_psd_level_and_corner():
    T = 1e-3
    x = exogenous.paper_road_velocity(300.0, T, seed=2)
    f, P = exogenous.psd(x, T, 2 ** 13)
    level = exogenous.iso8608_velocity_psd("C", 20.0)
    assert _band_mean(f, P, 1.0, 10.0) == pytest.approx(level, rel=0.05)
    low = _band_mean(f, P, 0.3, 1.0)
    assert _band_mean(f, P, 9.5, 10.5) / low == pytest.approx(0.5, rel=0.1)   # -3 dB at 10 Hz


def test_indices_bands_and_bandwidth():
    idx = metrics.ride_indices([1, -1], [0.01, -0.03], [0.001, -0.001], 1e5, 300, 40)
    assert idx["rms_acc_c"] == pytest.approx(1.0)
    assert idx["peak_travel"] == pytest.approx(0.03)
    assert idx["dtl_ratio"] == pytest.approx(100 / (340 * 9.81))
    f = np.geomspace(0.1, 100, 400)
    g = np.abs(linear.first_order(f, 10.0))
    assert metrics.bandwidth_3db(f, g) == pytest.approx(10.0, rel=0.01)
    assert metrics.upper_3db(f, g) == pytest.approx(10.0, rel=0.01)
    b = metrics.within_db(f, g, np.ones_like(f))
    assert len(b) == 1 and b[0][0] == f[0] and b[0][1] == pytest.approx(10.0, rel=0.01)
    assert metrics.below(f, g, 0.5 * np.ones_like(f))[0][0] == pytest.approx(math.sqrt(3) * 10, rel=0.01)


def test_noise_names():
    assert exogenous.noise_for("n_F") == 5.0
    assert exogenous.noise_for("n_v") == 1e-3
    assert exogenous.noise_for("n_stroke") == pytest.approx(math.sqrt(1.2e-4))
    assert exogenous.noise_for("xr_dot") is None


def test_quick_experiments_end_to_end(tmp_path, capsys):
    from codegen.cli import main
    assert main(["experiments", "--quick", "--out", str(tmp_path), "--logs", "mf4"]) == 0
    out = capsys.readouterr().out           # the results on stdout, progress on stderr
    assert "C7 after" in out and out.startswith("### "), out[:2000]
    res = json.loads((tmp_path / "experiments.json").read_text())
    # every run's log as MDF4 (not the PD search's cells): tests/test_mdf4.py checks the files
    logs = sorted((tmp_path / "logs").glob("*.mf4"))
    assert {p.name.rsplit("-", 1)[0] for p in logs} >= {"arc", "pd", "lq_arc", "lqg_pd", "lq_marc"}
    assert (tmp_path / "REPORT.md").read_text().startswith("# Experiments")
    for key in ("force_loop", "complete_system", "estimation"):
        for fig in res[key]["figures"]:
            assert (tmp_path / fig).stat().st_size > 1000
    assert "ARC" in res["force_loop"]["bandwidth_3dB_Hz"]
    assert "Measured run time" in (tmp_path / "REPORT.md").read_text()
    cl = json.loads((tmp_path / "claims.json").read_text())
    assert [c["id"] for c in cl] == [f"C{i}" for i in range(1, 10)]
    assert all((c["verdict"] in ("reproduced", "partly", "not reproduced")) != bool(c.get("extension"))
               and c["paper"] and c["measured"] for c in cl)
    # C4 is not a claim of the paper: an extension, no verdict (issue 23)
    assert [c["id"] for c in cl if c.get("extension")] == ["C4"]
    # every verdict on a run carries its health
    assert all("healthy" in v for v in res["estimation"]["per_seed"]["LQ-MARC"].values())
    c7 = cl[6]
    e = res["estimation"]["per_seed"]["LQ-MARC"][str(res["seed"])]
    assert c7["theta_ratio"] == e["theta_hat_end"] / res["estimation"]["theta_1"]
    assert c7["k_f_ratio"] == e["k_f_hat_end"] / res["estimation"]["k_f"]


def test_experiments_bad_seed_is_one_line_and_writes_nothing(tmp_path, capsys):
    from codegen.cli import main
    out = tmp_path / "x"
    assert main(["experiments", "--quick", "--seed", "-3", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("marc-codegen: error: --seed:") and "\n" not in err and len(err) <= 300
    assert not out.exists()


def test_claim_coverage_rule():
    from codegen.experiments.claims import _coverage
    assert _coverage([[0.1, 1.0]], 0.1, 10.0) == pytest.approx(0.5)
    assert _coverage([[0.1, 1.0], [3.0, 20.0]], 1.0, 10.0) == pytest.approx(1 - math.log10(3))
    assert _coverage([], 0.1, 10.0) == 0.0
    # an interval left out (C1: the octave around the body-mode notch)
    assert _coverage([[0.1, 1.0], [2.0, 10.0]], 0.1, 10.0, (1.0, 2.0)) == pytest.approx(1.0)
    assert _coverage([[0.1, 10.0]], 0.1, 10.0, (1.0, 2.0)) == pytest.approx(1.0)
    assert _coverage([[0.1, 1.0]], 0.1, 10.0, (1.0, 2.0)) == pytest.approx(1 / (2 - math.log10(2)))


def test_rig_run_in_chunks_keeps_the_asked_columns_with_the_whole_runs_values(cfg):
    """Rig.run(columns=...) runs the loop chunk by chunk through a chunk-sized record and
    log; its columns must equal those of one call over the whole record, bit for bit
    (also across the partial last chunk and when the buffers are reused)."""
    from codegen.experiments import rig as rig_mod
    r = rig_mod.Rig.load(cfg)
    n = 2 * binding.CHUNK + 123
    t = np.arange(n) * r.T
    nz, _ = exogenous.noise(r.sim("lq_marc").exo_names, n, 5)
    exo = {"xr_dot": exogenous.paper_road_velocity(n * r.T, r.T, seed=1), "d": exogenous.disturbance(t), **nz}
    params = {"theta_hat0": 0.6}
    whole = r.run("lq_marc", exo, n, ctrl_params=params)
    cols = ("theta_hat", "ctrl.x_sp", "stroke", "x.F_a", "fault", "no_such_column")
    for reuse in (False, True, True):
        part = r.run("lq_marc", exo, n, ctrl_params=params, columns=cols, reuse=reuse)
        assert list(part) == list(cols[:-1])
        for k in part:
            np.testing.assert_array_equal(part[k], whole[k])
    assert not np.array_equal(whole["theta_hat"][:100], whole["theta_hat"][-100:])  # it moved
    with pytest.raises(ValueError, match="xr_dot"):
        r.run("lq_marc", exo | {"xr_dot": exo["xr_dot"][:-1]}, n, columns=cols)


def test_sweep_phasor_is_the_sine_fits_phasor_bit_for_bit():
    """The sweep fits with signals._phasor (no residual); it must be sine_fit's phasor exactly."""
    rng = np.random.default_rng(3)
    T, f = 2e-4, 2.3
    t = np.arange(4000) * T
    y = 0.7 * np.sin(2 * np.pi * f * t + 0.4) - 0.1 + 0.05 * rng.standard_normal(t.size)
    M = signals._design(t, f)
    assert signals._phasor(M, y) == signals.sine_fit(t, y, f).complex


@pytest.mark.slow
def test_quick_run_is_the_same_with_the_estimation_in_a_second_process(tmp_path, cfg):
    """jobs=2 forks the estimation beside the other two experiments: the JSON, claims and
    report (but the run times) must be those of jobs=1."""
    import multiprocessing
    from codegen.experiments.runner import run_all
    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("no fork on this platform: jobs=2 runs serially")
    res = {}
    for jobs in (1, 2):
        r = run_all(tmp_path / str(jobs), quick=True, cfg=cfg, progress=lambda m: None, jobs=jobs)
        r.pop("timing")
        res[jobs] = r
    assert json.dumps(res[1], sort_keys=True) == json.dumps(res[2], sort_keys=True)
    assert (tmp_path / "1" / "claims.json").read_bytes() == (tmp_path / "2" / "claims.json").read_bytes()
    for fig in res[2]["estimation"]["figures"]:      # written by the second process
        assert (tmp_path / "2" / fig).stat().st_size > 1000


@pytest.mark.slow
def test_a_failure_in_the_second_process_is_raised_with_its_traceback(tmp_path, cfg, monkeypatch):
    import multiprocessing
    from codegen.experiments import estimation, runner
    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("no fork on this platform")

    def broken(*a, **k):
        raise ValueError("estimation broke on purpose")

    monkeypatch.setattr(estimation, "run", broken)
    with pytest.raises(RuntimeError, match="estimation broke on purpose"):
        runner.run_all(tmp_path, quick=True, cfg=cfg, progress=lambda m: None, jobs=2)


def test_experiments_bad_jobs_is_one_line_and_writes_nothing(tmp_path, capsys):
    from codegen.cli import main
    out = tmp_path / "x"
    assert main(["experiments", "--quick", "--jobs", "3", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("marc-codegen: error: --jobs:") and "\n" not in err and len(err) <= 300
    assert not out.exists()


def test_a_second_process_that_dies_without_a_result_is_an_error(tmp_path):
    import multiprocessing
    import os
    from codegen.experiments.runner import _Forked
    if "fork" not in multiprocessing.get_all_start_methods():
        pytest.skip("no fork on this platform")
    f = _Forked(lambda: os._exit(3))
    with pytest.raises(RuntimeError, match="exit code 3"):
        f.result()
    f.stop()
    assert _Forked(lambda: {"a": [1.5, None]}).result() == {"a": [1.5, None]}
