"""marc-codegen fmu: the generated C as an FMI 2.0 co-simulation FMU, checked with FMPy."""
import csv
import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.fmi2 import fmi2Error as FMI2_ERROR  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from codegen import cli, fmu, generate, verify  # noqa: E402
from codegen.binding import ClosedLoop, Controller  # noqa: E402

from conftest import ROOT  # noqa: E402

N = 400          # samples per run: 80 ms at the default T


@pytest.fixture(scope="module")
def files(model):
    return generate.render_files(model)


@pytest.fixture(scope="module")
def built(model, files, tmp_path_factory):
    """Each FMU built once per module, on first use: {block name: path}."""
    out, cache = tmp_path_factory.mktemp("fmus"), {}

    def get(name):
        if name not in cache:
            b = model.plant if name == "plant" else model.block(name)
            cache[name] = fmu.write_fmu(fmu.package(model, b, generated=files), out / f"{name}.fmu")
        return cache[name]
    return get


_UNZIPPED = {}


class Slave:
    """One FMU instance driven through FMPy's FMI 2.0 API, variables by name.  Instances
    of one FMU share its unzipped folder, hence one loaded shared library per process."""

    def __init__(self, path, name="instance"):
        self.md = fmpy.read_model_description(str(path), validate=True)
        if str(path) not in _UNZIPPED:
            _UNZIPPED[str(path)] = fmpy.extract(str(path))
        self.dir = _UNZIPPED[str(path)]
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        # fault words and flags are Integer variables (their own value references)
        self.ints = {v.name for v in self.md.modelVariables if v.type == "Integer"}
        self.s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.s.instantiate()
        self.start()

    def start(self, params=None):
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()
        if params:
            self.set(params)
        self.s.exitInitializationMode()
        self.t = 0.0

    def names(self, causality):
        return [v.name for v in self.md.modelVariables if v.causality == causality]

    def set(self, values: dict):
        reals = {k: v for k, v in values.items() if k not in self.ints}
        ints = {k: v for k, v in values.items() if k in self.ints}
        if reals:
            self.s.setReal([self.vr[k] for k in reals], [float(v) for v in reals.values()])
        if ints:
            self.s.setInteger([self.vr[k] for k in ints], [int(v) for v in ints.values()])

    def get(self, names):
        """The values by name, Integer ones (fault words, flags) as floats."""
        reals = [n for n in names if n not in self.ints]
        ints = [n for n in names if n in self.ints]
        got = dict(zip(reals, self.s.getReal([self.vr[n] for n in reals]) if reals else []))
        got |= dict(zip(ints, (float(v) for v in self.s.getInteger([self.vr[n] for n in ints]))
                        if ints else []))
        return np.array([got[n] for n in names])

    def step(self, h):
        self.s.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def run(self, U, inputs, T):
        """Per row: set the inputs, read the outputs (and the state at the point), one step."""
        outs, locs = self.names("output"), self.names("local")
        Y, X = [], []
        for row in U:
            self.set(dict(zip(inputs, row)))
            Y.append(self.get(outs))
            X.append(self.get(locs))
            self.step(T)
        return np.array(Y), np.array(X)

    def close(self):
        self.s.terminate()
        self.s.freeInstance()


def controller_log(ext, name, n=N):
    """A recorded rig log: the controller's inputs over a closed-loop run of the generated C
    (rig outputs plus the scenario's sensor noise, summed as the loop sums them)."""
    loop = ext.model.loop(name)
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, duration=n * T)
    log = ClosedLoop(ext, name).run(E)
    col = {c: log[:, i] for i, c in enumerate(loop.log_names())}
    exo = {s.name: E[:, i] for i, s in enumerate(loop.exo)}
    U = np.zeros((E.shape[0], len(loop.controller.inputs)))
    for j, (dst, terms) in enumerate(loop.controller_inputs):
        assert loop.controller.names("inputs")[j] == dst
        for t in terms:
            U[:, j] += exo[t.name] if t.source == "exo" else col[f"plant.{t.name}"]
    return U, T


def _write_csv(path, header, rows):
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        w.writerows([[repr(float(v)) for v in r] for r in rows])


# --- the package ------------------------------------------------------------------

