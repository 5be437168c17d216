"""`marc-codegen study` and `marc-codegen study replay`: the CLI's handler."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ..config import ConfigError
from . import engine, kernel, results, spec


def same(a, b) -> bool:
    """Bit-for-bit equality of two row values (NaN equals NaN of the same bits)."""
    if isinstance(a, float) or isinstance(b, float):
        return np.float64(a).tobytes() == np.float64(b).tobytes()
    return a == b


def replay(study: spec.Study, case: int):
    """Case `case` again, in this process, with its full logs: {controller: (row, log, names)}."""
    if not 0 <= case < (study.n_grid * study.replicates if study.grid else sys.maxsize):
        raise ConfigError(f"--case: must be in 0..{study.n_grid * study.replicates - 1}, got {case}")
    from . import cases
    plan = cases.probe(study)
    cases.check_cases(study, [case])
    job, _ = engine.prepare(study, plan)
    return {c: (*kernel.run_case(job, c, case, keep_log=True), job.loops[c].log) for c in study.controllers}


def _write_log(path: Path, log: np.ndarray, names) -> None:
    pa, pq = results._pa()
    pq.write_table(pa.table({n: log[:, j] for j, n in enumerate(names)}), path)


def cmd_replay(args, study: spec.Study) -> int:
    if args.case is None:
        raise ConfigError("--case: study replay needs --case I")
    out = Path(args.out)
    stored = {}
    if results.parts(out):
        t = results.read(out)
        for r in t.filter(t.column("case").to_numpy() == args.case).to_pylist():
            if not r.get("frozen"):          # the replay's rows are the controllers' own runs
                stored[r["controller"]] = r
        if stored and results.read_meta(results.parts(out)[0]).get("study_digest") != study.digest:
            raise ConfigError(f"--out: {out} holds results of another study")
    (out / "replay").mkdir(parents=True, exist_ok=True)
    ok = True
    for c, (row, log, names) in replay(study, args.case).items():
        path = out / "replay" / f"case-{args.case:09d}-{c}.parquet"
        _write_log(path, log, names)
        line = f"case {args.case} {c}: {len(log)} samples -> {path}; " + ", ".join(
            f"{k} = {v:.6g}" if isinstance(v, float) else f"{k} = {v}" for k, v in row.items()
            if k not in ("case", "controller"))
        print(line)
        if c in stored:
            bad = [k for k in row if not same(row[k], stored[c].get(k))]
            print(f"  {'differs from' if bad else 'equals'} the stored row bit for bit"
                  + (f" ({', '.join(bad)})" if bad else ""))
            ok &= not bad
    return 0 if ok else 1


def cmd_run(args, study: spec.Study) -> int:
    out = Path(args.out)
    engine.check(study, args.n, out, args.resume)      # refuse before starting any workers
    with engine.executor_for(args.scheduler) as ex:
        rows = engine.run(study, args.n, ex, out=out, resume=args.resume, progress=True)
    print(f"{len(rows)} rows ({len(study.controllers)} controllers) written to {out}/")
    from . import report
    summary = report.write(out, study, figures=not args.no_plots)
    print(summary)
    return 0


def main(args) -> int:
    study = spec.load(args.config)
    if args.action == "replay":
        return cmd_replay(args, study)
    return cmd_run(args, study)
