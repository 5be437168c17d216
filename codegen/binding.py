"""Driving the generated C from Python: numpy in, numpy out, over a loaded
extension (codegen.extension builds and caches it).

Controller: one block (a controller or the rig) step by step or a record at a time;
ClosedLoop: the generated closed-loop simulator of a controller on the rig;
ChunkedLoop: that simulator driven chunk by chunk from names alone (what a study's
worker, which has no model, runs).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .block import Block
# The Python API (README): binding.load(model) -> Extension
from .extension import Extension, load  # noqa: F401
from .toolchain import ToolchainError  # noqa: F401

# The C types of the structs' integer fields (fault words and flags, block.WORD).
_INT_CNAMES = frozenset({"uint32_t", "unsigned int", "uint8_t", "unsigned char"})


def int_fields(ffi, ptr) -> frozenset:
    """The names of the integer fields of the struct ptr points to (asked of cffi, so
    that code without the model, a study's worker, knows them too)."""
    t = ffi.typeof(ptr).item
    return frozenset(n for n, f in t.fields if f.type.kind == "primitive" and f.type.cname in _INT_CNAMES)


def set_field(ptr, key: str, value, ints: frozenset) -> None:
    """ptr.key = value; into an integer field only a whole number (what the C holds),
    else a ValueError naming the field."""
    if key in ints:
        v = float(value)
        if not (0.0 <= v < 2.0 ** 32 and v.is_integer()):
            raise ValueError(f"{key}: an integer field (a flag or fault word) takes a whole number "
                             f"0 .. 2^32-1, got {value!r}")
        setattr(ptr, key, int(v))
    else:
        setattr(ptr, key, float(value))


class Controller:
    """A generated block driven from Python: numpy in, numpy out.

    c = Controller(ext, "marc"); y = c.step([F_d, F, v_rel]); Y = c.run(U)  (U: n x inputs)
    Parameters are the C struct's runtime values: c.params["c1"] = 120.0.
    """

    def __init__(self, ext: Extension, name: str, params: dict[str, float] | None = None):
        self.ext = ext
        self.block = ext.model.block(name)
        ffi, lib = ext.ffi, ext.lib
        self._p = ffi.new(f"{name}_params_t *")
        self._x = ffi.new(f"{name}_state_t *")
        getattr(lib, f"{name}_init")(self._p, self._x)
        self._step = getattr(lib, f"{name}_step")         # on structs (cdata)
        # the struct <-> rows-of-reals entry points of the binding (codegen/flat.py)
        self._run = getattr(lib, f"{name}_run_flat")
        self._reset = getattr(lib, f"{name}_reset")
        self._prepare = getattr(lib, f"{name}_prepare")
        self._check = getattr(lib, f"{name}_check_params")
        # Every parameter write re-prepares p (derived terms, range check), so a
        # stale p->d cannot be reached through this API.
        self.params = _FieldView(self._p, self.block.names("params"), self._prepare,
                                 int_fields(ffi, self._p))
        # step(): a preallocated input row (no per-call allocation)
        self._u1 = np.zeros(len(self.block.inputs), dtype=ext.dtype)
        self.step = self._stepper()
        if params:
            for k, v in params.items():
                self.params[k] = v
            self.reset()

    @property
    def input_names(self) -> list[str]:
        return self.block.names("inputs")

    @property
    def output_names(self) -> list[str]:
        return self.block.names("outputs")

    @property
    def state(self) -> dict[str, float]:
        return {n: float(getattr(self._x, n)) for n in self.block.names("state")}

    @property
    def param_fault(self) -> int:
        """<name>_check_params of the current parameters: bit mask of violated rules
        (0: all in range); while not 0 the step outputs the fault values."""
        return int(self._check(self._p))

    def reset(self) -> None:
        self._reset(self._p, self._x)

    _BLOCK = 1024     # step(): output rows allocated together

    def _stepper(self):
        """Controller.step(u): one step; u has len(input_names) values.  Returns the
        outputs, an array of its own (a row of a block of rows allocated together:
        one allocation per _BLOCK steps instead of one per step).  A closure over
        its buffers: no attribute lookups per call (the bench's wrapper overhead)."""
        ffi, dtype, B = self.ext.ffi, self.ext.dtype, self._BLOCK
        crun, p, x, u1v = self._run, self._p, self._x, self._u1
        nu = len(self.block.inputs)
        u1 = ffi.cast("marc_real_t *", ffi.from_buffer(u1v, require_writable=True))
        n_out = len(self.block.outputs)
        rows = rows_c = None
        k = B                          # no block of output rows yet

        def step(u) -> np.ndarray:
            nonlocal rows, rows_c, k
            if k == B:
                rows = np.empty((B, n_out), dtype=dtype)
                rows_c = ffi.cast("marc_real_t *", ffi.from_buffer(rows, require_writable=True))
                k = 0
            try:
                u1v[...] = u
            except ValueError:         # (nu, 1) and the like; a wrong count raises here
                u1v[...] = np.reshape(u, nu)
            crun(p, x, u1, rows_c + k * n_out, 1)
            k += 1
            return rows[k - 1]
        step.__doc__ = Controller._stepper.__doc__
        return step

    def run(self, U) -> np.ndarray:
        """Run len(U) steps inside C; U has one row per step, columns input_names."""
        U = np.ascontiguousarray(U, dtype=self.ext.dtype)
        if U.ndim != 2 or U.shape[1] != len(self.input_names):
            raise ValueError(f"inputs must be (n, {len(self.input_names)}): {self.input_names}")
        n = U.shape[0]
        Y = np.zeros((n, len(self.output_names)), dtype=self.ext.dtype)
        ffi = self.ext.ffi
        self._run(self._p, self._x, ffi.cast("marc_real_t *", ffi.from_buffer(U)),
                  ffi.cast("marc_real_t *", ffi.from_buffer(Y, require_writable=True)), n)
        return Y


class _FieldView:
    """dict-like access to the fields of a C struct."""

    def __init__(self, ptr, names: list[str], changed=None, ints: frozenset = frozenset()):
        self._ptr, self._names, self._changed, self._ints = ptr, names, changed, ints

    def __getitem__(self, key: str) -> float:
        self._check(key)
        return float(getattr(self._ptr, key))

    def __setitem__(self, key: str, value: float) -> None:
        self._check(key)
        set_field(self._ptr, key, value, self._ints)
        if self._changed is not None:
            self._changed(self._ptr)

    def _check(self, key: str) -> None:
        if key not in self._names:
            raise KeyError(f"{key!r} is not a parameter (known: {', '.join(self._names)})")

    def as_dict(self) -> dict[str, float]:
        return {n: self[n] for n in self._names}


def exogenous_matrix(names, signals, n: int, out: np.ndarray | None = None,
                     dtype=np.float64) -> np.ndarray:
    """The (n, len(names)) exogenous record of a closed loop: column j is
    signals[names[j]] (n samples or a scalar), zero for a name not given; signals
    of other names are ignored.  out: an array of that shape to fill (reused)."""
    E = np.empty((n, len(names)), dtype=dtype) if out is None else out
    if E.shape != (n, len(names)):
        raise ValueError(f"out must be ({n}, {len(names)})")
    for j, name in enumerate(names):
        E[:, j] = signals.get(name, 0.0)
    return E


def configure(lib, blocks, ffi) -> None:
    """Set parameters, then reset: blocks is [(block name, params ptr, state ptr,
    {param: value})].  Every block is reset (its prepare recomputes the derived
    terms) only after all its parameters are written, so nothing derived is stale.
    ffi: the extension's (it finds the integer fields)."""
    for name, p, _x, values in blocks:
        ints = int_fields(ffi, p)
        for k, v in values.items():
            set_field(p, k, v, ints)
    for name, p, x, _values in blocks:
        getattr(lib, f"{name}_reset")(p, x)


CHUNK = 4096     # samples per call into C: a chunk's exogenous record and log stay in cache


@dataclass(frozen=True)
class LoopNames:
    """A compiled closed loop by its C names and record layouts: enough to drive it
    without the model (a study's worker)."""
    loop: str
    plant: str
    controller: str
    exo: tuple[str, ...]
    log: tuple[str, ...]


class ChunkedLoop:
    """The generated <loop>_run over its four structs, driven chunk by chunk through
    one chunk-sized exogenous record E and log L, reused for every chunk (no fresh
    pages to touch; a chunk's rows stay in cache between the C loop and whatever
    reads them).  The loop's state is all in its structs, so the chunks give the
    values of one call over the whole record.

    structs: (plant params, plant state, controller params, controller state)
    pointers to drive (default: new ones, initialised); E: a (CHUNK, len(exo))
    record to share with other loops of the same exogenous inputs."""

    def __init__(self, ffi, lib, names: LoopNames, dtype=np.float64, structs=None, E=None):
        self.names, self.ffi, self.lib = names, ffi, lib
        if structs is None:
            pp, px = ffi.new(f"{names.plant}_params_t *"), ffi.new(f"{names.plant}_state_t *")
            cp, cx = ffi.new(f"{names.controller}_params_t *"), ffi.new(f"{names.controller}_state_t *")
            getattr(lib, f"{names.plant}_init")(pp, px)
            getattr(lib, f"{names.controller}_init")(cp, cx)
            structs = (pp, px, cp, cx)
        self.pp, self.px, self.cp, self.cx = structs
        self.E = np.zeros((CHUNK, len(names.exo)), dtype=dtype) if E is None else E
        if self.E.shape != (CHUNK, len(names.exo)) or self.E.dtype != np.dtype(dtype):
            raise ValueError(f"E must be ({CHUNK}, {len(names.exo)}) {np.dtype(dtype)}")
        self.L = np.empty((CHUNK, len(names.log)), dtype=dtype)
        self._e = ffi.cast("marc_real_t *", ffi.from_buffer(self.E))
        self._l = ffi.cast("marc_real_t *", ffi.from_buffer(self.L, require_writable=True))
        self._run = getattr(lib, f"{names.loop}_run_flat")   # rows of reals (codegen/flat.py)

    def run(self, m: int) -> np.ndarray:
        """Run the first m (<= CHUNK) rows of E: their log, a view of L that the next
        call overwrites (copy to keep it)."""
        self._run(self.pp, self.px, self.cp, self.cx, self._e, self._l, m)
        return self.L[:m]


class ClosedLoop:
    """The generated closed-loop simulator of one controller on the rig, in C."""

    def __init__(self, ext: Extension, controller: str):
        self.ext = ext
        self.loop = ext.model.loop(controller)
        self.plant = Controller(ext, self.loop.plant.name)
        self.controller = Controller(ext, controller)
        self._run = getattr(ext.lib, f"{self.loop.name}_run_flat")   # rows of reals (codegen/flat.py)
        self._chunked = None         # run_columns' ChunkedLoop (allocated once)

    @property
    def exo_names(self) -> list[str]:
        return [s.name for s in self.loop.exo]

    @property
    def log_names(self) -> list[str]:
        return self.loop.log_names()

    def reset(self) -> None:
        self.plant.reset()
        self.controller.reset()

    def configure(self, controller: dict | None = None, plant: dict | None = None,
                  defaults: bool = True) -> None:
        """Set the parameters (the blocks' configured defaults first unless
        defaults=False, then the given ones) and reset both blocks: a run after
        this depends on nothing a previous run set."""
        blocks = []
        for c, given in ((self.plant, plant), (self.controller, controller)):
            values = dict(c.block.defaults()) if defaults else {}
            for k, v in (given or {}).items():
                c.params._check(k)
                values[k] = v
            blocks.append((c.block.name, c._p, c._x, values))
        configure(self.ext.lib, blocks, self.ext.ffi)

    def exogenous(self, signals, n: int, out: np.ndarray | None = None) -> np.ndarray:
        """The exogenous record E for run(): {name: samples or scalar}, absent names 0."""
        return exogenous_matrix(self.exo_names, signals, n, out, self.ext.dtype)

    @property
    def names(self) -> LoopNames:
        return LoopNames(self.loop.name, self.loop.plant.name, self.loop.controller.name,
                         tuple(self.exo_names), tuple(self.log_names))

    def run_columns(self, signals, n: int, cols, out: np.ndarray | None = None) -> np.ndarray:
        """Simulate n samples and return only the log columns cols (indices into
        log_names) as the rows of a (len(cols), n) array (out: one to fill, reused).
        signals as for exogenous().  The loop runs chunk by chunk (ChunkedLoop), with
        the same values as run() over the whole record."""
        if self._chunked is None:
            self._chunked = ChunkedLoop(self.ext.ffi, self.ext.lib, self.names, self.ext.dtype,
                                        (self.plant._p, self.plant._x, self.controller._p, self.controller._x))
        run, E = self._chunked, self._chunked.E
        cols = list(cols)
        G = np.empty((len(cols), n), dtype=self.ext.dtype) if out is None else out
        if G.shape != (len(cols), n):
            raise ValueError(f"out must be ({len(cols)}, {n})")
        sig = [signals.get(en, 0.0) for en in self.exo_names]
        for j, v in enumerate(sig):
            if np.ndim(v) == 0:
                E[:, j] = v                  # constant: written once
            elif len(v) != n:
                raise ValueError(f"exogenous {self.exo_names[j]!r} has {len(v)} samples, the run {n}")
        arrays = [(j, v) for j, v in enumerate(sig) if np.ndim(v) != 0]
        for a in range(0, n, CHUNK):
            m = min(CHUNK, n - a)
            for j, v in arrays:
                E[:m, j] = v[a:a + m]
            G[:, a:a + m] = run.run(m)[:, cols].T
        return G

    def run(self, E, out: np.ndarray | None = None) -> np.ndarray:
        """Simulate len(E) samples; E has columns exo_names; returns rows of log_names.

        out: a C-contiguous (len(E), len(log_names)) array of the extension's dtype to
        write the log into (and return), e.g. the same one for every run of a long
        study: a fresh log's pages are first touched inside the C loop, which on long
        runs costs more than the simulation."""
        E = np.ascontiguousarray(E, dtype=self.ext.dtype)
        if E.ndim != 2 or E.shape[1] != len(self.exo_names):
            raise ValueError(f"exogenous record must be (n, {len(self.exo_names)}): {self.exo_names}")
        n = E.shape[0]
        shape = (n, len(self.log_names))
        if out is None:
            log = np.empty(shape, dtype=self.ext.dtype)
        elif (out.shape != shape or out.dtype != self.ext.dtype or not out.flags.c_contiguous
              or not out.flags.writeable):
            raise ValueError(f"out must be a writable C-contiguous {shape} {np.dtype(self.ext.dtype)} array")
        else:
            log = out
        ffi = self.ext.ffi
        self._run(self.plant._p, self.plant._x, self.controller._p, self.controller._x,
                  ffi.cast("marc_real_t *", ffi.from_buffer(E)),
                  ffi.cast("marc_real_t *", ffi.from_buffer(log, require_writable=True)), n)
        return log
