"""Discretisation helpers shared by the blocks.

The controllers' own filters are discretised exactly where they are defined
(models/command_filter.py, models/marc.py); this module holds the fixed-step
integrator of the simulated rig.
"""
from __future__ import annotations

from typing import Callable, Sequence


def rk4(rhs: Callable[[list], list], x: Sequence, T, substeps: int) -> list:
    """x after T by `substeps` classical Runge-Kutta steps, inputs held constant.

    Unrolled symbolically, so that the generated C and the symbolic reference
    perform the same operations in the same order.
    """
    if substeps < 1:
        raise ValueError("substeps must be >= 1")
    h = T / substeps
    x = list(x)
    for _ in range(substeps):
        k1 = rhs(x)
        k2 = rhs([xi + h / 2 * ki for xi, ki in zip(x, k1)])
        k3 = rhs([xi + h / 2 * ki for xi, ki in zip(x, k2)])
        k4 = rhs([xi + h * ki for xi, ki in zip(x, k3)])
        x = [xi + h / 6 * (a + 2 * b + 2 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]
    return x
