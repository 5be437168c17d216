"""`marc-codegen experiments`: run the three experiment sets, write figures, JSON, report."""
from __future__ import annotations

import json
import platform
import time
from pathlib import Path

import numpy as np

from .. import config as config_mod
from . import claims, complete_system, estimation, force_loop, report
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
            executor=None) -> dict:
    """seed: the road and noise seed of the estimation runs (C7, C8 use seed .. seed + 4).
    executor: runs the PD gain searches' cells (None: serial; results do not depend on it)."""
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
    for key, title, fn in (
            ("force_loop", "1/3 force loop (Section 4.1)", lambda: force_loop.run(rig, out, quick, progress, executor)),
            ("complete_system", "2/3 complete system (Section 4.2)",
             lambda: complete_system.run(rig, out, quick, {k: res["force_loop"]["pd_search"][k]
                                                           for k in ("kp", "kd")}, progress)),
            ("estimation", "3/3 parameter estimation (Section 4.3)", lambda: estimation.run(rig, out, quick, progress, seed))):
        progress(title)
        t1 = time.perf_counter()
        res[key] = fn()
        timing[key + "_s"] = time.perf_counter() - t1
    timing["total_s"] = time.perf_counter() - t0
    res["timing"] = timing
    res["machine"] = {"python": platform.python_version(), "machine": platform.machine(),
                      "cpus": __import__("os").cpu_count()}
    res = _clean(res)
    res["claims"] = _clean(claims.claims(res))
    (out / "claims.json").write_text(json.dumps(res["claims"], indent=1) + "\n", encoding="utf-8")
    (out / "experiments.json").write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    (out / "REPORT.md").write_text(report.markdown(res), encoding="utf-8")
    for line in c7_table(res["estimation"]):
        progress(line)
    progress(f"wrote {out}/experiments.json, {out}/claims.json, {out}/REPORT.md and {len(list(out.glob('*.png')))} figures "
             f"in {timing['total_s']:.1f} s")
    return res


def c7_table(e: dict) -> list[str]:
    """C7 per seed: theta_hat / theta_1 and k_f_hat / k_f at the end of each run."""
    labs = list(e["c7"])
    lines = [f"C7 after {e['duration_s']:g} s (theta_ratio, k_f_ratio):", "seed  " + "  ".join(f"{k:>26}" for k in labs)]
    for s in e["seeds"]:
        cells = [f"{e['per_seed'][k][str(s)]['theta_ratio']:.3f}, {e['per_seed'][k][str(s)]['k_f_ratio']:.3f}"
                 for k in labs]
        lines.append(f"{s:<4}  " + "  ".join(f"{c:>26}" for c in cells))
    return lines
