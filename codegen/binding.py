"""cffi binding of the generated C (out-of-line API mode), built once and cached.

`load(model)` renders the C for a model, compiles exactly those files into an
extension module and imports it.  The module's name is a digest of the sources,
the compiler flags and the interpreter, so building unchanged sources again only
imports the cached module, and several variants (double, float, other
configurations) can be loaded side by side in one process.
"""
from __future__ import annotations

import fcntl
import functools
import hashlib
import importlib.util
import json
import os
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cffi
import numpy as np

from . import toolchain
from .block import Block
from .generate import CBackend, Model, build_model, cdef, render_files

# No FMA contraction and no fast-math: each C statement rounds as CasADi's
# evaluator does, which is what makes the C-vs-CasADi check bit-exact.
CFLAGS = toolchain.HOST


def cache_dir() -> Path:
    root = os.environ.get("MARC_CODEGEN_CACHE")
    if root:
        return Path(root)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "marc-codegen"


class ToolchainError(RuntimeError):
    """No usable C compiler; the message names it and what to install (exit 2)."""


ENTRY = "ENTRY.json"     # per cache entry: sha256 of the module, checked at every load
MAX_ENTRIES = 64         # older entries beyond this are pruned after a build


def compiler() -> list[str]:
    """The compiler cffi (setuptools) will call: $CC, else the interpreter's CC."""
    cc = os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc"
    return shlex.split(cc)


@functools.lru_cache(maxsize=None)
def compiler_identity(cc: tuple[str, ...]) -> str:
    """First line of `cc --version`: part of the cache key, and the missing-compiler check."""
    exe = shutil.which(cc[0]) if cc else None
    if exe is None:
        raise ToolchainError(f"CC: C compiler {cc[0] if cc else '(none)'!r} not found; install one "
                             "(Debian/Ubuntu: apt-get install gcc) or set CC")
    try:
        r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError) as exc:
        raise ToolchainError(f"CC: {exe} cannot be run ({exc})") from None
    return exe + ": " + (r.stdout.splitlines() or ["?"])[0].strip()


@dataclass(frozen=True)
class Extension:
    ffi: object
    lib: object
    model: Model
    backend: CBackend
    path: Path

    @property
    def dtype(self):
        return np.float64 if self.backend.precision == "double" else np.float32


def _digest(files: dict[str, str], decls: str, cflags: tuple[str, ...]) -> str:
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode() + b"\0" + files[name].encode() + b"\0")
    h.update(decls.encode())
    cc = tuple(compiler())
    h.update(repr((cflags, cc, compiler_identity(cc), os.environ.get("CFLAGS", ""), sys.version,
                   cffi.__version__, sysconfig.get_platform())).encode())
    return h.hexdigest()[:20]


def _sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def _entry_problem(target_dir: Path, target: Path) -> str | None:
    """Why a cache entry cannot be trusted, or None if its module matches its hash."""
    try:
        want = json.loads((target_dir / ENTRY).read_text(encoding="utf-8"))["sha256"]
        got = _sha256_file(target)
    except FileNotFoundError as exc:
        return f"{Path(exc.filename).name} missing"
    except (OSError, ValueError, KeyError, TypeError) as exc:
        return f"unreadable entry ({exc.__class__.__name__})"
    return None if got == want else "module does not match its hash"


class _Lock:
    """fcntl lock on a file in the cache: one builder per entry, across processes."""

    def __init__(self, path: Path):
        self.path = path

    def __enter__(self):
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
        fcntl.flock(self.fd, fcntl.LOCK_EX)
        return self

    def __exit__(self, *exc):
        fcntl.flock(self.fd, fcntl.LOCK_UN)
        os.close(self.fd)


