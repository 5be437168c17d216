"""The full car as generate.build_model sees it: a selection of car systems (their
specs' `layer` is this module) gives a Model whose plant is the car rig.

The car's main-loop design (design.compute) is made once per model and gated before
any block is built (design.gate: the body laws in use, the combined sampled loop,
each corner's rig); the force laws' sample-period check is the quarter car's.
"""
from __future__ import annotations

from .. import sample_check, spec as quarter_spec
from ..config import Config
from . import blocks, design as car_design

# The example main loop of a car model drives four valves (templates/car_example_main.c.jinja).
TEMPLATES = (("example_main.c", "car_example_main.c.jinja"),)


def build_model(cfg: Config, selection, designs=None):
    from ..generate import Model
    d = designs if isinstance(designs, car_design.CarDesign) else car_design.compute(cfg)
    laws = tuple(dict.fromkeys(s.law for s in selection))
    car_design.gate(cfg, d, [s.main for s in selection], laws)
    sample_check.check(cfg, quarter_spec.laws_of(selection))
    plant = blocks.plant_block(cfg)
    ctrl = tuple(blocks.controller_block(cfg, s, d) for s in selection)
    return Model(controllers=ctrl, plant=plant, loops=tuple(blocks.loop(plant, c) for c in ctrl),
                 config=cfg, templates=TEMPLATES)
