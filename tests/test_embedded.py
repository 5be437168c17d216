"""Embedded grade: true single precision, the float closed-loop bound,
processor-in-the-loop, the target build file and example, the sample-period check."""
from __future__ import annotations

import re
import shutil
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest

from codegen import binding, config, emit_c, generate, pil, sample_check, verify
from conftest import need

STRICT = ["-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wdouble-promotion",
          "-Wfloat-conversion", "-Wshadow", "-Werror"]
M4F = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16", "-O2", "-std=c99"]


@pytest.fixture(scope="module")
def model():
    return generate.build_model(config.load())


@pytest.fixture(scope="module", params=["double", "float"])
def rendered(request, model, tmp_path_factory):
    files = generate.render_files(model, generate.CBackend(request.param))
    out = tmp_path_factory.mktemp(f"gen_{request.param}")
    for n, t in files.items():
        (out / n).write_text(t)
    return request.param, files, out


@pytest.fixture(scope="module")
def float_dir(model, tmp_path_factory):
    files = generate.render_files(model, generate.CBackend("float"))
    out = tmp_path_factory.mktemp("gen_float")
    for n, t in files.items():
        (out / n).write_text(t)
    return files, out


def _strip_comments(text: str) -> str:
    return re.sub(r"/\*.*?\*/", "", text, flags=re.S)


# --- single precision -------------------------------------------------------------

DOUBLE_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d*|\.\d+|\d+(?=[eE]))([eE][+-]?\d+)?(?![\w.])")
LIBM = sorted(set(emit_c._UNARY_FUN.values()) | set(emit_c._BINARY_FUN.values()))
DOUBLE_CALL = re.compile(r"\b(" + "|".join(LIBM) + r")\s*\(")


def test_float_has_no_double_literal_or_double_libm_call(float_dir):
    files, _ = float_dir
    checked = 0
    for name, text in files.items():
        if not name.endswith((".c", ".h")):
            continue
        code = _strip_comments(text)
        lits = DOUBLE_LITERAL.findall(code)
        assert not lits, f"{name}: double literal(s) {lits[:5]}"
        calls = DOUBLE_CALL.findall(code)
        assert not calls, f"{name}: double libm call(s) {sorted(set(calls))}"
        checked += 1
    assert checked >= 6
    # and the float render really uses float functions and suffixed literals
    assert "expm1f(" in files["marc.c"] and "tanhf(" in files["marc.c"]
    assert re.search(r"\d\.?\d*(e[+-]?\d+)?F\b", _strip_comments(files["marc.c"]))


def test_literal_float_suffix_roundtrip():
    for v in (0.0, 1.0, -2.5, 1e-30, 6894757.0, 0.0011, 3.4e38):
        text = emit_c.literal(v, "float")
        assert text.endswith("F")
        assert np.float32(float(text[:-1])) == np.float32(v)


@pytest.mark.parametrize("cc", ["gcc", "clang"])
def test_strict_warnings_clean(rendered, cc):
    need(cc)
    prec, files, out = rendered
    srcs = sorted(n for n in files if n.endswith(".c"))
    r = subprocess.run([cc, *STRICT, "-c", *srcs], cwd=out, capture_output=True, text=True)
    assert r.returncode == 0, f"{cc} ({prec}):\n{r.stderr}"