@pytest.mark.parametrize("name", ["arc", "marc", "marc_pf", "lqg_marc", "plant"])
def test_model_description_is_valid_and_carries_the_block(built, model, name):
    path = built(name)
    assert validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path), validate=True)
    b = model.plant if name == "plant" else model.block(name)
    cs = md.coSimulation
    assert md.fmiVersion == "2.0" and cs.modelIdentifier == name
    assert cs.canHandleVariableCommunicationStepSize is False
    assert cs.canGetAndSetFMUstate is True
    assert float(md.defaultExperiment.stepSize) == b.defaults()["T"]
    by = {v.name: v for v in md.modelVariables}
    for group, causality, prefix in (("params", "parameter", ""), ("inputs", "input", ""),
                                     ("outputs", "output", ""), ("state", "local", "x.")):
        for s in getattr(b, group):
            v = by[prefix + s.name]
            assert v.causality == causality
            assert (v.unit or "-") == s.unit, (s.name, v.unit, s.unit)
            if s.doc:
                assert v.description == s.doc
    assert by["T"].variability == "fixed"
    if name != "plant":
        assert by["fault"].causality == "output"
    with zipfile.ZipFile(path) as z:
        names = z.namelist()
        assert f"binaries/linux64/{name}.so" in names
        # Source FMU: the generated files unchanged, and listed in <SourceFiles>.
        for f in (f"{name}.c", f"{name}.h", "marc_real.h"):
            assert z.read(f"sources/{f}").decode() == (ROOT / "generated" / f).read_text()
        xml = z.read("modelDescription.xml").decode()
    for f in (f"{name}.c", "fmi2_wrapper.c"):
        assert f'<File name="{f}"/>' in xml


# SI exponents written out by hand (kg, m, s, A, rad), independent of codegen/units.py
BASE_UNITS = {"N": {"kg": 1, "m": 1, "s": -2}, "Pa": {"kg": 1, "m": -1, "s": -2}, "m/s": {"m": 1, "s": -1},
              "m^5/(N s)": {"m": 4, "kg": -1, "s": 1}, "1/(N^2 s)": {"kg": -2, "m": -2, "s": 3},
              "N/(m/s)": {"kg": 1, "s": -1}, "rad/s": {"rad": 1, "s": -1}, "m/A": {"m": 1, "A": -1},
              "s/m^2": {"s": 1, "m": -2}, "1": {}, "-": {}}


