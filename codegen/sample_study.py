"""Why the default sample period: ARC force tracking on the rig against T.

For each sample period, the generated ARC loop (Appendix A.1, with the rig's
valve lag, friction and bulk-modulus error) tracks 1000 N sines at 5 and 10 Hz;
the steady response is fitted by a sinusoid (gain, phase) and the RMS of
F - F_df is reported.  `marc-codegen sample-study` prints the table.

It is a study (codegen.study) on a grid of sample.T x sine.f: one extension for
every T (T is a runtime parameter), each case's parameters rebuilt from the blocks
of its T, every T through the sample-period check, on any executor.
"""
from __future__ import annotations

import warnings
from pathlib import Path

from . import config, sample_check, spec

PERIODS = (1e-4, 2e-4, 5e-4, 1e-3, 2e-3)
FREQS = (5.0, 10.0)


def study_text(periods=PERIODS, freqs=FREQS, amplitude: float = 1000.0, duration: float = 4.0) -> str:
    """The [study] tables: the ARC force loop alone, no road, noise or disturbance, F_d
    a sine; fitted over the second half."""
    return f"""
[study]
controllers = ["arc"]
duration = {duration!r}
skip = {duration / 2!r}
metrics = ["gain_db", "phase_deg", "rms_track_err"]
batch = 1                  # a case a task: the periods spread over the workers
noise = false
disturbance = false
road = {{ kind = "none" }}
sine = {{ input = "F_d", output = "plant.F_m", amplitude = {float(amplitude)!r} }}

[grid.sample.T]
values = [{", ".join(repr(float(T)) for T in periods)}]

[grid.sine.f]
values = [{", ".join(repr(float(f)) for f in freqs)}]
"""


def make(periods=PERIODS, freqs=FREQS, amplitude: float = 1000.0, duration: float = 4.0, cfg_path=None):
    """The sample-period study on the configuration of cfg_path (default the packaged one)."""
    from .study import spec as study_spec
    text = ""
    if cfg_path is not None:
        config.load(cfg_path)                # its errors as for any --config
        text = Path(cfg_path).read_text(encoding="utf-8")
    return study_spec.parse(text + "\n" + study_text(periods, freqs, amplitude, duration),
                            str(cfg_path) if cfg_path else "sample-study")


def study(periods=PERIODS, freqs=FREQS, amplitude: float = 1000.0, duration: float = 4.0,
          cfg_path=None, executor=None, progress: bool = False) -> list[dict]:
    """Rows {T, f, gain_db, phase_deg, rms_error}, T then f ascending as given.
    executor: any concurrent.futures executor (study.executor_for); None: serial."""
    from .study import engine
    s = make(periods, freqs, amplitude, duration, cfg_path)
    arc = spec.get("arc")
    for T in periods:      # the check's warnings, once per T (the engine refuses its errors)
        with warnings.catch_warnings():
            warnings.simplefilter("default", sample_check.SampleWarning)
            sample_check.check(config.override(s.base, {"sample": {"T": T}}), spec.laws_of((arc,)))
    rows = engine.run(s, executor=executor, progress=progress)
    return [{"T": r["sample.T"], "f": r["sine.f"], "gain_db": r["gain_db"], "phase_deg": r["phase_deg"],
             "rms_error": r["rms_track_err"]} for r in rows]


def format_rows(rows: list[dict]) -> str:
    lines = ["| T (s) | rate (kHz) | f (Hz) | gain (dB) | phase (deg) | RMS F - F_df (N) |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['T']:g} | {1e-3 / r['T']:g} | {r['f']:g} | {r['gain_db']:.2f} | "
                     f"{r['phase_deg']:.1f} | {r['rms_error']:.1f} |")
    return "\n".join(lines)
