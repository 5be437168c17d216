"""The full car (codegen/models/car.py, codegen/car/): the 7-DOF model against one
written out by hand, the [vehicle] rules, the modal design and its gate, and the
correctness anchor: a body of four point masses over four identical corners on
identical roads is the quarter car (passive, LQ-ideal, LQ-ARC and LQ-MARC)."""
import numpy as np
import pytest

from codegen import binding, cli, config, exogenous, generate, spec
from codegen.car import design, vehicle
from codegen.car import spec as car_spec
from codegen.mainloop import baselines, lq
from codegen.models import car

T = 2.0e-4


def _car_by_hand(p, g):
    """The linear 7-DOF car written out by hand: per corner (x_r - x_w, x_w', x_w - x_c),
    then (v_z, w_pitch, w_roll); inputs corner forces F and road velocities r."""
    ms = g["M"]
    a, b = g["cg_x"], g["wheelbase"] - g["cg_x"]
    lever = {"fl": (a, g["track_front"] / 2), "fr": (a, -g["track_front"] / 2),
             "rl": (-b, g["track_rear"] / 2), "rr": (-b, -g["track_rear"] / 2)}
    A, B, G = np.zeros((15, 15)), np.zeros((15, 4)), np.zeros((15, 4))
    inertia = (ms, g["I_pitch"], g["I_roll"])
    for i, c in enumerate(("fl", "fr", "rl", "rr")):
        x, y = lever[c][0], lever[c][1] - g["cg_y"]
        t, w, s = 3 * i, 3 * i + 1, 3 * i + 2
        arm = (1.0, x, y)                       # v_c = v_z + x w_pitch + y w_roll
        A[t, w], G[t, i] = -1.0, 1.0            # tyre' = r - v_w
        A[s, w] = 1.0                           # stroke' = v_w - v_c
        for j in range(3):
            A[s, 12 + j] = -arm[j]
        mus = p["m_us"]
        A[w, s], A[w, t] = -p["k_s"] / mus, p["k_us"] / mus
        A[w, w] = -(p["c_s"] + p["c_us"]) / mus
        for j in range(3):
            A[w, 12 + j] = p["c_s"] * arm[j] / mus
        B[w, i], G[w, i] = -1 / mus, p["c_us"] / mus
        # strut force f = k_s stroke + c_s (v_w - v_c) + F on the body
        for j in range(3):
            A[12 + j, s] += arm[j] * p["k_s"] / inertia[j]
            A[12 + j, w] += arm[j] * p["c_s"] / inertia[j]
            for k in range(3):
                A[12 + j, 12 + k] -= arm[j] * p["c_s"] * arm[k] / inertia[j]
            B[12 + j, i] = arm[j] / inertia[j]
    return A, B, G


def test_the_linear_car_is_the_one_written_by_hand():
    cfg = config.load_dict({"vehicle": {"cg_x": 1.1, "cg_y": 0.05, "track_rear": 1.6, "I_roll": 420.0}})
    g = vehicle.geometry(cfg)
    lin = design.linear_model(cfg)
    A, B, G = _car_by_hand(cfg["suspension"], g)
    for got, want in ((lin["A"], A), (lin["B"], B), (lin["G"], G)):
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-9)


def test_distribution_gives_the_modal_commands_without_warp():
    g = vehicle.geometry(config.load_dict({"vehicle": {"cg_x": 1.0, "track_rear": 1.7, "cg_y": -0.1}}))
    D, Gm = car.distribution(g), car.generalised(g)
    np.testing.assert_allclose(Gm @ D, np.eye(3), atol=1e-14)
    warp = np.linalg.svd(Gm)[2][-1]             # the corner-force pattern that moves no mode
    np.testing.assert_allclose(warp @ D, 0.0, atol=1e-14)


def test_static_loads_sum_to_the_body_and_balance_the_moments():
    cfg = config.load_dict({"vehicle": {"cg_x": 1.0, "cg_y": 0.1}})
    g = vehicle.geometry(cfg)
    m = np.array([vehicle.static_mass(cfg, c) for c in car.CORNERS])
    xs, ys = car.lever_arms(g)
    assert m.sum() == pytest.approx(g["M"], rel=1e-14)
    assert m @ np.array(xs) == pytest.approx(0.0, abs=1e-10)
    assert m @ np.array(ys) == pytest.approx(0.0, abs=1e-10)
    # the defaults: the CG in the middle, each corner carries the quarter car's m_s
    d = config.load()
    assert [vehicle.static_mass(d, c) for c in car.CORNERS] == [d["suspension"]["m_s"]] * 4


