"""The output folder as a transaction (codegen.publish): all or nothing, never missing,
locked, umask, symlinks, the user's files kept, killed runs cleaned."""
import multiprocessing as mp
import os
import stat

import pytest

from codegen import generate, publish

FILES = {f"f{i}.c": f"/* file {i} */\n" * 50 for i in range(12)}


def _tree(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def _siblings(folder):
    return sorted(p.name for p in folder.parent.iterdir() if p.name != folder.name)


def test_failure_after_the_files_are_staged_leaves_the_output_as_it_was(tmp_path):
    out = tmp_path / "gen"
    generate.write_atomic(FILES, out)
    before = _tree(out)
    new = {n: t.replace("file", "FILE") for n, t in FILES.items()}
    with pytest.raises(RuntimeError):
        with publish.Staging(out) as st:
            st.write(new)                       # every file written: the failure is late
            assert _tree(st.path) != before
            raise RuntimeError("verification failed")
    assert _tree(out) == before
    assert _siblings(out) == [".gen.lock"]      # no stage left behind


def test_commit_replaces_and_keeps_only_the_previous_version(tmp_path):
    """The replaced folder stays as .gen.previous (a reader that opened it just before
    the swap must not see it emptied) until the next build removes it: one at most."""
    out = tmp_path / "gen"
    generate.write_atomic(FILES, out)
    assert _siblings(out) == [".gen.lock"]              # nothing was replaced
    for k in range(3):
        new = dict(FILES, **{"f0.c": f"changed {k}\n"})
        generate.write_atomic(new, out)
        assert (out / "f0.c").read_text() == f"changed {k}\n"
        assert publish.read_manifest(out)["files"]["f0.c"] == publish.digest(f"changed {k}\n".encode())
        assert _siblings(out) == [".gen.lock", ".gen.previous"]
        old = FILES["f0.c"] if k == 0 else f"changed {k - 1}\n"
        assert (tmp_path / ".gen.previous" / "f0.c").read_text() == old


def test_leftovers_of_a_killed_run_are_removed(tmp_path):
    out = tmp_path / "gen"
    for name in (".gen.stage-123-abcd", ".gen.stage-old-ffff"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "half.c").write_text("x")
    (tmp_path / ".other.stage-1-aa").mkdir()     # another folder's: not ours to clean
    generate.write_atomic(FILES, out)
    assert _siblings(out) == [".gen.lock", ".other.stage-1-aa"]


def test_permissions_follow_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        generate.write_atomic(FILES, tmp_path / "gen")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "gen").stat().st_mode) == 0o755
    assert stat.S_IMODE((tmp_path / "gen" / "f1.c").stat().st_mode) == 0o644


def test_a_symlinked_output_stays_a_symlink(tmp_path):
    real = tmp_path / "real"
    generate.write_atomic(FILES, real)
    link = tmp_path / "link"
    link.symlink_to(real)
    generate.write_atomic(dict(FILES, **{"f0.c": "new\n"}), link)
    assert link.is_symlink() and os.path.realpath(link) == str(real)
    assert (real / "f0.c").read_text() == "new\n"


def test_files_the_manifest_does_not_own_are_kept(tmp_path):
    out = tmp_path / "gen"
    generate.write_atomic(FILES, out)
    (out / "my_board.c").write_text("int board;\n")
    (out / "build").mkdir()
    (out / "build" / "f0.o").write_bytes(b"\x7fELF")
    generate.write_atomic(dict(FILES, **{"f0.c": "new\n"}), out)
    assert (out / "my_board.c").read_text() == "int board;\n"
    assert (out / "build" / "f0.o").read_bytes() == b"\x7fELF"
    assert (out / "f0.c").read_text() == "new\n"


def test_a_user_file_a_build_would_overwrite_is_refused_by_name(tmp_path):
    out = tmp_path / "gen"
    generate.write_atomic({n: t for n, t in FILES.items() if n != "f3.c"}, out)
    (out / "f3.c").write_text("mine\n")
    with pytest.raises(publish.PublishError, match="f3.c"):
        generate.write_atomic(FILES, out)
    assert (out / "f3.c").read_text() == "mine\n"


def test_refuses_to_replace_a_folder_it_did_not_write(tmp_path):
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep me")
    with pytest.raises(publish.PublishError, match="not written by marc-codegen"):
        generate.write_atomic(FILES, foreign)
    assert (foreign / "notes.txt").read_text() == "keep me"


def test_a_generated_name_cannot_leave_the_folder(tmp_path):
    with pytest.raises(publish.PublishError):
        generate.write_atomic(dict(FILES, **{"../evil.c": "x"}), tmp_path / "gen")
    assert not (tmp_path / "evil.c").exists() and not (tmp_path / "gen").exists()


_READER = """
import os, sys, time
out, stop = sys.argv[1], sys.argv[2]
n = missing = 0
while not os.path.exists(stop):
    try:
        missing += "MANIFEST.json" not in os.listdir(out)
    except FileNotFoundError:
        missing += 1
    n += 1
print(n, missing)
"""


@pytest.mark.slow
def test_the_folder_is_never_missing_while_it_is_replaced(tmp_path):
    """A reader in another process (truly concurrent) lists the folder while it is
    replaced 60 times; with the two-rename fallback it sees it missing."""
    import subprocess
    import sys
    out = tmp_path / "gen"
    generate.write_atomic(FILES, out)
    if not publish.exchange_supported(tmp_path):
        pytest.skip("no renameat2(RENAME_EXCHANGE) on this file system (fallback: two renames)")
    stop = tmp_path / "stop"
    r = subprocess.Popen([sys.executable, "-c", _READER, str(out), str(stop)], stdout=subprocess.PIPE,
                         text=True)
    try:
        for i in range(60):
            generate.write_atomic(dict(FILES, **{"f0.c": f"v{i}\n"}), out)
    finally:
        stop.write_text("")
        listings, missing = map(int, r.communicate(timeout=30)[0].split())
    assert listings > 100 and missing == 0, (listings, missing)


def _builder(out, k):
    for i in range(5):
        generate.write_atomic(dict(FILES, **{"f0.c": f"writer {k} run {i}\n"}), out)


@pytest.mark.slow
def test_concurrent_builds_of_one_folder_are_serialised(tmp_path):
    out = tmp_path / "gen"
    ctx = mp.get_context("fork")
    procs = [ctx.Process(target=_builder, args=(out, k)) for k in range(4)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
    assert [p.exitcode for p in procs] == [0, 0, 0, 0]
    m = publish.read_manifest(out)
    assert all(publish.digest((out / n).read_bytes()) == h for n, h in m["files"].items())
    assert _siblings(out) == [".gen.lock", ".gen.previous"]     # no stage left, one previous version
