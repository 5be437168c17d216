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
