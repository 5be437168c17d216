"""`marc-codegen study run` and `marc-codegen study replay`: the CLI's handlers."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..config import ConfigError
from . import engine, report, rerun, results, spec
from .rerun import same  # noqa: F401  (the comparison, for the tests and users of this module)


def _write_log(path: Path, log: np.ndarray, names) -> None:
    pa, pq = results._pa()
    results.write_table(pa.table({n: log[:, j] for j, n in enumerate(names)}), path)


def _car(args) -> bool:
    """A study file with a [car_study] table is the full car's (codegen.car.study)."""
    from ..car import study as car_study
    return car_study.is_car_study(getattr(args, "config", None))


def cmd_replay(args) -> int:
    """The case again; each controller's row against its stored row in --out.  A
    folder without results is refused at once (nothing to check against); a case
    with no stored row is run, said to be not checked, and the exit is 1."""
    if _car(args):
        from ..car import study as car_study
        return car_study.main(args)
    study = spec.load(args.config)
    rerun.check_case(study, args.case)
    out = Path(args.out)
    if not results.parts(out):
        raise ConfigError(f"--out: {out} holds no study results: study replay checks a case against "
                          "its stored row; give the --out of the study's `study run`")
    t = results.read(out)
    # the controllers' own runs (a frozen-at-the-truth row is the study's second run of one)
    stored = {r["controller"]: r for r in t.filter(t.column("case").to_numpy() == args.case).to_pylist()
              if not r.get("frozen")}
    if results.read_meta(results.parts(out)[0]).get("study_digest") != study.digest:
        raise ConfigError(f"--out: {out} holds results of another study (give its --config)")
    logs = rerun.replay(study, args.case)
    (out / "replay").mkdir(exist_ok=True)
    ok = True
    mf4 = getattr(args, "log_format", "parquet") == "mf4"
    for c, (row, log, names) in logs.items():
        path = out / "replay" / f"case-{args.case:09d}-{c}.{'mf4' if mf4 else 'parquet'}"
        if mf4:                                  # units and t = k T (codegen/mdf4.py)
            from ..mdf4 import write_study_log
            write_study_log(path, study, args.case, c, log, names)
        else:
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
        else:
            print(f"  no stored row in {out} for case {args.case}: not checked")
            ok = False
    return 0 if ok else 1


def cmd_run(args) -> int:
    if _car(args):
        from ..car import study as car_study
        return car_study.main(args)
    study = spec.load(args.config)
    out = Path(args.out)
    engine.check(study, args.n, out, args.resume)      # refuse before starting any workers
    with engine.executor_for(args.scheduler) as ex:
        rows = engine.run(study, args.n, ex, out=out, resume=args.resume, progress=True)
    print(f"{len(rows)} rows ({len(study.controllers)} controllers) written to {out}/")
    try:
        summary = report.write(out, study, figures=not args.no_plots)
    except OSError as exc:          # the rows are safe; the summary can be had again
        raise ConfigError(f"{exc.filename or out}: {exc.strerror or exc}; the rows are kept in {out}: "
                          "`study run --resume` with the same options writes the summary") from None
    print(summary)
    return 0


def main(args) -> int:
    """`study` with args.study_command "run" (the default) or "replay"."""
    if getattr(args, "study_command", "run") == "replay":
        return cmd_replay(args)
    return cmd_run(args)