def _compile(name: str, files: dict[str, str], decls: str, cflags, verbose: bool, work: Path) -> Path:
    src = work / "src"
    src.mkdir()
    for fname, text in files.items():
        (src / fname).write_text(text, encoding="utf-8")
    sources = sorted(str(src / f) for f in files if f.endswith(".c"))
    headers = "".join(f'#include "{f}"\n' for f in sorted(files) if f.endswith(".h"))
    ffi = cffi.FFI()
    ffi.cdef(decls)
    ffi.set_source(name, headers, sources=sources, include_dirs=[str(src)],
                   extra_compile_args=list(cflags))
    try:
        return Path(ffi.compile(tmpdir=str(work / "build"), verbose=verbose))
    except Exception as exc:     # cffi.VerificationError, distutils' CompileError/LinkError
        if exc.__class__.__name__ in ("VerificationError", "CompileError", "LinkError", "DistutilsExecError",
                                      "DistutilsPlatformError"):
            raise ToolchainError(f"CC: compiling the generated C failed with {' '.join(compiler())} "
                                 f"({' '.join(str(exc).split())[:160]})") from None
        raise


def _import(name: str, path: Path):
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    sys.modules[name] = module
    return module


def import_module(name: str, path: Path):
    """Import a cached extension by its digest name and path (no model, no compiler):
    what a study's workers do with the extension the client built."""
    return _import(name, Path(path))


def build(files: dict[str, str], decls: str, *, cflags: tuple[str, ...] = CFLAGS,
          verbose: bool = False) -> tuple[str, Path]:
    """Compile the files into a cached extension; returns (module name, path).

    An entry is a folder NAME/ with the module, its sources and ENTRY.json (the
    module's sha256).  It is used only if the hash matches; otherwise it is
    rebuilt, with one line on stderr.  A lock per entry makes concurrent first
    use build once."""
    name = f"_marc_{_digest(files, decls, tuple(cflags))}"
    root = cache_dir()
    target_dir = root / name
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    target = target_dir / f"{name}{suffix}"
    if name in sys.modules:                       # already imported in this process
        return name, target
    root.mkdir(parents=True, exist_ok=True)
    with _Lock(root / f".{name}.lock"):
        if target_dir.exists():
            problem = _entry_problem(target_dir, target)
            if problem is None:
                os.utime(target_dir)              # recently used: pruned last
                return name, target
            print(f"marc-codegen: cache: {name} is corrupt ({problem}); rebuilding it", file=sys.stderr)
            shutil.rmtree(target_dir, ignore_errors=True)
        for stale in root.glob(f"{name}.*"):      # work folders of killed builds (we hold the lock)
            shutil.rmtree(stale, ignore_errors=True)
        work = Path(tempfile.mkdtemp(prefix=f"{name}.", dir=root))
        try:
            built = _compile(name, files, decls, cflags, verbose, work)
            stage = work / "out"
            stage.mkdir()
            shutil.copy2(built, stage / target.name)
            for fname in files:   # keep the exact sources beside the module
                (stage / fname).write_text(files[fname], encoding="utf-8")
            (stage / ENTRY).write_text(json.dumps({"sha256": _sha256_file(stage / target.name),
                                                   "cflags": list(cflags), "cc": compiler_identity(
                                                       tuple(compiler()))}, indent=1) + "\n")
            os.replace(stage, target_dir)
        finally:
            shutil.rmtree(work, ignore_errors=True)
    prune(keep=MAX_ENTRIES)
    return name, target


def entries() -> list[Path]:
    root = cache_dir()
    return sorted((p for p in root.glob("_marc_*") if p.is_dir() and "." not in p.name),
                  key=lambda p: p.stat().st_mtime) if root.is_dir() else []


def prune(keep: int) -> list[Path]:
    """Remove the oldest entries beyond `keep` (an entry being built is locked: skipped)."""
    gone = []
    for p in entries()[:-keep] if keep else entries():
        lock = cache_dir() / f".{p.name}.lock"
        fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            continue
        try:
            shutil.rmtree(p, ignore_errors=True)
            gone.append(p)
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)
    return gone


def cache_info() -> dict:
    es = entries()
    size = sum(f.stat().st_size for e in es for f in e.rglob("*") if f.is_file())
    bad = [e.name for e in es if _entry_problem(e, e / f"{e.name}{sysconfig.get_config_var('EXT_SUFFIX') or '.so'}")]
    return {"path": str(cache_dir()), "entries": len(es), "bytes": size, "corrupt": bad}