def test_cortex_m4f_object_has_no_soft_double(float_dir):
    need("arm-none-eabi-gcc")
    files, out = float_dir
    objs = []
    for c in ("arc.c", "marc.c", "example_main.c"):
        r = subprocess.run(["arm-none-eabi-gcc", *M4F, "-Wall", "-Wextra", "-Wdouble-promotion",
                            "-Werror", "-c", c], cwd=out, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        objs.append(c[:-2] + ".o")
    nm = subprocess.run(["arm-none-eabi-nm", "-u", *objs], cwd=out, capture_output=True, text=True,
                        check=True).stdout
    assert "expm1f" in nm and "sqrtf" in nm
    assert not re.search(r"__aeabi_d|__aeabi_[fil]2d", nm), nm


# --- float closed loop against the double symbolic model ---------------------------------

@pytest.fixture(scope="module")
def float_ext(model):
    return binding.load(model, generate.CBackend("float"))


@pytest.mark.parametrize("controller", ["arc", "marc"])
def test_float_closed_loop_within_stated_bound(float_ext, controller):
    rep = verify.verify_loop(float_ext, controller, duration=2.0)
    assert rep.tolerance == verify.REL_TOL["float"] == 1e-3
    assert rep.ok, verify.format_report(rep)
    # the bound is not vacuous: float really differs from double, by ~1e3 eps32
    assert 1e-7 < rep.worst_rel < 2e-4, verify.format_report(rep)


def test_float_error_does_not_grow_with_horizon(float_ext):
    short = verify.verify_loop(float_ext, "marc", duration=0.5).worst_rel
    long = verify.verify_loop(float_ext, "marc", duration=2.0).worst_rel
    assert long < 3 * short, (short, long)


def test_cli_build_float_verifies(tmp_path, capsys):
    from codegen import cli
    assert cli.main(["build", "--precision", "float", "--out", str(tmp_path / "g")]) == 0
    out = capsys.readouterr().out
    assert "generated C (float) vs CasADi" in out and "build OK" in out


# --- processor in the loop ------------------------------------------------------------

@pytest.mark.parametrize("controller", ["arc", "marc"])
def test_pil_qemu_matches_host_float(controller):
    missing = pil.missing_tools()
    if missing:
        print(f"PIL skipped: missing {', '.join(missing)}")
        pytest.skip(f"PIL needs {', '.join(missing)}")
    r = pil.run_pil(controller, steps=3000, bad_every=97)
    assert f"{controller}: steps=3000" in r.stdout   # the one M4 harness, templates/m4_main.c.jinja
    assert r.max_ulp <= pil.ULP_TOL, r.per_signal
    fault = r.target[:, r.host.shape[1] - 1]
    assert (fault > 0).sum() >= 25          # the bad samples went through the fault path
    assert np.all(np.isfinite(r.target))


def test_ulp_distance():
    a = np.array([1.0, -1.0, 0.0, np.nan], dtype=np.float32)
    b = np.array([np.nextafter(np.float32(1), np.float32(2)), -1.0, -0.0, np.nan], dtype=np.float32)
    assert list(pil.ulp_distance(a, b)) == [1, 0, 0, 0]


# --- generated build file and example main loop -------------------------------------------

def test_generated_makefile_host_and_cortex_m4f(float_dir):
    need("make")
    files, out = float_dir
    assert {"Makefile", "example_main.c"} <= set(files)
    warn = "WARN=-Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow -Werror"
    build = out.parent / f"{out.name}-build"     # the Makefile's default: beside, never inside
    if shutil.which("cc"):
        r = subprocess.run(["make", warn, "all"], cwd=out, capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        assert subprocess.run([str(build / "host/example_main")]).returncode == 0
    need("arm-none-eabi-gcc")
    r = subprocess.run(["make", "TARGET=cortex-m4f", warn, "all", "check-single-precision"], cwd=out,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "OK: no __aeabi_d*" in r.stdout
    assert (build / "cortex-m4f/example_main.elf").exists()


def test_binding_does_not_compile_target_files(float_ext):
    # cffi's lib exposes only declared names, so hasattr(lib, "main") proves nothing:
    # look at the symbols of the compiled module instead.
    r = subprocess.run(["nm", "-D", "--defined-only", str(float_ext.path)], capture_output=True,
                       text=True, check=True)
    symbols = {line.split()[-1] for line in r.stdout.splitlines() if line.strip()}
    assert "marc_step" in symbols or any(s.endswith("_step") for s in symbols)
    assert "main" not in symbols


# --- sample-period check -----------------------------------------------------------------

def test_defaults_pass_the_sample_check_silently():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert sample_check.check(config.load()) == []


def test_long_sample_period_refused_with_numbers():
    cfg = config.load_dict({"sample": {"T": 5e-3}})
    # A.2: theta_1M = 2, c1 = 100, pi's lower end 0.1 - min(0.05, 0.1 / 2) = 0.05.
    with pytest.raises(config.ConfigError, match=r"theta_1M c1 T / pi_min = 2 \* 100 \* 0.005 / 0.05 = 20 >= 2"):
        sample_check.check(cfg)
    with pytest.raises(config.ConfigError, match="sample period"):
        generate.build_model(cfg)          # the model is checked when it is made


def test_unstable_kappa_refused_and_oscillatory_kappa_warned():
    with pytest.raises(config.ConfigError, match="marc.kappa = 2 >= 2"):
        sample_check.check(config.load_dict({"marc": {"kappa": 2.0}}))
    with pytest.warns(sample_check.SampleWarning, match="arc.kappa = 1.5 > 1"):
        sample_check.check(config.load_dict({"arc": {"kappa": 1.5}}))


def test_filter_and_rk4_bounds():
    with pytest.warns(sample_check.SampleWarning, match=r"a_f \* T = 0.31"):
        sample_check.check(config.load_dict({"arc": {"a_f": 1550.0}}))
    # valve lag tau = 4.6 ms: RK4 with h = T = 0.2 ms is accurate (h/tau = 0.04);
    # a valve 20x faster with one substep gives h/tau = 0.87 -> warning; 100x -> refused
    with pytest.warns(sample_check.SampleWarning, match="valve lag"):
        sample_check.check(config.load_dict({"actuator": {"tau": 2.3e-4}, "rig": {"substeps": 1}}))
    with pytest.raises(config.ConfigError, match=r"valve lag.*RK4 unstable.*substeps >= 9"):
        sample_check.check(config.load_dict({"actuator": {"tau": 4.6e-5}, "rig": {"substeps": 1}}))


def test_cli_reports_the_sample_check(tmp_path, capsys):
    from codegen import cli
    p = tmp_path / "slow.toml"
    p.write_text("[sample]\nT = 5e-3\n")
    assert cli.main(["build", "--config", str(p), "--out", str(tmp_path / "g")]) == cli.EXIT_BAD_INPUT
    assert "theta_1M c1 T / pi_min" in capsys.readouterr().err


# --- static analysis (quick subset; .ci/static_analysis.sh does all of generated/) --------

def _suppressed_ids() -> set[str]:
    text = (Path(__file__).resolve().parent.parent / ".ci" / "misra_suppressions.txt").read_text()
    lines = [ln.split("#")[0].strip() for ln in text.splitlines()]
    return {ln.split(":")[0] for ln in lines if ln}


def test_cppcheck_misra_only_listed_findings(float_dir):
    need("cppcheck")
    files, out = float_dir
    r = subprocess.run(["cppcheck", "--enable=all", "--std=c99", "--addon=misra",
                        "--suppress=missingIncludeSystem", "-q", "--template={severity}:{id}",
                        "arc.c", "example_main.c"], cwd=out, capture_output=True, text=True)
    found = [ln for ln in r.stderr.splitlines() if ":" in ln]
    assert not [f for f in found if f.startswith("error:")], found
    ids = {f.split(":")[1] for f in found}
    assert ids <= _suppressed_ids(), ids - _suppressed_ids()
    assert "misra-c2012-12.3" not in ids and "misra-c2012-8.9" not in ids
