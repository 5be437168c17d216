"""marc-codegen replay: a rig log through the compiled generated controller."""
import csv

import numpy as np
import pytest

from codegen import binding, cli, simulate


def _write_log(path, rows, header=("t", "F_d", "F", "v_rel")):
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows(rows)


@pytest.mark.parametrize("law", ["arc", "marc"])
def test_replay_rows_follow_the_step_semantics(tmp_path, model, law):
    n = 300
    T = model.block(law).defaults()["T"]
    k = np.arange(n)
    F_d = 600 * np.sin(2 * np.pi * 3 * k * T)
    F = 580 * np.sin(2 * np.pi * 3 * k * T - 0.1)
    v = 0.05 * np.cos(2 * np.pi * 1 * k * T)
    log, out = tmp_path / "log.csv", tmp_path / "out.csv"
    _write_log(log, [[repr(float(k_ * T)), repr(float(a)), repr(float(b)), repr(float(c))] for k_, a, b, c in zip(k, F_d, F, v)])
    assert cli.main(["replay", "--controller", law, "--input", str(log), "--output", str(out)]) == 0
    rows = list(csv.reader(out.open()))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    for col in ("t", "x_sp", "u", "F_df", "dF_df", "theta_hat"):
        assert col in header
    assert data.shape[0] == n
    np.testing.assert_allclose(data[:, 0], k * T, rtol=0, atol=1e-15)
    # Row k from the state at the start of step k and input row k, by CasADi directly.
    b = model.block(law)
    p = [b.defaults()[nm] for nm in b.names("params")]
    x = list(simulate.initial_state(b, b.defaults()))
    ny = len(b.outputs)
    for i in range(n):
        res = [float(r) for r in b.step(*p, *x, F_d[i], F[i], v[i])]
        for j, name in enumerate(b.names("outputs")):
            assert data[i, header.index(name)] == res[j], (i, name)
        x = res[ny:]


@pytest.mark.parametrize("content,needle", [
    ("", "line 1: empty file"),
    ("t,F_d,F\n0,1,2\n", "line 1: missing column 'v_rel'"),
    ("F_d,F,v_rel\n1,2,3\n4,abc,6\n", "line 3, column 'F': not a number"),
    ("F_d,F,v_rel\n1,2,3\n4,5\n", "line 3: 2 cells"),
    ("F_d,F,v_rel\n", "line 2: no data rows"),
])
def test_malformed_log_is_refused_with_the_line(tmp_path, capsys, content, needle):
    log, out = tmp_path / "log.csv", tmp_path / "out.csv"
    log.write_text(content)
    code = cli.main(["replay", "--controller", "arc", "--input", str(log), "--output", str(out)])
    assert code == 2
    assert needle in capsys.readouterr().err
    assert not out.exists()


def test_replay_takes_a_full_system_log(tmp_path, model):
    b = model.block("lqg_marc")
    names = b.names("inputs")
    rng = np.random.default_rng(0)
    rows = rng.normal(0.0, 0.01, (50, len(names)))
    log, out = tmp_path / "log.csv", tmp_path / "out.csv"
    _write_log(log, [[repr(float(v)) for v in r] for r in rows], header=names)
    assert cli.main(["replay", "--controller", "lqg_marc", "--input", str(log), "--output", str(out)]) == 0
    data = list(csv.reader(out.open()))
    assert data[0] == ["t"] + b.names("outputs") and len(data) == 51


def test_replay_unknown_controller_is_bad_input(tmp_path, capsys):
    log = tmp_path / "log.csv"
    log.write_text("F_d,F,v_rel\n1,2,3\n")
    assert cli.main(["replay", "--controller", "pid", "--input", str(log), "--output",
                     str(tmp_path / "o.csv")]) == 2
    assert "unknown controller 'pid'" in capsys.readouterr().err


def _log_text(n, T, eol="\n", t_scale=1.0):
    k = np.arange(n)
    rows = [f"{repr(float(i * T * t_scale))},{600 * np.sin(i / 50):.17g},{580 * np.sin(i / 50 - .1):.17g},"
            f"{0.05 * np.cos(i / 90):.17g}" for i in k]
    return "t,F_d,F,v_rel" + eol + eol.join(rows) + eol


def _replay(tmp_path, text_or_bytes, name="log.csv", out="out.csv"):
    log = tmp_path / name
    (log.write_bytes if isinstance(text_or_bytes, bytes) else log.write_text)(text_or_bytes)
    code = cli.main(["replay", "--controller", "arc", "--input", str(log), "--output", str(tmp_path / out)])
    return code, tmp_path / out


