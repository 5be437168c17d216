"""Results: a Parquet dataset, one file per finished batch, one row per case and controller.

Each part is written to a temporary name and renamed, so a crash loses at most the
batches in flight; --resume reads the `case` column of the parts there and skips
those cases.  The study text, versions and the extension's digest are in every
part's schema metadata.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..config import ConfigError
from .spec import Study

META = "marc_codegen"


def _pa():
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ModuleNotFoundError:
        raise ConfigError("study: needs pyarrow (pip install 'marc-codegen[study]')") from None
    return pa, pq


def schema(study: Study, meta: dict):
    pa, _ = _pa()
    fields = [pa.field("case", pa.int64()), pa.field("controller", pa.string())]
    if study.frozen:          # a run with the estimates frozen at the truth
        fields.append(pa.field("frozen", pa.bool_()))
    fields += [pa.field(k, pa.float64()) for k in study.keys]
    for m in study.metrics:
        fields.append(pa.field(m, pa.int64() if m == "faults" else pa.bool_() if m in ("stable", "healthy")
                               else pa.float64()))
    return pa.schema(fields, metadata={META: json.dumps(meta, sort_keys=True)})


def metadata(study: Study, model_digest: str) -> dict:
    import casadi
    from .. import __version__
    return {"study": study.text, "study_source": study.source, "study_digest": study.digest,
            "marc_codegen": __version__, "casadi": casadi.__version__, "numpy": np.__version__,
            "model_digest": model_digest}


def write_table(table, path: Path) -> Path:
    """table written to path through a temporary beside it, renamed at the end: a
    failure (a full disk) leaves no part-written file, and its OSError names path."""
    _, pq = _pa()
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        pq.write_table(table, tmp)
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        # pyarrow's errors carry no file name: the message names the path
        why = os.strerror(exc.errno) if exc.errno else (exc.strerror or str(exc))
        raise OSError(exc.errno, f"cannot write it ({why})", str(path)) from None
    return path


def write_text(path: Path, text: str) -> Path:
    """A text file written whole or not at all (temporary + rename); an OSError names path."""
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise OSError(exc.errno, f"cannot write it ({exc.strerror or exc})", str(path)) from None
    return path


def write_part(out: Path, rows: list[dict], sch) -> Path:
    pa, _ = _pa()
    first = min(r["case"] for r in rows)
    table = pa.Table.from_pylist(rows, schema=sch)
    return write_table(table, out / f"part-{first:09d}.parquet")


def parts(out: Path) -> list[Path]:
    """The finished parts in out (only regular files are results: a FIFO or a folder
    of that name is refused, never opened)."""
    found = sorted(Path(out).glob("part-*.parquet"))
    for p in found:
        if not p.is_file():
            raise ConfigError(f"--out: {p} is not a regular file; not a result of marc-codegen study")
    return found


def read_meta(path: Path) -> dict:
    _, pq = _pa()
    md = pq.read_schema(path).metadata or {}
    try:
        meta = json.loads(md.get(META.encode(), b"{}"))
    except (ValueError, RecursionError):
        meta = None
    if not isinstance(meta, dict):
        raise ConfigError(f"--out: {path}: its marc_codegen metadata is not ours (malformed)")
    return meta


def done(out: Path, study: Study) -> set[int]:
    """Cases already written by this same study (refuses another study's folder)."""
    _, pq = _pa()
    seen: set[int] = set()
    for p in parts(out):
        if read_meta(p).get("study_digest") != study.digest:
            raise ConfigError(f"--resume: {out} holds results of another study ({p.name}); "
                              "use another --out")
        seen.update(pq.read_table(p, columns=["case"]).column("case").to_pylist())
    return seen


def read(out: Path):
    """The whole dataset as one pyarrow Table, sorted by case then controller order."""
    pa, pq = _pa()
    ps = parts(out)
    if not ps:
        raise ConfigError(f"--out: no results in {out}")
    t = pa.concat_tables([pq.read_table(p) for p in ps])
    return t.sort_by([("case", "ascending")])
