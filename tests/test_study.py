"""Studies: Dask equals serial bit for bit, resume, bad study files, replay, derived parameters."""
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pyarrow")

from codegen import cli, config, systems  # noqa: E402
from codegen.study import cases, command, engine, kernel, results, spec  # noqa: E402

SMALL = """
[study]
controllers = ["lqg_marc", "lqg_arc"]
duration = 2.5     # > 10^4 samples measured: where OpenBLAS would split a dot product over threads
skip = 0.1
seed = 11
n = 20
batch = 3

[vary.rig.k_f]
dist = "uniform"
low = 0.0
high = 20000.0

[vary.rig.beta]
dist = "relative"
factor = [0.5, 1.5]

[vary.suspension.m_s]
dist = "relative"
spread = 0.1
scope = "rig"
"""


@pytest.fixture(scope="module")
def small():
    return spec.parse(SMALL, "small.toml")


@pytest.fixture(scope="module")
def serial_rows(small):
    return engine.run(small)


def bits(rows):
    """Rows as comparable bytes: floats by their bit patterns (NaN included)."""
    return [tuple(np.float64(v).tobytes() if isinstance(v, float) else v for v in r.values()) for r in rows]


@pytest.mark.slow
def test_local_cluster_of_two_workers_equals_serial_bit_for_bit(small, serial_rows, tmp_path):
    distributed = pytest.importorskip("distributed")
    assert len(serial_rows) == 2 * 20
    with distributed.LocalCluster(processes=True, n_workers=2, threads_per_worker=1,
                                  dashboard_address=":0") as cluster, distributed.Client(cluster) as client:
        engine.warm(client)          # the worker plugin: the kernel imported before any task
        # (eval: a builtin, so unpickling it imports nothing of ours on the worker)
        warmed = client.run(eval, "'codegen.study.kernel' in __import__('sys').modules")
        rows = engine.run(small, executor=client.get_executor(), out=tmp_path)
        # both worker processes ran batches: the work really left this process
        pids = client.run(lambda: __import__("os").getpid())
    assert len(pids) == 2 and list(warmed.values()) == [True, True]
    assert bits(rows) == bits(serial_rows)
    on_disk = results.read(tmp_path).to_pylist()
    assert bits(on_disk) == bits(serial_rows)
    meta = results.read_meta(results.parts(tmp_path)[0])
    assert meta["study_digest"] == small.digest and meta["model_digest"].startswith("_marc_")
    assert "[vary.rig.k_f]" in meta["study"]


def test_rows_vary_with_the_case_and_metrics_are_plausible(serial_rows):
    kf = [r["rig.k_f"] for r in serial_rows if r["controller"] == "lqg_arc"]
    assert len(set(kf)) == 20 and all(0 <= k <= 20000 for k in kf)
    for r in serial_rows:
        assert r["stable"] and r["faults"] == 0 and 0 <= r["sat_frac"] <= 1
        assert 0.05 < r["rms_acc_c"] < 50
        assert np.isnan(r["est_err"]) == (r["controller"] == "lqg_arc")


def test_process_pool_and_other_batching_change_nothing(small, serial_rows):
    import concurrent.futures as cf
    import dataclasses
    other = dataclasses.replace(small, batch=7)
    with cf.ProcessPoolExecutor(2) as ex:
        rows = engine.run(other, executor=ex)
    assert bits(rows) == bits(serial_rows)


def test_resume_runs_only_what_is_missing(small, serial_rows, tmp_path, monkeypatch):
    engine.run(small, 8, out=tmp_path)
    parts = results.parts(tmp_path)
    assert len(parts) == 3                       # batches of 3: 0-2, 3-5, 6-7
    parts[1].unlink()                            # a crash lost the batch 3-5
    ran = []
    real = kernel.run_batch

    def counting(job, batch):
        ran.extend(batch)
        return real(job, batch)
    monkeypatch.setattr(kernel, "run_batch", counting)
    engine.run(small, out=tmp_path, resume=True)
    assert sorted(ran) == [3, 4, 5] + list(range(8, 20))
    assert bits(results.read(tmp_path).to_pylist()) == bits(serial_rows)
    # without --resume a folder with results is refused
    with pytest.raises(config.ConfigError, match="--resume"):
        engine.run(small, out=tmp_path)


