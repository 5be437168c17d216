"""Bad configurations: one-line error naming the key and the rule, exit 2, nothing written."""
import hashlib
from pathlib import Path

import pytest

from codegen import cli, config


def _tree_digest(folder: Path) -> str:
    h = hashlib.sha256()
    for p in sorted(folder.rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(folder)).encode() + p.read_bytes())
    return h.hexdigest()


BAD = [
    ("[arc]\nc1x = 1.0\n", "arc.c1x", "unknown key"),
    ("[nosuch]\na = 1\n", "nosuch", "unknown section"),
    ("[arc]\nc1 = \"fast\"\n", "arc.c1", "must be a number"),
    ("[arc]\nadapt = 1\n", "arc.adapt", "must be a boolean"),
    ("[rig]\nsubsteps = 2.5\n", "rig.substeps", "must be an integer"),
    ("[suspension]\nm_s = -285.0\n", "suspension.m_s", "must be > 0"),
    ("[suspension]\nm_us = 0.0\n", "suspension.m_us", "must be > 0"),
    ("[actuator]\nA_p = 0\n", "actuator.A_p", "must be > 0"),
    ("[actuator]\nV = -1e-4\n", "actuator.V", "must be > 0"),
    ("[actuator]\nbeta = 0.0\n", "actuator.beta", "must be > 0"),
    ("[rig]\nbeta = -4.4e7\n", "rig.beta", "must be > 0"),
    ("[sample]\nT = 0.0\n", "sample.T", "must be > 0"),
    ("[marc]\ntheta_1m = 2.0\ntheta_1M = 1.0\ntheta_hat0 = 1.5\n", "marc.theta_1m", "must be < marc.theta_1M"),
    ("[arc]\ntheta_hat0 = 1.5\n", "arc.theta_hat0", "must lie in"),
    ("[arc]\ntheta_hat0 = 0.5\n", "arc.theta_hat0", "must lie in"),
    ("inherit = false\n[arc]\nc1 = 100.0\n", "missing key", "inherit = false"),
    ("[arc\nc1 = 1\n", "not valid TOML", ""),
]


@pytest.mark.parametrize("text,key,rule", BAD)
def test_bad_config_is_refused_and_nothing_is_written(tmp_path, capsys, text, key, rule):
    cfg_file = tmp_path / "bad.toml"
    cfg_file.write_text(text)
    out = tmp_path / "out"
    code = cli.main(["build", "--config", str(cfg_file), "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert len(err.splitlines()) == 1
    assert key in err and rule in err
    assert not out.exists()


def test_failed_generation_leaves_existing_output_as_it_was(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(["build", "--out", str(out)]) == 0
    before = _tree_digest(out)
    cfg_file = tmp_path / "bad.toml"
    cfg_file.write_text("[suspension]\nk_s = -1.0\n")
    assert cli.main(["build", "--config", str(cfg_file), "--out", str(out)]) == 2
    assert _tree_digest(out) == before


def test_user_file_overrides_a_subset(tmp_path):
    f = tmp_path / "mine.toml"
    f.write_text("[arc]\nc1 = 120\n[sample]\nT = 1e-4\n")
    cfg = config.load(f)
    assert cfg.get("arc.c1") == 120.0 and isinstance(cfg.get("arc.c1"), float)
    assert cfg.get("sample.T") == 1e-4
    assert cfg.get("arc.eps11") == 15000.0        # untouched keys keep the paper's values


def test_every_default_has_a_unit(cfg):
    for section, table in cfg.values.items():
        for key in table:
            assert cfg.units[section].get(key), f"{section}.{key} has no unit beside it"


def test_a_late_failure_leaves_existing_output_as_it_was(tmp_path, capsys, monkeypatch):
    """Everything rendered, written to the stage and compiled, then verification
    fails: the existing output is exactly as it was, no stage is left."""
    import shutil

    from conftest import ROOT
    out = tmp_path / "out"
    shutil.copytree(ROOT / "generated", out)
    before = _tree_digest(out)
    cfg_file = tmp_path / "other.toml"
    cfg_file.write_text("[arc]\nc1 = 120.0\n")           # valid: a different output
    monkeypatch.setattr(cli, "_verify_all", lambda ext, tables=True: False)
    assert cli.main(["build", "--config", str(cfg_file), "--out", str(out)]) == 1
    assert "left as it was" in capsys.readouterr().out
    assert _tree_digest(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == [".out.lock", "other.toml", "out"]
