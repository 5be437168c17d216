"""The compiled-extension cache: the generated C of a model built once into a cffi
extension module (out-of-line API mode), cached by digest, and imported.

`load(model)` renders the C for a model, compiles exactly those files into an
extension module and imports it.  The module's name is a digest of the sources,
the compiler flags and the interpreter, so building unchanged sources again only
imports the cached module, and several variants (double, float, other
configurations) can be loaded side by side in one process.  Driving a loaded
extension from Python is codegen.binding's job.
"""
from __future__ import annotations

import fcntl
import hashlib
import importlib.util
import json
import os
import shutil
import sys
import sysconfig
import tempfile
from dataclasses import dataclass
from pathlib import Path

import cffi
import numpy as np

from . import flat, toolchain
from .generate import CBackend, Model, build_model, cdef, render_files
from .toolchain import ToolchainError, compiler, compiler_identity

# No FMA contraction and no fast-math: each C statement rounds as CasADi's
# evaluator does, which is what makes the C-vs-CasADi check bit-exact.
CFLAGS = toolchain.HOST


def cache_dir() -> Path:
    root = os.environ.get("MARC_CODEGEN_CACHE")
    if root:
        return Path(root)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "marc-codegen"


ENTRY = "ENTRY.json"     # per cache entry: sha256 of the module, checked at every load
MAX_ENTRIES = 64         # older entries beyond this are pruned after a build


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
    files[flat.FILE] = flat.source(model)     # the binding's rows-of-reals entry points
    files[flat.HEADER] = flat.header(model)
    decls = cdef(model, backend) + flat.decls(model)
    name, path = build(files, decls, cflags=cflags, verbose=verbose)
    module = _import(name, path)
    return Extension(ffi=module.ffi, lib=module.lib, model=model, backend=backend, path=path)
