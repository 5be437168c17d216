"""MDF4 (ASAM MDF, .mf4) measurement logs, through asammdf.

replay (codegen/replay.py hands a .mf4 input or output over to replay() here):

* input: the controller's inputs are read as channels by name, each with its unit,
  which must be the controller's (a channel in kN for an input in N is refused,
  naming it); all from one channel group, or from groups sharing one master time
  base.  The master time must run at the controller's period T (sample k at
  t_0 + k T): another rate is refused, saying the rate found, unless --resample
  asks for the channels to be interpolated (asammdf's Signal.interp, linear) onto
  t_0 + k T over the span every channel covers.  Two channels of one name, a
  missing channel, a non-numeric one, a truncated or unreadable file: one line
  naming the file and what is wrong.
* output: one channel group, the master time channel (`time`, s) t = k T and every
  controller output with its unit, written to a temporary file beside the output
  and renamed over it at the end (the CSV output's transaction).

Without --resample the channels are read in blocks of CHUNK records (asammdf's
record_offset / record_count): memory is bounded whatever the log's length.
With --resample the channels are read whole (interpolation needs them).

write_log(): the logs of `study replay --log-format mf4` and `experiments --logs mf4`.
"""
from __future__ import annotations

import gc
import logging
import os
import sys
import warnings
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from .replay import LogError

SUFFIXES = (".mf4", ".mdf")
CHUNK = 1 << 16          # records read per block
MASTER = "time"          # asammdf's name of the master channel it writes


class MdfError(LogError):
    """An MF4 log that cannot be used; the message names the file and why."""


def is_mdf(path) -> bool:
    return Path(path).suffix.lower() in SUFFIXES


def _asammdf():
    try:
        import asammdf
    except ImportError:
        raise MdfError("MF4 logs need asammdf: pip install 'marc-codegen[mdf]'") from None
    logging.getLogger("asammdf").setLevel(logging.CRITICAL)   # our errors are one line
    return asammdf


class _Failure:
    """Set `failed` when an asammdf error is handled inside the block (not raised)."""
    failed = False


@contextmanager
def _quiet():
    """asammdf's half-built objects complain from __del__ when a file cannot be opened;
    the error the user reads is ours, one line.  They are collected here, with the
    complaints muted, after a failure (raised through the block, or marked on the
    yielded _Failure): a full collection costs about 0.1 s on a large heap, and a
    log is read a block at a time, each block in this context."""
    hook = sys.unraisablehook
    sys.unraisablehook = lambda *_: None
    state = _Failure()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            yield state
    except BaseException:
        state.failed = True
        raise
    finally:
        if state.failed:
            gc.collect()
        sys.unraisablehook = hook


def _short(exc: BaseException) -> str:
    return " ".join(str(exc).split())[:100] or type(exc).__name__


def open_mdf(path: Path, option: str = "--input"):
    """The MDF object of a file the user names; every way it is unusable is an MdfError."""
    asammdf = _asammdf()
    path = Path(path)
    if path.is_dir():
        raise MdfError(f"{option}: {path} is a folder, not a log file")
    if not path.exists():
        raise MdfError(f"{option}: {path}: no such log file")
    with _quiet() as q:
        try:
            return asammdf.MDF(str(path))
        except Exception:                 # asammdf raises many types on a bad file
            q.failed = True
    # raised here, outside the handler: the half-built object goes with its traceback
    # (collected by _quiet) instead of complaining at exit
    raise MdfError(f"{path}: not a readable MDF file (truncated, or not MDF)")


def _fmt_rate(dt: float) -> str:
    return f"{1 / dt:.6g} Hz (step {dt:.6g} s)" if dt > 0 else f"step {dt!r} s"


