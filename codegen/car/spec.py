"""The full-car systems as data: one CarSpec per generated controller.

A car system is a body loop (main: "lq", the modal LQ on the measured design state;
"sky", the modal skyhook on the body velocities) over four instances of one force
law (a ForceLaw of codegen.models, declared once per corner).  The quarter car's
SystemSpec cannot say this (its inputs, its rig and its loop are one corner's), so
the car's specs live here, beside codegen.spec, and name their own layer
(codegen.car.layer: the car rig, the blocks, the loops) for generate.build_model.

Inputs, in the C struct's order: per corner (fl, fr, rl, rr) the law's load cell F and
deflection rate v_rel, with the LQ the corner's design state X1..X3 (the quarter
car's X without x_c'); then the body velocities (an IMU's heave velocity, pitch and
roll rates).  Each input is a rig output plus its noise (spec.Measured), so the loop
wiring is the quarter car's.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..models import arc, marc
from ..models.car import CORNERS
from ..models.law import ForceLaw
from ..spec import F_NOISE, V_NOISE, Exo, Measured

BODY_LOOPS = {"lq": "modal LQ", "sky": "modal skyhook"}


def _corner_inputs(c: str, main: str) -> tuple[tuple[str, Measured], ...]:
    """(noise kind, input) of corner c's inputs."""
    out = (("F", Measured(f"{c}_F", "N", f"{c}: measured actuator force (load cell)", "F_max",
                          f"{c}_F_m", f"n_F_{c}")),
           ("v_rel", Measured(f"{c}_v_rel", "m/s", f"{c}: suspension deflection rate x_w' - x_c'", "v_max",
                              f"{c}_v_rel", f"n_v_{c}")))
    if main == "lq":
        out += (("X1", Measured(f"{c}_X1", "m", f"{c}: X1 = x_r - x_w, tyre deflection", "x_max",
                                f"{c}_tyre", f"n_X1_{c}")),
                ("X2", Measured(f"{c}_X2", "m/s", f"{c}: X2 = x_w', wheel velocity", "v_max", f"{c}_v_w",
                                f"n_X2_{c}")),
                ("X3", Measured(f"{c}_X3", "m", f"{c}: X3 = x_w - x_c, suspension stroke", "x_max",
                                f"{c}_stroke", f"n_X3_{c}")))
    return out


BODY_INPUTS = (Measured("v_z", "m/s", "body heave velocity at the centre of gravity", "v_max", "v_z", "n_v_z"),
               Measured("w_pitch", "rad/s", "body pitch rate (front up)", "w_max", "w_pitch", "n_w_pitch"),
               Measured("w_roll", "rad/s", "body roll rate (left up)", "w_max", "w_roll", "n_w_roll"))

# Noise of each input kind: nominal std (None: fed the truth in the experiments, as the
# quarter car's LQ states) and the level verify's scenario draws (spec.EXOGENOUS's).
NOISE = {"F": dict(std=F_NOISE), "v_rel": dict(std=V_NOISE), "X1": dict(check=1e-5),
         "X2": dict(check=1e-3), "X3": dict(check=1e-4), "v_z": dict(check=1e-3),
         "w_pitch": dict(check=1e-3), "w_roll": dict(check=1e-3)}


def _noise(m: Measured, kind: str) -> Exo:
    return Exo(m.exo, m.unit, f"noise on {m.name}", **NOISE[kind])


@dataclass(frozen=True)
class CarSpec:
    """One generated full-car controller: body loop `main` over four `law` force loops."""
    name: str
    main: str
    law: ForceLaw

    def __post_init__(self) -> None:
        if self.main not in BODY_LOOPS:
            raise ValueError(f"{self.name}: body loop {self.main!r} not in {tuple(BODY_LOOPS)}")
        if not isinstance(self.law, ForceLaw):
            raise ValueError(f"{self.name}: force law {self.law!r} is not a ForceLaw")

    full = True                 # a main loop over the force loops (spec.SystemSpec's meaning)
    two_sensors = False
    observer = False
    sensors = 1

    @property
    def layer(self):
        """What builds the car's models (generate.build_model asks every spec)."""
        from . import layer
        return layer

    @property
    def identifier(self) -> bool:
        return self.law.identifies

    @property
    def label(self) -> str:
        return f"car {self.main.upper()}-{self.law.title}"

    @property
    def inputs(self) -> tuple[Measured, ...]:
        return tuple(m for c in CORNERS for _, m in _corner_inputs(c, self.main)) + BODY_INPUTS

    @property
    def valves(self) -> tuple[str, ...]:
        """The outputs an application writes to the four servo valves, CORNERS order."""
        return tuple(f"{c}_i_sv" for c in CORNERS)

    @property
    def exo(self) -> tuple[Exo, ...]:
        """The closed loop's exogenous record: the four road velocities, the four
        disturbances, then the noise of each input in input order."""
        roads = tuple(Exo(f"xr_dot_{c}", "m/s", f"road velocity under the {c} wheel") for c in CORNERS)
        dist = tuple(Exo(f"d_{c}", "N/s", f"disturbance on the {c} actuator's F_a'") for c in CORNERS)
        noise = [_noise(m, kind) for c in CORNERS for kind, m in _corner_inputs(c, self.main)]
        noise += [_noise(m, m.name) for m in BODY_INPUTS]
        return roads + dist + tuple(noise)


ARC, MARC = arc.LAW, marc.LAW
SYSTEMS = (
    CarSpec("car_lq_arc", "lq", ARC),
    CarSpec("car_lq_marc", "lq", MARC),
    CarSpec("car_sky_arc", "sky", ARC),
    CarSpec("car_sky_marc", "sky", MARC),
)
BY_NAME = {s.name: s for s in SYSTEMS}
