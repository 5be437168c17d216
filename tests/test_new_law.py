"""A force law declared outside the package: a plain PI force loop, written here and
only here (its equations, its configuration section with defaults and rules, its
ForceLaw value), runs through the whole toolkit unchanged: the configuration
checks it, systems.py declares its force loop alone and a full system with it, the
C is generated and compiled, and the closed loops match CasADi bit for bit.
(docs/architecture.md, "Adding a force law".)"""
from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from codegen import binding, config, exogenous, generate, verify
from codegen.config import ConfigError
from codegen.models import LAWS, actuator
from codegen.models.law import ForceLaw
from codegen.spec import SystemSpec

# The law's configuration section, in defaults.toml's format: value, unit, description.
PI_DEFAULTS = """
kp = 4.0e-7                 # m/N       proportional gain, x_sp = kp e + ki I
ki = 1.0e-4                 # m/(N s)   integral gain, I = integral of e = F_d - F
"""


def declare_pi(b, cfg, F_d, F, v_rel, F_m=None):
    """x_sp = clip(kp e + ki I, x_sp_max), e = F_d - F, I+ = I + T e (held while the
    spool is at its limit pushing the same way: no wind-up)."""
    s, units, docs = cfg["pi"], cfg.units["pi"], cfg.docs["pi"]
    kp = b.param("kp", s["kp"], units["kp"], docs["kp"])
    ki = b.param("ki", s["ki"], units["ki"], docs["ki"])
    p = b.params_from(cfg["actuator"], cfg.units["actuator"], ("x_sp_max", "K_sv"), cfg.docs["actuator"])
    T = b.param("T", cfg["sample"]["T"], "s", "sample period")
    I = b.state("I", 0.0, "N s", "integral of the force error")
    e = F_d - F
    v = kp * e + ki * I
    x_sp = actuator.clip(v, p["x_sp_max"])
    winding = (v - x_sp) * e > 0          # saturated and the error pushes further
    b.next("I", ca.if_else(winding, I, I + T * e))
    return {"x_sp": x_sp, "i_sv": actuator.valve_current(x_sp, p["K_sv"]), "F_df": F_d, "z1": F - F_d,
            "e": e, "I": I}


PI = ForceLaw(
    name="pi", title="PI", section="pi", declare=declare_pi, defaults=PI_DEFAULTS,
    outputs=(("x_sp", "m", "spool position command"), ("i_sv", "A", "valve current, x_sp / K_sv"),
             ("F_df", "N", "the force command it tracks (F_d, no filter)"),
             ("z1", "N", "force tracking error F - F_df"), ("e", "N", "force error F_d - F"),
             ("I", "N s", "integral of e (state at the start of the step)")),
    positive=("kp",), non_negative=("ki",))
LAWS_WITH_PI = LAWS + (PI,)
SYSTEMS = (SystemSpec("pi", None, PI), SystemSpec("lqg_pi", "lqg", PI))


@pytest.fixture(scope="module")
def pi_model():
    return generate.build_model(config.load(laws=LAWS_WITH_PI), SYSTEMS)


def test_the_configuration_knows_the_law_from_its_value():
    cfg = config.load(laws=LAWS_WITH_PI)
    assert cfg["pi"] == {"kp": 4.0e-7, "ki": 1.0e-4}
    assert cfg.units["pi"] == {"kp": "m/N", "ki": "m/(N s)"}
    assert config.load_dict({"pi": {"ki": 0.0}}, laws=LAWS_WITH_PI)["pi"]["ki"] == 0.0
    with pytest.raises(ConfigError, match=r"^pi\.kp: must be > 0"):
        config.load_dict({"pi": {"kp": -1e-7}}, laws=LAWS_WITH_PI)
    with pytest.raises(ConfigError, match=r"^pi\.ki: must be >= 0"):
        config.load_dict({"pi": {"ki": -1.0}}, laws=LAWS_WITH_PI)
    with pytest.raises(ConfigError, match=r"^pi: unknown section"):
        config.load_dict({"pi": {"kp": 1e-7}})          # the packaged laws have no [pi]
    # overriding keeps the law's rules
    with pytest.raises(ConfigError, match=r"^pi\.kp"):
        config.override(cfg, {"pi": {"kp": 0.0}})


def test_the_law_declares_a_force_loop_and_a_full_system(pi_model):
    alone, full = pi_model.block("pi"), pi_model.block("lqg_pi")
    assert alone.names("inputs") == ["F_d", "F", "v_rel"]
    assert alone.names("outputs") == ["x_sp", "i_sv", "F_df", "z1", "e", "I", "fault"]
    assert {"kp", "ki", "T", "x_sp_max", "K_sv", "F_max", "v_max"} == set(alone.names("params"))
    assert full.names("outputs")[:6] == ["x_sp", "i_sv", "F_df", "z1", "e", "I"]
    assert {"F_d", "X_hat1"} <= set(full.names("outputs")) and "I" in full.names("state")
    assert pi_model.laws == ()            # not an ARC-type law: the sample-period check leaves it
    files = generate.render_files(pi_model)
    assert {"pi.c", "pi.h", "lqg_pi.c", "lqg_pi.h"} <= set(files)
    assert "[pi]" in files["config.toml"] and "kp = 4e-07" in files["config.toml"]


def test_the_generated_c_of_the_new_law_is_bit_exact_against_casadi(pi_model):
    ext = binding.load(pi_model)
    for name in ("pi", "lqg_pi"):
        rep = verify.verify_loop(ext, name)
        assert rep.ok and rep.worst_rel == 0.0, verify.format_report(rep)


def test_the_new_law_tracks_a_force_on_the_rig(pi_model):
    """Not only plumbing: the PI loop on the simulated rig follows a 1 kN step."""
    ext = binding.load(pi_model)
    sim = binding.ClosedLoop(ext, "pi")
    T = sim.controller.params["T"]
    n = int(round(1.0 / T))
    sim.configure()
    log = sim.run(sim.exogenous({"F_d": 1000.0, "d": exogenous.disturbance(np.arange(n) * T)}, n))
    F_m = log[:, sim.log_names.index("plant.F_m")]
    assert abs(np.mean(F_m[-n // 5:]) - 1000.0) < 20.0
