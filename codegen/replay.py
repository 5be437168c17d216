"""Replay a recorded measurement log through the compiled generated controller.

Input CSV: a header row naming at least the controller's inputs (ARC and MARC:
F_d, F, v_rel in N, N, m/s; a full system: its measurements), other columns
ignored, one row per sample period.  UTF-8 (a BOM is accepted), LF or CRLF (CR alone
is refused, naming it).  A column the replay reads (an input, t) must be named once.
Units: SI, each input's unit in the generated NAME.h (README, "The generated C API").
If a `t` column is present, row k must be sample k: round((t_k - t_0) / T) = k,
else the first line that disagrees is named (a log taken at another period).
Output CSV: t and every controller output; row k comes from the controller's
state at the start of step k and input row k.

Streaming: the log is read in blocks of about CHUNK bytes, each block is parsed
by fastcsv's C reader if its rows are plain numbers, else with numpy
(vectorised; a row-by-row pass only to name the line of an error), stepped
through the binding's run() (the state carries over between blocks) and
appended to a unique temporary file beside the output, which is renamed over
the output at the end; fastcsv writes each number exactly as repr() does.
Memory is bounded by the block size, whatever the log's length.
"""
from __future__ import annotations

import csv
import fcntl
import os
import tempfile
import warnings
from pathlib import Path

import numpy as np

from . import fastcsv, userfile
from .binding import Controller, Extension

CHUNK = 1 << 20          # bytes read per block
MAX_CELL = 256           # characters per cell (a number needs < 30)
MAX_HEADER = 1 << 16     # bytes of the header row
OUT_ROWS = 1 << 14       # rows formatted per call (its text buffer: OUT_ROWS x 25 B per column)


class LogError(ValueError):
    """A malformed log; the message names the file and line."""


def _show(s: str, n: int = 40) -> str:
    r = repr(s)
    return r if len(r) <= n else r[:n - 10] + f"... ({len(s)} characters)"


