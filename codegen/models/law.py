"""A force law as a value: what the rest of the toolkit asks of a law.

Each law's module (arc.py, marc.py, pd.py) ends with one `ForceLaw` beside its
equations; `codegen.models.LAWS` lists them.  systems.py declares a block by calling
`law.declare`, config.py checks the law's configuration section by its rules,
sample_check.py judges the laws with `sample_checked`, the study computes estimation
metrics from `estimates`: nothing decides what a law is from its name.

declare(b, cfg, F_d, F, v_rel, F_m) adds the law's parameters, states and next
states to the Builder b and returns its signals by name (at least those of
`outputs`).  F_d is the force command; F the force the law acts on; v_rel the
deflection rate; F_m the load cell when a second force sensor is fitted (only for
a law with `two_sensors`), else None.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

# What every force law outputs: the rig's spool input, the valve current an
# application writes, and the force the law tracks with its error (the studies'
# and experiments' tracking metrics read these).
REQUIRED_OUTPUTS = ("x_sp", "i_sv", "F_df", "z1")


@dataclass(frozen=True)
class Estimate:
    """An output that estimates a rig quantity: the truth is the rig's parameter
    `rig`, divided by the controller's parameter `nominal` when the estimate is
    normalised (theta_1 = beta_rig / beta_nom).  `metric`: the study's name for
    |estimate at the end - truth|."""
    metric: str
    output: str
    rig: str
    nominal: str | None = None

    def truth(self, rig_params, ctrl_params) -> float:
        t = float(rig_params[self.rig])
        return t / float(ctrl_params[self.nominal]) if self.nominal else t


@dataclass(frozen=True)
class ForceLaw:
    """One force law.

    section: its configuration table ([arc], [marc]; the PD gains live in
    [mainloop]); defaults: that table as TOML text (value, `# unit description` on
    each line, the format of defaults.toml) for a law whose table the packaged
    defaults.toml does not have.  Configuration rules of its keys (checked with
    every other rule before any work): positive, non_negative, ordered (lo < hi),
    within (lo <= key <= hi, key first).  runtime_rules: (lhs, rel, rhs, doc) that the
    generated NAME_check_params checks (block.Builder.require).  sample_checked: the
    ARC law's sampled-error bounds of sample_check apply to its section (it has
    c1, kappa, a_f, theta_1m/M, theta_hat0, pi_delta).  two_sensors: it can use a
    second force sensor.  estimates: what it identifies (empty: nothing)."""
    name: str
    title: str
    section: str
    declare: Callable
    outputs: tuple[tuple, ...]   # (name, unit, doc) or (name, unit, doc, ctype: block.WORD)
    defaults: str = ""
    positive: tuple[str, ...] = ()
    non_negative: tuple[str, ...] = ()
    ordered: tuple[tuple[str, str], ...] = ()
    within: tuple[tuple[str, str, str], ...] = ()
    runtime_rules: tuple[tuple[str, str, object, str], ...] = ()
    sample_checked: bool = False
    two_sensors: bool = False
    estimates: tuple[Estimate, ...] = ()

    def __post_init__(self) -> None:
        names = [o[0] for o in self.outputs]
        missing = [n for n in REQUIRED_OUTPUTS if n not in names]
        if missing:
            raise ValueError(f"force law {self.name}: outputs {missing} missing (every law outputs "
                             f"{', '.join(REQUIRED_OUTPUTS)})")
        if len(set(names)) != len(names):
            raise ValueError(f"force law {self.name}: an output named twice")
        for e in self.estimates:
            if e.output not in names:
                raise ValueError(f"force law {self.name}: estimate {e.output!r} is not an output")

    @property
    def identifies(self) -> bool:
        """It estimates rig parameters (the study's estimation metrics apply)."""
        return bool(self.estimates)

    def __repr__(self) -> str:      # a law is known by its name in messages and dumps
        return f"ForceLaw({self.name!r})"


def docs(cfg, section: str, overrides=None) -> dict[str, str]:
    """The descriptions of a configuration section, with the C-side wording of
    `overrides` where it differs."""
    return {**cfg.docs[section], **(overrides or {})}


def flag(value) -> float:
    """A boolean configuration value as the 0/1 runtime parameter the C reads."""
    return 1.0 if value else 0.0
