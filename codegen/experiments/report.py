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
    if c["not_available"]:
        w(f"**Not available** in this build of the toolkit: {', '.join(c['not_available'])} "
          "(no such generated systems); their rows are missing.\n")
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
    runs = e["runs"]
    w("\n## 3. Parameter estimation (Section 4.3, Figures 11-12)\n")
    w(f"Mode: {e['mode']}. {e['duration_s']:g} s on the paper's road ({e['road']['kind']}, mean PSD over "
      f"1-10 Hz set to {e['road']['level_1_10Hz_m2_s2_per_Hz']:.3g} (m/s)^2/Hz, RMS x_r' = "
      f"{e['road']['rms_xr_dot']:.3f} m/s), with noise. theta_1 = {e['theta_1']:g}.\n")
    w("| run | theta_hat end / theta_1 | at lower bound from (s) | k_f_hat end (true) | RMS x_sp (mm) | "
      "RMS z1 (N) | first bad window (s) | bad windows after it |\n|---|---|---|---|---|---|---|---|")
    for k, v in runs.items():
        kf = f"{v['k_f_hat_end']:.0f} ({v['k_f_true']:.0f})" if "k_f_hat_end" in v else "-"
        w(f"| {k} | {v['theta_hat_end_over_theta_1']:.3f} | {_n(v['time_theta_hat_at_lower_bound_s'], '.2f')} | "
          f"{kf} | {1e3 * v['rms_x_sp_m']:.3f} | {v['rms_z1_N']:.1f} | {_n(v['lost_stability_at_s'], '.2f')} | "
          f"{_pct(v.get('bad_fraction_after_first'))} |")
    w(f"\nSpool command RMS, ARC / MARC: {e['spool_rms_ratio_ARC_over_MARC']:.2f}. "
      "A bad window: a 0.25 s window with the spool saturated > 20 % of the time, abs(F_m) > F_max, "
      "a fault or a non-finite value.")
    if "fraction_Omega_e1_saturated_by_m_1" in runs["MARC"]:
        w(f"m_1 = {runs['MARC']['params'].get('m_1', 'default')}: |Omega e1| exceeds m_1 in "
          f"{100 * runs['MARC']['fraction_Omega_e1_saturated_by_m_1']:.2f} % of the samples "
          f"(peak {runs['MARC']['peak_abs_Omega_e1']:.3g} N^2).")
    w("\n| paper | reproduced |\n|---|---|")
    w(f"| LQ-MARC from 0.5 theta_1 converges to the neighbourhood of theta_1 | ends at "
      f"{runs['MARC']['theta_hat_end_over_theta_1']:.3f} theta_1 |")
    w(f"| k_f_hat converges (true value unknown) | ends at {_n(runs['MARC'].get('k_f_hat_end'), '.0f')} "
      f"N s/m, true {_n(runs['MARC'].get('k_f_true'), '.0f')} |")
    w(f"| LQ-ARC from 2 theta_1 diverges to the lower limit | ends at "
      f"{runs['ARC']['theta_hat_end_over_theta_1']:.3f} theta_1; first at the lower bound at "
      f"{_n(runs['ARC']['time_theta_hat_at_lower_bound_s'], '.2f')} s |")
    w(f"| ARC uses higher gain than MARC | RMS spool ARC/MARC = {e['spool_rms_ratio_ARC_over_MARC']:.2f} |")
    a, a5 = runs["ARC"], runs.get("ARC theta_1m=0.5", {})
    w(f"| with a small lower bound ARC becomes unstable (t > 30 s) | first bad window at "
      f"{_n(a['lost_stability_at_s'], '.2f')} s, {_pct(a.get('bad_fraction_after_first'))} of the windows "
      f"after it bad (theta_1m = 0.1); with theta_1m = 0.5: {_n(a5.get('lost_stability_at_s'), '.2f')} s, "
      f"{_pct(a5.get('bad_fraction_after_first'))} |")
    if "MARC ideal rig" in runs:
        v = runs["MARC ideal rig"]
        w(f"\nDiagnostic - MARC on an ideal rig (no valve lag, k_f = 0, no noise, road x 0.1): theta_hat ends at "
          f"{v['theta_hat_end_over_theta_1']:.3f} theta_1, k_f_hat at {v.get('k_f_hat_end', float('nan')):.0f}.")
    w("\n## Where the simulation does not reproduce the paper, and why\n")
    w("See docs/experiments.md, section \"Discrepancies\", for the discussion of each point; the numbers "
      "above are the evidence. Figures: " + ", ".join(f["figures"] + c["figures"] + e["figures"]) + ".")
    return "\n".join(L) + "\n"
