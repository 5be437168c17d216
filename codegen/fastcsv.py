"""Replay's CSV in C: rows of doubles to text, each number exactly as Python's
repr(float) writes it (Ryu's shortest round-trip digits in repr's layout), and a
block of plain numeric rows to doubles, rounded as float() rounds.  A small
helper (codegen/ryu/) built once through extension.build's cache like the
controllers; the generated C is not involved."""
from __future__ import annotations

import functools
import re
import threading
from importlib import resources

import numpy as np

from . import extension, toolchain

MAX_CHARS = 24            # longest repr of a double: '-2.2250738585072014e-308'
_DECLS = """
size_t fastcsv_repr(const double *x, size_t n, char *out);
size_t fastcsv_rows(const double *Y, size_t n, size_t m, int64_t k0, double T, char *out);
long fastcsv_parse(const char *buf, size_t len, size_t ncols, double *out, size_t max_rows);
"""
_FLAGS = toolchain.HOST     # the host build's flags (Ryu is integer arithmetic: BITEXACT changes nothing)
_RYU = ("d2s.c", "common.h", "d2s_intrinsics.h", "d2s_full_table.h", "digit_table.h", "ryu.h")


def _sources() -> dict[str, str]:
    """The helper's files, flat: Ryu's `#include "ryu/x.h"` become "ryu_x.inc" (not .h, so
    extension.build does not add them to the module's preamble; not .c, so only fastcsv.c compiles)."""
    root = resources.files("codegen") / "ryu"
    def flat(text: str) -> str:
        return re.sub(r'#include "ryu/(\w+)\.(?:h|c)"', r'#include "ryu_\1.inc"', text)
    files = {f"ryu_{n.split('.')[0]}.inc": flat((root / n).read_text(encoding="utf-8")) for n in _RYU}
    for n in ("fastcsv.c", "fastcsv.h"):
        files[n] = (root / n).read_text(encoding="utf-8")
    return files


@functools.lru_cache(maxsize=1)
def _lib():
    name, path = extension.build(_sources(), _DECLS, cflags=_FLAGS)
    module = extension.import_module(name, path)
    return module.ffi, module.lib


def reprs(x) -> list[str]:
    """[repr(float(v)) for v in x], computed by the helper (for tests)."""
    ffi, lib = _lib()
    x = np.ascontiguousarray(x, dtype=np.float64).ravel()
    buf = bytearray(x.size * (MAX_CHARS + 1))
    n = lib.fastcsv_repr(ffi.cast("double *", ffi.from_buffer(x)), x.size, ffi.from_buffer(buf))
    return bytes(buf[:n]).decode("ascii").split("\n")[:-1]


_local = threading.local()   # rows()' buffer per thread, reused: a block is written before the next


def rows(Y: np.ndarray, k0: int, T: float) -> memoryview:
    """Row i: repr(float((k0 + i) * T)), then repr of each Y[i, j], comma-separated, LF.
    The view is into this thread's buffer, valid until its next call (write it at once)."""
    ffi, lib = _lib()
    Y = np.ascontiguousarray(Y, dtype=np.float64)
    n, m = Y.shape
    need = n * (m + 1) * (MAX_CHARS + 1)
    out = getattr(_local, "out", None)
    if out is None or len(out) < need:
        out = _local.out = bytearray(need)
    size = lib.fastcsv_rows(ffi.cast("double *", ffi.from_buffer(Y)), n, m, k0, T, ffi.from_buffer(out))
    return memoryview(out)[:size]


def parse(block: bytes, ncols: int) -> np.ndarray | None:
    """The (rows, ncols) numbers of a block of complete lines (LF or CRLF), or None if
    any line is not plain: exactly ncols cells, each [+-]digits[.digits][e[+-]digits]
    of at most 64 characters (then the caller's general parser decides)."""
    ffi, lib = _lib()
    max_rows = len(block) // (2 * ncols) + 1     # a row takes at least 2 ncols bytes
    out = np.empty((max_rows, ncols))
    n = lib.fastcsv_parse(ffi.from_buffer(block), len(block), ncols,
                          ffi.cast("double *", ffi.from_buffer(out, require_writable=True)), max_rows)
    return None if n < 0 else out[:n]