@pytest.mark.slow
def test_cli_refuses_results_without_resume_and_another_studys_folder(tmp_path, capsys):
    f = tmp_path / "s.toml"
    f.write_text(SMALL.replace("n = 20", "n = 3"))
    out = tmp_path / "out"
    assert cli.main(["study", "--config", str(f), "--out", str(out), "--no-plots"]) == 0
    assert (out / "summary.md").exists()
    capsys.readouterr()
    assert cli.main(["study", "--config", str(f), "--out", str(out)]) == 2
    assert capsys.readouterr().err.startswith("marc-codegen: error: --out:")
    g = tmp_path / "t.toml"
    g.write_text(SMALL.replace("n = 20", "n = 3").replace("seed = 11", "seed = 12"))
    assert cli.main(["study", "--config", str(g), "--out", str(out), "--resume"]) == 2
    assert "another study" in capsys.readouterr().err


BAD = [
    ("[study]\nn = 0\n", "study.n", "must be an integer >= 1"),
    ("[study]\nfoo = 1\n", "study.foo", "unknown key"),
    ("[study]\ncontrollers = ['lqg_mark']\n", "study.controllers", "not a closed loop"),
    ("[study]\nmetrics = ['gain_db']\n", "study.metrics", "need a [study.sine]"),
    ("[study]\n[study.sine]\namplitude = 1.0\nf = 2.0\n", "study.sine.input", "not an input of lqg_marc"),
    ("[study]\ncontrollers = ['arc']\n[study.sine]\namplitude = 1.0\n", "study.sine.f", "missing"),
    ("[study]\ncontrollers = ['arc']\n[study.sine]\nf = 1.0\n", "study.sine.amplitude", "missing"),
    ("[study]\ncontrollers = ['arc']\n[study.sine]\namplitude = 1.0\noutput = 'plant.F'\nf = 1.0\n",
     "study.sine.output", "not a log column"),
    ("[study]\ncontrollers = ['arc']\n[grid.sine.f]\nvalues = [1.0]\n", "grid.sine.f", "needs a [study.sine]"),
    ("[study]\ncontrollers = ['arc']\n[study.sine]\namplitude = 1.0\n[grid.sine.f]\nvalues = [1.0, 2.0, 3000.0, 4000.0]\n",
     "grid.sine.f", "above the Nyquist"),
    ("[study]\nmetrics = ['rms_speed']\n", "study.metrics", "unknown metric"),
    ("[study]\n[vary.rig.k_f]\ndist = 'gauss'\n", "vary.rig.k_f.dist", "must be one of"),
    ("[study]\n[vary.rig.k_f]\ndist = 'uniform'\nlow = 5.0\nhigh = 1.0\n", "vary.rig.k_f.high", "must be > low"),
    ("[study]\n[vary.rig.k_f]\ndist = 'uniform'\nlow = 0.0\n", "vary.rig.k_f.high", "missing"),
    ("[study]\n[vary.rig.kf]\ndist = 'uniform'\nlow = 0.0\nhigh = 1.0\n", "vary.rig.kf", "unknown key"),
    ("[study]\n[vary.mainloop.gain]\ndist = 'uniform'\nlow = 0.0\nhigh = 1.0\n", "vary.mainloop.gain",
     "only number keys"),
    ("[study]\n[vary.rig.k_f]\ndist = 'uniform'\nlow = -10.0\nhigh = 1.0\n", "vary.rig.k_f", "breaks a rule"),
    ("[study]\n[vary.rig.substeps]\ndist = 'uniform'\nlow = 2\nhigh = 8\n", "vary.rig.substeps",
     "changes the generated C"),
    ("[study]\n[vary.sample.T]\ndist = 'uniform'\nlow = 1e-4\nhigh = 3e-4\nscope = 'rig'\n",
     "vary.sample.T.scope", "share the sample period"),
    ("[study]\ncontrollers = ['lqg_marc']\n[vary.arc.c1]\ndist = 'uniform'\nlow = 50.0\nhigh = 150.0\n",
     "vary.arc.c1", "has no effect"),
    ("[study]\n[vary.marc.c1]\ndist = 'uniform'\nlow = 50.0\nhigh = 150.0\nscope = 'rig'\n",
     "vary.marc.c1.scope", "the rig does not read"),
    ("[study]\n[vary.sample.T]\ndist = 'uniform'\nlow = 1e-4\nhigh = 1e-3\n", "vary.sample.T",
     "fails the sample-period check"),
    ("[study]\n[vary.rig.k_f]\ndist = 'normal'\nmean = 1000.0\nstd = 3000.0\n", "vary.rig.k_f",
     "breaks a rule: rig.k_f: must be >= 0"),
    ("[study]\nn = 9\n[grid.mainloop.kp]\nvalues = [1e-7, 5e-7]\n[grid]\nreplicates = 2\n", "study.n",
     "the grid has 2 points"),
    ("[study]\n[grid.mainloop.kp]\nlogspace = [1e-7, 5e-7]\n", "grid.mainloop.kp.logspace", "must be [lo, hi, k]"),
    ("[rig]\nk_f = 'high'\n[study]\n", "rig.k_f", "must be a number"),
    ("[study\n", "s.toml", "not valid TOML"),
]


