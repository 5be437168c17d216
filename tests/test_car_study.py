"""The full-car study (codegen/car/study.py): its file's rules, cases that depend on
(study, i) only, serial and 2 processes giving the same rows bit for bit, Parquet,
the summary and plots, and metrics recomputed from a case's log."""
import math

import numpy as np
import pytest

from codegen import cli, comfort
from codegen.car import metrics, study as car_study
from codegen.models.car import CORNERS

STUDY = """
[car_study]
controllers = ["car_lq_arc", "car_lq_marc", "car_sky_arc", "car_sky_marc"]
duration = 1.0
skip = 0.2
seed = 7
replicates = 2
road_class = ["B", "D"]
speed = [15.0]
coherence = 0.5

[car_study.spread]
beta = 0.3
k_f = 0.5
"""


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    # named car.toml with the default car: the same generated files as tests/test_car.py's
    path = tmp_path_factory.mktemp("cs") / "car.toml"
    path.write_text(STUDY)
    return car_study.load(path)


BAD = [
    ("unknown key", "[car_study]\nspeeds = [10.0]\n", "car_study.speeds", "unknown key"),
    ("class", "[car_study]\nroad_class = [\"Z\"]\n", "car_study.road_class", "ISO 8608 class"),
    ("speed", "[car_study]\nspeed = [0.0]\n", "car_study.speed", "must be > 0"),
    ("controller", "[car_study]\ncontrollers = [\"lq_marc\"]\n", "car_study.controllers", "not a car system"),
    ("spread key", "[car_study]\n[car_study.spread]\nm_s = 0.1\n", "car_study.spread.m_s", "not a corner value"),
    ("spread size", "[car_study]\n[car_study.spread]\nbeta = 1.0\n", "car_study.spread.beta", "must be < 1"),
    ("coherence", "[car_study]\ncoherence = 2.0\n", "car_study.coherence", "[0, 1]"),
    ("quarter", "[codegen]\nsystems = \"quarter\"\n[car_study]\n", "codegen.systems", "car systems"),
    ("long", "[car_study]\nduration = 500.0\n", "car_study.duration", "at most"),
    ("vehicle rule", "[vehicle]\ncg_x = 9.0\n[car_study]\n", "vehicle.cg_x", "between the axles"),
]


@pytest.mark.parametrize("name,text,key,rule", BAD, ids=[b[0] for b in BAD])
def test_bad_car_study_files_are_refused(tmp_path, capsys, name, text, key, rule):
    path = tmp_path / "s.toml"
    path.write_text(text)
    out = tmp_path / "out"
    code = cli.main(["study", "run", "--config", str(path), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and len(err[0]) <= 300, err
    assert key in err[0] and rule in err[0], err[0]
    assert not out.exists()


def test_a_case_is_its_grid_point_and_its_own_draws(small):
    assert small.n == 4
    v = [car_study.values(small, i) for i in range(4)]
    assert [(x["road_class"], x["speed"], x["replicate"]) for x in v] == [
        ("B", 15.0, 0), ("B", 15.0, 1), ("D", 15.0, 0), ("D", 15.0, 1)]
    assert all(0.7 <= x[f"{c}.beta"] <= 1.3 and 0.5 <= x[f"{c}.k_f"] <= 1.5 for x in v for c in CORNERS)
    assert len({x["fl.beta"] for x in v} | {x["rr.beta"] for x in v}) == 8     # drawn per corner and case
    # a study with more cases draws the same values for the first ones
    more = car_study.parse(STUDY.replace('speed = [15.0]', 'speed = [15.0, 25.0]'), small.source)
    assert [car_study.values(more, i)[f"{c}.beta"] for i in range(4) for c in CORNERS] == [
        x[f"{c}.beta"] for x in v for c in CORNERS]


@pytest.mark.slow      # a worker pool (CI runs it in the serial pass)
def test_serial_and_two_processes_give_the_same_rows(small, tmp_path):
    from codegen.study.engine import executor_for
    serial = car_study.run(small, out=tmp_path / "s")
    with executor_for("processes:2") as ex:
        two = car_study.run(small, executor=ex, out=tmp_path / "p")
    assert len(serial) == 4 * 4
    for a, b in zip(serial, two):
        assert a.keys() == b.keys()
        for k in a:
            assert np.float64(a[k]).tobytes() == np.float64(b[k]).tobytes() if isinstance(a[k], float) else a[k] == b[k]
    assert all(r["stable"] for r in serial)
    from codegen.study import results
    t = results.read(tmp_path / "s")
    assert t.num_rows == 16 and {"a_v", "dtl_rr", "fl.beta", "road_class"} <= set(t.column_names)
    text = car_study.write_report(tmp_path / "s", small, figures=True)
    assert "| car_sky_marc | a_v |" in text and "| D | 15 |" in text
    assert (tmp_path / "s" / "car_a_v_vs_speed.png").stat().st_size > 1000
    # resume: nothing left to do, the same rows
    again = car_study.run(small, out=tmp_path / "s", resume=True)
    assert again == []
    with pytest.raises(Exception, match="already holds results"):
        car_study.run(small, out=tmp_path / "s")


def test_the_metrics_are_those_of_the_log(small):
    """A case's row against its full log: the ISO 2631-1 values, the travel and the
    dynamic tyre load computed again from the columns, whole-record."""
    job, _ = car_study.prepare(small)
    (row, log), = car_study.run_case(job, 2, ["car_sky_marc"], keep_log=True)
    col = {n: j for j, n in enumerate(job.loops["car_sky_marc"].log)}
    T, skip = job.T, int(round(small.skip / job.T))
    a = {ax: comfort.weighted_rms(w, log[:, col[f"plant.{name}"]], T, skip)
         for ax, w, name in (("z", "Wk", "acc_z"), ("pitch", "We", "acc_pitch"), ("roll", "We", "acc_roll"))}
    assert row["a_wz"] == pytest.approx(a["z"], rel=1e-12)
    assert row["a_v"] == pytest.approx(math.sqrt(a["z"] ** 2 + (0.4 * a["pitch"]) ** 2 + (0.63 * a["roll"]) ** 2),
                                       rel=1e-12)
    p = car_study.plant_params(job, car_study.values(small, 2))
    for c in CORNERS:
        s = log[skip:, col[f"plant.{c}_stroke"]]
        assert row[f"travel_{c}"] == pytest.approx(np.sqrt(np.mean(s ** 2)), rel=1e-12)
        load = (job.static_mass[c] + p[f"{c}_m_us"]) * metrics.G
        dtl = np.sqrt(np.mean((p[f"{c}_k_us"] * log[skip:, col[f"plant.{c}_tyre"]]) ** 2)) / load
        assert row[f"dtl_{c}"] == pytest.approx(dtl, rel=1e-12)
        # the spread reached the rig: this corner's bulk modulus is its factor times the nominal
        assert p[f"{c}_beta"] == job.corners[c]["beta"] * row[f"{c}.beta"]
    assert row["peak_travel"] == max(np.max(np.abs(log[skip:, col[f"plant.{c}_stroke"]])) for c in CORNERS)


def test_a_quarter_car_study_of_the_car_systems_is_refused(tmp_path, capsys):
    path = tmp_path / "q.toml"
    path.write_text('[codegen]\nsystems = "car"\n[study]\ncontrollers = ["lq_marc"]\n')
    assert cli.main(["study", "run", "--config", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("marc-codegen: error: codegen.systems: a [study] file runs the quarter car's")
