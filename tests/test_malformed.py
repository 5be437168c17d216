"""A corpus of malformed configurations and command lines: each one gets one line
`marc-codegen: error: KEY: rule` (<= 300 characters) on stderr, exit 2, and the
existing output folder is left exactly as it was (nothing staged is left either)."""
import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from codegen import cli, config
from conftest import ROOT

K_PUB = [7.074e4, -1.192e3, 4.876e3, 4.854e4]
L_PUB = [[0.115, 2.22, 0.267], [-8.36, 2.79, 29.6], [1.9, 4.55e-4, 0.59], [2.29, -1.58, 1.96]]


def _toml(**sections):
    lines = []
    for sec, table in sections.items():
        lines.append(f"[{sec}]")
        lines += [f"{k} = {v}" for k, v in table.items()]
    return "\n".join(lines) + "\n"


# (id, config bytes, expected key in the line, expected rule words in the line)
CORPUS = [
    # encodings and files
    ("latin-1", "[arc]\n# caf\xe9\nc1 = 1.0\n".encode("latin-1"), "--config", "not UTF-8"),
    ("utf-16", "[arc]\nc1 = 120.0\n".encode("utf-16"), "--config", "UTF-16"),
    ("binary", b"\x00\x01\x02\xff\xfe", "--config", "not UTF-8"),
    ("invalid toml", b"[arc\nc1 = 1\n", "--config", "not valid TOML"),
    ("deep nesting", ("x = " + "[" * 5000 + "]" * 5000 + "\n").encode(), "--config", "TOML"),
    ("huge file", b"# " + b"x" * (2 << 20) + b"\n", "--config", "larger than"),
    # structure
    ("unknown section", b"[nosuch]\na = 1\n", "nosuch", "unknown section"),
    ("unknown key", b"[arc]\nc1x = 1.0\n", "arc.c1x", "unknown key"),
    ("section not a table", b"arc = 1\n", "arc", "must be a table"),
    ("inherit not bool", b"inherit = 3\n", "inherit", "must be a boolean"),
    ("inherit false", b"inherit = false\n[arc]\nc1 = 100.0\n", "missing key", "inherit = false"),
    ("long key name", ("[arc]\n" + "k" * 200000 + " = 1\n").encode(), "arc.kkk", "unknown key"),
    # types
    ("string for number", b"[arc]\nc1 = \"fast\"\n", "arc.c1", "must be a number"),
    ("int for bool", b"[arc]\nadapt = 1\n", "arc.adapt", "must be a boolean"),
    ("float for int", b"[rig]\nsubsteps = 2.5\n", "rig.substeps", "must be an integer"),
    ("bool for number", b"[arc]\nc1 = true\n", "arc.c1", "must be a number"),
    ("50 MB string value", b"[arc]\nc1 = \"" + b"9" * (900 << 10) + b"\"\n", "arc.c1", "characters"),
    ("array too short", _toml(mainloop={"K": "[1.0, 2.0, 3.0]"}).encode(), "mainloop.K", "array of 4"),
    ("array element string", _toml(mainloop={"K": '[1.0, 2.0, 3.0, "x"]'}).encode(), "mainloop.K[3]",
     "must be a number"),
    ("matrix row short", _toml(mainloop={"R": "[[1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]"}).encode(),
     "mainloop.R[0]", "array of 3"),
    ("choice", b"[mainloop]\ngain = \"nope\"\n", "mainloop.gain", "must be one of"),
    # numbers: non-finite, overflow, magnitude
    ("nan", b"[arc]\nc1 = nan\n", "arc.c1", "finite"),
    ("inf", b"[actuator]\nV = inf\n", "actuator.V", "finite"),
    ("int too large for a float", b"[arc]\nc1 = 1" + b"0" * 400 + b"\n", "arc.c1", "finite number"),
    ("T = 1e308", b"[sample]\nT = 1e308\n", "sample.T", "magnitude"),
    ("T = 1e-300", b"[sample]\nT = 1e-300\n", "sample.T", "must lie in"),
    ("T = 2 s", b"[sample]\nT = 2.0\n", "sample.T", "must lie in"),
    ("m_us = 1e-308", b"[suspension]\nm_us = 1e-308\n", "suspension.m_us", "factor"),
    ("m_s = 1e308", b"[suspension]\nm_s = 1e308\n", "suspension.m_s", "magnitude"),
    ("m_s = 1e9", b"[suspension]\nm_s = 1e9\n", "suspension.m_s", "factor"),
    ("k_s = 1e308", b"[suspension]\nk_s = 1e308\n", "suspension.k_s", "magnitude"),
    ("beta = 1e308", b"[actuator]\nbeta = 1e308\n", "actuator.beta", "magnitude"),
    ("K element 1e300", _toml(mainloop={"K": "[1e300, 0.0, 0.0, 0.0]"}).encode(), "mainloop.K[0]",
     "magnitude"),
    ("substeps = 1e9", b"[rig]\nsubsteps = 1000000000\n", "rig.substeps", "must lie in"),
    ("substeps = 0", b"[rig]\nsubsteps = 0\n", "rig.substeps", "> 0"),
    ("substeps huge int", b"[rig]\nsubsteps = 1" + b"0" * 400 + b"\n", "rig.substeps", "must lie in"),
    # rules
    ("negative mass", b"[suspension]\nm_s = -285.0\n", "suspension.m_s", "must be > 0"),
    ("zero area", b"[actuator]\nA_p = 0\n", "actuator.A_p", "must be > 0"),
    ("negative damping", b"[suspension]\nc_s = -1.0\n", "suspension.c_s", "must be >= 0"),
    ("theta order", b"[marc]\ntheta_1m = 2.0\ntheta_1M = 1.0\ntheta_hat0 = 1.5\n", "marc.theta_1m",
     "must be < marc.theta_1M"),
    ("theta_hat0 outside", b"[arc]\ntheta_hat0 = 1.5\n", "arc.theta_hat0", "must lie in"),
    ("dp_min >= P_s", b"[actuator]\ndp_min = 7e6\n", "actuator.dp_min", "must be < actuator.P_s"),
    ("Q not symmetric", _toml(mainloop={"Q": "[[1.0, 2.0, 0.0, 0.0], [0.0, 18.0, 0.0, 0.0], "
                                        "[0.0, 0.0, 0.01, 0.0], [0.0, 0.0, 0.0, 0.5]]"}).encode(),
     "Kalman Q", "not symmetric"),
    ("R not PD", _toml(mainloop={"R": "[[0.0, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.02]]"}).encode(),
     "Kalman R", "not positive definite"),
    # stability gate: every loop, before anything is written
    ("unstable published K", _toml(mainloop={"K": "[7.074e4, -1.192e3, 4.876e3, -4.854e4]"}).encode(),
     "mainloop.K", "does not stabilise"),
    ("published K pole +19943", _toml(mainloop={"K": "[7.074e4, -1.192e3, 4.876e3, -3.0e6]"}).encode(),
     "mainloop.K", "pole"),
    ("unstable published L", _toml(mainloop={"observer": '"published"', "L": str(
        [[0.115, 2.22, 0.267], [-8.36, 2.79, 29.6], [1.9, 4.55e-4, -50.59], [2.29, -1.58, 1.96]])}).encode(),
     "mainloop.L", "unstable observer"),
    ("kappa >= 2", b"[arc]\nkappa = 2.5\n", "arc.kappa", "unstable"),
    ("c1 T too large", b"[marc]\nc1 = 40000.0\n", "marc.c1", "unstable"),
    ("RK4 unstable", b"[rig]\nsubsteps = 1\n[sample]\nT = 2e-2\n[arc]\nc1 = 1.0\n[marc]\nc1 = 1.0\n", "rig.substeps", "RK4 unstable"),
]


