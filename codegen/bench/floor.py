"""The job that measures the hand-written floor (bench/hand/<ctrl>_hand.c) as the
generated step is measured, on the same records, and checks that its outputs are
the generated step's byte for byte."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from . import hand
from .callgrind import callgrind_count
from .cortex_m4f import m4_count
from .host import build_host_harness, host_checksum
from .results import Callgrind, CortexM4F, HandFloor, Skipped


def hand_floor(files_d: dict[str, str], files_f: dict[str, str], name: str, T: float,
               gen_exe: Path, inputs: Path, rows: int, cg_in: Path, cg_rows: int,
               U_m4: np.ndarray, Us: np.ndarray, theta, gen_m4, gen_m4s, work: Path):
    src = hand.source(name)
    if src is None:
        return Skipped(f"no hand-written step (bench/hand/{name}_hand.c)")
    if not (isinstance(gen_m4, CortexM4F) and isinstance(gen_m4s, CortexM4F)):
        return Skipped("the generated step's Cortex-M4F counts are missing")
    exe = build_host_harness(files_d, name, work, hand_written=True)
    cg = callgrind_count(exe, name, cg_in, cg_rows, work, step=hand.step_symbol(name))
    if not isinstance(cg, Callgrind):
        return cg
    m4 = m4_count(files_f, name, U_m4, T, work, tag="_hand", hand_written=True)
    m4s = m4_count(files_f, name, Us, T, work, theta=theta, tag="_hand_stress", hand_written=True)
    return HandFloor(
        source=f"bench/hand/{src.name}", callgrind_ir_per_step=cg.instructions_per_step,
        m4_mean=m4.insns_per_step_mean, m4_stress_mean=m4s.insns_per_step_mean,
        m4_stress_worst=m4s.insns_per_step_max, m4_text_bytes=m4.text_bytes,
        m4_step_text_bytes=m4.step_text_bytes, m4_step_stack_bytes=m4.step_stack_bytes,
        identical_host=host_checksum(exe, inputs, rows) == host_checksum(gen_exe, inputs, rows),
        identical_m4=m4.outputs == gen_m4.outputs, identical_m4_stress=m4s.outputs == gen_m4s.outputs)
