"""Absence of run-time errors in each generated step, by Frama-C's EVA (abstract
interpretation over intervals), for `marc-codegen evidence` and CI.

For a controller NAME the generator writes a harness (eva_NAME.c) and runs
`frama-c -eva` on it with NAME.c:

* the parameters: the configured ones after NAME_prepare, exactly (each field as a
  hexadecimal literal printed by the compiled C itself); NAME_init is analysed too,
  from the configured literals;
* the inputs: each over its whole plausibility box |u_i| <= limit_i;
* the state: each field over a stated box.  A state whose update is a constant
  (`started`) takes its two values; every other state's box is found by iterating
  EVA on one step from the initial state, each round one analysis of the whole box:
  a box EVA does not show invariant (its assertion `box_<state>` after the step)
  takes the hull EVA computed, and after HULL_ROUNDS such rounds GROWTH times more
  (Box.grown); a box missed narrowly (by less than NEAR of its width) is pushed out
  to the secant's fixed point (Box.accelerated: a contracting filter creeps towards
  its box), and one missed narrowly NEAR_ROUNDS times once nothing grows widely gets
  its own sub-analysis with its interval cut into PIECES pieces (`split`: intervals
  forget that x and x' are one x).  The models write their filters with the state
  once (x (1 - a) + a u), so that the whole box's analysis sees them contract and a
  cut is rarely needed.  `stated` boxes (a previous run's eva_boxes.json) are the
  start instead;
* a state of an affine subsystem whose |A| has spectral radius >= 1 (the LQG
  observer: then no box is invariant under one step) gets the bound of every state
  reachable from the reset instead, sum_j |A^j B| u_max (numpy), stated as such;
* a second run with infinite and out-of-box inputs (one input at a time +inf, -inf,
  beyond +limit, beyond -limit, the others in their box; then every input +inf),
  under -warn-special-float none: the assertions say that the guards absorb them
  (the input's fault bit, every output finite, the spool command 0, the state in
  its box).  NaN: EVA keeps both branches of the guard on a NaN (nan_probe measures
  it), so the NaN case is argued from C99 Annex F, not by EVA.

libm: EVA has no builtin for tanh and expm1; the harness gives them an ACSL
contract (finite in, finite out, tanh in [-1, 1], expm1 >= -1 with x's sign), an assumption on
the C library that the report states.  Every alarm and every assertion not proven
valid is returned with its line, for the report to name.
"""
from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca
import numpy as np

from . import toolchain
from .block import Block

PIECES = 4                 # pieces of a state's own interval per sub-analysis
GROWTH = 3.0               # a box that does not hold becomes GROWTH x the hull EVA found
MAX_ROUNDS = 30
MAX_BOX = 1e100             # a state whose box would pass this has none (reported)
NEAR = 0.1                 # a box missed by less than NEAR x its width is missed narrowly
ACCEL = 10.0               # a narrow miss moves the bound ACCEL x the miss beyond the hull
MARGIN = 0.05              # beyond an extrapolated fixed point, of the move to it
NEAR_ROUNDS = 6            # narrow misses before the state's own interval is cut
HULL_ROUNDS = 2            # rounds a failing box takes the plain hull before it is widened
OPTIONS = ("-eva", "-eva-no-show-progress", "-eva-subdivide-non-linear", "16")
LIBM_SPEC = """\
/* ACSL contracts of the libm functions EVA has no builtin for: an assumption on the
 * C library (C99 7.12: tanh is in [-1, 1], expm1(x) > -1 with the sign of x; both
 * finite for finite x, expm1 for x <= 709). */
/*@ requires finite_arg: \\is_finite(x);
    assigns \\result \\from x;
    ensures finite_result: \\is_finite(\\result);
    ensures range: -1.0 <= \\result <= 1.0; */
extern double tanh(double x);
/*@ requires finite_arg: \\is_finite(x);
    assigns \\result \\from x;
    ensures finite_result: \\is_finite(\\result);
    ensures range: -1.0f <= \\result <= 1.0f; */
extern float tanhf(float x);
/*@ requires finite_arg: \\is_finite(x) && x <= 709.0;
    assigns \\result \\from x;
    ensures finite_result: \\is_finite(\\result);
    ensures range: \\result >= -1.0;
    behavior nonpositive:
      assumes x <= 0.0;
      ensures sign: \\result <= 0.0;
    behavior positive:
      assumes x > 0.0;
      ensures sign: \\result > 0.0; */
extern double expm1(double x);
/*@ requires finite_arg: \\is_finite(x) && x <= 88.0f;
    assigns \\result \\from x;
    ensures finite_result: \\is_finite(\\result);
    ensures range: \\result >= -1.0f;
    behavior nonpositive:
      assumes x <= 0.0f;
      ensures sign: \\result <= 0.0f;
    behavior positive:
      assumes x > 0.0f;
      ensures sign: \\result > 0.0f; */
extern float expm1f(float x);
"""


