"""Fault words and flags are integers (uint32_t) in the generated structs, declared
with the signal in the model (Signal.ctype = block.WORD), and every reader follows:
the header, the cffi binding, the FMU (Integer variables), the A2L (ULONG).

The expectation is not read from the annotation alone: which fields are flags is
decided here from what they are (the fault word of a guarded block, a parameter
whose configuration value is a TOML bool, a state whose update is a constant, the
identifier's fault flag), so dropping a `ctype=WORD` fails these tests."""
from __future__ import annotations

import re

import numpy as np
import pytest

from codegen import a2l, binding, config, eva, generate
from codegen.block import WORD



@pytest.fixture(scope="module")
def files(model):
    return generate.render_files(model)


def _struct_fields(header: str, type_name: str) -> dict[str, str]:
    """{field: C type} of `typedef struct { ... } type_name;` in a header."""
    m = re.search(r"typedef struct \{\n([^{}]*)\n\} " + re.escape(type_name) + ";", header)
    assert m, type_name
    return {f: t for t, f in re.findall(r"^\s+(\w+) (\w+);", m.group(1), re.M)}


def _flags_by_nature(b, cfg, model) -> set[tuple[str, str]]:
    """(group, field) of b that are flags by what they are, not by their annotation."""
    out = set()
    if b.guarded:
        out.add(("outputs", "fault"))
    for s in b.params:
        key = a2l.config_key(cfg, b, s.name) if b is not model.plant else (
            f"rig.{s.name}" if s.name in cfg["rig"] else None)
        if key is not None:
            section, k = key.split(".")
            if isinstance(cfg[section][k], bool):
                out.add(("params", s.name))
    for name in eva.flag_states(b):           # the update is a constant: started
        out.add(("state", name))
    if "fault_id" in b.names("outputs"):       # MARC's identifier fault flag
        out.add(("outputs", "fault_id"))
    if "excited" in b.names("outputs"):        # MARC's excitation flag: theta_sd <= sd_excited
        out.add(("outputs", "excited"))
    return out


def test_header_declares_flags_uint32(model, files, cfg):
    for b in model.blocks:
        header = files[f"{b.name}.h"]
        assert "#include <stdint.h>" in header
        want = _flags_by_nature(b, cfg, model)
        for group in ("params", "state", "inputs", "outputs"):
            fields = _struct_fields(header, f"{b.name}_{group}_t")
            if group == "params":
                fields.pop("d")                   # the derived terms' struct
            assert list(fields) == b.names(group)
            for name, ctype in fields.items():
                expect = "uint32_t" if (group, name) in want else "marc_real_t"
                assert ctype == expect, f"{b.name}_{group}_t.{name} is {ctype}, expected {expect}"


def test_no_unsigned_int_in_the_generated_c(files):
    """Every unsigned word of the generated C is uint32_t (the fault words, the parameter
    masks, the seal, the calibration page index): its width is stated, not the compiler's."""
    for name, text in files.items():
        if name.endswith((".c", ".h")):
            assert not re.search(r"\bunsigned\s+(int|long)\b|\bunsigned\s+[a-z_]+\s*\(", text), name


def test_the_flags_the_issue_names_are_integers(model):
    marc = model.block("marc")
    assert {"fault", "fault_id"} <= set(marc.int_fields("outputs"))
    assert marc.int_fields("params") == ["adapt"]
    assert marc.int_fields("state") == ["started"]
    assert model.plant.int_fields("params") == ["valve_lag"]
    assert all(c.int_fields("outputs")[-1] == "fault" for c in model.controllers)


def test_step_converts_at_the_struct_boundary(files):
    c = files["marc.c"]
    assert "y->fault = bad;" in c and "uint32_t bad = 0U;" in c
    assert "y->fault_id = (uint32_t)" in c
    assert "((marc_real_t)x->started)" in c and "((marc_real_t)p->adapt)" in c
    assert "xn.started = 1U;" in c and "x->started = 0U;" in c
    assert "1U, /* adapt */" in c


