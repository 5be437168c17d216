"""Why the default sample period: ARC force tracking on the rig against T.

For each sample period, the generated ARC loop (Appendix A.1, with the rig's
valve lag, friction and bulk-modulus error) tracks 1000 N sines at 5 and 10 Hz;
the steady response is fitted by a sinusoid (gain, phase) and the RMS of
F - F_df is reported.  `marc-codegen sample-study` prints the table.
"""
from __future__ import annotations

import numpy as np

from . import binding, config, generate, progress, sample_check, spec, systems
from .experiments.signals import sine_fit

PERIODS = (1e-4, 2e-4, 5e-4, 1e-3, 2e-3)
FREQS = (5.0, 10.0)


def study(periods=PERIODS, freqs=FREQS, amplitude: float = 1000.0, duration: float = 4.0,
          cfg_path=None) -> list[dict]:
    # One extension for every T: T is a runtime parameter.  Each T's parameters come
    # from the blocks built for it (so anything derived from T follows), and the
    # sample-period check judges the ARC loop's gains at that T as generation would.
    arc = spec.get("arc")
    model = generate.build_model(config.load(cfg_path), (arc,))
    sim = binding.ClosedLoop(binding.load(model), "arc")
    rows = []
    for T in progress.steps(periods, "sample-study: T"):
        cfg = config.load(cfg_path, {"sample": {"T": T}})
        sample_check.check(cfg, spec.laws_of((arc,)))
        for k, v in systems.controller_block(cfg, arc).defaults().items():
            sim.controller.params[k] = v
        for k, v in systems.plant_block(cfg).defaults().items():
            sim.plant.params[k] = v
        for f in freqs:
            n = int(round(duration / T))
            t = np.arange(n) * T
            E = np.zeros((n, len(sim.exo_names)))
            E[:, sim.exo_names.index("F_d")] = amplitude * np.sin(2 * np.pi * f * t)
            sim.reset()
            log = sim.run(E)
            late = t >= duration / 2
            F = log[late, sim.log_names.index("plant.F_m")]
            err = F - log[late, sim.log_names.index("ctrl.F_df")]
            fit = sine_fit(t[late], F, f)
            rows.append({"T": T, "f": f, "gain_db": 20 * np.log10(fit.amplitude / amplitude),
                         "phase_deg": float(np.degrees(fit.phase)),
                         "rms_error": float(np.sqrt(np.mean(err ** 2)))})
    return rows


def format_rows(rows: list[dict]) -> str:
    lines = ["| T (s) | rate (kHz) | f (Hz) | gain (dB) | phase (deg) | RMS F - F_df (N) |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['T']:g} | {1e-3 / r['T']:g} | {r['f']:g} | {r['gain_db']:.2f} | "
                     f"{r['phase_deg']:.1f} | {r['rms_error']:.1f} |")
    return "\n".join(lines)
