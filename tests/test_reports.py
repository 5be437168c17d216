"""bench.md and REPORT.md rendered from the committed JSON results through the templates.

The expected cells are worked out here from the JSON numbers (the documented rule:
three significant digits below 100, whole numbers from 100 to 1e5, e-notation above;
ratios and CPU loads recomputed from their inputs), never taken from the renderer.
"""
import copy
import dataclasses
import json
from pathlib import Path

import pytest

from codegen import bench
from codegen.bench import results
from codegen.experiments import report
from codegen.experiments.results import Experiments

ROOT = Path(__file__).resolve().parents[1]
BENCH_JSON = ROOT / "bench" / "results" / "bench.json"
EXP = ROOT / "docs" / "results" / "experiments"
HOST = "Host, ns per step (lower is better; (xN) = N times the generated C harness's batch figure)"


def num(v, digits=3):
    if v >= 1e5:
        return format(v, ".3g")
    if v >= 100:
        return str(int(round(v)))
    return format(v, f".{digits}g")


def tables(md: str) -> dict:
    """{heading: [{row label: [cells]} per table]} of the tables under each ### or ## heading."""
    out, heading, prev = {}, None, ""
    for line in md.splitlines():
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
            out[heading] = []
        elif line.startswith("|") and heading is not None:
            if not prev.startswith("|"):
                out[heading].append({})
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            out[heading][-1][cells[0]] = cells[1:]
        prev = line
    return out


def table(md: str, heading: str, k: int = 0) -> dict:
    return tables(md)[heading][k]


@pytest.fixture(scope="module")
def saved():
    return json.loads(BENCH_JSON.read_text())


def _render(d):
    return bench.markdown(results.BenchResult.from_json(d))


def test_bench_json_round_trips_through_the_dataclasses(saved):
    r = results.BenchResult.from_json(saved)
    assert dataclasses.is_dataclass(r) and r.to_json() == saved
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.elapsed_s = 0.0
    c = next(iter(r.controllers.values()))
    assert isinstance(c.cortex_m4f, results.CortexM4F) and isinstance(c.cffi_run, results.PathTiming)


def test_bench_md_from_the_saved_json(saved):
    md = _render(saved)
    names = list(saved["controllers"])
    C = saved["controllers"]
    assert md.splitlines()[0] == (f"Produced by `{saved['command']}` (marc-codegen "
                                  f"{saved['machine']['marc_codegen']}, CasADi {saved['machine']['casadi']}) "
                                  f"in {round(saved['elapsed_s'])} s.")
    host = table(md, HOST)
    loop = table(md, "Closed loop (plant + controller), steps per second")
    counts = table(md, "Deterministic instruction counts per step")
    assert host["path"] == names and loop[""] == names and counts[""] == names
    assert host["generated C, harness, median"] == [num(C[n]["c_harness"]["median_ns"]) for n in names]
    assert host["generated C, harness, p99"] == [num(C[n]["c_harness"]["p99_ns"]) for n in names]
    assert host["cffi, batch `Controller.run`"] == [
        f"{num(C[n]['cffi_run']['ns_per_step'])} (x{num(C[n]['cffi_run']['ns_per_step'] / C[n]['c_harness']['batch_ns'])})"
        for n in names]
    assert host["CasADi, call per step"][0].startswith(num(C[names[0]]["casadi_call"]["ns_per_step"]) + " (x")
    assert host["`Controller.step` / raw `lib.<ctrl>_step` (wrapper overhead)"] == [
        num(C[n]["cffi_step"]["ns_per_step"] / C[n]["cffi_raw_step"]["ns_per_step"]) for n in names]
    assert loop["C / CasADi"] == [num(C[n]["closed_loop"]["c_steps_per_s"] / C[n]["closed_loop"]["casadi_steps_per_s"])
                                  for n in names]
    assert counts["Cortex-M4F, controller .text [bytes]"] == [str(C[n]["cortex_m4f"]["text_bytes"]) for n in names]
    assert counts["Cortex-M4F, `<ctrl>_step` stack [bytes]"] == [
        f"{C[n]['cortex_m4f']['stack'][n + '_step']['bytes']} ({C[n]['cortex_m4f']['stack'][n + '_step']['kind']})"
        for n in names]
    # the count rows carry 5 significant digits (a step under 100 instructions, pd's
    # 68.9995, shows them)
    assert counts["host x86-64, callgrind Ir (inclusive, double)"] == [
        num(C[n]["callgrind"]["instructions_total"] / C[n]["callgrind"]["steps"], 5) for n in names]
    assert counts["Cortex-M4F, stress record (tails, faults), worst step"] == [
        num(C[n]["cortex_m4f_stress"]["insns_per_step_max"], 5) for n in names]
    m4 = {n: C[n]["cortex_m4f"] for n in names}
    assert counts["CPU load at 1/T, 168 MHz, worst step, CPI 1.5 (assumed)"] == [
        num(100 * m4[n]["insns_per_step_max"] * 1.5 / (168e6 * C[n]["sample_period_s"])) + " %" for n in names]
    assert counts["Cortex-M4F, double-precision helpers called"] == ["none"] * len(names)
    sz = saved["sizes"]
    assert f"{sz['passes']} passes over a {sz['rows']}-step closed-loop input record" in md
    assert f"({sz['py_steps']} calls)" in md


