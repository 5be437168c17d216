"""The edges a user hits (issue 20): bad input of every kind refused in one line, a
command line without traps, a package that installs cleanly.  Each case here is one
of our own, beside the ones the issue reported."""
import ast
import json
import os
import re
import socket
import subprocess
import sys
import textwrap

import pytest

from codegen import cli
from conftest import ROOT, allowed_skips, unexpected_skips, unprivileged

PY = sys.executable


def _cli(args, cwd, env=None, timeout=600, prefix=()):
    return subprocess.run([*prefix, PY, "-m", "codegen.cli", *args], capture_output=True, text=True,
                          cwd=cwd, env={**os.environ, **(env or {})}, timeout=timeout)


def one_error_line(r, key, rule=""):
    """Exit 2, stderr exactly one line `marc-codegen: error: ...` naming key and rule."""
    assert r.returncode == 2, (r.returncode, r.stdout[-2000:], r.stderr[-2000:])
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr[-3000:]
    line = lines[0]
    assert line.startswith("marc-codegen: error: ") and len(line) <= 300, line
    assert key in line and rule in line, line
    return line


def _files(folder):
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# --- study files: a table of the wrong type, any value of the wrong type ------------------

VALID_STUDY = """
[study]
controllers = ["lq_arc"]
duration = 0.2
n = 2
metrics = ["rms_acc_c", "faults"]
[study.road]
kind = "iso8608"
class = "C"
[vary.rig.k_f]
dist = "uniform"
low = 300.0
high = 500.0
[grid.sample.T]
values = [2.0e-4, 1.0e-4]
"""


@pytest.mark.parametrize("text, key", [
    ("grid = true\n[study]\nn = 1\n", "grid"),
    ("vary = [3]\n[study]\nn = 1\n", "vary"),
    ("study = \"lq_arc\"\n", "study"),
    ("[study]\nroad = \"dirt\"\n", "study.road"),
    ("[study]\nsine = 4\n", "study.sine"),
    ("[study]\ncontrollers = [[\"lq_arc\"]]\n", "study.controllers"),
    ("[study]\nmetrics = [{ a = 1 }]\n", "study.metrics"),
    ("[study]\n[study.road]\nkind = [\"none\"]\n", "study.road.kind"),
    ("[study]\n[study.road]\nclass = [\"C\"]\n", "study.road.class"),
    ("[study]\n[vary.rig.k_f]\ndist = [\"uniform\"]\nlow = 1.0\nhigh = 2.0\n", "vary.rig.k_f.dist"),
    ("[study]\n[vary.rig.k_f]\ndist = \"uniform\"\nscope = {}\nlow = 1.0\nhigh = 2.0\n", "vary.rig.k_f.scope"),
    ("[study]\n[grid.rig]\nk_f = 5\n", "grid.rig.k_f"),
])
def test_a_study_value_of_the_wrong_type_is_one_line(tmp_path, text, key):
    f = tmp_path / "s.toml"
    f.write_text(text)
    r = _cli(["study", "run", "--config", str(f), "--out", str(tmp_path / "o")], tmp_path)
    one_error_line(r, key)
    assert not (tmp_path / "o").exists()


def _dump(t, at=()):
    """A table as TOML text (the few types a study uses)."""
    lines = ["[" + ".".join(json.dumps(a) for a in at) + "]"] if at else []
    lines += [f"{json.dumps(k)} = {_toml_value(v)}" for k, v in t.items() if not isinstance(v, dict) or not v]
    for k, v in t.items():
        if isinstance(v, dict) and v:
            lines.append(_dump(v, at + (k,)))
    return "\n".join(lines) + "\n"


