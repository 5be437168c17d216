"""Experiment 3, Section 4.3 (Figures 11-12): estimation of theta_1 = beta / beta_nom.

LQ-MARC from theta_hat(t0) = 0.5 theta_1 and LQ-ARC (adaptation on) from
theta_hat(t0) = 2 theta_1, both with Appendix A.2's parameters ([marc]; the ARC
gets the same c1, eps, d_M, bounds and gamma_1), on the paper's road with sensor
noise.  When the toolkit has no lq_marc / lq_arc systems the force loops run alone
with the force command an LQ main loop with an ideal force loop would give on the
same road (linear, computed beforehand): "force command from the road".
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from . import linear, metrics, plots, signals
from .complete_system import lq_gain
from .rig import Rig, disturbance, noise

A2_COMMON = ("c1", "eps11", "eps12", "d_M", "theta_1m", "theta_1M", "gamma_1", "a_f", "pi_delta", "kappa")
WINDOW = 0.25     # s, for the windowed indices


def arc_a2_params(cfg, theta_hat0: float) -> dict:
    m = cfg["marc"]
    p = {k: float(m[k]) for k in A2_COMMON}
    p |= {"adapt": 1.0, "theta_hat0": theta_hat0, "Pi_1": m["theta_1M"] - m["theta_1m"]}
    return p


def windows(x: np.ndarray, n: int) -> np.ndarray:
    k = len(x) // n
    return np.asarray(x[:k * n], float).reshape(k, n)


def instability(log: dict, T: float, x_max: float, F_max: float) -> dict:
    """Windowed tracking error and spool saturation.  A window is 'bad' when the spool
    is saturated more than 20 % of the time, |F_m| exceeds F_max, a measurement
    faults or a value is not finite.  The first bad window alone can be one rough
    patch of road; a loop that has lost stability stays bad, so the fraction of bad
    windows after the first one tells the two apart."""
    n = int(round(WINDOW / T))
    z = windows(log["z1"], n)
    xs = windows(log["x_sp"], n)
    Fm = windows(log["F_m"], n)
    rms_z = np.sqrt(np.mean(z ** 2, axis=1))
    sat = np.mean(np.abs(xs) >= 0.999 * x_max, axis=1)
    bad = (sat > 0.2) | (np.max(np.abs(Fm), axis=1) > F_max) | ~np.all(np.isfinite(Fm), axis=1)
    if "fault" in log:
        bad |= np.any(windows(log["fault"], n) != 0, axis=1)
    first = int(np.argmax(bad)) if bad.any() else None
    return {"lost_stability_at_s": None if first is None else first * WINDOW,
            "bad_fraction_after_first": None if first is None else float(np.mean(bad[first:])),
            "window_s": WINDOW, "rms_z1_windows": rms_z.tolist(), "saturated_windows": sat.tolist()}


def first_time(x: np.ndarray, cond, T: float):
    idx = np.flatnonzero(cond(x))
    return None if idx.size == 0 else float(idx[0] * T)


def run(rig: Rig, out: Path, quick: bool, progress=print) -> dict:
    cfg, T = rig.cfg, rig.T
    dur = 4.0 if quick else 60.0
    n = int(round(dur / T))
    t = np.arange(n) * T
    theta_1 = cfg["rig"]["beta"] / cfg["actuator"]["beta"]
    road = signals.paper_road_velocity(dur, T, seed=9)
    x_max, F_max = cfg["actuator"]["x_sp_max"], cfg["limits"]["F_max"]
    full = rig.has("lq_marc") and rig.has("lq_arc")
    names = {"MARC": "lq_marc", "ARC": "lq_arc"} if full else {"MARC": "marc", "ARC": "arc"}
    exo = {"xr_dot": road, "d": disturbance(t)}
    mode = "LQ main loop (lq_marc, lq_arc) on the rig"
    if not full:
        ideal = linear.lq_ideal(cfg["suspension"], lq_gain(cfg), cfg["mainloop"]["f_ideal"])
        exo["F_d"] = ideal.simulate(road, T)["F"]
        mode = ("force loops alone (no lq_marc / lq_arc in the toolkit): F_d precomputed as the "
                "LQ-ideal force on the same road")
    # Force-loop-only runs (the two-sensor MARC has no main-loop variant) get F_d as the
    # LQ-ideal force on the same road; the LQ loops ignore it.
    exo.setdefault("F_d", linear.lq_ideal(cfg["suspension"], lq_gain(cfg),
                                          cfg["mainloop"]["f_ideal"]).simulate(road, T)["F"])
    marc_p = {"theta_hat0": 0.5 * theta_1}
    runs = {
        "MARC": (names["MARC"], marc_p),
        "ARC": (names["ARC"], arc_a2_params(cfg, 2.0 * theta_1)),
        # the same ARC with a larger lower bound: does the bound make the difference?
        "ARC theta_1m=0.5": (names["ARC"], arc_a2_params(cfg, 2.0 * theta_1) | {
            "theta_1m": 0.5 * theta_1, "Pi_1": cfg["marc"]["theta_1M"] - 0.5 * theta_1}),
        # MARC's m_1 and kappa (not in the paper): what they do
        "MARC m_1=1e12": (names["MARC"], marc_p | {"m_1": 1e12}),
        "MARC kappa=1.5": (names["MARC"], marc_p | {"kappa": 1.5}),
        "ARC kappa=0.25": (names["ARC"], arc_a2_params(cfg, 2.0 * theta_1) | {"kappa": 0.25}),
        # what biases the estimate: the valve lag (unmodelled by Eq. 4), and the units
        # of Appendix A.2's eps (read as N^2/s by default; as kN^2/s they are 1e6 x
        # larger and the robust term, which shrinks the regressor Omega, all but vanishes)
        "MARC no valve lag": (names["MARC"], marc_p),
        "MARC eps in kN^2/s": (names["MARC"], marc_p | {"eps11": 1e6 * cfg["marc"]["eps11"],
                                                         "eps12": 1e6 * cfg["marc"]["eps12"]}),
        "MARC eps in kN^2/s, no valve lag": (names["MARC"], marc_p | {
            "eps11": 1e6 * cfg["marc"]["eps11"], "eps12": 1e6 * cfg["marc"]["eps12"]}),
        # the friction estimate: started at the rig's true k_f and frozen, the theta
        # identifier alone (its regressor zeta is small, so k_f_hat moves slowly)
        "MARC k_f_hat = k_f": (names["MARC"], marc_p | {"k_f_hat0": float(cfg["rig"]["k_f"]),
                                                         "gamma_2": 0.0}),
        "MARC k_f_hat = k_f, no valve lag": (names["MARC"], marc_p | {
            "k_f_hat0": float(cfg["rig"]["k_f"]), "gamma_2": 0.0}),
        # diagnostic: MARC on an ideal rig (no valve lag, no friction), no noise, road x 0.1
        "MARC ideal rig": (names["MARC"], marc_p),
    }
    if rig.has("marc_pf"):
        # two force sensors: the law on the fluid force, e_1 on the load cell, where
        # Eq. (19)-(23) hold as printed (force loop alone, F_d = LQ-ideal force)
        runs |= {"MARC two sensors": ("marc_pf", marc_p),
                 "MARC two sensors, no valve lag": ("marc_pf", marc_p),
                 "MARC two sensors, eps in kN^2/s, no valve lag": ("marc_pf", marc_p | {
                     "eps11": 1e6 * cfg["marc"]["eps11"], "eps12": 1e6 * cfg["marc"]["eps12"]})}
    plant_over = {"MARC no valve lag": {"valve_lag": 0.0},
                  "MARC eps in kN^2/s, no valve lag": {"valve_lag": 0.0},
                  "MARC k_f_hat = k_f, no valve lag": {"valve_lag": 0.0},
                  "MARC two sensors, no valve lag": {"valve_lag": 0.0},
                  "MARC two sensors, eps in kN^2/s, no valve lag": {"valve_lag": 0.0}}
    plant_diag = {"MARC ideal rig": {"valve_lag": 0.0, "k_f": 0.0}}
    if quick:
        runs = {k: v for k, v in runs.items() if k in ("MARC", "ARC")}
    logs, res = {}, {}
    for label, (name, params) in runs.items():
        progress(f"  {label} ({name}), {dur:g} s")
        nz, used = noise(rig.sim(name).exo_names, n, 31)
        e = exo | nz
        pp = {"valve_lag": 1.0 if cfg["rig"]["valve_lag"] else 0.0, "k_f": float(cfg["rig"]["k_f"])}
        pp |= plant_over.get(label, {})
        if label in plant_diag:
            pp |= plant_diag[label]
            e = {k: (0.1 * v if k in ("xr_dot", "F_d") else v) for k, v in exo.items()}
            used = {k: None for k in used}
        log = rig.run(name, e, n, ctrl_params=params, plant_params=pp)
        logs[label] = log
        th = log["theta_hat"]
        lo = params.get("theta_1m", cfg["marc"]["theta_1m"])
        r = {"loop": name, "params": {k: float(v) for k, v in params.items()}, "plant": pp,
             "theta_hat_end": float(th[-1]), "theta_hat_end_over_theta_1": float(th[-1] / theta_1),
             "theta_hat_mean_last_10pct": float(np.mean(th[-n // 10:])),
             "rms_x_sp_m": metrics.rms(log["x_sp"]), "peak_x_sp_m": float(np.max(np.abs(log["x_sp"]))),
             "rms_z1_N": metrics.rms(log["z1"]),
             "time_theta_hat_at_lower_bound_s": first_time(th, lambda x: x <= lo * 1.001, T),
             "noise_std": used}
        if "k_f_hat" in log:
            r["k_f_hat_end"] = float(log["k_f_hat"][-1])
            r["k_f_true"] = float(cfg["rig"]["k_f"])
        if "e1" in log and "Omega" in log:
            m1 = params.get("m_1", cfg["marc"]["m_1"])
            r["fraction_Omega_e1_saturated_by_m_1"] = float(np.mean(np.abs(log["Omega"] * log["e1"]) > m1))
            r["peak_abs_Omega_e1"] = float(np.max(np.abs(log["Omega"] * log["e1"])))
        r |= instability(log, T, x_max, F_max)
        res[label] = r
    # figures
    step = max(1, int(round(0.01 / T)))
    ts = t[::step]
    figs = [plots.histories(out / "fig11_marc_estimates.png", ts, {
        "theta_hat / theta_1": {"LQ-MARC": logs["MARC"]["theta_hat"][::step] / theta_1},
        "k_f_hat (N s/m)": {"LQ-MARC": logs["MARC"]["k_f_hat"][::step],
                            "true k_f": np.full(ts.size, cfg["rig"]["k_f"])},
        "x_sp (mm)": {"LQ-MARC": 1e3 * logs["MARC"]["x_sp"][::step]}},
        "LQ-MARC, theta_hat(t0) = 0.5 theta_1 (Figure 11)"),
        plots.histories(out / "fig12_arc_estimates.png", ts, {
            "theta_hat / theta_1": {k: logs[k]["theta_hat"][::step] / theta_1 for k in logs if k.startswith("ARC")},
            "x_sp (mm)": {k: 1e3 * logs[k]["x_sp"][::step] for k in logs if k.startswith("ARC")},
            "z1 (N)": {k: logs[k]["z1"][::step] for k in logs if k.startswith("ARC")}},
            "LQ-ARC, theta_hat(t0) = 2 theta_1 (Figure 12)")]
    return {"mode": mode, "duration_s": dur, "theta_1": theta_1,
            "road": {"kind": "white noise through a first-order 10 Hz low-pass, as x_r'",
                     "level_1_10Hz_m2_s2_per_Hz": signals.iso8608_velocity_psd("C", 20.0),
                     "rms_xr_dot": metrics.rms(road)},
            "runs": res, "spool_rms_ratio_ARC_over_MARC": res["ARC"]["rms_x_sp_m"] / res["MARC"]["rms_x_sp_m"],
            "figures": [p.name for p in figs]}
