"""The benchmark's quick form: it runs, its numbers are sane and its counts repeat.

No timing thresholds: times are only required to be positive and finite.
"""
import json
import math

import pytest

from codegen import bench, cli

# One whole `bench --quick` (about a minute): CI's second, serial pass (pyproject, "slow").
pytestmark = pytest.mark.slow

TIMED = ("cffi_step", "cffi_raw_step", "cffi_run", "casadi_call", "casadi_mapaccum",
         "casadi_jit_call", "casadi_jit_mapaccum")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """One quick run through the command line (the expensive part of this module: every
    test below reads it; test_counts_repeatable measures its counts a second time)."""
    a = tmp_path_factory.mktemp("bench_a")
    assert cli.main(["bench", "--quick", "--out", str(a)]) == 0
    return [json.loads((a / "bench.json").read_text())], a


def _sections(res):
    for name, r in res["controllers"].items():
        for key, v in r.items():
            if isinstance(v, dict):
                yield name, key, v


def _positive(x):
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0


def test_quick_run_writes_json_and_markdown(runs, model):
    (res,), out = runs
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
    (res,), _ = runs
    for name, r in res["controllers"].items():
        assert _positive(r["sample_period_s"])
        for key in TIMED:
            if "skipped" not in r[key]:
                assert _positive(r[key]["ns_per_step"]), (name, key)
        c = r["c_harness"]
        if "skipped" not in c:
            assert _positive(c["batch_ns"]), name
            for k in ("median_ns", "p99_ns"):
                # a step shorter than the timer's own cost (the PD law: a few ns) times
                # as 0 one step at a time; the batch still resolves it
                ok = _positive(c[k]) or (c["batch_ns"] < c["timer_overhead_ns"] and c[k] == 0.0)
                assert ok, (name, k, c[k], c["batch_ns"], c["timer_overhead_ns"])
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


def test_counts_repeatable(runs, ext, tmp_path):
    """The counting jobs again, on their own, on the same records: the same counts as
    in the quick run (for the controllers with a hand-written floor, which have the
    most branches)."""
    from codegen import generate
    from codegen.bench import records
    from codegen.bench.callgrind import callgrind_count
    from codegen.bench.cortex_m4f import m4_count, missing_tools
    from codegen.bench.host import build_host_harness
    (res,), _ = runs
    sz = bench.SIZES[True]
    files_d = generate.render_files(ext.model)
    files_f = generate.render_files(ext.model, generate.CBackend(precision="float"))
    counted = 0
    for name in ("marc", "lqg_marc"):
        r = res["controllers"][name]
        _, U = records.controller_record(ext, name, sz["rows"])
        if "skipped" not in r["callgrind"]:
            cg_in = tmp_path / f"{name}_cg.bin"
            records.write_inputs(U[:sz["cg_rows"]], ext.dtype, cg_in)
            exe = build_host_harness(files_d, name, tmp_path)
            again = callgrind_count(exe, name, cg_in, sz["cg_rows"], tmp_path)
            assert again.instructions_total == r["callgrind"]["instructions_total"], name
            counted += 1
        if "skipped" not in r["cortex_m4f_stress"] and missing_tools() is None:
            block = ext.model.block(name)
            Us, theta = records.stress_record(block, U[:sz["m4_rows"]])
            again = m4_count(files_f, name, Us, block.defaults()["T"], tmp_path, theta=theta, tag="_again")
            for f in ("insns_total", "insns_per_step_min", "insns_per_step_max", "text_bytes",
                      "step_stack_bytes"):
                assert getattr(again, f) == r["cortex_m4f_stress"][f], (name, f)
            counted += 1
    if not counted:
        pytest.skip("no deterministic counts: " + "; ".join(
            f"{k}: {v['skipped']}" for _, k, v in _sections(res) if "skipped" in v))


def test_study_speedup_section(runs):
    """1 and 2 workers on the same cases, as a ratio; no timing threshold."""
    for res in runs[0]:          # the one quick run
        s = res["study_speedup"]
        assert "error" not in s, s
        assert s["workers"] == 2 and s["cases"] == bench.SIZES[True]["study_cases"]
        assert _positive(s["serial_s"]) and _positive(s["parallel_s"])
        assert s["speedup"] == s["serial_s"] / s["parallel_s"]
        assert s["rows_identical"] is True
    md = (runs[1] / "bench.md").read_text()
    assert f"| serial, 1 worker | {runs[0][0]['study_speedup']['serial_s']:.2f} | 1.00 |" in md


def test_section_times_travel_in_the_result(runs):
    (a,), _ = runs
    jobs = {"build_host_harness", "host_c_timing", "cffi_paths", "casadi_paths", "closed_loop",
            "closed_loop_long", "callgrind_count", "m4_count", "study_speedup"}
    for res in (a,):
        assert all(_positive(v) for v in res["section_s"].values())
        skipped = {k for _, k, v in _sections(res) if "skipped" in v}
        left_out = ({"callgrind_count"} if "callgrind" in skipped else set()) | \
                   ({"m4_count"} if "cortex_m4f" in skipped else set())
        assert jobs - left_out <= set(res["section_s"])


def test_bench_md_renders_again_from_bench_json(runs):
    """bench.json keeps the model's controller order: the saved JSON renders bench.md again."""
    (res,), out = runs
    again = bench.markdown(bench.BenchResult.from_json(json.loads((out / "bench.json").read_text())))
    assert again == (out / "bench.md").read_text()


