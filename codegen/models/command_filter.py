"""Command filter, Eq. (18), with unit DC gain (see docs/gaps.md).

x' = a_f (F_d - x), F_df = x, dF_df = a_f (F_d - x): F_df / F_d = a_f / (s + a_f).
Discretised exactly for a command held over the sample period (zero-order hold).
dF_df is the filter's mean slope over the coming sample, (x+ - x) / T, which tends
to a_f (F_d - x) as T -> 0: it is the rate the force must have for the sampled
loop to land on F_df at the next sample.
"""
from __future__ import annotations

import casadi as ca


def zoh_increment(a_f, T, x, F_d):
    """x+ - x = (1 - exp(-a_f T)) (F_d - x), with expm1 for accuracy."""
    return -ca.expm1(-a_f * T) * (F_d - x)


def outputs(a_f, T, x, F_d):
    """(F_df, dF_df) at the start of the sample."""
    return x, zoh_increment(a_f, T, x, F_d) / T


def zoh_step(a_f, T, x, F_d):
    """x at the next sample: x e^(-a_f T) + (1 - e^(-a_f T)) F_d, a convex combination
    with x once, so that interval reasoning (codegen/eva.py) sees it contract (the
    form x + increment holds x twice, and intervals forget that they are one x)."""
    c = -ca.expm1(-a_f * T)
    return x * (1 - c) + c * F_d


def started_state(started, x, F_d):
    """The filter state to use: F_d itself before the first step (started = 0), so the
    filter starts at F_d(t0) without a start-up transient."""
    return ca.if_else(started > 0.5, x, F_d)