# What EVA does with a comparison with NaN, measured on this program by nan_probe().
NAN_PROBE = """\
#include <math.h>
#include "__fc_builtin.h"
int main(void)
{
    double z = 0.0;
    double q = z / z;                   /* NaN */
    int value = (fabs(q) <= 3.0);       /* C99 F.8.3: 0 */
    int branch = 0;
    if (!(fabs(q) <= 3.0)) {            /* the generated guard's form */
        branch = 1;
    }
    Frama_C_show_each_probe(value, branch);
    return 0;
}
"""


class EvaError(RuntimeError):
    """Frama-C missing or failing; the message names it."""


def frama_c() -> str:
    exe = shutil.which("frama-c")
    if exe is None:
        raise EvaError("frama-c not found (Debian: apt install frama-c-base)")
    return exe


def version() -> str:
    r = subprocess.run([frama_c(), "-version"], capture_output=True, text=True, timeout=60)
    return r.stdout.strip()


@dataclass
class Box:
    lo: float
    hi: float
    kind: str = "invariant"      # invariant | flag | reachable
    why: str = ""

    def grown(self, lo: float, hi: float, widen: bool) -> "Box":
        """The box grown to hold [lo, hi].  An outer bound (moving away from zero): to the
        hull, or (widen) GROWTH times further out, so that a contracting filter's box is
        reached in a few rounds.  An inner bound (a positive lower bound moving towards
        zero): to the hull, which a clamped state reaches at once, or (widen) GROWTH
        times nearer zero, never across it (theta_hat stays positive), or to zero when it
        fell by more than a factor 1e3 in one round (a covariance P / (1 + ...) tends to
        zero and never reaches it)."""
        def side(v: float, old: float, up: bool) -> float:
            if (v > 0) == up or v == 0.0:          # outer
                return v * GROWTH if widen and v != 0.0 else v
            if abs(v) < abs(old) * 1e-3:
                return 0.0
            return v / GROWTH if widen else v      # inner: towards zero, never across it
        return Box(side(lo, self.lo, False) if lo < self.lo else self.lo,
                   side(hi, self.hi, True) if hi > self.hi else self.hi, self.kind)


    def accelerated(self, lo: float, hi: float, last: "tuple[Box, float, float] | None") -> "Box":
        """The box holding [lo, hi] with each bound that moved out moved further: to the
        fixed point of the secant through the last round's (bound, hull) and this one's
        (a contracting filter's hull is about a X + U: X* = U / (1 - a)), with a margin
        MARGIN, when that is further out; else ACCEL times its move further (not across
        zero)."""
        def side(v: float, old: float, prev: tuple[float, float] | None) -> float:
            w = v + (v - old) * ACCEL
            if prev is not None and prev[0] != old:
                a = (v - prev[1]) / (old - prev[0])
                if 0.0 <= a < 1.0:
                    star = (v - a * old) / (1.0 - a)
                    star += (star - old) * MARGIN
                    if abs(star) > abs(w):
                        w = star
            return w if (w > 0) == (v > 0) or v == 0.0 else 0.0
        return Box(side(lo, self.lo, (last[0].lo, last[1]) if last else None) if lo < self.lo else self.lo,
                   side(hi, self.hi, (last[0].hi, last[2]) if last else None) if hi > self.hi else self.hi,
                   self.kind)


@dataclass
class Finding:
    line: int
    where: str          # file:line
    text: str           # the alarm or the assertion, as EVA prints it
    source: str = ""    # the C statement of that line


@dataclass
class Result:
    controller: str
    precision: str
    boxes: dict[str, Box]
    rounds: int
    alarms: list[Finding] = field(default_factory=list)          # main run, NAME.c
    unproven: list[Finding] = field(default_factory=list)        # assertions not valid (main run)
    guard_unproven: list[Finding] = field(default_factory=list)  # non-finite run
    guard_alarms: list[Finding] = field(default_factory=list)
    seconds: float = 0.0
    command: str = ""
    cases: int = 0
    held_as_stated: bool = False     # the stated boxes held without growing
    cut: list[str] = field(default_factory=list)    # states analysed with their interval cut


# --- what the harness needs from the block -----------------------------------------

def _literal(v: float, precision: str) -> str:
    if precision == "float":
        return float(np.float32(v)).hex() + "F"
    return float(v).hex()