class _Reader:
    """Blocks of rows of the wanted columns from a CSV log, with line numbers."""

    def __init__(self, path: Path, columns: list[str]):
        self.path = path
        self.fh = userfile.open_binary(path, "--input", "log file", LogError)
        head = self.fh.readline(MAX_HEADER + 1)
        if b"\r" in head.rstrip(b"\r\n"):
            raise LogError(f"{path}: line 1: a carriage return inside the line (lines ending in CR "
                           "alone?); the log's lines must end in LF or CRLF")
        if len(head) > MAX_HEADER:
            raise LogError(f"{path}: line 1: header longer than {MAX_HEADER} bytes")
        text = userfile.decode(head, f"{path}: line 1", LogError).rstrip("\r\n")
        try:
            header = [h.strip() for h in next(csv.reader([text]), [])]
        except csv.Error as exc:
            raise LogError(f"{path}: line 1: not a CSV header ({exc})") from None
        if not any(header):
            raise LogError(f"{path}: line 1: empty file; expected a header row with {', '.join(columns)}")
        missing = [c for c in columns if c not in header]
        if missing:
            shown = ", ".join(_show(h) for h in header[:12]) + (", ..." if len(header) > 12 else "")
            raise LogError(f"{path}: line 1: missing column {', '.join(repr(m) for m in missing)} "
                           f"(header has {shown})")
        for c in [*columns, "t"]:          # a column read twice would be ambiguous: which one?
            at = [i + 1 for i, h in enumerate(header) if h == c]
            if len(at) > 1:
                raise LogError(f"{path}: line 1: column {c!r} named {len(at)} times (columns "
                               f"{', '.join(map(str, at[:5]))}); a column the replay reads must be named once")
        self.header, self.columns = header, columns
        self.idx = [header.index(c) for c in columns]
        self.t_idx = header.index("t") if "t" in header else None
        self.ncols = len(header)
        self.max_line = self.ncols * (MAX_CELL + 1) + 2
        self.lineno = 1          # last line consumed
        self.rest = b""

    def close(self) -> None:
        self.fh.close()

    def blocks(self):
        """Yields (first line number, data rows (n, len(columns)), t or None)."""
        while True:
            data = self.fh.read(CHUNK)
            buf = self.rest + data
            if not buf:
                return
            cut = buf.rfind(b"\n")
            if data and cut < 0:
                if len(buf) > self.max_line:
                    raise LogError(f"{self.path}: line {self.lineno + 1}: longer than {self.max_line} "
                                   f"bytes (cells are at most {MAX_CELL} characters)")
                self.rest = buf
                continue
            if not data:
                cut = len(buf) - 1          # last line without a newline
            block, self.rest = buf[:cut + 1], buf[cut + 1:]
            first = self.lineno + 1
            rows, t, n_lines = self._parse(block, first)
            self.lineno += n_lines
            if rows.shape[0]:
                yield first, rows, t
            if not data:
                return

    def _parse(self, block: bytes, first: int):
        if not block.endswith(b"\n"):
            block += b"\n"
        m = fastcsv.parse(block, self.ncols)       # plain numeric rows: the C fast path
        if m is not None:
            return (m[:, self.idx], None if self.t_idx is None else m[:, self.t_idx].copy(),
                    m.shape[0])
        block = block.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
        if not block.endswith(b"\n"):
            block += b"\n"
        a = np.frombuffer(block, dtype=np.uint8)
        nl = np.flatnonzero(a == 10)
        n_lines = nl.size
        starts = np.concatenate(([0], nl[:-1] + 1))
        lengths = nl - starts
        commas = np.concatenate(([0], np.cumsum(a == 44)[nl]))
        per_line = np.diff(commas)
        fast = (bool(np.all(per_line == self.ncols - 1)) and bool(np.all(lengths <= self.max_line))
                and b'"' not in block)
        if fast:
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("error")
                    vals = np.fromstring(block.decode("ascii").replace("\n", ","), sep=",")
            except (UnicodeDecodeError, DeprecationWarning, ValueError):
                vals = None
            if vals is not None and vals.size == n_lines * self.ncols:
                m = vals.reshape(n_lines, self.ncols)
                return (m[:, self.idx], None if self.t_idx is None else m[:, self.t_idx].copy(),
                        n_lines)
        return self._slow(block, first, n_lines)

    def _slow(self, block: bytes, first: int, n_lines: int):
        """Row by row: skips blank lines, names the first bad line and column."""
        rows, ts = [], []
        for k, raw in enumerate(block.split(b"\n")[:n_lines]):
            lineno = first + k
            if len(raw) > self.max_line:
                raise LogError(f"{self.path}: line {lineno}: longer than {self.max_line} bytes "
                               f"(cells are at most {MAX_CELL} characters)")
            try:
                line = raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                raise LogError(f"{self.path}: line {lineno}: not UTF-8 text (byte {exc.start})") from None
            try:
                row = next(csv.reader([line]), [])
            except csv.Error as exc:
                raise LogError(f"{self.path}: line {lineno}: not a CSV row ({exc})") from None
            if not row or all(not c.strip() for c in row):
                continue
            if len(row) != self.ncols:
                raise LogError(f"{self.path}: line {lineno}: {len(row)} cells, the header has {self.ncols}")
            values = []
            for c, i in zip(self.columns, self.idx):
                if len(row[i]) > MAX_CELL:
                    raise LogError(f"{self.path}: line {lineno}, column {c!r}: cell longer than "
                                   f"{MAX_CELL} characters")
                try:
                    values.append(float(row[i]))
                except ValueError:
                    raise LogError(f"{self.path}: line {lineno}, column {c!r}: not a number: "
                                   f"{_show(row[i])}") from None
            if self.t_idx is not None:
                try:
                    ts.append(float(row[self.t_idx]))
                except ValueError:
                    raise LogError(f"{self.path}: line {lineno}, column 't': not a number: "
                                   f"{_show(row[self.t_idx])}") from None
            rows.append(values)
        rows_a = np.array(rows, dtype=float).reshape(len(rows), len(self.columns))
        return rows_a, (np.array(ts) if self.t_idx is not None else None), n_lines


