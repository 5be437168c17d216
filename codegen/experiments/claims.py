"""The paper's claims C1..C9, each with a verdict computed from the experiments' results.

Every verdict is a rule on measured numbers (written here, next to the claim), never
a judgement typed in: `reproduced`, `partly` or `not reproduced`.  `claims(res)` takes
the dict `runner.run_all` builds; the runner writes the list to claims.json.
"""
from __future__ import annotations

import math

from .metrics import HEALTH_RULE

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"
EXTENSION = "extension (no verdict)"     # a result beyond the paper's claims


NOTCH_NEAR_1HZ = (0.7, 1.5)     # Hz: "two zeroes at 1 Hz" (Section 4.1)


def _overlap(bands, lo: float, hi: float) -> float:
    """Log-frequency length of [lo, hi] covered by the bands."""
    return sum(max(0.0, math.log(min(b, hi) / max(a, lo))) for a, b in bands if b > lo and a < hi)


def _coverage(bands, lo: float, hi: float, leave_out=None) -> float:
    """Fraction of [lo, hi] (log frequency) covered by the bands [[f1, f2], ...];
    leave_out: an interval (a, b) taken out of both the range and the bands."""
    span = math.log(hi / lo)
    cov = _overlap(bands, lo, hi)
    if leave_out:
        a, b = max(leave_out[0], lo), min(leave_out[1], hi)
        if b > a:
            span -= math.log(b / a)
            cov -= _overlap(bands, a, b)
    return cov / span


def _db_at(freqs, g1, g2, f):
    i = min(range(len(freqs)), key=lambda k: abs(freqs[k] - f))
    return 20 * math.log10(g1[i] / g2[i]), freqs[i]


def _r(x, digits=3):
    """Numbers rounded for the measured text (the numbers field keeps them whole)."""
    if isinstance(x, dict):
        return {k: _r(v, digits) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_r(v, digits) for v in x]
    if isinstance(x, float):
        return float(f"{x:.{digits}g}")
    return x


def _fmt(x, f=".3f"):
    return "n/a" if x is None else format(x, f)


HEALTH = HEALTH_RULE       # the one health rule (metrics.py), quoted in the rules below


def c7_verdict(c7: dict) -> tuple[str, dict]:
    """C7's verdict from estimation's c7 table: a system meets it when every seed's run
    is healthy and within 5 % (theta and k_f); reproduced when both LQ-MARC and LQ-MARC
    two sensors meet it, partly when one does."""
    met = {lab: bool(v["all_within_5pct"]) and not v.get("unhealthy_seeds", ["unknown"]) for lab, v in c7.items()}
    one, two = met.get("LQ-MARC", False), met.get("LQ-MARC two sensors", False)
    return (REPRODUCED if one and two else PARTLY if one or two else NOT), met


