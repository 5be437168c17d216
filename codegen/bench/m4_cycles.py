"""A Cortex-M4F cycle estimate per step from the instructions QEMU executes.

QEMU counts instructions, not cycles.  This module gives every instruction of the
harness ELF (arm-none-eabi-objdump) its cost from the Cortex-M4 Technical Reference
Manual (ARM DDI 0439B, Table 3-1 "Cortex-M4 instruction set summary" and Table 7-1
"FPU instruction set"), and bench/target's insn_count plugin adds those costs up
along the executed path of each measured step (cost=/cout=).  The model:

- data processing, multiply and multiply-accumulate (single-cycle MAC), IT, NOP: 1;
  SDIV/UDIV 2-12: taken as 12;
- LDR/STR (all single forms) 2, or 1 right after another single load or store
  (the TRM's pipelining of neighbouring loads and stores); LDRD/STRD 3;
  LDM/STM/PUSH/POP 1 + N (N registers);
- FPU: VADD, VSUB, VMUL, VNMUL, VABS, VNEG, VCMP(E), VCVT, VMOV, VMRS/VMSR 1; VMOV of
  two core registers 2; VMLA/VMLS/VNMLA/VNMLS/VFMA/VFMS/VFNMA/VFNMS 3; VDIV and
  VSQRT 14; VLDR/VSTR 2; VLDM/VSTM/VPUSH/VPOP 1 + N (N single registers);
- a branch costs 1 and, when control does not go on to the next instruction (a
  taken branch, BL, BX, POP {pc}), REFILL more cycles for the pipeline refill (the
  TRM's P, 1 to 3: taken as REFILL);
- flash wait states (a stated parameter): paid by every fetch from a new address,
  each taken transfer of control and each literal load from the code (PC-relative
  LDR/VLDR); sequential fetches are taken as hidden by the prefetch buffer.  The
  plugin counts those fetches per step, so cycles(W) = cycles(0) + W * fetches.

Limits: an instruction skipped by IT (condition false) is costed as if it
issued; no stalls between dependent FPU instructions, no bus contention, no
caches (an STM32's ART accelerator hides the wait states on a hit: wait_states=0
is that case, the flash figure its miss on every transfer).  docs/bench.md states
the model beside the figures.
"""
from __future__ import annotations

import re
from pathlib import Path

from .common import run_cmd

REFILL = 2            # the TRM's P, 1..3 cycles
FLASH_WAIT_STATES = 5  # STM32F4 flash at 168 MHz (RM0090: 5 wait states at 2.7-3.6 V)

_COND = "(?:eq|ne|cs|hs|cc|lo|mi|pl|vs|vc|hi|ls|ge|lt|gt|le|al)?"
_LINE = re.compile(r"^\s*([0-9a-f]+):\s+((?:[0-9a-f]{4} ?){1,2})\s+(\S+)\s*(.*)$")

_ONE_FP = ("vadd", "vsub", "vmul", "vnmul", "vabs", "vneg", "vcmpe", "vcmp", "vcvt", "vmrs",
           "vmsr", "vmov")
_MAC_FP = ("vmla", "vmls", "vnmla", "vnmls", "vfma", "vfms", "vfnma", "vfnms")
_BRANCH = re.compile(rf"^(?:b|bl|blx|bx){_COND}$|^(?:cbz|cbnz)$")


def _registers(operands: str) -> int:
    """Registers in a register list {r4, r5-r7, lr} (d registers count two words)."""
    m = re.search(r"\{([^}]*)\}", operands)
    if not m:
        return 1
    n = 0
    for part in m.group(1).split(","):
        part = part.strip()
        words = 2 if part.startswith("d") else 1
        if "-" in part:
            a, b = (int(re.sub(r"\D", "", x)) for x in part.split("-"))
            n += (b - a + 1) * words
        elif part:
            n += words
    return n


def cost(mnemonic: str, operands: str, refill: int = REFILL) -> tuple[int, int, int, int]:
    """(BASE, TAKEN, LS, LIT) of one instruction: its cycles, the cycles more when
    control does not go on to the next instruction, 1 if it is a single load or
    store, 1 if it loads a literal from the code."""
    lit = 1 if "[pc" in operands else 0
    return (*_cost(mnemonic, operands, refill), lit)


def _cost(mnemonic: str, operands: str, refill: int) -> tuple[int, int, int]:
    m = re.sub(r"\.(w|n)$", "", mnemonic.lower())
    m = re.sub(r"\.(f32|f64|u32|s32|32|64|u16|s16|u8|s8).*$", "", m)
    transfer = refill
    if _BRANCH.match(m):
        return 1, transfer, 0
    if m in ("tbb", "tbh"):
        return 2, transfer, 0
    if re.match(rf"^(?:pop|ldm(?:ia|fd|db)?){_COND}(?:\.w)?$", m):
        return 1 + _registers(operands), transfer, 0
    if re.match(rf"^(?:push|stm(?:ia|ea|db|fd)?){_COND}$", m):
        return 1 + _registers(operands), 0, 0
    if re.match(rf"^(?:vpush|vpop|vldm(?:ia|db)?|vstm(?:ia|db)?){_COND}$", m):
        return 1 + _registers(operands), 0, 0
    if re.match(rf"^(?:ldrd|strd){_COND}$", m):
        return 3, 0, 0
    if re.match(rf"^(?:ldr|str)(?:b|h|sb|sh|ex|exb|exh|t|bt|ht)?{_COND}$", m):
        # a load into pc transfers control
        return 2, transfer if re.match(r"^\s*pc\b", operands) else 0, 1
    if re.match(rf"^(?:vldr|vstr){_COND}$", m):
        return 2, 0, 0
    if re.match(rf"^(?:vdiv|vsqrt){_COND}$", m):
        return 14, 0, 0
    if any(re.match(rf"^{p}{_COND}$", m) for p in _MAC_FP):
        return 3, 0, 0
    if re.match(rf"^vmov{_COND}$", m) and operands.count(",") == 2:
        return 2, 0, 0          # two core registers <-> a double or two singles
    if any(re.match(rf"^{p}{_COND}$", m) for p in _ONE_FP):
        return 1, 0, 0
    if re.match(rf"^(?:sdiv|udiv){_COND}$", m):
        return 12, 0, 0
    if re.match(r"^(?:mov|add|sub)\w*$", m) and re.match(r"^\s*pc\b", operands):
        return 1, transfer, 0   # a write to pc
    return 1, 0, 0


def cost_table(elf: Path, out: Path, refill: int = REFILL) -> Path:
    """The plugin's cost=FILE for every instruction of elf, in address order."""
    text = run_cmd(["arm-none-eabi-objdump", "-d", str(elf)]).stdout
    rows = []
    for line in text.splitlines():
        mt = _LINE.match(line)
        if not mt or mt.group(3).startswith("."):       # .word, .short: literal data
            continue
        addr, raw, mnemonic, operands = mt.groups()
        size = 2 * len(raw.split())
        base, taken, ls, lit = cost(mnemonic, operands.split("@")[0].split(";")[0], refill)
        rows.append((int(addr, 16), size, base, taken, ls, lit))
    rows.sort()
    out.write_text("".join(f"{a:x} {s} {b} {t} {ls} {lit}\n" for a, s, b, t, ls, lit in rows),
                   encoding="ascii")
    return out


def window_overhead(refill: int = REFILL) -> tuple[int, int]:
    """Cycles and fetches of the window's fixed 2 instructions (bench_start's `bx lr`,
    the `bl bench_stop`): both transfer control."""
    return 2 * (1 + refill), 2