class Reader:
    """Blocks of the controller's inputs (n, len(names)) from an MF4 log."""

    def __init__(self, path: Path, names: list[str], units: list[str], T: float, resample: bool = False):
        self.path, self.names, self.T = Path(path), names, T
        self.mdf = open_mdf(self.path)
        try:
            self._locate(units)
            self._time_base(resample)
        except BaseException:
            self.close()
            raise

    def close(self) -> None:
        if self.mdf is not None:
            with _quiet():
                self.mdf.close()
            self.mdf = None

    def _locate(self, units: list[str]) -> None:
        db = self.mdf.channels_db
        have = sorted(n for n in db if n not in self.mdf.masters_db.values() and n != MASTER)
        missing = [n for n in self.names if n not in db]
        if missing:
            shown = ", ".join(have[:10]) + (", ..." if len(have) > 10 else "") if have else "none"
            raise MdfError(f"{self.path}: no channel {', '.join(repr(m) for m in missing)} (the controller's "
                           f"inputs are {', '.join(self.names)}; the file's channels: {shown})")
        self.where: list[tuple[int, int]] = []
        for name, unit in zip(self.names, units):
            entries = db[name]
            if len(entries) > 1:
                groups = ", ".join(str(g) for g, _ in entries)
                raise MdfError(f"{self.path}: {len(entries)} channels named {name!r} (channel groups {groups}); "
                               "the input must be one channel")
            g, i = entries[0]
            ch = self.mdf.groups[g].channels[i]
            got = (getattr(ch, "unit", "") or "").strip()
            if got != unit:
                raise MdfError(f"{self.path}: channel {name!r} is in {got or 'no unit'!r}, the controller's "
                               f"input {name} is in {unit!r}")
            self.where.append((g, i))
        self.groups = sorted({g for g, _ in self.where})
        self.n = [int(self.mdf.groups[g].channel_group.cycles_nr) for g in self.groups]

    def _master(self, g: int, offset: int = 0, count: int | None = None) -> np.ndarray:
        with _quiet():
            try:
                t = self.mdf.get_master(g, record_offset=offset, record_count=count)
            except Exception as exc:
                raise MdfError(f"{self.path}: channel group {g}: master time unreadable "
                               f"(truncated? {_short(exc)})") from None
        return np.asarray(t, dtype=float)

    def _time_base(self, resample: bool) -> None:
        """One time base at T, or (resample) the grid t_0 + k T the channels cover."""
        self.grid = None
        if resample:
            starts, ends = [], []
            for g in self.groups:
                t = self._master(g)
                if t.size == 0:
                    raise MdfError(f"{self.path}: channel group {g} has no samples")
                starts.append(float(t[0]))
                ends.append(float(t[-1]))
            t0, t1 = max(starts), min(ends)
            if not t1 >= t0:
                raise MdfError(f"{self.path}: the channels' time spans do not overlap")
            self.grid = t0 + np.arange(int(np.floor((t1 - t0) / self.T + 1e-9)) + 1) * self.T
            return
        if len(set(self.n)) > 1 or any(not self._same_master(self.groups[0], g) for g in self.groups[1:]):
            where = ", ".join(f"{n} (group {g})" for n, (g, _) in zip(self.names, self.where))
            raise MdfError(f"{self.path}: the inputs are in channel groups with different time bases "
                           f"({where}); pass --resample to resample them to T = {self.T:g} s")
        if self.n[0] == 0:
            raise MdfError(f"{self.path}: channel group {self.groups[0]} has no samples")

    def _same_master(self, a: int, b: int) -> bool:
        for k in range(0, self.n[0], CHUNK):
            if not np.array_equal(self._master(a, k, CHUNK), self._master(b, k, CHUNK)):
                return False
        return True

    def _check_rate(self, t: np.ndarray, k0: int) -> None:
        k = np.arange(k0, k0 + t.size)
        with np.errstate(all="ignore"):
            slot = np.round((t - self.t0) / self.T)
        bad = np.flatnonzero(~(slot == k))
        if bad.size:
            i = int(bad[0])
            j = max(i, 1)
            tt = t if j < t.size else np.concatenate(([self.t_prev], t))
            dt = float(np.median(np.diff(tt))) if tt.size > 1 else float("nan")
            raise MdfError(f"{self.path}: channel group {self.groups[0]}: master time runs at {_fmt_rate(dt)}, "
                           f"not at the controller's T = {self.T:g} s (sample {k0 + i} is at t = {float(t[i])!r}); "
                           "pass --resample to resample to T")

    def _channel(self, j: int, offset: int = 0, count: int | None = None) -> np.ndarray:
        g, i = self.where[j]
        with _quiet():
            try:
                s = self.mdf.get(group=g, index=i, record_offset=offset, record_count=count,
                                 samples_only=True)[0]
            except Exception as exc:
                raise MdfError(f"{self.path}: channel {self.names[j]!r} unreadable (truncated? {_short(exc)})") from None
        if s.dtype.kind not in "fiub":
            raise MdfError(f"{self.path}: channel {self.names[j]!r} is not numeric ({s.dtype})")
        return np.asarray(s, dtype=float)

    def _signal(self, j: int):
        g, i = self.where[j]
        with _quiet():
            try:
                return self.mdf.get(group=g, index=i)
            except Exception as exc:
                raise MdfError(f"{self.path}: channel {self.names[j]!r} unreadable (truncated? {_short(exc)})") from None

    def blocks(self):
        """Yields (first sample, U (n, len(names)))."""
        if self.grid is not None:
            cols = []
            for j in range(len(self.names)):
                s = self._signal(j)
                if s.samples.dtype.kind not in "fiub":
                    raise MdfError(f"{self.path}: channel {self.names[j]!r} is not numeric ({s.samples.dtype})")
                cols.append(np.asarray(s.interp(self.grid).samples, dtype=float))
            U = np.column_stack(cols)
            for k in range(0, len(U), CHUNK):
                yield k, np.ascontiguousarray(U[k:k + CHUNK])
            return
        n = self.n[0]
        self.t0 = None
        for k in range(0, n, CHUNK):
            t = self._master(self.groups[0], k, CHUNK)
            if self.t0 is None:
                self.t0 = float(t[0])
            self._check_rate(t, k)
            self.t_prev = float(t[-1])
            cols = [self._channel(j, k, CHUNK) for j in range(len(self.names))]
            m = min(c.size for c in cols + [t])
            if m != min(CHUNK, n - k) or any(c.size != m for c in cols):
                raise MdfError(f"{self.path}: channel group {self.groups[0]} holds {n} records, fewer could be "
                               f"read (truncated?)")
            yield k, np.column_stack(cols)


