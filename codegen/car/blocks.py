"""The full car's blocks: the car rig (simulation only), the controllers (a body loop
over four instances of one force law) and their closed loops.

One law, four instances: the controller block calls the spec's ForceLaw.declare once
per corner through a CornerBuilder, which gives each corner its own states (fl_x_f,
fr_theta_hat, ...) and lets the four share the law's parameters (one calibration for
four identical actuators).  The generated C of car_lq_marc therefore contains the
MARC law's code four times, each on its own fields of the one state struct, all
printed from the same CasADi expressions as marc.c; the step is verified against
CasADi like every other block.  (The alternative, a car step calling marc_step four
times on four marc_state_t, would need a composed template and a composed reference
that the verification, the FMU and the bindings do not have.)

Multi-rate: the body loop runs when the state `phase` is 0, every n_body-th step
(n_body = [vehicle] T_body / [sample] T); in between its commands are held (the
states u_*_held) and the force loops see the command of the last body sample.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from .. import loops
from ..block import WORD, Block, Builder
from ..config import Config
from ..discretise import rk4
from ..loops import Term
from ..models import actuator, car
from ..models.arc import DOCS
from ..models.law import flag
from ..systems import add_param_rules
from . import vehicle
from .design import CarDesign
from .spec import BODY_LOOPS, CarSpec

PLANT = "car"
MODE_UNITS = {"heave": "N", "pitch": "N*m", "roll": "N*m"}


class CornerBuilder:
    """A Builder as one corner's force law sees it: states and next states carry the
    corner's prefix; parameters are the block's, shared by the corners."""

    def __init__(self, b: Builder, corner: str):
        self.b, self.corner, self.prefix = b, corner, corner + "_"

    def param(self, name, default, unit="-", doc="", ctype=None):
        return self.b.shared_param(name, default, unit, doc, ctype)

    def params_from(self, values, units, names, docs=None):
        docs = docs or {}
        return {k: self.param(k, float(values[k]), units.get(k, "-"), docs.get(k, "")) for k in names}

    def state(self, name, init, unit="-", doc="", ctype=None):
        return self.b.state(self.prefix + name, init, unit, f"{self.corner}: {doc}", ctype)

    def next(self, name, expr):
        self.b.next(self.prefix + name, expr)


# --- the rig ------------------------------------------------------------------------
RIG_STATE_DOCS = {"tyre": ("m", "x_r - x_w, tyre deflection"), "v_w": ("m/s", "x_w', wheel velocity"),
                  "stroke": ("m", "x_w - x_c, suspension stroke"), "F_a": ("N", "actuator (fluid) force"),
                  "x_sp": ("m", "spool position")}
BODY_DOCS = {"v_z": ("m/s", "body heave velocity at the CG"), "w_pitch": ("rad/s", "body pitch rate, front up"),
             "w_roll": ("rad/s", "body roll rate, left up")}
# What the rig's corner parameters come from: the shared actuator, then each corner's own.
SHARED_ACTUATOR = ("A_p", "V", "k_as", "k_p", "P_s", "x_sp_max")
CORNER_KEYS = {"m_us": "suspension", "k_s": "suspension", "c_s": "suspension", "k_us": "suspension",
               "c_us": "suspension", "K_xd": "actuator", "tau": "actuator", "beta": "rig", "k_f": "rig"}


def plant_block(cfg: Config) -> Block:
    """The car rig (models.car.rig_derivative), simulation only: RK4 with sub-steps, inputs held."""
    b = Builder(PLANT, "seven-degree-of-freedom car: a rigid body on four quarter-car corners, each "
                       "with its electro-hydraulic actuator (simulation only)")
    geo = vehicle.geometry(cfg)
    g = {k: b.param(k, geo[k], cfg.units["vehicle"][k], cfg.docs["vehicle"][k]) for k in vehicle.GEOMETRY}
    shared = b.params_from(cfg["actuator"], cfg.units["actuator"], SHARED_ACTUATOR, cfg.docs["actuator"])
    shared["valve_lag"] = b.param("valve_lag", flag(cfg["rig"]["valve_lag"]), "-", "1: spool lags by tau", ctype=WORD)
    T = b.param("T", cfg["sample"]["T"], "s", DOCS["T"])
    corners = []
    for c in car.CORNERS:
        vals = vehicle.corner_rig(cfg, c)
        p = dict(shared)
        for k, sec in CORNER_KEYS.items():
            p[k] = b.param(f"{c}_{k}", vals[k], cfg.units[sec][k], f"{c}: {cfg.docs[sec][k]} (the rig's)")
        corners.append(p)
    names = [f"{c}_{s}" for c in car.CORNERS for s in car.CORNER_RIG_STATE] + list(car.BODY)
    docs = [RIG_STATE_DOCS[s] for _ in car.CORNERS for s in car.CORNER_RIG_STATE] + [BODY_DOCS[s] for s in car.BODY]
    X = [b.state(name, 0.0, *doc) for name, doc in zip(names, docs)]
    cmd_in = [b.input(f"{c}_x_sp_cmd", "m", f"{c}: spool command") for c in car.CORNERS]
    xr = [b.input(f"{c}_xr_dot", "m/s", f"{c}: road velocity x_r'") for c in car.CORNERS]
    d = [b.input(f"{c}_d", "N/s", f"{c}: additive disturbance on F_a'") for c in car.CORNERS]
    cmd = [actuator.clip(x, shared["x_sp_max"]) for x in cmd_in]
    b.require("T", ">", 0.0, "sample period T > 0")
    x_next = rk4(lambda x: car.rig_derivative(corners, g, x, cmd, xr, d), X, T, cfg["rig"]["substeps"])
    for name, e in zip(names, x_next):
        b.next(name, e)

    y = car.rig_measured(corners, g, X, xr)
    n = len(car.CORNER_RIG_STATE)
    for i, c in enumerate(car.CORNERS):
        x_i = dict(zip(car.CORNER_RIG_STATE, X[i * n:(i + 1) * n]))
        yc = y["corners"][i]
        for name, e, unit, doc in (
                ("F_m", yc["F_m"], "N", "force between body and wheel, what the load cell reads"),
                ("v_rel", yc["v_rel"], "m/s", "x_w' - x_c'"),
                ("stroke", x_i["stroke"], "m", "x_w - x_c"),
                ("acc_w", yc["acc_w"], "m/s^2", "x_w''"),
                ("acc_c", yc["acc_c"], "m/s^2", "x_c'', the body's vertical acceleration above the wheel"),
                ("tyre", x_i["tyre"], "m", "x_r - x_w"),
                ("F_a", x_i["F_a"], "N", "fluid force"),
                ("v_w", x_i["v_w"], "m/s", "x_w', wheel velocity"),
                ("v_c", yc["v_c"], "m/s", "x_c', the body's vertical velocity above the wheel")):
            b.output(f"{c}_{name}", e, unit, f"{c}: {doc}")
    for name, unit, doc in (("acc_z", "m/s^2", "body heave acceleration at the CG"),
                            ("acc_pitch", "rad/s^2", "body pitch acceleration"),
                            ("acc_roll", "rad/s^2", "body roll acceleration")):
        b.output(name, y["body"][name], unit, doc)
    for j, s in enumerate(car.BODY):
        b.output(s, X[4 * n + j], *BODY_DOCS[s])
    return b.build()


# --- the controllers ------------------------------------------------------------------
def _limits(b: Builder, cfg: Config, system: CarSpec) -> dict:
    """The plausibility limits the inputs use ([limits], and [vehicle] w_max)."""
    used = {m.limit for m in system.inputs}
    out = {}
    for section in ("limits", "vehicle"):
        for k in cfg[section]:
            if k in used:
                out[k] = b.param(k, cfg[section][k], cfg.units[section][k],
                                 "largest plausible |measurement|; beyond it, a fault")
    return out


def controller_block(cfg: Config, system: CarSpec, design: CarDesign) -> Block:
    """Measurements -> body loop (every n_body samples, held) -> D u -> four force loops."""
    law = system.law
    n_body = design.n_body
    b = Builder(system.name, f"full car: {BODY_LOOPS[system.main]} body loop every {n_body} samples over "
                             f"four {law.title} force loops (one law, four instances)")
    u = {m.name: b.input(m.name, m.unit, m.doc) for m in system.inputs}
    lim = _limits(b, cfg, system)
    N = b.param("n_body", float(n_body), "-", "force-loop samples per body-loop sample (T_body / T)")
    v = [u[s] for s in car.BODY]
    if system.main == "lq":
        names = car.state_names()
        X = [u[f"{c}_X{k + 1}"] for c in car.CORNERS for k in range(len(car.CORNER_STATE))] + v
        K = [[b.param(f"K_{mode}_{s}", design.K[j, i], f"{MODE_UNITS[mode]}/[X]",
                      f"modal LQ gain, u_{mode} = -K X") for i, s in enumerate(names)]
             for j, mode in enumerate(car.MODES)]
        u_new = car.modal_lq(K, X)
    else:
        units = {"heave": "N/(m/s)", "pitch": "N*m/(rad/s)", "roll": "N*m/(rad/s)"}
        c_sky = [b.param(f"c_{mode}", design.sky[j], units[mode], f"skyhook gain, u_{mode} = -c v")
                 for j, mode in enumerate(car.MODES)]
        u_new = car.skyhook(c_sky, v)
    D = [[b.param(f"D_{c}_{mode}", design.D[i, j], "N/" + MODE_UNITS[mode],
                  f"distribution of u_{mode} to the {c} corner, F_d = D u") for j, mode in enumerate(car.MODES)]
         for i, c in enumerate(car.CORNERS)]
    phase = b.state("phase", 0.0, "-", "force-loop samples since the last body sample (0: it runs now)")
    held = [b.state(f"u_{mode}_held", 0.0, MODE_UNITS[mode], f"u_{mode} of the last body sample")
            for mode in car.MODES]
    u_used = car.sample_hold(phase, u_new, held)
    F_d = car.corner_forces(D, u_used)

    for i, c in enumerate(car.CORNERS):
        sig = law.declare(CornerBuilder(b, c), cfg, F_d[i], u[f"{c}_F"], u[f"{c}_v_rel"], None)
        for name, unit, doc, *ctype in law.outputs:
            b.output(f"{c}_{name}", sig[name], unit, f"{c}: {doc}", *ctype)
        b.output(f"{c}_F_d", F_d[i], "N", f"{c}: force command of the body loop, D u")
    for j, mode in enumerate(car.MODES):
        b.output(f"u_{mode}", u_used[j], MODE_UNITS[mode], "body command in use (held between body samples)")
    b.next("phase", car.next_phase(phase, N))
    for j, mode in enumerate(car.MODES):
        b.next(f"u_{mode}_held", u_used[j])

    for m in system.inputs:
        b.guard(m.name, lim[m.limit])
    for c in car.CORNERS:
        b.on_fault(f"{c}_x_sp", 0.0)
        b.on_fault(f"{c}_i_sv", 0.0)
    add_param_rules(b, law)
    for k in lim:
        b.require(k, ">", 0.0, f"limit {k} > 0")
    b.require("n_body", ">=", 1.0, "body-loop divisor n_body >= 1")
    return dataclasses.replace(b.build(), spec=system)


# --- the closed loops -------------------------------------------------------------------
def plant_inputs() -> tuple[tuple[str, Term], ...]:
    return tuple(t for c in car.CORNERS for t in ((f"{c}_xr_dot", Term("exo", f"xr_dot_{c}")),
                                                  (f"{c}_d", Term("exo", f"d_{c}")),
                                                  (f"{c}_x_sp_cmd", Term("ctrl", f"{c}_x_sp"))))


def loop(plant: Block, controller: Block) -> loops.Loop:
    """The car controller on the car rig: each input the rig output it measures plus its
    noise (loops.loop, the quarter car's wiring), the rig driven by the four spools."""
    L = loops.loop(plant, controller)
    return dataclasses.replace(L, doc=f"{controller.spec.label} on the simulated car",
                               plant_inputs=plant_inputs(), scenario=scenario)


# Verification: a road under each wheel (the rear wheels the front's, delayed by the
# wheelbase at 20 m/s; left and right with different phases, so that heave, pitch and
# roll all move), a disturbance per actuator and every noise at its check level.
SCENARIO_SPEED = 20.0      # m/s
ROAD_PHASE = {"fl": 0.0, "fr": 1.1, "rl": 0.0, "rr": 1.1}       # rad, left / right
DIST_PHASE = {"fl": 0.0, "fr": 0.7, "rl": 1.9, "rr": 2.6}


def scenario(loop: loops.Loop, T: float, duration: float = 2.0, seed: int = 1) -> np.ndarray:
    n = int(round(duration / T))
    t = np.arange(n) * T
    rng = np.random.default_rng(seed)
    L = float(loop.plant.defaults()["wheelbase"])
    cols = {}
    for c in car.CORNERS:
        delay = 0.0 if car.FRONT[c] else L / SCENARIO_SPEED
        s, ph = t - delay, ROAD_PHASE[c]
        cols[f"xr_dot_{c}"] = 0.08 * np.sin(2 * np.pi * 1.5 * s + ph) + 0.03 * np.sin(2 * np.pi * 11 * s + 2 * ph)
        cols[f"d_{c}"] = 50 * np.sin(2 * np.pi * 3 * t + DIST_PHASE[c])
    for e in loop.exo:
        if e.name not in cols:
            cols[e.name] = e.check_std() * rng.standard_normal(n)
    return np.column_stack([cols[s.name] for s in loop.exo])
