"""The spec layer (codegen/spec.py): what each system is, read by the model, the
loop wiring and the study; a new system is one line of spec."""
from __future__ import annotations

import math

import pytest

from codegen import config, generate, loops, spec
from codegen.spec import SystemSpec


@pytest.fixture(scope="module")
def model():
    return generate.build_model(config.load())


def test_every_system_is_one_line_of_spec(model):
    names = [s.name for s in spec.SYSTEMS]
    assert names == ["arc", "marc", "marc_pf", "pd", "lq_arc", "lq_marc", "lq_marc_pf", "lq_pd",
                     "lqg_arc", "lqg_marc", "lqg_marc_pf", "lqg_pd"]
    assert [c.name for c in model.controllers] == names
    for c in model.controllers:
        assert c.spec is spec.get(c.name)
        assert c.names("inputs") == [m.name for m in c.spec.inputs]
        assert [s.name for s in model.loop(c.name).exo] == [e.name for e in c.spec.exo]


def test_the_spec_refuses_what_cannot_be_built():
    with pytest.raises(ValueError, match="two force sensors"):
        SystemSpec("lq_arc_pf", "lq", spec.ARC, sensors=2)
    with pytest.raises(ValueError, match="main loop"):
        SystemSpec("h2_arc", "h2", spec.ARC)
    with pytest.raises(ValueError, match="not a ForceLaw"):
        SystemSpec("lq_arc", "lq", "arc")          # a law is a value, not a name
    with pytest.raises(ValueError, match="unknown system"):
        spec.get("lqr_arc")


def test_a_new_system_is_one_line():
    """A spec that is not in SYSTEMS (the name says nothing): the LQ main loop, the
    MARC law with two sensors; its block and loop follow from the spec alone."""
    new = SystemSpec("acme", "lq", spec.MARC, sensors=2)
    m = generate.build_model(config.load(), (new,))
    b = m.block("acme")
    assert b.names("inputs")[5:] == ["X1", "X2", "X3", "X4", "F_p"]
    assert {"e1", "k_f_hat", "F_d"} <= set(b.names("outputs"))
    assert m.laws == (spec.MARC,)
    L = m.loop("acme")
    assert dict(L.controller_inputs)["F_p"] == (loops.Term("plant", "F_a"), loops.Term("exo", "n_Fp"))
    assert dict(L.controller_inputs)["F"] == (loops.Term("plant", "F_m"), loops.Term("exo", "n_F"))


def test_a_loop_refuses_a_block_its_spec_does_not_describe(model):
    with pytest.raises(ValueError, match="not those of its spec"):
        loops.loop(model.plant, model.block("arc"), spec.get("marc_pf"))


def test_laws_are_read_from_the_spec(model):
    assert model.laws == (spec.ARC, spec.MARC)
    assert model.only("lq_pd").laws == ()
    assert model.only("lqg_marc_pf").laws == (spec.MARC,)
    assert generate.with_prefix(model.only("lq_arc"), "acme_").laws == (spec.ARC,)


def test_every_block_declares_its_laws_outputs(model):
    """A system's outputs are its law's (in the law's order), then the main loop's."""
    for c in model.controllers:
        names = c.names("outputs")
        law = [o[0] for o in c.spec.law.outputs]
        assert names[:len(law)] == law, c.name
        assert {"x_sp", "i_sv", "F_df", "z1"} <= set(names), c.name


def test_noise_levels_come_from_one_table():
    cfg = config.load()
    R = cfg["mainloop"]["R"]
    assert spec.noise_std("n_stroke", cfg) == math.sqrt(R[0][0])
    assert spec.noise_std("n_acc_c", cfg) == math.sqrt(R[2][2])
    other = config.load_dict({"mainloop": {"R": [[4e-4, 0, 0], [0, 0.2, 0], [0, 0, 0.02]]}})
    assert spec.noise_std("n_stroke", other) == pytest.approx(0.02)
    assert spec.noise_std("xr_dot") is None and spec.noise_std("n_X1") is None
    from codegen import exogenous
    for name in ("n_F", "n_Fm", "n_Fp", "n_v", "n_stroke", "n_acc_w", "n_X2"):
        assert exogenous.noise_for(name) == spec.noise_std(name, cfg), name
