"""The MARC identifier (models/marc.py, docs/identifier.md) on the rig it is built for.

- the one-sensor swapping identity e_1 = Omega theta_tilde + k_f_tilde zeta + small
  holds on a noise-free rig (estimates frozen), so what drives the estimates is the
  parameter error and not an unmodelled path;
- LQ-MARC on the default rig (valve lag, friction, noise, the paper's road) converges
  to theta_1 and k_f from below and from above;
- a non-finite internal state raises fault_id and holds the identifier's state;
- the two-sensor marc_pf identifies the rig's friction.
"""
import numpy as np
import pytest
from scipy.signal import lfilter

from codegen import binding, exogenous, spec
from codegen.experiments import signals
from codegen.exogenous import disturbance, noise
from codegen.experiments.rig import Rig


def _lowpassed(rng, n, T, scale):
    a = np.exp(-2 * np.pi * 10 * T)          # white noise through a 10 Hz low-pass
    return lfilter([1 - a], [1, -a], rng.standard_normal(n)) * scale


def _frozen(ext, theta_hat0, k_f_hat0, lag, seconds=10.0, **ctrl):
    """The one-sensor marc force loop, noise-free, adaptation off; the log by name."""
    sim = binding.ClosedLoop(ext, "marc")
    c, p = sim.controller.params, sim.plant.params
    c["theta_hat0"], c["k_f_hat0"], c["adapt"] = theta_hat0, k_f_hat0, 0.0
    p["valve_lag"] = 1.0 if lag else 0.0
    c["tau"] = p["tau"] if lag else 1e-9    # the identifier's valve model: none without lag
    for k, v in ctrl.items():
        c[k] = v
    sim.reset()
    T = c["T"]
    n = int(seconds / T)
    rng = np.random.default_rng(4)
    E = np.zeros((n, len(sim.exo_names)))
    E[:, sim.exo_names.index("F_d")] = _lowpassed(rng, n, T, 3000.0)
    E[:, sim.exo_names.index("xr_dot")] = _lowpassed(rng, n, T, 0.8)
    log = sim.run(E)
    return {k: log[:, i] for i, k in enumerate(sim.log_names)}, p


def _rms(x):
    return float(np.sqrt(np.mean(np.square(x))))


def test_swapping_identity_at_the_truth(ext):
    """Estimates frozen at the rig's theta_1 and k_f: e_1 is only the small remainder
    (the force's change within a sample), not the 100 N an unmodelled friction path
    through the orifice or an unmodelled valve lag would leave."""
    sim = binding.ClosedLoop(ext, "marc")
    theta_1 = sim.plant.params["beta"] / sim.controller.params["beta"]
    k_f = sim.plant.params["k_f"]
    assert k_f > 0
    res = {}
    for lag in (False, True):
        L, _ = _frozen(ext, theta_1, k_f, lag)
        res[lag] = (_rms(L["ctrl.e1"]), _rms(L["ctrl.z1"]))
    print(f"frozen at the truth: RMS e1 / RMS z1 without lag {res[False][0]:.3g} / {res[False][1]:.3g} N, "
          f"with lag (reported, not asserted) {res[True][0]:.3g} / {res[True][1]:.3g} N")
    assert res[False][0] <= 0.1 * res[False][1]


def test_swapping_identity_off_the_truth(ext):
    """Estimates frozen off the truth: e_1 - (Omega theta_tilde + k_f_tilde zeta) is
    at most 10 % of e_1 (without the orifice path chi in zeta it is about 30 %)."""
    sim = binding.ClosedLoop(ext, "marc")
    theta_1 = sim.plant.params["beta"] / sim.controller.params["beta"]
    k_f = sim.plant.params["k_f"]
    theta_hat, k_f_hat = 0.9 * theta_1, 0.8 * k_f
    out = {}
    for lag in (False, True):
        L, _ = _frozen(ext, theta_hat, k_f_hat, lag)
        e1 = L["ctrl.e1"]
        r = e1 - (theta_1 - theta_hat) * L["xc.Omega"] - (k_f - k_f_hat) * L["ctrl.zeta"]
        out[lag] = (_rms(r), _rms(e1))
    print(f"frozen off the truth: RMS residual / RMS e1 without lag {out[False][0]:.3g} / "
          f"{out[False][1]:.3g} N, with lag (reported) {out[True][0]:.3g} / {out[True][1]:.3g} N")
    assert out[False][1] > 1.0                      # the errors are visible in e_1
    assert out[False][0] <= 0.1 * out[False][1]


