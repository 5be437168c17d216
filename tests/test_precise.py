"""Main-loop constants in generated/ are correctly rounded: checked against
independent high-precision computations (not the code under test's method):
the Riccati solution from the stable invariant subspace of the Hamiltonian
(mpmath eigenvectors at 60 digits), the matrix exponential from a Taylor series
with scaling and squaring at 70 digits."""
import re

import mpmath as mp
import numpy as np
import pytest

from codegen.mainloop import kalman, lq
from conftest import ROOT


def _m(a):
    a = np.atleast_2d(np.asarray(a, dtype=float))
    return mp.matrix([[mp.mpf(float(x)) for x in r] for r in a])


def _hamiltonian_care(A, B, Q, R):
    """P = X2 X1^-1 from the eigenvectors of H = [[A, -B R^-1 B'], [-Q, -A']] with Re < 0."""
    A, B, Q, R = map(_m, (A, B, Q, R))
    n = A.rows
    G = B * mp.inverse(R) * B.T
    H = mp.zeros(2 * n, 2 * n)
    for i in range(n):
        for j in range(n):
            H[i, j], H[i, n + j], H[n + i, j], H[n + i, n + j] = A[i, j], -G[i, j], -Q[i, j], -A[j, i]
    E, V = mp.eig(H)
    stable = [k for k in range(2 * n) if mp.re(E[k]) < 0]
    assert len(stable) == n
    X1 = mp.matrix([[V[i, k] for k in stable] for i in range(n)])
    X2 = mp.matrix([[V[n + i, k] for k in stable] for i in range(n)])
    P = X2 * mp.inverse(X1)
    return mp.matrix([[mp.re(P[i, j]) for j in range(n)] for i in range(n)])


def _taylor_expm(M):
    n = M.rows
    s = max(0, int(mp.ceil(mp.log(max(mp.mnorm(M, 1), 1e-30), 2))) + 4)
    X = M / mp.mpf(2) ** s
    E, term = mp.eye(n), mp.eye(n)
    for k in range(1, 120):
        term = term * X / k
        E += term
        if mp.mnorm(term, 1) < mp.mpf(10) ** -75:
            break
    for _ in range(s):
        E = E * E
    return E


def _double(m):
    return np.array([[float(m[i, j]) for j in range(m.cols)] for i in range(m.rows)])


@pytest.fixture(scope="module")
def observer(cfg):
    lin = lq.plant(cfg)
    m = cfg["mainloop"]
    with mp.workdps(60):
        P = _hamiltonian_care(lin["A"].T, lin["C"].T, np.array(m["Q"]), np.array(m["R"]))
        L = _double(P * _m(lin["C"]).T * mp.inverse(_m(m["R"])))
    with mp.workdps(70):
        A, B, C, D, Lm = map(_m, (lin["A"], lin["B"], lin["C"], lin["D"], L))
        T = mp.mpf(cfg["sample"]["T"])
        Ao, BF = A - Lm * C, B - Lm * D
        M = mp.zeros(8, 8)
        for i in range(4):
            for j in range(4):
                M[i, j] = Ao[i, j] * T
            M[i, 4] = BF[i, 0] * T
            for j in range(3):
                M[i, 5 + j] = Lm[i, j] * T
        E = _double(_taylor_expm(M))
    return L, E[:4, :4], E[:4, 4:5], E[:4, 5:]


def test_kalman_gain_is_correctly_rounded(cfg, observer):
    assert cfg["mainloop"]["observer"] == "computed"
    L = kalman.design(cfg)["L"]
    assert np.array_equal(L, observer[0]), np.max(np.abs(L - observer[0]) / np.abs(observer[0]))


def test_sampled_observer_is_correctly_rounded(cfg, observer):
    s = kalman.design(cfg)["sampled"]
    for got, want in zip((s.Phi, s.Gam_F, s.L_d), observer[1:]):
        assert np.array_equal(got, want), np.max(np.abs(got - want))


def test_generated_constants_are_the_independent_ones(observer):
    """The literals in generated/lqg_*.c are, bit for bit, the independent computation."""
    _, Phi, GF, Ld = observer
    want = {f"Phi{i + 1}{j + 1}": Phi[i, j] for i in range(4) for j in range(4)}
    want |= {f"GF{i + 1}": GF[i, 0] for i in range(4)}
    want |= {f"Ld{i + 1}{j + 1}": Ld[i, j] for i in range(4) for j in range(3)}
    for name in ("lqg_arc.c", "lqg_marc.c", "lqg_pd.c"):
        text = (ROOT / "generated" / name).read_text()
        got = {k: float(v) for v, k in re.findall(r"([-+0-9.eE]+), /\* (\w+) \*/", text) if k in want}
        assert got.keys() == want.keys(), name
        bad = [k for k in want if got[k] != want[k]]
        assert not bad, f"{name}: {bad}"


def test_computed_lq_gain_is_correctly_rounded(cfg):
    d = lq.design(cfg)
    A, B, Q, R, N = d["A"], d["B"], d["Q"], d["R"], d["N"]
    with mp.workdps(60):
        Ri = mp.inverse(_m(R))
        Ab = _m(A) - _m(B) * Ri * _m(N).T
        Qb = _m(Q) - _m(N) * Ri * _m(N).T
        n = 4       # Ab and Qb at full precision: the Hamiltonian is built from them
        G = _m(B) * Ri * _m(B).T
        H = mp.zeros(8, 8)
        for i in range(n):
            for j in range(n):
                H[i, j], H[i, n + j], H[n + i, j], H[n + i, n + j] = Ab[i, j], -G[i, j], -Qb[i, j], -Ab[j, i]
        E, V = mp.eig(H)
        st = [k for k in range(8) if mp.re(E[k]) < 0]
        X1 = mp.matrix([[V[i, k] for k in st] for i in range(n)])
        X2 = mp.matrix([[V[n + i, k] for k in st] for i in range(n)])
        P = X2 * mp.inverse(X1)
        P = mp.matrix([[mp.re(P[i, j]) for j in range(n)] for i in range(n)])
        K = _double(Ri * (_m(B).T * P + _m(N).T))
    assert np.array_equal(d["computed"].K, K)