def test_car_flags_are_integers():
    car = generate.build_model(config.load(overrides={"codegen": {"systems": "car"}}))
    files = generate.render_files(car)
    for b in car.controllers:
        fields = _struct_fields(files[f"{b.name}.h"], f"{b.name}_state_t")
        started = [f for f in fields if f.endswith("started")]
        assert len(started) == 4 and all(fields[f] == "uint32_t" for f in started)
        assert _struct_fields(files[f"{b.name}.h"], f"{b.name}_outputs_t")["fault"] == "uint32_t"


@pytest.fixture(scope="module")
def ext_float(model):
    model = model.only("marc")
    return binding.load(model, generate.CBackend("float"))


def test_float_build_holds_every_bit(ext_float):
    """A float's 24-bit significand cannot hold 2^31 + 1: the uint32_t field does."""
    ffi = ext_float.ffi
    y = ffi.new("marc_outputs_t *")
    for v in (2 ** 31 + 1, 2 ** 32 - 1, 2 ** 24 + 1):
        y.fault = v
        assert y.fault == v
        assert float(np.float32(v)) != v          # what a marc_real_t field would hold
    assert ffi.typeof(y).item.fields[[n for n, _ in ffi.typeof(y).item.fields].index("fault")][1].type.cname \
        == "uint32_t"


def test_float_build_fault_masks_round_trip(ext_float):
    """Every mask the float step can produce, through the struct and the binding's rows."""
    c = binding.Controller(ext_float, "marc")
    limits = [c.params[lim] for lim in c.block.guard_limits]
    seen = set()
    for mask in range(2 ** (len(c.block.guarded) + 1)):
        c.reset()
        u = [0.0] * len(c.input_names)
        for i, name in enumerate(c.block.guarded):
            if mask & (1 << i):
                u[c.input_names.index(name)] = 2.0 * limits[i] if i % 2 else float("nan")
        if mask & (1 << len(c.block.guarded)):
            c._p.d.sealed = 0
        y = c.step(u)
        got = y[c.output_names.index("fault")]
        assert got == mask
        seen.add(int(got))
    assert len(seen) == 2 ** (len(c.block.guarded) + 1)


def test_binding_refuses_a_fraction_for_a_flag(model):
    ext = binding.load(model.only("marc"))
    c = binding.Controller(ext, "marc")
    c.params["adapt"] = 0
    assert c.params["adapt"] == 0.0
    with pytest.raises(ValueError, match="adapt: an integer field"):
        c.params["adapt"] = 0.5


def test_a2l_types_flags_ulong(files):
    text = files["marc.a2l"]
    assert re.search(r"/begin MEASUREMENT marc_outputs\.fault \"[^\"]*\" ULONG ", text)
    assert re.search(r"/begin MEASUREMENT marc_state\.started \"[^\"]*\" ULONG ", text)
    assert re.search(r"/begin CHARACTERISTIC marc_cal\.working\.adapt \"[^\"]*\" VALUE 0x0 RL_ULONG ", text)
    assert "FNC_VALUES 1 ULONG COLUMN_DIR DIRECT" in text
    assert re.search(r"/begin MEASUREMENT marc_outputs\.x_sp \"[^\"]*\" FLOAT64_IEEE ", text)


def test_fmu_fault_is_an_integer(tmp_path, cfg):
    fmpy = pytest.importorskip("fmpy")
    from codegen import fmu
    path = fmu.build_fmu(cfg, "marc", out=tmp_path / "marc.fmu")
    md = fmpy.read_model_description(str(path))
    by = {v.name: v for v in md.modelVariables}
    for name in ("fault", "fault_id", "adapt", "x.started"):
        assert by[name].type == "Integer", name
    assert by["x_sp"].type == "Real"
    # Integer value references are their own: 0.. among the Integers
    ints = sorted(v.valueReference for v in md.modelVariables if v.type == "Integer")
    assert ints == list(range(len(ints)))
    res = fmpy.simulate_fmu(str(path), stop_time=0.001, output=["fault", "x_sp"],
                            start_values={"F": 1e12})
    assert res["fault"].dtype.kind == "i"
    assert set(res["fault"].tolist()) == {2}         # F beyond F_max: bit 1
    assert set(res["x_sp"].tolist()) == {0.0}


def test_word_is_uint32():
    assert WORD == "uint32_t"
