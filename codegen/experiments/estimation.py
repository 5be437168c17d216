"""Experiment 3, Section 4.3 (Figures 11-12): estimation of theta_1 = beta / beta_nom.

C7: LQ-MARC from theta_hat(t0) = 0.5 theta_1 (Appendix A.2, the identifier of
docs/identifier.md) on the paper's road with sensor noise, the default rig (valve lag,
friction), over several road and noise seeds, with one force sensor (lq_marc,
lqg_marc) and two (lq_marc_pf, lqg_marc_pf); the two-sensor force loop alone (marc_pf,
F_d the LQ-ideal force on the same road) as an extra run; sensitivity to the identifier's valve time constant, the noise
level and theta_1 on the first seed.

C8: LQ-ARC with adaptation from 2 theta_1, run as the paper printed it: Eq. (9)
without our sampled-data cap kappa (a configuration of the generated lq_arc:
kappa = 1e12) and the adaptation slowed (gamma_1 = C8_GAMMA_1) so that theta_hat falls
from 2 theta_1 to its lower bound in about 40 s on the default seed (with A.2's
gamma_1 = 0.05 on the normalised theta it is there within a second, bound to bound);
the same with the cap on; onset of instability per seed.  Also A.2's ARC as
configured (gamma_1 = 0.05, cap on), for C9 (spool RMS ARC / MARC).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import exogenous
from ..exogenous import disturbance, noise
from ..mainloop import baselines
from ..models import arc
from . import metrics, plots
from .complete_system import lq_gain
from .rig import Rig

WINDOW = metrics.WINDOW_S     # s, for the windowed indices (and the health rule's onset)
N_SEEDS = 5         # seeds for C7 and C8 (seed, seed + 1, ...)
C8_GAMMA_1 = 2.0e-7     # Eq. (9) rate for C8: theta_hat from 2 theta_1 to the bound in ~40 s
CAP_OFF = 1e12          # kappa: the sampled-data cap disabled (the paper's law)
NOISE_SEED_OFFSET = 22  # noise seed = road seed + 22 (31 for the default road seed 9)
TAU_ID_MS = (3.5, 4.0, 5.2, 5.7)


def arc_a2_params(cfg, theta_hat0: float) -> dict:
    m = cfg["marc"]
    # A.2's values of the parameters the ARC law shares with MARC, on the ARC block
    p = {k: float(m[k]) for k in arc.LAW_KEYS}
    p |= {"adapt": 1.0, "theta_hat0": theta_hat0, "Pi_1": arc.pi_1(m)}
    return p


def windows(x: np.ndarray, n: int) -> np.ndarray:
    k = len(x) // n
    return np.asarray(x[:k * n], float).reshape(k, n)


def instability(log: dict, T: float, x_max: float, F_max: float) -> dict:
    """Windowed tracking error and spool saturation, and the onset of lost stability
    (metrics.HealthMeter: the one rule, see metrics.HEALTH_RULE)."""
    meter = metrics.HealthMeter(T, x_max, F_max)
    meter.add(log["z1"], log["F_m"], log["x_sp"], log["fault"])
    n = meter.n_w
    z = windows(log["z1"], n)
    rms_z = np.sqrt(np.mean(z ** 2, axis=1))
    sat = np.asarray(meter.w_sat[:len(z)], float) / n
    bad = meter.bad_windows()
    first = int(np.argmax(bad)) if bad.any() else None
    on_s = meter.onset_s()
    onset = None if on_s is None else int(round(on_s / WINDOW))
    return {"lost_stability_at_s": on_s,
            "first_bad_window_s": None if first is None else first * WINDOW,
            "bad_fraction_after_first": None if first is None else float(np.mean(bad[first:])),
            "bad_fraction_after_onset": None if onset is None else float(np.mean(bad[onset:])),
            "saturated_fraction_after_onset": None if onset is None else float(np.mean(sat[onset:])),
            "window_s": WINDOW, "rms_z1_windows": rms_z.tolist(), "saturated_windows": sat.tolist(),
            "health": meter.result()}


def first_time(x: np.ndarray, cond, T: float):
    idx = np.flatnonzero(cond(x))
    return None if idx.size == 0 else float(idx[0] * T)


def _summary(log, params, pp, theta_1, k_f, cfg, T, used) -> dict:
    th = log["theta_hat"]
    n = len(th)
    lo = params.get("theta_1m", cfg["marc"]["theta_1m"])
    r = {"params": {k: float(v) for k, v in params.items()}, "plant": pp, "theta_1": theta_1,
         "theta_hat_end": float(th[-1]), "theta_ratio": float(th[-1] / theta_1),
         "theta_hat_end_over_theta_1": float(th[-1] / theta_1),
         "theta_ratio_mean_last_10pct": float(np.mean(th[-max(1, n // 10):]) / theta_1),
         "rms_x_sp_m": metrics.rms(log["x_sp"]), "peak_x_sp_m": float(np.max(np.abs(log["x_sp"]))),
         "rms_z1_N": metrics.rms(log["z1"]),
         "time_theta_hat_at_lower_bound_s": first_time(th, lambda x: x <= lo * 1.001, T),
         "noise_std": used}
    if "k_f_hat" in log:
        r |= {"k_f_hat_end": float(log["k_f_hat"][-1]), "k_f_true": k_f,
              "k_f_ratio": float(log["k_f_hat"][-1] / k_f) if k_f else None,
              "identifier_faults": int(np.sum(log["fault_id"] != 0))}
    r |= instability(log, T, cfg["actuator"]["x_sp_max"], cfg["limits"]["F_max"])
    r["healthy"] = r["health"]["healthy"]
    on = r["lost_stability_at_s"]
    r["theta_ratio_at_onset"] = None if on is None else float(th[min(n - 1, int(round(on / T)))] / theta_1)
    return r


FIGURE_COLUMNS = ("theta_hat", "k_f_hat", "x_sp", "z1")
SUMMARY_COLUMNS = ("F_m", "fault", "fault_id")     # with the figures' ones, what _summary reads


def run(rig: Rig, out: Path, quick: bool, progress=print, seed: int = 9) -> dict:
    cfg, T = rig.cfg, rig.T
    dur = 4.0 if quick else 60.0
    n = int(round(dur / T))
    t = np.arange(n) * T
    theta_1 = cfg["rig"]["beta"] / cfg["actuator"]["beta"]
    k_f = float(cfg["rig"]["k_f"])
    seeds = [seed] if quick else [seed + i for i in range(N_SEEDS)]
    lq_ideal = baselines.lq_ideal(cfg, lq_gain(cfg))
    base_plant = {"valve_lag": 1.0 if cfg["rig"]["valve_lag"] else 0.0, "k_f": k_f,
                  "beta": float(cfg["rig"]["beta"])}
    roads = {}
    d = disturbance(t)      # the same on every road

    def exo_for(s):
        if s not in roads:
            for k in [k for k in roads if k != seed]:     # the first seed's is used again
                del roads[k]
            road = exogenous.paper_road_velocity(dur, T, seed=s)
            roads[s] = {"xr_dot": road, "d": d, "F_d": lq_ideal.simulate(road, T)["F"]}
        return roads[s]

    drawn = {}      # the last noise drawn: runs of the same draw are run one after the other

    def noise_for(name, s, noise_scale):
        key = (tuple(rig.sim(name).exo_names), s, noise_scale)
        if key not in drawn:
            drawn.clear()
            drawn[key] = noise(rig.sim(name).exo_names, n, s + NOISE_SEED_OFFSET, noise_scale, cfg=rig.cfg)
        return drawn[key]

    step = max(1, int(round(0.01 / T)))     # the figures' samples: every 10 ms

    def one(name, s, params, plant=None, noise_scale=1.0, th1=theta_1, figure=False, x_sp=False):
        nz, used = noise_for(name, s, noise_scale)
        pp = base_plant | (plant or {})
        log = rig.run(name, exo_for(s) | nz, n, ctrl_params=params, plant_params=pp, reuse=True,
                      columns=FIGURE_COLUMNS + SUMMARY_COLUMNS)
        # the figures' samples copied out (figure runs only; x_sp: all of it, for C9 before
        # the onset): the log's buffer is the next run's
        kept = {k: log[k][::step].copy() for k in FIGURE_COLUMNS if k in log} if figure else None
        if x_sp:
            kept["x_sp_all"] = log["x_sp"].copy()
        return kept, _summary(log, params, pp, th1, pp["k_f"], cfg, T,
                              {k: (v * noise_scale if v else v) for k, v in used.items()})

    marc_p = {"theta_hat0": 0.5 * theta_1}
    c8_p = arc_a2_params(cfg, 2.0 * theta_1) | {"gamma_1": C8_GAMMA_1, "kappa": CAP_OFF}
    per_seed = {"LQ-MARC": ("lq_marc", marc_p), "LQG-MARC": ("lqg_marc", marc_p),
                "LQ-MARC two sensors": ("lq_marc_pf", marc_p), "LQG-MARC two sensors": ("lqg_marc_pf", marc_p),
                "LQ-ARC printed law (cap off)": ("lq_arc", c8_p),
                "LQ-ARC same, cap on": ("lq_arc", c8_p | {"kappa": float(cfg["marc"]["kappa"])})}
    if quick:
        per_seed = {k: v for k, v in per_seed.items() if k in ("LQ-MARC", "LQ-ARC printed law (cap off)")}
    # sensitivity and the paper's A.2 ARC, on the first seed
    extra = {"LQ-ARC A.2 (gamma_1 = 0.05, cap on)": ("lq_arc", arc_a2_params(cfg, 2.0 * theta_1), {}, 1.0, theta_1)}
    if not quick:
        for ms in TAU_ID_MS:
            extra[f"LQ-MARC tau_id = {ms:g} ms"] = ("lq_marc", marc_p | {"tau": ms * 1e-3}, {}, 1.0, theta_1)
        extra["LQ-MARC noise x3"] = ("lq_marc", marc_p, {}, 3.0, theta_1)
        extra["LQ-MARC no valve lag (tau_id -> 0)"] = ("lq_marc", marc_p | {"tau": 1e-9}, {"valve_lag": 0.0},
                                                       1.0, theta_1)
        for th in (0.7, 1.3):
            extra[f"LQ-MARC theta_1 = {th:g}"] = ("lq_marc", {"theta_hat0": 0.5 * th},
                                                  {"beta": th * float(cfg["actuator"]["beta"])}, 1.0, th)
        # control: the same softer rig with the estimates frozen at the truth (is a loss
        # of stability the identifier's or the rig's, with the assumed 1 mm stroke?)
        extra["LQ-MARC theta_1 = 0.7, frozen at the truth"] = (
            "lq_marc", {"theta_hat0": 0.7, "k_f_hat0": k_f, "adapt": 0.0},
            {"beta": 0.7 * float(cfg["actuator"]["beta"])}, 1.0, 0.7)
        extra["LQ-MARC from 1.8 theta_1"] = ("lq_marc", {"theta_hat0": 1.8 * theta_1}, {}, 1.0, theta_1)
        extra["MARC two sensors, force loop alone"] = ("marc_pf", marc_p, {}, 1.0, theta_1)
    # Every run starts from the configured defaults and depends only on its own road,
    # noise and parameters, so the order of the runs changes nothing: they are run
    # seed by seed and, within a seed, grouped by noise draw (each road and noise
    # drawn once); the results are stored in the order of the lists above.
    tasks = [(("seed", label), name, s, params, None, 1.0, theta_1)
             for s in seeds for label, (name, params) in per_seed.items()]
    tasks += [(("extra", label), name, seed, params, plant, ns, th1)
              for label, (name, params, plant, ns, th1) in extra.items()]
    draws, keys = {}, []
    for _, name, s, _, _, ns, _ in tasks:     # (seed, first appearance of the draw)
        keys.append((seeds.index(s), draws.setdefault((tuple(rig.sim(name).exo_names), s, ns), len(draws))))
    order = sorted(range(len(tasks)), key=keys.__getitem__)
    logs, seeds_res = {}, {k: dict.fromkeys(seeds) for k in per_seed}
    runs = dict.fromkeys(extra)
    for i in order:
        (kind, label), name, s, params, plant, ns, th1 = tasks[i]
        progress(f"  seed {s}: {label} ({name}), {dur:g} s" if kind == "seed" else f"  {label} ({name}), {dur:g} s")
        figure = s == seed if kind == "seed" else label.startswith("LQ-ARC A.2")
        log, r = one(name, s, params, plant, ns, th1, figure,
                     x_sp=figure and label in ("LQ-MARC", "LQ-ARC printed law (cap off)"))
        if figure:
            logs[label] = log
        if kind == "seed":
            seeds_res[label][s] = r
        else:
            runs[label] = r

    def stats(label, key):
        v = [seeds_res[label][s][key] for s in seeds]
        return {"per_seed": dict(zip(map(str, seeds), v)),
                "min": None if None in v else float(min(v)), "max": None if None in v else float(max(v))}

    c7 = {lab: {"theta_ratio": stats(lab, "theta_ratio"), "k_f_ratio": stats(lab, "k_f_ratio"),
                "all_within_5pct": all(abs(seeds_res[lab][s]["theta_ratio"] - 1) <= 0.05
                                       and abs(seeds_res[lab][s]["k_f_ratio"] - 1) <= 0.05 for s in seeds),
                "unhealthy_seeds": [s for s in seeds if not seeds_res[lab][s]["healthy"]]}
          for lab in ("LQ-MARC", "LQG-MARC", "LQ-MARC two sensors", "LQG-MARC two sensors")
          if lab in seeds_res}
    c8 = {lab: {"onset_s": stats(lab, "lost_stability_at_s"),
                "theta_hat_at_lower_bound_s": stats(lab, "time_theta_hat_at_lower_bound_s"),
                "first_bad_window_s": stats(lab, "first_bad_window_s"),
                "theta_ratio_at_onset": stats(lab, "theta_ratio_at_onset"),
                "unstable_seeds": sum(seeds_res[lab][s]["lost_stability_at_s"] is not None for s in seeds),
                "healthy_seeds": sum(bool(seeds_res[lab][s]["healthy"]) for s in seeds)}
          for lab in ("LQ-ARC printed law (cap off)", "LQ-ARC same, cap on", "LQ-MARC") if lab in seeds_res}

    # figures
    ts = t[::step]
    m = cfg["marc"]
    bounds = {"truth": 1.0, "theta_1m": m["theta_1m"] / theta_1, "theta_1M": m["theta_1M"] / theta_1}
    c = logs["LQ-MARC"]
    th_curves = {"LQ-MARC": c["theta_hat"] / theta_1}
    kf_curves = {"LQ-MARC": c["k_f_hat"]}
    if "LQ-MARC two sensors" in logs:
        th_curves["LQ-MARC two sensors"] = logs["LQ-MARC two sensors"]["theta_hat"] / theta_1
        kf_curves["LQ-MARC two sensors"] = logs["LQ-MARC two sensors"]["k_f_hat"]
    x_lim = 1e3 * cfg["actuator"]["x_sp_max"]
    figs = [plots.histories(out / "fig11_marc_estimates.png", ts, {
        "theta_hat / theta_1": th_curves, "k_f_hat (N s/m)": kf_curves,
        "x_sp (mm)": {"LQ-MARC": 1e3 * c["x_sp"]}},
        f"MARC from theta_hat(t0) = 0.5 theta_1, default rig, seed {seed} (Figure 11)",
        lines={"theta_hat / theta_1": bounds,
               "k_f_hat (N s/m)": {"true k_f": k_f, "k_f_M": m["k_f_M"]},
               "x_sp (mm)": {"+limit": x_lim, "-limit": -x_lim}})]
    a_off = logs["LQ-ARC printed law (cap off)"]
    a_lab = [k for k in ("LQ-ARC same, cap on", "LQ-ARC printed law (cap off)") if k in logs]
    onset = seeds_res["LQ-ARC printed law (cap off)"][seed]["lost_stability_at_s"]
    figs.append(plots.histories(out / "fig12_arc_estimates.png", ts, {
        "theta_hat / theta_1": {k: logs[k]["theta_hat"] / theta_1 for k in a_lab},
        "x_sp (mm), cap off": {"LQ-ARC printed law": 1e3 * a_off["x_sp"]},
        "z1 (N)": {k: logs[k]["z1"] for k in a_lab}},
        f"LQ-ARC from 2 theta_1, Eq. (9) with gamma_1 = {C8_GAMMA_1:g}, seed {seed} (Figure 12)",
        lines={"theta_hat / theta_1": bounds, "x_sp (mm), cap off": {"+limit": x_lim, "-limit": -x_lim}},
        marks={"instability onset (cap off)": onset}))
    mr, ar = seeds_res["LQ-MARC"][seed], runs["LQ-ARC A.2 (gamma_1 = 0.05, cap on)"]
    # C9 for the printed law: its spool effort over MARC's before it loses stability
    on_s = seeds_res["LQ-ARC printed law (cap off)"][seed]["lost_stability_at_s"]
    k_on = n if on_s is None else max(1, int(round(on_s / T)))
    pre = metrics.rms(a_off["x_sp_all"][:k_on]) / metrics.rms(c["x_sp_all"][:k_on])
    return {"mode": "main loop + force loop on the rig (lq_marc, lqg_marc, lq_marc_pf, lqg_marc_pf, lq_arc); "
                    "marc_pf alone with F_d the LQ-ideal force on the same road",
            "duration_s": dur, "theta_1": theta_1, "k_f": k_f, "seed": seed, "seeds": seeds,
            "noise_seed_offset": NOISE_SEED_OFFSET, "c8_gamma_1": C8_GAMMA_1, "cap_off_kappa": CAP_OFF,
            "health_rule": metrics.HEALTH_RULE,
            "road": {"kind": "white noise through a first-order 10 Hz low-pass, as x_r'",
                     "level_1_10Hz_m2_s2_per_Hz": exogenous.iso8608_velocity_psd("C", 20.0),
                     "rms_xr_dot": metrics.rms(roads[seed]["xr_dot"])},
            "per_seed": {k: {str(s): v for s, v in d.items()} for k, d in seeds_res.items()},
            "runs": runs, "c7": c7, "c8": c8,
            "spool_rms_ratio_ARC_over_MARC": ar["rms_x_sp_m"] / mr["rms_x_sp_m"],
            "c9_healthy": {"ARC": ar["healthy"], "MARC": mr["healthy"]},
            "rms_z1_ARC_MARC_N": [ar["rms_z1_N"], mr["rms_z1_N"]],
            "spool_rms_ratio_printed_ARC_over_MARC_before_onset": pre,
            "before_onset_s": k_on * T,
            "figures": [p.name for p in figs]}
