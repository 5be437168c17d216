"""`marc-codegen experiments`: run the three experiment sets, write figures, JSON, report."""
from __future__ import annotations

import json
import multiprocessing
import platform
import time
import traceback
from pathlib import Path

import numpy as np

from .. import config as config_mod
from . import claims, complete_system, estimation, force_loop, plots, report
from .rig import Rig


def _clean(x):
    if isinstance(x, dict):
        return {str(k): _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return None if not np.isfinite(x) else float(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.ndarray):
        return _clean(x.tolist())
    return x


def run_all(out: Path, quick: bool = False, cfg=None, progress=print, seed: int = 9,
            executor=None, jobs: int = 1, figures: bool = True) -> dict:
    """seed: the road and noise seed of the estimation runs (C7, C8 use seed .. seed + 4).
    executor: runs the PD gain searches' cells (None: serial; results do not depend on it).
    jobs: 2 runs the estimation experiment (it uses nothing of the other two) in a
    forked process beside them, where fork exists; 1 runs the three one after the
    other.  The results do not depend on it (the same code on the same inputs).
    figures: False draws none (matplotlib not needed); the JSON lists no figures then."""
    plots.configure(figures=figures, quick=quick)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    cfg = cfg or config_mod.load()
    t0 = time.perf_counter()
    progress("compiling the generated C (cffi, cached after the first time) ...")
    rig = Rig.load(cfg)
    t_load = time.perf_counter() - t0
    progress(f"  loops: {', '.join(rig.names())} ({t_load:.1f} s)")
    res = {"quick": quick, "config": cfg.source, "sample_period_s": rig.T, "seed": seed}
    timing = {"compile_s": t_load}

    def estimation_part():
        t1 = time.perf_counter()
        return estimation.run(rig, out, quick, progress, seed), time.perf_counter() - t1

    beside = None
    if jobs > 1 and "fork" in multiprocessing.get_all_start_methods():
        progress("3/3 parameter estimation (Section 4.3), in a second process")
        beside = _Forked(estimation_part)
    try:
        progress("1/3 force loop (Section 4.1)")
        t1 = time.perf_counter()
        res["force_loop"] = force_loop.run(rig, out, quick, progress, executor)
        timing["force_loop_s"] = time.perf_counter() - t1
        progress("2/3 complete system (Section 4.2)")
        t1 = time.perf_counter()
        res["complete_system"] = complete_system.run(
            rig, out, quick, {k: res["force_loop"]["pd_search"][k] for k in ("kp", "kd")}, progress)
        timing["complete_system_s"] = time.perf_counter() - t1
        if beside is None:
            progress("3/3 parameter estimation (Section 4.3)")
        res["estimation"], timing["estimation_s"] = beside.result() if beside else estimation_part()
    finally:
        if beside is not None:
            beside.stop()
    timing["jobs"] = 1 if beside is None else 2
    timing["total_s"] = time.perf_counter() - t0
    res["timing"] = timing
    res["machine"] = {"python": platform.python_version(), "machine": platform.machine(),
                      "cpus": __import__("os").cpu_count()}
    if not figures:
        for part in ("force_loop", "complete_system", "estimation"):
            res[part]["figures"] = []
    res = _clean(res)
    res["claims"] = _clean(claims.claims(res))
    (out / "claims.json").write_text(json.dumps(res["claims"], indent=1) + "\n", encoding="utf-8")
    (out / "experiments.json").write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    (out / "REPORT.md").write_text(report.markdown(res), encoding="utf-8")
    progress(f"wrote {out}/experiments.json, {out}/claims.json, {out}/REPORT.md and {len(list(out.glob('*.png')))} figures "
             f"in {timing['total_s']:.1f} s")
    return res


class _Forked:
    """fn() in a forked child (it inherits the compiled loops: nothing to rebuild);
    result() is its value, or a RuntimeError with the child's traceback."""

    def __init__(self, fn):
        ctx = multiprocessing.get_context("fork")
        self._recv, send = ctx.Pipe(duplex=False)

        def child():
            try:
                value = ("ok", fn())
            except BaseException:                  # noqa: BLE001 (reported in the parent)
                value = ("error", traceback.format_exc())
            send.send(value)
            send.close()

        self._proc = ctx.Process(target=child, daemon=True)
        self._proc.start()
        send.close()

    def result(self):
        try:
            kind, value = self._recv.recv()
        except EOFError:             # it died without a word (killed, out of memory)
            self._proc.join()
            raise RuntimeError(f"the estimation process ended with exit code {self._proc.exitcode}") from None
        self._proc.join()
        if kind != "ok":
            raise RuntimeError(f"the estimation process failed:\n{value}")
        return value

    def stop(self) -> None:
        if self._proc.is_alive():
            self._proc.terminate()
        self._proc.join()
        self._recv.close()


def results_text(res: dict) -> str:
    """What `marc-codegen experiments` prints on stdout: the results' tables (the
    experiments section of docs/results.md) and C7 per seed."""
    return report.summary(res).rstrip("\n") + "\n\n" + "\n".join(c7_table(res["estimation"]))


def c7_table(e: dict) -> list[str]:
    """C7 per seed: theta_hat / theta_1 and k_f_hat / k_f at the end of each run."""
    labs = list(e["c7"])
    lines = [f"C7 after {e['duration_s']:g} s (theta_ratio, k_f_ratio):", "seed  " + "  ".join(f"{k:>26}" for k in labs)]
    for s in e["seeds"]:
        cells = [f"{e['per_seed'][k][str(s)]['theta_ratio']:.3f}, {e['per_seed'][k][str(s)]['k_f_ratio']:.3f}"
                 for k in labs]
        lines.append(f"{s:<4}  " + "  ".join(f"{c:>26}" for c in cells))
    return lines
