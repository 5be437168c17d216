"""Progress of long commands: on stderr, so stdout carries only results.

`steps(items, what)` wraps a loop in a tqdm bar when stderr is a terminal (one
line per item otherwise, so a CI log shows where a run is); `note` is one line.
"""
from __future__ import annotations

import sys
from typing import Iterable, Iterator, TypeVar

T = TypeVar("T")


def note(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def steps(items: Iterable[T], what: str, total: int | None = None) -> Iterator[T]:
    items = list(items) if total is None else items
    n = len(items) if total is None else total
    if sys.stderr.isatty():
        from tqdm import tqdm
        yield from tqdm(items, desc=what, total=n, file=sys.stderr, leave=False, dynamic_ncols=True)
        return
    for i, item in enumerate(items, 1):
        label = item if isinstance(item, (str, int, float)) else getattr(item, "name", "")
        note(f"{what}: {i}/{n} {label}".rstrip())
        yield item