def exact_params(files: dict[str, str], b: Block, derived: list[str], precision: str, work: Path) -> dict[str, str]:
    """{field: C literal} of the prepared parameters, printed by the compiled C (%a)."""
    work.mkdir(parents=True, exist_ok=True)
    for n, t in files.items():
        if n.endswith((".c", ".h")):
            (work / n).write_text(t, encoding="utf-8")
    fields = b.names("params") + ["d." + d for d in derived]
    lines = [f'    printf("{f} %a\\n", (double)p.{f});' for f in fields]
    src = (f'#include <stdio.h>\n#include "{b.name}.h"\nint main(void)\n{{\n    {b.name}_params_t p;\n'
           f'    {b.name}_state_t x;\n    {b.name}_init(&p, &x);\n' + "\n".join(lines) +
           '\n    printf("d.sealed %u\\n", p.d.sealed);\n    return 0;\n}\n')
    (work / "print_params.c").write_text(src, encoding="utf-8")
    exe = work / "print_params"
    subprocess.run(["cc", *toolchain.HOST, f"-I{work}", str(work / "print_params.c"), str(work / f"{b.name}.c"),
                    "-lm", "-o", str(exe)], check=True, capture_output=True, timeout=300)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True, timeout=60).stdout
    vals = {}
    ints = set(b.int_fields("params")) | {"d.sealed"}     # flags: an unsigned literal
    for line in out.splitlines():
        k, v = line.split()
        if k == "d.sealed":
            vals[k] = f"{v}U"
        else:
            vals[k] = f"{int(float.fromhex(v))}U" if k in ints else _literal(float.fromhex(v), precision)
    return vals


def _next_exprs(b: Block):
    f = b.printed_step
    args = f.sx_in()
    res = f.call(args)
    ny = len(b.outputs)
    return args, res[ny:]


def flag_states(b: Block) -> dict[str, tuple[float, float]]:
    """States whose update is a constant: {name: (initial, constant)} (e.g. started)."""
    _, nxt = _next_exprs(b)
    reset = [float(v) for v in b.reset(*[s.default for s in b.params])]
    out = {}
    for j, s in enumerate(b.state):
        e = ca.SX(nxt[j])
        if e.is_constant():
            out[s.name] = (reset[j], float(ca.evalf(e)))
    return out


def affine_subsystems(b: Block) -> dict[str, tuple[np.ndarray, np.ndarray, list[str], list[str]]]:
    """States whose update is affine in themselves and the inputs only, as one
    subsystem x' = A x + B u + c: {first state: (A, B, states, inputs)}."""
    args, nxt = _next_exprs(b)
    P, X, U = len(b.params), len(b.state), len(b.inputs)
    xs, us = args[P:P + X], args[P + X:]
    members = []
    for j in range(X):
        e = ca.SX(nxt[j])
        if e.is_constant():
            continue
        dep_x = [i for i in range(X) if ca.depends_on(e, ca.SX(xs[i]))]
        members.append((j, dep_x, e))
    # the largest set closed under "depends on" whose updates are affine with constant slopes
    cand = {j for j, _, _ in members}
    changed = True
    while changed:
        changed = False
        for j, dep, e in members:
            if j in cand and (not set(dep) <= cand):
                cand.discard(j)
                changed = True
    pvals = [s.default for s in b.params]
    sub = sorted(cand)
    keep = []
    for j in sub:
        e = ca.SX(nxt[j])
        vars_ = ca.vertcat(*[ca.SX(xs[i]) for i in sub], *[ca.SX(u) for u in us])
        J = ca.jacobian(e, vars_)
        if ca.depends_on(J, vars_):
            continue
        keep.append(j)
    if len(keep) < 2 or keep != sub:
        return {}
    vars_ = ca.vertcat(*[ca.SX(xs[i]) for i in sub], *[ca.SX(u) for u in us])
    E = ca.vertcat(*[ca.SX(nxt[j]) for j in sub])
    J = ca.Function("J", list(args[:P]), [ca.jacobian(E, vars_)])(*pvals)
    J = np.array(J, dtype=float)
    A, Bm = J[:, :len(sub)], J[:, len(sub):]
    used = [k for k in range(U) if np.any(Bm[:, k] != 0)]
    return {b.state[sub[0]].name: (A, Bm[:, used], [b.state[i].name for i in sub],
                                   [b.inputs[k].name for k in used])}


