"""The benchmark's quick form: it runs, its numbers are sane and its counts repeat.

No timing thresholds: times are only required to be positive and finite.
"""
import json
import math

import pytest

from codegen import bench, cli

TIMED = ("cffi_step", "cffi_raw_step", "cffi_run", "casadi_call", "casadi_mapaccum",
         "casadi_jit_call", "casadi_jit_mapaccum")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two quick runs: the first through the command line, the second through bench.run."""
    a = tmp_path_factory.mktemp("bench_a")
    b = tmp_path_factory.mktemp("bench_b")
    assert cli.main(["bench", "--quick", "--out", str(a)]) == 0
    bench.run(b, quick=True)
    return [json.loads((d / "bench.json").read_text()) for d in (a, b)], a


def _sections(res):
    for name, r in res["controllers"].items():
        for key, v in r.items():
            if isinstance(v, dict):
                yield name, key, v


def _positive(x):
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def test_quick_run_writes_json_and_markdown(runs, model):
    (res, _), out = runs
    assert res["quick"] is True
    assert sorted(res["controllers"]) == sorted(c.name for c in model.controllers)
    md = (out / "bench.md").read_text()
    assert "marc-codegen bench --quick" in md
    for c in model.controllers:
        assert f"| {c.name} " in md or f" {c.name} |" in md
    for name, key, v in _sections(res):
        assert "error" not in v, (name, key, v["error"])
        if "skipped" in v:   # never silent: a reason, and the table says so
            assert v["skipped"] and "skipped: " + v["skipped"] in md


def test_numbers_positive(runs):
    (res, _), _ = runs
    for name, r in res["controllers"].items():
        assert _positive(r["sample_period_s"])
        for key in TIMED:
            if "skipped" not in r[key]:
                assert _positive(r[key]["ns_per_step"]), (name, key)
        c = r["c_harness"]
        if "skipped" not in c:
            for k in ("median_ns", "p99_ns", "batch_ns"):
                assert _positive(c[k]), (name, k)
            assert c["p99_ns"] >= c["median_ns"]
            assert c["checksum_matches_cffi"], "harness computes what the binding computes"
            assert all(_positive(v) for v in r["ratios_to_c"].values())
        for key in ("casadi_mapaccum", "casadi_jit_mapaccum"):
            if "skipped" not in r[key]:
                assert r[key]["max_abs_diff_vs_c"] <= 1e-6, (name, key)
        cl = r["closed_loop"]
        assert _positive(cl["c_steps_per_s"]) and _positive(cl["casadi_steps_per_s"])
        if "skipped" not in r["callgrind"]:
            assert _positive(r["callgrind"]["instructions_per_step"])
        m4 = r["cortex_m4f"]
        if "skipped" not in m4:
            for k in ("insns_per_step_min", "insns_per_step_mean", "text_bytes",
                      "step_stack_bytes", "load_worst_cpi_assumed"):
                assert _positive(m4[k]), (name, k)
            assert m4["load_worst_cpi_assumed"] < 1.0
            assert m4["double_helpers"] == [], "float build must not call soft double"


def test_counts_repeatable(runs):
    (a, b), _ = runs
    counted = 0
    for name in a["controllers"]:
        ra, rb = a["controllers"][name], b["controllers"][name]
        for key, fields in (("callgrind", ("instructions_total",)),
                            ("cortex_m4f", ("insns_total", "insns_per_step_min",
                                            "insns_per_step_max", "text_bytes",
                                            "step_stack_bytes"))):
            if "skipped" in ra[key]:
                continue
            counted += 1
            for f in fields:
                assert ra[key][f] == rb[key][f], (name, key, f)
    if not counted:
        pytest.skip("no deterministic counts: " + "; ".join(
            f"{k}: {v['skipped']}" for _, k, v in _sections(a) if "skipped" in v))
