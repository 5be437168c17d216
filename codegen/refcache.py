"""The digests of CasADi's reference runs, kept by what determines them.

A reference run (simulate.reference_run) is a pure function of CasADi's version, the
closed loop's CasADi function (its serialization, every block inside it), the
parameters, the initial state and the record.  Its log's sha256 is kept under the
sha256 of those.  A verification whose C log hashes to the kept digest has produced
that very log, bit for bit, so CasADi need not evaluate it again: a warm build spends
no time in CasADi's virtual machine.  Any other log (a float build, a changed
printer, a broken template) misses, and CasADi runs the loop; the digest is kept
only from such a run.  An entry is 64 hex digits in cache_dir()/reference/KEY."""
from __future__ import annotations

import hashlib
import os
import tempfile
import time
from pathlib import Path

import casadi as ca
import numpy as np

MAX_ENTRIES = 4096       # 65 bytes each; the oldest beyond this go after a write


def folder() -> Path:
    from .extension import cache_dir
    return cache_dir() / "reference"


def _arr(a) -> bytes:
    a = np.ascontiguousarray(a, dtype=np.float64)
    return repr(a.shape).encode() + a.tobytes()


def key(step: ca.Function, *arrays) -> str:
    """sha256 over CasADi's version, the step's serialization and the arrays' shapes and
    float64 bytes (parameters, initial state, record; the caller's order)."""
    h = hashlib.sha256(f"casadi {ca.__version__}\n".encode())
    h.update(step.serialize().encode())
    for a in arrays:
        h.update(_arr(a))
    return h.hexdigest()


def digest(log: np.ndarray) -> str:
    return hashlib.sha256(_arr(log)).hexdigest()


def known(k: str) -> str | None:
    """The digest kept for key k, None if there is none (or it is unreadable)."""
    try:
        text = (folder() / k).read_text(encoding="ascii").strip()
    except (OSError, UnicodeDecodeError):
        return None
    return text if len(text) == 64 and all(c in "0123456789abcdef" for c in text) else None


def remember(k: str, d: str) -> None:
    """Keep digest d for key k (atomically; a cache that cannot be written is skipped)."""
    f = folder()
    try:
        f.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=f, prefix=".tmp-")
        with os.fdopen(fd, "w", encoding="ascii") as fh:
            fh.write(d + "\n")
        os.replace(tmp, f / k)
    except OSError:
        return
    prune(MAX_ENTRIES)


def _mtime(p: Path) -> float:
    try:
        return p.stat().st_mtime
    except OSError:          # removed by another process's prune meanwhile
        return -1.0


def _listing() -> list[Path]:
    try:
        return list(folder().iterdir())
    except OSError:          # no cache folder yet (or not a folder)
        return []


def entries(listing: list[Path] | None = None) -> list[Path]:
    """The kept digests, oldest first (of `listing`, the folder's, when given)."""
    names = _listing() if listing is None else listing
    return sorted((p for p in names if not p.name.startswith(".")), key=_mtime)


STALE_TMP_S = 3600.0     # a write takes microseconds: an older .tmp- file's writer was killed


def prune(keep: int) -> int:
    """Remove the oldest entries beyond keep, and the .tmp- files of writers killed
    mid-write (all of them when keep is 0: a live writer's replace then fails, and it
    skips); how many entries went."""
    listing = _listing()
    es = entries(listing)
    gone = es[:-keep] if keep else es
    now = time.time()
    stale = [p for p in listing if p.name.startswith(".tmp-")
             and (not keep or 0 <= _mtime(p) < now - STALE_TMP_S)]
    for p in gone + stale:
        try:
            p.unlink()
        except OSError:
            pass
    return len(gone)