def reachable_bound(A: np.ndarray, Bu: np.ndarray, steps: int = 2_000_000) -> tuple[np.ndarray, str]:
    """Componentwise bound on x_k = sum_j A^j B u_{k-1-j}, |u| <= 1 (Bu: B scaled by
    u_max), from x_0 = 0: sum_j |A^j B| 1 (what the worst input sequence reaches),
    summed over N steps until q = ||A^N||_inf < 1e-6, plus the tail
    q / (1 - q) * sum_{j<N} ||A^j B||_inf."""
    total = np.zeros(A.shape[0])
    S = 0.0
    M = np.eye(A.shape[0])
    for j in range(steps):
        MB = M @ Bu
        total += np.abs(MB).sum(axis=1)
        S += np.abs(MB).sum(axis=1).max()
        M = M @ A
        if j % 1024 == 1023:
            q = np.abs(M).sum(axis=1).max()
            if q < 1e-6:
                tail = q / (1 - q) * S
                return total + tail, (f"sum of |A^j B| u_max over {j + 1} steps plus the tail bound "
                                      f"{tail:.3g} (||A^{j + 1}||_inf = {q:.3g})")
    raise EvaError("the affine subsystem's reachable set did not converge (spectral radius >= 1?)")


# --- the harness ---------------------------------------------------------------------

_SHOW = re.compile(r":(\d+): Frama_C_show_each_(\w+):\s*(.*)")
_ALARM = re.compile(r"^\[eva:alarm\] ([^:]+):(\d+): Warning: *(.*)$")
_NUM = r"-?(?:\d+(?:\.\d*)?(?:e[-+]?\d+)?|inf)"


def _outward(lo: float, hi: float) -> tuple[float, float]:
    """EVA prints 12 significant digits: widen what it printed to cover what it meant."""
    return lo - abs(lo) * 1e-11, hi + abs(hi) * 1e-11      # an exact 0 is printed as 0.


def _interval(text: str) -> tuple[float, float]:
    text = text.strip().rstrip(",")
    m = re.fullmatch(rf"\[({_NUM})\s*\.\.\s*({_NUM})\]", text)
    if m:
        return _outward(float(m.group(1)), float(m.group(2)))
    m = re.fullmatch(r"\{(.*)\}", text)
    if m:
        vals = [float(v) for v in m.group(1).replace(";", " ").split()]
        return _outward(min(vals), max(vals))
    raise EvaError(f"unexpected EVA value {text!r}")


def _fmt(v: float) -> str:
    """A bound as a hexadecimal literal: the same value in C and in ACSL (a decimal in
    ACSL is the real number itself, not the double C rounds it to)."""
    return float(v).hex()


def _representable(boxes: dict[str, Box], precision: str) -> dict[str, Box]:
    """Bounds the precision holds exactly, rounded outward (float32 for a float build)."""
    if precision == "double":
        return boxes
    out = {}
    for k, bx in boxes.items():
        lo, hi = np.float32(bx.lo), np.float32(bx.hi)
        if float(lo) > bx.lo:
            lo = np.nextafter(lo, np.float32(-np.inf))
        if float(hi) < bx.hi:
            hi = np.nextafter(hi, np.float32(np.inf))
        out[k] = Box(float(lo), float(hi), bx.kind, bx.why)
    return out