def header(names) -> bytes:
    """The output CSV's header line: t, then the outputs."""
    return (",".join(["t"] + list(names)) + "\n").encode("utf-8")


def write_rows(fh, Y, n: int, T: float) -> int:
    """Y's rows as CSV from sample n (t = k T and each output as repr() writes it), in
    blocks of OUT_ROWS; the next sample's index."""
    for i in range(0, len(Y), OUT_ROWS):
        fh.write(fastcsv.rows(Y[i:i + OUT_ROWS], n + i, T))
    return n + len(Y)


def _check_t(path: Path, t: np.ndarray, k0: int, t0: float, T: float, first_line: int) -> None:
    """Row k is sample k: round((t_k - t_0) / T) == k (tolerates printed-digit rounding)."""
    k = np.arange(k0, k0 + t.size)
    with np.errstate(all="ignore"):
        slot = np.round((t - t0) / T)
    bad = np.flatnonzero(~(slot == k))
    if bad.size:
        i = int(bad[0])
        raise LogError(f"{path}: line {first_line + i}, column 't': t = {float(t[i])!r} is not sample {k[i]} "
                       f"of period T = {T:g} s from t = {t0!r} (the log's period differs from the "
                       "controller's sample.T?)")


def _clean_stale(out: Path) -> None:
    """Remove temporaries of killed replays to this output (live ones hold a lock)."""
    for p in out.parent.glob(f".{out.name}.*.tmp"):
        try:
            fd = os.open(p, os.O_RDONLY)
        except OSError:
            continue
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            p.unlink(missing_ok=True)
        except OSError:
            pass
        finally:
            os.close(fd)


def _open_output(out: Path):
    if out.is_dir():
        raise LogError(f"--output: {out} is a folder, not a file")
    if not out.parent.is_dir():
        raise LogError(f"--output: {out}: its folder {out.parent} does not exist (create it first)")
    try:
        _clean_stale(out)
        fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent)
    except OSError as exc:
        raise LogError(f"--output: {out}: cannot write beside it ({exc.strerror or exc})") from None
    fcntl.flock(fd, fcntl.LOCK_EX)
    umask = os.umask(0)
    os.umask(umask)
    os.fchmod(fd, 0o666 & ~umask)          # mkstemp's 0600 would outlive the rename
    return os.fdopen(fd, "wb"), Path(tmp)


def replay(ext: Extension, controller: str, log: Path, out: Path, resample: bool = False) -> int:
    from . import mdf4
    if mdf4.is_mdf(log) or mdf4.is_mdf(out) or resample:   # MDF4 logs: codegen/mdf4.py
        return mdf4.replay(ext, controller, Path(log), Path(out), resample)
    c = Controller(ext, controller)
    T = c.params["T"]
    reader = _Reader(Path(log), c.input_names)
    out = Path(out)
    try:
        fh, tmp = _open_output(out)
    except BaseException:
        reader.close()
        raise
    n = 0
    t0 = None
    try:
        with fh:
            fh.write(header(c.output_names))
            for first, U, t in reader.blocks():
                if t is not None:
                    t0 = float(t[0]) if t0 is None else t0
                    _check_t(Path(log), t, n, t0, T, first)
                n = write_rows(fh, c.run(U), n, T)
            if n == 0:
                raise LogError(f"{log}: line 2: no data rows after the header")
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, out)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        # a full disk: the write names no file; the user's path is named, nothing is left
        raise LogError(f"--output: {out}: cannot write it ({exc.strerror or exc}); "
                       "nothing written") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    finally:
        reader.close()
    return n
