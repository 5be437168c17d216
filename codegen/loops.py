"""Closed loops: how a controller block and the rig block are wired together.

Which inputs a controller has, what each measures on the rig and which exogenous
signal (noise, command) adds to it is codegen.spec's data (SystemSpec.inputs, .exo);
a Loop is that data joined with the two blocks.  The wiring is data, read twice: by the C template of the closed-loop simulator
and by the symbolic reference (simulate.py), so both run the same loop.

Within step k: the rig's outputs from its state x_k and the exogenous inputs,
then the controller's step on its measurements, then the rig's update over the
sample period with the spool command held.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from .block import Block, Signal
from .spec import SystemSpec

@dataclass(frozen=True)
class Term:
    source: str   # "exo", "plant" (plant output) or "ctrl" (controller output)
    name: str


@dataclass(frozen=True)
class Loop:
    name: str
    doc: str
    plant: Block
    controller: Block
    exo: tuple[Signal, ...]
    # controller input -> sum of terms (plant outputs and exogenous signals)
    controller_inputs: tuple[tuple[str, tuple[Term, ...]], ...]
    # plant input -> one term (exogenous, or a controller output)
    plant_inputs: tuple[tuple[str, Term], ...]
    # verify's scenario of the loop, (loop, T, duration, seed) -> exogenous record;
    # None: the quarter car's (verify.scenario)
    scenario: Callable | None = None

    def log_names(self) -> list[str]:
        """Column names of one record row, in memory order."""
        return ([f"x.{n}" for n in self.plant.names("state")]
                + [f"xc.{n}" for n in self.controller.names("state")]
                + [f"plant.{n}" for n in self.plant.names("outputs")]
                + [f"ctrl.{n}" for n in self.controller.names("outputs")])

    # --- C text for the template -------------------------------------------------
    def _c_term(self, t: Term) -> str:
        return {"exo": "e->", "plant": "r->plant.", "ctrl": "r->ctrl."}[t.source] + t.name

    def c_lines(self, zero: str) -> dict[str, list[str]]:
        """Statements of one step, in the three places the template puts them."""
        direct = [f"pu.{dst} = {self._c_term(t) if t.source == 'exo' else zero};"
                  for dst, t in self.plant_inputs]
        ctrl = [f"cu.{dst} = {' + '.join(self._c_term(t) for t in terms)};"
                for dst, terms in self.controller_inputs]
        feedback = [f"pu.{dst} = {self._c_term(t)};" for dst, t in self.plant_inputs
                    if t.source == "ctrl"]
        return {"c_plant_direct": direct, "c_controller_inputs": ctrl, "c_plant_feedback": feedback}


# the rig's inputs in every closed loop: road and disturbance exogenous, the spool commanded
PLANT_INPUTS = (
    ("xr_dot", Term("exo", "xr_dot")),
    ("d", Term("exo", "d")),
    ("x_sp_cmd", Term("ctrl", "x_sp")),
)


def loop(plant: Block, controller: Block, system: SystemSpec | None = None) -> Loop:
    """The closed loop of a controller on the rig, wired as its spec says (system, or
    the spec the block was built from).  Each controller input is the rig output it
    measures plus its noise, or an exogenous command (F_d of a force loop alone)."""
    system = system or controller.spec
    if system is None:
        raise ValueError(f"{controller.name}: no system spec to wire its loop from")
    want = [m.name for m in system.inputs]
    if controller.names("inputs") != want:
        raise ValueError(f"{controller.name}: inputs {controller.names('inputs')} are not those "
                         f"of its spec {system.name} ({want})")
    if system.full:
        doc = f"{controller.name.upper().replace('_', '-')} full system on the simulated quarter car"
    else:
        doc = f"{controller.name.upper()} force loop on the simulated rig"
    return Loop(
        name=f"sim_{controller.name}", doc=doc, plant=plant, controller=controller, exo=system.exo,
        controller_inputs=tuple(
            (m.name, (Term("exo", m.exo),) if m.plant is None else (Term("plant", m.plant), Term("exo", m.exo)))
            for m in system.inputs),
        plant_inputs=PLANT_INPUTS,
    )