def harness(b: Block, precision: str, params: dict[str, str], boxes: dict[str, Box],
            assertions: bool, nonfinite: bool = False, cut: list[str] | None = None) -> tuple[str, int]:
    """The harness's C text and its number of sub-analyses: the whole box once, then
    one sub-analysis per state of `cut` (every state but the flags when None) with its
    own interval in PIECES pieces."""
    boxes = _representable(boxes, precision)
    n = b.name
    real = "double" if precision == "double" else "float"
    interval = "Frama_C_double_interval" if precision == "double" else "Frama_C_float_interval"
    suffix = "" if precision == "double" else "F"
    lim = {s: params[l] for s, l in zip(b.guarded, b.guard_limits)}
    lines = [f"/* EVA harness of {n}_step ({precision}), written by `marc-codegen evidence`. */",
             '#include <stdint.h>', '#include <string.h>', '#include "eva_libm.h"', f'#include "{n}.h"', '#include "__fc_builtin.h"', "",
             f"static {n}_params_t p;", f"static {n}_state_t x;", f"static {n}_inputs_t u;",
             f"static {n}_outputs_t y;", "", "static void load_params(void)", "{"]
    lines += [f"    p.{k} = {v};" for k, v in params.items()]
    lines += ["}", "", "static void inputs_in_box(void)", "{"]
    for s in b.inputs:
        L = lim[s.name]
        lines.append(f"    u.{s.name} = {interval}(-{L}, {L});")
    lines += ["}", "", "static void state_in_box(void)", "{"]
    flags = {k: v for k, v in boxes.items() if v.kind == "flag"}
    for s in b.state:
        bx = boxes[s.name]
        if bx.kind == "flag":
            continue
        lines.append(f"    x.{s.name} = {interval}({_fmt(bx.lo)}{suffix}, {_fmt(bx.hi)}{suffix});")
    lines += ["}", ""]
    # each case is its own function: EVA's time on one function's cases grows with their
    # square (lq_marc's 37 guard cases: 316 s in main, 18 s as functions), its results do not change
    titles: list[str] = []
    blocks: list[list[str]] = []

    ints = set(b.int_fields("state"))

    def flag_value(name: str, v: float) -> str:
        """A flag state's value as C: an unsigned literal for an integer field."""
        return f"{int(v)}U" if name in ints else f"{_fmt(v)}{suffix}"

    def flags_split(indent: str) -> list[str]:
        out = []
        for name, bx in flags.items():
            out += [f"{indent}{{", f"{indent}    int f_{name} = Frama_C_interval(0, 1);",
                    f"{indent}    /*@ split f_{name}; */",
                    f"{indent}    x.{name} = f_{name} ? {flag_value(name, bx.hi)} : {flag_value(name, bx.lo)};",
                    f"{indent}}}"]
        return out

    def box_asserts(indent: str, tag: str, flags_exact: bool = True) -> list[str]:
        out = []
        for s in b.state:
            bx = boxes[s.name]
            if s.is_int:        # an integer field: its values, exactly (never NaN)
                out.append(f"{indent}/*@ assert {tag}box_{s.name}: x.{s.name} == {int(bx.lo)} || "
                           f"x.{s.name} == {int(bx.hi)}; */")
            elif bx.kind == "flag" and flags_exact:
                out.append(f"{indent}/*@ assert {tag}box_{s.name}: x.{s.name} == {_fmt(bx.lo)} || "
                           f"x.{s.name} == {_fmt(bx.hi)}; */")
            else:
                out.append(f"{indent}/*@ assert {tag}box_{s.name}: \\is_finite(x.{s.name}) && "
                           f"{_fmt(bx.lo)} <= x.{s.name} <= {_fmt(bx.hi)}; */")
        return out

    if not nonfinite:
        titles.append("the whole box")
        blk = ["    inputs_in_box();", "    state_in_box();"]
        blk += flags_split("    ")
        blk += [f"    {n}_step(&p, &x, &u, &y);"]
        blk += [f"    Frama_C_show_each_{t.name}(x.{t.name});" for t in b.state]
        if assertions:
            blk += box_asserts("    ", f"c{len(titles)}_")
        blocks.append(blk)
        for s in b.state:
            bx = boxes[s.name]
            if bx.kind == "flag" or (cut is not None and s.name not in cut):
                continue
            edges = np.linspace(bx.lo, bx.hi, PIECES + 1)
            if precision == "float":
                edges = edges.astype(np.float32).astype(float)
            edges[0], edges[-1] = bx.lo, bx.hi
            titles.append(f"{s.name}: its box in {PIECES} pieces")
            blk = ["    inputs_in_box();", "    state_in_box();"]
            blk += flags_split("    ")
            blk += ["    {", f"        static const {real} e[{PIECES + 1}] = {{"
                    + ", ".join(_fmt(v) + suffix for v in edges) + "};",
                    f"        int k = Frama_C_interval(0, {PIECES - 1});", "        /*@ split k; */",
                    f"        x.{s.name} = {interval}(e[k], e[k + 1]);", "    }",
                    f"    {n}_step(&p, &x, &u, &y);"]
            blk += [f"    Frama_C_show_each_{t.name}(x.{t.name});" for t in b.state]
            if assertions:
                # every case covers the whole box: a state's box holds if its assertion is
                # valid in one case (usually its own); the flags are cut in every case
                blk += box_asserts("    ", f"c{len(titles)}_")
            blocks.append(blk)
    else:
        # one input at a time infinite or beyond its limit, the others in their box; then
        # every input +inf.  (NaN: EVA does not decide a comparison with NaN, see NAN_PROBE.)
        kinds = (("plus_inf", 1), ("minus_inf", 2), ("above", 3), ("below", 4))
        at = lines.index("static void load_params(void)")
        top = "1.7976931348623157e308" if precision == "double" else "3.40282347e38F"
        lines[at:at] = [
            f"static {real} special(int kind, {real} beyond)", "{",
            "    static const unsigned long long bits[3] = {0x7ff8000000000000ULL, 0x7ff0000000000000ULL, "
            "0xfff0000000000000ULL};" if precision == "double" else
            "    static const unsigned int bits[3] = {0x7fc00000U, 0x7f800000U, 0xff800000U};",
            f"    {real} v;",
            "    if (kind < 3) {", "        memcpy(&v, &bits[kind], sizeof v);", "        return v;", "    }",
            f"    v = {interval}(beyond, {top});", "    return (kind == 3) ? v : -v;", "}", ""]
        held = []
        for name, bx in flags.items():      # the state is held: a flag need not be cut
            held.append(f"    x.{name} = Frama_C_interval(0, 1) ? {flag_value(name, bx.hi)} : "
                        f"{flag_value(name, bx.lo)};")
        for s in b.inputs:
            L = float.fromhex(lim[s.name].rstrip("F"))
            nxt = (float(np.nextafter(L, np.inf)) if precision == "double"
                   else float(np.nextafter(np.float32(L), np.float32(np.inf))))   # the first value beyond
            bit = 2 ** b.guarded.index(s.name)
            for kind, code in kinds:
                titles.append(f"{s.name}: {kind}")
                blk = ["    inputs_in_box();", "    state_in_box();"] + held
                blk += [f"    u.{s.name} = special({code}, {_fmt(nxt)}{suffix});", f"    {n}_step(&p, &x, &u, &y);",
                        "    {", "        uint32_t fb = y.fault;",
                        f"        /*@ assert g_fault_{s.name}_{kind}: (fb & {bit}U) != 0; */", "    }"]
                blk += _output_asserts(b, f"g_{s.name}_{kind}_", "    ", suffix)
                blk += box_asserts("    ", f"g_{s.name}_{kind}_", flags_exact=False)
                blocks.append(blk)
        titles.append("every input +inf")
        blk = ["    state_in_box();"] + held
        blk += [f"    u.{s.name} = special(1, 0{'.0' if precision == 'double' else '.0F'});" for s in b.inputs]
        blk += [f"    {n}_step(&p, &x, &u, &y);"]
        blk += _output_asserts(b, "g_all_inf_", "    ", suffix)
        blk += box_asserts("    ", "g_all_inf_", flags_exact=False)
        blocks.append(blk)
    for k, (title, blk) in enumerate(zip(titles, blocks), 1):
        lines += [f"/* case {k}: {title} */", f"static void case_{k}(void)", "{", *blk, "}", ""]
    # the configured parameters through init/prepare/reset, then the cases in turn
    lines += ["int main(void)", "{", "    {", f"        {n}_params_t q;", f"        {n}_state_t xq;",
              f"        {n}_init(&q, &xq);", "    }", "    load_params();"]
    lines += [f"    case_{k}();" for k in range(1, len(blocks) + 1)]
    lines += ["    return 0;", "}", ""]
    return "\n".join(lines), len(blocks)