@pytest.fixture(scope="module")
def rig(cfg):
    return Rig.load(cfg)


def _lq_marc(rig, theta_hat0, seconds, seed=9):
    """LQ-MARC on the default rig and the paper's road (as `marc-codegen experiments`)."""
    cfg, T = rig.cfg, rig.T
    n = int(round(seconds / T))
    road = exogenous.paper_road_velocity(seconds, T, seed=seed)
    exo = {"xr_dot": road, "d": disturbance(np.arange(n) * T)}
    nz, _ = noise(rig.sim("lq_marc").exo_names, n, 31 + seed)
    return rig.run("lq_marc", exo | nz, n, ctrl_params={"theta_hat0": theta_hat0})


@pytest.mark.parametrize("start", [0.5, 1.8])
def test_lq_marc_converges_on_the_default_rig(rig, start):
    cfg = rig.cfg
    theta_1 = cfg["rig"]["beta"] / cfg["actuator"]["beta"]
    k_f = cfg["rig"]["k_f"]
    log = _lq_marc(rig, start * theta_1, 40.0)
    th, kf = log["theta_hat"], log["k_f_hat"]
    assert th[0] == pytest.approx(start * theta_1)
    assert abs(th[-1] / theta_1 - 1) < 0.05
    assert abs(kf[-1] / k_f - 1) < 0.05
    assert not np.any(log["fault_id"])


def test_non_finite_identifier_state_raises_the_fault_and_holds(ext):
    """With the sampled-data cap off and a tiny eps the robust gain makes |A_z| T > 2:
    the swapping filters grow until they overflow.  The identifier's state is then
    held (theta_hat does not jump to a bound, nothing becomes NaN) and fault_id is 1."""
    L, _ = _frozen(ext, 1.0, 1e4, lag=False, seconds=2.0, kappa=1e12, eps11=1e-3, eps12=1e-3)
    fid = L["ctrl.fault_id"]
    assert fid[0] == 0 and fid.any()
    bad = np.flatnonzero(fid[:-1] != 0)              # faulty steps k (state k -> k + 1)
    from codegen.models import marc
    for name in marc.states(one=True):
        x = L["xc." + name]
        assert np.all(np.isfinite(x)), name
        assert np.all(x[bad + 1] == x[bad]), name    # held over every faulty step
    th = L["xc.theta_hat"]
    assert np.all(th == th[0])                       # adaptation off: never moved to a bound


def test_two_sensor_marc_identifies_the_rig_friction(ext):
    """With the law on the fluid force and e_1 on the load cell (marc_pf), Eq. (19)-(23)
    hold as printed: k_f_hat converges to the rig's k_f, valve lag and noise included."""
    sim = binding.ClosedLoop(ext, "marc_pf")
    sim.reset()
    T = sim.controller.params["T"]
    n = int(20.0 / T)
    rng = np.random.default_rng(2)
    E = np.zeros((n, len(sim.exo_names)))
    col = sim.exo_names.index
    E[:, col("F_d")] = _lowpassed(rng, n, T, 3000.0)
    E[:, col("xr_dot")] = _lowpassed(rng, n, T, 0.8)
    for name in ("n_F", "n_Fm", "n_v"):
        E[:, col(name)] = spec.noise_std(name) * rng.standard_normal(n)
    log = sim.run(E)
    k_f = sim.plant.params["k_f"]
    k_f_hat = log[:, sim.log_names.index("ctrl.k_f_hat")]
    assert k_f_hat[0] == sim.controller.params["k_f_hat0"] != k_f
    assert abs(k_f_hat[-1] - k_f) < 0.05 * k_f