# --- [vehicle] rules: one line, exit 2, nothing written ---------------------------------
BAD = [
    ("wheelbase", "[vehicle]\nwheelbase = 0.0\n", "vehicle.wheelbase", "must be > 0"),
    ("track", "[vehicle]\ntrack_rear = -1.5\n", "vehicle.track_rear", "must be > 0"),
    ("cg outside", "[vehicle]\ncg_x = 2.8\n", "vehicle.cg_x", "between the axles"),
    ("cg behind front axle", "[vehicle]\ncg_x = -0.2\n", "vehicle.cg_x", "between the axles"),
    ("cg beside the wheels", "[vehicle]\ncg_y = 0.8\n", "vehicle.cg_y", "between the wheels"),
    ("pitch inertia", "[vehicle]\nI_pitch = 0.0\n", "vehicle.I_pitch", "must be > 0"),
    ("roll inertia", "[vehicle]\nI_roll = -385.0\n", "vehicle.I_roll", "must be > 0"),
    ("mass", "[vehicle]\nM = 0.0\n", "vehicle.M", "must be > 0"),
    ("body rate", "[codegen]\nsystems = \"car\"\n[vehicle]\nT_body = 7.0e-4\n", "vehicle.T_body",
     "integer multiple of sample.T"),
    ("body rate faster", "[codegen]\nsystems = \"car\"\n[vehicle]\nT_body = 1.0e-4\n", "vehicle.T_body",
     "integer multiple of sample.T"),
    ("force rate", "[codegen]\nsystems = \"car\"\n[sample]\nT = 3.0e-4\n", "vehicle.T_body",
     "integer multiple of sample.T"),
    ("no such corner", "[vehicle.corners.fm]\nbeta = 3.0e7\n", "vehicle.corners.fm", "no such corner"),
    ("no such key", "[vehicle.corners.rr]\nm_s = 300.0\n", "vehicle.corners.rr.m_s", "not a value a corner"),
    ("corner value", "[vehicle.corners.rl]\nbeta = -1.0\n", "vehicle.corners.rl.beta", "must be > 0"),
    ("corner type", "[vehicle.corners.fr]\nk_f = \"lots\"\n", "vehicle.corners.fr.k_f", "finite number"),
    ("corners not a table", "[vehicle]\ncorners = 3\n", "vehicle.corners", "must be a table"),
    ("systems", "[codegen]\nsystems = \"truck\"\n", "codegen.systems", "must be one of"),
    ("unstable body rate", "[codegen]\nsystems = \"car\"\n[vehicle]\nT_body = 0.04\n", "vehicle.T_body",
     "is unstable"),
    ("corner rig RK4", "[codegen]\nsystems = \"car\"\n[vehicle.corners.fl]\nk_us = 1.5e11\n", "vehicle.corners.fl",
     "sample-period check"),
]