def _output_asserts(b: Block, tag: str, indent: str, suffix: str) -> list[str]:
    # an integer output (fault word, flag) is finite by its type
    out = [f"{indent}/*@ assert {tag}out_{o.name}: \\is_finite(y.{o.name}); */" for o in b.outputs if not o.is_int]
    for o, v in b.fault_values:
        out.append(f"{indent}/*@ assert {tag}hold_{o}: y.{o} == {_fmt(v)}; */")
    return out


def _run(work: Path, b: Block, text: str, nonfinite: bool) -> tuple[str, str]:
    name = f"eva_{b.name}{'_guards' if nonfinite else ''}.c"
    (work / name).write_text(text, encoding="utf-8")
    (work / "eva_libm.h").write_text(LIBM_SPEC, encoding="utf-8")
    cmd = [frama_c(), *OPTIONS, "-warn-special-float", "none" if nonfinite else "non-finite",
           "-cpp-extra-args=-I.", name, f"{b.name}.c"]
    # frama-c takes the working folder from $PWD, not from the process's cwd
    r = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=1800,
                       env={**os.environ, "PWD": str(work)})
    if r.returncode != 0 or "done for function main" not in r.stdout:
        tail = " ".join((r.stdout + r.stderr).split()[-40:])
        raise EvaError(f"frama-c failed on {name}: {tail[:400]}")
    return r.stdout, " ".join(["frama-c", *OPTIONS, "-warn-special-float",
                               "none" if nonfinite else "non-finite", "-cpp-extra-args=-I.", name, f"{b.name}.c"])


def _joined(out: str) -> list[str]:
    """EVA's messages, one per line: a long one is printed as `[eva] FILE:LINE: ` with the
    message on the next line(s), indented."""
    lines, out_lines = out.splitlines(), []
    for line in lines:
        if out_lines and line.startswith("  ") and out_lines[-1].rstrip().endswith(":") and \
                re.match(r"^\[eva[^\]]*\] [^ ]+:\d+:( Warning:)?\s*$", out_lines[-1]):
            out_lines[-1] = out_lines[-1].rstrip() + " " + line.strip()
        else:
            out_lines.append(line)
    return out_lines