@pytest.mark.parametrize("text, key, rule", BAD, ids=[b[1] + ":" + b[2] for b in BAD])
def test_malformed_study_is_refused_naming_the_key(tmp_path, capsys, text, key, rule):
    f = tmp_path / "s.toml"
    f.write_text(text)
    out = tmp_path / "out"
    assert cli.main(["study", "--config", str(f), "--out", str(out), "--n", "4"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"marc-codegen: error: {key if key != 's.toml' else str(f)}:"), err
    assert rule in err and "\n" not in err and len(err) <= 320
    assert not out.exists()


def test_replay_reproduces_the_row_bit_for_bit_and_the_log_gives_it(tmp_path, capsys, small):
    f = tmp_path / "s.toml"
    f.write_text(SMALL.replace("n = 20", "n = 6"))
    out = tmp_path / "out"
    assert cli.main(["study", "--config", str(f), "--out", str(out), "--scheduler", "processes:2",
                     "--no-plots"]) == 0
    capsys.readouterr()
    assert cli.main(["study", "replay", "--config", str(f), "--out", str(out), "--case", "4"]) == 0
    text = capsys.readouterr().out
    assert text.count("equals the stored row bit for bit") == 2
    # the metrics, recomputed from the replayed full log with plain numpy
    row = next(r for r in results.read(out).to_pylist() if r["case"] == 4 and r["controller"] == "lqg_marc")
    import pyarrow.parquet as pq
    log = pq.read_table(out / "replay" / "case-000000004-lqg_marc.parquet").to_pydict()
    skip = int(round(0.1 / 2e-4))
    acc = np.array(log["plant.acc_c"])[skip:]
    ferr = (np.array(log["plant.F_m"]) - np.array(log["ctrl.F_d"]))[skip:]
    assert len(log["plant.acc_c"]) == 12500
    assert row["rms_acc_c"] == pytest.approx(np.sqrt(np.mean(acc ** 2)), rel=1e-12)
    assert row["rms_force_err"] == pytest.approx(np.sqrt(np.mean(ferr ** 2)), rel=1e-12)
    assert row["sat_frac"] == pytest.approx(np.mean(np.abs(np.array(log["ctrl.x_sp"])[skip:]) >= 0.999e-3))
    # a row edited on disk is reported as different (the comparison can fail)
    assert not command.same(row["rms_acc_c"], np.nextafter(row["rms_acc_c"], 1.0))


T_STUDY = """
[study]
controllers = ["lqg_marc", "lq_arc"]
duration = 0.3
seed = 3
[grid.sample.T]
values = [1.0e-4, 4.0e-4]
"""


def test_changing_T_recomputes_the_lqg_observer(tmp_path):
    s = spec.parse(T_STUDY)
    plan = cases.probe(s)
    assert plan.ctrl_effect["lqg_marc"]["sample.T"].kind == "derived"
    base = plan.base_ctrl["lqg_marc"]
    for i, T in enumerate((1.0e-4, 4.0e-4)):
        assert cases.values(s, i) == {"sample.T": T}
        plant, ctrl = cases.params(plan, "lqg_marc", {"sample.T": T})
        fresh = systems.controller_block(config.load_dict({"sample": {"T": T}}), "lqg_marc").defaults()
        assert ctrl == fresh and plant["T"] == T and ctrl["T"] == T
        observer = [k for k in base if k.startswith(("Phi", "GF", "Ld"))]
        assert len(observer) == 32 and all(ctrl[k] != base[k] for k in ("Phi11", "Ld11", "GF1"))
    rows = engine.run(s)
    assert [r["sample.T"] for r in rows] == [1e-4, 1e-4, 4e-4, 4e-4]
    assert all(r["stable"] for r in rows)


def test_packaged_example_study_parses():
    s = spec.load()
    assert s.controllers == ("lqg_marc", "lqg_arc") and s.n == 200
    assert set(s.keys) == {"suspension.m_s", "suspension.m_us", "rig.beta", "rig.k_f", "rig.tau"}


def test_case_values_are_a_pure_function_of_seed_and_index(small):
    import dataclasses
    again = dataclasses.replace(small, n=5000, batch=300)
    assert cases.values(small, 17) == cases.values(again, 17)
    assert cases.values(small, 17) != cases.values(small, 18)
    assert cases.values(dataclasses.replace(small, seed=12), 17) != cases.values(small, 17)


@pytest.mark.parametrize("name", ["rig_robustness", "friction_grid", "pd_gains", "sample_periods"])
def test_packaged_studies_parse_and_probe(name):
    from importlib import resources
    text = resources.files("codegen").joinpath(f"studies/{name}.toml").read_text()
    s = spec.parse(text, name)
    plan = cases.probe(s)
    cases.check_cases(s, range(s.n))
    assert set(plan.plant_effect) == set(s.keys)


def test_sample_study_compiles_once_for_all_periods(monkeypatch):
    from codegen import extension, sample_study
    from codegen.memo import Memo
    monkeypatch.setattr(engine, "_LOOPS", Memo(8))     # nothing this process loaded before
    loads = []
    real = extension.load

    def counting(*a, **k):
        loads.append(1)
        return real(*a, **k)
    monkeypatch.setattr(extension, "load", counting)
    rows = sample_study.study(periods=(2e-4, 1e-3), freqs=(10.0,), duration=1.0)
    assert len(loads) == 1
    assert rows[0]["T"] == 2e-4 and rows[1]["T"] == 1e-3 and rows[1]["rms_error"] > rows[0]["rms_error"]


def test_chunked_exogenous_equals_the_records_drawn_whole(small, monkeypatch):
    """A case's noise drawn chunk by chunk continues each sensor's stream: the same
    samples as one draw of the whole record; the road and disturbance are slices."""
    job, _ = engine.prepare(small)
    names = kernel._noise_names(job)
    n = 3 * kernel.CHUNK + 17
    monkeypatch.setattr(kernel, "DIST_CACHE", n - 1)          # the uncached path too
    chunked = kernel.exogenous(small, 5, 2e-4, n, names)
    ss = cases.streams(small, 5)
    for name in names:
        k = kernel.NOISE_NAMES.index(name)
        rng = np.random.default_rng(np.random.SeedSequence(small.seed, spawn_key=ss["noise"].spawn_key + (k,)))
        whole = kernel.rig_signals.noise_for(name) * rng.standard_normal(n)
        assert chunked[name].tobytes() == whole.tobytes(), name
    assert chunked["d"].tobytes() == kernel.rig_signals.disturbance(np.arange(n) * 2e-4).tobytes()
    assert len(chunked["xr_dot"]) == n


def test_metric_sums_do_not_depend_on_the_buffers_address():
    """The kernel sums squares with numpy's pairwise add.reduce: the same bits at
    every alignment (what lets a worker's row equal the serial one)."""
    rng = np.random.default_rng(1)
    for n in (1, 7, 129, 4096):
        x = rng.standard_normal(n) * 10.0 ** rng.integers(-6, 6, n)
        big = np.empty((3, n + 9))
        got = set()
        for off in range(9):
            v = big[:, off:off + n]
            v[1] = x
            got.add(np.add.reduce(v[1:2], axis=1)[0].tobytes())
        assert len(got) == 1


def test_noise_follows_the_studys_mainloop_R(small):
    """A study (or --config) that sets [mainloop] R designs its Kalman filter for that
    noise and must draw it too: R x 4 gives the R-derived sensors twice the noise, the
    same draws (NOISE_NAMES seeding), and the force sensors' noise unchanged."""
    R = config.load()["mainloop"]["R"]
    R4 = [[4 * x for x in row] for row in R]
    scaled = spec.parse(SMALL + f"\n[mainloop]\nR = {R4!r}\n", "r4.toml")
    assert scaled.base["mainloop"]["R"] == R4
    names = list(kernel.NOISE_NAMES)
    n = kernel.CHUNK + 5
    a = kernel.exogenous(small, 3, 2e-4, n, names)
    b = kernel.exogenous(scaled, 3, 2e-4, n, names)
    from codegen import spec as systems_spec
    by_r = {nm for nm in a if systems_spec.EXO[nm].r_index is not None}
    assert by_r == {"n_stroke", "n_acc_w", "n_acc_c"} and set(a) > by_r | {"n_F"}
    for nm in a:
        want = 2 * a[nm] if nm in by_r else a[nm]
        assert b[nm].tobytes() == want.tobytes(), nm


def test_the_experiments_rig_noise_follows_the_configurations_R():
    from codegen.exogenous import noise
    cfg = config.load()
    R4 = [[4 * x for x in row] for row in cfg["mainloop"]["R"]]
    cfg4 = config.override(cfg, {"mainloop": {"R": R4}})
    names = ["F_d", "n_F", "n_stroke", "n_acc_c"]
    a, used_a = noise(names, 100, 3, cfg=cfg)
    b, used_b = noise(names, 100, 3, cfg=cfg4)
    assert b["n_F"].tobytes() == a["n_F"].tobytes() and used_b["n_F"] == used_a["n_F"]
    for nm in ("n_stroke", "n_acc_c"):
        assert b[nm].tobytes() == (2 * a[nm]).tobytes() and used_b[nm] == 2 * used_a[nm]


ROAD = dict(level=kernel.rig_signals.iso8608_velocity_psd("C", 20.0), lo=0.011 * 20.0, hi=2.83 * 20.0)


def test_long_cases_draw_the_road_chunk_by_chunk_in_bounded_memory(small):
    """In a study longer than ROAD_FFT_SECONDS the road is band-pass filtered white
    noise drawn a chunk at a time: the chunks continue one record (the same bits as
    drawing it whole), and making 2^21 samples of road, noise and disturbance never
    holds more than a few chunks (the FFT road alone would be 16 MB)."""
    import dataclasses
    import tracemalloc
    n = 1 << 21
    small = dataclasses.replace(small, duration=n * 2e-4)
    assert small.duration > kernel.ROAD_FFT_SECONDS
    names = ["n_F", "n_acc_c"]
    kernel.Exogenous(small, 4, 2e-4, n, names)          # scipy.signal imported, the filter cached
    tracemalloc.start()
    ex = kernel.Exogenous(small, 4, 2e-4, n, names)
    assert ex.road is None and ex.road_gen is not None
    first = None
    for a in range(0, n, kernel.CHUNK):
        c = ex.chunk(a, min(kernel.CHUNK, n - a))
        first = c["xr_dot"].copy() if first is None else first
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 1e6, peak
    whole = kernel.Exogenous(small, 4, 2e-4, n, names).road_gen.next(3 * kernel.CHUNK)
    assert whole[:kernel.CHUNK].tobytes() == first.tobytes()
    ex = kernel.Exogenous(small, 4, 2e-4, n, names)
    parts = np.concatenate([ex.chunk(a, kernel.CHUNK)["xr_dot"] for a in range(0, 3 * kernel.CHUNK, kernel.CHUNK)])
    assert parts.tobytes() == whole.tobytes()


def test_studies_up_to_the_limit_keep_the_fft_road(small):
    import dataclasses
    at = dataclasses.replace(small, duration=kernel.ROAD_FFT_SECONDS)
    ex = kernel.Exogenous(at, 4, 1e-3, int(kernel.ROAD_FFT_SECONDS / 1e-3), [])
    assert ex.road is not None and ex.road_gen is None


def test_the_chunked_roads_psd_is_the_iso_level_inside_the_band():
    """Welch PSD of 2000 s of the chunked road (T = 2 ms) against the ISO 8608 level:
    within 5 % on every octave inside the band (the estimate's own scatter there is
    about 2 %), < 1 % of it at twice the upper edge; its variance that of level |H|^2
    integrated."""
    from scipy.signal import sosfreqz
    T = 2e-3
    g = kernel.rig_signals.BandWhite(ROAD["level"], ROAD["lo"], ROAD["hi"], T, np.random.default_rng(3))
    y = np.concatenate([g.next(kernel.CHUNK) for _ in range(1_000_000 // kernel.CHUNK)])
    f, P = kernel.rig_signals.psd(y, T, nperseg=2 ** 14)
    for a in (0.5, 1, 2, 4, 8, 16):
        band = (f >= a) & (f < 2 * a)
        assert P[band].mean() / ROAD["level"] == pytest.approx(1.0, abs=0.05), a
    out = (f > 2 * ROAD["hi"]) & (f < 2.4 * ROAD["hi"])
    assert P[out].mean() < 0.01 * ROAD["level"]
    w, h = sosfreqz(g.sos, worN=2 ** 18, fs=1 / T)
    assert y.var() == pytest.approx(np.trapezoid(ROAD["level"] * abs(h) ** 2, w), rel=0.05)


def test_the_chunked_road_is_stationary_from_its_first_sample():
    """The filter state starts drawn from its stationary distribution: the first
    sample over 2000 realisations has the record's variance (zero state: about 0)."""
    T = 2e-4
    first = [kernel.rig_signals.BandWhite(ROAD["level"], ROAD["lo"], ROAD["hi"], T,
                                      np.random.default_rng(1000 + k)).next(1)[0] for k in range(2000)]
    from scipy.signal import sosfreqz
    g = kernel.rig_signals.BandWhite(ROAD["level"], ROAD["lo"], ROAD["hi"], T, np.random.default_rng(0))
    w, h = sosfreqz(g.sos, worN=2 ** 18, fs=1 / T)
    assert np.var(first) == pytest.approx(np.trapezoid(ROAD["level"] * abs(h) ** 2, w), rel=0.12)


def test_the_profile_times_every_part_and_puts_the_kernel_back(small):
    from codegen.study import profile
    real = kernel.Loop.run, kernel._Acc.add, kernel.binding.exogenous_matrix
    total, parts = profile.profile(small, n=1, rounds=1)
    assert (kernel.Loop.run, kernel._Acc.add, kernel.binding.exogenous_matrix) == real
    assert set(parts) == {p[2] for p in profile.PARTS} and 0 < sum(parts.values()) < total
    assert parts["C loop"] == max(parts.values())


ALL_SYSTEMS = """
[study]
controllers = {names!r}
duration = 0.3
skip = 0.05
seed = 4
n = 1
"""


@pytest.fixture(scope="module")
def every_system():
    """A one-case study of every system of the spec (a force loop alone is fed the
    road and F_d = 0; what matters here is which signals and metrics it gets)."""
    from codegen import spec as systems_spec
    return spec.parse(ALL_SYSTEMS.format(names=[s.name for s in systems_spec.SYSTEMS]), "all.toml")


def test_every_sensor_of_every_system_gets_its_noise(every_system):
    """The study draws the nominal noise of every noise input of every system (from the
    spec's tables, not a list of the kernel's own): the second force sensor's too."""
    from codegen import spec as systems_spec
    job, _ = engine.prepare(every_system)
    n = 20000
    ex = kernel.exogenous(every_system, 0, 2e-4, n, kernel._noise_names(job))
    checked = set()
    for s in systems_spec.SYSTEMS:
        for e in s.exo:
            std = e.nominal_std(every_system.base)
            if e.name in systems_spec.SENSOR_NOISE and std is not None:
                assert e.name in ex, (s.name, e.name)
                assert np.std(ex[e.name]) == pytest.approx(std, rel=0.03), (s.name, e.name)
                checked.add(e.name)
    assert {"n_Fp", "n_Fm", "n_F", "n_v", "n_stroke"} <= checked


def test_estimation_metrics_follow_each_systems_law(every_system):
    """A row has an estimation metric exactly when its law estimates that quantity
    (ForceLaw.estimates), whatever the system is called: finite for every MARC
    system, the two-sensor ones included, NaN for ARC and PD."""
    from codegen import spec as systems_spec
    rows = engine.run(every_system)
    assert {r["controller"] for r in rows} == {s.name for s in systems_spec.SYSTEMS}
    for r in rows:
        law = systems_spec.get(r["controller"]).law
        est = {e.metric for e in law.estimates}
        for m in spec.ESTIMATION_METRICS:
            assert np.isfinite(r[m]) == (m in est), (r["controller"], m)
    assert any(spec.ESTIMATION_METRICS[0] in {e.metric for e in systems_spec.get(r["controller"]).law.estimates}
               and systems_spec.get(r["controller"]).two_sensors for r in rows)
