"""What a firmware can check of the generated C: NAME_VERSION and NAME_CONFIG_DIGEST in
every header (the example refuses to build against another generation's header), and
NAME_defaults, the configured parameters as a linkable symbol."""
from __future__ import annotations

import subprocess

import pytest

from codegen import __version__, config, generate
from conftest import need


@pytest.fixture(scope="module")
def files(model):
    return generate.render_files(model)


def test_every_header_names_its_generation(files, model, cfg):
    major, minor, patch = (int(v) for v in __version__.split("."))
    digest = _firmware_digest(cfg)
    for b in model.blocks:
        h = files[f"{b.name}.h"]
        assert f"#define {b.name.upper()}_VERSION {major * 10000 + minor * 100 + patch}U" in h
        assert f"#define {b.name.upper()}_CONFIG_DIGEST 0x{digest}U" in h
    other = generate.render_files(generate.build_model(config.load(overrides={"marc": {"c1": 101.0}})))
    assert f"0x{_firmware_digest(config.load(overrides={'marc': {'c1': 101.0}}))}U" in other["marc.h"]
    assert other["marc.h"] != files["marc.h"]
    # the simulated rig is not the firmware's: a [rig]-only change keeps the digest
    rig = config.load(overrides={"rig": {"k_f": 5000.0}})
    assert f"#define MARC_CONFIG_DIGEST 0x{digest}U" in generate.render_files(generate.build_model(rig))["marc.h"]


def _firmware_digest(cfg) -> str:
    """sha256 of the configuration's values without [rig], written out here."""
    import hashlib
    import json
    values = {k: v for k, v in cfg.values.items() if k != "rig"}
    return hashlib.sha256(json.dumps(values, sort_keys=True).encode()).hexdigest()[:8]


def test_the_example_does_not_build_against_another_generation(files, tmp_path):
    need("cc")
    for n, t in files.items():
        (tmp_path / n).write_text(t)
    ok = subprocess.run(["cc", "-std=c99", "-c", "example_main.c", "-o", "ex.o"], cwd=tmp_path,
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    h = files["marc.h"]
    line = next(ln for ln in h.splitlines() if ln.startswith("#define MARC_CONFIG_DIGEST"))
    (tmp_path / "marc.h").write_text(h.replace(line, "#define MARC_CONFIG_DIGEST 0x00000000U"))
    bad = subprocess.run(["cc", "-std=c99", "-c", "example_main.c", "-o", "ex.o"], cwd=tmp_path,
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "another marc-codegen version or configuration" in bad.stderr


def test_the_defaults_are_a_linkable_const_symbol(files, ext, model, tmp_path):
    need("cc", "nm")
    for n, t in files.items():
        (tmp_path / n).write_text(t)
    subprocess.run(["cc", "-std=c99", "-O2", "-c", "marc.c", "-o", "marc.o"], cwd=tmp_path, check=True)
    syms = subprocess.run(["nm", "marc.o"], cwd=tmp_path, capture_output=True, text=True, check=True).stdout
    assert any(ln.split()[-2:] == ["R", "marc_defaults"] for ln in syms.splitlines()), syms
    d = ext.lib.marc_defaults
    for s in model.block("marc").params:
        assert getattr(d, s.name) == s.default, s.name
    assert d.d.sealed == 0
