"""A file the user names (a configuration, a study, a log, a report): opened and
decoded with the same checks everywhere, each failure one error line naming the
option.

Only regular files are read: a FIFO, a device or a socket is refused without
blocking (it is opened with O_NONBLOCK and looked at before anything is read).
Every such file is UTF-8 (a BOM is allowed); UTF-16 is named as such, since
editors on some systems save it by default.  TOML is parsed here too, so that a
file nested deeper than the parser can follow is one error line, in every file.
"""
from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any, BinaryIO

try:
    import tomllib
except ModuleNotFoundError:      # Python 3.10: the same parser from PyPI
    import tomli as tomllib

UTF16_BOMS = (b"\xff\xfe", b"\xfe\xff")
UTF8_BOM = b"\xef\xbb\xbf"
_KINDS = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
          (stat.S_ISSOCK, "a socket"))


def _what(mode: int) -> str:
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def open_binary(path: Path, option: str, kind: str, error: type[Exception], name: str | None = None) -> BinaryIO:
    """The file opened for reading; a folder, a special file, a missing or an unreadable
    file raises error("OPTION: NAME ...").  kind: what the file should be ("configuration file")."""
    path = Path(path)
    name = str(path) if name is None else name
    try:
        # O_NONBLOCK: opening a FIFO without a writer would block; a regular file ignores it
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise error(f"{option}: {name}: no such {kind}") from None
    except IsADirectoryError:
        raise error(f"{option}: {name} is a folder, not a {kind}") from None
    except OSError as exc:
        raise error(f"{option}: {name}: cannot read it ({exc.strerror or exc})") from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise error(f"{option}: {name} is a folder, not a {kind}")
        if not stat.S_ISREG(mode):
            raise error(f"{option}: {name} is {_what(mode)}, not a regular file; give a {kind}")
        os.set_blocking(fd, True)
        return os.fdopen(fd, "rb")
    except BaseException:
        os.close(fd)
        raise


def decode(raw: bytes, where: str, error: type[Exception], why: str = "") -> str:
    """UTF-8 text of raw (a leading BOM dropped); UTF-16 and other bytes raise
    error("WHERE: ...").  why: appended reason, e.g. " (TOML is UTF-8)"."""
    if raw.startswith(UTF16_BOMS):
        raise error(f"{where}: UTF-16 text; save it as UTF-8{why}")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(f"{where}: not UTF-8 text (byte {exc.start}){why}") from None


def read_text(path: Path, option: str, kind: str, max_bytes: int, error: type[Exception],
              name: str | None = None, why: str = "") -> str:
    """The whole file as text, at most max_bytes long."""
    name = str(path) if name is None else name
    with open_binary(path, option, kind, error, name) as fh:
        try:
            raw = fh.read(max_bytes + 1)
        except OSError as exc:
            raise error(f"{option}: {name}: cannot read it ({exc.strerror or exc})") from None
    if len(raw) > max_bytes:
        raise error(f"{option}: {name}: larger than {max_bytes // 1024} kB; not a {kind}")
    return decode(raw, f"{option}: {name}", error, why)


def parse_toml(text: str, where: str, error: type[Exception], show=repr) -> dict[str, Any]:
    """The TOML table of text; invalid TOML, or nesting deeper than the parser's
    recursion can follow (thousands of [[[ or {a={a=...}}), raises error("WHERE: ...")."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise error(f"{where}: not valid TOML: {show(str(exc))[1:-1]}") from None
    except RecursionError:
        raise error(f"{where}: not valid TOML here: arrays or tables nested too deeply") from None