def _digest(folder):
    h = hashlib.sha256()
    for p in sorted(folder.rglob("*")):
        h.update(str(p.relative_to(folder)).encode())
        if p.is_file():
            h.update(p.read_bytes())
        h.update(oct(p.stat().st_mode).encode())
    return h.hexdigest()


@pytest.fixture()
def existing(tmp_path):
    """An output folder from an earlier good build (a copy of generated/)."""
    out = tmp_path / "out"
    shutil.copytree(ROOT / "generated", out)
    return out


def _one_error_line(err, key, rule):
    lines = err.strip().splitlines()
    assert len(lines) == 1, err[:2000]
    line = lines[0]
    assert line.startswith("marc-codegen: error: "), line
    assert len(line) <= 300, len(line)
    assert key in line and rule in line, line
    assert "Traceback" not in err and "Warning" not in err


def _untouched(out, before):
    assert _digest(out) == before
    assert sorted(p.name for p in out.parent.iterdir() if ".stage-" in p.name) == []


@pytest.mark.parametrize("name,data,key,rule", CORPUS, ids=[c[0] for c in CORPUS])
def test_malformed_configuration(tmp_path, existing, capsys, name, data, key, rule):
    cfg = tmp_path / "bad.toml"
    cfg.write_bytes(data)
    before = _digest(existing)
    code = cli.main(["build", "--config", str(cfg), "--out", str(existing)])
    out, err = capsys.readouterr()
    assert code == 2, err
    _one_error_line(err, key, rule)
    _untouched(existing, before)


