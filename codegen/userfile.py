"""A file the user names (a configuration, a study, a log): opened and decoded with
the same checks everywhere, each failure one error line naming the option.

Every such file is UTF-8 (a BOM is allowed); UTF-16 is named as such, since
editors on some systems save it by default.
"""
from __future__ import annotations

from pathlib import Path
from typing import BinaryIO

UTF16_BOMS = (b"\xff\xfe", b"\xfe\xff")
UTF8_BOM = b"\xef\xbb\xbf"


def open_binary(path: Path, option: str, kind: str, error: type[Exception], name: str | None = None) -> BinaryIO:
    """The file opened for reading; a folder, a missing or an unreadable file raises
    error("OPTION: NAME ...").  kind: what the file should be ("configuration file")."""
    name = str(path) if name is None else name
    try:
        if path.is_dir():
            raise error(f"{option}: {name} is a folder, not a {kind}")
        return path.open("rb")
    except FileNotFoundError:
        raise error(f"{option}: {name}: no such {kind}") from None
    except OSError as exc:
        raise error(f"{option}: {name}: cannot read it ({exc.strerror or exc})") from None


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
        raw = fh.read(max_bytes + 1)
    if len(raw) > max_bytes:
        raise error(f"{option}: {name}: larger than {max_bytes // 1024} kB; not a {kind}")
    return decode(raw, f"{option}: {name}", error, why)
