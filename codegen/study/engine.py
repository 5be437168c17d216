"""Running a study on any concurrent.futures.Executor.

The client probes the varied keys, checks every case, compiles the extension once
and submits batches of case indices; workers get plain data only (a Job) and
return plain rows.  Which executor ran a batch, in what order the batches finish
and how big they are change nothing in a row.
"""
from __future__ import annotations

import concurrent.futures as cf
import contextlib
import math
import multiprocessing
import shutil
import sys
from pathlib import Path

from .. import extension, generate
from ..config import ConfigError
from ..memo import Memo
from ..scheduler import SCHEDULERS, check_scheduler, workers as _workers  # noqa: F401
from . import cases, kernel, results
from .spec import MAX_CASES, Study

BATCH_MIN, BATCH_MAX = 25, 300        # Dask costs ~3 ms per task: batch cases


def prepare(study: Study, plan: cases.Plan | None = None) -> tuple[kernel.Job, str]:
    """Client side, once: classify keys, build (or take from the cache) the extension."""
    plan = plan or cases.probe(study)
    def build():
        ext = extension.load(generate.build_model(study.base))
        return {c: kernel.loop_spec(ext, c) for c in study.controllers}, ext.path.stem.split(".")[0]
    loops, digest = _LOOPS.get((study.digest, study.controllers), build)
    if study.sine is not None:
        for c, spec in loops.items():
            if study.sine["output"] not in spec.log:
                raise ConfigError(f"study.sine.output: {study.sine['output']!r} is not a log column of "
                                  f"{c}'s loop (e.g. plant.F_m, ctrl.F_df, plant.acc_c)")
    return kernel.Job(plan, loops), digest


_LOOPS = Memo(8, "(study digest, controllers) -> the loops of its extension (built once)")


def batches(todo: list[int], size: int) -> list[list[int]]:
    return [todo[k:k + size] for k in range(0, len(todo), size)]


def batch_size(study: Study, n_todo: int) -> int:
    if study.batch:
        return study.batch
    return min(BATCH_MAX, max(BATCH_MIN, math.ceil(n_todo / 64)))


def check(study: Study, n: int | None = None, out: str | Path | None = None,
          resume: bool = False) -> tuple[int, cases.Plan, set[int]]:
    """Everything that can refuse a run, before anything starts: (n, plan, cases done)."""
    n = study.n if n is None else n
    if n < 1:
        raise ConfigError(f"--n: must be >= 1, got {n}")
    if n > MAX_CASES:
        raise ConfigError(f"--n: must be at most {MAX_CASES} (the stated bound, docs/study.md), got {n}")
    if study.grid and n > study.n_grid * study.replicates:
        raise ConfigError(f"--n: the grid has {study.n_grid * study.replicates} cases, got {n}")
    plan = cases.probe(study)            # refuses keys that are compile-time or reach nothing
    cases.check_cases(study, range(n))
    done: set[int] = set()
    if out is not None:
        out = Path(out)
        from ..publish import check_parent
        check_parent(out, "--out")
        if out.exists() and not out.is_dir():
            raise ConfigError(f"--out: {out} exists and is not a folder")
        if results.parts(out):
            if not resume:
                raise ConfigError(f"--out: {out} already holds results; pass --resume or another folder")
            done = results.done(out, study)
        results._pa()
    return n, plan, done