def test_bench_md_hand_written_floor(saved):
    """The generated step beside the hand-written one: both figures and their ratio
    (two decimals), worked out from the JSON; the outputs compared on both sides."""
    hands = {n: c for n, c in saved["controllers"].items() if "hand" in c}
    assert "marc" in hands, "the saved bench has the hand-written floor"
    t = next(v[0] for k, v in tables(_render(saved)).items() if k.startswith("The generated step and the hand"))
    assert t[""] == [x for n in hands for x in (f"{n} generated", f"{n} hand-written", "generated / hand-written")]
    for i, (n, c) in enumerate(hands.items()):
        h, cells = c["hand"], {k: v[3 * i:3 * i + 3] for k, v in t.items()}
        for row, gen, hv in (
                ("host x86-64, callgrind Ir per step (double)", c["callgrind"]["instructions_per_step"],
                 h["callgrind_ir_per_step"]),
                ("Cortex-M4F, mean (float)", c["cortex_m4f"]["insns_per_step_mean"], h["m4_mean"]),
                ("Cortex-M4F, stress record, worst step", c["cortex_m4f_stress"]["insns_per_step_max"],
                 h["m4_stress_worst"]),
                ("Cortex-M4F, step function [bytes]", c["cortex_m4f"]["step_text_bytes"], h["m4_step_text_bytes"]),
                ("Cortex-M4F, step stack [bytes]", c["cortex_m4f"]["stack"][n + "_step"]["bytes"],
                 h["m4_step_stack_bytes"])):
            assert cells[row] == [num(float(gen), 5), num(float(hv), 5), f"{gen / hv:.2f}"], row
        assert h["identical_host"] and h["identical_m4"] and h["identical_m4_stress"]
        assert cells["outputs identical (host record; M4F record; M4F stress record)"][0] == "yes; yes; yes"


def test_bench_md_study_section(saved):
    s = saved.get("study_speedup")
    if s is None:   # a JSON saved before the section existed renders without it
        assert "Study engine" not in _render(saved)
        s = {"study": "x.toml", "cases": 40, "controllers": ["a", "b"], "duration_s": 10.0, "extension": "e",
             "cpu_ms_per_case": 31.0, "c_ms_per_case": 20.0, "serial_s": 2.4, "parallel_s": 1.5,
             "workers": 2, "scheduler": "Dask LocalCluster, 2 workers", "speedup": 1.6,
             "rows_identical": True, "cpus": 2, "load_average": 2.0}
        saved = {**saved, "study_speedup": s}
    rows = next(v[0] for k, v in tables(_render(saved)).items() if k.startswith("Study engine"))
    assert rows["serial, 1 worker"] == [f"{s['serial_s']:.2f}", "1.00"]
    assert rows[s["scheduler"]] == [f"{s['parallel_s']:.2f}", f"{s['serial_s'] / s['parallel_s']:.2f}"]


def test_bench_md_shows_skipped_and_failed_sections(saved):
    d = copy.deepcopy(saved)
    names = list(d["controllers"])
    a = d["controllers"][names[0]]
    a["cortex_m4f"] = {"skipped": "qemu-system-arm not found (Debian: apt install qemu-system-arm)"}
    a["cffi_step"] = {"error": "RuntimeError: boom"}
    d["study_speedup"] = {"error": "ValueError: no study"}
    md = _render(d)
    counts = table(md, "Deterministic instruction counts per step")
    for row in ("Cortex-M4F, mean (float)", "Cortex-M4F, min / max", "Cortex-M4F, controller .text [bytes]",
                "Cortex-M4F, `<ctrl>_step` stack [bytes]"):
        assert counts[row][0] == "skipped: " + a["cortex_m4f"]["skipped"], row
        assert not counts[row][1].startswith("skipped"), row
    host = table(md, HOST)
    assert host["cffi, `Controller.step` per call"][0] == "ERROR: RuntimeError: boom"
    assert host["`Controller.step` / raw `lib.<ctrl>_step` (wrapper overhead)"][0] == "-"
    assert "ERROR: ValueError: no study" in md


