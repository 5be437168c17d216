"""The full car (issue 22): four corners of the quarter car's rig under one rigid body,
a body loop (modal LQ or skyhook) over four instances of a force law.

- vehicle.py  the [vehicle] table: its rules, the geometry, each corner's rig values
- spec.py     the car systems as data (CarSpec, SYSTEMS): inputs, exogenous record
- design.py   the linear car, the modal LQ, skyhook, passive and LQ-ideal baselines,
              the stability gate of the combined sampled loop
- blocks.py   the car rig block, the controller blocks (one law declared per corner),
              their closed loops, the verification scenario
- layer.py    build_model for a selection of car systems (generate.build_model asks it)

The maths is in codegen/models/car.py (on top of suspension, actuator and rig).
"""