def _near(bx: Box, lo: float, hi: float) -> bool:
    """The hull [lo, hi] is within the box widened by NEAR of its width on each side."""
    w = NEAR * (bx.hi - bx.lo)
    return w > 0 and bx.lo - w <= lo and hi <= bx.hi + w


def _hulls(out: str) -> dict[str, tuple[float, float]]:
    """Each state's next value over the whole box.  Every case covers the whole box (it
    only cuts one state's interval), so each case's hull (its call site's, over its
    partitions) is a sound bound: the tightest is their intersection."""
    site: dict[tuple[str, int], tuple[float, float]] = {}
    for line in _joined(out):
        m = _SHOW.search(line)
        if not m:
            continue
        ln, name = int(m.group(1)), m.group(2)
        lo, hi = _interval(m.group(3))
        a, c = site.get((name, ln), (math.inf, -math.inf))
        site[(name, ln)] = (min(a, lo), max(c, hi))
    best: dict[str, tuple[float, float]] = {}
    for (name, _), (lo, hi) in site.items():
        a, c = best.get(name, (-math.inf, math.inf))
        best[name] = (max(a, lo), min(c, hi))
    return best


_CASE_BOX = re.compile(r"assertion 'c(\d+)_box_(\w+)' got status")


def _open_boxes(raw: list[Finding], n_cases: int) -> dict[str, Finding]:
    """{state: one of its findings} for each state whose box assertion is not valid in
    any of the n_cases cases (every case asserts every box after the step)."""
    failed: dict[str, list[Finding]] = {}
    for f in raw:
        m = _CASE_BOX.search(f.text)
        if m:
            failed.setdefault(m.group(2), []).append(f)
    return {name: fs[-1] for name, fs in failed.items() if len(fs) >= n_cases}


def _findings(out: str, work: Path) -> tuple[list[Finding], list[Finding]]:
    """(alarms, assertions not proven valid) from EVA's log."""
    lines = _joined(out)
    alarms, unproven = [], []
    for i, line in enumerate(lines):
        m = _ALARM.match(line)
        if not m:
            continue
        f, ln, msg = m.group(1), int(m.group(2)), m.group(3)
        if not msg and i + 1 < len(lines):
            msg = lines[i + 1].strip()
        src = ""
        p = work / f
        if p.exists():
            srcl = p.read_text(encoding="utf-8").splitlines()
            src = srcl[ln - 1].strip() if 0 < ln <= len(srcl) else ""
        finding = Finding(ln, f"{f}:{ln}", msg, src)
        (unproven if msg.startswith("assertion '") else alarms).append(finding)
    return alarms, unproven


