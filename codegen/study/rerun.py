"""One case of a study again, in this process, with its full logs; and the
bit-for-bit comparison of a row with its stored one.  Below both the command
(`study replay`) and the report (the worst case's figure), which use it."""
from __future__ import annotations

import numpy as np

from ..config import ConfigError
from . import engine, kernel, spec
from .spec import MAX_CASES


def same(a, b) -> bool:
    """Bit-for-bit equality of two row values (NaN equals NaN of the same bits)."""
    if isinstance(a, float) or isinstance(b, float):
        return np.float64(a).tobytes() == np.float64(b).tobytes()
    return a == b


def case_bound(study: spec.Study) -> int:
    """Cases 0 .. bound-1 exist: the grid's points x replicates, else any up to MAX_CASES."""
    return min(study.n_grid * study.replicates, MAX_CASES) if study.grid else MAX_CASES


def check_case(study: spec.Study, case: int) -> None:
    if not 0 <= case < case_bound(study):
        raise ConfigError(f"--case: must be in 0..{case_bound(study) - 1}, got {case}")


def replay(study: spec.Study, case: int):
    """Case `case` again, in this process, with its full logs: {controller: (row, log, names)}."""
    check_case(study, case)
    from . import cases
    plan = cases.probe(study)
    cases.check_cases(study, [case])
    job, _ = engine.prepare(study, plan)
    return {c: (*kernel.run_case(job, c, case, keep_log=True), job.loops[c].log) for c in study.controllers}
