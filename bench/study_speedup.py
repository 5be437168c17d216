"""Study engine speed: CPU per case (C and Python) and the 2-worker speed-up.

    python bench/study_speedup.py [--n 40] [--workers 2] [--config FILE] [--rounds 3] [--json FILE]

Runs the same cases of the packaged rig-robustness study (or FILE) serially and
on a Dask LocalCluster of `--workers` processes (without Dask: the standard
library's process pool), checks the rows are identical, and prints the wall times side by side with their ratio.  The extension and the
probe are prepared before the clocks start, as a long study amortises them.
`marc-codegen bench` runs `measure` as its study speed-up section.
"""
from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import os
import time

import numpy as np

from codegen.study import cases, engine, kernel, spec


def cpu_per_case(study, job, k: int = 10, rounds: int = 3) -> dict:
    """CPU ms per case and controller, and the part spent inside the C loop: the
    round of k cases with the least CPU of `rounds` (other jobs on the machine
    only ever add time)."""
    c_time = [0.0]
    real = kernel.Loop.run

    def timed(self, m):
        t = time.process_time()
        out = real(self, m)
        c_time[0] += time.process_time() - t
        return out
    kernel.Loop.run = timed
    best = None
    try:
        kernel.run_batch(job, [0])              # warm: module import, first allocation
        for _ in range(rounds):
            c_time[0] = 0.0
            t = time.process_time()
            kernel.run_batch(job, list(range(k)))   # as a worker does: road and noise once per case
            total = time.process_time() - t
            if best is None or total < best[0]:
                best = (total, c_time[0])
    finally:
        kernel.Loop.run = real
    runs = k * len(study.controllers)
    return {"total_ms": 1e3 * best[0] / runs, "c_ms": 1e3 * best[1] / runs}


def _warm_import() -> None:
    from codegen.study import cases, kernel  # noqa: F401  (seconds on a cold worker)


@contextlib.contextmanager
def _executor(workers: int):
    """A Dask LocalCluster of `workers` processes (what --scheduler local:K does), or,
    without the study extra's Dask, the standard library's process pool (processes:K)."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        with engine.executor_for(f"processes:{workers}") as ex:
            for f in [ex.submit(_warm_import) for _ in range(workers)]:
                f.result()
            yield ex, f"processes:{workers} (Dask not installed)"
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cl, Client(cl) as client:
        engine.warm(client)
        yield client.get_executor(), f"Dask LocalCluster, {workers} workers"


def measure(n: int = 40, workers: int = 2, config: str | None = None, cpu_rounds: int = 3) -> dict:
    """The same n cases serially and on `workers` processes: wall times, their ratio,
    whether the rows are identical, and the CPU per case and controller (the least of
    `cpu_rounds` rounds of 10 cases)."""
    study = spec.load(config)
    # batches of n / (2 workers): one task each, the least Dask overhead
    study = dataclasses.replace(study, batch=max(1, -(-n // (2 * workers))))
    job, digest = engine.prepare(study, cases.probe(study))
    cpu = cpu_per_case(study, job, rounds=cpu_rounds)
    t = time.perf_counter()
    serial = engine.run(study, n)
    t_serial = time.perf_counter() - t
    with _executor(workers) as (ex, scheduler):
        t = time.perf_counter()
        dist = engine.run(study, n, ex)
        t_dist = time.perf_counter() - t
    same = all(np.float64(x).tobytes() == np.float64(y).tobytes() if isinstance(x, float) else x == y
               for r, q in zip(serial, dist) for x, y in zip(r.values(), q.values()))
    return {"study": str(study.source), "cases": n, "controllers": list(study.controllers),
            "duration_s": float(study.duration), "extension": digest,
            "cpu_ms_per_case": cpu["total_ms"], "c_ms_per_case": cpu["c_ms"],
            "serial_s": t_serial, "parallel_s": t_dist, "workers": workers, "scheduler": scheduler,
            "speedup": t_serial / t_dist, "rows_identical": bool(same and len(serial) == len(dist)),
            "cpus": os.cpu_count(), "load_average": os.getloadavg()[0]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--config", default=None)
    ap.add_argument("--rounds", type=int, default=3, help="rounds of 10 cases for the CPU per case (the least)")
    ap.add_argument("--json", metavar="FILE", help="also write the figures to FILE (bench --quick reads them)")
    a = ap.parse_args()
    m = measure(a.n, a.workers, a.config, cpu_rounds=a.rounds)
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump(m, f)
    print(f"study {m['study']}: {m['cases']} cases x {len(m['controllers'])} controllers, "
          f"{m['duration_s']:g} s simulated each, extension {m['extension']}")
    print(f"CPU per case and controller (least of {a.rounds} rounds of 10 cases): {m['cpu_ms_per_case']:.1f} ms "
          f"(C loop {m['c_ms_per_case']:.1f} ms, Python {m['cpu_ms_per_case'] - m['c_ms_per_case']:.1f} ms)")
    print(f"| run | wall (s) | ratio |\n|---|---|---|\n| serial | {m['serial_s']:.2f} | 1.00 |\n"
          f"| {m['scheduler']} | {m['parallel_s']:.2f} | {m['speedup']:.2f} |")
    print(f"rows identical: {m['rows_identical']}; machine: {m['cpus']} CPUs, load average "
          f"{m['load_average']:.1f} at the end")


if __name__ == "__main__":
    main()
