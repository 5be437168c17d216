"""A discrete-time block written once in CasADi, with named scalar signals.

A block is what the code generator turns into one C module (typed structs for
parameters, state, inputs and outputs; init, reset and step functions) and what
the simulator evaluates symbolically.  Its maths is three CasADi functions:

    reset(params) -> state                      initial state
    step(params, state, inputs) -> (outputs, next state)
and, for blocks whose outputs are needed before their inputs are known (the
plant in a closed loop), the two halves of step as output() and update().

Outputs at step k use the state at the start of step k and the inputs of step k.

A block with fault guards (Builder.guard) has two step functions: `core`, the
unguarded maths (what the C printer prints), and `step`, the guarded semantics
(the reference the C is checked against: an SX function whose one node calls an
MX function that calls core).  The guards themselves are not in the expression graph: the C template
computes the fault mask, sanitises the inputs and holds the state, and `step`
does the same with exact selects (see Builder._guarded_step).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Mapping

import casadi as ca
import numpy as np


# The C type of a fault word or a flag (a bit mask, or 0/1): an unsigned 32-bit
# integer in the generated structs, declared with the signal (ctype=WORD).  The
# maths stays real: the generated step loads such a field as marc_real_t and stores
# it with a cast; its values are small integers, so both conversions are exact.
WORD = "uint32_t"
INT_CTYPES = (WORD,)


@dataclass(frozen=True)
class Signal:
    name: str
    unit: str = "-"
    doc: str = ""
    default: float = 0.0     # parameters: the configured value
    ctype: str | None = None  # None: marc_real_t; WORD: a fault word or flag

    def __post_init__(self) -> None:
        if self.ctype is not None and self.ctype not in INT_CTYPES:
            raise ValueError(f"{self.name}: ctype {self.ctype!r} not in {INT_CTYPES}")
        if self.ctype is not None and not (self.default >= 0 and float(self.default).is_integer()):
            raise ValueError(f"{self.name}: an integer field's default must be a whole number >= 0, "
                             f"got {self.default!r}")

    @property
    def is_int(self) -> bool:
        return self.ctype is not None


@dataclass(frozen=True)
class Rule:
    """A parameter's range, checked at run time by the generated NAME_check_params:
    `lhs rel rhs` must hold; lhs is a parameter, rhs a parameter or a number."""
    lhs: str
    rel: str                 # one of RELATIONS
    rhs: str | float
    doc: str = ""


RELATIONS = ("<", "<=", ">", ">=", "!=")


@dataclass(frozen=True)
class Block:
    name: str
    doc: str
    params: tuple[Signal, ...]
    state: tuple[Signal, ...]
    inputs: tuple[Signal, ...]
    outputs: tuple[Signal, ...]
    reset: ca.Function
    step: ca.Function          # the semantics (guards included): the reference
    output: ca.Function
    update: ca.Function
    # Fault handling: the guarded inputs (bit i of the `fault` output), the parameter
    # bounding each (|input| <= limit), and the constant values some outputs take on a
    # fault; parameter rules (NAME_check_params), whose violation sets bit
    # len(guarded) and takes the same fault values.
    guarded: tuple[str, ...] = ()
    fault_values: tuple[tuple[str, float], ...] = ()
    rules: tuple[Rule, ...] = ()
    spec: object = None      # the codegen.spec.SystemSpec it declares (None: the rig, ad hoc)
    guard_limits: tuple[str, ...] = ()
    core: ca.Function | None = None   # the printed step (SX, unguarded); None: step itself

    @property
    def printed_step(self) -> ca.Function:
        """The SX function the C step prints: the core (the template adds the guards)."""
        return self.core if self.core is not None else self.step

    @property
    def param_fault_bit(self) -> int:
        """The `fault` output's value for bad or unprepared parameters."""
        return 2 ** len(self.guarded)

    def names(self, group: str) -> list[str]:
        return [s.name for s in getattr(self, group)]

    def int_fields(self, group: str) -> list[str]:
        """The fields of a group (params, state, inputs, outputs) that are integers in C."""
        return [s.name for s in getattr(self, group) if s.is_int]

    def defaults(self) -> dict[str, float]:
        return {s.name: s.default for s in self.params}