class Writer:
    """An MF4 output: master time t = k T and one channel per output, with units.
    ints: the names of the columns that are integer fields in C (fault words, flags):
    written as uint32 channels (their values are whole numbers: exact)."""

    def __init__(self, out: Path, names: list[str], units: list[str], T: float, comment: str = "",
                 ints=()):
        asammdf = _asammdf()
        self.out, self.names, self.units, self.T, self.comment = Path(out), names, units, T, comment
        self.dtypes = [np.uint32 if n in set(ints) else np.float64 for n in names]
        if self.out.is_dir():
            raise MdfError(f"--output: {self.out} is a folder, not a file")
        self.mdf = asammdf.MDF(version="4.10")
        self.index = None
        self.n = 0

    def write(self, Y: np.ndarray) -> None:
        from asammdf import Signal
        Y = np.asarray(Y, dtype=float)
        t = np.arange(self.n, self.n + len(Y), dtype=float) * self.T   # t = k T, as the CSV writes it
        if self.index is None:
            sigs = [Signal(self._column(Y, j), t, name=n, unit=u)
                    for j, (n, u) in enumerate(zip(self.names, self.units))]
            self.index = self.mdf.append(sigs, comment=self.comment)
            self.index = len(self.mdf.groups) - 1 if self.index is None else self.index
        else:
            self.mdf.extend(self.index, [(t, None)] + [(self._column(Y, j), None)
                                                       for j in range(Y.shape[1])])
        self.n += len(Y)

    def _column(self, Y: np.ndarray, j: int) -> np.ndarray:
        return np.ascontiguousarray(Y[:, j]).astype(self.dtypes[j], copy=False)

    def commit(self) -> None:
        """Save to a temporary file beside the output, then rename it over the output."""
        import tempfile
        try:
            self.out.parent.mkdir(parents=True, exist_ok=True)
            # asammdf writes NAME.mf4 for a NAME without that suffix: give it one
            fd, tmp = tempfile.mkstemp(prefix=f".{self.out.name}.", suffix=".tmp.mf4", dir=self.out.parent)
            os.close(fd)
        except OSError as exc:
            raise MdfError(f"--output: {self.out}: cannot write beside it ({exc.strerror or exc})") from None
        try:
            with _quiet():
                saved = Path(self.mdf.save(tmp, overwrite=True))
            if saved != Path(tmp):
                raise MdfError(f"--output: {self.out}: asammdf wrote {saved.name}, not the temporary file")
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
            os.replace(tmp, self.out)
        finally:
            Path(tmp).unlink(missing_ok=True)
            self.close()

    def close(self) -> None:
        if self.mdf is not None:
            with _quiet():
                self.mdf.close()
            self.mdf = None