def test_each_job_runs_alone(ext, tmp_path):
    """The jobs are independent modules: each one runs on its own inputs."""
    from codegen.bench import cffi_paths, closed_loop, common, records, results
    name = ext.model.controllers[0].name
    _, U = records.controller_record(ext, name, 100)
    sec = common.Sections()
    paths = sec(cffi_paths.cffi_paths, ext, name, U, 40)
    cl = sec(closed_loop.closed_loop, ext, name, 200)
    assert set(paths) == {"cffi_step", "cffi_raw_step", "cffi_run"}
    assert all(isinstance(p, results.PathTiming) and _positive(p.ns_per_step) for p in paths.values())
    assert isinstance(cl, results.ClosedLoop) and _positive(cl.c_steps_per_s)
    assert set(sec.seconds) == {"cffi_paths", "closed_loop"}
    failed = sec(closed_loop.closed_loop, ext, "no_such_controller", 10)
    assert isinstance(failed, results.Failed) and failed.error


def test_no_module_global_mutable_state():
    import importlib
    import pkgutil
    import types
    import codegen.bench as pkg
    for m in pkgutil.iter_modules(pkg.__path__):
        mod = importlib.import_module(f"codegen.bench.{m.name}")
        for k, v in vars(mod).items():
            if not k.startswith("__"):
                assert not isinstance(v, (dict, list, set, bytearray)) or isinstance(v, types.MappingProxyType), \
                    f"codegen.bench.{m.name}.{k}"


def test_m4_cycle_costs_follow_the_trm():
    """A few rows of the Cortex-M4 TRM (Tables 3-1, 7-1) through m4_cycles.cost:
    (cycles, more when taken, pipelined load/store, literal)."""
    from codegen.bench.m4_cycles import REFILL, cost
    assert cost("vdiv.f32", "s15, s14, s13") == (14, 0, 0, 0)
    assert cost("vsqrt.f32", "s0, s0") == (14, 0, 0, 0)
    assert cost("vmla.f32", "s0, s1, s2") == (3, 0, 0, 0)
    assert cost("vadd.f32", "s0, s1, s2") == (1, 0, 0, 0)
    assert cost("vmovhi.f32", "s15, s13") == (1, 0, 0, 0)
    assert cost("vmov", "r0, r1, d0") == (2, 0, 0, 0)
    assert cost("ldr.w", "r2, [r0, #216]") == (2, 0, 1, 0)
    assert cost("ldr", "r3, [pc, #208]") == (2, 0, 1, 1)
    assert cost("vldr", "s13, [pc, #332]") == (2, 0, 0, 1)
    assert cost("strd", "r0, r1, [sp]") == (3, 0, 0, 0)
    assert cost("push", "{r4, r5, r6, r7, lr}") == (6, 0, 0, 0)
    assert cost("vpush", "{d8-d15}") == (17, 0, 0, 0)
    assert cost("pop", "{r4, r5, r6, r7, pc}") == (6, REFILL, 0, 0)
    assert cost("bl", "0 <tanhf>") == (1, REFILL, 0, 0)
    assert cost("bgt.n", "14a <marc_step+0x14a>") == (1, REFILL, 0, 0)
    assert cost("cbnz", "r3, 1c") == (1, REFILL, 0, 0)
    assert cost("orrlt.w", "r7, r7, #2") == (1, 0, 0, 0)
    assert cost("sdiv", "r0, r1, r2") == (12, 0, 0, 0)


def test_cycle_estimate_is_at_least_the_instructions(runs):
    """Every instruction issues in a cycle or more; wait states only add; the worst
    step is at least the mean."""
    (res,), _ = runs
    seen = 0
    for name, r in res["controllers"].items():
        for key in ("cortex_m4f", "cortex_m4f_stress"):
            m = r[key]
            if "skipped" in m:
                continue
            seen += 1
            assert m["cycles_per_step_mean"] >= m["insns_per_step_mean"], (name, key)
            assert m["cycles_per_step_max"] >= m["insns_per_step_max"], (name, key)
            assert m["cycles_flash_per_step_mean"] >= m["cycles_per_step_mean"], (name, key)
            assert m["cycles_per_step_max"] >= m["cycles_per_step_mean"], (name, key)
            assert 0 < m["load_worst_cycles"] <= m["load_worst_cycles_flash"] < 1, (name, key)
    if not seen:
        pytest.skip("no Cortex-M4F counts: " + r["cortex_m4f"]["skipped"])


def test_jit_paths_measured_outside_quick(runs, ext, tmp_path):
    """--quick records the JIT rows as its choice (the run still exits 0, asserted by the
    fixture); the full bench's JIT job, run here on one controller, measures them and
    matches the generated C."""
    from codegen.bench import records
    from codegen.bench.casadi_paths import JIT_QUICK, casadi_paths
    (res,), _ = runs
    for r in res["controllers"].values():
        assert r["casadi_jit_call"] == {"skipped": JIT_QUICK} == r["casadi_jit_mapaccum"]
    name = ext.model.controllers[0].name
    _, U = records.controller_record(ext, name, 200)
    paths = casadi_paths(ext, name, U, 40, tmp_path, jit=True)
    for key in ("casadi_jit_call", "casadi_jit_mapaccum"):
        assert _positive(paths[key].ns_per_step) and _positive(paths[key].compile_s), key
    assert paths["casadi_jit_mapaccum"].max_abs_diff_vs_c <= 1e-6
