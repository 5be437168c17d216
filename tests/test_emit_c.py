"""The C printer against CasADi's own evaluation, operation by operation."""
import ctypes
import subprocess

import casadi as ca
import numpy as np
import pytest

from codegen import emit_c


def _ops():
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    exprs = [x + y, x - y, x * y, x / y, -x, ca.sqrt(ca.fabs(x)), x ** 2, 2 * x, 1 / x,
             ca.exp(x), ca.log(ca.fabs(x) + 1), ca.sin(x), ca.cos(x), ca.tan(x), ca.tanh(x),
             ca.sinh(x), ca.cosh(x), ca.atan(x), ca.asin(ca.tanh(x)), ca.acos(ca.tanh(y)),
             ca.floor(x), ca.ceil(y), ca.fabs(y), ca.sign(x), ca.erf(x), ca.expm1(x),
             ca.log1p(ca.fabs(y)), ca.fmin(x, y), ca.fmax(x, y), ca.atan2(x, y), ca.power(ca.fabs(x), y),
             ca.fabs(x) ** 2.5, ca.fmod(x, y), ca.hypot(x, y), ca.copysign(x, y), x < y, x <= y,
             x == y, x != y, ca.logic_not(x > 0), ca.logic_and(x > 0, y > 0), ca.logic_or(x > 0, y > 0),
             ca.if_else(x > y, x * 3, y - 1),
             # selects whose halves hold library calls: printed as if/else blocks
             ca.if_else(x > y, ca.tanh(x) / y, ca.sqrt(ca.fabs(y))),
             ca.if_else(x > 0, ca.if_else(y > 0, ca.exp(x) * y, ca.log1p(ca.fabs(y))), ca.sin(y)),
             ca.if_else(x > 0, ca.exp(y), 0.0), ca.if_else(x > 0, 1.0, ca.cos(y) - x),
             ca.asinh(x), ca.acosh(ca.fabs(x) + 1), ca.atanh(ca.tanh(y))]
    # tests that combine (printed as unsigned char masks): a finiteness chain as in the
    # identifier, 1 - ok as a value, ok as a select's condition, with other tests
    ok = 1.0
    for v in (x, y, x * y, x / y, ca.exp(x)):
        ok = ok * ca.if_else(ca.fabs(v) <= 1e30, 1.0, 0.0)
    both = ca.logic_and(ok > 0.5, ca.logic_or(x < y, ca.logic_not(y > 0)))
    # fmin/fmax whose second argument is never NaN (a constant, another fmin): no NaN test
    exprs += [ca.fmin(x, 0.5), ca.fmax(x, ca.fmin(y, 2.0)), ca.fmin(y, ca.if_else(x > 0, 1.0, -0.0)),
              ca.fmin(0.5, ca.fmax(x, y)), ca.fmax(ca.fmin(y, x), ca.fmax(x, 0.5) * y)]
    exprs += [1.0 - ok, ca.if_else(ok > 0.5, x * y, y), ca.if_else(both, -x, y / 3),
              ca.if_else(ok < 0.5, 1.0, 0.0) * 2.0, ca.if_else(both, ca.if_else(x > 0, 1.0, 0.0), 0.0)]
    return ca.Function("ops", [x, y], exprs), len(exprs)


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    f, n = _ops()
    e = emit_c.emit(f, ["in[0]", "in[1]"], [f"out[{i}]" for i in range(n)], real="double")
    body = "\n    ".join(e.lines)
    src = ("#include <math.h>\n"
           f"void ops(const double *in, double *out)\n{{\n    {body}\n}}\n")
    d = tmp_path_factory.mktemp("emit")
    (d / "ops.c").write_text(src)
    so = d / "ops.so"
    subprocess.run(["gcc", "-std=c99", "-O2", "-ffp-contract=off", "-fPIC", "-shared", "-Wall",
                    "-Wextra", "-Werror", str(d / "ops.c"), "-o", str(so), "-lm"], check=True)
    lib = ctypes.CDLL(str(so))
    lib.ops.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double)]
    assert any(line.startswith("const unsigned char ") and " & " in line for line in e.lines)
    return f, n, lib


