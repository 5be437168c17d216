"""Measured tables in the README are written by the commands that measure them."""
import pytest

from codegen import cli, readme


def test_replace_section_rewrites_only_between_the_markers(tmp_path):
    f = tmp_path / "R.md"
    f.write_text("intro\n<!-- marc-codegen:bench -->\nold\n<!-- /marc-codegen:bench -->\noutro\n")
    readme.replace_section(f, "bench", "| a |\n|---|\n| 1 |")
    assert f.read_text() == ("intro\n<!-- marc-codegen:bench -->\n| a |\n|---|\n| 1 |\n"
                             "<!-- /marc-codegen:bench -->\noutro\n")


@pytest.mark.parametrize("text", ["no markers\n", "<!-- /marc-codegen:bench -->\n<!-- marc-codegen:bench -->\n"])
def test_missing_or_swapped_markers_are_refused_before_any_work(tmp_path, capsys, text):
    f = tmp_path / "R.md"
    f.write_text(text)
    assert cli.main(["bench", "--quick", "--out", str(tmp_path / "b"), "--readme", str(f)]) == 2
    assert "marc-codegen:bench" in capsys.readouterr().err
    assert not (tmp_path / "b").exists() and f.read_text() == text


ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("name", ["sample-study", "experiments", "bench"])
def test_measured_tables_live_in_docs_results_with_their_markers(name):
    readme.check(ROOT / "docs" / "results.md", name)      # raises MarkerError if broken


def test_the_readme_worked_example_is_a_valid_configuration(tmp_path):
    """The README's own-rig example must load as it is printed (a stale key fails here)."""
    import re
    from codegen import config
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```toml\n(.*?)```", text, flags=re.S)
    assert len(blocks) == 1
    f = tmp_path / "my_rig.toml"
    f.write_text(blocks[0], encoding="utf-8")
    cfg = config.load(f)
    assert cfg["suspension"]["m_s"] == 410.0 and cfg["sample"]["T"] == 1.0e-4
    assert cfg["mainloop"]["gain"] == "computed"
    assert cfg["suspension"]["m_us"] == config.load()["suspension"]["m_us"]   # inherited


def test_version_names_the_package_version(capsys):
    import re
    declared = re.search(r'^version = "([^"]+)"', (ROOT / "pyproject.toml").read_text(), re.M).group(1)
    with pytest.raises(SystemExit) as exc:
        cli.main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.startswith(f"marc-codegen {declared} ")


def test_readme_is_a_guide_and_every_linked_doc_exists():
    import re
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 250
    for link in re.findall(r"\]\(((?:docs/)[^)#]+)\)", text):
        assert (ROOT / link).exists(), link
