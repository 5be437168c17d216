"""The Markdown report: each claim of the paper beside the reproduced number."""
from __future__ import annotations

from .metrics import fmt_bands


def _hz(x) -> str:
    return "n/a (not below -3 dB in the swept range)" if x is None else f"{x:.2f} Hz"


def _bands(b) -> str:
    return fmt_bands([tuple(x) for x in b])


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:.0f} %"


def _n(x, fmt=".3g") -> str:
    return "n/a" if x is None else format(x, fmt)


def markdown(r: dict) -> str:
    L = []
    w = L.append
    t = r["timing"]
    w("# Experiments of Section 4, reproduced in simulation on the generated C\n")
    w(f"Command: `marc-codegen experiments{' --quick' if r['quick'] else ''}`. Configuration: {r['config']}; "
      f"sample period {r['sample_period_s'] * 1e3:g} ms. Every run is the generated C through the cffi "
      "binding, in closed loop with the simulated rig (valve lag, friction k_f, the configured true bulk "
      "modulus, a disturbance d(t) with |d| <= 50 N/s, sensor noise).")
    w(f"\nMeasured run time: **{t['total_s']:.1f} s** on {r['machine']['cpus']} CPU(s) "
      f"(compile/load {t['compile_s']:.1f} s, force loop {t['force_loop_s']:.1f} s, complete system "
      f"{t['complete_system_s']:.1f} s, estimation {t['estimation_s']:.1f} s)."
      + (" Quick mode: fewer frequencies, short runs - numbers are indicative only." if r["quick"] else ""))

    f = r["force_loop"]
    bw, up = f["bandwidth_3dB_Hz"], f["upper_3dB_Hz"]
    w("\n## 1. Force loop (Section 4.1, Figures 6-8)\n")
    w(f"Sinusoidal F_d of {f['amplitude_N']:g} N, {len(f['freq_Hz'])} frequencies "
      f"{f['freq_Hz'][0]:g}-{f['freq_Hz'][-1]:g} Hz; road at rest; noise std {f['noise_std']}. "
      f"ARC: Appendix A.1, adaptation off, theta_hat = 1.1 theta_1. PD: x_sp = kp e + kd de/dt "
      f"(backward difference), brute-force gains kp = {f['pd_search']['kp']:.3g} m/N, "
      f"kd = {f['pd_search']['kd']:.3g} m s/N; criterion: {f['pd_search']['criterion']}; grid "
      f"{len(f['pd_search']['grid']['kp'])} kp (log) x {len(f['pd_search']['grid']['kd'])} kd.\n")
    w("| paper | reproduced |\n|---|---|")
    w(f"| ARC bandwidth around 8 Hz | upper -3 dB frequency {_hz(up['ARC'])}; first -3 dB crossing "
      f"{_hz(bw['ARC'])} (a notch of gain {f['low_frequency_notch']['ARC']['gain']:.2f} at "
      f"{f['low_frequency_notch']['ARC']['freq_Hz']:.2f} Hz, the body mode) |")
    w(f"| ARC works quite well up to 10 Hz | within 3 dB of the ideal 10 Hz response: "
      f"{_bands(f['within_3dB_of_ideal']['ARC'])} |")
    w(f"| PD performs well only up to 0.5 Hz and between 3 and 5 Hz | PD within 3 dB of the command: "
      f"{_bands(f['within_3dB_of_command']['PD'])}; of the ideal: {_bands(f['within_3dB_of_ideal']['PD'])}; "
      f"upper -3 dB {_hz(up['PD'])}, first crossing {_hz(bw['PD'])} |")
    w(f"| ideal: 10 Hz first order | -3 dB at {_hz(bw['ideal 10 Hz'])} (analytic) |")
    w(f"| zeros near 1 Hz and 10 Hz (actuator-plant interaction) | dips in abs(F_m/F_d) at the body mode "
      f"and near the wheel mode: see fig8 |")
    tp = f["time_plots"]
    w(f"\nTime plots (fig6, fig7): RMS of F_m - F_d over the plotted window: 5 Hz ARC "
      f"{tp['5Hz']['ARC']['rms_error_N']:.0f} N, PD {tp['5Hz']['PD']['rms_error_N']:.0f} N; 10 Hz ARC "
      f"{tp['10Hz']['ARC']['rms_error_N']:.0f} N, PD {tp['10Hz']['PD']['rms_error_N']:.0f} N "
      "(ARC tracks the 10 Hz-filtered F_df by design, so its error to F_d includes the filter's lag).")

    c = r["complete_system"]
    w("\n## 2. Complete system (Section 4.2, Figures 9-10)\n")
    w(f"Road-velocity sine of {c['road_amplitude_m_per_s']:g} m/s, {len(c['freq_Hz'])} frequencies; "
      f"passive = 35 % body damping, LQ-ideal = LQ (K = {[round(k, 1) for k in c['K']]}) with an "
      f"ideal 10 Hz force loop, both linear and exact. Noise std: {c['noise_std']} "
      "(the paper's R used as per-sample variance; the LQ variants get the true state without noise).\n")
    w("| system | output | within 3 dB of LQ-ideal | below passive |\n|---|---|---|---|")
    for lab in c["available"]:
        for o in ("acc_c", "tyre"):
            b = c["bands"][lab][o]
            w(f"| {lab} | {o} | {_bands(b['within_3dB_of_LQ_ideal'])} | {_bands(b['below_passive'])} |")
    for o in ("acc_c", "tyre"):
        w(f"| LQ-ideal | {o} | - | {_bands(c['bands']['LQ-ideal'][o]['below_passive'])} |")
    w("\nPaper: LQ-ARC within +-3 dB of LQ-ideal except above 10 Hz, better than passive up to 10 Hz "
      "(both outputs); LQG-ARC as good for x_c'', slightly worse tyre deflection at 3-5 Hz; "
      "LQ/LQG-PD very poor at 3-10 Hz, LQ-PD better than passive only up to 2 Hz.\n")
    rd = c["road"]
    w(f"Random road ({rd['kind']}, {rd['duration_s']:g} s, first {rd['skipped_s']:g} s left out, "
      f"RMS x_r' = {rd['rms_xr_dot']:.3f} m/s), ratios to passive:\n")
    w("| system | RMS x_c'' (m/s^2) | RMS travel (mm) | peak travel (mm) | dynamic tyre load ratio | "
      "x_c'' / passive | RMS travel / passive | DTL / passive |\n|---|---|---|---|---|---|---|---|")
    for k, v in rd["indices"].items():
        p = rd["vs_passive"][k]
        w(f"| {k} | {v['rms_acc_c']:.3f} | {1e3 * v['rms_travel']:.2f} | {1e3 * v['peak_travel']:.1f} | "
          f"{v['dtl_ratio']:.3f} | {p['rms_acc_c']:.2f} | {p['rms_travel']:.2f} | {p['dtl_ratio']:.2f} |")
    if rd["spool_saturated_fraction"]:
        w(f"\nSpool at its 1 mm limit on this road (fraction of samples): {rd['spool_saturated_fraction']}.")

    e = r["estimation"]
    w("\n## 3. Parameter estimation (Section 4.3, Figures 11-12)\n")
    w(f"Mode: {e['mode']}. {e['duration_s']:g} s on the paper's road ({e['road']['kind']}, mean PSD over "
      f"1-10 Hz set to {e['road']['level_1_10Hz_m2_s2_per_Hz']:.3g} (m/s)^2/Hz, RMS x_r' = "
      f"{e['road']['rms_xr_dot']:.3f} m/s on seed {e['seed']}), with noise, valve lag and friction "
      f"k_f = {e['k_f']:g} N s/m; theta_1 = {e['theta_1']:g}. Road seeds {e['seeds']} (noise seed = road seed "
      f"+ {e['noise_seed_offset']}). MARC: the identifier of docs/identifier.md; marc_pf with P_1(t0), p_1 = "
      f"{e['pf_covariance']}.\n")
    w("C7, estimates at the end (theta_hat / theta_1, k_f_hat / k_f) per seed:\n")
    labs = list(e["c7"])
    w("| seed | " + " | ".join(f"{k} theta_ratio | {k} k_f_ratio" for k in labs) + " |")
    w("|---|" + "---|---|" * len(labs))
    for sd in e["seeds"]:
        w(f"| {sd} | " + " | ".join(f"{e['per_seed'][k][str(sd)]['theta_ratio']:.3f} | "
                                    f"{e['per_seed'][k][str(sd)]['k_f_ratio']:.3f}" for k in labs) + " |")
    w("\nC8, LQ-ARC from 2 theta_1, Eq. (9) with gamma_1 = " + f"{e['c8_gamma_1']:g}" + " (slowed so that the "
      "estimate reaches its bound in about 40 s on the default seed); onset = start of the first 5 s stretch "
      "with more than half of the 0.25 s windows bad (spool saturated > 20 % of a window, abs(F_m) > F_max, a "
      "fault or a non-finite value):\n")
    c8l = list(e["c8"])
    w("| seed | " + " | ".join(f"{k}: at bound from (s) | onset (s) | bad after onset" for k in c8l) + " |")
    w("|---|" + "---|---|---|" * len(c8l))
    for sd in e["seeds"]:
        cells = []
        for k in c8l:
            v = e["per_seed"][k][str(sd)]
            cells.append(f"{_n(v['time_theta_hat_at_lower_bound_s'], '.1f')} | {_n(v['lost_stability_at_s'], '.2f')} | "
                         f"{_pct(v.get('bad_fraction_after_onset'))}")
        w(f"| {sd} | " + " | ".join(cells) + " |")
    runs = e["runs"]
    w("\nOther runs (seed " + str(e["seed"]) + "):\n")
    w("| run | theta_hat end / theta_1 | k_f_hat end / k_f | RMS x_sp (mm) | RMS z1 (N) | onset (s) | "
      "identifier faults |\n|---|---|---|---|---|---|---|")
    allruns = {k: e["per_seed"][k][str(e["seed"])] for k in e["per_seed"]} | runs
    for k, v in allruns.items():
        w(f"| {k} | {v['theta_ratio']:.3f} | {_n(v.get('k_f_ratio'), '.3f')} | {1e3 * v['rms_x_sp_m']:.3f} | "
          f"{v['rms_z1_N']:.1f} | {_n(v['lost_stability_at_s'], '.2f')} | {v.get('identifier_faults', '-')} |")
    w(f"\nSpool command RMS, A.2's ARC / MARC: {e['spool_rms_ratio_ARC_over_MARC']:.2f}.")
    cl = r.get("claims", [])
    if cl:
        w("\n## Claims and verdicts (claims.json)\n")
        w("| id | paper | measured | verdict |\n|---|---|---|---|")
        for c_ in cl:
            w(f"| {c_['id']} | {c_['paper']} | {c_['measured']} | **{c_['verdict']}** |")
        w("\nEach verdict is the rule stored with it in claims.json, applied to the measured numbers.")
    w("\n## Where the simulation does not reproduce the paper, and why\n")
    w("See docs/experiments.md and docs/identifier.md; the numbers above are the evidence. Figures: "
      + ", ".join(f["figures"] + c["figures"] + e["figures"]) + ".")
    return "\n".join(L) + "\n"