def _cli(args, tmp_path, env=None):
    return subprocess.run([sys.executable, "-m", "codegen.cli", *args], capture_output=True, text=True,
                          cwd=tmp_path, env={**os.environ, **(env or {})}, timeout=600)


def test_config_path_is_a_folder(tmp_path, existing):
    before = _digest(existing)
    r = _cli(["build", "--config", str(tmp_path), "--out", str(existing)], tmp_path)
    assert r.returncode == 2
    _one_error_line(r.stderr, "--config", "is a folder")
    _untouched(existing, before)


def test_missing_config_file(tmp_path, existing):
    r = _cli(["build", "--config", str(tmp_path / "nope.toml"), "--out", str(existing)], tmp_path)
    assert r.returncode == 2
    _one_error_line(r.stderr, "--config", "no such configuration file")


def test_output_parent_is_a_file(tmp_path):
    (tmp_path / "plain").write_text("x")
    r = _cli(["build", "--out", str(tmp_path / "plain" / "gen")], tmp_path)
    assert r.returncode == 2
    _one_error_line(r.stderr, str(tmp_path / "plain"), "cannot write")


def test_output_is_a_file(tmp_path):
    (tmp_path / "gen").write_text("x")
    r = _cli(["build", "--out", str(tmp_path / "gen")], tmp_path)
    assert r.returncode == 2
    _one_error_line(r.stderr, "gen", "not a folder")
    assert (tmp_path / "gen").read_text() == "x"


@pytest.mark.parametrize("command", ["bench --quick", "experiments --quick --no-plots", "build", "evidence"])
def test_every_out_command_makes_no_parent_folders(tmp_path, command):
    """A typo in --out's folder fails at once (exit 2, one line naming it and the rule),
    before any work, and creates nothing: the same rule for every command with --out."""
    r = _cli([*command.split(), "--out", str(tmp_path / "typo" / "out")], tmp_path)
    assert r.returncode == 2, r.stderr
    _one_error_line(r.stderr, str(tmp_path / "typo"), "makes no parent folders")
    assert not (tmp_path / "typo").exists()


def test_read_only_output_parent():
    """Run as a user whom mode bits bind (as root in CI: setpriv, conftest.unprivileged)."""
    import tempfile
    from pathlib import Path
    from conftest import unprivileged
    d = Path(tempfile.mkdtemp(prefix="marc-ro-"))       # reachable for that user
    d.chmod(0o755)
    ro = d / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        r = subprocess.run([*unprivileged(), sys.executable, "-m", "codegen.cli", "build", "--out", str(ro / "gen")],
                           capture_output=True, text=True, cwd=d, timeout=600,
                           env={**os.environ, "HOME": str(d), "MARC_CODEGEN_CACHE": str(d / "cache")})
    finally:
        ro.chmod(0o755)
        shutil.rmtree(d, ignore_errors=True)
    assert r.returncode == 2, r.stderr
    _one_error_line(r.stderr, str(ro), "cannot write")