def run(study: Study, n: int | None = None, executor: cf.Executor | None = None, *,
        out: str | Path | None = None, resume: bool = False, progress: bool = False) -> list[dict]:
    """Run cases 0..n-1 (default study.n); returns the rows sorted by case.
    With out: each finished batch is written there as a Parquet part first."""
    n, plan, done = check(study, n, out, resume)
    out = None if out is None else Path(out)
    job, digest = prepare(study, plan)
    todo = [i for i in range(n) if i not in done]
    sch = None
    created = False
    if out is not None:
        created = not out.exists()
        out.mkdir(exist_ok=True)
        sch = results.schema(study, results.metadata(study, digest))
    rows: list[dict] = []
    bar = _bar(len(todo), progress)

    def finished(batch_rows):
        if out is not None and batch_rows:
            results.write_part(out, batch_rows, sch)
        rows.extend(batch_rows)
        bar.update(len(batch_rows) // len(study.controllers))

    try:
        parts = batches(todo, batch_size(study, len(todo)))
        if executor is None:
            for b in parts:
                finished(kernel.run_batch(job, b))
        else:
            futures = [executor.submit(kernel.run_batch, job, b) for b in parts]
            try:
                for f in cf.as_completed(futures):
                    finished(f.result())
            except BaseException:
                for f in futures:
                    f.cancel()
                raise
    except BaseException:
        bar.clear()
        # a folder this run made and could not fill goes again (finished parts stay: --resume)
        if created and not results.parts(out):
            shutil.rmtree(out, ignore_errors=True)
        raise
    finally:
        bar.close()
    order = {c: k for k, c in enumerate(study.controllers)}
    return sorted(rows, key=lambda r: (r["case"], order[r["controller"]]))


class _NoBar:
    def update(self, k):
        pass

    def clear(self):
        pass

    def close(self):
        pass


def _bar(total: int, on: bool):
    """A progress bar on a terminal's stderr, erased when done or on an error (the
    error line stands alone); nothing where stderr is a file or a pipe."""
    if not on or not sys.stderr.isatty():
        return _NoBar()
    from tqdm import tqdm
    return tqdm(total=total, unit="case", file=sys.stderr, dynamic_ncols=True, leave=False)


CONNECT_S = 10             # seconds to reach a tcp:// scheduler


@contextlib.contextmanager
def executor_for(spec: str, say=lambda s: print(s, file=sys.stderr)):
    """The executor a --scheduler names (None: serial, in this process)."""
    check_scheduler(spec)
    if spec == "serial":
        yield None
    elif spec.startswith("processes:"):
        # spawn, not fork: the client has threads (the progress bar's monitor, BLAS)
        with cf.ProcessPoolExecutor(_workers(spec, "processes:"),
                                    mp_context=multiprocessing.get_context("spawn")) as ex:
            yield ex
    elif spec.startswith("local:") or spec.startswith("tcp://"):
        from ..extras import require
        require("study", ["distributed"], f"--scheduler {spec[:40]}")
        from distributed import Client, LocalCluster
        if spec.startswith("local:"):
            k = _workers(spec, "local:")
            with LocalCluster(n_workers=k, threads_per_worker=1, processes=True,
                              dashboard_address=":0") as cluster, Client(cluster) as client:
                say(f"dask: LocalCluster with {k} workers, dashboard {client.dashboard_link}")
                warm(client)
                yield client.get_executor()
        else:
            try:
                client = Client(spec, timeout=CONNECT_S)
            except (OSError, TimeoutError, ValueError) as exc:
                raise ConfigError(f"--scheduler: no Dask scheduler answered at {spec} within {CONNECT_S} s "
                                  f"({type(exc).__name__}); start one (dask scheduler) or give another "
                                  "address") from None
            with client:
                say(f"dask: scheduler {spec}, dashboard {client.dashboard_link}")
                warm(client)
                yield client.get_executor()
    else:
        raise ConfigError(f"--scheduler: must be {SCHEDULERS}, got {spec!r}")


def _import_kernel() -> None:
    # numpy, cffi, CasADi and the block code: seconds on a cold worker
    from . import cases, kernel  # noqa: F401


class WarmWorkers:
    """Dask worker plugin: every worker, also one that joins later, imports the case
    kernel when it starts rather than inside its first task."""
    name = "marc-codegen-study-warm"

    def setup(self, worker) -> None:
        _import_kernel()


def warm(client) -> None:
    from distributed.diagnostics.plugin import WorkerPlugin
    plugin = type("WarmWorkersPlugin", (WarmWorkers, WorkerPlugin), {})()
    client.register_plugin(plugin)