def test_every_operation_evaluates_as_casadi_does(compiled):
    f, n, lib = compiled
    rng = np.random.default_rng(5)
    points = [(0.3, -1.7), (-2.5, 0.4), (1.0, 1.0), (0.0, 2.0), (-0.0, -3.0)]
    # signed zeros, NaN and infinities: fmin/fmax's NaN rule, the sign of a zero that
    # an if_else passes on, the tie of two zeros
    special = [0.0, -0.0, float("nan"), float("inf"), -float("inf"), 1.5, -1.5, 1e30, 1e300, 800.0]
    points += [(a, b) for a in special for b in special]
    points += [tuple(v) for v in rng.normal(0, 2, (200, 2))]
    for x, y in points:
        ref = np.array([float(v) for v in f(x, y)])
        inp = (ctypes.c_double * 2)(x, y)
        out = (ctypes.c_double * n)()
        lib.ops(inp, out)
        got = np.array(out[:])
        # bit for bit (so +0 and -0 differ); any NaN matches any NaN
        same = (got.view(np.int64) == ref.view(np.int64)) | (np.isnan(got) & np.isnan(ref))
        assert same.all(), [(i, got[i], ref[i]) for i in np.flatnonzero(~same)]


def test_float_literals_round_trip_and_carry_the_suffix():
    for v in (0.1, 1.0, -2.5e-7, 6894757.0, 1e30, 3.4028234663852886e38):
        text = emit_c.literal(v, "float")
        assert text.endswith("F") and np.float32(text[:-1]) == np.float32(v)
    assert emit_c.literal(0.1, "double") == "0.1" and emit_c.literal(2.0, "double") == "2.0"
    with pytest.raises(emit_c.EmitError):
        emit_c.literal(float("inf"), "double")


def test_unsupported_function_is_refused():
    x = ca.MX.sym("x")
    with pytest.raises(emit_c.EmitError, match="only SX"):
        emit_c.emit(ca.Function("m", [x], [2 * x]), ["a"], ["b"])


def test_guarded_outputs_are_computed_and_stored_only_under_the_guard(tmp_path):
    """emit(guard=...): the guarded outputs (the next state) and every value only they
    need are computed inside `if (guard) { ... }`; the other outputs are not affected."""
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    shared = x * y
    ok = ca.logic_and(ca.fabs(x * y) <= 1e30, ca.fabs(x / y) <= 1e30)
    eager = [shared + 1, ca.fmin(x, y)]
    guarded = [shared * 3 - ca.exp(y), ca.if_else(x > 0, ca.tanh(x) / y, ca.sqrt(ca.fabs(y))) + shared,
               ca.if_else(ok, x - 1, y), x, ca.SX(2.0)]
    f = ca.Function("g", [x, y], eager + guarded)
    n = len(eager) + len(guarded)
    e = emit_c.emit(f, ["in[0]", "in[1]"], [f"out[{i}]" for i in range(n)], real="double",
                    guard="in[2] != 0.0", guarded=range(len(eager), n), guard_tail=["out[7] = 7.0;"])
    at = e.lines.index("if (in[2] != 0.0) {")
    # the exp, the lazy select's tanh and the mask chain are only needed under the guard
    assert any("exp(" in line for line in e.lines[at:]) and not any("exp(" in line for line in e.lines[:at])
    assert any("tanh(" in line for line in e.lines[at:])
    assert any(" - w" in line and "f = (" in line for line in e.lines[at:])   # ok's finite sum
    body = "\n    ".join(e.lines)
    src = f"#include <math.h>\nvoid g(const double *in, double *out)\n{{\n    {body}\n}}\n"
    (tmp_path / "g.c").write_text(src)
    so = tmp_path / "g.so"
    subprocess.run(["gcc", "-std=c99", "-O2", "-ffp-contract=off", "-fPIC", "-shared", "-Wall",
                    "-Wextra", "-Werror", str(tmp_path / "g.c"), "-o", str(so), "-lm"], check=True)
    lib = ctypes.CDLL(str(so))
    lib.g.argtypes = [ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double)]
    special = [0.0, -0.0, float("nan"), float("inf"), 1.5, -1.5, 1e30]
    for a in special:
        for b in special:
            ref = np.array([float(v) for v in f(a, b)])
            for on in (1.0, 0.0):
                out = (ctypes.c_double * (n + 1))(*([-5.0] * (n + 1)))
                lib.g((ctypes.c_double * 3)(a, b, on), out)
                got = np.array(out[:n])
                want = ref.copy() if on else np.concatenate([ref[:len(eager)], [-5.0] * len(guarded)])
                same = (got.view(np.int64) == want.view(np.int64)) | (np.isnan(got) & np.isnan(want))
                assert same.all(), (a, b, on, got, want)
                assert out[n] == (7.0 if on else -5.0)