def test_no_c_compiler(tmp_path, existing):
    """A missing compiler is named in one line with what to install; the output stays."""
    before = _digest(existing)
    r = _cli(["build", "--out", str(existing)], tmp_path,
             env={"CC": "/nonexistent/bin/cc", "MARC_CODEGEN_CACHE": str(tmp_path / "cache")})
    assert r.returncode == 2, r.stderr
    _one_error_line(r.stderr, "CC", "apt-get install gcc")
    _untouched(existing, before)


@pytest.mark.parametrize("args,key", [
    (["--controller", "nope"], "--controller"),
    (["--steps", "0"], "--steps"),
    (["--steps", "100000000"], "--steps"),
    (["--bad-every", "-3"], "--bad-every"),
])
def test_bad_pil_arguments(capsys, args, key):
    from codegen import pil
    assert pil.main(args) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("marc-codegen: error: " + key), err


@pytest.mark.parametrize("raw, rule", [
    ("[study]\n".encode("utf-16"), "UTF-16"),
    (b"[study]\n# caf\xe9\n", "not UTF-8"),
    (b"# " + b"x" * (2 << 20) + b"\n", "larger than"),
])
def test_a_study_file_gets_the_configuration_file_checks(tmp_path, raw, rule):
    """The study file is read by the same helper as --config (codegen.userfile)."""
    from codegen.study import spec as study_spec
    f = tmp_path / "s.toml"
    f.write_bytes(raw)
    with pytest.raises(config.ConfigError, match=f"^--config: .*: {rule}"):
        study_spec.load(f)
    with pytest.raises(config.ConfigError, match="is a folder, not a study file"):
        study_spec.load(tmp_path)
    with pytest.raises(config.ConfigError, match="no such study file"):
        study_spec.load(tmp_path / "missing.toml")


def test_experiments_bad_scheduler(tmp_path):
    """experiments --scheduler takes the study's schedulers; anything else: exit 2, nothing written."""
    r = _cli(["experiments", "--quick", "--scheduler", "threads:2", "--out", str(tmp_path / "exp")], tmp_path)
    assert r.returncode == 2, r.stderr
    _one_error_line(r.stderr, "--scheduler", "must be serial, processes:K")
    assert not (tmp_path / "exp").exists()


def test_closed_stdout_pipe_is_quiet(tmp_path):
    """`marc-codegen design | head -1`: the reader goes away; no error line, no traceback."""
    p = subprocess.Popen([sys.executable, "-m", "codegen.cli", "design"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, cwd=tmp_path)
    p.stdout.close()                    # before the child (seconds of imports) writes
    err = p.stderr.read().decode()
    assert p.wait(timeout=600) == 1
    assert err == "", err


def test_bench_default_out_makes_its_folder_and_a_given_one_must_exist(tmp_path, monkeypatch):
    """`bench` with no --out writes bench/results, making bench/ from a folder that lacks it
    (the default is no typo); a given --out in a missing folder is refused before running."""
    import codegen.bench

    ran = []

    def stop(out, **kw):
        ran.append(out)
        raise RuntimeError("stopped before measuring")
    monkeypatch.setattr(codegen.bench, "run", stop)
    monkeypatch.chdir(tmp_path)
    with pytest.raises(RuntimeError, match="stopped before measuring"):
        cli.main(["bench", "--quick"])
    assert ran == [Path("bench/results")] and (tmp_path / "bench").is_dir()
    assert cli.main(["bench", "--quick", "--out", "typo/results"]) == 2
    assert len(ran) == 1 and not (tmp_path / "typo").exists()
