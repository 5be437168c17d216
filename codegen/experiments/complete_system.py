"""Experiment 2, Section 4.2 (Figures 9-10): the complete system on a road.

Gains from the road velocity x_r' to x_c'' and to x_r - x_w (0.5-20 Hz) of the
main-loop + force-loop systems of the toolkit (lq_arc, lqg_arc, lq_pd, lqg_pd,
generated C on the rig), against the passive suspension (35 % damping) and
LQ-ideal (LQ with an ideal 10 Hz force loop), both linear and exact.  Then the
ride / packaging / road-holding indices on an ISO 8608 class C road at 20 m/s.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from ..mainloop import baselines, kalman, lq
from . import metrics, plots, signals
from .. import comfort, exogenous, spec
from ..exogenous import disturbance, noise
from . import pd_search
from .rig import Rig

SYSTEMS = ("lq_arc", "lqg_arc", "lq_pd", "lqg_pd")     # the paper's Figures 9-10
LABEL = {n: spec.get(n).label for n in SYSTEMS}
ROAD_AMPLITUDE = 0.05     # m/s, the prescribed input level of the sweep
ROAD_COLUMNS = ("acc_c", "stroke", "tyre", "x_sp")     # what the indices read
OUTPUTS = {"acc_c": "x_c'' / x_r' (dB, 1/s)", "tyre": "(x_r - x_w) / x_r' (dB, s)"}


def lq_gain(cfg):
    """The gain the generated main loops use ([mainloop] gain: published or computed)."""
    return [float(k) for k in lq.design(cfg)["K"].ravel()]


def settings(quick: bool) -> dict:
    if quick:
        return dict(freqs=signals.sweep_frequencies(0.5, 20, 4, (5.0,)), road_s=2.0,
                    settle_periods=2, measure_periods=2, min_settle=0.5, min_measure=0.2)
    return dict(freqs=signals.sweep_frequencies(0.5, 20, 18, (1.0, 2.0, 5.0, 10.0)), road_s=30.0,
                settle_periods=3, measure_periods=4, min_settle=2.0, min_measure=0.5)


def run(rig: Rig, out: Path, quick: bool, pd_gains: dict, progress=print) -> dict:
    s = settings(quick)
    cfg, T = rig.cfg, rig.T
    f = s["freqs"]
    sus = cfg["suspension"]
    K = lq_gain(cfg)
    pas = baselines.passive(cfg)
    ideal = baselines.lq_ideal(cfg, K)
    # C5's baseline: the LQG observer (the L the generated LQG uses) with the ideal force loop
    lqg_id = baselines.lqg_ideal(cfg, K, kalman.design(cfg)["L"])
    G = {o: {"passive": np.abs(pas.frequency_response(f)[o]),
             "LQ-ideal": np.abs(ideal.frequency_response(f)[o]),
             "LQG-ideal": np.abs(lqg_id.frequency_response(f)[o])} for o in OUTPUTS}
    available = SYSTEMS      # build_model always builds the four
    # the searched PD gains apply to every system whose law is the one searched
    params = {n: (dict(pd_gains) if spec.get(n).law is pd_search.LAW else {}) for n in available}
    x_max = cfg["actuator"]["x_sp_max"]
    sat, noise_used = {}, {}
    for name in available:
        sat[name] = []

        def simulate(t, u, name=name):
            nz, used = noise(rig.sim(name).exo_names, len(u), 21, cfg=rig.cfg)
            noise_used.update(used)
            log = rig.run(name, {"xr_dot": u, "d": disturbance(t), **nz}, len(u),
                          ctrl_params=params[name], columns=("x_sp", *OUTPUTS))
            sat[name].append(float(np.mean(np.abs(log["x_sp"]) >= 0.999 * x_max)))
            return {o: log[o] for o in OUTPUTS}

        progress(f"  sweep {LABEL[name]}: {len(f)} frequencies")
        sw = signals.frequency_sweep(simulate, f, T, ROAD_AMPLITUDE, settle_periods=s["settle_periods"],
                                     measure_periods=s["measure_periods"], min_settle=s["min_settle"],
                                     min_measure=s["min_measure"])
        for o in OUTPUTS:
            G[o][LABEL[name]] = sw.gain[o]

    bands = {}
    for name in available:
        lab = LABEL[name]
        bands[lab] = {o: {"within_3dB_of_LQ_ideal": metrics.within_db(f, G[o][lab], G[o]["LQ-ideal"]),
                          "below_passive": metrics.below(f, G[o][lab], G[o]["passive"])}
                      for o in OUTPUTS}
    bands["LQ-ideal"] = {o: {"below_passive": metrics.below(f, G[o]["LQ-ideal"], G[o]["passive"])}
                         for o in OUTPUTS}
    figs = []
    for fig, names, title in (("fig9_lq_lqg_arc.png", ("LQ-ARC", "LQG-ARC"), "LQ/LQG-ARC (Figure 9)"),
                              ("fig10_lq_lqg_pd.png", ("LQ-PD", "LQG-PD"), "LQ/LQG-PD (Figure 10)")):
        panels = {lab: {k: v for k, v in G[o].items() if k in ("passive", "LQ-ideal") + names}
                  for o, lab in OUTPUTS.items()}
        figs.append(plots.gains_two(out / fig, f, panels, title + " - gains from x_r'"))

    # random road
    progress(f"  ISO 8608 class C road at 20 m/s, {s['road_s']:g} s")
    n = int(round(s["road_s"] / T))
    r = exogenous.iso8608_velocity(s["road_s"], T, "C", 20.0, seed=5)
    t = np.arange(n) * T
    skip = int(round(min(2.0, 0.2 * s["road_s"]) / T))    # start-up transient left out
    idx = {}
    for lab, sysl in (("passive", pas), ("LQ-ideal", ideal)):
        y = sysl.simulate(r, T)
        idx[lab] = metrics.ride_indices(y["acc_c"][skip:], y["stroke"][skip:], y["tyre"][skip:],
                                        sus["k_us"], sus["m_s"], sus["m_us"])
        idx[lab]["rms_acc_c_wk"] = comfort.weighted_rms("Wk", y["acc_c"], T, skip)
    road_sat = {}
    for name in available:
        nz, _ = noise(rig.sim(name).exo_names, n, 22, cfg=rig.cfg)
        log = rig.run(name, {"xr_dot": r, "d": disturbance(t), **nz}, n, ctrl_params=params[name],
                      columns=ROAD_COLUMNS)
        idx[LABEL[name]] = metrics.ride_indices(log["acc_c"][skip:], log["stroke"][skip:], log["tyre"][skip:],
                                                sus["k_us"], sus["m_s"], sus["m_us"])
        idx[LABEL[name]]["rms_acc_c_wk"] = comfort.weighted_rms("Wk", log["acc_c"], T, skip)
        road_sat[LABEL[name]] = float(np.mean(np.abs(log["x_sp"]) >= 0.999 * x_max))
    vs_passive = {k: {m: v[m] / idx["passive"][m] for m in v} for k, v in idx.items()}
    # C4's sensitivity to the assumed spool stroke (not in the paper): LQ-ARC with 2 mm
    x2 = 2.0 * x_max
    progress(f"  LQ-ARC on the same road, spool stroke {1e3 * x2:g} mm")
    nz, _ = noise(rig.sim("lq_arc").exo_names, n, 22, cfg=rig.cfg)
    log = rig.run("lq_arc", {"xr_dot": r, "d": disturbance(t), **nz}, n,
                  ctrl_params=dict(params["lq_arc"]) | {"x_sp_max": x2}, plant_params={"x_sp_max": x2},
                  columns=ROAD_COLUMNS)
    i2 = metrics.ride_indices(log["acc_c"][skip:], log["stroke"][skip:], log["tyre"][skip:],
                              sus["k_us"], sus["m_s"], sus["m_us"])
    i2["rms_acc_c_wk"] = comfort.weighted_rms("Wk", log["acc_c"], T, skip)
    stroke = {"x_sp_max_m": [x_max, x2],
              "rms_acc_c_over_passive": [vs_passive["LQ-ARC"]["rms_acc_c"],
                                         i2["rms_acc_c"] / idx["passive"]["rms_acc_c"]],
              "rms_acc_c_wk_over_passive": [vs_passive["LQ-ARC"]["rms_acc_c_wk"],
                                            i2["rms_acc_c_wk"] / idx["passive"]["rms_acc_c_wk"]],
              "spool_saturated_fraction": [road_sat["LQ-ARC"],
                                           float(np.mean(np.abs(log["x_sp"]) >= 0.999 * x2))]}
    return {
        "available": [LABEL[n] for n in available],
        "K": K,
        "road_amplitude_m_per_s": ROAD_AMPLITUDE,
        "noise_std": noise_used,
        "freq_Hz": f.tolist(),
        "gain": {o: {k: v.tolist() for k, v in G[o].items()} for o in OUTPUTS},
        "bands": bands,
        "spool_saturated_fraction": {LABEL[k]: v for k, v in sat.items()},
        "road": {"kind": "ISO 8608 class C, 20 m/s, white x_r' in 0.22-56.6 Hz",
                 "psd_m2_s2_per_Hz": exogenous.iso8608_velocity_psd("C", 20.0),
                 "duration_s": s["road_s"], "skipped_s": skip * T, "rms_xr_dot": metrics.rms(r),
                 "indices": idx, "vs_passive": vs_passive, "spool_saturated_fraction": road_sat,
                 "lq_arc_stroke_sensitivity": stroke},
        "figures": [p.name for p in figs],
    }