@pytest.mark.parametrize("name,text,key,rule", BAD, ids=[b[0] for b in BAD])
def test_bad_vehicle_input_is_refused(tmp_path, capsys, name, text, key, rule):
    bad = tmp_path / "car.toml"
    bad.write_text(text)
    out = tmp_path / "out"
    code = cli.main(["build", "--config", str(bad), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2, err
    assert len(err) == 1 and err[0].startswith("marc-codegen: error: ") and len(err[0]) <= 300, err
    assert key in err[0] and rule in err[0], err[0]
    assert not out.exists() and not list(tmp_path.glob(".*stage*"))


def test_good_overrides_are_taken_by_the_corner():
    cfg = config.load_dict({"vehicle": {"corners": {"rr": {"beta": 3.5e7, "k_f": 14000.0}, "fl": {"tau": 0.006}}}})
    rr, fl, fr = (vehicle.corner_rig(cfg, c) for c in ("rr", "fl", "fr"))
    assert (rr["beta"], rr["k_f"], fl["tau"]) == (3.5e7, 14000.0, 0.006)
    assert fr == vehicle.corner_rig(config.load(), "fr")
    assert "{rr = {beta = 35000000.0, k_f = 14000.0}, fl = {tau = 0.006}}" in [
        r["value"] for s in config.toml_sections(cfg) for r in s["rows"] if r["key"] == "corners"]


def test_a_quarter_car_sample_period_need_not_suit_the_body_loop():
    assert config.load_dict({"sample": {"T": 3.0e-4}})["sample"]["T"] == 3.0e-4


def test_the_body_divisor():
    assert vehicle.divisor(config.load()) == 5
    assert vehicle.divisor(config.load_dict({"vehicle": {"T_body": 2.0e-4}})) == 1
    with pytest.raises(config.ConfigError, match="vehicle.T_body: must be an integer multiple"):
        vehicle.divisor(config.load_dict({"sample": {"T": 3.0e-4}}))
    # 0.0006 / 0.0002 is 2.9999999999999996 in double: an integer multiple all the same
    assert vehicle.body_divisor(6e-4, 2e-4) == 3


# --- the design and its gate ---------------------------------------------------------------
def test_the_default_design_passes_the_gate_and_a_slow_body_loop_does_not():
    cfg = config.load()
    d = design.compute(cfg)
    design.gate(cfg, d, ["lq", "sky"], [car_spec.ARC, car_spec.MARC])
    for main in ("lq", "sky"):
        assert design.spectral_radius(d, main, T, 62.0) < 1
    slow = config.load_dict({"vehicle": {"T_body": 0.04}})
    with pytest.raises(config.ConfigError, match=r"^vehicle.T_body: the lq body loop sampled every 200 "):
        design.gate(slow, design.compute(slow), ["lq"], [car_spec.ARC])
    design.gate(slow, design.compute(slow), ["sky"], [car_spec.ARC])     # skyhook is still stable there


def test_the_modal_lq_is_optimal_for_the_body_modes():
    """The gain is the LQ of the modal subsystem: perturbing it raises the cost J of
    the closed loop from a random start (the Lyapunov cost of A - B D K)."""
    cfg = config.load_dict({"vehicle": {"cg_x": 1.2, "track_rear": 1.6}})
    d = design.compute(cfg)
    mp, m = d.modal, design.N_MODAL
    Ti = mp["Ti"]
    Q, R, N = Ti.T @ d.Q @ Ti, d.R, Ti.T @ d.N
    Q, N = Q[:m, :m], N[:m]
    import scipy.linalg

    def cost(K):
        Acl = mp["A"] - mp["B"] @ K
        W = Q - N @ K - K.T @ N.T + K.T @ R @ K
        return np.trace(scipy.linalg.solve_continuous_lyapunov(Acl.T, -W))
    K = (d.K @ Ti)[:, :m]
    j0 = cost(K)
    rng = np.random.default_rng(0)
    for _ in range(5):
        assert cost(K * (1 + 1e-3 * rng.standard_normal(K.shape))) > j0
    np.testing.assert_allclose((d.K @ Ti)[:, m:], 0.0, atol=1e-9 * np.max(np.abs(d.K)))


# --- the correctness anchor ----------------------------------------------------------------
def _point_mass_car(**extra):
    """Four point masses at the corners (I_pitch = M a b, I_roll = M (t/2)^2), the body
    loop at the force loops' rate, the quarter car's computed LQ gain."""
    q = config.load()
    M = 4 * q["suspension"]["m_s"]
    v = q["vehicle"]
    a, b, t = v["cg_x"], v["wheelbase"] - v["cg_x"], v["track_front"]
    return config.load_dict({"mainloop": {"gain": "computed"}, "codegen": {"systems": "car"},
                             "vehicle": {"M": M, "I_pitch": M * a * b, "I_roll": M * (t / 2) ** 2, "T_body": T},
                             **extra})


QUARTER = config.load_dict({"mainloop": {"gain": "computed"}})
ANCHOR_TOL = 1e-9        # relative to the signal's largest value: rounding, not modelling


def _close(got, want, what):
    scale = np.max(np.abs(want))
    err = np.max(np.abs(np.asarray(got) - np.asarray(want)))
    assert scale > 0 and err <= ANCHOR_TOL * scale, f"{what}: {err:.3g} against {scale:.3g}"


def test_anchor_heave_gain_is_the_quarter_cars():
    d = design.compute(_point_mass_car())
    Kq = lq.design(QUARTER)["K"][0]
    # each corner gets u_heave / 4 = -K_heave X / 4: with the four corners alike, the
    # quarter car's -Kq X when K_heave is Kq on each corner's X and 4 Kq4 on v_z
    assert np.all(d.D[:, 0] == 0.25)
    for i in range(4):
        np.testing.assert_allclose(d.K[0, 3 * i:3 * i + 3], Kq[:3], rtol=1e-12)
    np.testing.assert_allclose(d.K[0, 12], 4 * Kq[3], rtol=1e-12)
    np.testing.assert_allclose(d.K[0, 13:], 0.0, atol=1e-9 * Kq[3])


@pytest.mark.parametrize("which", ["passive", "LQ-ideal"])
def test_anchor_linear_baselines(which):
    cfg = _point_mass_car()
    if which == "passive":
        q, c = baselines.passive(QUARTER), design.passive(cfg).common_road()
    else:
        q = baselines.lq_ideal(QUARTER, lq.design(QUARTER)["K"])
        c = design.lq_ideal(cfg, design.compute(cfg)).common_road()
    f = np.geomspace(0.3, 30.0, 25)
    hq, hc = q.frequency_response(f), c.frequency_response(f)
    r = exogenous.iso8608_velocity(4.0, 1e-3, "C", 20.0, seed=3)
    yq, yc = q.simulate(r, 1e-3), c.simulate(r, 1e-3)
    for corner in car.CORNERS:
        for o in ("acc_c", "tyre", "stroke") + (("F",) if which != "passive" else ()):
            _close(hc[f"{corner}_{o}"], hq[o], f"{which} {corner} {o} frequency response")
            _close(yc[f"{corner}_{o}"], yq[o], f"{which} {corner} {o} on a road")
    assert np.max(np.abs(hc["acc_pitch"])) < 1e-12 * np.max(np.abs(hc["acc_z"]))


@pytest.fixture(scope="module")
def anchor_loops():
    """The quarter car's lq_arc, lq_marc and the point-mass car's, compiled."""
    qm = generate.build_model(QUARTER, (spec.get("lq_arc"), spec.get("lq_marc")))
    cm = generate.build_model(_point_mass_car(), (car_spec.BY_NAME["car_lq_arc"], car_spec.BY_NAME["car_lq_marc"]))
    return binding.load(qm), binding.load(cm)


@pytest.mark.parametrize("quarter,full", [("lq_arc", "car_lq_arc"), ("lq_marc", "car_lq_marc")])
def test_anchor_generated_closed_loop(anchor_loops, quarter, full):
    """The generated C of both: the same road, disturbance and sensor noise at every
    corner as on the quarter car; every corner's signals are the quarter car's."""
    qext, cext = anchor_loops
    n = int(round(3.0 / T))
    road = exogenous.iso8608_velocity(3.0, T, "C", 20.0, seed=4)
    sig = {"xr_dot": road, "d": exogenous.disturbance(np.arange(n) * T)}
    rng = np.random.default_rng(5)
    for name, s in (("n_F", 5.0), ("n_v", 1e-3), ("n_X1", 1e-5), ("n_X2", 1e-3), ("n_X3", 1e-4), ("n_X4", 1e-3)):
        sig[name] = s * rng.standard_normal(n)
    qs = binding.ClosedLoop(qext, quarter)
    qlog = qs.run(qs.exogenous(sig, n))
    cs = binding.ClosedLoop(cext, full)
    csig = {"n_v_z": sig["n_X4"]}
    for c in car.CORNERS:
        csig |= {f"xr_dot_{c}": sig["xr_dot"], f"d_{c}": sig["d"], f"n_F_{c}": sig["n_F"],
                 f"n_v_{c}": sig["n_v"], f"n_X1_{c}": sig["n_X1"], f"n_X2_{c}": sig["n_X2"],
                 f"n_X3_{c}": sig["n_X3"]}
    clog = cs.run(cs.exogenous(csig, n))
    qc = {k: j for j, k in enumerate(qs.log_names)}
    cc = {k: j for j, k in enumerate(cs.log_names)}
    checked = 0
    for c in car.CORNERS:
        for qname, cname in (("plant.acc_c", f"plant.{c}_acc_c"), ("plant.stroke", f"plant.{c}_stroke"),
                             ("plant.tyre", f"plant.{c}_tyre"), ("plant.F_m", f"plant.{c}_F_m"),
                             ("ctrl.F_d", f"ctrl.{c}_F_d"), ("ctrl.x_sp", f"ctrl.{c}_x_sp"),
                             ("ctrl.z1", f"ctrl.{c}_z1"), ("ctrl.theta_hat", f"ctrl.{c}_theta_hat")):
            _close(clog[:, cc[cname]], qlog[:, qc[qname]], f"{full} {cname}")
            checked += 1
    assert checked == 32
    assert np.max(np.abs(clog[:, cc["plant.acc_pitch"]])) < 1e-9 * np.max(np.abs(clog[:, cc["plant.acc_z"]]))


# --- the generated car systems: build, multi-rate, FMU ---------------------------------------
CAR_TOML = '[codegen]\nsystems = "car"\n'


@pytest.fixture(scope="module")
def car_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("car") / "car.toml"
    path.write_text(CAR_TOML)
    return path


@pytest.fixture(scope="module")
def car_model(car_file):
    return generate.build_model(config.load(car_file))


@pytest.fixture(scope="module")
def car_ext(car_model):
    return binding.load(car_model)


def test_build_generates_and_verifies_the_car_systems(car_file, car_ext, tmp_path, capsys):
    """marc-codegen build with [codegen] systems = "car": every car system's closed loop
    (body loop at 1 kHz over force loops at 5 kHz) matches CasADi bit for bit."""
    out = tmp_path / "gen"
    assert cli.main(["build", "--config", str(car_file), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    for s in car_spec.SYSTEMS:
        assert f"sim_{s.name}: generated C (double) vs CasADi, 10000 steps -> OK (worst relative 0," in text
        assert (out / f"{s.name}.c").exists() and (out / f"{s.name}.h").exists()
    assert (out / "car.c").exists() and not (out / "marc.c").exists()
    assert "valve_write(3U, y.rr_i_sv);" in (out / "example_main.c").read_text()


def test_car_files_are_deterministic(car_model):
    assert generate.render_files(car_model) == generate.render_files(car_model)


def test_the_body_loop_runs_every_n_body_samples_and_holds(car_ext):
    """The rate transition: u changes only at the body samples (every T_body / T = 5
    force samples), there it is -K X of that sample's inputs, in between it is held; each
    corner's F_d is D u."""
    sim = binding.ClosedLoop(car_ext, "car_lq_arc")
    loop = sim.loop
    E = loop.scenario(loop, T, 0.2)
    log = sim.run(E)
    col = {k: j for j, k in enumerate(sim.log_names)}
    ctrl = car_ext.model.block("car_lq_arc")
    p = ctrl.defaults()
    K = np.array([[p[f"K_{m}_{s}"] for s in car.state_names()] for m in car.MODES])
    D = np.array([[p[f"D_{c}_{m}"] for m in car.MODES] for c in car.CORNERS])
    # the controller's inputs: the rig's outputs plus the noise, as the loop sums them
    exo = {s.name: E[:, i] for i, s in enumerate(loop.exo)}
    inputs = {dst: sum(exo[t.name] if t.source == "exo" else log[:, col[f"plant.{t.name}"]] for t in terms)
              for dst, terms in loop.controller_inputs}
    X = np.column_stack([inputs[f"{c}_X{k}"] for c in car.CORNERS for k in (1, 2, 3)]
                        + [inputs[s] for s in car.BODY])
    u = np.column_stack([log[:, col[f"ctrl.u_{m}"]] for m in car.MODES])
    phase = log[:, col["xc.phase"]]
    assert list(phase[:11]) == [0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0]
    body = np.flatnonzero(phase == 0)
    np.testing.assert_allclose(u[body], -X[body] @ K.T, rtol=1e-9, atol=1e-9 * np.max(np.abs(u)))
    for k in range(len(u)):
        if phase[k] != 0:
            assert np.array_equal(u[k], u[k - 1])           # held, bit for bit
    F_d = np.column_stack([log[:, col[f"ctrl.{c}_F_d"]] for c in car.CORNERS])
    np.testing.assert_allclose(F_d, u @ D.T, rtol=1e-12, atol=1e-9 * np.max(np.abs(F_d)))
    assert np.max(np.abs(np.diff(u[:, 0]))) > 0


def test_two_fmus_closed_loop_equals_the_generated_c(car_model, car_ext, tmp_path):
    """The car rig's FMU and car_lq_marc's FMU, wired by a small master as the generated
    closed loop wires them, give its record bit for bit."""
    pytest.importorskip("fmpy")
    from codegen import fmu
    from test_fmu import Slave
    files = generate.render_files(car_model)
    paths = {b.name: fmu.write_fmu(fmu.package(car_model, b, generated=files), tmp_path / f"{b.name}.fmu")
             for b in (car_model.plant, car_model.block("car_lq_marc"))}
    loop = car_ext.model.loop("car_lq_marc")
    E = loop.scenario(loop, T, 300 * T)
    ref = binding.ClosedLoop(car_ext, "car_lq_marc").run(E)
    rig, ctl = Slave(paths["car"], "rig"), Slave(paths["car_lq_marc"], "controller")
    exo_names = [s.name for s in loop.exo]
    py, cy = rig.names("output"), ctl.names("output")
    rows = []
    for e in E:
        exo = dict(zip(exo_names, e))
        rig.set({dst: exo[t.name] for dst, t in loop.plant_inputs if t.source == "exo"})
        xp, xc = rig.get(rig.names("local")), ctl.get(ctl.names("local"))
        yp = dict(zip(py, rig.get(py)))
        ctl.set({dst: sum(exo[t.name] if t.source == "exo" else yp[t.name] for t in terms)
                 for dst, terms in loop.controller_inputs})
        yc = dict(zip(cy, ctl.get(cy)))
        rig.set({dst: yc[t.name] for dst, t in loop.plant_inputs if t.source == "ctrl"})
        rows.append(np.concatenate([xp, xc, [yp[n] for n in py], [yc[n] for n in cy]]))
        rig.step(T)
        ctl.step(T)
    rig.close()
    ctl.close()
    got = np.array(rows)
    bad = np.argwhere(got != ref)
    assert bad.size == 0, f"first difference: {loop.log_names()[bad[0][1]]} at step {bad[0][0]}"


def test_design_prints_the_car(car_file, capsys):
    assert cli.main(["design", "--config", str(car_file)]) == 0
    text = capsys.readouterr().out
    assert "Full car ([vehicle]): body loop every 5 force-loop samples" in text
    assert "combined sampled loop, spectral radius" in text
    assert cli.main(["design", "--config", str(car_file), "--json"]) == 0
    import json
    r = json.loads(capsys.readouterr().out)["car"]
    assert 0 < r["sampled_radius_lq"]["marc"] < 1 and r["n_body"] == 5
    assert cli.main(["design"]) == 0               # the quarter car's configuration: no car section
    assert "Full car" not in capsys.readouterr().out


def test_pil_runs_a_car_system_on_the_emulated_target(car_file, capsys):
    """The float car_sky_marc on QEMU's Cortex-M4F against the host float build; a run
    whose records would not fit the board's RAM is refused first."""
    from codegen import pil
    if pil.missing_tools():
        pytest.skip(pil.missing_tools()[0])
    assert cli.main(["pil", "--config", str(car_file), "--controller", "car_sky_marc", "--steps", "20000"]) == 2
    err = capsys.readouterr().err
    assert "--steps: 20000 steps of car_sky_marc need" in err and "RAM; at most" in err
    assert cli.main(["pil", "--config", str(car_file), "--controller", "car_sky_marc", "--steps", "600"]) == 0
    out = capsys.readouterr().out
    assert "pil: car_sky_marc, 600 steps" in out and "-> OK" in out


@pytest.mark.parametrize("name", [s.name for s in car_spec.SYSTEMS])
def test_a_bad_input_centres_every_spool_and_holds_the_state(car_ext, name):
    """Any invalid input (NaN, infinite, beyond its limit) sets its bit of `fault`; all four
    valve currents and spool commands are 0 and the whole state is held, bit for bit."""
    c = binding.Controller(car_ext, name)
    loop = car_ext.model.loop(name)
    from codegen.bench.records import controller_record
    _, U = controller_record(car_ext, name, 40)
    for k in range(30):                     # a good stretch: the state moves
        c.step(U[k])
    outs = c.output_names
    for j, bad in [(0, np.nan), (len(U[0]) - 1, np.inf), (len(U[0]) // 2, 1e9)]:
        x0 = dict(c.state)
        u = U[30].copy()
        u[j] = bad
        y = dict(zip(outs, c.step(u)))
        assert int(y["fault"]) & (1 << j), (j, y["fault"])
        for corner in car.CORNERS:
            assert y[f"{corner}_x_sp"] == 0.0 and y[f"{corner}_i_sv"] == 0.0
        assert all(np.float64(c.state[k]).tobytes() == np.float64(v).tobytes() for k, v in x0.items())
    y = dict(zip(outs, c.step(U[31])))
    assert y["fault"] == 0.0 and any(y[f"{corner}_x_sp"] != 0.0 for corner in car.CORNERS)
    assert loop.controller.guarded == tuple(m.name for m in car_spec.BY_NAME[name].inputs)
