"""Per-process memos, each explicit and bounded: what a worker or a command builds
once and reuses (compiled loops, plans, records) lives in one of these, never in an
unbounded module-level dict."""
from __future__ import annotations

from collections import OrderedDict
from typing import Callable, Hashable


class Memo:
    """At most `size` values by key; the least recently used goes first."""

    def __init__(self, size: int, what: str = ""):
        if size < 1:
            raise ValueError("a memo holds at least one value")
        self.size, self.what = size, what
        self._d: OrderedDict = OrderedDict()

    def get(self, key: Hashable, make: Callable[[], object]):
        """The value for key, made (and kept) on first use."""
        if key in self._d:
            self._d.move_to_end(key)
            return self._d[key]
        value = make()
        self._d[key] = value
        while len(self._d) > self.size:
            self._d.popitem(last=False)
        return value

    def __contains__(self, key: Hashable) -> bool:
        return key in self._d

    def __len__(self) -> int:
        return len(self._d)

    def clear(self) -> None:
        self._d.clear()