# --- the passes one by one --------------------------------------------------------------

def _node_of(g, op):
    return [k for k, n in enumerate(g.nodes) if n.op == op]


def test_hoisting_moves_parameter_only_values_to_prepare():
    p, q, x = ca.SX.sym("p"), ca.SX.sym("q"), ca.SX.sym("x")
    f = ca.Function("h", [p, q, x], [x / (p * q), p + q, x + 1])
    g = emit_c.graph(f)
    h = emit_c.hoisting(g, hoist=[0, 1])
    # the product the step divides by and the output p + q; not x's terms
    assert sorted(g.nodes[k].op for k in h.roots) == sorted([ca.OP_MUL, ca.OP_ADD])
    assert all(h.slow[k] for k in h.roots)
    printed = emit_c.printed_nodes(g, h)
    assert not any(h.slow[k] for k in printed) and len(printed) == 2     # x / d, x + 1
    # nothing hoisted: everything is printed in the step
    h0 = emit_c.hoisting(g, hoist=[])
    assert not h0.roots and len(emit_c.printed_nodes(g, h0)) == 4
    e = emit_c.emit(f, ["p", "q", "x"], ["a", "b", "c"], hoist=[0, 1], derived="d")
    assert e.derived == ["d0", "d1"] and e.prepare[-2:] == [f"d0 = w{h.roots[0]};", f"d1 = w{h.roots[1]};"]
    assert not any("p" in line.split("=")[1] for line in e.lines)


def test_masks_are_the_tests_that_combine():
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    ok = ca.logic_and(x <= 1.0, 2.0 <= y)
    lone = x < y                            # only a select's condition: stays a real
    f = ca.Function("m", [x, y], [ca.if_else(ok, x, y), ca.if_else(lone, x * 2, y * 3)])
    g = emit_c.graph(f)
    printed = emit_c.printed_nodes(g, emit_c.hoisting(g))
    m = emit_c.masks(g, printed)
    assert sorted(g.nodes[k].op for k in m) == sorted([ca.OP_LE, ca.OP_LE, ca.OP_AND])
    assert not any(g.nodes[k].op == ca.OP_LT for k in m)


def test_lazy_branches_only_for_costly_halves():
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    f = ca.Function("b", [x, y], [ca.if_else(x > 0, ca.tanh(x) * y, y), ca.if_else(y > 0, x * 3, x)])
    g = emit_c.graph(f)
    printed = emit_c.printed_nodes(g, emit_c.hoisting(g))
    owner, lazy = emit_c.lazy_branches(g, printed, emit_c.masks(g, printed))
    assert [g.nodes[k].op for k in lazy] == [emit_c._FUSED]          # the tanh one only
    (sel,) = lazy
    inside = {g.nodes[k].op for k in printed if owner[k] is not None}
    assert inside == {ca.OP_TANH, ca.OP_MUL} and all(owner[k][0] == sel for k in printed if owner[k])
    assert all(owner[k] is None for k in printed if g.nodes[k].op == ca.OP_MUL and k not in
               {j for j in printed if owner[j] is not None})


def test_guarded_next_state_takes_what_only_the_guarded_outputs_need():
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    shared = x * y
    only_next = ca.exp(y) - x
    f = ca.Function("n", [x, y], [shared + 1, shared * only_next])
    g = emit_c.graph(f)
    printed = emit_c.printed_nodes(g, emit_c.hoisting(g))
    owner, _ = emit_c.lazy_branches(g, printed)
    late = emit_c.guarded_next_state(g, printed, owner, guarded=[1])
    ops = sorted(g.nodes[k].op for k in late)
    assert ops == sorted([ca.OP_EXP, ca.OP_SUB, ca.OP_MUL])   # exp, exp - x, shared * (...)
    assert g.outs[0] not in late and g.outs[1] in late
    assert emit_c.guarded_next_state(g, printed, owner, guarded=[]) == set()


