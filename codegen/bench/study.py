"""The study engine's speed-up: the same cases serially and on 2 worker processes."""
from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

from .results import StudySpeedup


def study_speedup(cases: int, workers: int, cpu_rounds: int = 3) -> StudySpeedup:
    # bench/study_speedup.py (package data codegen.harness) is the one measurement;
    # its `measure` is the public entry, also behind `python bench/study_speedup.py`.
    from ..harness.study_speedup import measure
    return StudySpeedup(**measure(cases, workers, cpu_rounds=cpu_rounds))


class Background:
    """The same measurement in a process of its own, started at once (bench --quick:
    beside the other jobs, so its Python work takes the second core; its figures are
    then taken on a machine the bench keeps busy).  `study_speedup()` waits for it;
    `elapsed` is its own wall time."""

    def __init__(self, cases: int, workers: int, cpu_rounds: int, work: Path) -> None:
        self.out, self.log = Path(work) / "study_speedup.json", Path(work) / "study_speedup.log"
        self.elapsed = 0.0
        self._t0 = time.perf_counter()
        with open(self.log, "wb") as log:
            self._proc = subprocess.Popen(
                [sys.executable, "-m", "codegen.harness.study_speedup", "--n", str(cases),
                 "--workers", str(workers), "--rounds", str(cpu_rounds), "--json", str(self.out)],
                stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT)

    def stop(self) -> None:
        """Ends the process if it still runs (the bench failed before it waited)."""
        if self._proc.poll() is None:
            self._proc.kill()
            self._proc.wait()

    def study_speedup(self) -> StudySpeedup:
        """Its result (named as the section it is)."""
        try:
            rc = self._proc.wait(timeout=600)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()
            raise RuntimeError("the study speed-up did not finish in 600 s") from None
        finally:
            self.elapsed = time.perf_counter() - self._t0
        if rc != 0:
            tail = self.log.read_text(errors="replace")[-800:]
            raise RuntimeError(f"python -m codegen.harness.study_speedup exited with {rc}: {tail}")
        return StudySpeedup(**json.loads(self.out.read_text()))