def test_unit_definitions_carry_their_si_base_units(built):
    md = fmpy.read_model_description(str(built("marc")), validate=True)
    units = {u.name: u for u in md.unitDefinitions}
    seen = 0
    for name, want in BASE_UNITS.items():
        if name not in units:
            continue
        b = units[name].baseUnit
        got = {k: getattr(b, k) for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad") if getattr(b, k)}
        assert got == want and float(b.factor) == 1.0, (name, got)
        seen += 1
    assert seen >= 8
    # whole exponents only: N^0.5 (the virtual control u) and m^3/(s N^0.5) have no base unit
    assert units["N^0.5"].baseUnit is None and units["m^3/(s N^0.5)"].baseUnit is None


def test_tunable_where_the_step_reads_it(built):
    md = fmpy.read_model_description(str(built("marc")), validate=True)
    by = {v.name: v for v in md.modelVariables}
    assert by["c1"].variability == "tunable"          # read by every step
    assert by["theta_hat0"].variability == "fixed"    # only sets the initial state
    # the spool command reads the measurements directly; nothing reads the future
    deps = {u.variable.name: {d.name for d in u.dependencies}
            for u in md.outputs}
    assert deps["x_sp"] == {"F_d", "F", "v_rel"}


# --- bit for bit against the generated C ----------------------------------------------

@pytest.mark.parametrize("name", ["arc", "marc", "marc_pf", "lq_arc", "lq_marc", "lq_pd",
                                  "lqg_arc", "lqg_marc", "lqg_pd"])
def test_outputs_over_a_log_equal_replay_bit_for_bit(built, ext, tmp_path, name):
    U, T = controller_log(ext, name)
    inputs = ext.model.block(name).names("inputs")
    log, out = tmp_path / "log.csv", tmp_path / "out.csv"
    _write_csv(log, ["t"] + inputs, [[k * T, *u] for k, u in enumerate(U)])
    assert cli.main(["replay", "--controller", name, "--input", str(log), "--output", str(out)]) == 0
    rows = list(csv.reader(out.open()))
    ref = np.array(rows[1:], dtype=float)[:, 1:]
    s = Slave(built(name))
    assert s.names("output") == rows[0][1:]
    Y, _ = s.run(np.array(list(csv.reader(log.open()))[1:], dtype=float)[:, 1:], inputs, T)
    s.close()
    assert Y.shape == ref.shape
    bad = np.argwhere(Y != ref)
    assert bad.size == 0, f"first difference at row, column {bad[0]}"
    assert np.ptp(ref[:, 0]) > 0          # the command moves: not a trivial comparison


def test_fmpy_simulate_fmu_runs_the_state_of_the_generated_c(built, ext):
    """FMPy's own co-simulation loop (simulate_fmu) with the log as input signal: the
    controller state it records at t_k is the generated C's state after k steps."""
    name = "marc"
    U, T = controller_log(ext, name, n=200)
    b = ext.model.block(name)
    signals = np.array([(k * T, *u) for k, u in enumerate(U)],
                       dtype=[("time", np.float64)] + [(n, np.float64) for n in b.names("inputs")])
    locs = [f"x.{n}" for n in b.names("state")]
    res = fmpy.simulate_fmu(str(built(name)), start_time=0.0, stop_time=(len(U) - 1) * T,
                            output_interval=T, input=signals, output=locs)
    c, ref = Controller(ext, name), []
    for u in U:
        ref.append([c.state[n] for n in b.names("state")])
        c.step(u)
    got = np.column_stack([res[n] for n in locs])
    assert got.shape == (len(U), len(locs))
    assert np.array_equal(got, np.array(ref)[:len(got)])


@pytest.mark.parametrize("name", ["arc", "marc", "marc_pf", "lq_arc", "lq_marc", "lq_pd",
                                  "lqg_arc", "lqg_marc", "lqg_pd"])
def test_two_fmus_closed_loop_equals_the_generated_c_closed_loop(built, ext, name):
    """A small master: rig FMU and controller FMU, per sample: rig outputs (from its state
    and the road), the controller on them (plus the scenario's sensor noise), the spool
    command back, both step."""
    loop = ext.model.loop(name)
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, duration=N * T)
    ref = ClosedLoop(ext, name).run(E)
    rig, ctl = Slave(built("plant"), "rig"), Slave(built(name), "controller")
    exo_names = [s.name for s in loop.exo]
    py, cy = rig.names("output"), ctl.names("output")
    rows = []
    for e in E:
        exo = dict(zip(exo_names, e))
        rig.set({dst: exo[t.name] for dst, t in loop.plant_inputs if t.source == "exo"})
        xp, xc = rig.get(rig.names("local")), ctl.get(ctl.names("local"))
        yp = dict(zip(py, rig.get(py)))
        cu = {}
        for dst, terms in loop.controller_inputs:
            acc = None
            for t in terms:
                v = exo[t.name] if t.source == "exo" else yp[t.name]
                acc = v if acc is None else acc + v
            cu[dst] = acc
        ctl.set(cu)
        yc = dict(zip(cy, ctl.get(cy)))
        rig.set({dst: yc[t.name] for dst, t in loop.plant_inputs if t.source == "ctrl"})
        rows.append(np.concatenate([xp, xc, [yp[n] for n in py], [yc[n] for n in cy]]))
        rig.step(T)
        ctl.step(T)
    rig.close()
    ctl.close()
    got = np.array(rows)
    assert got.shape == ref.shape
    bad = np.argwhere(got != ref)
    assert bad.size == 0, f"first difference: {loop.log_names()[bad[0][1]]} at step {bad[0][0]}"


# --- the FMI contract ----------------------------------------------------------------

def test_a_step_that_is_not_a_whole_multiple_of_T_is_refused(built, ext, capsys):
    T = ext.model.block("arc").defaults()["T"]
    s = Slave(built("arc"))
    for h in (1.5 * T, 0.5 * T, 0.0, -T):
        with pytest.raises(Exception) as err:
            s.s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
        assert getattr(err.value, "status", None) == FMI2_ERROR
    assert "whole multiple" in capsys.readouterr().out
    assert s.get(["x.x_f", "x.started"]).tolist() == [0.0, 0.0]    # nothing stepped
    s.close()


