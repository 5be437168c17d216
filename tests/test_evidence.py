"""The evidence report's parts, each shown able to fail: EVA (0 alarms and every box
invariant on a step; an alarm found in a broken step; a box too small left open; the
guards' run), coverage of the fault guards, MISRA counts and the unchanged-check, the
trace; the command's bad input.  (The whole report: `.ci/run`, against the record in
docs/evidence/.)"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import pytest

from codegen import cli, eva, extension, generate
from codegen.evidence import coverage, differences, misra, trace
from conftest import ROOT, need


@pytest.fixture(scope="module")
def files(model):
    return generate.render_files(model)


def _derived(b):
    return generate.block_functions(b, "double", False)["step"].derived


def test_eva_proves_the_pd_step_and_its_guards(files, model, tmp_path):
    need("frama-c", "cc")
    b = model.block("pd")
    r = eva.analyse(files, b, _derived(b), "double", tmp_path)
    assert r.alarms == [] and r.unproven == [], (r.alarms, r.unproven)
    assert r.guard_alarms == [] and r.guard_unproven == [], r.guard_unproven
    assert r.boxes["started"].kind == "flag" and (r.boxes["started"].lo, r.boxes["started"].hi) == (0.0, 1.0)
    # the box search found a box that holds: the final run's assertions are all valid
    assert all(bx.lo <= bx.hi for bx in r.boxes.values())
    # started as stated: one round, nothing grown
    again = eva.analyse(files, b, _derived(b), "double", tmp_path / "again",
                        stated={k: [v.lo, v.hi] for k, v in r.boxes.items() if v.kind == "invariant"})
    assert again.rounds == 1 and again.held_as_stated


def test_eva_finds_an_alarm_in_a_broken_step_and_an_open_box(files, model, tmp_path):
    """The check can fail: the step with a division by an input (zero is in its box)
    gives an alarm naming that statement; a stated box smaller than one step needs is
    left open when the search may not grow it."""
    need("frama-c", "cc")
    b = model.block("pd")
    text = files["pd.c"]
    import re
    line = next(ln for ln in text.splitlines() if re.search(r"= w\d+ / p->d\.d0;", ln))
    broken = dict(files, **{"pd.c": text.replace(line, line.replace("/ p->d.d0;", "/ u->F;"), 1)})
    r = eva.analyse(broken, b, _derived(b), "double", tmp_path / "broken")
    assert any("u_0->F" in a.text or "u->F" in a.source for a in r.alarms), r.alarms
    params = eva.exact_params(files, b, _derived(b), "double", tmp_path / "small")
    boxes = {s.name: eva.Box(0.0, 1.0, "flag") if s.name == "started" else eva.Box(-1e-3, 1e-3)
             for s in b.state}
    text, _ = eva.harness(b, "double", params, boxes, assertions=True)
    out, _ = eva._run(tmp_path / "small", b, text, nonfinite=False)
    _, unproven = eva._findings(out, tmp_path / "small")
    assert any("box_e_prev" in u.text for u in unproven), unproven


def test_eva_nan_probe_is_what_the_report_says(tmp_path):
    need("frama-c")
    assert eva.nan_probe(tmp_path) == "{0}, {0; 1}"


def test_the_lqg_observer_has_no_one_step_box_but_a_reachable_bound(model):
    b = model.block("lqg_arc")
    subs = eva.affine_subsystems(b)
    (A, B, names, ins), = subs.values()
    assert names == ["X_hat1", "X_hat2", "X_hat3", "X_hat4"]
    import numpy as np
    assert max(abs(np.linalg.eigvals(np.abs(A)))) > 1 > max(abs(np.linalg.eigvals(A)))
    bound, how = eva.reachable_bound(A, B * 1.0)
    # the bound holds for a worst-case input sequence of length 20000 (sign of A^j B)
    x = np.zeros(4)
    worst = np.zeros(4)
    for k in range(4):
        x = np.zeros(4)
        M = [np.eye(4)]
        for _ in range(20000):
            M.append(M[-1] @ A)
        for j in range(20000):
            x = x + M[j] @ B @ np.sign((M[j] @ B)[k])
        worst[k] = abs(x[k])
    assert np.all(worst <= bound) and np.all(worst > 0.8 * bound), (worst, bound)


def test_coverage_takes_every_fault_guard_branch_and_can_fail(files, model, tmp_path, monkeypatch):
    need("cc")
    gcovr = shutil.which("gcovr") or str(__import__("pathlib").Path(__import__("sys").executable).parent / "gcovr")
    ext = extension.load(model, files=files)
    r = coverage.measure(ext, files, "marc", tmp_path / "a", gcovr)
    assert r["guard_branches"] >= 2 * (len(model.block("marc").inputs) + 3)
    assert r["guard_branches_hit"] == r["guard_branches"]
    assert 0 < r["statements_hit"] <= r["statements"] and 0 < r["branches_hit"] < r["branches"]
    # without the bad samples the input guards' fault branches are never taken
    monkeypatch.setattr(coverage, "BAD_EVERY", 0)
    r = coverage.measure(ext, files, "marc", tmp_path / "b", gcovr)
    assert r["guard_branches_hit"] < r["guard_branches"]


def test_misra_counts_and_the_unchanged_check(files, tmp_path):
    need("cppcheck")
    for n in ("pd.c", "pd.h", "marc_real.h"):
        (tmp_path / n).write_text(files[n])
    counts = misra.count(tmp_path)
    assert counts.get("misra-c2012-8.7", 0) > 0
    why = misra.justifications()
    rows = misra.table({"double": counts}, why)
    assert all(r["accepted"] == (r["id"] in why) for r in rows)
    res = {"misra": {"counts": {"double": counts}}, "eva": {"runs": []}}
    assert differences(res, json.loads(json.dumps(res))) == []
    changed = json.loads(json.dumps(res))
    changed["misra"]["counts"]["double"]["misra-c2012-8.7"] += 1
    assert differences(res, changed) and "misra-c2012-8.7" in differences(res, changed)[0]
    # a finding the accepted list does not hold fails even when the record has it too
    res["misra"]["counts"]["double"]["nullPointer"] = 1
    assert differences(res, json.loads(json.dumps(res))) == [
        "MISRA nullPointer (double): 1 findings not accepted by .ci/misra_suppressions.txt"]
    del res["misra"]["counts"]["double"]["nullPointer"]
    # a step the record analysed and this run did not (--no-eva) is a difference too
    ran = {"controller": "pd", **{k: [] for k in ("alarms", "unproven", "guard_alarms", "guard_unproven")}}
    res.update(controllers=["pd"])
    recorded = json.loads(json.dumps(res))
    recorded["eva"]["runs"] = [ran]
    assert differences(res, recorded) == ["EVA pd: not run, recorded as analysed"]
    res["eva"]["runs"] = [ran]
    assert differences(res, recorded) == []


def test_trace_reaches_every_equation_and_controller(cfg, model):
    rows = trace.rows(cfg)
    assert {r["function"] for r in rows} >= {"marc.identify", "arc.control", "command_filter.zoh_step",
                                              "main_loop.observer_step", "pd.step"}
    steps = {c for r in rows for c in r["c"]}
    assert {f"{c.name}_step" for c in model.controllers} <= steps
    row = next(r for r in rows if r["function"] == "marc.identify")
    assert "marc_step" in row["c"] and "arc_step" not in row["c"]
    assert all(r["where"].startswith("codegen/models/") for r in rows)


def _bad(args, capsys, out, needle):
    assert cli.main(["evidence", "--out", str(out), *args]) == cli.EXIT_BAD_INPUT
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and needle in err, err
    assert not out.exists()


def test_bad_evidence_input_is_one_line_exit_2_nothing_written(tmp_path, capsys):
    out = tmp_path / "ev"
    _bad(["--boxes", str(tmp_path / "none.json")], capsys, out, "none.json")
    (tmp_path / "b.json").write_text("[1, 2")
    _bad(["--boxes", str(tmp_path / "b.json")], capsys, out, "b.json")
    _bad(["--against", str(tmp_path / "b.json")], capsys, out, "--against")
    _bad(["--controller", "pid"], capsys, out, "'pid'")
    _bad(["--no-eva", "pid"], capsys, out, "--no-eva: unknown controller 'pid'")
    _bad(["--pil-steps", "0"], capsys, out, "--pil-steps")


def test_an_output_folder_that_cannot_be_made_is_refused_before_measuring(tmp_path, capsys, monkeypatch):
    import codegen.evidence as evidence

    def measured(*a, **k):
        raise AssertionError("evidence measured before its --out was checked")
    monkeypatch.setattr(evidence, "run", measured)
    _bad([], capsys, tmp_path / "missing" / "ev", "does not exist")
    (tmp_path / "file").write_text("x")
    assert cli.main(["evidence", "--out", str(tmp_path / "file")]) == cli.EXIT_BAD_INPUT
    assert "exists and is not a folder" in capsys.readouterr().err
    assert (tmp_path / "file").read_text() == "x"


def test_the_box_search_reaches_a_contracting_filters_box_in_few_rounds():
    """Box.accelerated on the hull of x' = a x + u, |u| <= U (EVA's hull of a box [-X, X]
    is [-(a X + U), a X + U]): the bound passes the invariant U / (1 - a) within a few
    rounds, where the plain hull creeps towards it (a = 0.98: 1 - 0.98^k of the way)."""
    a, U = 0.98, 10.0
    star = U / (1 - a)
    box, last = eva.Box(0.0, 0.0), None
    for rounds in range(1, 8):
        h = a * box.hi + U
        if h <= box.hi:
            break
        new = box.accelerated(-h, h, last)
        last = (box, -h, h)
        box = new
    assert box.hi >= star and -box.lo >= star and rounds <= 5, (rounds, box, star)
    assert box.hi <= 1.2 * star                         # and not far beyond it
    plain = 0.0
    for _ in range(5):
        plain = a * plain + U
    assert plain < 0.1 * star


def test_static_analysis_script_fails_on_a_finding_the_list_does_not_accept(files, tmp_path):
    """.ci/static_analysis.sh (codegen.evidence.misra) passes on a generated block and
    fails, naming the file, line and id, on a C file with a null dereference."""
    need("cppcheck")
    ok, bad = tmp_path / "ok", tmp_path / "bad"
    ok.mkdir()
    bad.mkdir()
    for n in ("pd.c", "pd.h", "marc_real.h"):
        (ok / n).write_text(files[n])
    (bad / "f.c").write_text("int f(void);\nint f(void)\n{\n    int *p = 0;\n    return *p;\n}\n")
    script = ROOT / ".ci" / "static_analysis.sh"
    env = {**os.environ, "PYTHON": sys.executable}
    r = subprocess.run(["sh", str(script), str(ok)], capture_output=True, text=True, env=env)
    assert r.returncode == 0 and r.stderr == "", r.stdout + r.stderr
    assert "0 not accepted" in r.stdout and "static analysis OK" in r.stdout
    r = subprocess.run(["sh", str(script), str(ok), str(bad)], capture_output=True, text=True, env=env)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "not accepted: f.c:5: error: nullPointer" in r.stdout, r.stdout
    # analysed in copies: cppcheck's .dump and .ctu-info files never land in a user's folder
    assert sorted(p.name for p in ok.iterdir()) == ["marc_real.h", "pd.c", "pd.h"]
