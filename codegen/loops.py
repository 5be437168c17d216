"""Closed loops: how a controller block and the rig block are wired together.

The wiring is data, read twice: by the C template of the closed-loop simulator
and by the symbolic reference (simulate.py), so both run the same loop.

Within step k: the rig's outputs from its state x_k and the exogenous inputs,
then the controller's step on its measurements, then the rig's update over the
sample period with the spool command held.
"""
from __future__ import annotations

from dataclasses import dataclass

from .block import Block, Signal

# Exogenous record of the force-loop simulator, one row per sample period.
FORCE_EXO = (
    Signal("F_d", "N", "force command"),
    Signal("xr_dot", "m/s", "road velocity"),
    Signal("d", "N/s", "disturbance on F_a'"),
    Signal("n_F", "N", "noise on the force measurement"),
    Signal("n_v", "m/s", "noise on the deflection-rate measurement"),
)


# Exogenous record of the full-system simulator: road input, disturbance and noise
# on each measurement (the LQ variants add noise on the full state they are fed).
FULL_EXO = (
    Signal("xr_dot", "m/s", "road velocity (road displacement is implied: the rig's state "
                            "holds the tyre deflection x_r - x_w)"),
    Signal("d", "N/s", "disturbance on F_a'"),
    Signal("n_stroke", "m", "noise on the stroke measurement"),
    Signal("n_acc_w", "m/s^2", "noise on the wheel acceleration"),
    Signal("n_acc_c", "m/s^2", "noise on the body acceleration"),
    Signal("n_F", "N", "noise on the force measurement"),
    Signal("n_v", "m/s", "noise on the deflection-rate measurement"),
)
# ... and with two force sensors (MARC_pf): noise on the load cell too.
FORCE_EXO_2 = FORCE_EXO + (Signal("n_Fm", "N", "noise on the load-cell force"),)

FLUID_FORCE_EXO = (Signal("n_Fp", "N", "noise on the fluid force (chamber pressures)"),)

FULL_STATE_EXO = (
    Signal("n_X1", "m", "noise on the tyre deflection fed to LQ"),
    Signal("n_X2", "m/s", "noise on the wheel velocity fed to LQ"),
    Signal("n_X3", "m", "noise on the stroke fed to LQ as X3"),
    Signal("n_X4", "m/s", "noise on the body velocity fed to LQ"),
)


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


def force_loop(plant: Block, controller: Block) -> Loop:
    """A force-loop controller on the rig: force command and road as inputs.

    One force sensor: F is the load cell (F_m).  Two (the controller has an F_m
    input): F is the fluid force F_a from the chamber pressures, F_m the load cell."""
    two = "F_m" in controller.names("inputs")
    forces = ((("F", (Term("plant", "F_a"), Term("exo", "n_F"))),
               ("F_m", (Term("plant", "F_m"), Term("exo", "n_Fm")))) if two else
              (("F", (Term("plant", "F_m"), Term("exo", "n_F"))),))
    return Loop(
        name=f"sim_{controller.name}",
        doc=f"{controller.name.upper()} force loop on the simulated rig",
        plant=plant, controller=controller, exo=FORCE_EXO_2 if two else FORCE_EXO,
        controller_inputs=(("F_d", (Term("exo", "F_d"),)),) + forces + (
            ("v_rel", (Term("plant", "v_rel"), Term("exo", "n_v"))),
        ),
        plant_inputs=(
            ("xr_dot", Term("exo", "xr_dot")),
            ("d", Term("exo", "d")),
            ("x_sp_cmd", Term("ctrl", "x_sp")),
        ),
    )


# controller input of a full system -> the rig output it measures
FULL_MEASURED = (("stroke", "stroke"), ("acc_w", "acc_w"), ("acc_c", "acc_c"), ("F", "F_m"),
                 ("v_rel", "v_rel"))
FULL_STATE_MEASURED = (("X1", "tyre"), ("X2", "v_w"), ("X3", "stroke"), ("X4", "v_c"))


def full_loop(plant: Block, controller: Block) -> Loop:
    """A full system (main loop + force loop) on the rig: the whole quarter car on a road."""
    lq = "X1" in controller.names("inputs")
    two = "F_p" in controller.names("inputs")        # the two-sensor MARC: the fluid force too
    noise = {"stroke": "n_stroke", "acc_w": "n_acc_w", "acc_c": "n_acc_c", "F": "n_F", "v_rel": "n_v",
             "X1": "n_X1", "X2": "n_X2", "X3": "n_X3", "X4": "n_X4", "F_p": "n_Fp"}
    wiring = FULL_MEASURED + (FULL_STATE_MEASURED if lq else ()) + ((("F_p", "F_a"),) if two else ())
    return Loop(
        name=f"sim_{controller.name}",
        doc=f"{controller.name.upper().replace('_', '-')} full system on the simulated quarter car",
        plant=plant, controller=controller,
        exo=FULL_EXO + (FULL_STATE_EXO if lq else ()) + (FLUID_FORCE_EXO if two else ()),
        controller_inputs=tuple((dst, (Term("plant", src), Term("exo", noise[dst])))
                                for dst, src in wiring),
        plant_inputs=(
            ("xr_dot", Term("exo", "xr_dot")),
            ("d", Term("exo", "d")),
            ("x_sp_cmd", Term("ctrl", "x_sp")),
        ),
    )
