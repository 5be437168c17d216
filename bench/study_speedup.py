"""Study engine speed: CPU per case (C and Python) and the 2-worker speed-up.

    python bench/study_speedup.py [--n 40] [--workers 2] [--config FILE]

Runs the same cases of the packaged rig-robustness study (or FILE) serially and
on a Dask LocalCluster of `--workers` processes, checks the rows are identical,
and prints the wall times side by side with their ratio.  The extension and the
probe are prepared before the clocks start, as a long study amortises them.
"""
from __future__ import annotations

import argparse
import dataclasses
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=40)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--config", default=None)
    a = ap.parse_args()
    study = spec.load(a.config)
    # batches of n / (2 workers): one task each, the least Dask overhead
    study = dataclasses.replace(study, batch=max(1, -(-a.n // (2 * a.workers))))
    job, digest = engine.prepare(study, cases.probe(study))
    cpu = cpu_per_case(study, job)
    print(f"study {study.source}: {a.n} cases x {len(study.controllers)} controllers, "
          f"{study.duration:g} s simulated each, extension {digest}")
    print(f"CPU per case and controller (least of 3 rounds of 10 cases): {cpu['total_ms']:.1f} ms "
          f"(C loop {cpu['c_ms']:.1f} ms, Python {cpu['total_ms'] - cpu['c_ms']:.1f} ms)")
    t = time.perf_counter()
    serial = engine.run(study, a.n)
    t_serial = time.perf_counter() - t
    from distributed import Client, LocalCluster
    with LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cl, Client(cl) as client:
        engine.warm(client)                               # what --scheduler local:K does
        ex = client.get_executor()
        t = time.perf_counter()
        dist = engine.run(study, a.n, ex)
        t_dist = time.perf_counter() - t
    same = all(np.float64(x).tobytes() == np.float64(y).tobytes() if isinstance(x, float) else x == y
               for r, q in zip(serial, dist) for x, y in zip(r.values(), q.values()))
    print(f"| run | wall (s) | ratio |\n|---|---|---|\n| serial | {t_serial:.2f} | 1.00 |\n"
          f"| Dask LocalCluster, {a.workers} workers | {t_dist:.2f} | {t_serial / t_dist:.2f} |")
    print(f"rows identical: {same}; machine: {os.cpu_count()} CPUs, load average "
          f"{os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
