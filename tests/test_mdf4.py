"""MDF4 logs (asammdf): replay reads channels by name with their units and writes the
outputs with units and the master time; a CSV log and the same log as MF4 give bit-identical
outputs; another rate is refused (or resampled when asked); bad files are one line, exit 2."""
from __future__ import annotations

import csv

import numpy as np
import pytest

from codegen import cli, mdf4

asammdf = pytest.importorskip("asammdf")
from asammdf import MDF, Signal  # noqa: E402

UNITS = {"F_d": "N", "F": "N", "v_rel": "m/s"}


def _signals(n: int, T: float, seed: int = 3):
    rng = np.random.default_rng(seed)
    k = np.arange(n)
    t = k * T
    F_d = 600 * np.sin(2 * np.pi * 3 * t) + rng.normal(0, 5, n)
    F = 580 * np.sin(2 * np.pi * 3 * t - 0.1) + rng.normal(0, 5, n)
    v = 0.05 * np.cos(2 * np.pi * 1 * t)
    return t, {"F_d": F_d, "F": F, "v_rel": v}


def _csv(path, t, cols):
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t", *cols])
        for i in range(len(t)):
            w.writerow([repr(float(t[i]))] + [repr(float(cols[c][i])) for c in cols])


def _mf4(path, t, cols, units=UNITS, groups=None):
    """cols as channels with units; groups: [[names of group 0], [names of group 1], ...]."""
    m = MDF(version="4.10")
    for names in groups or [list(cols)]:
        m.append([Signal(np.asarray(cols[n], dtype=float), np.asarray(t, dtype=float), name=n,
                         unit=units.get(n, "")) for n in names])
    m.save(str(path), overwrite=True)
    m.close()


def _read_csv(path):
    rows = list(csv.reader(path.open()))
    return rows[0], np.array(rows[1:], dtype=float)


def _read_mf4(path):
    m = MDF(str(path))
    names = [ch.name for ch in m.groups[0].channels]
    out = {n: m.get(n) for n in names if n != "time"}
    t = m.get_master(0)
    units = {n: s.unit for n, s in out.items()}
    tunit = m.groups[0].channels[[c.name for c in m.groups[0].channels].index("time")].unit
    m.close()
    return t, {n: s.samples for n, s in out.items()}, units, tunit


def _replay(*args):
    return cli.main(["replay", "--controller", "marc", *map(str, args)])


def test_csv_and_the_same_log_as_mf4_give_bit_identical_outputs(tmp_path, model):
    T = model.block("marc").defaults()["T"]
    n = mdf4.CHUNK * 2 + 1234           # several blocks: the state carries over
    t, cols = _signals(n, T)
    log_csv, log_mf4 = tmp_path / "log.csv", tmp_path / "log.mf4"
    _csv(log_csv, t, cols)
    _mf4(log_mf4, t, cols)
    assert _replay("--input", log_csv, "--output", tmp_path / "a.csv") == 0
    assert _replay("--input", log_mf4, "--output", tmp_path / "b.mf4") == 0
    assert _replay("--input", log_mf4, "--output", tmp_path / "c.csv") == 0
    assert _replay("--input", log_csv, "--output", tmp_path / "d.mf4") == 0
    header, a = _read_csv(tmp_path / "a.csv")
    _, c = _read_csv(tmp_path / "c.csv")
    assert a.shape == (n, len(header)) and a.tobytes() == c.tobytes()
    block = model.block("marc")
    for name in ("b.mf4", "d.mf4"):
        tb, ys, units, tunit = _read_mf4(tmp_path / name)
        assert tb.tobytes() == a[:, 0].tobytes() and tunit == "s"
        assert list(ys) == block.names("outputs")
        for j, s in enumerate(block.outputs):
            col = a[:, header.index(s.name)]
            # a fault word or flag is a uint32 channel (its C type), its values those of the CSV
            assert ys[s.name].dtype == (np.uint32 if s.is_int else np.float64), (name, s.name)
            assert ys[s.name].astype(float).tobytes() == col.tobytes(), (name, s.name)
            assert units[s.name] == s.unit, s.name


