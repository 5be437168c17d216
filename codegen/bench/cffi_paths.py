"""The cffi binding of the generated C: per call (wrapper and raw) and in batch."""
from __future__ import annotations

import numpy as np

from .. import binding
from .common import chunked, median_time
from .results import PathTiming


def cffi_paths(ext, name: str, U: np.ndarray, py_steps: int) -> dict[str, PathTiming]:
    Up = U[:py_steps]
    c = binding.Controller(ext, name)
    c.reset()
    res = {"cffi_step": PathTiming(chunked(lambda k: c.step(Up[k]), py_steps), py_steps,
                                   "binding.Controller.step(u) per step")}
    ffi, lib = ext.ffi, ext.lib
    uc = ffi.new(f"{name}_inputs_t[]", py_steps)
    ffi.buffer(uc)[:] = np.ascontiguousarray(Up, dtype=ext.dtype).tobytes()
    yc = ffi.new(f"{name}_outputs_t *")
    step = getattr(lib, f"{name}_step")
    c.reset()
    p, x = c._p, c._x
    res["cffi_raw_step"] = PathTiming(chunked(lambda k: step(p, x, uc + k, yc), py_steps), py_steps,
                                      "lib.<ctrl>_step(p, x, u+k, y) on cdata")

    def batch():
        c.reset()
        return c.run(U)
    res["cffi_run"] = PathTiming(median_time(batch, 5) / len(U) * 1e9, len(U),
                                 "binding.Controller.run(U), one call for the record")
    return res