def load(model: Model | None = None, backend: CBackend = CBackend(), *,
         files: dict[str, str] | None = None, cflags: tuple[str, ...] = CFLAGS,
         verbose: bool = False) -> Extension:
    """Compile (or take from the cache) and import the extension for a model.

    files: the generated sources, if already rendered (e.g. those just written to
    an output folder); otherwise they are rendered here.
    """
    if model is None:
        from .config import load as load_config
        model = build_model(load_config())
    if files is None:
        files = render_files(model, backend)
    files = {n: t for n, t in files.items()
             if n.endswith((".c", ".h")) and n not in backend.target_only}
    decls = cdef(model, backend)
    name, path = build(files, decls, cflags=cflags, verbose=verbose)
    module = _import(name, path)
    return Extension(ffi=module.ffi, lib=module.lib, model=model, backend=backend, path=path)


class _Structs:
    """numpy <-> C struct arrays for one block (all fields are marc_real_t)."""

    def __init__(self, ext: Extension, block: Block):
        self.ext, self.block = ext, block
        self.ffi, self.lib = ext.ffi, ext.lib
        size = np.dtype(ext.dtype).itemsize
        for group in ("params", "state", "inputs", "outputs"):
            n = len(getattr(block, group))
            ctype = f"{block.name}_{group}_t"
            # params: the runtime fields, then the derived struct d (written by prepare)
            end = self.ffi.offsetof(ctype, "d") if group == "params" else self.ffi.sizeof(ctype)
            if end != n * size:
                raise RuntimeError(f"{ctype} is padded; cannot map it to numpy")

    def array(self, ptr, n_fields: int, count: int = 1) -> np.ndarray:
        buf = self.ffi.buffer(ptr, count * n_fields * np.dtype(self.ext.dtype).itemsize)
        return np.frombuffer(buf, dtype=self.ext.dtype).reshape(count, n_fields)


class Controller:
    """A generated block driven from Python: numpy in, numpy out.

    c = Controller(ext, "marc"); y = c.step([F_d, F, v_rel]); Y = c.run(U)  (U: n x inputs)
    Parameters are the C struct's runtime values: c.params["c1"] = 120.0.
    """

    def __init__(self, ext: Extension, name: str, params: dict[str, float] | None = None):
        self.ext = ext
        self.block = ext.model.block(name)
        self._s = _Structs(ext, self.block)
        ffi, lib = ext.ffi, ext.lib
        self._p = ffi.new(f"{name}_params_t *")
        self._x = ffi.new(f"{name}_state_t *")
        getattr(lib, f"{name}_init")(self._p, self._x)
        self._step = getattr(lib, f"{name}_step")
        self._run = getattr(lib, f"{name}_run")
        self._reset = getattr(lib, f"{name}_reset")
        self._prepare = getattr(lib, f"{name}_prepare")
        self._check = getattr(lib, f"{name}_check_params")
        # Every parameter write re-prepares p (derived terms, range check), so a
        # stale p->d cannot be reached through this API.
        self.params = _FieldView(self._p, self.block.names("params"), self._prepare)
        # step(): preallocated C structs and numpy views of them (no per-call allocation)
        self._u1 = ffi.new(f"{name}_inputs_t *")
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
        cstep, p, x, u1 = self._step, self._p, self._x, self._u1
        nu = len(self.block.inputs)
        u1v = self._s.array(u1, nu)[0]
        n_out, out_t = len(self.block.outputs), f"{self.block.name}_outputs_t *"
        rows = rows_c = None
        k = B                          # no block of output rows yet

        def step(u) -> np.ndarray:
            nonlocal rows, rows_c, k
            if k == B:
                rows = np.empty((B, n_out), dtype=dtype)
                rows_c = ffi.cast(out_t, ffi.from_buffer(rows, require_writable=True))
                k = 0
            try:
                u1v[...] = u
            except ValueError:         # (nu, 1) and the like; a wrong count raises here
                u1v[...] = np.reshape(u, nu)
            cstep(p, x, u1, rows_c + k)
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
        ffi, name = self.ext.ffi, self.block.name
        self._run(self._p, self._x, ffi.cast(f"{name}_inputs_t *", ffi.from_buffer(U)),
                  ffi.cast(f"{name}_outputs_t *", ffi.from_buffer(Y, require_writable=True)), n)
        return Y