def test_another_rate_is_refused_with_the_rate_and_resampled_when_asked(tmp_path, model, capsys):
    T = model.block("marc").defaults()["T"]
    n = 4000
    t, cols = _signals(n, T / 2)            # twice the rate: every other sample is at k T
    log = tmp_path / "fast.mf4"
    _mf4(log, t, cols)
    out = tmp_path / "out.mf4"
    assert _replay("--input", log, "--output", out) == 2
    err = capsys.readouterr().err
    assert "10000 Hz" in err and "--resample" in err and "fast.mf4" in err and not out.exists()
    assert _replay("--input", log, "--output", out, "--resample") == 0
    # the grid t_0 + k T falls on every other sample: the same as a CSV log of those
    slow = tmp_path / "slow.csv"
    _csv(slow, t[::2], {k: v[::2] for k, v in cols.items()})
    assert _replay("--input", slow, "--output", tmp_path / "slow_out.csv") == 0
    header, a = _read_csv(tmp_path / "slow_out.csv")
    tb, ys, _, _ = _read_mf4(out)
    assert len(tb) == len(a) == n // 2
    for name in ys:        # fault words and flags: uint32 channels of the same values
        assert ys[name].astype(float).tobytes() == a[:, header.index(name)].tobytes(), name


def test_channels_in_two_groups_on_one_time_base(tmp_path, model, capsys):
    T = model.block("marc").defaults()["T"]
    t, cols = _signals(500, T)
    one, two = tmp_path / "one.mf4", tmp_path / "two.mf4"
    _mf4(one, t, cols)
    _mf4(two, t, cols, groups=[["F_d", "F"], ["v_rel"]])
    assert _replay("--input", one, "--output", tmp_path / "one.csv") == 0
    assert _replay("--input", two, "--output", tmp_path / "two.csv") == 0
    assert (tmp_path / "one.csv").read_bytes() == (tmp_path / "two.csv").read_bytes()
    # groups on different time bases: refused, or resampled when asked
    m = MDF(version="4.10")
    m.append([Signal(cols["F_d"], t, name="F_d", unit="N"), Signal(cols["F"], t, name="F", unit="N")])
    m.append([Signal(cols["v_rel"], t + T / 3, name="v_rel", unit="m/s")])
    shifted = tmp_path / "shifted.mf4"
    m.save(str(shifted), overwrite=True)
    m.close()
    assert _replay("--input", shifted, "--output", tmp_path / "s.csv") == 2
    err = capsys.readouterr().err
    assert "different time bases" in err and "--resample" in err and not (tmp_path / "s.csv").exists()
    assert _replay("--input", shifted, "--output", tmp_path / "s.csv", "--resample") == 0


def _bad(tmp_path, capsys, log, *needles, extra=()):
    out = tmp_path / "out.mf4"
    assert _replay("--input", log, "--output", out, *extra) == cli.EXIT_BAD_INPUT
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and len(err) <= 300 and err.startswith("marc-codegen: error: "), err
    for n in needles:
        assert n in err, (n, err)
    assert not out.exists() and not list(tmp_path.glob(".out.mf4.*")), "nothing written"


def test_bad_mf4_logs_are_one_line_exit_2_nothing_written(tmp_path, model, capsys):
    T = model.block("marc").defaults()["T"]
    t, cols = _signals(300, T)
    f = tmp_path / "missing.mf4"
    _mf4(f, t, {"F_d": cols["F_d"], "F": cols["F"]})
    _bad(tmp_path, capsys, f, "missing.mf4", "no channel 'v_rel'")
    f = tmp_path / "none.mf4"
    _mf4(f, t, {"speed": cols["F"]}, units={"speed": "km/h"})
    _bad(tmp_path, capsys, f, "none.mf4", "no channel 'F_d', 'F', 'v_rel'", "speed")
    f = tmp_path / "twice.mf4"
    _mf4(f, t, cols, groups=[["F_d", "F", "v_rel"], ["F"]])
    _bad(tmp_path, capsys, f, "twice.mf4", "2 channels named 'F'")
    f = tmp_path / "kilo.mf4"
    _mf4(f, t, cols, units={**UNITS, "F": "kN"})
    _bad(tmp_path, capsys, f, "kilo.mf4", "channel 'F' is in 'kN'", "in 'N'")
    f = tmp_path / "nounit.mf4"
    _mf4(f, t, cols, units={"F_d": "N", "F": "N"})
    _bad(tmp_path, capsys, f, "nounit.mf4", "channel 'v_rel' is in 'no unit'")
    good = tmp_path / "good.mf4"
    _mf4(good, t, cols)
    data = good.read_bytes()
    for frac in (0.3, 0.9):
        cut = tmp_path / f"cut{int(frac * 10)}.mf4"
        cut.write_bytes(data[:int(len(data) * frac)])
        _bad(tmp_path, capsys, cut, cut.name, "not a readable MDF file")
    junk = tmp_path / "junk.mf4"
    junk.write_bytes(b"MDF     4.10    " + b"\0" * 100)
    _bad(tmp_path, capsys, junk, "junk.mf4", "not a readable MDF")
    _bad(tmp_path, capsys, tmp_path / "absent.mf4", "absent.mf4", "no such log file")
    empty = tmp_path / "empty.mf4"
    _mf4(empty, np.zeros(0), {k: np.zeros(0) for k in cols})
    _bad(tmp_path, capsys, empty, "empty.mf4", "no samples")
    csv_log = tmp_path / "log.csv"
    _csv(csv_log, t, cols)
    _bad(tmp_path, capsys, csv_log, "--resample", extra=("--resample",))