def analyse(files: dict[str, str], b: Block, derived: list[str], precision: str, work: Path,
            say=lambda m: None, stated: dict[str, list[float]] | None = None) -> Result:
    """Boxes, the main run and the guards' run for one controller.  stated: boxes
    {state: [lo, hi]} to start from (a previous run's, as recorded); the search grows
    them only where one step leaves them."""
    t0 = time.perf_counter()
    work = Path(work)
    params = exact_params(files, b, derived, precision, work)
    flags = flag_states(b)
    boxes: dict[str, Box] = {}
    defaults = b.defaults()
    reset = [float(v) for v in b.reset(*[s.default for s in b.params])]
    for j, s in enumerate(b.state):
        if s.name in flags:
            lo, hi = sorted(flags[s.name])
            boxes[s.name] = Box(lo, hi, "flag", "takes its initial value and its constant update only")
        else:
            boxes[s.name] = Box(reset[j], reset[j])          # grown from the initial state
    limits = {s: defaults[l] for s, l in zip(b.guarded, b.guard_limits)}
    for first, (A, Bm, names, ins) in affine_subsystems(b).items():
        rho_abs = float(max(abs(np.linalg.eigvals(np.abs(A)))))
        if rho_abs < 1:
            continue
        bound, how = reachable_bound(A, Bm * np.array([limits[i] for i in ins]))
        for nm, v in zip(names, bound):
            boxes[nm] = Box(-float(v), float(v), "reachable",
                            f"affine subsystem {', '.join(names)}: rho(|A|) = {rho_abs:.6f} >= 1, so no box is "
                            f"invariant under one step; every state reachable from the reset lies within "
                            f"({how}; rho(A) = {max(abs(np.linalg.eigvals(A))):.6f})")
    for name, (lo, hi) in (stated or {}).items():
        if name in boxes and boxes[name].kind == "invariant":
            boxes[name] = Box(float(lo), float(hi))
    start = {k: (v.lo, v.hi) for k, v in boxes.items()}
    rounds, grown, out, cmd = 0, True, "", ""
    failed: dict[str, int] = {}
    diverged: set[str] = set()
    cut: list[str] = []       # states analysed with their own interval cut (from then on)
    near_rounds: dict[str, int] = {}
    last: dict[str, tuple[Box, float, float]] = {}     # a narrow miss's box and hull

    def one_round():
        """EVA on one step from the current boxes: its log, the command, each state's
        hull and the states whose box no sub-analysis shows invariant."""
        text, cases = harness(b, precision, params, boxes, assertions=True, cut=cut)
        out, cmd = _run(work, b, text, nonfinite=False)
        _, raw = _findings(out, work)
        return out, cmd, _hulls(out), set(_open_boxes(raw, cases))
    for rounds in range(1, MAX_ROUNDS + 1):
        # EVA's own verdict on each box (its assertion), EVA's printed hull for the next one
        out, cmd, hull, open_ = one_round()
        # a box missed narrowly is pushed out by ACCEL times its miss (a contracting
        # filter's box creeps towards its fixed point); one missed narrowly NEAR_ROUNDS
        # times, once no box is missed widely (still growing, which moves the others'
        # inputs), gets its own interval cut (x and x' are one x) from then on
        near = {k for k in open_ if boxes[k].kind == "invariant" and _near(boxes[k], *hull[k])}
        settled = all(k in near for k in open_ if boxes[k].kind == "invariant")
        stuck = {k for k in near if near_rounds.get(k, 0) >= NEAR_ROUNDS} - set(cut)
        if settled and stuck:
            cut += sorted(stuck)
            out, cmd, hull, open_ = one_round()
        grown = False
        for s in b.state:
            bx = boxes[s.name]
            if bx.kind != "invariant":
                continue
            lo, hi = hull[s.name]
            if s.name in open_:
                # the hull twice (a clamped state lands in it), then, for a state that still
                # grows, widened (a contracting filter's box, reached in a few rounds)
                failed[s.name] = failed.get(s.name, 0) + 1
                if s.name in near and s.name not in cut:
                    new = bx.accelerated(lo, hi, last.get(s.name))
                    near_rounds[s.name] = near_rounds.get(s.name, 0) + 1
                    last[s.name] = (bx, lo, hi)
                else:
                    new = bx.grown(lo, hi, widen=failed[s.name] > HULL_ROUNDS)
                if not (math.isfinite(new.lo) and math.isfinite(new.hi) and abs(new.lo) < MAX_BOX
                        and abs(new.hi) < MAX_BOX):
                    diverged.add(s.name)          # no box: its assertion stays open, reported
                    continue
                boxes[s.name] = new
                grown = True
        say(f"  {b.name} ({precision}): box round {rounds}: " + ("grown " + ", ".join(
            f"{k} [{v.lo:.3g}, {v.hi:.3g}]" for k, v in boxes.items() if v.kind == "invariant") if grown else
            "holds" if not diverged else f"no box for {', '.join(sorted(diverged))}"))
        if not grown:
            break
    # the last round (its boxes held) is the main run; a search that did not converge
    # leaves its last boxes, and their open assertions are reported
    text, cases = harness(b, precision, params, boxes, assertions=True, cut=cut)
    if grown:
        out, cmd = _run(work, b, text, nonfinite=False)
    alarms, raw = _findings(out, work)
    unproven = list(_open_boxes(raw, cases).values()) + [f for f in raw if not _CASE_BOX.search(f.text)]
    gtext, gcases = harness(b, precision, params, boxes, assertions=True, nonfinite=True)
    gout, _ = _run(work, b, gtext, nonfinite=True)
    galarms, gunproven = _findings(gout, work)
    res = Result(b.name, precision, boxes, rounds, alarms, unproven, gunproven, galarms,
                 time.perf_counter() - t0, cmd, cases + gcases)
    res.cut = list(cut)
    res.held_as_stated = bool(stated) and all(start[k] == (v.lo, v.hi) for k, v in boxes.items())
    return res


def nan_probe(work: Path) -> str:
    """EVA's values of fabs(NaN) <= 3.0 as a value and of the guard's branch taken on
    it, as EVA prints them (C99 F.8.3: 0 and 1)."""
    work = Path(work)
    work.mkdir(parents=True, exist_ok=True)
    (work / "nan_probe.c").write_text(NAN_PROBE, encoding="utf-8")
    r = subprocess.run([frama_c(), "-eva", "-eva-no-show-progress", "-warn-special-float", "none", "nan_probe.c"],
                       cwd=work, capture_output=True, text=True, timeout=300, env={**os.environ, "PWD": str(work)})
    m = re.search(r"Frama_C_show_each_probe:\s*(.*)", r.stdout)
    if m is None:
        raise EvaError("frama-c failed on the NaN probe")
    return m.group(1).strip()
