"""What an embedded team drops in: CMake and Makefile builds out of tree only, the
precision refusal, the copy of the effective configuration, the symbol prefix,
full units and descriptions in the headers, and the one toolchain module."""
from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from codegen import binding, cli, config, extension, generate, toolchain
from conftest import need

try:
    import tomllib
except ModuleNotFoundError:
    import tomli as tomllib

M4F_TOOLCHAIN = "toolchain-arm-none-eabi-cortex-m4f.cmake"


def _write(files, folder: Path) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for n, t in files.items():
        (folder / n).write_text(t)
    return folder


@pytest.fixture(scope="module")
def double_files(model):
    return generate.render_files(model)


@pytest.fixture(scope="module")
def float_files(model):
    return generate.render_files(model, generate.CBackend("float"))


def _listing(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# --- units and descriptions ------------------------------------------------------

def test_units_with_spaces_are_read_whole(cfg):
    assert cfg.units["actuator"]["k_p"] == "m^5/(N s)"
    assert cfg.units["actuator"]["K_xd"] == "m^3/(s N^0.5)"
    assert cfg.units["rig"]["K_xd"] == "m^3/(s N^0.5)"
    assert cfg.docs["actuator"]["k_p"] == "leakage (damping) coefficient"
    assert cfg.units["mainloop"]["Q"] == "[X]^2/s"


FIELD = re.compile(r"^\s+marc_real_t (\w+); /\* \[(.*?)\] (.*) \*/$")


def test_every_header_field_has_a_whole_unit_and_a_description(double_files):
    seen = 0
    for name, text in double_files.items():
        if not name.endswith(".h"):
            continue
        for line in text.splitlines():
            m = FIELD.match(line)
            if not m:
                continue
            seen += 1
            field, unit, doc = m.groups()
            assert unit.count("(") == unit.count(")"), f"{name}: {field}: unit cut short: [{unit}]"
            assert doc.strip(), f"{name}: {field} has no description"
    assert seen > 300


# --- the effective configuration --------------------------------------------------

def test_config_copy_has_every_key_with_unit_and_reproduces_the_build(tmp_path, cfg, double_files):
    text = double_files["config.toml"]
    # every value as it is, the [rig] keys that follow [actuator] as "nominal"
    shown = tomllib.loads(text)
    assert {k for k, v in shown["rig"].items() if v == "nominal"} == set(cfg.nominal)
    assert {s: {k: (cfg.values[s][k] if v == "nominal" and s == "rig" else v) for k, v in t.items()}
            for s, t in shown.items()} == cfg.values
    lines, section = {}, None
    for line in text.splitlines():
        head = re.match(r"^\[(\w+)\]$", line)
        section = head.group(1) if head else section
        if section and " = " in line:
            lines[(section, line.split(" = ")[0])] = line
    assert set(lines) == {(s, k) for s, t in cfg.values.items() for k in t}
    for (section, key), line in lines.items():
        unit, doc = line.split("  # ", 1)[1].split("  ", 1)
        assert unit == cfg.units[section][key] and doc.strip(), line
    f = tmp_path / "config.toml"
    f.write_text(text)
    again = config.load(f)
    assert generate.config_digest(again) == generate.config_digest(cfg) and again.nominal == cfg.nominal


def test_config_copy_carries_a_users_values(tmp_path):
    cfg = config.load_dict({"arc": {"c1": 123.0}, "rig": {"substeps": 8}})
    text = generate.render_files(generate.build_model(cfg))["config.toml"]
    assert "c1 = 123.0  # 1/s  error feedback gain" in text
    assert tomllib.loads(text)["rig"]["substeps"] == 8


# --- symbol prefix ---------------------------------------------------------------

def test_prefix_reaches_every_external_symbol_and_block_file(tmp_path, model):
    need("gcc", "nm")
    files = generate.render_files(generate.with_prefix(model, "acme_"))
    assert "acme_marc.h" in files and "marc.h" not in files
    gen = _write(files, tmp_path / "gen")
    objs = []
    for src in sorted(n for n in files if n.endswith(".c") and n != "example_main.c"):
        o = tmp_path / (src + ".o")
        subprocess.run(["gcc", *toolchain.HOST, *toolchain.STRICT, "-Werror", f"-I{gen}", "-c",
                        str(gen / src), "-o", str(o)], check=True)
        objs.append(str(o))
    syms = subprocess.run(["nm", "-g", "--defined-only", *objs], capture_output=True, text=True,
                          check=True).stdout
    names = [line.split()[-1] for line in syms.splitlines() if len(line.split()) == 3]
    assert len(names) > 40
    assert [n for n in names if not n.startswith("acme_")] == []


def test_prefixed_build_verifies(tmp_path, model):
    ext = binding.load(generate.with_prefix(model, "acme_"))
    from codegen import verify
    assert verify.verify_loop(ext, "acme_marc").ok


def test_prefix_from_the_configuration_file(tmp_path, monkeypatch):
    f = tmp_path / "mine.toml"
    f.write_text('[codegen]\nprefix = "rig2_"\n')
    cfg = config.load(f)
    out = tmp_path / "out"
    generate.generate(cfg, out)
    assert (out / "rig2_arc.h").exists()
    assert "void rig2_arc_step(" in (out / "rig2_arc.h").read_text()
    import json
    manifest = json.loads((out / generate.MANIFEST).read_text())["files"]
    assert "config.toml" in manifest and "CMakeLists.txt" in manifest
    assert 'prefix = "rig2_"' in (out / "config.toml").read_text()


@pytest.mark.parametrize("value", ["1abc", "a-b", "a b", "é", "x;"])
def test_bad_prefix_is_one_line_exit_2_nothing_written(tmp_path, capsys, value):
    out = tmp_path / "out"
    assert cli.main(["build", "--out", str(out), "--prefix", value]) == cli.EXIT_BAD_INPUT
    err = capsys.readouterr().err.strip()
    assert err.startswith("marc-codegen: error: --prefix: must be a C identifier") and "\n" not in err
    assert not out.exists()
    f = tmp_path / "bad.toml"
    f.write_text(f'[codegen]\nprefix = "{value}"\n')
    assert cli.main(["build", "--out", str(out), "--config", str(f)]) == cli.EXIT_BAD_INPUT
    assert capsys.readouterr().err.startswith("marc-codegen: error: codegen.prefix: must be a C identifier")
    assert not out.exists()


# --- Makefile: out of tree only, precision known -----------------------------------

def test_makefile_builds_beside_the_folder_and_never_inside(tmp_path, double_files):
    need("make", "cc")
    gen = _write(double_files, tmp_path / "gen")
    before = _listing(gen)
    r = subprocess.run(["make", "-C", str(gen)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert _listing(gen) == before
    assert (tmp_path / "gen-build" / "host" / "example_main").exists()
    r = subprocess.run(["make", "-C", str(gen), f"BUILD_DIR={gen / 'build'}"], capture_output=True,
                       text=True)
    assert r.returncode != 0 and "out-of-tree builds only" in r.stderr
    assert _listing(gen) == before
    elsewhere = tmp_path / "elsewhere"
    r = subprocess.run(["make", "-f", str(gen / "Makefile"), f"BUILD_DIR={elsewhere}", "lib"],
                       cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (elsewhere / "host" / "libmarc.a").exists() and _listing(gen) == before


def test_makefile_refuses_cortex_m4f_on_a_double_folder(tmp_path, double_files, float_files):
    need("make")
    gen = _write(double_files, tmp_path / "gen")
    r = subprocess.run(["make", "-C", str(gen), "TARGET=cortex-m4f"], capture_output=True, text=True)
    assert r.returncode != 0
    assert "generated with double precision" in r.stderr and "--precision float" in r.stderr
    assert not (tmp_path / "gen-build").exists()
    # the float folder is not refused (a dry run needs no cross compiler)
    genf = _write(float_files, tmp_path / "genf")
    r = subprocess.run(["make", "-n", "-C", str(genf), "TARGET=cortex-m4f"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


# --- CMake --------------------------------------------------------------------------

def _cmake(src: Path, build: Path, toolchain_file: str, *extra):
    # the documented form: the plain file name, which CMake finds in the source folder
    return subprocess.run(["cmake", "-S", str(src), "-B", str(build),
                           f"-DCMAKE_TOOLCHAIN_FILE={toolchain_file}", *extra],
                          capture_output=True, text=True, cwd=build.parent)


def test_cmake_host_configures_builds_and_runs_out_of_tree(tmp_path, double_files, model):
    need("cmake", "cc")
    gen = _write(double_files, tmp_path / "gen")
    before = _listing(gen)
    build = tmp_path / "build"
    r = _cmake(gen, build, "toolchain-host.cmake", "-DCMAKE_COMPILE_WARNING_AS_ERROR=ON")
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run(["cmake", "--build", str(build), "-j", "2"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    for c in model.controllers:
        assert (build / f"lib{c.name}.a").exists(), c.name
    assert (build / "libmarc_sim.a").exists()
    assert subprocess.run([str(build / "example_main")]).returncode == 0
    assert _listing(gen) == before
    flags = (build / "CMakeFiles" / "marc.dir" / "flags.make").read_text()
    for f in toolchain.BITEXACT + toolchain.STRICT:
        assert f in flags, f


def test_cmake_refuses_an_in_tree_build(tmp_path, double_files):
    need("cmake", "cc")
    gen = _write(double_files, tmp_path / "gen")
    r = _cmake(gen, gen / "build", "toolchain-host.cmake")
    assert r.returncode != 0 and "out-of-tree builds only" in r.stderr


def test_cmake_cortex_m4f_float_builds_and_double_is_refused(tmp_path, double_files, float_files):
    need("cmake", "arm-none-eabi-gcc")
    gen = _write(double_files, tmp_path / "gen")
    r = _cmake(gen, tmp_path / "b_double", M4F_TOOLCHAIN)
    assert r.returncode != 0 and "generated with double precision" in r.stderr
    genf = _write(float_files, tmp_path / "genf")
    build = tmp_path / "b_float"
    r = _cmake(genf, build, M4F_TOOLCHAIN, "-DCMAKE_COMPILE_WARNING_AS_ERROR=ON")
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run(["cmake", "--build", str(build), "-j", "2"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert (build / "example_main.elf").exists() and not (build / "libmarc_sim.a").exists()
    undef = subprocess.run(["arm-none-eabi-nm", "-u", str(build / "libmarc.a")], capture_output=True,
                           text=True, check=True).stdout
    assert "__aeabi_d" not in undef
    head = subprocess.run(["arm-none-eabi-readelf", "-A", str(build / "libmarc.a")],
                          capture_output=True, text=True).stdout
    assert "VFPv4-D16" in head and "Tag_ABI_VFP_args: VFP registers" in head


# --- one toolchain module -----------------------------------------------------------

def test_every_build_reads_the_toolchain_module(double_files, float_files):
    assert extension.CFLAGS == toolchain.HOST
    mk = double_files["Makefile"]
    assert f"FPFLAGS ?= {toolchain.join(toolchain.BITEXACT)}" in mk
    assert f"WARN ?= {toolchain.join(toolchain.STRICT)}" in mk
    assert f"ARCH := {toolchain.join(toolchain.M4F_ARCH)}" in mk
    assert toolchain.join(toolchain.M4F_ARCH) in float_files[M4F_TOOLCHAIN]
    out = subprocess.run([sys.executable, "-m", "codegen.toolchain", "fuzz"], capture_output=True,
                         text=True, check=True).stdout.split()
    assert out == list(toolchain.FUZZ)


# --- bare metal and package data ---------------------------------------------------

def test_bare_metal_build_reads_the_runtime_and_writes_only_the_build_folder(tmp_path, float_files):
    from codegen import baremetal
    need(*baremetal.TOOLS)
    before = _listing(baremetal.RUNTIME)
    gen = _write(float_files, tmp_path / "gen")
    main = tmp_path / "main.c"
    main.write_text('#include "bench.h"\n#include "arc.h"\nint main(void)\n{\n    arc_params_t p;\n'
                    '    arc_state_t x;\n    arc_init(&p, &x);\n    bench_start();\n    bench_stop();\n'
                    '    return 0;\n}\n')
    elf = baremetal.elf("t", [gen / "arc.c", main], [f"-I{gen}"], tmp_path / "build")
    assert elf == (tmp_path / "build" / "t.elf").resolve() and elf.exists()
    assert baremetal.plugin(tmp_path / "build").exists()
    assert _listing(baremetal.RUNTIME) == before
    # compiled with the toolchain module's flags
    stamp = (tmp_path / "build" / "t" / "config.stamp").read_text()
    for f in toolchain.M4F_ARCH + toolchain.BITEXACT:
        assert f in stamp, f


def test_harness_sources_are_package_data():
    from importlib import resources
    from codegen import bench, baremetal
    assert (bench.BENCH_DIR / "host_step.c").is_file()
    assert bench.BENCH_DIR == Path(str(resources.files("codegen.harness")))
    for f in ("Makefile", "startup.c", "semihost.c", "syscalls.c", "bench.c", "mps2_an386.ld",
              "insn_count.c", "qemu_plugin_api.h", "run_count.py"):
        assert (baremetal.RUNTIME / f).is_file(), f
    text = (Path(__file__).resolve().parents[1] / "pyproject.toml").read_text()
    pkg = tomllib.loads(text)["tool"]["setuptools"]
    assert pkg["package-dir"]["codegen.harness"] == "bench"
    assert pkg["package-dir"]["codegen.harness.target"] == "bench/target"
    import fnmatch
    runtime = Path(__file__).resolve().parents[1] / "bench" / "target"
    pats = pkg["package-data"]["codegen.harness.target"]
    for p in runtime.iterdir():
        if p.is_file() and p.suffix in (".c", ".h", ".ld") or p.name == "Makefile":
            assert any(fnmatch.fnmatch(p.name, pat) for pat in pats), p.name


def test_pil_with_a_missing_tool_says_which_package_in_one_line(monkeypatch, capsys):
    from codegen import baremetal
    real = shutil.which
    monkeypatch.setattr(baremetal.shutil, "which",
                        lambda t: None if t == "qemu-system-arm" else real(t))
    assert cli.main(["pil"]) == 1
    err = capsys.readouterr().err.strip()
    assert err == ("marc-codegen: pil: cannot run: qemu-system-arm not found "
                   "(Debian: apt install qemu-system-arm)")


def test_bench_with_a_skipped_section_is_not_a_pass(monkeypatch, tmp_path, capsys):
    from codegen import bench

    def fake_run(out, quick, cfg):
        (Path(out) / "bench.md").parent.mkdir(parents=True, exist_ok=True)
        (Path(out) / "bench.md").write_text("table\n")
        skip = {"skipped": toolchain.missing_tool("valgrind")}
        return {"controllers": {"arc": {"callgrind": skip}, "marc": {"callgrind": skip}}}
    monkeypatch.setattr(bench, "run", fake_run)
    assert cli.main(["bench", "--quick", "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["marc-codegen: bench: skipped callgrind: valgrind not found "
                   "(Debian: apt install valgrind) (2 controllers)"]


def test_pil_subcommand_runs_and_matches_the_host(capsys):
    from codegen import pil
    if pil.missing_tools():
        pytest.skip(pil.missing_tools()[0])
    assert cli.main(["pil", "--controller", "arc", "--steps", "500"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("pil: arc, 500 steps on qemu mps2-an386") and "-> OK" in out
