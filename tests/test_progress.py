"""Progress goes to stderr, never to stdout (stdout carries the results)."""
from codegen import progress


def test_steps_yield_every_item_and_report_on_stderr_only(capsys):
    assert list(progress.steps(["a", "b", "c"], "work")) == ["a", "b", "c"]
    out, err = capsys.readouterr()
    assert out == ""
    assert err.splitlines() == ["work: 1/3 a", "work: 2/3 b", "work: 3/3 c"]


def test_note_is_one_line_on_stderr(capsys):
    progress.note("compiling ...")
    assert capsys.readouterr() == ("", "compiling ...\n")
