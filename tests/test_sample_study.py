"""The sample-period study behind the choice of T (docs/results.md), on the study engine."""
import numpy as np
import pytest

from codegen import binding, config, generate, sample_study, spec, systems
from codegen.experiments.signals import sine_fit
from codegen.study import engine


def test_the_studys_sine_fit_recovers_amplitude_and_phase():
    t = np.arange(0, 1, 1e-3)
    y = 3.0 * np.sin(2 * np.pi * 7 * t + np.radians(-40)) + 0.5
    fit = sine_fit(t, y, 7.0)
    assert fit.amplitude == pytest.approx(3.0, rel=1e-9)
    assert np.degrees(fit.phase) == pytest.approx(-40.0, abs=1e-7)


def test_study_rows_are_sane_and_a_slower_rate_tracks_worse():
    rows = sample_study.study(periods=(2e-4, 2e-3), freqs=(10.0,), duration=2.0)
    assert [r["T"] for r in rows] == [2e-4, 2e-3]
    fast, slow = rows
    assert all(np.isfinite(list(r.values())).all() for r in rows)
    # a 10 Hz command through a 10 Hz first-order filter and a lagging valve
    assert -6 < fast["gain_db"] < 0 and -120 < fast["phase_deg"] < -30
    assert slow["rms_error"] > fast["rms_error"] and slow["phase_deg"] < fast["phase_deg"]


def _by_hand(periods, freqs, amplitude, duration):
    """The study as it was before the engine: one ClosedLoop, T set by hand, the
    whole log kept, signals.sine_fit (lstsq) and np.mean on the second half."""
    arc = spec.get("arc")
    sim = binding.ClosedLoop(binding.load(generate.build_model(config.load(), (arc,))), "arc")
    rows = []
    for T in periods:
        cfg = config.load(None, {"sample": {"T": T}})
        for k, v in systems.controller_block(cfg, arc).defaults().items():
            sim.controller.params[k] = v
        for k, v in systems.plant_block(cfg).defaults().items():
            sim.plant.params[k] = v
        for f in freqs:
            n = int(round(duration / T))
            t = np.arange(n) * T
            E = np.zeros((n, len(sim.exo_names)))
            E[:, sim.exo_names.index("F_d")] = amplitude * np.sin(2 * np.pi * f * t)
            sim.reset()
            log = sim.run(E)
            late = t >= duration / 2
            F = log[late, sim.log_names.index("plant.F_m")]
            err = F - log[late, sim.log_names.index("ctrl.F_df")]
            fit = sine_fit(t[late], F, f)
            rows.append((T, f, 20 * np.log10(fit.amplitude / amplitude), np.degrees(fit.phase),
                         np.sqrt(np.mean(err ** 2))))
    return rows


def test_the_engine_gives_the_rows_of_the_loop_run_by_hand():
    """Chunked normal equations and sums against lstsq and np.mean on the whole log:
    the same to rounding (the closed loop itself runs the same samples)."""
    periods, freqs = (1e-4, 1e-3, 2e-3), (5.0, 10.0)
    got = sample_study.study(periods=periods, freqs=freqs, duration=1.5)
    want = _by_hand(periods, freqs, 1000.0, 1.5)
    assert len(got) == len(want) == 6
    for r, (T, f, g, p, e) in zip(got, want):
        assert (r["T"], r["f"]) == (T, f)
        assert r["gain_db"] == pytest.approx(g, abs=1e-10)
        assert r["phase_deg"] == pytest.approx(p, abs=1e-9)
        assert r["rms_error"] == pytest.approx(e, rel=1e-12)


@pytest.mark.slow
def test_two_worker_processes_give_the_serial_rows_bit_for_bit():
    kw = dict(periods=(2e-4, 5e-4, 1e-3), freqs=(5.0, 10.0), duration=1.0)
    serial = sample_study.study(**kw)
    with engine.executor_for("processes:2") as ex:
        pooled = sample_study.study(**kw, executor=ex)
    bits = [[np.float64(v).tobytes() for v in r.values()] for r in serial]
    assert [[np.float64(v).tobytes() for v in r.values()] for r in pooled] == bits


def test_each_period_is_checked_and_refused_in_one_line(tmp_path, capsys):
    from codegen import cli
    f = tmp_path / "slow.toml"
    f.write_text("[arc]\nc1 = 1000.0\n")
    # c1 = 1000 /s passes the check up to T = 1e-3 (with warnings) and fails it at 2e-3:
    # refused before anything runs, naming that T; no table
    assert cli.main(["sample-study", "--config", str(f)]) == 2
    out, err = capsys.readouterr()
    last = err.strip().splitlines()[-1]
    assert last.startswith("marc-codegen: error: sample period: arc: ") and "* 0.002 /" in last, err
    assert err.count("marc-codegen: error") == 1 and out == ""


def test_sample_study_refuses_an_unknown_scheduler(capsys):
    from codegen import cli
    assert cli.main(["sample-study", "--scheduler", "threads:2"]) == 2
    assert "--scheduler" in capsys.readouterr().err


def test_the_sample_study_file_runs_and_replays_through_the_study_command(tmp_path, capsys):
    """Its [study] tables are an ordinary study: `marc-codegen study` writes its rows
    (the engine's, as sample_study.study returns them) and a case replays bit for bit."""
    pytest.importorskip("pyarrow")
    from codegen import cli
    from codegen.study import results
    f = tmp_path / "ss.toml"
    f.write_text(sample_study.study_text(periods=(2e-4, 1e-3), freqs=(10.0,), duration=1.0))
    out = tmp_path / "out"
    assert cli.main(["study", "--config", str(f), "--out", str(out), "--no-plots"]) == 0
    rows = results.read(out).to_pylist()
    want = sample_study.study(periods=(2e-4, 1e-3), freqs=(10.0,), duration=1.0)
    assert [(r["sample.T"], r["sine.f"], r["gain_db"], r["phase_deg"], r["rms_track_err"]) for r in rows] == \
        [(w["T"], w["f"], w["gain_db"], w["phase_deg"], w["rms_error"]) for w in want]
    capsys.readouterr()
    assert cli.main(["study", "replay", "--config", str(f), "--out", str(out), "--case", "1"]) == 0
    assert "equals the stored row bit for bit" in capsys.readouterr().out


def test_every_periods_parameters_are_those_of_the_blocks_built_for_it():
    """What the old loop set for each T (the blocks built at that T), the engine's
    case parameters are, for every case of the default study."""
    from codegen.study import cases
    s = sample_study.make()
    plan = cases.probe(s)
    arc = spec.get("arc")
    for i in range(s.n):
        vals = cases.values(s, i)
        cfg = config.load(None, {"sample": {"T": vals["sample.T"]}})
        assert cases.params(plan, "arc", vals) == (systems.plant_block(cfg).defaults(),
                                                   systems.controller_block(cfg, arc).defaults()), vals
