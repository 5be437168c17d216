"""The sample-period study behind the choice of T (docs/results.md)."""
import numpy as np
import pytest

from codegen import sample_study
from codegen.experiments.signals import sine_fit


def test_the_studys_sine_fit_recovers_amplitude_and_phase():
    t = np.arange(0, 1, 1e-3)
    y = 3.0 * np.sin(2 * np.pi * 7 * t + np.radians(-40)) + 0.5
    fit = sine_fit(t, y, 7.0)
    assert fit.amplitude == pytest.approx(3.0, rel=1e-9)
    assert np.degrees(fit.phase) == pytest.approx(-40.0, abs=1e-7)


def test_study_rows_are_sane_and_a_slower_rate_tracks_worse():
    rows = sample_study.study(periods=(2e-4, 2e-3), freqs=(10.0,), duration=2.0)
    assert [r["T"] for r in rows] == [2e-4, 2e-3]
    fast, slow = rows
    assert all(np.isfinite(list(r.values())).all() for r in rows)
    # a 10 Hz command through a 10 Hz first-order filter and a lagging valve
    assert -6 < fast["gain_db"] < 0 and -120 < fast["phase_deg"] < -30
    assert slow["rms_error"] > fast["rms_error"] and slow["phase_deg"] < fast["phase_deg"]