def replay(ext, controller: str, log: Path, out: Path, resample: bool = False) -> int:
    """replay.replay for a .mf4 input or output (or both): the same controller steps,
    read from and written to MDF4 or CSV as each path's suffix says."""
    from .binding import Controller
    from . import replay as csv_replay
    c = Controller(ext, controller)
    T = c.params["T"]
    block = ext.model.block(controller)
    in_units = [s.unit for s in block.inputs]
    out_units = [s.unit for s in block.outputs]
    log, out = Path(log), Path(out)
    if resample and not is_mdf(log):
        raise MdfError("--resample: only for an MF4 input (a CSV log must be at T already)")
    if is_mdf(log):
        reader = Reader(log, c.input_names, in_units, T, resample)
        blocks = ((k, U, None) for k, U in reader.blocks())
    else:
        reader = csv_replay._Reader(log, c.input_names)
        blocks = reader.blocks()
    n = 0
    try:
        if is_mdf(out):
            w = Writer(out, c.output_names, out_units, T, comment=f"marc-codegen replay --controller {controller}",
                       ints=block.int_fields("outputs"))
            try:
                t0 = None
                for first, U, t in blocks:
                    if t is not None:
                        t0 = float(t[0]) if t0 is None else t0
                        csv_replay._check_t(log, t, n, t0, T, first)
                    w.write(c.run(U))
                    n += len(U)
                if n == 0:
                    raise MdfError(f"{log}: no samples")
                w.commit()
            finally:
                w.close()
        else:
            fh, tmp = csv_replay._open_output(out)
            try:
                with fh:
                    fh.write(csv_replay.header(c.output_names))
                    for _, U, _ in blocks:
                        n = csv_replay.write_rows(fh, c.run(U), n, T)
                    if n == 0:
                        raise MdfError(f"{log}: no samples")
                    fh.flush()
                    os.fsync(fh.fileno())
                os.replace(tmp, out)
            except BaseException:
                tmp.unlink(missing_ok=True)
                raise
    finally:
        reader.close()
    return n


def write_log(path: Path, columns: dict[str, np.ndarray], units: dict[str, str], T: float,
              comment: str = "", ints=()) -> Path:
    """One MF4 file: master time t = k T and each column with its unit (transaction: a
    temporary file renamed over `path`); ints: the integer columns (uint32 channels)."""
    names = list(columns)
    w = Writer(Path(path), names, [units.get(n, "") for n in names], T, comment, ints)
    try:
        w.write(np.column_stack([np.asarray(columns[n], dtype=float) for n in names]))
        w.commit()
    finally:
        w.close()
    return Path(path)


