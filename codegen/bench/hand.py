"""The hand-written floor: bench/hand/<ctrl>_hand.c, a step written by hand with the
generated step's API and semantics bit for bit (tests/test_hand_step.py).

It reads the derived parameters of the generated <ctrl>_prepare and is linked next
to the generated <ctrl>.c (init, reset, prepare); its step is <ctrl>_hand_step.
The bench measures it as it measures the generated step and reports the ratios.
"""
from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np

from .. import toolchain
from .common import BENCH_DIR, run_cmd, write_sources

HAND_DIR = BENCH_DIR / "hand"


def source(name: str) -> Path | None:
    """bench/hand/<name>_hand.c, or None for a controller without a hand-written step."""
    f = HAND_DIR / f"{name}_hand.c"
    return f if f.is_file() else None


def step_symbol(name: str) -> str:
    return f"{name}_hand_step"


def defines(precision: str) -> list[str]:
    return ["-DMARC_HAND_FLOAT"] if precision == "float" else []


def pair_library(files: dict[str, str], name: str, precision: str, work: Path) -> ctypes.CDLL:
    """A shared library of the generated <name>.c, the hand-written step and
    bench/hand/hand_pair.c, compiled with the host flags of the binding."""
    work = Path(work)
    gen = write_sources(files, work / f"gen_{precision}")
    so = work / f"hand_pair_{name}_{precision}.so"
    run_cmd([*toolchain.compiler(), *toolchain.HOST, "-Wall", "-Wextra", "-Werror", "-shared", "-fPIC",
             *defines(precision), f"-DHAND_CTRL={name}", f'-DHAND_H="{name}.h"', f"-I{gen}", "-o", str(so), str(gen / f"{name}.c"),
             str(source(name)), str(HAND_DIR / "hand_pair.c"), "-lm"])
    lib = ctypes.CDLL(str(so))
    lib.hand_pair.restype = None
    return lib


def struct_dtype(signals, dtype) -> np.dtype:
    """The numpy record of a generated struct: each field marc_real_t (dtype) or, for a
    fault word or flag, uint32, laid out as C lays it out (align=True)."""
    return np.dtype([(s.name, np.uint32 if s.is_int else dtype) for s in signals], align=True)


def _records(rows: np.ndarray, rec: np.dtype) -> np.ndarray:
    out = np.zeros(rows.shape[0], dtype=rec)
    for j, name in enumerate(rec.names):
        out[name] = rows[:, j]              # whole numbers for the integer fields: exact
    return out


def _rows(recs: np.ndarray, dtype) -> np.ndarray:
    return np.column_stack([recs[name].astype(dtype) for name in recs.dtype.names])


def pair(lib: ctypes.CDLL, dtype, block, U: np.ndarray,
         X0: np.ndarray | None = None, unsealed: bool = False):
    """(Yg, Yh, Xg, Xh): outputs and next states of the generated and the hand-written
    step on the rows of U (from X0's rows, or one closed trajectory from init), as rows
    of reals (the integer fields converted)."""
    ty, tx, tu = (struct_dtype(getattr(block, g), dtype) for g in ("outputs", "state", "inputs"))
    U = _records(np.asarray(U, dtype=dtype), tu)
    n = U.shape[0]
    out = [np.zeros(n, dtype=t) for t in (ty, ty, tx, tx)]
    x0 = None if X0 is None else _records(np.asarray(X0, dtype=dtype), tx)

    def ptr(a):
        return None if a is None else a.ctypes.data_as(ctypes.c_void_p)
    lib.hand_pair(ctypes.c_size_t(n), ptr(U), ptr(x0), ctypes.c_int(int(unsealed)), *map(ptr, out))
    return tuple(_rows(a, dtype) for a in out)
