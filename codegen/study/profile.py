"""Where a case's time goes, part by part:

    python -m codegen.study.profile [--config FILE] [--cases 20] [--rounds 3]

Wall time per case and controller of the kernel's parts (the C loop, the chunks'
exogenous draws, the metric sums, ...) over cases 1..N of the study (default the
packaged rig-robustness study), the least of `rounds` rounds; the parts are timed
by wrapping them, so the total is a little above an unwrapped run.
"""
from __future__ import annotations

import argparse
import sys
import time

from . import cases, engine, kernel, spec

PARTS = ((kernel.Loop, "run", "C loop"), (kernel.Exogenous, "chunk", "noise, road slice, disturbance"),
         (kernel.Exogenous, "__init__", "case set-up (FFT road)"), (kernel._Acc, "add", "metric sums"),
         (kernel.binding, "exogenous_matrix", "exogenous record"), (kernel.Loop, "start", "parameters, reset"),
         (kernel.cases, "values", "case values"), (kernel.cases, "params", "case parameters"))


def profile(study, n: int = 20, rounds: int = 3) -> tuple[float, dict]:
    job, _ = engine.prepare(study)
    cases.check_cases(study, range(n + 1))
    acc: dict = {}
    saved = []
    for obj, name, label in PARTS:
        real = getattr(obj, name)
        saved.append((obj, name, real))

        def timed(*a, _real=real, _label=label, **k):
            t = time.perf_counter()
            try:
                return _real(*a, **k)
            finally:
                acc[_label] = acc.get(_label, 0.0) + time.perf_counter() - t
        setattr(obj, name, timed)
    try:
        kernel.run_batch(job, [0])               # warm
        best = None
        for _ in range(rounds):
            acc.clear()
            t = time.perf_counter()
            kernel.run_batch(job, list(range(1, n + 1)))
            total = time.perf_counter() - t
            if best is None or total < best[0]:
                best = (total, dict(acc))
    finally:
        for obj, name, real in saved:
            setattr(obj, name, real)
    k = n * len(study.controllers)
    total, parts = best
    return total / k, {p: v / k for p, v in parts.items()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m codegen.study.profile")
    ap.add_argument("--config", metavar="FILE")
    ap.add_argument("--cases", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args(argv)
    s = spec.load(a.config)
    total, parts = profile(s, a.cases, a.rounds)
    print(f"{s.source}: {a.cases} cases x {len(s.controllers)} controllers, {s.duration:g} s each; "
          f"wall per case and controller {total * 1e3:.2f} ms (least of {a.rounds} rounds):")
    for p, v in sorted(parts.items(), key=lambda kv: -kv[1]):
        print(f"  {p:32s} {v * 1e3:6.2f} ms")
    print(f"  {'the rest (Python in run_cases)':32s} {(total - sum(parts.values())) * 1e3:6.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