@pytest.mark.parametrize("precision", ["double", "float"])
def test_finite_sums_test_exactly_what_the_tests_tested(tmp_path, precision):
    """A chain of |v| <= C tests printed as one sum of v K - v K (finite_sums) gives
    the same 0/1 as the tests, at the bound, one step beyond it, for infinities, NaN."""
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    two = ca.logic_and(ca.fabs(x) <= 1e30, ca.fabs(y) <= 1e30)
    three = ca.if_else(ca.fabs(x * y) <= 2.5, 1.0, 0.0) * ca.if_else(ca.fabs(x) <= 1e30, 1.0, 0.0) \
        * ca.if_else(ca.fabs(y - 1) <= 7e20, 1.0, 0.0)
    # a bound no scale can test (below 1): this chain stays tests and masks
    kept = ca.logic_and(ca.fabs(y - 1) <= 1e-3, ca.fabs(x) <= 1e30)
    f = ca.Function("t", [x, y], [two, three, ca.if_else(two, x, y), kept])
    real = "float" if precision == "float" else "double"
    e = emit_c.emit(f, ["in[0]", "in[1]"], [f"out[{i}]" for i in range(4)], precision=precision, real=real)
    assert sum("fabs" in line for line in e.lines) == 2, e.lines       # only kept's two tests
    assert sum("f == " in line for line in e.lines) == 2
    src = f"#include <math.h>\nvoid t(const {real} *in, {real} *out)\n{{\n    " + "\n    ".join(e.lines) + "\n}\n"
    (tmp_path / "t.c").write_text(src)
    so = tmp_path / "t.so"
    subprocess.run(["gcc", "-std=c99", "-O2", "-ffp-contract=off", "-fPIC", "-shared", "-Wall", "-Wextra",
                    "-Werror", str(tmp_path / "t.c"), "-o", str(so), "-lm"], check=True)
    lib = ctypes.CDLL(str(so))
    c_real = ctypes.c_float if precision == "float" else ctypes.c_double
    dt = np.float32 if precision == "float" else np.float64
    lib.t.argtypes = [ctypes.POINTER(c_real), ctypes.POINTER(c_real)]
    big, small, mid = dt(1e30), dt(2.5), dt(7e20)
    edge = [big, np.nextafter(big, dt(np.inf)), np.nextafter(big, dt(0)), -big, -np.nextafter(big, dt(np.inf)),
            small, np.nextafter(small, dt(np.inf)), dt(np.inf), dt(-np.inf), dt(np.nan), dt(0), dt(-0.0),
            np.finfo(dt).max, np.finfo(dt).tiny, dt(1), dt(1.0005), dt(1.002), mid + dt(1),
            np.nextafter(mid, dt(np.inf)) + dt(1), np.nextafter(np.nextafter(mid, dt(np.inf)), dt(np.inf)) + dt(1)]
    for a in edge:
        for b in edge:
            out = (c_real * 4)()
            lib.t((c_real * 2)(a, b), out)
            with np.errstate(all="ignore"):
                ok_two = abs(a) <= big and abs(b) <= big
                ok_three = abs(dt(a * b)) <= small and abs(a) <= big and abs(dt(b - dt(1))) <= mid
                ok_kept = abs(dt(b - dt(1))) <= dt(1e-3) and abs(a) <= big
            assert (out[0], out[1], out[3]) == (ok_two, ok_three, ok_kept), (a, b, out[:])
            want = a if ok_two else b
            assert out[2] == want or (np.isnan(out[2]) and np.isnan(want)), (a, b, out[2])


@pytest.mark.parametrize("precision", ["double", "float"])
def test_overflow_scale_overflows_just_beyond_the_bound(precision):
    dt = np.float32 if precision == "float" else np.float64
    found = {}
    for bound in (1e30, 2.5, 1.5, 7.0e20, 3.0e38 if precision == "float" else 1.7e308):
        found[bound] = emit_c.overflow_scale(bound, precision)
        if found[bound] is None:      # no float K between the two thresholds: the tests stay
            continue
        k, c = dt(found[bound]), dt(bound)
        with np.errstate(over="ignore"):
            assert np.isfinite(c * k) and np.isinf(np.nextafter(c, dt(np.inf)) * k), (precision, bound)
    assert found[1e30] is not None and found[2.5] is not None    # the identifier's bound: summed
    for bound in (0.0, -1.0, 1e-3, 0.5):      # no finite K: v K would overflow below the bound
        assert emit_c.overflow_scale(bound, precision) is None