@dataclass
class Builder:
    """Collects named symbols and expressions, then freezes them into a Block."""

    name: str
    doc: str = ""
    _params: dict[str, tuple[Signal, ca.SX]] = field(default_factory=dict)
    _state: dict[str, tuple[Signal, ca.SX, object]] = field(default_factory=dict)
    _inputs: dict[str, tuple[Signal, ca.SX]] = field(default_factory=dict)
    _outputs: dict[str, tuple[Signal, ca.SX]] = field(default_factory=dict)
    _next: dict[str, ca.SX] = field(default_factory=dict)
    _guards: list[tuple[str, ca.SX]] = field(default_factory=list)
    _on_fault: dict[str, ca.SX] = field(default_factory=dict)
    _rules: list[Rule] = field(default_factory=list)

    def _check_new(self, name: str) -> None:
        if name in self._params or name in self._state or name in self._inputs:
            raise ValueError(f"{self.name}: signal {name!r} defined twice")

    def param(self, name: str, default: float, unit: str = "-", doc: str = "",
              ctype: str | None = None) -> ca.SX:
        self._check_new(name)
        sym = ca.SX.sym(name)
        self._params[name] = (Signal(name, unit, doc, float(default), ctype), sym)
        return sym

    def shared_param(self, name: str, default: float, unit: str = "-", doc: str = "",
                     ctype: str | None = None) -> ca.SX:
        """A parameter that several instances of one law in this block share (the full
        car's four corners, codegen.car.blocks): declared on first use, the same symbol
        afterwards; asked again with another value or unit, an error."""
        if name in self._params:
            sig, sym = self._params[name]
            if sig.default != float(default) or sig.unit != unit or sig.ctype != ctype:
                raise ValueError(f"{self.name}: shared parameter {name!r} asked with {default!r} {unit}, "
                                 f"declared with {sig.default!r} {sig.unit}")
            return sym
        return self.param(name, default, unit, doc, ctype)

    def params_from(self, values: Mapping[str, float], units: Mapping[str, str],
                    names: Iterable[str], docs: Mapping[str, str] | None = None) -> dict[str, ca.SX]:
        """Parameters taken from a configuration section; returns {config key: symbol}."""
        docs = docs or {}
        return {k: self.param(k, float(values[k]), units.get(k, "-"), docs.get(k, "")) for k in names}

    def state(self, name: str, init, unit: str = "-", doc: str = "", ctype: str | None = None) -> ca.SX:
        """A state variable and its initial value (an expression of the parameters)."""
        self._check_new(name)
        sym = ca.SX.sym(name)
        self._state[name] = (Signal(name, unit, doc, ctype=ctype), sym, init)
        return sym

    def input(self, name: str, unit: str = "-", doc: str = "", ctype: str | None = None) -> ca.SX:
        self._check_new(name)
        sym = ca.SX.sym(name)
        self._inputs[name] = (Signal(name, unit, doc, ctype=ctype), sym)
        return sym

    def guard(self, name: str, limit: ca.SX) -> None:
        """Declare |input| <= limit as the input's validity (limit: a parameter of the
        block, the C template compares with it); NaN and inf fail it too."""
        if name not in self._inputs:
            raise ValueError(f"{self.name}: {name!r} is not an input")
        lim = [n for n, (_, sym) in self._params.items() if ca.is_equal(sym, ca.SX(limit))]
        if not lim:
            raise ValueError(f"{self.name}: the limit of {name!r} must be a parameter")
        self._guards.append((name, lim[0]))

    def on_fault(self, output: str, value: float) -> None:
        """The constant an output takes while any guarded input is invalid or the
        parameters are bad (default: computed from the sanitised inputs)."""
        self._on_fault[output] = ca.SX(float(value))

    def require(self, lhs: str, rel: str, rhs, doc: str = "") -> None:
        """A parameter rule: at run time `lhs rel rhs` must hold (NaN fails it)."""
        for n in (lhs, rhs):
            if isinstance(n, str) and n not in self._params:
                raise ValueError(f"{self.name}: {n!r} is not a parameter")
        if rel not in RELATIONS:
            raise ValueError(f"{self.name}: relation {rel!r} not in {RELATIONS}")
        self._rules.append(Rule(lhs, rel, rhs if isinstance(rhs, str) else float(rhs), doc))

    def _fault_output(self) -> None:
        """The `fault` output: in the core a constant 0, which the template (C) and
        _guarded_step (reference) replace by the fault mask."""
        if not self._guards:
            return
        self.output("fault", 0.0, "-", "bit i set: guarded input i invalid (" +
                    ", ".join(f"{2 ** i}={n}" for i, (n, _) in enumerate(self._guards)) +
                    f"), {2 ** len(self._guards)}=parameters (check_params, prepare); "
                    "state held, spool 0", ctype=WORD)

    def _guarded_step(self, core: ca.Function) -> ca.Function:
        """The step with its fault guards, the semantics the C template implements:

        fault = sum of 2^i over the guarded inputs i that are invalid (NaN, +-inf or
        |u_i| > limit_i), plus 2^len(guards) if a parameter the step reads is
        NaN/inf or a rule is broken.  The core sees each invalid input as 0 (so every output stays finite);
        on a fault the on_fault outputs take their values and the state is held
        (bit for bit: next state = state).  Every other output is the core's value.

        An MX function: ca.if_else(c, a, b, True) is a Switch, which returns the
        taken branch exactly (signed zeros, NaN); every select form of the SX
        simplifier (if_else_zero halves and an add) rewrites -0 to +0."""
        # The select is a function of its own three scalars: a Switch built on the
        # expressions themselves would take every symbol they use as an input, and
        # the dependencies (the FMU's) would become dense.
        c, a, b = ca.MX.sym("c"), ca.MX.sym("a"), ca.MX.sym("b")
        sel = ca.Function(f"{self.name}_select", [c, a, b], [ca.if_else(c, a, b, True)])
        P = [ca.MX.sym(n) for n in self._params]
        X = [ca.MX.sym(n) for n in self._state]
        U = [ca.MX.sym(n) for n in self._inputs]
        pv = dict(zip(self._params, P))
        uv = dict(zip(self._inputs, U))
        fault = ca.MX(0)
        safe = dict(uv)
        for i, (name, limit) in enumerate(self._guards):
            ok = ca.fabs(uv[name]) <= pv[limit]          # false for NaN and for +-inf
            safe[name] = sel(ok, uv[name], 0.0)
            fault = fault + ca.if_else(ok, 0.0, float(2 ** i))
        # NAME_check_params' first bit: every parameter finite (the C's product of
        # them with 0 is 0 then; CasADi would fold that product to a constant).
        # Only over the parameters the step reads (the law, the limits, the rules):
        # one only the reset reads (theta_hat0) stays a fixed parameter for the FMU;
        # the C also faults on a non-finite one of those (see docs/step_cost.md).
        exprs = ca.vertcat(*[e for _, e in self._outputs.values()], *self._next.values())
        reads = {lim for _, lim in self._guards} | {r.lhs for r in self._rules} | {
            r.rhs for r in self._rules if isinstance(r.rhs, str)}
        ok_p = ca.MX(1)
        for n, (_, sym) in self._params.items():
            if n in reads or ca.depends_on(exprs, sym):
                ok_p = ca.logic_and(ok_p, ca.fabs(pv[n]) <= float(np.finfo(float).max))
        rel = {"<": ca.lt, "<=": ca.le, ">": ca.gt, ">=": ca.ge, "!=": ca.ne}
        for r in self._rules:
            rhs = pv[r.rhs] if isinstance(r.rhs, str) else ca.MX(r.rhs)
            ok_p = ca.logic_and(ok_p, rel[r.rel](pv[r.lhs], rhs))
        fault = fault + ca.if_else(ok_p, 0.0, float(2 ** len(self._guards)))
        bad = fault > 0.5
        res = core(*P, *X, *[safe[n] for n in self._inputs])
        ny = len(self._outputs)
        # One select for everything `bad` decides: the on_fault outputs and the state.
        on = [j for j, n in enumerate(self._outputs) if n in self._on_fault]
        held = [float(ca.evalf(self._on_fault[n])) for n in self._outputs if n in self._on_fault] + X
        computed = [res[j] for j in on] + list(res[ny:])
        A, B = ca.MX.sym("a", len(held)), ca.MX.sym("b", len(held))
        hold = ca.Function(f"{self.name}_hold", [c, A, B], [ca.if_else(c, A, B, True)])
        r = hold(bad, ca.vertcat(*held), ca.vertcat(*computed))
        picked = [r[i] for i in range(len(held))]
        outs = list(res[:ny])
        for i, j in enumerate(on):
            outs[j] = picked[i]
        outs = [fault if n == "fault" else y for n, y in zip(self._outputs, outs)]
        nxt = picked[len(on):]
        return ca.Function(f"{self.name}_guarded", P + X + U, outs + nxt,
                           core.name_in(), core.name_out())

    def output(self, name: str, expr, unit: str = "-", doc: str = "", ctype: str | None = None) -> None:
        if name in self._outputs:
            raise ValueError(f"{self.name}: output {name!r} defined twice")
        self._outputs[name] = (Signal(name, unit, doc, ctype=ctype), ca.SX(expr))

    def next(self, name: str, expr) -> None:
        if name not in self._state:
            raise ValueError(f"{self.name}: {name!r} is not a state")
        self._next[name] = ca.SX(expr)

    def build(self) -> Block:
        self._fault_output()
        missing = [n for n in self._state if n not in self._next]
        if missing:
            raise ValueError(f"{self.name}: no update for state {missing}")
        P = [s for _, s in self._params.values()]
        X = [s for _, s, _ in self._state.values()]
        U = [s for _, s in self._inputs.values()]
        xn = list(self._state)
        # CasADi wants I/O names unique across inputs and outputs: prefix by group.
        pn = ["p_" + n for n in self._params]
        xs = ["x_" + n for n in xn]
        un = ["u_" + n for n in self._inputs]
        yn = ["y_" + n for n in self._outputs]
        nn = ["xn_" + n for n in xn]
        # Identical subexpressions built separately (e.g. expm1(-a_f T) in the command
        # filter's output and update) become one node: CasADi's evaluator and the C do
        # each once.  Values are unchanged (the same operations on the same operands).
        outs = ca.cse([e for _, e in self._outputs.values()] + [self._next[n] for n in xn])
        for (n, (sig, _)), e in zip(list(self._outputs.items()), outs):
            self._outputs[n] = (sig, e)
        for n, e in zip(xn, outs[len(self._outputs):]):
            self._next[n] = e
        reset = ca.Function(f"{self.name}_reset", P, [ca.SX(i) for _, _, i in self._state.values()],
                            pn, nn)
        output = ca.Function(f"{self.name}_output", P + X + U, [e for _, e in self._outputs.values()],
                             pn + xs + un, yn)
        update = ca.Function(f"{self.name}_update", P + X + U, [self._next[n] for n in xn],
                             pn + xs + un, nn)
        step = ca.Function(f"{self.name}_step", P + X + U,
                           [e for _, e in self._outputs.values()] + [self._next[n] for n in xn],
                           pn + xs + un, yn + nn)
        for f in (reset, step):
            if f.has_free():
                raise ValueError(f"{f.name()}: free symbols {f.get_free()}")
        core = None
        if self._guards:
            # An SX function of one call node (never inlined) to the guarded MX step:
            # what SX users expect (stable sx_in, SX virtual machine, jit), evaluated
            # by the MX step's exact selects.
            core = ca.Function(f"{self.name}_core", P + X + U, step.call(P + X + U),
                               pn + xs + un, yn + nn)
            guarded = self._guarded_step(core)
            ny = len(self._outputs)
            args = [ca.SX.sym(n) for n in pn + xs + un]
            res = guarded.call(args, False, True)
            step = ca.Function(step.name(), args, res, pn + xs + un, yn + nn)
            output = ca.Function(output.name(), args, res[:ny], pn + xs + un, yn)
            update = ca.Function(update.name(), args, res[ny:], pn + xs + un, nn)
        return Block(
            name=self.name, doc=self.doc,
            params=tuple(s for s, _ in self._params.values()),
            state=tuple(s for s, _, _ in self._state.values()),
            inputs=tuple(s for s, _ in self._inputs.values()),
            outputs=tuple(s for s, _ in self._outputs.values()),
            reset=reset, step=step, output=output, update=update,
            guarded=tuple(n for n, _ in self._guards),
            fault_values=tuple((n, float(ca.evalf(e))) for n, e in self._on_fault.items()),
            rules=tuple(self._rules),
            guard_limits=tuple(lim for _, lim in self._guards),
            core=core)