def test_a_bad_file_leaves_one_line_on_stderr_of_the_process(tmp_path):
    """asammdf's half-built objects must not complain at exit (a separate process)."""
    import subprocess
    import sys
    junk = tmp_path / "junk.mf4"
    junk.write_bytes(b"MDF     4.10    " + b"\0" * 100)
    r = subprocess.run([sys.executable, "-m", "codegen.cli", "replay", "--controller", "arc", "--input",
                        str(junk), "--output", str(tmp_path / "o.mf4")], capture_output=True, text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "junk.mf4" in r.stderr, r.stderr


def test_experiment_runs_as_mf4_logs_with_units(tmp_path, cfg):
    """The Rig's recorder writes each run's kept columns, with units and t = k T; the same run
    gives the same file name (a digest of its inputs), a search cell (record=False) none."""
    from codegen.experiments.rig import Rig
    rig = Rig.load(cfg)
    rig.recorder = mdf4.Recorder(tmp_path / "logs", rig.ext, rig.T)
    n = 3000
    t = np.arange(n) * rig.T
    exo = {"F_d": 500 * np.sin(2 * np.pi * 5 * t)}
    res = rig.run("marc", exo, n, columns=("F_m", "x_sp", "theta_hat"))
    full = rig.run("arc", exo, n)
    rig.run("marc", exo, n, columns=("F_m",), record=False)
    files = sorted((tmp_path / "logs").glob("*.mf4"))
    assert len(files) == 2
    marc_file = next(f for f in files if f.name.startswith("marc-"))
    tb, ys, units, tunit = _read_mf4(marc_file)
    assert tb.tobytes() == (np.arange(n, dtype=float) * rig.T).tobytes() and tunit == "s"
    assert set(ys) == {"F_m", "x_sp", "theta_hat"}
    assert units == {"F_m": "N", "x_sp": "m", "theta_hat": "1"}
    for k in ys:
        assert ys[k].tobytes() == np.asarray(res[k], dtype=float).tobytes()
    arc_file = next(f for f in files if f.name.startswith("arc-"))
    _, ys, units, _ = _read_mf4(arc_file)
    assert set(ys) == {k for k in full if "." in k} and units["ctrl.i_sv"] == "A"
    rig.run("marc", exo, n, columns=("F_m", "x_sp", "theta_hat"))        # the same run, the same name
    assert sorted((tmp_path / "logs").glob("*.mf4")) == files


T_STUDY = """
[study]
controllers = ["lqg_marc"]
duration = 0.2
seed = 3
[grid.sample.T]
values = [1.0e-4, 4.0e-4]
"""


def test_study_replay_writes_the_case_log_as_mf4(tmp_path, capsys):
    pq = pytest.importorskip("pyarrow.parquet")
    f = tmp_path / "s.toml"
    f.write_text(T_STUDY)
    out = tmp_path / "out"
    assert cli.main(["study", "run", "--config", str(f), "--out", str(out), "--no-plots"]) == 0
    for fmt in ("parquet", "mf4"):
        assert cli.main(["study", "replay", "--config", str(f), "--out", str(out), "--case", "1",
                         "--log-format", fmt]) == 0
    capsys.readouterr()
    ref = pq.read_table(out / "replay" / "case-000000001-lqg_marc.parquet").to_pydict()
    tb, ys, units, tunit = _read_mf4(out / "replay" / "case-000000001-lqg_marc.mf4")
    assert set(ys) == set(ref) and len(tb) == len(ref["ctrl.x_sp"]) == 500     # 0.2 s at T = 4e-4 s
    assert tb.tobytes() == (np.arange(500, dtype=float) * 4.0e-4).tobytes() and tunit == "s"
    # fault words and flags (the model's integer fields: started, fault, fault_id, excited,
    # and the rig's valve_lag if logged): uint32 channels of the same values
    words = {"xc.started", "ctrl.fault", "ctrl.fault_id", "ctrl.excited"}
    assert {k for k in ys if ys[k].dtype == np.uint32} == words & set(ys) and words <= set(ys)
    for k in ys:
        assert ys[k].dtype == (np.uint32 if k in words else np.float64), k
        assert ys[k].astype(float).tobytes() == np.asarray(ref[k], dtype=float).tobytes(), k
    assert units["plant.acc_c"] == "m/s^2" and units["ctrl.F_d"] == "N" and units["x.F_a"] == "N"
