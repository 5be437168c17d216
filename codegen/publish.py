"""Publishing an output folder as a transaction.

    with publish.Staging(out) as st:      # lock, clean what killed runs left, stage folder
        st.write(files)                   # files + MANIFEST.json into the stage
        ... compile and verify from st.path ...
        st.commit()                       # the stage takes the place of `out` in one step

Only a committed stage replaces `out`; leaving the block without commit() (an
exception, a failed verification) removes the stage and leaves `out` as it was.

* One step, never missing: on Linux the stage and `out` are swapped with
  renameat2(RENAME_EXCHANGE), so every reader sees either the old or the new
  folder (docs/trust.md says why this and not versioned folders).  Where the
  call is missing (other kernels, some file systems) two renames are used and the
  folder is absent between them; `exchange_supported()` tells which.
* Killed runs: stages are hidden siblings named `.OUT.stage-*`; each run removes
  those of its own folder while it holds the lock.
* The replaced folder is kept as `.OUT.previous` until the next build of `out`
  removes it: deleting it at once would empty it under a reader that opened it just
  before the swap (measured: 1 listing in 91364 saw the old folder half-removed).
* Lock: fcntl.flock on the sibling `.OUT.lock` serialises builds of one folder.
* Permissions: folders and files are created with the process umask (not mkdtemp's 0700).
* A symlinked `out` stays a symlink: its target folder is the one replaced.
* Files the manifest does not own (a user's my_board.c, make's build/) are kept:
  copied into the stage before the swap.  One that a build would overwrite
  (same name as a generated file) is refused, naming it.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import errno
import fcntl
import hashlib
import json
import os
import secrets
import shutil
from pathlib import Path

from . import __version__

MANIFEST = "MANIFEST.json"
COMMAND = "marc-codegen build"
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


class PublishError(Exception):
    """The output folder cannot be published; the message names it and why (exit 2)."""


def _renameat2():
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6", use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return None
    fn.argtypes = (ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint)
    fn.restype = ctypes.c_int
    return fn


_RENAMEAT2 = _renameat2()


def exchange(a: Path, b: Path) -> bool:
    """Swap two existing paths atomically; False where the system cannot."""
    if _RENAMEAT2 is None:
        return False
    if _RENAMEAT2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP):
        return False
    raise OSError(err, os.strerror(err), str(b))


def exchange_supported(folder: Path) -> bool:
    """Whether `folder`'s file system swaps folders atomically (probe with two empty folders)."""
    a, b = folder / f".probe-{secrets.token_hex(4)}", folder / f".probe-{secrets.token_hex(4)}"
    a.mkdir()
    b.mkdir()
    try:
        return exchange(a, b)
    finally:
        a.rmdir()
        b.rmdir()


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def manifest_text(files: dict[str, str], meta: dict | None = None) -> str:
    m = {"generator": f"marc-codegen {__version__}", "command": COMMAND, **(meta or {}),
         "files": {n: digest(t.encode()) for n, t in sorted(files.items())}}
    return json.dumps(m, indent=2, sort_keys=True) + "\n"


def read_manifest(folder: Path) -> dict | None:
    """The manifest of a folder we wrote, None if there is none; PublishError if unreadable."""
    p = Path(folder) / MANIFEST
    if not p.exists():
        return None
    try:
        from .userfile import read_text
        m = json.loads(read_text(p, "--out", "marc-codegen manifest", 1 << 20, PublishError))
        files = m["files"]
        if not isinstance(files, dict) or not all(isinstance(v, str) for v in files.values()):
            raise ValueError("files")
        return m
    except (OSError, ValueError, KeyError, TypeError, RecursionError):
        raise PublishError(f"{p}: not a marc-codegen manifest (unreadable or malformed)") from None


