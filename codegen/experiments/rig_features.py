"""The paper's comparisons on a rig with what could limit a high-gain loop (issue 23,
item 5): a transport delay of the spool command and a second-order valve, on a small
grid; each grid point one task on the study engine's executors
(study.engine.executor_for: serial, processes:K, Dask).

    python -m codegen.experiments.rig_features [--out DIR] [--scheduler S] [--readme FILE]

Per grid point (the rig's delay, valve_wn; 0: none / first order): the PD searched
again by brute force on that rig (the experiments' grid and criterion), the force-loop
sweeps of ARC (A.1) and of that PD (C1, C2), the complete system's body-acceleration
gains of LQ-ARC and LQ-PD against passive (C3's x_c'' part, C6), C8 (the printed law,
Eq. (9) without the cap, its estimate frozen at 2, 1, 0.66 and 0.1 theta_1: which
loops stay healthy) and C9 (spool RMS of A.2's ARC over LQ-MARC's).  The default rig
is not changed: every point is runtime parameters of one extension built with the
largest delay buffer and the second-order valve.  The map is reported whatever it shows.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from .. import config as config_mod
from .. import exogenous
from ..exogenous import disturbance, noise
from ..mainloop import baselines
from ..memo import Memo
from . import claims, complete_system, estimation, force_loop, metrics, pd_search, signals
from .rig import Rig

DELAYS_MS = (0.5, 1.0, 2.0, 3.0)
VALVE_HZ = (30.0, 50.0, 80.0)
# (delay s, valve natural frequency Hz): the nominal rig, each delay with the first-order
# valve, each valve without delay, and the corners together
GRID = ((0.0, 0.0),) + tuple((d * 1e-3, 0.0) for d in DELAYS_MS) + tuple((0.0, w) for w in VALVE_HZ) \
    + tuple((d * 1e-3, w) for d in (1.0, 3.0) for w in (30.0, 80.0))
C8_FROZEN = (2.0, 1.0, 0.66, 0.1)      # theta_hat / theta_1 of the printed law, frozen
RUN_S = 30.0                           # s of the paper's road for C8, C9


def structure(cfg: config_mod.Config) -> config_mod.Config:
    """The configuration whose rig holds every grid point: the largest delay buffer and
    the second-order valve compiled in (their values are set per point at run time)."""
    return config_mod.override(cfg, {"rig": {"delay": max(d for d, _ in GRID),
                                             "valve_wn": max(w for _, w in GRID)}})


_RIGS = Memo(2, "configuration source -> this process's compiled loops")


def _rig(cfg) -> Rig:
    return _RIGS.get(json.dumps(cfg.values, sort_keys=True), lambda: Rig.load(cfg))


def _sweep(rig, name, params, plant, freqs, amp, s, columns, seed):
    T = rig.T

    def simulate(t, u):
        nz, _ = noise(rig.sim(name).exo_names, len(u), seed, cfg=rig.cfg)
        exo = {("F_d" if "F_d" in rig.sim(name).exo_names else "xr_dot"): u, "d": disturbance(t), **nz}
        log = rig.run(name, exo, len(u), ctrl_params=params, plant_params=plant, columns=columns)
        return {c: log[c] for c in columns}
    return signals.frequency_sweep(simulate, freqs, T, amp, settle_periods=s["settle_periods"],
                                   measure_periods=s["measure_periods"], min_settle=s["min_settle"],
                                   min_measure=s["min_measure"])


def point(cfg: config_mod.Config, delay: float, valve_wn: float, quick: bool = False) -> dict:
    """Everything measured on one rig of the grid (a task: plain data in, JSON out)."""
    rig = _rig(cfg)
    T = rig.T
    plant = {"delay": float(delay), "valve_wn": float(valve_wn), "valve_lag": 1.0}
    fl = force_loop.settings(quick)
    best = pd_search.search(rig.cfg, fl["kp"], fl["kd"], tau_d=0.0, duration=fl["search_duration"],
                            measure=fl["search_measure"], noise_seed=11, plant_params=plant, rig=rig)
    pd_p = {"kp": best.kp, "kd": best.kd, "tau_d": best.tau_d}
    f = fl["freqs"]
    arc = _sweep(rig, "arc", {}, plant, f, force_loop.AMPLITUDE, fl, ("F_m",), 7).gain["F_m"]
    pd = _sweep(rig, pd_search.NAME, pd_p, plant, f, force_loop.AMPLITUDE, fl, ("F_m",), 7).gain["F_m"]
    ideal = np.abs(1 / (1 + 1j * f / rig.cfg["mainloop"]["f_ideal"]))
    notch = float(f[np.argmin(np.where(f < 3, arc, np.inf))])
    allowed = (notch / math.sqrt(2), notch * math.sqrt(2)) if 0.7 <= notch <= 1.5 else None
    pd_cmd = metrics.within_db(f, pd, np.ones_like(f))
    out = {"delay_s": delay, "valve_wn_Hz": valve_wn, "pd_kp": best.kp, "pd_kd": best.kd, "pd_cost_N": best.cost,
           "freq_Hz": f.tolist(), "gain_ARC": arc.tolist(), "gain_PD": pd.tolist(),
           "arc_upper_3dB_Hz": metrics.upper_3db(f, arc),
           "arc_within_3dB_of_ideal_coverage": claims._coverage(metrics.within_db(f, arc, ideal), 0.1, 10.0, allowed),
           "pd_within_3dB_of_command": pd_cmd,
           "pd_coverage_below_0.5Hz": claims._coverage(pd_cmd, 0.1, 0.5),
           "pd_coverage_3_5Hz": claims._coverage(pd_cmd, 3.0, 5.0),
           "pd_coverage_5.5_10Hz": claims._coverage(pd_cmd, 5.5, 10.0)}

    cs = complete_system.settings(quick)
    fc = cs["freqs"]
    pas = np.abs(baselines.passive(rig.cfg).frequency_response(fc)["acc_c"])
    for lab, name, params in (("LQ-ARC", "lq_arc", {}), ("LQ-PD", "lq_pd", pd_p)):
        g = _sweep(rig, name, params, plant, fc, complete_system.ROAD_AMPLITUDE, cs, ("acc_c",), 21).gain["acc_c"]
        out[f"acc_c_{lab}"] = g.tolist()
        out[f"{lab}_acc_c_below_passive_2_10Hz"] = claims._coverage(metrics.below(fc, g, pas), 2.0, 10.0)
    out["freq_complete_Hz"] = fc.tolist()

    # C8: the printed law with its estimate frozen; C9: A.2's ARC against LQ-MARC
    dur = 4.0 if quick else RUN_S
    n = int(round(dur / T))
    road = exogenous.paper_road_velocity(dur, T, seed=9)
    exo = {"xr_dot": road, "d": disturbance(np.arange(n) * T)}
    th1 = rig.cfg["rig"]["beta"] / rig.cfg["actuator"]["beta"]
    x_max, F_max = rig.cfg["actuator"]["x_sp_max"], rig.cfg["limits"]["F_max"]
    cols = ("theta_hat", "x_sp", "z1", "F_m", "fault")

    def run(name, params):
        nz, _ = noise(rig.sim(name).exo_names, n, 9 + estimation.NOISE_SEED_OFFSET, cfg=rig.cfg)
        log = rig.run(name, exo | nz, n, ctrl_params=params, plant_params=plant, columns=cols)
        h = metrics.health(log["z1"], log["F_m"], log["x_sp"], T, x_max, F_max, log["fault"])
        return h, metrics.rms(log["x_sp"])

    printed = estimation.arc_a2_params(rig.cfg, 1.0) | {"kappa": estimation.CAP_OFF, "adapt": 0.0}
    out["c8_frozen"] = {}
    for r in C8_FROZEN:
        h, _ = run("lq_arc", printed | {"theta_hat0": r * th1})
        out["c8_frozen"][f"{r:g}"] = {"healthy": h["healthy"], "onset_s": h["onset_s"],
                                      "rms_z1_over_rms_F_m": h["rms_z1_over_rms_F_m"],
                                      "saturated_fraction": h["saturated_fraction"],
                                      "unhealthy_because": h["unhealthy_because"]}
    ha, xa = run("lq_arc", estimation.arc_a2_params(rig.cfg, 2.0 * th1))
    hm, xm = run("lq_marc", {"theta_hat0": 0.5 * th1})
    out["c9"] = {"spool_rms_ratio_ARC_over_MARC": xa / xm, "ARC_healthy": ha["healthy"], "MARC_healthy": hm["healthy"]}
    return out


def run_grid(cfg=None, scheduler: str = "serial", quick: bool = False, progress=print) -> dict:
    from ..study import engine
    cfg = structure(cfg or config_mod.load())
    points = GRID[:3] if quick else GRID
    progress(f"{len(points)} rigs (delay, valve_wn) on {scheduler}")
    res = []
    with engine.executor_for(scheduler) as ex:       # None: serial, here
        futures = [ex.submit(point, cfg, d, w, quick) for d, w in points] if ex is not None else None
        for k, (d, w) in enumerate(points):
            res.append(futures[k].result() if futures else point(cfg, d, w, quick))
            progress(f"  delay {1e3 * d:g} ms, valve {w:g} Hz: done")
    return {"grid": res, "quick": quick, "scheduler": scheduler,
            "paper_pd_limits": "PD good only below 0.5 Hz and between 3 and 5 Hz; ARC bandwidth about 8 Hz"}


def _fmt(x, f=".2f"):
    return "n/a" if x is None else format(x, f)


def table(res: dict) -> str:
    """The map: one row per rig."""
    lines = ["| delay (ms) | valve | ARC upper -3 dB (Hz) | ARC within 3 dB of ideal (0.1-10 Hz, notch left out) | "
             "PD (searched) within 3 dB of the command | PD <0.5 Hz / 3-5 Hz / 5.5-10 Hz | paper's PD limits? | "
             "LQ-PD x_c'' below passive 2-10 Hz | LQ-ARC same | C8: printed law frozen at 2 / 1 / 0.66 / 0.1 theta_1 healthy | "
             "C9: spool RMS ARC / MARC (both healthy) |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in res["grid"]:
        pd_like = (p["pd_coverage_below_0.5Hz"] >= 0.8 and p["pd_coverage_3_5Hz"] >= 0.8
                   and p["pd_coverage_5.5_10Hz"] < 0.2)
        arc_ok = p["arc_upper_3dB_Hz"] is not None and 6 <= p["arc_upper_3dB_Hz"] <= 12
        c8 = " / ".join("yes" if v["healthy"] else
                        f"no (onset {v['onset_s']:g} s)" if v["onset_s"] is not None else
                        f"no (spool at its limit {100 * v['saturated_fraction']:.0f} %)" for v in p["c8_frozen"].values())
        c9 = p["c9"]
        valve = "first order" if not p["valve_wn_Hz"] else f"{p['valve_wn_Hz']:g} Hz"
        lines.append(
            f"| {1e3 * p['delay_s']:g} | {valve} | "
            f"{_fmt(p['arc_upper_3dB_Hz'])} | {100 * p['arc_within_3dB_of_ideal_coverage']:.0f} % | "
            f"{metrics.fmt_bands([tuple(b) for b in p['pd_within_3dB_of_command']])} | "
            f"{100 * p['pd_coverage_below_0.5Hz']:.0f} / {100 * p['pd_coverage_3_5Hz']:.0f} / "
            f"{100 * p['pd_coverage_5.5_10Hz']:.0f} % | {'yes' if pd_like and arc_ok else 'no'} | "
            f"{100 * p['LQ-PD_acc_c_below_passive_2_10Hz']:.0f} % | {100 * p['LQ-ARC_acc_c_below_passive_2_10Hz']:.0f} % | "
            f"{c8} | {c9['spool_rms_ratio_ARC_over_MARC']:.2f} ({'yes' if c9['ARC_healthy'] and c9['MARC_healthy'] else 'no'}) |")
    return "\n".join(lines)


def figure(path: Path, res: dict) -> Path | None:
    try:
        from matplotlib.figure import Figure
    except ModuleNotFoundError:
        return None
    fig = Figure(figsize=(10, 4))
    ax1, ax2 = fig.subplots(1, 2)
    for p in res["grid"]:
        lab = f"{1e3 * p['delay_s']:g} ms, " + ("1st order" if not p["valve_wn_Hz"] else f"{p['valve_wn_Hz']:g} Hz")
        ax1.semilogx(p["freq_Hz"], 20 * np.log10(p["gain_ARC"]), lw=0.8, label=lab)
        ax2.semilogx(p["freq_Hz"], 20 * np.log10(p["gain_PD"]), lw=0.8, label=lab)
    for ax, t in ((ax1, "ARC (A.1)"), (ax2, "PD, searched on each rig")):
        ax.axhline(-3, color="0.5", lw=0.5)
        ax.set_title(f"{t}: F_m / F_d", fontsize=9)
        ax.set_xlabel("Hz")
        ax.set_ylim(-20, 10)
    ax1.set_ylabel("dB")
    ax2.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m codegen.experiments.rig_features", description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="rig-features")
    ap.add_argument("--scheduler", default="serial")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--readme", default=None)
    ap.add_argument("--from-json", default=None, help="render the table and figure of a recorded run's "
                    "rig_features.json instead of running the grid")
    a = ap.parse_args(argv)
    from .. import readme
    if a.readme:
        readme.check(Path(a.readme), "rig-features")
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if a.from_json:
        res = json.loads(Path(a.from_json).read_text(encoding="utf-8"))
    else:
        res = run_grid(scheduler=a.scheduler, quick=a.quick, progress=lambda s: print(s, file=sys.stderr))
        res = json.loads(json.dumps(res, default=float))
    (out / "rig_features.json").write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    t = table(res)
    fig = figure(out / "rig_features.png", res)
    (out / "RIG_FEATURES.md").write_text("# The paper's comparisons on rigs with a delay and a second-order valve\n\n"
                                         "Written by `python -m codegen.experiments.rig_features`.\n\n" + t + "\n"
                                         + (f"\n![ARC and PD force loops]({fig.name})\n" if fig else ""), encoding="utf-8")
    print(t)
    if a.readme:
        readme.replace_section(Path(a.readme), "rig-features", t)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