def test_bom_and_crlf_give_the_same_output(tmp_path, model):
    T = model.block("arc").defaults()["T"]
    text = _log_text(500, T)
    code, plain = _replay(tmp_path, text, out="a.csv")
    assert code == 0
    code, bom = _replay(tmp_path, b"\xef\xbb\xbf" + _log_text(500, T, eol="\r\n").encode(), "b.csv", "b_out.csv")
    assert code == 0
    assert bom.read_bytes() == plain.read_bytes()


def test_blocks_stream_with_the_state_carried_over(tmp_path, model, monkeypatch):
    """A log read in many small blocks (row boundaries anywhere) gives exactly the
    output of one block: the controller state carries over between run() calls."""
    from codegen import replay as rp
    T = model.block("arc").defaults()["T"]
    text = _log_text(3000, T)
    code, whole = _replay(tmp_path, text, out="whole.csv")
    assert code == 0
    monkeypatch.setattr(rp, "CHUNK", 997)
    code, parts = _replay(tmp_path, text, out="parts.csv")
    assert code == 0
    assert parts.read_bytes() == whole.read_bytes()
    assert len(parts.read_text().splitlines()) == 3001


def test_a_time_column_at_another_period_is_refused_at_its_first_line(tmp_path, capsys, model):
    T = model.block("arc").defaults()["T"]
    code, out = _replay(tmp_path, _log_text(100, T, t_scale=2.0))   # logged every 2 T
    assert code == 2 and not out.exists()
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "line 3, column 't'" in err and "not sample 1" in err
    assert f"t = {2 * T!r} is not" in err         # the number as logged, not numpy's repr


@pytest.mark.parametrize("content,needle", [
    ("F_d,F,v_rel\n1," + "9" * (200 << 10) + ",3\n", "line 2: longer than"),
    ("F_d,F,v_rel\n1,2,3\n1,x" + "9" * 300 + ",3\n", "line 3, column 'F': cell longer than"),
    ("F_d,F,v_rel\n1,2,3\n1,,3\n", "line 3, column 'F': not a number: ''"),
    ("\ufeffF_d,F,v_rel\n1,2,3\n".encode("utf-16"), "UTF-16"),
    (b"F_d,F,v_rel\n1,2,\xff\n", "line 2: not UTF-8"),
])
def test_bad_cells_are_named_in_one_line(tmp_path, capsys, content, needle):
    code, out = _replay(tmp_path, content)
    err = capsys.readouterr().err.strip()
    assert code == 2 and not out.exists(), err
    assert len(err.splitlines()) == 1 and len(err) <= 300 and needle in err, err


def test_input_or_output_that_is_a_folder(tmp_path, capsys):
    (tmp_path / "d").mkdir()
    assert cli.main(["replay", "--controller", "arc", "--input", str(tmp_path / "d"),
                     "--output", str(tmp_path / "o.csv")]) == 2
    assert "--input" in capsys.readouterr().err
    log = tmp_path / "log.csv"
    log.write_text("F_d,F,v_rel\n1,2,3\n")
    assert cli.main(["replay", "--controller", "arc", "--input", str(log), "--output", str(tmp_path / "d")]) == 2
    assert "--output" in capsys.readouterr().err


@pytest.mark.slow
def test_two_replays_to_one_output_do_not_mix(tmp_path, model):
    """Each replay writes its own unique temporary and renames it: the output is one
    of the two complete results, never a mixture."""
    import subprocess
    import sys
    T = model.block("arc").defaults()["T"]
    (tmp_path / "a.csv").write_text(_log_text(20000, T))
    b = _log_text(20000, T).replace("\n0.0,0,", "\n0.0,900,", 1)
    assert b != _log_text(20000, T)
    (tmp_path / "b.csv").write_text(b)
    procs = [subprocess.Popen([sys.executable, "-m", "codegen.cli", "replay", "--controller", "arc",
                               "--input", str(tmp_path / f), "--output", str(tmp_path / "out.csv")])
             for f in ("a.csv", "b.csv")]
    assert [p.wait(300) for p in procs] == [0, 0]
    got = (tmp_path / "out.csv").read_bytes()
    for f in ("a.csv", "b.csv"):
        cli.main(["replay", "--controller", "arc", "--input", str(tmp_path / f), "--output",
                  str(tmp_path / f"ref_{f}")])
    refs = ((tmp_path / "ref_a.csv").read_bytes(), (tmp_path / "ref_b.csv").read_bytes())
    assert refs[0] != refs[1] and got in refs
    assert not list(tmp_path.glob(".out.csv.*"))
