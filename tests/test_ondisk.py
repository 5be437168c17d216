"""`marc-codegen verify --out DIR` reads the disk: manifest hashes first, then the
closed loop of an extension compiled from the files in DIR."""
import json
import shutil

import pytest

from codegen import cli, generate, publish
from conftest import ROOT


@pytest.fixture()
def folder(tmp_path):
    out = tmp_path / "gen"
    shutil.copytree(ROOT / "generated", out)
    return out


def _edit_c1(path):
    text = path.read_text()
    assert "140.0, /* c1 */" in text
    path.write_text(text.replace("140.0, /* c1 */", "999.0, /* c1 */"))


def test_an_unedited_folder_verifies(folder, capsys):
    assert cli.main(["verify", "--out", str(folder)]) == 0
    out = capsys.readouterr().out
    n = sum(1 for f in folder.iterdir() if f.name != publish.MANIFEST)   # every file but the manifest
    assert f"{n} files match MANIFEST.json" in out and "MISMATCH" not in out


def test_an_edited_file_is_named(folder, capsys):
    _edit_c1(folder / "arc.c")
    assert cli.main(["verify", "--out", str(folder)]) == 1
    err = capsys.readouterr().err
    assert "arc.c: differs from MANIFEST.json" in err and "marc.c" not in err


def test_a_missing_file_is_named(folder, capsys):
    (folder / "sim.c").unlink()
    assert cli.main(["verify", "--out", str(folder)]) == 1
    assert "sim.c: missing" in capsys.readouterr().err


def test_an_edit_with_a_matching_manifest_fails_the_closed_loop(folder, capsys):
    """The closed loop runs the C on disk: an edit whose manifest was also updated
    still differs from CasADi."""
    _edit_c1(folder / "arc.c")
    m = json.loads((folder / publish.MANIFEST).read_text())
    m["files"]["arc.c"] = publish.digest((folder / "arc.c").read_bytes())
    (folder / publish.MANIFEST).write_text(json.dumps(m))
    assert cli.main(["verify", "--out", str(folder)]) == 1
    out = capsys.readouterr().out
    assert "sim_arc" in out and "MISMATCH" in out.split("sim_arc")[1].splitlines()[0]


@pytest.mark.parametrize("setup,needle", [
    (lambda f: (f / publish.MANIFEST).unlink(), "no MANIFEST.json"),
    (lambda f: (f / publish.MANIFEST).write_text("[]"), "not a marc-codegen manifest"),
    (lambda f: shutil.rmtree(f), "no such folder"),
])
def test_a_folder_that_is_not_ours_is_bad_input(folder, capsys, setup, needle):
    setup(folder)
    assert cli.main(["verify", "--out", str(folder)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err


def test_another_configuration_is_bad_input(folder, tmp_path, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text("[arc]\nc1 = 120.0\n")
    assert cli.main(["verify", "--out", str(folder), "--config", str(cfg)]) == 2
    assert "another configuration" in capsys.readouterr().err


def test_unknown_block_names_are_key_errors(model):
    with pytest.raises(KeyError, match="known: arc"):
        model.block("nope")
    with pytest.raises(KeyError, match="nope"):
        model.loop("nope")
