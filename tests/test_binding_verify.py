"""The cffi binding and the closed-loop C-vs-CasADi equivalence."""
import numpy as np
import pytest

from codegen import binding, extension, simulate, verify


def test_build_is_cached(model, ext, monkeypatch):
    def no_compile(*a, **k):
        raise AssertionError("recompiled unchanged sources")
    monkeypatch.setattr(extension.cffi.FFI, "compile", no_compile)
    again = binding.load(model)
    assert again.path == ext.path


@pytest.mark.parametrize("law", ["arc", "marc"])
def test_step_and_batch_agree_with_casadi_step(model, ext, law):
    c = binding.Controller(ext, law)
    rng = np.random.default_rng(3)
    n = 400
    U = np.column_stack([1000 * np.sin(np.arange(n) * 0.05), 900 * np.sin(np.arange(n) * 0.05 - 0.2)
                         + rng.normal(0, 20, n), rng.normal(0, 0.1, n)])
    Y_batch = c.run(U)
    c.reset()
    Y_steps = np.array([c.step(u) for u in U])
    np.testing.assert_array_equal(Y_batch, Y_steps)
    # Independent: CasADi's own evaluation of the symbolic step, state carried in Python.
    b = model.block(law)
    p = [b.defaults()[n] for n in b.names("params")]
    x = list(simulate.initial_state(b, b.defaults()))
    ny = len(b.outputs)
    for k in range(n):
        res = [float(v) for v in b.step(*p, *x, *U[k])]
        np.testing.assert_array_equal(Y_batch[k], res[:ny])
        x = res[ny:]


def test_step_rows_are_their_own_across_blocks(ext):
    """step()'s rows come from blocks of _BLOCK rows: every returned row must keep its
    value after later steps and across the block boundary, and equal run()'s."""
    c = binding.Controller(ext, "marc")
    n = binding.Controller._BLOCK + 37
    t = np.arange(n) * 0.05
    U = np.column_stack([1000 * np.sin(t), 900 * np.sin(t - 0.2), 0.1 * np.cos(t)])
    Y_batch = c.run(U)
    c.reset()
    kept = [c.step(u) for u in U]
    np.testing.assert_array_equal(np.array(kept), Y_batch)
    c.reset()
    np.testing.assert_array_equal(c.step(U[0].reshape(3, 1)), Y_batch[0])    # any shape of 3 values
    with pytest.raises(ValueError):
        c.step(U[0, :2])


def test_parameters_are_runtime_values(ext):
    a, b = binding.Controller(ext, "arc"), binding.Controller(ext, "arc", params={"c1": 400.0})
    u = [50.0, 0.0, 0.0]
    ya, yb = a.step(u), b.step(u)
    i = a.output_names.index("u")
    assert yb[i] > 1.2 * ya[i] > 0      # a stiffer error gain, a larger correction
    with pytest.raises(KeyError):
        a.params["nonsense"] = 1.0


@pytest.mark.parametrize("law", ["arc", "marc"])
def test_closed_loop_c_matches_casadi(ext, law):
    rep = verify.verify_loop(ext, law, duration=1.0)
    assert rep.ok, verify.format_report(rep)
    assert rep.worst_rel <= 1e-12
    assert {r.signal for r in rep.rows} >= {"x.F_a", "ctrl.x_sp", "ctrl.theta_hat"}


def test_verification_detects_a_difference(ext):
    """The check can fail: a parameter changed in the C only must show up."""
    sim = binding.ClosedLoop(ext, "marc")
    loop = sim.loop
    E = verify.scenario(loop, loop.controller.defaults()["T"], 0.3)
    sim.controller.params["c1"] = sim.controller.params["c1"] * (1 + 1e-9)
    sim.reset()
    c = sim.run(E)
    ref = simulate.reference_run(loop, E)
    rows = verify.compare(loop.log_names(), c, ref)
    assert max(r.max_rel for r in rows) > 1e-12


def test_closed_loop_tracks_and_stays_finite(ext):
    sim = binding.ClosedLoop(ext, "arc")
    sim.plant.params["k_f"] = 0.0      # friction's k_f a_rel is a disturbance the law does not model
    T = sim.controller.params["T"]
    t = np.arange(int(2.0 / T)) * T
    E = np.zeros((t.size, 5))
    E[:, 0] = 1000 * np.sin(2 * np.pi * 2 * t)
    log = sim.run(E)
    assert np.all(np.isfinite(log))
    n = sim.log_names
    F, F_df = log[:, n.index("plant.F_m")], log[:, n.index("ctrl.F_df")]
    late = t > 1.0
    # A 2 Hz command is tracked within a few percent of its amplitude.
    assert np.sqrt(np.mean((F - F_df)[late] ** 2)) < 0.05 * 1000


def test_without_the_sampled_data_cap_appendix_a2_marc_loop_fails(ext):
    """The claim for kappa (docs/gaps.md): Appendix A.2's robust gain, uncapped, is unstable
    at the default sample period (the spool chatters between its limits and the
    swapping filters overflow, which the identifier reports as fault_id and survives
    by holding its state); capped (default kappa) the loop tracks."""
    def run(kappa):
        sim = binding.ClosedLoop(ext, "marc")
        sim.controller.params["kappa"] = kappa
        sim.reset()
        T = sim.controller.params["T"]
        t = np.arange(int(1.0 / T)) * T
        E = np.zeros((t.size, len(sim.exo_names)))
        E[:, 0] = 1000 * np.sin(2 * np.pi * 5 * t)
        log = sim.run(E)
        n = sim.log_names
        err = log[t > 0.5, n.index("plant.F_m")] - log[t > 0.5, n.index("ctrl.F_df")]
        sat = np.mean(np.abs(log[:, n.index("ctrl.x_sp")]) >= sim.controller.params["x_sp_max"])
        fault_id = bool(np.any(log[:, n.index("ctrl.fault_id")]))
        return np.all(np.isfinite(log)), float(np.sqrt(np.mean(err ** 2))), sat, fault_id
    finite, rms, sat, fault_id = run(0.5)
    assert finite and sat == 0.0 and rms < 0.05 * 1000 and not fault_id
    finite, rms, sat, fault_id = run(1e9)
    assert finite and sat > 0.3 and fault_id


def _cpu_has_fma() -> bool:
    try:
        return " fma " in f" {open('/proc/cpuinfo').read()} ".replace("\n", " ")
    except OSError:
        return False


@pytest.mark.slow
@pytest.mark.skipif(not _cpu_has_fma(), reason="no FMA on this CPU (x86-64 /proc/cpuinfo)")
def test_the_flags_are_what_makes_the_difference_zero(model):
    """With FMA contraction allowed the C no longer rounds as CasADi does: the
    difference becomes last-bit level (still within the tolerance), not zero."""
    fused = binding.load(model, cflags=("-std=c99", "-O2", "-march=native", "-ffp-contract=fast"))
    rep = verify.verify_loop(fused, "marc", duration=0.5)
    assert rep.ok and 0 < rep.worst_rel <= 1e-12, verify.format_report(rep)