def test_report_md_from_the_saved_json():
    d = json.loads((EXP / "experiments.json").read_text())
    md = report.markdown(d)
    assert md == report.markdown(Experiments.from_json(d))
    assert f"Measured run time: **{d['timing']['total_s']:.1f} s** on {d['machine']['cpus']} CPU(s)" in md
    heads = [ln for ln in md.splitlines() if ln.startswith("## ")]
    assert heads == ["## 1. Force loop (Section 4.1, Figures 6-8)", "## 2. Complete system (Section 4.2, Figures 9-10)",
                     "## 3. Parameter estimation (Section 4.3, Figures 11-12)", "## Claims and verdicts (claims.json)",
                     "## Where the simulation does not reproduce the paper, and why"]
    claims = json.loads((EXP / "claims.json").read_text())
    assert {k: v for k, v in table(md, "Claims and verdicts (claims.json)").items() if k not in ("id", "---")} == {
        c["id"]: [c["paper"], c["measured"], f"**{c['verdict']}**"] for c in claims}
    e = d["estimation"]
    c7, c8, est = tables(md)["3. Parameter estimation (Section 4.3, Figures 11-12)"]
    yn = lambda h: "yes" if h else "**no**"  # noqa: E731
    for sd in e["seeds"]:
        assert c7[str(sd)] == [
            (f"{r[q]:.3f}" if q != "healthy" else yn(r[q])) for k in e["c7"] for r in [e["per_seed"][k][str(sd)]]
            for q in ("theta_ratio", "k_f_ratio", "healthy")]
        onset = [e["per_seed"][k][str(sd)]["lost_stability_at_s"] for k in e["c8"]]
        assert c8[str(sd)][1::4] == ["n/a" if x is None else f"{x:.2f}" for x in onset]
        assert c8[str(sd)][3::4] == [yn(e["per_seed"][k][str(sd)]["healthy"]) for k in e["c8"]]
    for k, v in e["runs"].items():
        assert est[k][0] == f"{v['theta_ratio']:.3f}" and est[k][2] == f"{1e3 * v['rms_x_sp_m']:.3f}"
        assert est[k][5] == yn(v["healthy"])
    rd = d["complete_system"]["road"]
    cs = table(md, "2. Complete system (Section 4.2, Figures 9-10)", 1)
    for k, v in rd["indices"].items():
        assert cs[k][:3] == [f"{v['rms_acc_c']:.3f}", f"{v['rms_acc_c_wk']:.3f}", f"{1e3 * v['rms_travel']:.2f}"]
        assert cs[k][-1] == f"{rd['vs_passive'][k]['dtl_ratio']:.2f}"
    figs = d["force_loop"]["figures"] + d["complete_system"]["figures"] + e["figures"]
    assert md.rstrip().endswith("Figures: " + ", ".join(figs) + ".")
    assert all((EXP / f).is_file() for f in figs)


def test_report_md_is_the_committed_one():
    """The committed REPORT.md was written by the f-string builder this template replaced."""
    d = json.loads((EXP / "experiments.json").read_text())
    assert report.markdown(d) == (EXP / "REPORT.md").read_text()


def test_a_missing_number_is_named():
    d = json.loads((EXP / "experiments.json").read_text())
    del d["estimation"]["runs"][next(iter(d["estimation"]["runs"]))]["rms_z1_N"]
    with pytest.raises(KeyError, match="rms_z1_N"):
        Experiments.from_json(d)


def _section(text: str, name: str) -> str:
    begin, end = f"<!-- marc-codegen:{name} -->", f"<!-- /marc-codegen:{name} -->"
    return text[text.index(begin) + len(begin):text.index(end)].strip("\n")


def test_results_md_experiments_section_from_the_saved_json():
    """docs/results.md's section: REPORT.md's tables under their headings, the same rows."""
    d = json.loads((EXP / "experiments.json").read_text())
    body = report.summary(d).strip("\n")
    assert body == _section((ROOT / "docs" / "results.md").read_text(), "experiments")
    full = report.markdown(d)
    heads = [ln for ln in body.splitlines() if ln.startswith("#")]
    assert heads == ["#" + ln for ln in full.splitlines()
                     if ln.startswith("## ") and not ln.startswith("## Where")]
    rows = [ln for ln in full.splitlines() if ln.startswith("|")]
    assert [ln for ln in body.splitlines() if ln.startswith("|")] == rows
    assert sum(ln.startswith("| C") for ln in rows) == len(d["claims"])


def test_results_md_bench_section_is_the_saved_bench_md():
    assert _section((ROOT / "docs" / "results.md").read_text(), "bench") == \
        (ROOT / "bench" / "results" / "bench.md").read_text().strip("\n")
