"""Keep measured tables in a Markdown file in step with the command that measures them.

A section is delimited by <!-- marc-codegen:NAME --> and <!-- /marc-codegen:NAME -->;
`replace_section` rewrites what lies between them (atomically) and nothing else.
"""
from __future__ import annotations

import os
from pathlib import Path


MAX_FILE = 16 << 20     # a Markdown document; a larger file is a mistake


class MarkerError(ValueError):
    """The file has no (or a broken) pair of markers for the section."""


def markers(name: str) -> tuple[str, str]:
    return f"<!-- marc-codegen:{name} -->", f"<!-- /marc-codegen:{name} -->"


def check(path: Path, name: str) -> tuple[str, int, int]:
    """(text, start of the body, end of the body); raises MarkerError (call it before
    a long run, so that a wrong file is refused at once)."""
    from .userfile import read_text
    path = Path(path)
    text = read_text(path, "--readme", "Markdown file", MAX_FILE, MarkerError)
    begin, end = markers(name)
    i, j = text.find(begin), text.find(end)
    if i < 0 or j < 0 or j < i or text.count(begin) != 1 or text.count(end) != 1:
        raise MarkerError(f"{path}: needs exactly one '{begin}' followed by one '{end}'")
    return text, i + len(begin), j


def replace_section(path: Path, name: str, body: str) -> None:
    path = Path(path)
    text, i, j = check(path, name)
    new = text[:i] + "\n" + body.strip("\n") + "\n" + text[j:]
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(new, encoding="utf-8")
    os.replace(tmp, path)