def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{json.dumps(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return json.dumps(v)


def test_every_value_of_a_valid_study_replaced_by_every_type_is_a_config_error():
    """In general: each value of a valid study (each key path, tables included) set to
    each TOML type is either accepted or a ConfigError, never another exception."""
    try:
        import tomllib
    except ModuleNotFoundError:
        import tomli as tomllib

    from codegen.config import ConfigError
    from codegen.study import spec
    base = tomllib.loads(VALID_STUDY)
    spec.parse(_dump(base))

    def paths(t, at=()):
        for k, v in t.items():
            yield at + (k,)
            if isinstance(v, dict):
                yield from paths(v, at + (k,))

    tried = 0
    for path in paths(base):
        for v in (5, -1, "ab", [1, 2], [[1]], ["x"], True, 1.5, {"a": 1}, [{"a": 1}]):
            t = json.loads(json.dumps(base))
            d = t
            for k in path[:-1]:
                d = d[k]
            d[path[-1]] = v
            try:
                spec.parse(_dump(t))
            except ConfigError:
                pass
            tried += 1
    assert tried > 150


# --- nesting deeper than the parser -------------------------------------------------------

def test_deep_inline_tables_in_a_study_file_are_one_line(tmp_path):
    f = tmp_path / "deep.toml"
    f.write_text("[study]\nroad = " + "{ a = " * 3000 + "1" + " }" * 3000 + "\n")
    r = _cli(["study", "run", "--config", str(f), "--out", str(tmp_path / "o")], tmp_path)
    one_error_line(r, "deep.toml", "nested too deeply")


def test_deep_arrays_in_a_design_configuration_are_one_line(tmp_path):
    f = tmp_path / "deep.toml"
    f.write_text("[mainloop]\nK = " + "[" * 4000 + "]" * 4000 + "\n")
    r = _cli(["design", "--config", str(f)], tmp_path)
    one_error_line(r, "--config", "nested too deeply")


def test_a_deeply_nested_manifest_is_one_line(tmp_path):
    out = tmp_path / "gen"
    out.mkdir()
    (out / "MANIFEST.json").write_text("[" * 100000 + "]" * 100000)
    r = _cli(["verify", "--out", str(out)], tmp_path)
    one_error_line(r, "MANIFEST.json", "not a marc-codegen manifest")


# --- sizes: a stated bound, checked before anything is allocated or enumerated ------------

@pytest.mark.parametrize("text, args, key, bound", [
    ("[study]\nn = 2\n[grid.rig.k_f]\nlogspace = [1.0, 3.0, 250000]\n", [], "grid.rig.k_f.logspace[2]", "10000"),
    ("[study]\nn = 4000000\n", [], "study.n", "100000"),
    ("[study]\nn = 3\n", ["--n", "123456789012"], "--n", "100000"),
    ("[study]\n[grid]\nreplicates = 100000000\n[grid.rig.k_f]\nvalues = [400.0]\n", [], "grid.replicates",
     "100000"),
    ("[study]\n[grid.rig.k_f]\nlinspace = [300.0, 500.0, 9000]\n[grid.rig.beta]\nlinspace = [1e7, 2e7, 9000]\n",
     [], "grid", "100000"),
    ("[study]\nn = 1\nduration = 5.0e5\n", [], "study.duration", "5e+06"),
])
def test_a_size_beyond_its_bound_is_refused_at_once(tmp_path, text, args, key, bound):
    f = tmp_path / "s.toml"
    f.write_text(text)
    r = _cli(["study", "run", "--config", str(f), "--out", str(tmp_path / "o"), *args], tmp_path, timeout=120)
    one_error_line(r, key, bound)
    assert not (tmp_path / "o").exists()


def test_a_case_index_beyond_the_bound_is_refused(tmp_path):
    r = _cli(["study", "replay", "--case", "10000000000000", "--out", str(tmp_path)], tmp_path, timeout=120)
    one_error_line(r, "--case", "must be in 0..")


def test_too_many_local_workers_are_refused(tmp_path):
    r = _cli(["sample-study", "--scheduler", "processes:5000"], tmp_path, timeout=120)
    one_error_line(r, "--scheduler", "1..64")


# --- special files: refused without blocking, for every file read -------------------------

@pytest.fixture()
def fifo(tmp_path):
    p = tmp_path / "pipe.toml"
    os.mkfifo(p)
    return p


@pytest.mark.parametrize("args", [
    ["design", "--config", "FIFO"],
    ["study", "run", "--config", "FIFO"],
    ["replay", "--controller", "marc", "--input", "FIFO", "--output", "OUT"],
    ["sample-study", "--readme", "FIFO"],
    ["fmu", "--controller", "arc", "--config", "FIFO", "--out", "OUT.fmu"],
])
def test_a_fifo_is_refused_without_blocking(tmp_path, fifo, args):
    args = [str(fifo) if a == "FIFO" else str(tmp_path / a) if a.startswith("OUT") else a for a in args]
    r = _cli(args, tmp_path, timeout=120)       # a blocking open would end in TimeoutExpired
    one_error_line(r, fifo.name, "FIFO, not a regular file")


def test_a_character_device_is_refused(tmp_path):
    r = _cli(["design", "--config", "/dev/zero"], tmp_path, timeout=120)
    one_error_line(r, "/dev/zero", "character device")


def test_a_fifo_manifest_in_the_output_is_refused(tmp_path):
    out = tmp_path / "gen"
    out.mkdir()
    os.mkfifo(out / "MANIFEST.json")
    r = _cli(["verify", "--out", str(out)], tmp_path, timeout=120)
    one_error_line(r, "MANIFEST.json", "FIFO")


# --- scheduler addresses ----------------------------------------------------------------

@pytest.mark.parametrize("spec", ["tcp://:8786", "tcp://localhost:0", "tcp://localhost:70000", "tcp://host:port",
                                  "tcp://a b:1", "tcp://h:1/path", "local:0", "processes:\u00b2", "dask://h:1"])
def test_a_malformed_scheduler_is_one_line_before_anything_runs(tmp_path, spec):
    r = _cli(["study", "run", "--scheduler", spec, "--n", "2", "--out", str(tmp_path / "o")], tmp_path, timeout=120)
    one_error_line(r, "--scheduler")
    assert not (tmp_path / "o").exists()


@pytest.mark.slow
def test_a_scheduler_that_does_not_answer_is_one_line(tmp_path):
    pytest.importorskip("distributed")
    with socket.socket() as s:          # a port nobody listens on (bound, never listening)
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        f = tmp_path / "s.toml"
        f.write_text("[study]\nn = 1\nduration = 0.1\ncontrollers = [\"lq_arc\"]\n")
        r = _cli(["study", "run", "--config", str(f), "--scheduler", f"tcp://127.0.0.1:{port}",
                  "--out", str(tmp_path / "o")], tmp_path, timeout=300)
    one_error_line(r, "--scheduler", "no Dask scheduler answered")


# --- the command line ---------------------------------------------------------------------

@pytest.mark.parametrize("args, wrong, owner", [
    (["study", "--no-plots", "--case", "0"], "--case", "study replay"),
    (["study", "run", "--case", "2"], "--case", "study replay"),
    (["study", "replay", "--case", "1", "--resume"], "--resume", "study run"),
    (["study", "replay", "--case", "1", "--scheduler", "local:2"], "--scheduler", "study run"),
    (["build", "--controller", "marc"], "--controller", "replay"),
    (["fmu", "--controller", "marc", "--prefix", "x_"], "--prefix", "build"),
])
def test_an_option_of_another_command_is_refused_naming_it(tmp_path, args, wrong, owner):
    r = _cli(args, tmp_path, timeout=120)
    line = one_error_line(r, wrong, "unrecognized arguments")
    assert f"`marc-codegen {owner}`" in line


def test_an_abbreviated_option_is_not_taken_for_another():
    with pytest.raises(SystemExit) as e:
        cli.main(["study", "run", "--res"])       # not --resume
    assert e.value.code == 2


def _all_parsers():
    ap = cli.parser()
    found = {"marc-codegen": ap}
    for name, p in ap.commands.items():
        p._ready()
        found[f"marc-codegen {name}"] = p
    return found


def test_every_option_has_help_and_every_command_examples():
    for prog, p in _all_parsers().items():
        assert p.epilog and p.epilog.startswith("examples:"), prog
        for a in p._actions:
            if isinstance(a, (cli.argparse._HelpAction, cli.argparse._SubParsersAction)):
                continue
            assert a.help and a.help != cli.argparse.SUPPRESS, (prog, a.option_strings or a.dest)
            if a.default not in (None, False, cli.argparse.SUPPRESS) and not a.required:
                assert "default" in a.help, (prog, a.option_strings, a.help)
        for line in p.epilog.splitlines()[1:]:   # each example parses
            words = [] if "<command>" in line else re.split(r"[#>|]", line)[0].split()
            if words:
                assert words[0] == "marc-codegen", line
                cli.parser().parse_args(cli._study_default(words[1:]))


@pytest.mark.parametrize("argv", [["--version"], ["--help"], ["study", "--help"]])
def test_version_and_help_import_nothing_heavy(argv, tmp_path):
    code = textwrap.dedent(f"""
        import sys
        from codegen import cli
        try:
            cli.main({argv!r})
        except SystemExit:
            pass
        heavy = sorted({{m.split(".")[0] for m in sys.modules}} & {{"numpy", "casadi", "cffi", "jinja2", "scipy",
                                                                   "distributed", "pyarrow", "matplotlib"}})
        print("HEAVY", heavy)
    """)
    r = subprocess.run([PY, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert "HEAVY []" in r.stdout, r.stdout + r.stderr


def test_version_names_casadi_without_importing_it(capsys):
    with pytest.raises(SystemExit):
        cli.main(["--version"])
    from importlib import metadata
    assert f"CasADi {metadata.version('casadi')}" in capsys.readouterr().out


def _blocked(module, argv, tmp_path, timeout=120):
    """cli.main(argv) in a process where `module` cannot be imported; prints whether the
    heavy modules were loaded before the error."""
    code = textwrap.dedent(f"""
        import sys
        sys.modules[{module!r}] = None        # what an uninstalled module looks like to import
        from codegen import cli
        rc = cli.main({argv!r})
        print("LOADED", sorted({{"casadi", "codegen.binding", "codegen.study.kernel"}} & set(sys.modules)))
        sys.exit(rc)
    """)
    return subprocess.run([PY, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=timeout)


@pytest.mark.parametrize("module, argv, extra", [
    ("pyarrow", ["study", "run", "--n", "3"], "study"),
    ("pyarrow", ["study", "replay", "--case", "0"], "study"),
    ("distributed", ["sample-study", "--scheduler", "local:2"], "study"),
    ("matplotlib", ["experiments", "--quick"], "plots"),
])
def test_a_missing_extra_is_named_at_once_for_a_wheel_and_a_clone(tmp_path, module, argv, extra):
    r = _blocked(module, argv, tmp_path)
    line = one_error_line(r, module, "not installed")
    assert f"pip install 'marc-codegen[{extra}]'" in line and f"pip install -e '.[{extra}]'" in line, line
    assert "LOADED []" in r.stdout, r.stdout


# --- replay logs -------------------------------------------------------------------------

@pytest.mark.parametrize("header, col", [("t,F_d,F,t,v_rel", "t"), ("F_d,v_rel,F,F_d", "F_d")])
def test_a_column_named_twice_is_refused(tmp_path, header, col):
    log = tmp_path / "log.csv"
    log.write_text(header + "\n" + ",".join(["0.0"] * len(header.split(","))) + "\n")
    r = _cli(["replay", "--controller", "arc", "--input", str(log), "--output", str(tmp_path / "o.csv")],
             tmp_path)
    one_error_line(r, "line 1", f"column {col!r} named 2 times")
    assert not (tmp_path / "o.csv").exists()


def test_cr_only_line_endings_are_named(tmp_path):
    """A long log saved with CR alone: its `first line` is the whole file."""
    log = tmp_path / "mac.csv"
    rows = "".join(f"{k * 2e-4!r},100.0,90.0,0.01\r" for k in range(5000))
    log.write_bytes(("t,F_d,F,v_rel\r" + rows).encode())
    r = _cli(["replay", "--controller", "marc", "--input", str(log), "--output", str(tmp_path / "o.csv")],
             tmp_path)
    one_error_line(r, "line 1", "LF or CRLF")


def test_a_quoted_cell_with_a_bare_carriage_return_is_one_line(tmp_path):
    log = tmp_path / "q.csv"
    log.write_bytes(b't,F_d,F,v_rel\n0.0,"1\r2",3,4\n')
    r = _cli(["replay", "--controller", "arc", "--input", str(log), "--output", str(tmp_path / "o.csv")],
             tmp_path)
    one_error_line(r, "line 2")


def test_replay_output_in_a_missing_folder_is_refused(tmp_path):
    log = tmp_path / "log.csv"
    log.write_text("F_d,F,v_rel\n1.0,2.0,0.0\n")
    r = _cli(["replay", "--controller", "arc", "--input", str(log), "--output", str(tmp_path / "no" / "o.csv")],
             tmp_path)
    one_error_line(r, "--output", "does not exist")
    assert not (tmp_path / "no").exists()


# --- output folders: missing parents, read-only folders, a full disk ---------------------

def test_fmu_out_in_a_missing_folder_is_refused_like_build(tmp_path):
    for args in (["fmu", "--controller", "arc", "--out", str(tmp_path / "a" / "b" / "arc.fmu")],
                 ["build", "--out", str(tmp_path / "a" / "b" / "gen")],
                 ["study", "run", "--n", "2", "--out", str(tmp_path / "a" / "b" / "res")]):
        r = _cli(args, tmp_path, timeout=900)
        one_error_line(r, str(tmp_path / "a"), "does not exist")
        assert list(tmp_path.iterdir()) == [], args


@pytest.fixture()
def ro_dir():
    """A folder an unprivileged user can reach (not under pytest's 0700 base), with a
    read-only folder ro in it."""
    import shutil
    import tempfile
    d = tempfile.mkdtemp(prefix="marc-edges-")
    os.chmod(d, 0o755)
    from pathlib import Path
    d = Path(d)
    ro = d / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    yield d, ro
    ro.chmod(0o755)
    shutil.rmtree(d, ignore_errors=True)


def test_unprivileged_prefix_really_cannot_write_a_read_only_folder(ro_dir):
    d, ro = ro_dir
    r = subprocess.run([*unprivileged(), "sh", "-c", f"touch {ro}/x"], capture_output=True, text=True)
    assert r.returncode != 0 and not (ro / "x").exists(), r.stderr


def test_fmu_into_a_read_only_folder_names_the_users_path(ro_dir):
    d, ro = ro_dir
    out = ro / "marc.fmu"
    r = _cli(["fmu", "--controller", "arc", "--out", str(out)], d, prefix=unprivileged(),
             env={"HOME": str(d), "MARC_CODEGEN_CACHE": str(d / "cache")})
    line = one_error_line(r, str(out), "cannot write it")
    assert ".fmu." not in line.replace(str(out), "")        # no temporary's name
    assert list(ro.iterdir()) == []


def test_build_into_a_read_only_folder_runs_unprivileged(ro_dir):
    d, ro = ro_dir
    r = _cli(["build", "--out", str(ro / "gen")], d, prefix=unprivileged(),
             env={"HOME": str(d), "MARC_CODEGEN_CACHE": str(d / "cache")})
    one_error_line(r, str(ro), "cannot write")


def _unshare_ok() -> str:
    probe = subprocess.run(["unshare", "-rm", "sh", "-c", "mount -t tmpfs -o size=16k tmpfs /mnt"],
                           capture_output=True, text=True)
    return "" if probe.returncode == 0 else probe.stderr[:200]


@pytest.mark.parametrize("kind", ["study", "replay", "fmu", "build"])
def test_a_full_disk_names_the_path_and_leaves_nothing(tmp_path, kind):
    """The command runs with a 4 kB tmpfs mounted at `full`, in a mount namespace of its
    own (unshare: nothing outside sees it); the folder is listed after the command."""
    assert _unshare_ok() == "", "unshare cannot make a mount namespace on this machine"
    full = tmp_path / "full"
    full.mkdir()
    log = tmp_path / "log.csv"
    log.write_text("F_d,F,v_rel\n" + "".join(f"{k}.5,{k}.25,0.001\n" for k in range(20000)))
    study = tmp_path / "s.toml"
    study.write_text("[study]\ncontrollers = [\"lq_arc\", \"lqg_marc\"]\nn = 40\nbatch = 40\nduration = 0.1\n")
    args = {"study": ["study", "run", "--config", str(study), "--out", str(full / "res")],
            "replay": ["replay", "--controller", "arc", "--input", str(log), "--output", str(full / "o.csv")],
            "fmu": ["fmu", "--controller", "lqg_marc", "--out", str(full / "x.fmu")],
            "build": ["build", "--out", str(full / "gen")]}[kind]
    script = f'mount -t tmpfs -o size=4k tmpfs "{full}" && "$@"; rc=$?; ls -A "{full}" >&2; exit $rc'
    r = subprocess.run(["unshare", "-rm", "sh", "-c", script, "sh", PY, "-m", "codegen.cli", *args],
                       capture_output=True, text=True, cwd=tmp_path, timeout=900)
    lines = r.stderr.splitlines()
    err = [ln for ln in lines if ln.startswith("marc-codegen: error: ")]
    assert r.returncode == 2 and len(err) == 1 and lines[0] == err[0], r.stderr[-3000:]
    assert str(full) in err[0] and "No space left" in err[0] and len(err[0]) <= 300, err[0]
    # after the error line only the listing, and in it at most build's lock file
    assert [ln for ln in lines[1:] if ln != ".gen.lock"] == [], r.stderr[-3000:]


# --- the study's replay -------------------------------------------------------------------

def test_study_replay_without_results_says_so_at_once(tmp_path):
    r = _cli(["study", "replay", "--case", "1", "--out", str(tmp_path / "none")], tmp_path, timeout=300)
    one_error_line(r, "--out", "holds no study results")
    assert not (tmp_path / "none").exists()


def test_study_replay_of_a_case_without_a_stored_row_is_not_checked(tmp_path, capsys):
    f = tmp_path / "s.toml"
    f.write_text("[study]\ncontrollers = [\"lq_arc\"]\nn = 2\nduration = 0.1\nmetrics = [\"rms_acc_c\"]\n")
    out = tmp_path / "res"
    assert cli.main(["study", "run", "--config", str(f), "--out", str(out), "--no-plots"]) == 0
    capsys.readouterr()
    assert cli.main(["study", "replay", "--config", str(f), "--out", str(out), "--case", "1"]) == 0
    assert "equals the stored row bit for bit" in capsys.readouterr().out
    assert cli.main(["study", "replay", "--config", str(f), "--out", str(out), "--case", "7"]) == 1
    text = capsys.readouterr().out
    assert "no stored row" in text and "not checked" in text and "equals" not in text


# --- units, titles, quick marks -----------------------------------------------------------

def test_the_verify_table_has_units(ext):
    from codegen import verify
    text = verify.format_report(verify.verify_loop(ext, "arc", duration=0.05))
    head, *rows = text.splitlines()[1:]
    assert head.split()[-1] == "unit"
    unit = {r.split()[0]: r.split()[-1] for r in rows}
    assert unit["plant.F_m"] == "N" and unit["ctrl.x_sp"] == "m" and unit["plant.v_rel"] == "m/s", unit


def test_design_prints_the_units_of_K_and_L(tmp_path):
    r = _cli(["design"], tmp_path, timeout=300)
    assert "K in [N/m, N s/m, N/m, N s/m]" in r.stdout
    assert "L in X'/Y by row and column: [[1/s, s, s]" in r.stdout


def test_the_worst_case_title_fits_its_figure():
    mpl = pytest.importorskip("matplotlib")
    mpl.use("Agg")
    import matplotlib.pyplot as plt

    from codegen.study import report, spec
    s = spec.parse(VALID_STUDY.replace("[grid.sample.T]\nvalues = [2.0e-4, 1.0e-4]\n", "")
                   + "".join(f"[vary.{k}]\ndist = \"relative\"\nspread = 0.1\n"
                             for k in ("suspension.m_s", "suspension.m_us", "rig.beta", "actuator.tau",
                                       "actuator.V", "actuator.A_p")))
    vals = {k: 1.234567e7 for k in s.keys}
    fig, axes = plt.subplots(3, 1, figsize=(8, 6))
    title = axes[0].set_title(report.worst_title(s, 123456, "lqg_marc", vals), fontsize=8)
    fig.tight_layout()
    fig.canvas.draw()
    box, page = title.get_window_extent(), fig.bbox
    plt.close(fig)
    assert box.x0 >= page.x0 and box.x1 <= page.x1, (box, page)
    assert "rig.beta = 1.235e+07 Pa" in report.worst_title(s, 1, "x", vals)


def test_a_study_summary_names_its_units(tmp_path):
    from codegen.study import report, spec
    s = spec.parse(VALID_STUDY)

    class T:
        def to_pydict(self):
            return {"case": [0, 1], "controller": ["lq_arc", "lq_arc"], "rig.k_f": [350.0, 450.0],
                    "sample.T": [2e-4, 2e-4], "rms_acc_c": [1.0, 2.0], "faults": [0, 0]}
    text = report.summary(s, T(), "d")
    assert "rig.k_f (N/(m/s))" in text and "sample.T (s)" in text
    assert "| lq_arc | rms_acc_c | m/s^2 |" in text


def test_quick_figures_say_so_and_mark_every_point(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    import numpy as np

    from codegen.experiments import plots
    drawn = []
    monkeypatch.setattr(plots, "_save", lambda fig, path: drawn.append(fig) or path)
    f = np.array([1.0, 2.0, 4.0, 8.0, 16.0, 32.0])
    gains = {"ideal 10 Hz": 1 / np.abs(1 + 1j * f / 10), "ARC": np.ones(6)}
    try:
        for quick in (True, False):
            plots.configure(figures=True, quick=quick)
            plots.bode(tmp_path / "b.png", f, gains, None, "fig8")
    finally:
        plots.configure()
    quick, full = (d.axes[0] for d in drawn)
    assert "QUICK RUN" in quick.get_title() and "6 frequencies" in quick.get_title()
    assert all(line.get_marker() == "o" for line in quick.get_lines()[:2])      # the ideal's points too
    assert "QUICK" not in full.get_title() and full.get_lines()[0].get_marker() in (None, "None", "")


def test_experiments_no_plots_draws_nothing():
    from codegen.experiments import plots
    try:
        plots.configure(figures=False)
        assert plots.bode("/nonexistent/x.png", [1.0], {"a": [1.0]}, None, "t") is not None
    finally:
        plots.configure()


# --- packaging and the module graph -------------------------------------------------------

def test_the_package_metadata_installs_next_year():
    import tomllib
    p = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert isinstance(p["license"], str) and p["license"] == "MIT"        # SPDX, not a table
    assert "LICENSE" in p["license-files"]
    assert p["authors"] and p["classifiers"] and p["keywords"]
    assert (ROOT / "codegen" / "py.typed").exists()
    every = p["dependencies"] + [d for ds in p["optional-dependencies"].values() for d in ds]
    names = [re.split(r"[<>=~\[; ]", d)[0].lower() for d in every]
    assert names.count("tqdm") == 1
    extras = p["optional-dependencies"]
    test, others = extras["test"], {d for k, ds in extras.items() if k != "test" for d in ds}
    assert not others & set(test), others & set(test)


def test_study_report_and_command_do_not_import_each_other():
    def imports(path):
        tree = ast.parse(path.read_text())
        names = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                names |= {a.name for a in node.names} | {node.module or ""}
        return names
    study = ROOT / "codegen" / "study"
    assert "command" not in imports(study / "report.py") and ".command" not in imports(study / "report.py")
    assert "report" not in imports(study / "rerun.py") and "command" not in imports(study / "rerun.py")


# --- CI: a skip must be allowed, with a reason ----------------------------------------------

@pytest.mark.slow
def test_the_skip_gate_fails_a_run_with_an_unlisted_skip(tmp_path):
    import shutil
    shutil.copy(ROOT / "tests" / "conftest.py", tmp_path / "conftest.py")
    (tmp_path / "test_x.py").write_text("import pytest\n\ndef test_runs():\n    pass\n\n"
                                        "def test_skips():\n    pytest.skip('tool missing')\n")
    allow = tmp_path / "allow.txt"
    allow.write_text("# nothing allowed\n")

    def run(gate="1"):
        env = {**os.environ, "MARC_CODEGEN_NO_SKIPS": gate, "MARC_CODEGEN_ALLOWED_SKIPS": str(allow)}
        return subprocess.run([PY, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(tmp_path)],
                              capture_output=True, text=True, cwd=tmp_path, env=env, timeout=300)
    r = run()
    assert r.returncode == 1 and "test_x.py::test_skips" in r.stdout, r.stdout[-2000:]
    assert run(gate="0").returncode == 0                 # outside CI a skip is a skip
    allow.write_text("test_x.py::test_skips  # the tool is not on CI's machine\n")
    assert run().returncode == 0
    allow.write_text("test_x.py::test_skips\n")           # no reason: refused
    assert run().returncode != 0


def test_the_allow_list_parses_and_names_every_entry_with_a_reason():
    allowed = allowed_skips(ROOT / ".ci" / "allowed_skips.txt")
    assert all(reason for reason in allowed.values())
    assert unexpected_skips(["a.py::t[x]", "b.py::u"], {"a.py::t": "why"}) == ["b.py::u"]


def test_experiments_no_plots_runs_without_matplotlib(tmp_path):
    """claims.json and the results on stdout without matplotlib (blocked in the process)."""
    out = tmp_path / "exp"
    r = _blocked("matplotlib", ["experiments", "--quick", "--no-plots", "--out", str(out)], tmp_path, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "C7 after" in r.stdout
    assert len(json.loads((out / "claims.json").read_text())) == 9
    assert list(out.glob("*.png")) == []
    assert all(json.loads((out / "experiments.json").read_text())[k]["figures"] == []
               for k in ("force_loop", "complete_system", "estimation"))


def test_ci_runs_what_it_claims():
    run = (ROOT / ".ci" / "run").read_text()
    apt = run[run.index("apt-get install"):run.index("\n\n", run.index("apt-get install"))]
    assert "cmake" in apt and "util-linux" in apt
    assert not re.search(r"pip install[^\n]*&&", run)          # a failing pip stops the run (set -e)
    assert "MARC_CODEGEN_NO_SKIPS=1 pytest" in run
    assert re.search(r"timeout \d+ python \.ci/kill_trials\.py --build \d+ --replay \d+", run)
    assert "python .ci/mutation_check.py" in run
