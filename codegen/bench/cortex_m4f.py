"""Cortex-M4F counts: the float step under qemu-system-arm with the insn_count plugin."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from .. import baremetal, toolchain
from . import hand, m4_cycles
from .common import run_cmd
from .results import CortexM4F, StackUse

M4_FLAGS = toolchain.join(toolchain.M4F)
M4_CLOCK_HZ = 168e6
# Cycles per instruction assumed to turn instruction counts into CPU load.
# Most Cortex-M4 integer and single-precision FPU instructions issue in one
# cycle; loads take 2 (pipelined back-to-back), taken branches 1-3, vdiv.f32 and
# vsqrt.f32 14.  1.0 is the floor; 1.5 is the planning figure we state (it
# leaves room for loads, branches and a few divides/square roots per step;
# flash wait states at 168 MHz are assumed hidden by the ART accelerator).
CPI_FLOOR = 1.0
CPI_ASSUMED = 1.5


def missing_tools() -> str | None:
    return baremetal.missing()


def build_folder(work: Path) -> Path:
    """The one build folder of every harness of a run: the runtime and the plugin once."""
    return Path(work) / "m4_build"


def m4_runtime(work: Path) -> None:
    """The shared runtime and plugin built before the harnesses (which --quick builds
    side by side)."""
    baremetal.prepare(build_folder(work))


def m4_count(files_f: dict[str, str], name: str, U: np.ndarray, T: float,
             work: Path, theta: np.ndarray | None = None, tag: str = "",
             hand_written: bool = False) -> CortexM4F:
    """Instruction counts of the float step on the Cortex-M4F; `theta` (the stress
    record) is the theta_hat the harness sets into the state before each step.
    hand_written: the step of bench/hand/<name>_hand.c instead of the generated one
    (.text, stack and step size are then the hand-written object's)."""
    from ..harness.target.run_count import count_instructions
    rows = U.shape[0]
    m4 = work / f"m4_{name}{tag}"
    step = hand.step_symbol(name) if hand_written else f"{name}_step"
    extra = (hand.source(name),) if hand_written else ()
    # one build folder for every harness of the run: the runtime and the plugin once
    build, app = build_folder(work), f"{name}{tag}_m4"
    elf = baremetal.controller_elf(files_f, name, m4, rows,
                                   ("-fstack-usage", *(hand.defines("float") if hand_written else ())),
                                   theta_record=theta is not None, step=step, extra_sources=extra,
                                   build=build, app=app)
    (m4 / baremetal.IN_FILE).write_bytes(np.ascontiguousarray(U, dtype="<f4").tobytes())
    if theta is not None:
        (m4 / baremetal.THETA_FILE).write_bytes(np.ascontiguousarray(theta, dtype="<f4").tobytes())
    obj = baremetal.object_of(m4, name, build, app)
    if hand_written:
        obj = obj.with_name(f"{extra[0].stem}.o")
    # .text of the controller object, and which helper calls it makes
    size_out = run_cmd(["arm-none-eabi-size", "-A", str(obj)]).stdout
    text = sum(int(m.group(1)) for m in re.finditer(r"^\.text\S*\s+(\d+)", size_out, re.M))
    sizes = {m.group(2): int(m.group(1), 16) for m in re.finditer(
        r"^[0-9a-f]+ ([0-9a-f]+) [tT] (\S+)$", run_cmd(["arm-none-eabi-nm", "-S", str(obj)]).stdout, re.M)}
    undef = run_cmd(["arm-none-eabi-nm", "-u", str(obj)]).stdout.split()
    undef = sorted(s for s in undef if s != "U")
    stack = {}
    for line in obj.with_suffix(".su").read_text().splitlines():
        parts = line.split("\t")
        if len(parts) >= 3:
            stack[parts[0].split(":")[-1]] = StackUse(bytes=int(parts[1]), kind=parts[2])
    costs = m4_cycles.cost_table(elf, m4 / "m4_costs.txt")
    r = count_instructions(str(elf), str(baremetal.plugin(build)), n_windows_expected=rows,
                           per_window=True, timeout=300, cwd=str(m4), cost_table=str(costs))
    if r["returncode"] != 0 or f"{name}: steps={rows}" not in r["stdout"]:
        raise RuntimeError(f"{elf.name} exited with {r['returncode']}: {r['stdout']}")
    if any("unknown=0" not in w for w in r["warnings"]):
        raise RuntimeError(f"{elf.name}: insn_count: {'; '.join(r['warnings'])}")
    per = np.array(r["window_insns"], dtype=float) - 2.0   # the window's fixed 2 instructions
    worst = float(per.max())
    fixed_cycles, fixed_fetches = m4_cycles.window_overhead()
    cyc = np.array(r["window_cycles"], dtype=float) - fixed_cycles
    cyc_flash = cyc + m4_cycles.FLASH_WAIT_STATES * (np.array(r["window_fetches"], dtype=float) - fixed_fetches)

    def load(insns, cpi):
        return insns * cpi / (M4_CLOCK_HZ * T)
    step_stack = stack.get(step)
    return CortexM4F(
        steps=rows, flags=M4_FLAGS + " (bench/target Makefile, newlib-nano, -g -fstack-usage)",
        harness="templates/m4_main.c.jinja (the PIL harness; inputs read through semihosting)",
        insns_per_step_mean=float(per.mean()), insns_per_step_median=float(np.median(per)),
        insns_per_step_min=float(per.min()), insns_per_step_max=worst,
        insns_total=int(r["insns"]), text_bytes=text, undefined_symbols=undef,
        double_helpers=[s for s in undef if re.match(r"__aeabi_(d|[fil]2d|d2)", s)],
        stack=stack, step_stack_bytes=step_stack.bytes if step_stack else None,
        sample_period_s=T, clock_hz=M4_CLOCK_HZ, cpi_floor=CPI_FLOOR, cpi_assumed=CPI_ASSUMED,
        load_worst_cpi_floor=load(worst, CPI_FLOOR), load_worst_cpi_assumed=load(worst, CPI_ASSUMED),
        load_mean_cpi_assumed=load(float(per.mean()), CPI_ASSUMED), console=r["stdout"].strip(),
        step_text_bytes=sizes.get(step), outputs=(m4 / baremetal.OUT_FILE).read_bytes(),
        cycles_per_step_mean=float(cyc.mean()), cycles_per_step_max=float(cyc.max()),
        cycles_flash_per_step_mean=float(cyc_flash.mean()), cycles_flash_per_step_max=float(cyc_flash.max()),
        flash_wait_states=m4_cycles.FLASH_WAIT_STATES, branch_refill_cycles=m4_cycles.REFILL,
        load_worst_cycles=load(float(cyc.max()), 1.0), load_worst_cycles_flash=load(float(cyc_flash.max()), 1.0))