def check_out(out: Path, option: str) -> None:
    """`out` can become the output folder: it is a folder or absent, in a folder that
    exists.  Checked before a command's minutes of work, and again when publishing."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise PublishError(f"{option}: {out}: exists and is not a folder")
    check_parent(out, option)


def check_parent(out: Path, option: str) -> None:
    """The folder that will hold `out` must exist and be a folder: an output is never
    put into folders a typo made (build, fmu and study --out alike)."""
    parent = Path(os.path.abspath(out)).parent
    if not parent.exists():
        raise PublishError(f"{option}: {out}: its folder {parent} does not exist (create it first; "
                           "marc-codegen makes no parent folders)")
    if not parent.is_dir():
        raise PublishError(f"{option}: {out}: cannot write there, {parent} is not a folder")


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class Staging:
    def __init__(self, out: Path):
        out = Path(out)
        # A symlinked --out is respected: publish into the folder it points to.
        self.link = out if out.is_symlink() else None
        self.out = Path(os.path.realpath(out)) if self.link else Path(os.path.abspath(out))
        self.parent = self.out.parent
        self.prefix = f".{self.out.name}.stage-"
        self.path: Path | None = None
        self._lock_fd: int | None = None
        self.committed = False
        self.exchanged: bool | None = None
        self.kept: list[str] = []

    # -- lifecycle -------------------------------------------------------------
    def __enter__(self) -> "Staging":
        out = self.out
        check_out(out, "--out")
        try:
            self._lock_fd = os.open(self.parent / f".{out.name}.lock", os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as exc:
            raise PublishError(f"{self.parent}: cannot write in the output's parent folder "
                               f"({exc.strerror or exc})") from None
        fcntl.flock(self._lock_fd, fcntl.LOCK_EX)
        try:
            self._check_owner()
            self.clean_leftovers()
            self.path = self.parent / f"{self.prefix}{os.getpid()}-{secrets.token_hex(4)}"
            os.mkdir(self.path, 0o777)        # the umask decides, as for any folder
        except BaseException:
            self._unlock()
            raise
        return self

    def __exit__(self, *exc) -> None:
        try:
            if self.path is not None and self.path.exists():
                shutil.rmtree(self.path, ignore_errors=True)
        finally:
            self._unlock()

    def _unlock(self) -> None:
        if self._lock_fd is not None:
            fcntl.flock(self._lock_fd, fcntl.LOCK_UN)
            os.close(self._lock_fd)
            self._lock_fd = None

    def clean_leftovers(self) -> list[Path]:
        """Remove stages of earlier (killed) runs of this folder; we hold its lock."""
        gone = []
        for p in self.parent.glob(f"{self.prefix}*"):
            shutil.rmtree(p, ignore_errors=True)
            gone.append(p)
        return gone

    def _check_owner(self) -> None:
        out = self.out
        if out.is_dir() and any(out.iterdir()) and read_manifest(out) is None:
            raise PublishError(f"{out}: not empty and not written by marc-codegen "
                               f"(no {MANIFEST}); refusing to replace it")

    # -- contents --------------------------------------------------------------
    def write(self, files: dict[str, str], meta: dict | None = None) -> None:
        for name in sorted(files):
            p = self.path / name
            if p.resolve().parent != self.path.resolve():
                raise PublishError(f"{name}: a generated file name must not leave the folder")
            self._write_file(p, files[name], name)
        self._write_file(self.path / MANIFEST, manifest_text(files, meta), MANIFEST)

    def _write_file(self, p: Path, text: str, name: str) -> None:
        try:
            with open(p, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
                fh.flush()
                os.fsync(fh.fileno())
        except OSError as exc:
            # a full disk: the user's path is named (the stage is removed on the way out)
            raise PublishError(f"{self.out / name}: cannot write it ({exc.strerror or exc}); "
                               f"{self.out} left as it was") from None

    def read(self) -> dict[str, str]:
        """The staged files as the manifest lists them (what gets compiled and verified)."""
        m = read_manifest(self.path)
        return {n: (self.path / n).read_text(encoding="utf-8") for n in m["files"]}

    def foreign(self) -> list[str]:
        """Entries of the current output that its manifest does not own."""
        if not self.out.is_dir():
            return []
        m = read_manifest(self.out)
        owned = set(m["files"]) | {MANIFEST} if m else {MANIFEST}
        return sorted(p.name for p in self.out.iterdir() if p.name not in owned)

    def commit(self) -> None:
        """Keep the user's files, then swap the stage in; the old folder goes away."""
        new = read_manifest(self.path)
        keep = self.kept = self.foreign()
        clash = [n for n in keep if n in new["files"]]
        if clash:
            raise PublishError(f"{self.out}: {', '.join(clash)} not written by marc-codegen but "
                               "a build writes it; move it away first")
        for name in keep:
            src, dst = self.out / name, self.path / name
            if src.is_dir() and not src.is_symlink():
                shutil.copytree(src, dst, symlinks=True)
            else:
                shutil.copy2(src, dst, follow_symlinks=False)
        _fsync_dir(self.path)
        previous = self.parent / f".{self.out.name}.previous"
        if previous.exists():               # retired a whole build ago: no reader holds it now
            shutil.rmtree(previous, ignore_errors=True)
        if self.out.exists():
            self.exchanged = exchange(self.path, self.out)
            if not self.exchanged:          # fallback: a short moment without the folder
                os.rename(self.out, previous)
                os.rename(self.path, self.out)
            else:
                # The old tree (now at the stage's name) is kept, not removed: a reader that
                # opened it just before the swap would see it emptied under its feet.
                os.rename(self.path, previous)
            self.path = None
        else:
            os.rename(self.path, self.out)
            self.exchanged = None
            self.path = None
        _fsync_dir(self.parent)
        self.committed = True
