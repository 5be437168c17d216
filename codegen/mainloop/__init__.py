"""Main-loop design of Section 3.1 on the linear quarter car of Eq. (3).

lq:        LQ gain from the cost of Eq. (5) (cross terms from x_c'' = C_c X + D_c F)
kalman:    continuous Kalman gain with the paper's Q, R; its exact sampled observer
baselines: passive suspension at 35 % damping, LQ / LQG with an ideal 10 Hz force loop
           (codegen.linear.LinearSystem: the one place each baseline is built)
report:    the `marc-codegen design` report
Everything here is numpy / scipy on matrices that are jacobians
of the CasADi model (codegen.models.suspension.linear_matrices).
"""
from .checks import DesignError  # noqa: F401
