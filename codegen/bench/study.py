"""The study engine's speed-up: the same cases serially and on 2 worker processes."""
from __future__ import annotations

from .results import StudySpeedup


def study_speedup(cases: int, workers: int) -> StudySpeedup:
    # bench/study_speedup.py (package data codegen.harness) is the one measurement;
    # its `measure` is the public entry, also behind `python bench/study_speedup.py`.
    from ..harness.study_speedup import measure
    return StudySpeedup(**measure(cases, workers))
