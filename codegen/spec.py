"""What each generated system is, as data: one line of SystemSpec per controller.

build_model (generate.py), the blocks' declarations (systems.py), the loop wiring
(loops.py), the laws' validation (Model.laws, sample_check), the study's list of
full systems and the experiments read SYSTEMS; nothing decides what a system is by
parsing its name.  A new system is one more line in SYSTEMS; a new force law is a
value of codegen.models (models/law.py, ForceLaw) that a SystemSpec refers to.

Also here, each once: the controllers' measured inputs (MEASURED: unit, meaning,
plausibility limit, the rig output it reads and the noise added to it in the
simulators) and the exogenous signals of the closed-loop simulators with their
nominal noise (EXOGENOUS), read by verify, the bench, PIL and the experiments.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import ClassVar

from .block import Signal
from .models import LAWS, arc, marc, pd
from .models.law import ForceLaw

MAIN_LOOPS = ("lq", "lqg")          # Section 3.1: full state measured / Kalman observer


@dataclass(frozen=True)
class Measured:
    """A controller input: what it measures on the rig and what guards it."""
    name: str
    unit: str
    doc: str
    limit: str                  # [limits] key of its plausibility bound
    plant: str | None = None    # rig output it reads (None: an exogenous command)
    exo: str = ""               # exogenous signal added to it (noise) or that it is (command)
    second: bool = False        # the second force sensor, only in the two-sensor variants


_F_D = Measured("F_d", "N", "desired force from the main loop", "F_max", None, "F_d")
_V_REL = Measured("v_rel", "m/s", "suspension deflection rate x_w' - x_c'", "v_max", "v_rel", "n_v")
# One force sensor: the law acts on the load cell's F_m = F_a + k_f v_rel.
_LOAD_CELL = Measured("F", "N", "measured actuator force (load cell)", "F_max", "F_m", "n_F")
# Two force sensors, force loop alone: the law on the fluid force, e_1 on the load cell.
_FLUID_AS_F = Measured("F", "N", "fluid force A_p (P_u - P_l) from the chamber pressures", "F_max",
                       "F_a", "n_F")
_LOAD_CELL_ID = Measured("F_m", "N", "load-cell force F_a + k_f v_rel (identifier only)", "F_max",
                         "F_m", "n_Fm", second=True)
# Two force sensors, full systems: the load cell stays F, the fluid force is F_p.
_FLUID_F_P = Measured("F_p", "N", "fluid force A_p (P_u - P_l) from the chamber pressures", "F_max",
                      "F_a", "n_Fp", second=True)
# Measurements of the rig (Section 3.1, 4.2), inputs of every full system; Y of the
# observer is (stroke, acc_w, acc_c), the order of suspension.OUTPUTS.
MEASUREMENTS = (
    Measured("stroke", "m", "suspension stroke x_w - x_c", "x_max", "stroke", "n_stroke"),
    Measured("acc_w", "m/s^2", "wheel acceleration x_w''", "a_max", "acc_w", "n_acc_w"),
    Measured("acc_c", "m/s^2", "body acceleration x_c''", "a_max", "acc_c", "n_acc_c"),
    _LOAD_CELL,
    _V_REL,
)
# The full state X of Eq. (3), an input of the LQ variants only.
FULL_STATE = (
    Measured("X1", "m", "X1 = x_r - x_w, tyre deflection", "x_max", "tyre", "n_X1"),
    Measured("X2", "m/s", "X2 = x_w', wheel velocity", "v_max", "v_w", "n_X2"),
    Measured("X3", "m", "X3 = x_w - x_c, suspension stroke", "x_max", "stroke", "n_X3"),
    Measured("X4", "m/s", "X4 = x_c', body velocity", "v_max", "v_c", "n_X4"),
)
# Every rig sensor a controller can read, in the order of the tables above, the second
# force sensors last; SENSOR_NOISE: their noise signals, once each, in that order
# (the study numbers its noise streams by it: a new sensor goes at the end).
SENSORS = MEASUREMENTS + FULL_STATE + (_FLUID_F_P, _LOAD_CELL_ID)
SENSOR_NOISE = tuple(dict.fromkeys(m.exo for m in SENSORS))


@dataclass(frozen=True)
class Exo(Signal):
    """An exogenous signal of the closed-loop simulators.

    std: nominal noise, standard deviation per sample at the controller's rate (a
    number, or r_index: the square root of [mainloop] R[i][i], the LQG design's
    measurement noise); None for commands, road and disturbance, and for noise the
    experiments leave at zero.  check: the std verify's scenario draws (default: the
    nominal one; smaller than R's on the main-loop sensors, so that the loops are
    exercised without being dominated by noise).
    """
    std: float | None = None
    r_index: int | None = None
    check: float | None = None

    def nominal_std(self, cfg=None) -> float | None:
        """cfg: the configuration whose R applies (default: the packaged one)."""
        if self.r_index is not None:
            R = _packaged_R() if cfg is None else cfg["mainloop"]["R"]
            return math.sqrt(R[self.r_index][self.r_index])
        return self.std

    def check_std(self, cfg=None) -> float:
        if self.check is not None:
            return self.check
        s = self.nominal_std(cfg)
        return 0.0 if s is None else s


@lru_cache(maxsize=1)
def _packaged_R():
    from .config import load
    return load()["mainloop"]["R"]


# Force-loop noise levels are not given in the paper: plausible values for the rig's
# load cell, its pressure transducers and the difference of its two LVTs.
F_NOISE, V_NOISE = 5.0, 1.0e-3      # N, m/s per sample

# Every exogenous signal, once.  Order: the order verify's scenario draws noise in.
EXOGENOUS = (
    Exo("F_d", "N", "force command"),
    Exo("xr_dot", "m/s", "road velocity"),
    Exo("d", "N/s", "disturbance on F_a'"),
    Exo("n_F", "N", "noise on the force measurement", std=F_NOISE),
    Exo("n_Fm", "N", "noise on the load-cell force", std=F_NOISE),
    Exo("n_v", "m/s", "noise on the deflection-rate measurement", std=V_NOISE),
    Exo("n_stroke", "m", "noise on the stroke measurement", r_index=0, check=1e-4),
    Exo("n_acc_w", "m/s^2", "noise on the wheel acceleration", r_index=1, check=0.2),
    Exo("n_acc_c", "m/s^2", "noise on the body acceleration", r_index=2, check=0.05),
    # the LQ variants are fed the true state in the experiments; verify adds some
    Exo("n_X1", "m", "noise on the tyre deflection fed to LQ", check=1e-5),
    Exo("n_X2", "m/s", "noise on the wheel velocity fed to LQ", check=1e-3),
    Exo("n_X3", "m", "noise on the stroke fed to LQ as X3", check=1e-4),
    Exo("n_X4", "m/s", "noise on the body velocity fed to LQ", check=1e-3),
    Exo("n_Fp", "N", "noise on the fluid force (chamber pressures)", std=F_NOISE),
)
EXO = {e.name: e for e in EXOGENOUS}
# The full systems' C record says more about the road input than the force loops'.
ROAD = Exo("xr_dot", "m/s", "road velocity (road displacement is implied: the rig's state "
                            "holds the tyre deflection x_r - x_w)")


def noise_std(name: str, cfg=None) -> float | None:
    """Nominal std of the exogenous noise input `name`, None if it has none."""
    e = EXO.get(name)
    return None if e is None else e.nominal_std(cfg)


@dataclass(frozen=True)
class SystemSpec:
    """One generated controller.

    main: None (the force loop alone, fed F_d), "lq" (full state measured) or "lqg"
    (Kalman observer on stroke and accelerations); law: a force law of
    codegen.models (models/law.py); sensors: 1 (the law and an identifier on the
    load cell) or 2 (a law with two_sensors: the law on the fluid force, the
    identifier's e_1 on the load cell, Eq. (19)-(23) as printed)."""
    name: str
    main: str | None
    law: ForceLaw
    sensors: int = 1
    # What builds its model: None, generate.build_model itself (the quarter-car rig);
    # the full car's specs name codegen.car.layer.
    layer: ClassVar[object] = None

    def __post_init__(self) -> None:
        if self.main not in (None,) + MAIN_LOOPS:
            raise ValueError(f"{self.name}: main loop {self.main!r} not in {MAIN_LOOPS} or None")
        if not isinstance(self.law, ForceLaw):
            raise ValueError(f"{self.name}: force law {self.law!r} is not a ForceLaw "
                             f"(packaged: {', '.join(law.name for law in LAWS)})")
        if self.sensors not in (1, 2) or (self.sensors == 2 and not self.law.two_sensors):
            raise ValueError(f"{self.name}: two force sensors only with a law that has an identifier "
                             f"on the load cell ({self.law.name} has not)")

    @property
    def full(self) -> bool:
        """Main loop + force loop, on the whole quarter car."""
        return self.main is not None

    @property
    def two_sensors(self) -> bool:
        return self.sensors == 2

    @property
    def observer(self) -> bool:
        return self.main == "lqg"

    @property
    def identifier(self) -> bool:
        return self.law.identifies

    @property
    def label(self) -> str:
        """The paper's way of naming it: LQ-ARC, LQG-PD, MARC-PF."""
        return "-".join(([self.main.upper()] if self.main else []) + [self.law.title]
                        + (["PF"] if self.two_sensors else []))

    @property
    def inputs(self) -> tuple[Measured, ...]:
        """The controller's inputs, in the order of its C input struct."""
        if not self.full:
            return (_F_D, _FLUID_AS_F, _LOAD_CELL_ID, _V_REL) if self.two_sensors else (_F_D, _LOAD_CELL, _V_REL)
        return (MEASUREMENTS + (FULL_STATE if self.main == "lq" else ())
                + ((_FLUID_F_P,) if self.two_sensors else ()))

    @property
    def force_inputs(self) -> tuple[str, str | None]:
        """(the input whose force the law acts on, the load cell that only the
        identifier's e_1 reads, or None with one sensor)."""
        if not self.two_sensors:
            return _LOAD_CELL.name, None
        return (_FLUID_F_P.name, _LOAD_CELL.name) if self.full else (_FLUID_AS_F.name, _LOAD_CELL_ID.name)

    @property
    def exo(self) -> tuple[Exo, ...]:
        """The closed-loop simulator's exogenous record, in its C order: commands, road,
        disturbance, the noise of each measurement, the second force sensor's last."""
        cmd = tuple(EXO[m.exo] for m in self.inputs if m.plant is None)
        noise = tuple(EXO[m.exo] for m in self.inputs if m.plant is not None and not m.second)
        noise += tuple(EXO[m.exo] for m in self.inputs if m.plant is not None and m.second)
        return cmd + (ROAD if self.full else EXO["xr_dot"], EXO["d"]) + noise


S = SystemSpec
ARC, MARC, PD = arc.LAW, marc.LAW, pd.LAW
SYSTEMS = (
    S("arc", None, ARC),
    S("marc", None, MARC),
    S("marc_pf", None, MARC, sensors=2),
    S("pd", None, PD),           # the paper's PD benchmark of Section 4.1
    S("lq_arc", "lq", ARC),
    S("lq_marc", "lq", MARC),
    S("lq_marc_pf", "lq", MARC, sensors=2),
    S("lq_pd", "lq", PD),
    S("lqg_arc", "lqg", ARC),
    S("lqg_marc", "lqg", MARC),
    S("lqg_marc_pf", "lqg", MARC, sensors=2),
    S("lqg_pd", "lqg", PD),
)
del S
FORCE_LOOPS = tuple(s for s in SYSTEMS if not s.full)
FULL_SYSTEMS = tuple(s for s in SYSTEMS if s.full)
BY_NAME = {s.name: s for s in SYSTEMS}


def get(name: str) -> SystemSpec:
    try:
        return BY_NAME[name]
    except KeyError:
        raise ValueError(f"unknown system {name!r} (known: {', '.join(BY_NAME)})") from None


def laws_of(specs) -> tuple[ForceLaw, ...]:
    """The force laws of `specs` that the sample-period check judges, once each, in
    the order of first use."""
    return tuple(dict.fromkeys(s.law for s in specs if s.law.sample_checked))
