"""The compiled-extension cache heals: hashed entries, rebuilt when corrupt (one line
on stderr), keyed on the compiler and flags, locked for concurrent first use."""
import os
import subprocess
import sys

import pytest

from codegen import cli, extension, refcache
from conftest import ROOT

_PROG = """
import sys
from codegen import extension
files = {"t.c": "#include \\"t.h\\"\\nint add(int a, int b) { return a + b + %(k)d; }\\n",
         "t.h": "int add(int a, int b);\\n"}
name, path = extension.build(files, "int add(int a, int b);")
mod = extension._import(name, path)
print(name, mod.lib.add(2, 3))
"""


def _run(cache, k=0, env=None):
    r = subprocess.run([sys.executable, "-c", _PROG % {"k": k}], capture_output=True, text=True, cwd=ROOT,
                       env={**os.environ, "MARC_CODEGEN_CACHE": str(cache), **(env or {})}, timeout=300)
    assert r.returncode == 0, r.stderr
    name, value = r.stdout.split()
    return name, int(value), r.stderr


def _module(cache, name):
    return next((cache / name).glob(f"{name}*.so"))


@pytest.mark.parametrize("damage", ["truncate", "delete", "flip", "entry"])
def test_a_corrupt_entry_is_rebuilt_with_one_line(tmp_path, damage):
    name, v, err = _run(tmp_path)
    assert v == 5 and err == ""
    so = _module(tmp_path, name)
    if damage == "truncate":
        so.write_bytes(so.read_bytes()[:1000])
    elif damage == "delete":
        so.unlink()
    elif damage == "flip":              # same size, one changed byte in the code
        data = bytearray(so.read_bytes())
        data[len(data) // 2] ^= 0xFF
        so.write_bytes(bytes(data))
    else:
        (tmp_path / name / extension.ENTRY).write_text("{not json")
    name2, v, err = _run(tmp_path)
    assert name2 == name and v == 5
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "cache" in lines[0] and "rebuilding" in lines[0], err
    _, _, err = _run(tmp_path)          # healed: no more complaint
    assert err == ""


def test_the_key_includes_compiler_and_flags(tmp_path):
    a, _, _ = _run(tmp_path)
    b, _, _ = _run(tmp_path, env={"CC": "cc"})          # another compiler path, same gcc maybe
    c, _, _ = _run(tmp_path, env={"CFLAGS": "-O1"})
    assert len({a, b, c}) == 3
    d, _, _ = _run(tmp_path)
    assert d == a


def test_concurrent_first_use_builds_once(tmp_path):
    procs = [subprocess.Popen([sys.executable, "-c", _PROG % {"k": 7}], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, cwd=ROOT,
                              env={**os.environ, "MARC_CODEGEN_CACHE": str(tmp_path)}) for _ in range(4)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0] * 4, outs
    assert {o[0].split()[1] for o in outs} == {"12"}
    assert all(o[1] == "" for o in outs)
    assert len([p for p in tmp_path.glob("_marc_*") if p.is_dir() and "." not in p.name]) == 1


def test_cache_info_and_clear(tmp_path, capsys, monkeypatch):
    _run(tmp_path)
    _run(tmp_path, k=1)
    monkeypatch.setenv("MARC_CODEGEN_CACHE", str(tmp_path))
    refcache.remember("a" * 64, "b" * 64)
    assert cli.main(["cache", "info"]) == 0
    out = capsys.readouterr().out
    assert str(tmp_path) in out and "entries: 2" in out and "corrupt: 0" in out
    assert "reference-run digests: 1" in out
    so = _module(tmp_path, extension.entries()[0].name)
    so.write_bytes(b"junk")
    assert cli.main(["cache", "info"]) == 0
    assert "corrupt: 1" in capsys.readouterr().out
    assert cli.main(["cache", "clear"]) == 0
    assert "removed 2 cache entries and 1 reference-run digests" in capsys.readouterr().out
    assert extension.entries() == [] and refcache.entries() == []


def test_old_entries_are_pruned(tmp_path, monkeypatch):
    monkeypatch.setenv("MARC_CODEGEN_CACHE", str(tmp_path))
    for k in range(3):
        _run(tmp_path, k=k)
    assert len(extension.entries()) == 3
    assert len(extension.prune(keep=1)) == 2 and len(extension.entries()) == 1