def test_a_multiple_of_T_runs_that_many_steps(built, ext):
    U, T = controller_log(ext, "marc", n=60)
    a, b = Slave(built("marc"), "a"), Slave(built("marc"), "b")
    inputs = ext.model.block("marc").names("inputs")
    locs = a.names("local")
    for k in range(0, 60, 3):
        u = dict(zip(inputs, U[k]))
        a.set(u)
        a.step(3 * T)
        b.set(u)
        for _ in range(3):
            b.step(T)
        assert np.array_equal(a.get(locs), b.get(locs))
    assert a.get(["x.started"])[0] == 1.0
    a.close()
    b.close()


def test_reset_gives_the_same_run_again(built, ext):
    U, T = controller_log(ext, "marc", n=80)
    inputs = ext.model.block("marc").names("inputs")
    s = Slave(built("marc"))
    c1 = s.get(["c1"])[0]
    Y1, X1 = s.run(U, inputs, T)
    s.set({"c1": 2 * c1})                    # tunable: allowed while stepping
    s.s.reset()
    assert s.get(["c1"])[0] == c1           # back to the configured value
    s.start()
    Y2, X2 = s.run(U, inputs, T)
    assert np.array_equal(Y1, Y2) and np.array_equal(X1, X2)
    s.close()


def test_two_instances_side_by_side_do_not_share_state(built, ext):
    U, T = controller_log(ext, "marc", n=100)
    inputs = ext.model.block("marc").names("inputs")
    a, b = Slave(built("marc"), "a"), Slave(built("marc"), "b")
    outs = a.names("output")
    Ya, Yb = [], []
    for u in U:                              # interleaved: a on the log, b on it scaled
        a.set(dict(zip(inputs, u)))
        b.set(dict(zip(inputs, 0.5 * u)))
        Ya.append(a.get(outs))
        Yb.append(b.get(outs))
        a.step(T)
        b.step(T)
    a.close()
    b.close()
    for Y, scale in ((Ya, 1.0), (Yb, 0.5)):
        alone = Controller(ext, "marc").run(scale * U)
        assert np.array_equal(np.array(Y), alone)


def test_get_set_state_rolls_back_to_an_identical_continuation(built, ext):
    U, T = controller_log(ext, "lqg_marc", n=120)
    inputs = ext.model.block("lqg_marc").names("inputs")
    s = Slave(built("lqg_marc"))
    s.run(U[:60], inputs, T)
    saved, t = s.s.getFMUstate(), s.t
    Y1, X1 = s.run(U[60:], inputs, T)
    s.s.setFMUstate(saved)
    s.t = t
    Y2, X2 = s.run(U[60:], inputs, T)
    # and through the serialised form, into another instance
    blob = s.s.serializeFMUstate(saved)
    s.s.freeFMUstate(saved)
    other = Slave(built("lqg_marc"), "other")
    other.s.setFMUstate(other.s.deSerializeFMUstate(blob))
    other.t = t
    Y3, X3 = other.run(U[60:], inputs, T)
    s.close()
    other.close()
    assert np.array_equal(Y1, Y2) and np.array_equal(X1, X2)
    assert np.array_equal(Y1, Y3) and np.array_equal(X1, X3)
    assert np.ptp(X1[:, 0]) > 0 or np.ptp(Y1[:, 0]) > 0