def claims(res: dict) -> list[dict]:
    f, c, e = res["force_loop"], res["complete_system"], res["estimation"]
    out = []

    up = f["upper_3dB_Hz"]["ARC"]
    # The paper reports "two zeroes at 1 Hz" of the actuator-plant interaction (Section
    # 4.1): a notch at the body mode is the paper's own finding, not a departure from it.
    # The octave centred on the measured notch is left out of the coverage, if the notch
    # lies near 1 Hz (0.7-1.5 Hz).
    notch = f["low_frequency_notch"]["ARC"]["freq_Hz"]
    near_1Hz = NOTCH_NEAR_1HZ[0] <= notch <= NOTCH_NEAR_1HZ[1]
    allowed = (notch / math.sqrt(2), notch * math.sqrt(2)) if near_1Hz else None
    within = f["within_3dB_of_ideal"]["ARC"]
    cov = _coverage(within, 0.1, 10.0, allowed)
    cov_all = _coverage(within, 0.1, 10.0)
    out.append({"id": "C1", "paper": "ARC force loop: bandwidth around 8 Hz, works quite well up to 10 Hz "
                                     "(Section 4.1, Figures 6-8)",
                "measured": f"upper -3 dB frequency {_fmt(up, '.2f')} Hz; within 3 dB of the ideal 10 Hz "
                            f"response over {100 * cov:.0f} % of 0.1-10 Hz (log) outside the octave around the "
                            f"body-mode notch at {notch:.2f} Hz (the paper's zeros near 1 Hz; {100 * cov_all:.0f} % "
                            "with it)",
                "verdict": (REPRODUCED if up and 6 <= up <= 12 and cov >= 0.9 else
                            PARTLY if up and 6 <= up <= 12 else NOT),
                "numbers": {"upper_3dB_Hz": up, "coverage_within_3dB_of_ideal_0.1_10Hz": cov_all,
                            "coverage_outside_the_notch_octave": cov, "notch_Hz": notch,
                            "notch_octave_left_out_Hz": allowed},
                "rule": "reproduced: upper -3 dB in 6-12 Hz and within 3 dB of ideal over >= 90 % of 0.1-10 Hz "
                        "(log), the octave centred on the body-mode notch left out when the notch lies in "
                        "0.7-1.5 Hz (the paper's own two zeros near 1 Hz); partly: the first only"})

    pd_cmd = f["within_3dB_of_command"]["PD"]
    pd_cov = _coverage(pd_cmd, 5.5, 10.0)
    out.append({"id": "C2", "paper": "PD force loop performs well only up to 0.5 Hz and between 3 and 5 Hz",
                "measured": f"brute-force PD within 3 dB of the command over {_r(pd_cmd)} Hz; "
                            f"{100 * pd_cov:.0f} % of 5.5-10 Hz covered",
                "verdict": REPRODUCED if pd_cov < 0.2 else PARTLY if pd_cov < 0.6 else NOT,
                "numbers": {"pd_within_3dB_of_command": pd_cmd, "coverage_5p5_10Hz": pd_cov,
                            "pd_limits": f.get("pd_limits", {}),
                            "kp": f["pd_search"]["kp"], "kd": f["pd_search"]["kd"]},
                "rule": "reproduced: PD within 3 dB over < 20 % of 5.5-10 Hz; partly < 60 %",
                "note": ("PD searched again and swept on rigs with what could limit it: " + "; ".join(
                    f"{k}: within 3 dB of the command over {_r(v['within_3dB_of_command'])} Hz "
                    f"({100 * _coverage(v['within_3dB_of_command'], 5.5, 10.0):.0f} % of 5.5-10 Hz)"
                    for k, v in f.get("pd_limits", {}).items())) if f.get("pd_limits") else
                        "no PD sensitivity in this run"})

    b = c["bands"].get("LQ-ARC")
    if b:
        covs = {f"{o}_{k}": _coverage(b[o][k], 0.5, 10.0) for o in ("acc_c", "tyre")
                for k in ("within_3dB_of_LQ_ideal", "below_passive")}
        tyre_2 = _coverage(b["tyre"]["below_passive"], 0.5, 2.0)
        # Section 4.2: within +-3 dB of LQ-ideal except above 10 Hz, better than passive up
        # to 10 Hz, ride and handling; the Conclusion: ride better up to about 10 Hz, "the
        # tire deflection performance is only improved up to about 2 Hz".  They differ for the
        # tyre; the verdict judges the Conclusion's (the later, narrower one), and the
        # Section 4.2 reading is reported beside it.
        judged = {"acc_c_within_3dB_of_LQ_ideal_0.5_10Hz": covs["acc_c_within_3dB_of_LQ_ideal"],
                  "acc_c_below_passive_0.5_10Hz": covs["acc_c_below_passive"],
                  "tyre_within_3dB_of_LQ_ideal_0.5_10Hz": covs["tyre_within_3dB_of_LQ_ideal"],
                  "tyre_below_passive_0.5_2Hz": tyre_2}
        acc_ok = judged["acc_c_within_3dB_of_LQ_ideal_0.5_10Hz"] >= 0.9 and judged["acc_c_below_passive_0.5_10Hz"] >= 0.9
        sec42 = min(covs.values()) >= 0.9
        out.append({"id": "C3", "paper": "LQ-ARC within +-3 dB of LQ-ideal except above 10 Hz and better than "
                                         "passive up to 10 Hz, body acceleration and tyre deflection (Section "
                                         "4.2, Figure 9); the Conclusion: tyre deflection only improved up to "
                                         "about 2 Hz",
                    "measured": ", ".join(f"{k} {100 * v:.0f} %" for k, v in judged.items())
                                + f" (log); Section 4.2's tyre_below_passive_0.5_10Hz "
                                  f"{100 * covs['tyre_below_passive']:.0f} %",
                    "verdict": REPRODUCED if min(judged.values()) >= 0.9 else PARTLY if acc_ok else NOT,
                    "judges": "the Conclusion's statement for the tyre (improved up to about 2 Hz); Section "
                              "4.2's (better than passive up to 10 Hz for both outputs) is reported as "
                              "section_4_2_verdict",
                    "section_4_2_verdict": REPRODUCED if sec42 else PARTLY if acc_ok else NOT,
                    "numbers": judged | {"section_4_2": covs, "bands": b},
                    "rule": "reproduced: every judged coverage >= 90 % (x_c'' within 3 dB of LQ-ideal and below "
                            "passive over 0.5-10 Hz, tyre within 3 dB of LQ-ideal over 0.5-10 Hz, tyre below "
                            "passive over 0.5-2 Hz, the Conclusion); partly: the body-acceleration ones. "
                            "section_4_2_verdict: the same with tyre below passive over 0.5-10 Hz"})

    vs = c["road"]["vs_passive"]
    if "LQ-ARC" in vs:
        r = vs["LQ-ARC"]["rms_acc_c"]
        rw = vs["LQ-ARC"].get("rms_acc_c_wk")
        st = c["road"].get("lq_arc_stroke_sensitivity") or {}
        r2 = st["rms_acc_c_over_passive"][1] if st else math.inf
        rw2 = (st.get("rms_acc_c_wk_over_passive") or [None, None])[1] if st else None
        out.append({"id": "C4", "extension": True,
                    "paper": "not a claim of the paper (an extension): on a random road, does LQ-ARC improve "
                             "ride over passive? (the paper reports transfer functions only)",
                    "measured": f"ISO 8608 class C road: RMS x_c'' LQ-ARC / passive = {r:.2f}, ISO 2631-1 "
                                f"Wk-weighted {_fmt(rw, '.2f')} (LQ-ideal {vs['LQ-ideal']['rms_acc_c']:.2f}, "
                                f"weighted {_fmt(vs['LQ-ideal'].get('rms_acc_c_wk'), '.2f')}); spool at its assumed "
                                f"1 mm limit {_r(c['road']['spool_saturated_fraction'])} of the samples"
                                + (f"; with a 2 mm stroke LQ-ARC / passive = {r2:.2f}, weighted {_fmt(rw2, '.2f')} "
                                   f"(spool at its limit {st['spool_saturated_fraction'][1]:.3f})" if st else ""),
                    "verdict": EXTENSION,
                    "result": "better than passive" if rw is not None and rw < 1.0 else "not better than passive",
                    "numbers": {"rms_acc_c_LQ_ARC_over_passive": r, "rms_acc_c_wk_LQ_ARC_over_passive": rw,
                                "vs_passive": vs, "spool_saturated_fraction": c["road"]["spool_saturated_fraction"],
                                "stroke_sensitivity": st},
                    "rule": "no verdict (not a claim of the paper); result: better than passive when the "
                            "Wk-weighted RMS x_c'' of LQ-ARC is below passive's with the configured stroke",
                    "note": "the spool stroke x_sp_max is an assumption of the configuration (not in the paper)"})

    g = c["gain"]["acc_c"]
    if "LQ-ARC" in g and "LQG-ARC" in g:
        fr = c["freq_Hz"]
        d05, f05 = _db_at(fr, g["LQG-ARC"], g["LQ-ARC"], 0.5)
        d2, f2 = _db_at(fr, g["LQG-ARC"], g["LQ-ARC"], 2.0)
        worst = max(abs(20 * math.log10(a / b)) for a, b, fq in zip(g["LQG-ARC"], g["LQ-ARC"], fr) if fq <= 10)
        base = {}
        if "LQG-ideal" in g:
            base = {"dB_at_0.5Hz": _db_at(fr, g["LQG-ideal"], g["LQ-ideal"], 0.5)[0],
                    "dB_at_2Hz": _db_at(fr, g["LQG-ideal"], g["LQ-ideal"], 2.0)[0]}
        out.append({"id": "C5", "paper": "LQG-ARC about as good as LQ-ARC for body acceleration "
                                         "(slightly worse tyre deflection at 3-5 Hz)",
                    "measured": f"x_c'' gain LQG-ARC / LQ-ARC: {d05:+.1f} dB at {f05:.3g} Hz, {d2:+.1f} dB at "
                                f"{f2:.3g} Hz, worst {worst:.1f} dB up to 10 Hz",
                    "verdict": REPRODUCED if worst <= 3 else PARTLY if worst <= 6 else NOT,
                    "numbers": {"dB_at_0.5Hz": d05, "dB_at_2Hz": d2, "worst_dB_to_10Hz": worst,
                                "linear_LQG_ideal_over_LQ_ideal": base},
                    "rule": "reproduced: within 3 dB up to 10 Hz; partly within 6 dB",
                    "note": ("linear, noise-free LQG-ideal (the generated LQG's observer gain, ideal 10 Hz force "
                             f"loop) over LQ-ideal: {base['dB_at_0.5Hz']:+.1f} dB at 0.5 Hz, "
                             f"{base['dB_at_2Hz']:+.1f} dB at 2 Hz"
                             + (": the same gap (within 2 dB), so it comes with the observer design, not with "
                                "the force loop or the sensor noise"
                                if abs(base["dB_at_0.5Hz"] - d05) <= 2 and abs(base["dB_at_2Hz"] - d2) <= 2 else
                                ": not the same gap, the force loop or the noise adds to it"))
                            if base else "no LQG-ideal baseline"})

    pd = c["bands"].get("LQ-PD")
    if pd:
        cov_pd = _coverage(pd["acc_c"]["below_passive"], 2.0, 10.0)
        out.append({"id": "C6", "paper": "LQ-PD / LQG-PD very poor at 3-10 Hz; LQ-PD better than passive "
                                         "only up to 2 Hz (Figure 10)",
                    "measured": f"LQ-PD x_c'' below passive over {_r(pd['acc_c']['below_passive'])} Hz: "
                                f"{100 * cov_pd:.0f} % of 2-10 Hz",
                    "verdict": REPRODUCED if cov_pd < 0.2 else PARTLY if cov_pd < 0.6 else NOT,
                    "numbers": {"coverage_below_passive_2_10Hz": cov_pd, "bands": pd},
                    "rule": "reproduced: below passive over < 20 % of 2-10 Hz; partly < 60 %"})

    c7 = e["c7"]
    seeds = e["seeds"]
    v7, ok = c7_verdict(c7)
    d = e["per_seed"]["LQ-MARC"][str(e["seed"])]
    table = {lab: {s: {"theta_ratio": e["per_seed"][lab][str(s)]["theta_ratio"],
                       "k_f_ratio": e["per_seed"][lab][str(s)]["k_f_ratio"],
                       "healthy": e["per_seed"][lab][str(s)].get("healthy")} for s in seeds}
             for lab in c7}
    rng = lambda v: f"{_fmt(v['min'])}-{_fmt(v['max'])}"  # noqa: E731
    out.append({"id": "C7", "paper": "LQ-MARC started at 0.5 theta_1 converges to the neighbourhood of "
                                     "theta_1, and k_f_hat converges (Figure 11)",
                "measured": f"after {e['duration_s']:g} s over {len(seeds)} seed(s): "
                            + "; ".join(f"{lab}: theta_ratio {rng(v['theta_ratio'])}, k_f_ratio "
                                        f"{rng(v['k_f_ratio'])}, healthy on {len(seeds) - len(v['unhealthy_seeds'])} "
                                        f"of {len(seeds)}" for lab, v in c7.items()),
                "verdict": v7,
                "theta_ratio": d["theta_ratio"], "k_f_ratio": d["k_f_ratio"], "healthy": d.get("healthy"),
                "numbers": {"seed": e["seed"], "seeds": seeds, "per_seed": table, "met": ok,
                            "duration_s": e["duration_s"], "health_rule": e.get("health_rule")},
                "rule": "reproduced: on every seed the run is healthy (" + HEALTH + ") and theta_ratio and "
                        "k_f_ratio are within 5 % at the end, for one sensor (LQ-MARC) and two (LQ-MARC two "
                        "sensors); partly: one of them (the LQG variants reported, not ruled)"})

    c8 = e["c8"]
    off = c8["LQ-ARC printed law (cap off)"]
    on = c8.get("LQ-ARC same, cap on")
    onsets = off["onset_s"]["per_seed"]
    n_unst = off["unstable_seeds"]
    at_on = off["theta_ratio_at_onset"]["per_seed"]
    low = [v for v in at_on.values() if v is not None and v < 0.7]
    n_on = on["unstable_seeds"] if on else None
    out.append({"id": "C8", "paper": "LQ-ARC with adaptation from 2 theta_1: the estimate drifts to the lower "
                                     "limit and, with a small lower bound, the loop becomes unstable (t > 30 s) "
                                     "(Figure 12)",
                "measured": f"Eq. (9) as printed (cap off), gamma_1 = {e['c8_gamma_1']:g}: unstable on "
                            f"{n_unst} of {len(onsets)} seeds, onset (s) per seed {_r(onsets)}, theta_hat / theta_1 "
                            f"at the onset {_r(at_on, 2)}; theta_hat at the lower bound from (s) "
                            f"{_r(off['theta_hat_at_lower_bound_s']['per_seed'])}"
                            + f"; healthy on {off.get('healthy_seeds')} of {len(onsets)} seeds"
                            + (f"; the same law with our sampled-data cap on: unstable on {n_on} of "
                               f"{len(onsets)} seeds, healthy on {on.get('healthy_seeds')}" if on else ""),
                "verdict": (REPRODUCED if n_unst == len(onsets) and len(low) == len(onsets) else
                            PARTLY if n_unst > 0 else NOT),
                "numbers": {"printed_law_cap_off": off, "cap_on": on, "gamma_1": e["c8_gamma_1"],
                            "kappa_cap_off": e["cap_off_kappa"],
                            "healthy_seeds": {"printed_law_cap_off": off.get("healthy_seeds"),
                                              "cap_on": on.get("healthy_seeds") if on else None}},
                "rule": "reproduced: the printed law loses stability on every seed, each time after theta_hat "
                        "has drifted below 0.7 theta_1 (the mechanism the paper names); partly: on some seeds. "
                        "The onset time follows the adaptation rate, which A.2 does not give for a "
                        "normalised theta (gamma_1 chosen so that the bound is reached in ~40 s on the "
                        "default seed), so t > 30 s is not ruled on. Health (" + HEALTH + ") is reported per "
                        "seed: the claim is about a loss of stability, so the printed law is expected to fail it"})

    ratio = e["spool_rms_ratio_ARC_over_MARC"]
    h9 = e.get("c9_healthy") or {}
    pre = e["spool_rms_ratio_printed_ARC_over_MARC_before_onset"]
    out.append({"id": "C9", "paper": "ARC uses a higher gain than MARC (its low estimate), hence more control "
                                     "effort",
                "measured": f"RMS spool ARC / MARC: A.2's ARC (gamma_1 = 0.05, cap on) {ratio:.2f} over the run; "
                            f"the printed law (cap off, slowed) {pre:.2f} over its first {e['before_onset_s']:.1f} s "
                            f"(before its onset); RMS z1 A.2's ARC, MARC {e['rms_z1_ARC_MARC_N'][0]:.0f}, "
                            f"{e['rms_z1_ARC_MARC_N'][1]:.0f} N; healthy: "
                            + ", ".join(f"{k} {'yes' if v else 'no'}" for k, v in h9.items()),
                "verdict": (NOT if not all(h9.values()) else
                            REPRODUCED if ratio > 1.1 and pre > 1.1 else PARTLY if max(ratio, pre) > 1.1 else NOT),
                "numbers": {"spool_rms_ratio_A2_ARC_over_MARC": ratio, "healthy": h9,
                            "spool_rms_ratio_printed_ARC_over_MARC_before_onset": pre,
                            "before_onset_s": e["before_onset_s"], "rms_z1_ARC_MARC_N": e["rms_z1_ARC_MARC_N"]},
                "rule": "reproduced: both runs healthy (" + HEALTH + ") and spool RMS ratio > 1.1 for A.2's "
                        "ARC and for the printed law before its onset; partly: one of them",
                "note": "with our cap kappa the ARC's gain is bounded whatever its estimate, which is why the "
                        "capped ARC cannot use a higher gain"})
    return out
