"""The bounding functions of the ARC and MARC laws.

pi(.)     smooth projection of Eq. (8): identity on [theta_1m, theta_1M], C1-smooth,
          non-decreasing and bounded.  The paper only characterises it; we use
          tanh tails of width delta (delta_lo = min(delta, theta_1m / 2) below, so
          that pi stays positive):
              theta > theta_1M: theta_1M + delta    tanh((theta - theta_1M) / delta)
              theta < theta_1m: theta_1m - delta_lo tanh((theta_1m - theta) / delta_lo)
          Its range is (theta_1m - delta_lo, theta_1M + delta).
mu(.)     Eq. (16): pulls the estimate back into [theta_1m, theta_1M].
Theta(.)  Eq. (16): saturation of the regressor-error product at m_1.
phi(.)    Eq. (17): m_1 / |x| outside [-m_1, m_1], 1 inside.
pi, mu, Theta and phi keep every estimate bounded whatever the measurements.
"""
from __future__ import annotations

import casadi as ca


def lower_tail_width(theta_1m, delta):
    return ca.fmin(delta, 0.5 * theta_1m)


def pi_smooth(theta, theta_1m, theta_1M, delta):
    delta_lo = lower_tail_width(theta_1m, delta)
    upper = theta_1M + delta * ca.tanh((theta - theta_1M) / delta)
    lower = theta_1m - delta_lo * ca.tanh((theta_1m - theta) / delta_lo)
    return ca.if_else(theta > theta_1M, upper, ca.if_else(theta < theta_1m, lower, theta))


def mu(theta, theta_1m, theta_1M):
    return ca.if_else(theta < theta_1m, theta_1m - theta,
                      ca.if_else(theta > theta_1M, theta_1M - theta, 0.0))


def saturate(x, m_1):
    """Theta(x): x inside [-m_1, m_1], m_1 sgn(x) outside."""
    return ca.fmin(ca.fmax(x, -m_1), m_1)


def phi(x, m_1):
    # m_1 / max(|x|, m_1) is the same function without a branch or a division by zero.
    return m_1 / ca.fmax(ca.fabs(x), m_1)
