"""The RLS estimator's interval guards (codegen/models/marc.py `update`): on a positive
semi-definite P they change nothing (against an RLS written here in numpy from the
formulas of docs/identifier.md, without the guards); on a symmetric P inside the box
0 <= P_ii <= P(t0)_ii, |P_ij| <= sqrt(P(t0)_ii P(t0)_jj) that is not positive
definite (which interval reasoning cannot exclude) the next P stays in that box, where
the unguarded update leaves it or divides by zero."""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from codegen import config
from codegen.models import marc

ONE = True
NAMES = marc.estimated(ONE)
M = len(NAMES)
COV = marc.covariance_names(M)


@pytest.fixture(scope="module")
def update():
    v = config.load(None).values
    p = {**v["actuator"], **v["marc"], "T": v["sample"]["T"]}
    p["tau"] = v["actuator"]["tau"]
    s = {n: ca.SX.sym(n) for n in NAMES + tuple(n for n, _, _ in COV)}
    e, R = ca.SX.sym("e"), ca.SX.sym("R")
    phi = [ca.SX.sym(f"phi{i}") for i in range(M)]
    out = marc.update(p, s, ONE, e, phi, R, 1.0)
    f = ca.Function("upd", [ca.vertcat(*s.values()), ca.vertcat(*phi), e, R],
                    [ca.vertcat(*[out[n] for n, _, _ in COV])])
    P0 = np.array([float(x) for x in marc.prior_variances(p, ONE)])
    return f, P0, p


def _call(f, P, est, phi, e, R):
    x = list(est) + [P[i, j] for _, i, j in COV]
    return np.array(f(x, phi, e, R)).ravel()


def _reference(P, phi, R, P0, p):
    """Plain RLS with a random walk and the congruence cap, no guards."""
    Pphi = P @ phi
    den = phi @ Pphi + R
    K = Pphi / den
    Pn = P - np.outer(K, Pphi) + np.diag(p["T"] * P0 / p["tau_forget"])
    D = np.minimum(1.0, np.sqrt(P0 / np.maximum(np.diag(Pn), P0 * 1e-300)))
    Pn = Pn * np.outer(D, D)
    Pn[np.diag_indices(M)] = np.minimum(np.diag(Pn), P0)
    return np.array([Pn[i, j] for _, i, j in COV])


def test_the_guards_change_nothing_on_a_positive_definite_p(update):
    f, P0, p = update
    rng = np.random.default_rng(2311)
    scale = np.sqrt(P0)
    for k in range(300):
        A = rng.normal(size=(M, M))
        if k % 3 == 0:                       # nearly singular: the lumped flow gain's case
            A[:, 1] = A[:, 0] + 1e-7 * rng.normal(size=M)
        C = A @ A.T
        C = C / np.max(np.diag(C)) * rng.uniform(0.01, 1.0)
        P = C * np.outer(scale, scale)
        phi = rng.normal(size=M) * rng.choice([1e-3, 1.0, 1e3, 1e5]) / scale
        R = rng.uniform(25.0, 1e6)
        got = _call(f, P, [1.0, 0.0, 0.0, 3000.0], phi, 0.0, R)
        want = _reference(P, phi, R, P0, p)
        assert np.allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(want).max()), (k, got, want)


def test_a_p_in_the_box_that_is_not_positive_definite_stays_in_the_box(update):
    f, P0, p = update
    s = np.sqrt(P0)
    lim = np.outer(s, s)
    rng = np.random.default_rng(2312)
    worst_plain = 0.0
    for k in range(300):
        P = rng.uniform(-1, 1, size=(M, M)) * lim
        P = np.triu(P) + np.triu(P, 1).T
        P[np.diag_indices(M)] = rng.uniform(0, 1, size=M) * P0
        w, V = np.linalg.eigh(P / lim)
        if w[0] >= 0:
            continue
        R = 25.0
        # along its most negative direction, phi' P phi near -R: the plain denominator ~ 0
        c = np.sqrt(R / -w[0] * (1 + rng.choice([-1e-6, 1e-6, 1e-3, 1.0])))
        phi = V[:, 0] / s * c
        got = _call(f, P, [1.0, 0.0, 0.0, 3000.0], phi, 0.0, R)
        assert np.all(np.isfinite(got)), k
        for v, (_, i, j) in zip(got, COV):
            if i == j:
                assert 0.0 <= v <= P0[i], (k, i, v)
            else:
                assert abs(v) <= lim[i, j] * (1 + 1e-12), (k, i, j, v, lim[i, j])
        with np.errstate(all="ignore"):
            plain = _reference(P, phi, R, P0, p)
        out = [abs(v) / lim[i, j] if np.isfinite(v) else np.inf for v, (_, i, j) in zip(plain, COV)]
        worst_plain = max(worst_plain, max(out))
    assert worst_plain > 10.0, worst_plain            # the unguarded update leaves the box

