"""Experiment 1, Section 4.1 (Figures 6-8): force tracking of sinusoidal commands.

The rig: Table I with valve lag, friction k_f, the configured true bulk modulus,
the disturbance of exogenous.DISTURBANCE and sensor noise on F and v_rel; road at rest.
ARC with Appendix A.1 (adaptation off, theta_hat = 1.1 theta_1), the PD force loop
with brute-force gains, and the ideal 10 Hz first-order response.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .. import linear
from ..exogenous import DISTURBANCE, disturbance, noise
from . import metrics, pd_search, plots, signals
from .rig import Rig

AMPLITUDE = 300.0     # N; 1000 N saturates the 1 mm spool at the 1.3 Hz body mode
TIME_PLOT_FREQS = (5.0, 10.0)


def settings(quick: bool) -> dict:
    if quick:
        return dict(freqs=signals.sweep_frequencies(0.5, 20, 4, TIME_PLOT_FREQS),
                    kp=np.geomspace(1e-7, 3e-6, 4), kd=np.array([0.0, 1e-10]),
                    search_duration=2.0, search_measure=1.0,
                    settle_periods=2, measure_periods=2, min_settle=0.3, min_measure=0.2)
    return dict(freqs=signals.sweep_frequencies(0.1, 20, 22, TIME_PLOT_FREQS),
                kp=np.geomspace(3e-8, 1e-5, 11), kd=np.concatenate([[0.0], np.geomspace(1e-11, 1e-8, 7)]),
                search_duration=6.0, search_measure=4.0,
                settle_periods=3, measure_periods=4, min_settle=1.5, min_measure=0.5)


def run(rig: Rig, out: Path, quick: bool, progress=print, executor=None) -> dict:
    """executor: runs the PD gain searches' cells (study.engine.executor_for); None: serial."""
    s = settings(quick)
    T = rig.T
    x_max = rig.cfg["actuator"]["x_sp_max"]
    f_ideal = rig.cfg["mainloop"]["f_ideal"]

    drawn = {}      # a search runs every grid point on the same noise: drawn once

    def exo_for(name, F_d, seed, scale=1.0):
        n = len(F_d)
        key = (name, n, seed, scale)
        if key not in drawn:
            nz, used = noise(rig.sim(name).exo_names, n, seed, scale, cfg=rig.cfg)
            drawn.clear()
            drawn[key] = {"d": disturbance(np.arange(n) * T), **nz}, used
        exo, used = drawn[key]
        return {"F_d": F_d, **exo}, used

    # --- PD gain search ---
    progress("  PD gain search: "
             f"{len(s['kp'])} x {len(s['kd'])} grid")

    best = pd_search.search(rig.cfg, s["kp"], s["kd"], tau_d=0.0, duration=s["search_duration"],
                           measure=s["search_measure"], noise_seed=11, executor=executor, rig=rig)
    progress(f"  PD: kp = {best.kp:.3g} m/N, kd = {best.kd:.3g} m s/N (cost {best.cost:.3g} N)")
    pd_params = {"kp": best.kp, "kd": best.kd, "tau_d": best.tau_d}

    # --- sweeps ---
    sweeps, sat = {}, {}
    noise_used = {}
    for name, params in (("arc", {}), (pd_search.NAME, pd_params)):
        sat[name] = []

        def simulate(t, u, name=name, params=params):
            exo, used = exo_for(name, u, 7)
            noise_used.update(used)
            log = rig.run(name, exo, len(u), ctrl_params=params, columns=("F_m", "F_df", "x_sp"))
            sat[name].append(float(np.mean(np.abs(log["x_sp"]) >= 0.999 * x_max)))
            return {"F_m": log["F_m"], "F_df": log["F_df"], "x_sp": log["x_sp"]}

        progress(f"  sweep {name}: {len(s['freqs'])} frequencies")
        sweeps[name] = signals.frequency_sweep(
            simulate, s["freqs"], T, AMPLITUDE, settle_periods=s["settle_periods"],
            measure_periods=s["measure_periods"], min_settle=s["min_settle"],
            min_measure=s["min_measure"], keep=TIME_PLOT_FREQS)
    f = s["freqs"]
    ideal = linear.first_order(f, f_ideal)
    G = {"ARC": sweeps["arc"].gain["F_m"], "PD": sweeps[pd_search.NAME].gain["F_m"], "ideal 10 Hz": np.abs(ideal)}
    P = {"ARC": sweeps["arc"].phase["F_m"], "PD": sweeps[pd_search.NAME].phase["F_m"],
         "ideal 10 Hz": np.degrees(np.angle(ideal))}
    bw = {k: metrics.bandwidth_3db(f, g) for k, g in G.items()}
    bw_upper = {k: metrics.upper_3db(f, g) for k, g in G.items()}
    notch = {k: {"freq_Hz": float(f[np.argmin(G[k][f < 3])]), "gain": float(np.min(G[k][f < 3]))}
             for k in ("ARC", "PD")}
    within = {k: metrics.within_db(f, G[k], np.abs(ideal)) for k in ("ARC", "PD")}
    # within 3 dB of the command itself (0 dB), the paper's "performs well" for PD
    near_unity = {k: metrics.within_db(f, G[k], np.ones_like(f)) for k in ("ARC", "PD")}

    # C2's sensitivity: what would limit a PD on a real rig.  The PD is searched again
    # (same grid and criterion) on a rig with a slower valve, with more sensor
    # noise, and with both, and swept: where is it still within 3 dB of the command?
    pd_limits = {}
    if not quick:
        tau = float(rig.cfg["rig"]["tau"])       # the rig's valve (the PD reads no tau)
        for label, plant, scale in (("valve tau x3", {"tau": 3 * tau}, 1.0), ("sensor noise x10", {}, 10.0),
                                    ("both", {"tau": 3 * tau}, 10.0)):
            progress(f"  PD on a rig with {label}: search and sweep")

            b = pd_search.search(rig.cfg, s["kp"], s["kd"], tau_d=0.0, duration=s["search_duration"],
                                measure=s["search_measure"], noise_seed=11, noise_scale=scale,
                                plant_params=plant, executor=executor, rig=rig)

            def sim_v(t, u, plant=plant, scale=scale, b=b):
                nz, _ = noise(rig.sim(pd_search.NAME).exo_names, len(u), 7, scale, cfg=rig.cfg)
                log = rig.run(pd_search.NAME, {"F_d": u, "d": disturbance(t), **nz}, len(u),
                              ctrl_params={"kp": b.kp, "kd": b.kd, "tau_d": b.tau_d}, plant_params=plant,
                              columns=("F_m",))
                return {"F_m": log["F_m"]}

            sw = signals.frequency_sweep(sim_v, f, T, AMPLITUDE, settle_periods=s["settle_periods"],
                                         measure_periods=s["measure_periods"], min_settle=s["min_settle"],
                                         min_measure=s["min_measure"])
            pd_limits[label] = {"kp": b.kp, "kd": b.kd, "cost_N": b.cost,
                                "within_3dB_of_command": metrics.within_db(f, sw.gain["F_m"], np.ones_like(f)),
                                "upper_3dB_Hz": metrics.upper_3db(f, sw.gain["F_m"])}

    figs = [plots.bode(out / "fig8_force_loop_bode.png", f, G, P,
                       "Force loop F_m / F_d (Figure 8)", ref="ideal 10 Hz")]
    time_plots = {}
    for fq in TIME_PLOT_FREQS:
        recs = {"ARC": sweeps["arc"].records[fq], "PD": sweeps[pd_search.NAME].records[fq]}
        n_show = int(round(min(4 / fq, 1.0) / T))
        fig_name = f"fig{6 if fq == 5 else 7}_force_tracking_{fq:g}Hz.png"
        figs.append(plots.tracking(out / fig_name, recs, n_show, f"Force tracking at {fq:g} Hz"))
        time_plots[f"{fq:g}Hz"] = {
            k: {"rms_error_N": float(np.sqrt(np.mean((r["F_m"][-n_show:] - r["u"][-n_show:]) ** 2))),
                "peak_F_m_N": float(np.max(np.abs(r["F_m"][-n_show:])))}
            for k, r in recs.items()}
    return {
        "amplitude_N": AMPLITUDE,
        "noise_std": noise_used,
        "disturbance_N_per_s": [{"amplitude": a, "freq_Hz": fr} for a, fr in DISTURBANCE],
        "freq_Hz": f.tolist(),
        "gain": {k: v.tolist() for k, v in G.items()},
        "phase_deg": {k: v.tolist() for k, v in P.items()},
        "gain_F_df_arc": sweeps["arc"].gain["F_df"].tolist(),
        "spool_saturated_fraction": sat,
        "bandwidth_3dB_Hz": bw,
        "upper_3dB_Hz": bw_upper,
        "low_frequency_notch": notch,
        "within_3dB_of_ideal": within,
        "within_3dB_of_command": near_unity,
        "pd_search": {"kp": best.kp, "kd": best.kd, "tau_d": best.tau_d, "cost_N": best.cost,
                      "criterion": best.criterion, "grid": best.grid},
        "time_plots": time_plots,
        "pd_limits": pd_limits,
        "figures": [p.name for p in figs],
    }
