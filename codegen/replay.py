"""Replay a recorded measurement log through the compiled generated controller.

Input CSV: a header row naming at least the controller's inputs (ARC and MARC:
F_d, F, v_rel in N, N, m/s; a full system: its measurements), other columns
ignored, one row per sample period.  Output CSV: t and every controller
output; row k comes from the controller's state at the start of step k and
input row k.
"""
from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from .binding import Controller, Extension


class LogError(ValueError):
    """A malformed log; the message names the file and line."""


def read_log(path: Path, columns: list[str]) -> np.ndarray:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise LogError(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise LogError(f"{path}: not a text file ({exc.reason})") from None
    rows = list(csv.reader(text.splitlines()))
    if not rows or not any(cell.strip() for cell in rows[0]):
        raise LogError(f"{path}: line 1: empty file; expected a header row with {', '.join(columns)}")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in columns if c not in header]
    if missing:
        raise LogError(f"{path}: line 1: missing column {', '.join(repr(m) for m in missing)} "
                       f"(header has {', '.join(repr(h) for h in header)})")
    idx = [header.index(c) for c in columns]
    data = []
    for lineno, row in enumerate(rows[1:], start=2):
        if not row or all(not cell.strip() for cell in row):
            continue
        if len(row) != len(header):
            raise LogError(f"{path}: line {lineno}: {len(row)} cells, the header has {len(header)}")
        values = []
        for c, i in zip(columns, idx):
            try:
                values.append(float(row[i]))
            except ValueError:
                raise LogError(f"{path}: line {lineno}, column {c!r}: not a number: {row[i]!r}") from None
        data.append(values)
    if not data:
        raise LogError(f"{path}: line 2: no data rows after the header")
    return np.array(data)


def replay(ext: Extension, controller: str, log: Path, out: Path) -> int:
    c = Controller(ext, controller)
    U = read_log(log, c.input_names)
    Y = c.run(U)
    T = c.params["T"]
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    with tmp.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["t"] + c.output_names)
        for k, y in enumerate(Y):
            w.writerow([repr(k * T)] + [repr(float(v)) for v in y])
    tmp.replace(out)
    return len(Y)