def test_a_state_of_another_fmu_is_refused_before_anything_is_copied(built, ext, capsys):
    """A saved state carries its owner (GUID, size): an lqg_marc state (larger) given to a
    marc instance in the same process, and a marc blob whose size field was changed, are
    refused; the instance is left as it was."""
    import ctypes
    import struct
    U, T = controller_log(ext, "marc", n=40)
    inputs = ext.model.block("marc").names("inputs")
    m, big = Slave(built("marc"), "m"), Slave(built("lqg_marc"), "big")
    m.run(U[:20], inputs, T)
    locs = m.names("local")
    before = m.get(locs)
    foreign = big.s.getFMUstate()
    with pytest.raises(Exception) as err:
        m.s.setFMUstate(foreign)
    assert getattr(err.value, "status", None) == FMI2_ERROR
    assert np.array_equal(m.get(locs), before)
    with pytest.raises(Exception):                      # nor overwritten with a marc state
        m.s.fmi2GetFMUstate(m.s.component, ctypes.byref(foreign))
    own = m.s.getFMUstate()
    blob = bytearray(m.s.serializeFMUstate(own))
    guid_len = len(m.md.guid) + 1
    off = (guid_len + 7) // 8 * 8                     # the size field after the GUID (aligned)
    size = struct.unpack_from("N", blob, off)[0]
    struct.pack_into("N", blob, off, size + 8)
    with pytest.raises(Exception):
        m.s.deSerializeFMUstate(bytes(blob))
    assert "another size" in capsys.readouterr().out
    m.s.setFMUstate(m.s.deSerializeFMUstate(m.s.serializeFMUstate(own)))    # its own: accepted
    assert np.array_equal(m.get(locs), before)
    m.s.freeFMUstate(own)
    big.s.freeFMUstate(foreign)
    m.close()
    big.close()


def test_a_step_at_another_time_than_the_instance_s_is_refused(built, ext, capsys):
    T = ext.model.block("arc").defaults()["T"]
    s = Slave(built("arc"))
    for _ in range(3):
        s.step(T)
    for t in (T, 5 * T, 0.0):
        with pytest.raises(Exception) as err:
            s.s.doStep(currentCommunicationPoint=t, communicationStepSize=T)
        assert getattr(err.value, "status", None) == FMI2_ERROR, t
    assert "current time" in capsys.readouterr().out
    s.s.doStep(currentCommunicationPoint=3 * T, communicationStepSize=2 * T)      # where it is: runs
    assert s.s.getInteger([s.vr["x.started"]])[0] == 1
    s.close()


def test_what_may_be_set_when(built, ext, capsys):
    T = ext.model.block("marc").defaults()["T"]
    s = Slave(built("marc"))
    for values in ({"T": 2 * T}, {"theta_hat0": 0.7}, {"x.theta_hat": 1.0}, {"x_sp": 0.0}):
        with pytest.raises(Exception) as err:
            s.set(values)
        assert getattr(err.value, "status", None) == FMI2_ERROR, values
    log = capsys.readouterr().out
    assert "sample period" in log and "fixed parameter" in log
    s.set({"c1": 120.0})                     # tunable, while stepping
    s.s.reset()
    s.start(params={"theta_hat0": 0.7})     # fixed: before the end of initialization
    assert s.get(["x.theta_hat", "theta_hat"]).tolist() == [0.7, 0.7]
    s.close()


# --- the command line ------------------------------------------------------------------

def test_cli_writes_an_fmu_of_the_rig(tmp_path):
    out = tmp_path / "rig.fmu"
    assert cli.main(["fmu", "--rig", "--out", str(out)]) == 0
    assert validate_fmu(str(out)) == []
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rig.fmu"]