def loop_ints(loop) -> set[str]:
    """The log columns of a closed loop that are integer fields in C (fault words, flags),
    with and without their struct prefix for the outputs (as Recorder names them)."""
    out = set()
    for prefix, block, group in (("x.", loop.plant, "state"), ("xc.", loop.controller, "state"),
                                 ("plant.", loop.plant, "outputs"), ("ctrl.", loop.controller, "outputs")):
        for n in block.int_fields(group):
            out.add(prefix + n)
    return out


def loop_units(loop) -> dict[str, str]:
    """{log column: unit} of a closed loop's log (loops.Loop.log_names)."""
    out = {}
    for prefix, block, group in (("x.", loop.plant, "state"), ("xc.", loop.controller, "state"),
                                 ("plant.", loop.plant, "outputs"), ("ctrl.", loop.controller, "outputs")):
        for s in getattr(block, group):
            out[prefix + s.name] = s.unit
    return out


class Recorder:
    """The experiments' runs as MF4 logs (`marc-codegen experiments --logs mf4`): each
    run of the Rig, as the columns it kept, into folder/<loop>-<digest>.mf4.  The
    name is a digest of the run's inputs (loop, length, parameters, exogenous
    record), so a run made in another process (the estimation beside the others)
    writes the same name it would here; the file's comment lists its parameters."""

    def __init__(self, folder: Path, ext, T: float):
        self.folder, self.ext, self.T = Path(folder), ext, T
        self.folder.mkdir(parents=True, exist_ok=True)
        self._units: dict = {}

    def units(self, name: str) -> dict[str, str]:
        if name not in self._units:
            loop = self.ext.model.loop(name)
            full = loop_units(loop)
            short: dict[str, str] = {}
            for col in loop.log_names():
                if col.startswith(("plant.", "ctrl.")):
                    short.setdefault(col.split(".", 1)[1], full[col])
            self._units[name] = short | full
        return self._units[name]

    def __call__(self, name: str, exo, n: int, ctrl_params, plant_params, log: dict) -> Path:
        import hashlib
        import json
        h = hashlib.sha256(json.dumps([name, n, sorted((ctrl_params or {}).items()),
                                       sorted((plant_params or {}).items())]).encode())
        for k in sorted(exo):
            h.update(k.encode() + np.ascontiguousarray(exo[k], dtype=float).tobytes())
        cols = {k: v for k, v in log.items() if "." in k} if any("." in k for k in log) else dict(log)
        comment = json.dumps({"loop": name, "samples": n, "ctrl_params": ctrl_params or {},
                              "plant_params": plant_params or {}}, sort_keys=True)
        loop = self.ext.model.loop(name)
        ints = loop_ints(loop)
        # a short name (an output without its struct) is an integer one if its column is
        ints |= {k for k in cols if "." not in k and any(c.endswith("." + k) and c.startswith(("plant.", "ctrl."))
                                                         for c in ints)}
        return write_log(self.folder / f"{name}-{h.hexdigest()[:12]}.mf4", cols, self.units(name), self.T,
                         comment=comment, ints=ints)


def write_study_log(path: Path, study, case: int, controller: str, log: np.ndarray, names) -> Path:
    """`study replay --log-format mf4`: one case's log, with units and t = k T at the
    case's sample period."""
    from .generate import build_model
    from .study import cases
    T = cases.params(cases.probe(study), controller, cases.values(study, case))[0]["T"]
    loop = build_model(study.base).loop(controller)
    return write_log(path, {n: log[:, j] for j, n in enumerate(names)}, loop_units(loop), T,
                     comment=f"marc-codegen study replay --case {case}: {controller}", ints=loop_ints(loop))
