"""The PD gain search on the study engine's executors: plain data in, the same costs out."""
import pickle

import numpy as np
import pytest

from codegen import linear
from codegen.experiments import pd_search
from codegen.exogenous import disturbance, noise
from codegen.experiments.rig import Rig
from codegen.study.engine import executor_for

KP = np.geomspace(1e-7, 3e-6, 3)
KD = np.array([0.0, 1e-10])
SMALL = dict(tau_d=0.0, duration=0.4, measure=0.2, noise_scale=10.0)


@pytest.fixture(scope="module")
def rig(cfg):
    return Rig.load(cfg)


def _by_hand(rig, kp, kd, plant):
    """One cell as the search's criterion says, written out on the rig directly."""
    T, x_max = rig.T, rig.cfg["actuator"]["x_sp_max"]
    n, m0 = int(round(SMALL["duration"] / T)), int(round((SMALL["duration"] - SMALL["measure"]) / T))
    t = np.arange(n) * T
    F_d = pd_search.multisine(t, pd_search.SEARCH_FREQS, 250.0, 3)
    nz, _ = noise(rig.sim(pd_search.NAME).exo_names, n, 11, SMALL["noise_scale"])
    log = rig.run(pd_search.NAME, {"F_d": F_d, "d": disturbance(t), **nz}, n,
                  ctrl_params={"kp": kp, "kd": kd, "tau_d": 0.0}, plant_params=plant)
    F_m, x_sp = log["F_m"][m0:], log["x_sp"][m0:]
    if not np.all(np.isfinite(F_m)) or np.any(log["fault"] != 0) or np.mean(np.abs(x_sp) >= 0.999 * x_max) > 0.05:
        return None
    ideal = linear.first_order_response(F_d, T, rig.cfg["mainloop"]["f_ideal"])[m0:]
    return float(np.sqrt(np.mean((F_m - ideal) ** 2)))


def test_problem_is_plain_data_that_pickles(cfg):
    p = pd_search.problem(cfg, 0.4, 0.2, plant_params={"tau": 0.01})
    q = pickle.loads(pickle.dumps(p))
    assert q == p and q.digest == p.digest
    assert pd_search.problem(cfg, 0.4, 0.2, plant_params={"tau": 0.02}).digest != p.digest


def test_serial_search_equals_the_cells_run_by_hand(cfg, rig):
    plant = {"tau": 3 * float(cfg["actuator"]["tau"])}
    r = pd_search.search(cfg, KP, KD, plant_params=plant, rig=rig, **SMALL)
    want = [[_by_hand(rig, float(kp), float(kd), plant) for kd in KD] for kp in KP]
    assert r.grid["cost"] == want
    assert any(c is not None for row in want for c in row)


@pytest.mark.slow
def test_search_on_two_processes_is_bit_identical_to_serial(cfg, rig):
    plant = {"tau": 3 * float(cfg["actuator"]["tau"])}
    serial = pd_search.search(cfg, KP, KD, plant_params=plant, rig=rig, **SMALL)
    with executor_for("processes:2") as ex:
        par = pd_search.search(cfg, KP, KD, plant_params=plant, executor=ex, batch=2, **SMALL)
    assert par == serial
    assert (par.kp, par.kd, par.cost) == (serial.kp, serial.kd, serial.cost)
