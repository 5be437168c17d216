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


def test_report_tables_keeps_headings_and_tables():
    rep = ("# T\n\n## 1. Force loop\n\ntext\n| paper | reproduced |\n|---|---|\n| a | b |\n\nmore\n"
           "| run | x |\n|---|---|\n| r | 1 |\n\n## 2. Other\nno table\n")
    assert readme.report_tables(rep) == ("### 1. Force loop\n\n| paper | reproduced |\n|---|---|\n| a | b |"
                                         "\n\n| run | x |\n|---|---|\n| r | 1 |")
