"""The kept digests of CasADi's reference runs (codegen/refcache.py): a verification
whose C log is the kept run's, bit for bit, skips CasADi; anything else runs it."""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from codegen import refcache, simulate, verify
from codegen.binding import ClosedLoop


@pytest.fixture()
def counted(monkeypatch, tmp_path):
    """refcache in tmp_path; the number of CasADi reference runs made."""
    monkeypatch.setattr(refcache, "folder", lambda: tmp_path / "reference")
    runs = []
    real = simulate.reference_run

    def run(*a, **k):
        runs.append(1)
        return real(*a, **k)
    monkeypatch.setattr(simulate, "reference_run", run)
    return runs


def _key(loop, E, pp, pc) -> str:
    return refcache.key(*simulate.reference_inputs(loop, E, pp, pc))


def _inputs(ext, name):
    sim = ClosedLoop(ext, name)
    E = verify.scenario(sim.loop, sim.loop.controller.defaults()["T"], 0.2)
    sim.reset()
    return sim.loop, E, sim.plant.params.as_dict(), sim.controller.params.as_dict(), sim.run(E)


def test_a_warm_verification_takes_the_kept_run_and_reports_the_same(ext, counted):
    cold = verify.verify_loop(ext, "marc")
    assert len(counted) == 1 and cold.ok and cold.worst_rel == 0.0
    warm = verify.verify_loop(ext, "marc")
    assert len(counted) == 1                     # CasADi did not run again
    assert warm == cold


def test_a_log_that_differs_by_one_ulp_gets_casadis_run(ext, counted):
    loop, E, pp, pc, c = _inputs(ext, "pd")
    ref = verify.reference(loop, E, pp, pc, c)
    assert len(counted) == 1 and np.array_equal(ref, c)
    bad = c.copy()
    bad[len(bad) // 2, 0] = np.nextafter(bad[len(bad) // 2, 0], np.inf)
    got = verify.reference(loop, E, pp, pc, bad)
    assert len(counted) == 2 and got is not bad and np.array_equal(got, c)
    # so the comparison sees the ulp
    assert max(r.max_abs for r in verify.compare(loop.log_names(), bad, got)) > 0


def test_the_key_follows_casadi_the_function_the_parameters_and_the_record(ext, monkeypatch):
    loop, E, pp, pc, _ = _inputs(ext, "pd")
    k = _key(loop, E, pp, pc)
    assert _key(loop, E, pp, pc) == k
    assert _key(loop, E, pp, {**pc, "kp": pc["kp"] * (1 + 2 ** -52)}) != k
    E2 = E.copy()
    E2[-1, 0] += 1e-9
    assert _key(loop, E2, pp, pc) != k
    # the same signature and inputs, another function (its last state changed)
    f = simulate.loop_step(loop)
    ins = [f.mx_in(i) for i in range(f.n_in())]
    outs = f(*ins)
    g = ca.Function("g", ins, [outs[0], outs[1] + 1e-300, *outs[2:]])
    monkeypatch.setattr(simulate, "loop_step", lambda _loop: g)
    assert _key(loop, E, pp, pc) != k
    monkeypatch.undo()
    monkeypatch.setattr(refcache.ca, "__version__", "0.0.0")
    assert _key(loop, E, pp, pc) != k


def test_a_damaged_entry_is_no_entry(ext, counted):
    loop, E, pp, pc, c = _inputs(ext, "pd")
    k = _key(loop, E, pp, pc)
    refcache.folder().mkdir(parents=True)
    (refcache.folder() / k).write_text("not a digest\n")
    assert refcache.known(k) is None
    assert np.array_equal(verify.reference(loop, E, pp, pc, c), c) and len(counted) == 1
    assert refcache.known(k) == refcache.digest(c)
    assert refcache.prune(0) == 1 and refcache.known(k) is None


def test_prune_keeps_the_newest_and_removes_a_killed_writers_tmp_files(monkeypatch, tmp_path):
    import os
    import time
    monkeypatch.setattr(refcache, "folder", lambda: tmp_path / "reference")
    for i in range(3):
        refcache.remember(f"{i:064x}", f"{i + 10:064x}")
        p = refcache.folder() / f"{i:064x}"
        os.utime(p, (1000.0 + i, 1000.0 + i))        # the order of writing, whatever the clock
    old, new = refcache.folder() / ".tmp-old", refcache.folder() / ".tmp-new"
    old.write_text("0" * 64)
    new.write_text("1" * 64)
    os.utime(old, (time.time() - 2 * refcache.STALE_TMP_S,) * 2)
    assert refcache.prune(2) == 1
    assert [p.name for p in refcache.entries()] == [f"{1:064x}", f"{2:064x}"]
    assert not old.exists() and new.exists()           # a live writer's file stays
    assert refcache.prune(0) == 2 and not new.exists() and refcache.entries() == []