class _FieldView:
    """dict-like access to the fields of a C struct."""

    def __init__(self, ptr, names: list[str], changed=None):
        self._ptr, self._names, self._changed = ptr, names, changed

    def __getitem__(self, key: str) -> float:
        self._check(key)
        return float(getattr(self._ptr, key))

    def __setitem__(self, key: str, value: float) -> None:
        self._check(key)
        setattr(self._ptr, key, float(value))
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


def configure(lib, blocks) -> None:
    """Set parameters, then reset: blocks is [(block name, params ptr, state ptr,
    {param: value})].  Every block is reset (its prepare recomputes the derived
    terms) only after all its parameters are written, so nothing derived is stale."""
    for name, p, _x, values in blocks:
        for k, v in values.items():
            setattr(p, k, float(v))
    for name, p, x, _values in blocks:
        getattr(lib, f"{name}_reset")(p, x)


class ClosedLoop:
    """The generated closed-loop simulator of one controller on the rig, in C."""

    def __init__(self, ext: Extension, controller: str):
        self.ext = ext
        self.loop = ext.model.loop(controller)
        self.plant = Controller(ext, self.loop.plant.name)
        self.controller = Controller(ext, controller)
        self._run = getattr(ext.lib, f"{self.loop.name}_run")
        self._chunk = None           # run_columns' chunk record and log (allocated once)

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
        configure(self.ext.lib, blocks)

    def exogenous(self, signals, n: int, out: np.ndarray | None = None) -> np.ndarray:
        """The exogenous record E for run(): {name: samples or scalar}, absent names 0."""
        return exogenous_matrix(self.exo_names, signals, n, out, self.ext.dtype)

    CHUNK = 4096     # run_columns: samples per call into C (a chunk's record and log stay in cache)

    def run_columns(self, signals, n: int, cols, out: np.ndarray | None = None) -> np.ndarray:
        """Simulate n samples and return only the log columns cols (indices into
        log_names) as the rows of a (len(cols), n) array (out: one to fill, reused).
        signals as for exogenous().  The loop runs in chunks of CHUNK samples through
        one chunk-sized record and log (in cache, no fresh pages), with the same values
        as run() over the whole record: the loop's state is all in its structs."""
        if self._chunk is None:
            E = np.zeros((self.CHUNK, len(self.exo_names)), dtype=self.ext.dtype)
            L = np.empty((self.CHUNK, len(self.log_names)), dtype=self.ext.dtype)
            ffi, name = self.ext.ffi, self.loop.name
            self._chunk = (E, L, ffi.cast(f"{name}_exo_t *", ffi.from_buffer(E)),
                           ffi.cast(f"{name}_log_t *", ffi.from_buffer(L, require_writable=True)))
        E, L, e_ptr, l_ptr = self._chunk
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
        pp, px, cp, cx = self.plant._p, self.plant._x, self.controller._p, self.controller._x
        for a in range(0, n, self.CHUNK):
            m = min(self.CHUNK, n - a)
            for j, v in arrays:
                E[:m, j] = v[a:a + m]
            self._run(pp, px, cp, cx, e_ptr, l_ptr, m)
            G[:, a:a + m] = L[:m, cols].T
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
        ffi, name = self.ext.ffi, self.loop.name
        self._run(self.plant._p, self.plant._x, self.controller._p, self.controller._x,
                  ffi.cast(f"{name}_exo_t *", ffi.from_buffer(E)),
                  ffi.cast(f"{name}_log_t *", ffi.from_buffer(log, require_writable=True)), n)
        return log
