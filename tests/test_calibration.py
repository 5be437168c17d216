"""The calibration contract (NAME_cal_t, docs/embedded.md): a calibration write reaches
the step only through NAME_cal_switch, prepared; a write out of range never reaches it;
the issue's case (T = -1 written without prepare) leaves the step on its prepared page."""
from __future__ import annotations

import numpy as np
import pytest

from codegen import binding, generate


@pytest.fixture(scope="module")
def inputs():
    rng = np.random.default_rng(5)
    n = 600
    k = np.arange(n)
    return np.column_stack([800 * np.sin(0.03 * k), 780 * np.sin(0.03 * k - 0.1) + rng.normal(0, 5, n),
                            0.05 * np.cos(0.01 * k)])


class Pages:
    """marc_cal_t driven through the compiled C, as example_main.c drives it."""

    def __init__(self, ext):
        self.ffi, self.lib = ext.ffi, ext.lib
        self.cal = self.ffi.new("marc_cal_t *")
        self.x = self.ffi.new("marc_state_t *")
        self.u = self.ffi.new("marc_inputs_t *")
        self.y = self.ffi.new("marc_outputs_t *")
        self.lib.marc_cal_init(self.cal)
        self.lib.marc_reset(self.ffi.addressof(self.cal.page[self.cal.active]), self.x)
        self.names = [f[0] for f in self.ffi.typeof("marc_outputs_t").fields]

    def step(self, row) -> list[float]:
        self.u.F_d, self.u.F, self.u.v_rel = (float(v) for v in row)
        self.lib.marc_step(self.lib.marc_cal_active(self.cal), self.x, self.u, self.y)
        return [getattr(self.y, n) for n in self.names]


def _same(a, b) -> bool:
    return np.array(a, dtype=float).tobytes() == np.array(b, dtype=float).tobytes()


def test_a_write_without_switch_never_reaches_the_step(ext, inputs):
    pages, ref = Pages(ext), binding.Controller(ext, "marc")
    fault = pages.names.index("fault")
    for i, row in enumerate(inputs):
        if i == 100:
            pages.cal.working.T = -1.0           # the case: no prepare
            pages.cal.working.c1 = 250.0
        y = pages.step(row)
        assert _same(y, ref.step(row)), i       # the prepared page, bit for bit
        assert y[fault] == 0.0


def test_a_switch_prepares_and_refuses_what_is_out_of_range(ext, inputs):
    pages, ref = Pages(ext), binding.Controller(ext, "marc")
    for i, row in enumerate(inputs):
        if i == 200:
            pages.cal.working.T = -1.0
            bad = pages.lib.marc_cal_switch(pages.cal)
            assert bad == pages.lib.marc_check_params(pages.ffi.addressof(pages.cal.working))
            assert bad & 2 and pages.cal.active == 0     # T > 0 broken: nothing switched
            pages.cal.working.T = ref.params["T"]
        if i == 300:
            pages.cal.working.c1 = 130.0
            assert pages.lib.marc_cal_switch(pages.cal) == 0 and pages.cal.active == 1
            ref.params["c1"] = 130.0                     # the binding prepares on every write
        assert _same(pages.step(row), ref.step(row)), i
    # the active page was prepared from the working page: its derived terms are fresh
    active = pages.lib.marc_cal_active(pages.cal)
    assert active.c1 == 130.0 and active.d.sealed == 0x4D415243


def test_the_check_can_fail_a_step_on_the_working_page_sees_the_write(ext, inputs):
    """Stepping the working page directly (what the pages prevent) runs on stale terms:
    the write of c1 changes the outputs without any prepare."""
    pages, ref = Pages(ext), binding.Controller(ext, "marc")
    differs = False
    for i, row in enumerate(inputs[:200]):
        if i == 50:
            pages.cal.working.c1 = 250.0
        pages.u.F_d, pages.u.F, pages.u.v_rel = (float(v) for v in row)
        pages.lib.marc_step(pages.ffi.addressof(pages.cal.working), pages.x, pages.u, pages.y)
        y = [getattr(pages.y, n) for n in pages.names]
        differs |= not _same(y, ref.step(row))
    assert differs


def test_every_controller_has_the_pages(model):
    files = generate.render_files(model)
    for c in model.controllers:
        h = files[f"{c.name}.h"]
        assert f"}} {c.name}_cal_t;" in h and f"uint32_t {c.name}_cal_switch({c.name}_cal_t *c);" in h
    assert "_cal_switch" in files["example_main.c"] and "marc_cal_active(cal)" in files["example_main.c"]
