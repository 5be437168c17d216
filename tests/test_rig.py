"""The simulated rig: RK4 sub-stepping converged, force balance, no NaN beyond stall."""
import numpy as np
import pytest

from codegen import binding, config, generate, simulate
from codegen.models import suspension


def _force_loop_record(sim, duration=1.0):
    T = sim.controller.params["T"]
    t = np.arange(int(duration / T)) * T
    E = np.zeros((t.size, len(sim.exo_names)))
    E[:, sim.exo_names.index("F_d")] = 1500 * np.sin(2 * np.pi * 8 * t)
    E[:, sim.exo_names.index("xr_dot")] = 0.1 * np.sin(2 * np.pi * 11 * t)   # wheel hop
    return E


@pytest.mark.slow
def test_default_substeps_are_converged():
    """Halving the RK4 step (4 -> 16 sub-steps) changes the closed loop by far less than
    the sensor noise level: the default sub-stepping is fine enough for the rig."""
    logs = {}
    for n in (4, 16):
        cfg = config.load(None, {"rig": {"substeps": n}})
        sim = binding.ClosedLoop(binding.load(generate.build_model(cfg)), "arc")
        logs[n] = sim.run(_force_loop_record(sim))
        names = sim.log_names
    for sig, tol in (("x.F_a", 0.1), ("x.stroke", 1e-6), ("x.v_c", 1e-5)):
        j = names.index(sig)
        assert np.max(np.abs(logs[4][:, j] - logs[16][:, j])) < tol, sig


def test_plant_update_matches_the_linear_model_when_the_actuator_is_frozen(model):
    """With the spool closed, no friction and k_p = 0, F_a changes only by beta k1 v_rel;
    over one tiny step the rig's suspension follows Eq. (3)'s linear matrices."""
    P = model.plant
    h = 1e-7
    p = P.defaults() | {"k_f": 0.0, "T": h}
    x = dict(zip(P.names("state"), [0.002, 0.1, -0.01, -0.05, 300.0, 0.0]))
    u = {"x_sp_cmd": 0.0, "xr_dot": 0.2, "d": 0.0}
    xn = [float(v) for v in P.update(*[p[n] for n in P.names("params")], *x.values(), *u.values())]
    m = suspension.linear_matrices(config.load()["suspension"])
    X = np.array(list(x.values())[:4])
    dX = m["A"] @ X + m["B"][:, 0] * x["F_a"] + m["G"][:, 0] * u["xr_dot"]
    # The difference quotient carries the O(h) curvature (F_a' = beta k1 v_rel ~ 5e4 N/s
    # moves x_c'' by ~1e-5 relative over h): 1e-4 is well above that, far below any slip.
    np.testing.assert_allclose((np.array(xn[:4]) - X) / h, dX, rtol=1e-4, atol=1e-9)
    F_rate = (xn[4] - x["F_a"]) / h
    k1 = p["k_as"] * p["A_p"] ** 2 / p["V"]
    assert F_rate == pytest.approx(p["beta"] * k1 * (x["v_w"] - x["v_c"]), rel=1e-4)


def test_rig_outputs_are_finite_beyond_stall(model):
    P = model.plant
    p = [P.defaults()[n] for n in P.names("params")]
    stall = P.defaults()["A_p"] * P.defaults()["P_s"]
    x = [0.0, 0.0, 0.0, 0.0, 3 * stall, 1e-3]
    for _ in range(50):
        x = [float(v) for v in P.update(*p, *x, 1e-3, 0.0, 0.0)]
    assert all(np.isfinite(x))


def test_closed_loop_configure_sets_defaults_then_given_and_resets():
    from codegen import binding, config, generate
    ext = binding.load(generate.build_model(config.load()))
    sim = binding.ClosedLoop(ext, "lqg_marc")
    E = sim.exogenous({"xr_dot": 0.1, "n_F": np.arange(5.0)}, 5)
    assert E.shape == (5, len(sim.exo_names))
    assert list(E[:, sim.exo_names.index("n_F")]) == [0, 1, 2, 3, 4]
    assert not E[:, sim.exo_names.index("d")].any() and (E[:, sim.exo_names.index("xr_dot")] == 0.1).all()
    first = sim.run(E).copy()
    sim.configure(controller={"c1": 2.0 * sim.controller.params["c1"]}, plant={"k_f": 0.0})
    assert sim.plant.params["k_f"] == 0.0
    sim.run(E)
    sim.configure()                        # back to the defaults, state reset
    assert sim.plant.params["k_f"] == sim.loop.plant.defaults()["k_f"]
    assert sim.run(E).tobytes() == first.tobytes()
    with pytest.raises(KeyError):
        sim.configure(plant={"no_such": 1.0})