@pytest.mark.parametrize("args,needle", [
    (["--controller", "nope"], "--controller: unknown controller 'nope'"),
    (["--controller", "marc", "--precision", "half"], "--precision: must be one of double, float"),
    (["--controller", "marc", "--config", "BAD"], "sample.T"),
    (["--controller", "marc", "--rig"], "--rig"),
    ([], "--controller"),
    (["--controller", "marc", "--out", "OUTDIR"], "--out: must name a file ending in .fmu"),
])
def test_cli_bad_requests_one_line_exit_2_nothing_written(tmp_path, capsys, args, needle):
    bad = tmp_path / "bad.toml"
    bad.write_text("[sample]\nT = -1.0\n")
    out = tmp_path / "x.fmu"
    args = [str(bad) if a == "BAD" else str(tmp_path) if a == "OUTDIR" else a for a in args]
    if "--out" not in args:
        args += ["--out", str(out)]
    assert cli.main(["fmu", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("marc-codegen: error: ") and needle in err and "\n" not in err, err
    assert len(err) <= 300
    assert list(tmp_path.iterdir()) == [bad]


def test_a_failed_build_leaves_the_old_fmu_and_no_debris(model, files, tmp_path, monkeypatch):
    out = tmp_path / "marc.fmu"
    out.write_bytes(b"old")
    monkeypatch.setenv("CC", "false")        # the compiler fails
    with pytest.raises(RuntimeError):
        fmu.write_fmu(fmu.package(model, model.block("marc"), generated=files), out)
    assert out.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["marc.fmu"]


# --- precision, memory, the source FMU ----------------------------------------------

def test_float_fmu_equals_the_float_generated_c(model, tmp_path, ext):
    from codegen import binding
    fext = binding.load(model, generate.CBackend(precision="float"))
    path = fmu.build_fmu(model.config, "arc", precision="float", out=tmp_path / "arc_f.fmu")
    assert validate_fmu(str(path)) == []
    U, T = controller_log(ext, "arc", n=200)
    s = Slave(path)
    Y, _ = s.run(U, model.block("arc").names("inputs"), float(np.float32(T)))
    s.close()
    ref = Controller(fext, "arc").run(U)            # float32 C, widened exactly to double
    assert np.array_equal(Y, ref.astype(np.float64))
    assert not np.array_equal(Y, Controller(ext, "arc").run(U))    # it is single precision


def test_memory_only_from_the_host_and_none_in_a_step(built, ext):
    """Count the host's allocateMemory calls: the instance at instantiation, one block per
    saved state, nothing in any step."""
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage)
    calls = {"alloc": 0, "free": 0}

    def alloc(n, size):
        calls["alloc"] += 1
        return calloc(n, size)

    def release(p):
        calls["free"] += 1 if p else 0
        free(p)

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(alloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(release)
    path = built("lqg_marc")
    md = fmpy.read_model_description(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(path)), modelIdentifier="lqg_marc")
    s.instantiate(callbacks=cb)
    after_instantiate = calls["alloc"]
    assert after_instantiate >= 1
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    U, T = controller_log(ext, "lqg_marc", n=50)
    vrs = [v.valueReference for v in md.modelVariables if v.causality == "input"]
    outs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    words = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Integer"]
    for k, u in enumerate(U):
        s.setReal(vrs, list(u))
        s.getReal(outs)
        s.getInteger(words)
        s.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
    assert calls["alloc"] == after_instantiate
    state = s.getFMUstate()
    assert calls["alloc"] == after_instantiate + 1
    s.freeFMUstate(state)
    s.terminate()
    s.fmi2FreeInstance(s.component)
    assert calls["free"] == calls["alloc"]
    s.freeLibrary()
    with zipfile.ZipFile(path) as z:
        for n in z.namelist():
            if n.startswith("sources/") and not n.startswith("sources/fmi2Function"):
                text = z.read(n).decode()
                assert "malloc" not in text and "calloc" not in text, n


def test_the_source_fmu_builds_from_its_source_file_list(built, ext, tmp_path):
    """What an importing tool does with a source FMU: compile the files <SourceFiles> lists
    (with its own default flags), load that binary, and get the shipped binary's results."""
    import subprocess
    path = built("marc")
    md = fmpy.read_model_description(str(path))
    (build,) = md.buildConfigurations        # FMPy's reading of <SourceFiles>
    assert build.modelIdentifier == "marc"
    listed = [f for fs in build.sourceFileSets for f in fs.sourceFiles]
    unz = tmp_path / "unz"
    with zipfile.ZipFile(path) as z:
        z.extractall(unz)
    (unz / "binaries" / "linux64" / "marc.so").unlink()
    src = unz / "sources"
    subprocess.run(["cc", "-shared", "-fPIC", "-I", str(src), *[str(src / f) for f in listed],
                    "-o", str(unz / "binaries" / "linux64" / "marc.so"), "-lm"], check=True)
    rebuilt = tmp_path / "marc_rebuilt.fmu"
    with zipfile.ZipFile(rebuilt, "w") as z:
        for p in sorted(unz.rglob("*")):
            if p.is_file():
                z.write(p, p.relative_to(unz).as_posix())
    U, T = controller_log(ext, "marc", n=100)
    inputs = ext.model.block("marc").names("inputs")
    a, b = Slave(path, "shipped"), Slave(rebuilt, "rebuilt")
    Ya, Xa = a.run(U, inputs, T)
    Yb, Xb = b.run(U, inputs, T)
    a.close()
    b.close()
    assert listed == ["fmi2_wrapper.c", "marc.c"]
    assert np.array_equal(Ya, Yb) and np.array_equal(Xa, Xb)


def test_the_fmu_is_deterministic(built, model, files, tmp_path):
    again = fmu.write_fmu(fmu.package(model, model.block("arc"), generated=files), tmp_path / "arc.fmu")
    assert again.read_bytes() == built("arc").read_bytes()


HOST_C = r"""
/* A C host of the FMU's sources, under ASan + UBSan: every call the wrapper has. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

static int allocated;
static void *alloc(size_t n, size_t size) { ++allocated; return calloc(n, size); }
static void release(void *p) { if (p != NULL) { --allocated; } free(p); }
static void logger(fmi2ComponentEnvironment e, fmi2String name, fmi2Status s, fmi2String cat,
                   fmi2String msg, ...)
{
    va_list ap;
    (void)e; (void)s; (void)cat;
    printf("[%s] ", name);
    va_start(ap, msg);
    vprintf(msg, ap);
    va_end(ap);
    printf("\n");
}

#define CHECK(x) do { if (!(x)) { printf("FAILED: %s (line %d)\n", #x, __LINE__); return 1; } } while (0)

int main(int argc, char **argv)
{
    fmi2CallbackFunctions cb = { logger, alloc, release, NULL, NULL };
    fmi2Component a, b;
    fmi2FMUstate st = NULL, st2 = NULL;
    fmi2ValueReference in[3], out, loc;
    fmi2Real u[3] = { 500.0, 480.0, 0.01 }, y1, y2, T = atof(argv[2]);
    size_t size, k;
    fmi2Byte *bytes;
    (void)argc;
    for (k = 0; k < 3; ++k) { in[k] = (fmi2ValueReference)atoi(argv[3 + k]); }
    out = (fmi2ValueReference)atoi(argv[6]);
    loc = (fmi2ValueReference)atoi(argv[7]);
    CHECK(fmi2Instantiate("x", fmi2CoSimulation, "wrong", "", &cb, 0, 0) == NULL);
    CHECK(fmi2Instantiate("x", fmi2ModelExchange, argv[1], "", &cb, 0, 0) == NULL);
    a = fmi2Instantiate("a", fmi2CoSimulation, argv[1], "", &cb, 0, 0);
    b = fmi2Instantiate("b", fmi2CoSimulation, argv[1], "", &cb, 0, 1);
    CHECK(a != NULL && b != NULL);
    CHECK(fmi2DoStep(a, 0.0, T, fmi2True) == fmi2Error);         /* not initialised */
    CHECK(fmi2SetupExperiment(a, 0, 0.0, 0.0, 0, 0.0) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(a) == fmi2OK && fmi2ExitInitializationMode(a) == fmi2OK);
    CHECK(fmi2EnterInitializationMode(b) == fmi2OK && fmi2ExitInitializationMode(b) == fmi2OK);
    CHECK(fmi2GetReal(a, &in[0], 1, &y1) == fmi2OK);
    CHECK(fmi2GetReal(a, (fmi2ValueReference[]){ 100000U }, 1, &y1) == fmi2Error);
    CHECK(fmi2SetReal(a, &out, 1, &y1) == fmi2Error);
    CHECK(fmi2GetInteger(a, NULL, 0, NULL) == fmi2OK);
    CHECK(fmi2GetBoolean(a, in, 1, (fmi2Boolean[1]){ 0 }) == fmi2Error);
    for (k = 0; k < 200; ++k) {
        CHECK(fmi2SetReal(a, in, 3, u) == fmi2OK && fmi2SetReal(b, in, 3, u) == fmi2OK);
        CHECK(fmi2DoStep(a, (double)k * T, T, fmi2True) == fmi2OK);
        CHECK(fmi2DoStep(b, (double)k * T, T, fmi2True) == fmi2OK);
        if (k == 100) { CHECK(fmi2GetFMUstate(a, &st) == fmi2OK); }
    }
    CHECK(fmi2DoStep(a, 200.0 * T, 1.5 * T, fmi2True) == fmi2Error);
    CHECK(fmi2GetReal(a, &out, 1, &y1) == fmi2OK && fmi2GetReal(b, &out, 1, &y2) == fmi2OK);
    CHECK(y1 == y2);
    CHECK(fmi2SerializedFMUstateSize(a, st, &size) == fmi2OK);
    bytes = malloc(size);
    CHECK(fmi2SerializeFMUstate(a, st, bytes, size) == fmi2OK);
    CHECK(fmi2DeSerializeFMUstate(b, bytes, size - 1U, &st2) == fmi2Error);
    CHECK(fmi2DeSerializeFMUstate(b, bytes, size, &st2) == fmi2OK);
    CHECK(fmi2SetFMUstate(b, st2) == fmi2OK);
    CHECK(fmi2SetFMUstate(a, st) == fmi2OK);
    for (k = 101; k < 200; ++k) {
        CHECK(fmi2SetReal(b, in, 3, u) == fmi2OK);
        CHECK(fmi2DoStep(b, (double)k * T, T, fmi2True) == fmi2OK);
    }
    CHECK(fmi2GetReal(b, &loc, 1, &y2) == fmi2OK);
    CHECK(fmi2DoStep(a, 101.0 * T, 99.0 * T, fmi2True) == fmi2OK);   /* 99 steps at once */
    CHECK(fmi2GetReal(a, &loc, 1, &y1) == fmi2OK);
    CHECK(y1 == y2);
    free(bytes);
    CHECK(fmi2FreeFMUstate(a, &st) == fmi2OK && st == NULL);
    CHECK(fmi2FreeFMUstate(b, &st2) == fmi2OK);
    CHECK(fmi2Terminate(a) == fmi2OK && fmi2SetReal(a, in, 1, u) == fmi2Error);
    CHECK(fmi2Reset(a) == fmi2OK);
    fmi2FreeInstance(a);
    fmi2FreeInstance(b);
    CHECK(allocated == 0);
    printf("host OK\n");
    return 0;
}
"""


def test_a_c_host_under_address_and_undefined_behaviour_sanitizers(built, tmp_path):
    """Every wrapper call from C, compiled with ASan + UBSan: no invalid access, no leak,
    and the host's allocations balance."""
    import shutil
    import subprocess
    cc = shutil.which("gcc") or shutil.which("clang")
    if cc is None:
        pytest.skip("no C compiler")
    path = built("marc")
    md = fmpy.read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with zipfile.ZipFile(path) as z:
        z.extractall(tmp_path / "fmu")
    src = tmp_path / "fmu" / "sources"
    (tmp_path / "host.c").write_text(HOST_C)
    exe = tmp_path / "host"
    build = subprocess.run([cc, "-std=c99", "-O1", "-g", "-fsanitize=address,undefined",
                            "-fno-sanitize-recover=all", "-I", str(src), str(tmp_path / "host.c"),
                            str(src / "fmi2_wrapper.c"), str(src / "marc.c"), "-o", str(exe), "-lm"],
                           capture_output=True, text=True)
    if build.returncode != 0 and "sanitize" in build.stderr:
        pytest.skip(f"no sanitizer runtime: {build.stderr.splitlines()[-1]}")
    assert build.returncode == 0, build.stderr
    run = subprocess.run([str(exe), md.guid, repr(float(md.defaultExperiment.stepSize)),
                          *(str(vr[n]) for n in ("F_d", "F", "v_rel")), str(vr["x_sp"]),
                          str(vr["x.theta_hat"])], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and "host OK" in run.stdout, run.stdout + run.stderr
    assert "whole multiple" in run.stdout, run.stdout


def test_a_configured_prefix_names_the_fmu_and_its_c(tmp_path):
    cfg_file = tmp_path / "prefixed.toml"
    cfg_file.write_text('[codegen]\nprefix = "acme_"\n')
    out = tmp_path / "acme.fmu"
    assert cli.main(["fmu", "--controller", "marc", "--config", str(cfg_file), "--out", str(out)]) == 0
    assert validate_fmu(str(out)) == []
    md = fmpy.read_model_description(str(out), validate=True)
    assert md.coSimulation.modelIdentifier == "acme_marc"
    with zipfile.ZipFile(out) as z:
        assert "sources/acme_marc.c" in z.namelist() and "binaries/linux64/acme_marc.so" in z.namelist()
    s = Slave(out)
    s.set({"F_d": 100.0, "F": 0.0, "v_rel": 0.0})
    assert s.get(["x_sp"])[0] > 0        # it runs: a positive force error opens the valve
    s.close()
