"""The compiled closed loops the experiments run: the toolkit's model (every system
of codegen.spec, the PD benchmark among them), through the cffi binding."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from .. import binding, generate, spec
from ..config import Config


@dataclass
class Rig:
    """All compiled loops of one configuration; run(name, exo) -> {log name: samples}."""
    cfg: Config
    ext: binding.Extension
    _sims: dict = field(default_factory=dict)
    _bufs: dict = field(default_factory=dict)

    @classmethod
    def load(cls, cfg: Config) -> "Rig":
        # the paper's Section 4 is the quarter car's, whatever [codegen] systems says
        return cls(cfg, binding.load(generate.build_model(cfg, spec.SYSTEMS)))

    @property
    def T(self) -> float:
        return float(self.cfg["sample"]["T"])

    def names(self) -> list[str]:
        return [L.controller.name for L in self.ext.model.loops]

    def sim(self, name: str) -> binding.ClosedLoop:
        if name not in self._sims:
            self._sims[name] = binding.ClosedLoop(self.ext, name)
        return self._sims[name]

    def _buffer(self, shape: tuple[int, int], kind: str = "exo") -> np.ndarray:
        """One buffer per kind, replaced when the shape changes: memory bounded."""
        b = self._bufs.get(kind)
        if b is None or b.shape != shape:
            self._bufs[kind] = None          # freed before the next is allocated
            b = self._bufs[kind] = np.empty(shape, dtype=self.ext.dtype)
        return b

    def run(self, name: str, exo: Mapping[str, np.ndarray], n: int,
            ctrl_params: Mapping[str, float] | None = None,
            plant_params: Mapping[str, float] | None = None,
            reuse: bool = False, columns: Sequence[str] | None = None) -> dict[str, np.ndarray]:
        """Reset the loop (with parameters set first) and run n samples.
        Parameters not given take the block's configured defaults; exogenous
        inputs not given are zero.  Log columns by full name ("ctrl.x_sp") or short
        ("x_sp": the first column of that name).

        columns: only these log columns are kept (names the loop does not log are
        left out of the result); the loop then runs in chunks (ClosedLoop.run_columns)
        through one chunk-sized exogenous record and log (in cache, no fresh pages),
        with the same values as one call over the whole record (the loop's state
        is all in its structs).  None: the whole log, in one call.
        reuse: the result lies in a buffer overwritten by the next reuse run of its
        shape (for runs read before the next: no fresh pages each run)."""
        sim = self.sim(name)
        sim.configure(ctrl_params, plant_params)
        index = _log_index(sim.log_names)
        if columns is not None:
            keep = {c: index[c] for c in columns if c in index}
            G = sim.run_columns(exo, n, keep.values(),
                                out=self._buffer((len(keep), n), "columns") if reuse else None)
            return {k: G[r] for r, k in enumerate(keep)}
        E = sim.exogenous(exo, n, out=self._buffer((n, len(sim.exo_names))))
        log = sim.run(E, out=self._buffer((n, len(sim.log_names)), "log") if reuse else None)
        return {k: log[:, i] for k, i in index.items()}


def _log_index(log_names: Sequence[str]) -> dict[str, int]:
    """{name: log column}: full names, and short ones (without "plant." / "ctrl.") for
    the first column of that name."""
    short = {}
    for i, ln in enumerate(log_names):
        if ln.startswith(("plant.", "ctrl.")):
            short.setdefault(ln.split(".", 1)[1], i)
    return short | {ln: i for i, ln in enumerate(log_names)}
