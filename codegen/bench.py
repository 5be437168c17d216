"""Loop-timing benchmark (`marc-codegen bench [--out DIR] [--quick]`).

Measures, in one run and side by side, every controller of the model
(model.controllers, so a new block is picked up without changes here):

host timing   the generated step in a C harness (bench/host_step.c: median and
              99th percentile ns/step, per-step clock_gettime, inputs from a
              closed-loop record, outputs stored and checksummed), the cffi
              binding per call and in batch, CasADi from Python (a call per
              step, Function.mapaccum over the record), CasADi's JIT of the
              same function (per call and mapaccum), as ratios to the C harness;
              closed-loop throughput (C simulator vs CasADi mapaccum of the loop).
counts        callgrind instructions per step on the host (inclusive cost of
              <ctrl>_step, glibc CPU tunables pinned), and on an emulated
              Cortex-M4F (the one M4 harness, templates/m4_main.c.jinja, under qemu-system-arm -M mps2-an386
              with bench/target's insn_count plugin): instructions per step,
              .text size, stack usage, CPU load at the configured sample rate.

Results go to OUT/bench.json and OUT/bench.md.  A tool that is missing makes
its section "skipped" with the reason (the tool and its Debian package);
nothing is left out silently.  The harness sources (bench/*.c) and the
bare-metal runtime (bench/target) are package data (codegen.harness), so a
plain `pip install .` runs every section.
"""
from __future__ import annotations

import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from importlib import resources
from pathlib import Path

import casadi as ca
import numpy as np

from . import __version__, baremetal, binding, config, generate, progress, simulate, toolchain, verify

# bench/ and bench/target/ of the source tree, installed as codegen.harness(.target).
BENCH_DIR = Path(str(resources.files("codegen.harness")))

# The C harness is compiled exactly as the cffi binding is.
HOST_CFLAGS = list(toolchain.HOST)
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
# glibc chooses libm variants (FMA, AVX2) by CPU; pin them for callgrind.
GLIBC_TUNABLES = "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX512F"
JIT_OPTS = {"jit": True, "compiler": "shell",
            "jit_options": {"compiler": "gcc", "flags": ["-O2"], "verbose": False},
            "jit_temp_suffix": True, "jit_cleanup": True}

SIZES = {
    # rows of the input record, host passes, Python per-call steps,
    # closed-loop steps, callgrind rows, Cortex-M4F rows
    True: dict(rows=1000, passes=5, py_steps=200, cl_steps=2000, cg_rows=200, m4_rows=100,
               cl_long=20000),
    False: dict(rows=5000, passes=40, py_steps=3000, cl_steps=25000, cg_rows=2000, m4_rows=1000,
                cl_long=300000),
}


# --------------------------------------------------------------------------------
# helpers
def _skip(reason: str) -> dict:
    return {"skipped": reason}


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    kw.setdefault("timeout", 600)
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True, **kw)


def _version(cmd: list[str]) -> str | None:
    if shutil.which(cmd[0]) is None:
        return None
    try:
        out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             universal_newlines=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    return out.strip().splitlines()[0] if out.strip() else None


def machine_info() -> dict:
    info = {"platform": platform.platform(), "python": sys.version.split()[0],
            "casadi": ca.__version__, "numpy": np.__version__, "marc_codegen": __version__,
            "libc": " ".join(platform.libc_ver()), "cpus": os.cpu_count()}
    try:
        lscpu = subprocess.run(["lscpu"], stdout=subprocess.PIPE, universal_newlines=True,
                               timeout=30).stdout
        for key in ("Model name", "Hypervisor vendor", "L1d cache", "L2 cache", "L3 cache"):
            m = re.search(rf"^{key}:\s*(.+)$", lscpu, re.M)
            if m:
                info[key.lower().replace(" ", "_")] = m.group(1).strip()
    except (OSError, subprocess.SubprocessError):
        info["model_name"] = platform.processor() or "unknown"
    for name, cmd in (("gcc", ["gcc", "--version"]), ("valgrind", ["valgrind", "--version"]),
                      ("qemu", ["qemu-system-arm", "--version"]),
                      ("arm_gcc", ["arm-none-eabi-gcc", "--version"])):
        info[name] = _version(cmd) or "not found"
    return info


def _median_time(fn, repeats: int) -> float:
    ts = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def _chunked(step, n: int, chunk: int = 20) -> float:
    """ns per call of step(k) for k in range(n): the median over chunks of `chunk`
    consecutive calls, so that a chunk hit by preemption does not count."""
    per = []
    for k0 in range(0, n - chunk + 1, chunk):
        t0 = time.perf_counter()
        for k in range(k0, k0 + chunk):
            step(k)
        per.append((time.perf_counter() - t0) / chunk * 1e9)
    return statistics.median(per)


def controller_record(ext, name: str, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(E, U): an exogenous record and the inputs the controller saw in the generated
    closed loop on it (so every step follows a realistic state trajectory)."""
    sim = binding.ClosedLoop(ext, name)
    loop = sim.loop
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, n * T)[:n]
    sim.reset()
    log = sim.run(E)
    col = {c: i for i, c in enumerate(loop.log_names())}
    exo = {s.name: i for i, s in enumerate(loop.exo)}
    wiring = dict(loop.controller_inputs)
    U = np.zeros((n, len(loop.controller.inputs)))
    for j, inp in enumerate(loop.controller.names("inputs")):
        for t in wiring[inp]:
            U[:, j] += E[:, exo[t.name]] if t.source == "exo" else log[:, col[f"plant.{t.name}"]]
    return E, U


def _split_step(block) -> ca.Function:
    """block.step as (x, p, u) -> (x+, y) on vectors, the form mapaccum wants."""
    x = ca.SX.sym("x", len(block.state))
    p = ca.SX.sym("p", len(block.params))
    u = ca.SX.sym("u", len(block.inputs))
    res = block.step(*[p[i] for i in range(p.numel())], *[x[i] for i in range(x.numel())],
                     *[u[i] for i in range(u.numel())])
    ny = len(block.outputs)
    return ca.Function(f"{block.name}_xpu", [x, p, u], [ca.vertcat(*res[ny:]), ca.vertcat(*res[:ny])])


# --------------------------------------------------------------------------------
# host C harness and callgrind
def _write_inputs(U: np.ndarray, dtype, path: Path) -> None:
    np.ascontiguousarray(U, dtype=dtype).tofile(path)


def build_host_harness(files: dict[str, str], name: str, work: Path) -> Path:
    gen = work / "gen_double"
    gen.mkdir(parents=True, exist_ok=True)
    for f, text in files.items():
        (gen / f).write_text(text, encoding="utf-8")
    exe = work / f"host_step_{name}"
    _run(["gcc", *HOST_CFLAGS, "-g", f"-DCTRL={name}", f"-I{gen}", "-o", str(exe),
          str(BENCH_DIR / "host_step.c"), str(gen / f"{name}.c"), "-lm"])
    return exe


def host_c_timing(exe: Path, inputs: Path, rows: int, passes: int) -> dict:
    out = _run([str(exe), "time", str(inputs), str(rows), str(passes)]).stdout
    return json.loads(out)


def callgrind_count(exe: Path, name: str, inputs: Path, rows: int, work: Path) -> dict:
    if shutil.which("valgrind") is None:
        return _skip(toolchain.missing_tool("valgrind"))
    out = work / f"callgrind.{name}.out"
    # LD_BIND_NOW: resolve libm symbols at start-up, so the first call of each
    # libm function does not count the dynamic linker's lazy binding.
    env = dict(os.environ, GLIBC_TUNABLES=GLIBC_TUNABLES, LD_BIND_NOW="1")
    _run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
          f"--toggle-collect={name}_step", str(exe), "count", str(inputs), str(rows), "1"], env=env)
    text = out.read_text()
    m = re.search(r"^(?:summary|totals):\s*(\d+)", text, re.M)
    if not m:
        raise RuntimeError(f"no totals in {out}")
    ir = int(m.group(1))
    return {"instructions_total": ir, "steps": rows, "instructions_per_step": ir / rows,
            "collect": f"--toggle-collect={name}_step (inclusive: step and its libm calls)",
            "env": {"GLIBC_TUNABLES": GLIBC_TUNABLES, "LD_BIND_NOW": "1"}}


# --------------------------------------------------------------------------------
# Python-side measurements
def python_timings(ext, name: str, U: np.ndarray, py_steps: int, work: Path) -> dict:
    block = ext.model.block(name)
    res: dict = {}
    ny, nx = len(block.outputs), len(block.state)
    Up = U[:py_steps]

    # cffi per call: the Controller wrapper (numpy in, numpy out) and the raw call.
    c = binding.Controller(ext, name)
    c.reset()
    res["cffi_step"] = {"ns_per_step": _chunked(lambda k: c.step(Up[k]), py_steps),
                        "steps": py_steps, "what": "binding.Controller.step(u) per step"}
    ffi, lib = ext.ffi, ext.lib
    uc = ffi.new(f"{name}_inputs_t[]", py_steps)
    ffi.buffer(uc)[:] = np.ascontiguousarray(Up, dtype=ext.dtype).tobytes()
    yc = ffi.new(f"{name}_outputs_t *")
    step = getattr(lib, f"{name}_step")
    c.reset()
    p, x = c._p, c._x
    res["cffi_raw_step"] = {"ns_per_step": _chunked(lambda k: step(p, x, uc + k, yc), py_steps),
                            "steps": py_steps, "what": "lib.<ctrl>_step(p, x, u+k, y) on cdata"}

    def batch():
        c.reset()
        return c.run(U)
    Yc = batch()
    res["cffi_run"] = {"ns_per_step": _median_time(batch, 5) / len(U) * 1e9, "steps": len(U),
                       "what": "binding.Controller.run(U), one call for the record"}

    # CasADi: the symbolic step from Python, a call per step.
    f = block.step
    pv = [c.params[n] for n in block.names("params")]
    x0 = [float(v) for v in simulate.initial_state(block, c.params.as_dict())]

    def per_call(fn):
        xs = list(x0)

        def one(k):
            out = fn(*pv, *xs, *Up[k])
            xs[:] = [float(v) for v in out[ny:]]
        return _chunked(one, py_steps)
    res["casadi_call"] = {"ns_per_step": per_call(f), "steps": py_steps,
                          "what": "block.step(*p, *x, *u) from Python (SX virtual machine)"}

    # CasADi: mapaccum over the record.
    F = _split_step(block)
    acc = F.mapaccum(len(U))
    pcol, ucols = np.array(pv), U.T

    def run_acc(fn):
        return fn(np.array(x0), pcol, ucols)
    _, Ym = run_acc(acc)
    res["casadi_mapaccum"] = {"ns_per_step": _median_time(lambda: run_acc(acc), 3) / len(U) * 1e9,
                              "steps": len(U), "what": "Function.mapaccum over the record",
                              "max_abs_diff_vs_c": float(np.max(np.abs(np.array(Ym).T - Yc)))}

    # CasADi's JIT of the same functions (shell compiler, gcc -O2).
    if shutil.which("gcc") is None:
        res["casadi_jit_call"] = res["casadi_jit_mapaccum"] = _skip(toolchain.missing_tool("gcc"))
        return res
    cwd = os.getcwd()
    os.chdir(work)   # the shell compiler writes its temporaries to the cwd
    try:
        t0 = time.perf_counter()
        fj = ca.Function(f"{name}_step_jit", f.sx_in(), f.call(f.sx_in()), JIT_OPTS)
        t_jit = time.perf_counter() - t0
        t0 = time.perf_counter()
        Fj = ca.Function(f"{name}_xpu_jit", F.sx_in(), F.call(F.sx_in()), JIT_OPTS)
        accj = Fj.mapaccum(len(U))
        t_jit2 = time.perf_counter() - t0
    finally:
        os.chdir(cwd)
    res["casadi_jit_call"] = {"ns_per_step": per_call(fj), "steps": py_steps,
                              "compile_s": t_jit,
                              "what": "jit=True (shell, gcc -O2) of block.step, a call per step"}
    _, Yj = run_acc(accj)
    res["casadi_jit_mapaccum"] = {
        "ns_per_step": _median_time(lambda: run_acc(accj), 3) / len(U) * 1e9, "steps": len(U),
        "compile_s": t_jit2, "what": "mapaccum of the JIT-compiled step",
        "max_abs_diff_vs_c": float(np.max(np.abs(np.array(Yj).T - Yc)))}
    return res


def closed_loop_long(ext, name: str, n: int) -> dict:
    """A long closed-loop run: a fresh log per run (its pages first touched in the C
    loop) against ClosedLoop.run(E, out=log) reusing one log; median of 3 each."""
    sim = binding.ClosedLoop(ext, name)
    T = sim.loop.controller.defaults()["T"]
    E = verify.scenario(sim.loop, T, n * T)[:n]
    log = np.empty((n, len(sim.log_names)), dtype=ext.dtype)

    def fresh():
        sim.reset()
        sim.run(E)

    def reused():
        sim.reset()
        sim.run(E, out=log)
    reused()
    t_fresh, t_reused = _median_time(fresh, 3), _median_time(reused, 3)
    return {"steps": n, "fresh_log_steps_per_s": n / t_fresh, "reused_log_steps_per_s": n / t_reused,
            "what": "sim_<ctrl>_run through ClosedLoop.run, a fresh log per run vs out= reused"}


def closed_loop(ext, name: str, n: int) -> dict:
    sim = binding.ClosedLoop(ext, name)
    loop = sim.loop
    T = loop.controller.defaults()["T"]
    E = verify.scenario(loop, T, n * T)[:n]

    def c_run():
        sim.reset()
        return sim.run(E)
    t_c = _median_time(c_run, 3)
    P, C = loop.plant, loop.controller
    pp, pc = sim.plant.params.as_dict(), sim.controller.params.as_dict()
    x0 = np.concatenate([simulate.initial_state(P, pp), simulate.initial_state(C, pc)])
    ppv = np.array([pp[k] for k in P.names("params")])
    pcv = np.array([pc[k] for k in C.names("params")])
    t0 = time.perf_counter()
    acc = simulate.loop_step(loop).mapaccum(n)
    t_build = time.perf_counter() - t0
    t_ca = _median_time(lambda: acc(x0, ppv, pcv, E.T), 1 if n > 10000 else 3)
    return {"steps": n, "c_steps_per_s": n / t_c, "casadi_steps_per_s": n / t_ca,
            "speedup": t_ca / t_c, "casadi_build_s": t_build,
            "what": "plant + controller: generated sim_<ctrl>_run via cffi vs "
                    "CasADi mapaccum of simulate.loop_step (MX)"}


# --------------------------------------------------------------------------------
# Cortex-M4F under QEMU
def _m4_tools() -> str | None:
    return baremetal.missing()


def stress_record(block, U: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """The record U with the worst cases mixed in, by row k mod 8: theta_hat set into the
    lower (0, 1) and upper (2, 3) tanh tail of the projection, in range (4), a NaN
    input (5), an infinite input (6), nominal (7).  Returns (U, theta_hat per row or
    None for a block without theta_hat); the harness sets x.theta_hat before each step."""
    d = block.defaults()
    U = np.array(U, dtype=float)
    theta = None
    if "theta_hat" in block.names("state"):
        lo, hi, delta = d["theta_1m"], d["theta_1M"], d["pi_delta"]
        in_range = 0.5 * (lo + hi)
        tails = {0: lo - 0.5 * min(delta, 0.5 * lo), 1: lo - 0.25 * min(delta, 0.5 * lo),
                 2: hi + 0.5 * delta, 3: hi + 0.25 * delta}
        theta = np.array([tails.get(k % 8, in_range) for k in range(len(U))])
    U[5::8, 0] = np.nan
    U[6::8, -1] = np.inf
    return U, theta


def m4_count(model, files_f: dict[str, str], name: str, U: np.ndarray, T: float,
             work: Path, theta: np.ndarray | None = None, tag: str = "") -> dict:
    """Instruction counts of the float step on the Cortex-M4F; `theta` (the stress
    record) is the theta_hat the harness sets into the state before each step."""
    from .harness.target.run_count import count_instructions
    rows = U.shape[0]
    m4 = work / f"m4_{name}{tag}"
    elf = baremetal.controller_elf(files_f, name, m4, rows, ("-fstack-usage",),
                                   theta_record=theta is not None)
    (m4 / baremetal.IN_FILE).write_bytes(np.ascontiguousarray(U, dtype="<f4").tobytes())
    if theta is not None:
        (m4 / baremetal.THETA_FILE).write_bytes(np.ascontiguousarray(theta, dtype="<f4").tobytes())
    obj = baremetal.object_of(m4, name)
    # .text of the controller object, and which helper calls it makes
    size_out = _run(["arm-none-eabi-size", "-A", str(obj)]).stdout
    text = sum(int(m.group(1)) for m in re.finditer(r"^\.text\S*\s+(\d+)", size_out, re.M))
    undef = _run(["arm-none-eabi-nm", "-u", str(obj)]).stdout.split()
    undef = sorted(s for s in undef if s != "U")
    stack = {}
    su = obj.with_suffix(".su")
    for line in su.read_text().splitlines():
        parts = line.split("\t")
        if len(parts) >= 3:
            stack[parts[0].split(":")[-1]] = {"bytes": int(parts[1]), "kind": parts[2]}
    r = count_instructions(str(elf), str(baremetal.plugin(m4 / "build")), n_windows_expected=rows,
                           per_window=True, timeout=300, cwd=str(m4))
    if r["returncode"] != 0 or f"{name}: steps={rows}" not in r["stdout"]:
        raise RuntimeError(f"{elf.name} exited with {r['returncode']}: {r['stdout']}")
    per = np.array(r["window_insns"], dtype=float) - 2.0   # the window's fixed 2 instructions
    worst = float(per.max())

    def load(insns, cpi):
        return insns * cpi / (M4_CLOCK_HZ * T)
    return {
        "steps": rows, "flags": M4_FLAGS + " (bench/target Makefile, newlib-nano, -g -fstack-usage)",
        "harness": "templates/m4_main.c.jinja (the PIL harness; inputs read through semihosting)",
        "insns_per_step_mean": float(per.mean()), "insns_per_step_median": float(np.median(per)),
        "insns_per_step_min": float(per.min()), "insns_per_step_max": worst,
        "insns_total": int(r["insns"]),
        "text_bytes": text, "undefined_symbols": undef,
        "double_helpers": [s for s in undef if re.match(r"__aeabi_(d|[fil]2d|d2)", s)],
        "stack": stack, "step_stack_bytes": stack.get(f"{name}_step", {}).get("bytes"),
        "sample_period_s": T, "clock_hz": M4_CLOCK_HZ, "cpi_floor": CPI_FLOOR,
        "cpi_assumed": CPI_ASSUMED,
        "load_worst_cpi_floor": load(worst, CPI_FLOOR),
        "load_worst_cpi_assumed": load(worst, CPI_ASSUMED),
        "load_mean_cpi_assumed": load(float(per.mean()), CPI_ASSUMED),
        "console": r["stdout"].strip(),
    }


# --------------------------------------------------------------------------------
SECTION_TIMES: dict[str, float] = {}


def _section(fn, *args, **kw):
    t0 = time.perf_counter()
    try:
        return fn(*args, **kw)
    except subprocess.CalledProcessError as exc:
        return {"error": f"{' '.join(map(str, exc.cmd))[:300]} failed ({exc.returncode}): "
                         f"{(exc.stderr or '')[-800:]}"}
    except Exception as exc:   # recorded, reported and made visible in the table
        return {"error": f"{type(exc).__name__}: {exc}"}
    finally:
        SECTION_TIMES[fn.__name__] = SECTION_TIMES.get(fn.__name__, 0.0) + time.perf_counter() - t0


def run(out: Path, quick: bool = False, cfg: config.Config | None = None) -> dict:
    sz = SIZES[bool(quick)]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()
    cfg = cfg or config.load()
    model = generate.build_model(cfg)
    files_d = generate.render_files(model)
    files_f = generate.render_files(model, generate.CBackend(precision="float"))
    ext = binding.load(model, files=files_d)
    have_gcc = shutil.which("gcc") is not None
    no_harness = (None if (BENCH_DIR / "host_step.c").is_file() else
                  f"{BENCH_DIR / 'host_step.c'} not found (a broken install: reinstall marc-codegen)")
    m4_missing = _m4_tools()
    result = {"command": "marc-codegen bench" + (" --quick" if quick else ""),
              "quick": bool(quick), "sizes": sz, "machine": machine_info(),
              "host_cflags": " ".join(HOST_CFLAGS), "controllers": {}}
    with tempfile.TemporaryDirectory(prefix="marc-bench.") as tmp:
        work = Path(tmp)
        for block in progress.steps(model.controllers, "bench"):
            name = block.name
            T = block.defaults()["T"]
            r: dict = {"sample_period_s": T}
            E, U = controller_record(ext, name, sz["rows"])
            inputs = work / f"inputs_{name}.bin"
            _write_inputs(U, ext.dtype, inputs)
            exe = None
            if no_harness:
                r["c_harness"] = _skip(no_harness)
            elif have_gcc:
                exe = _section(build_host_harness, files_d, name, work)
                if isinstance(exe, dict):
                    r["c_harness"], exe = exe, None
                else:
                    r["c_harness"] = _section(host_c_timing, exe, inputs, sz["rows"], sz["passes"])
            else:
                r["c_harness"] = _skip(toolchain.missing_tool("gcc"))
            r.update(_section(python_timings, ext, name, U, sz["py_steps"], work))
            ch = r.get("c_harness", {})
            if "checksum" in ch:   # the harness must compute what the binding computes
                c = binding.Controller(ext, name)
                c.reset()
                s = 0.0
                for v in c.run(U).ravel().tolist():   # the harness's order of summation
                    s += v
                ch["checksum_matches_cffi"] = s == ch["checksum"]
            # Ratios against the harness's throughput (median pass, ns/step), which
            # is what the other paths measure (time over a record / steps).
            base = ch.get("batch_ns")
            r["ratios_to_c"] = {k: v["ns_per_step"] / base for k, v in r.items()
                                       if isinstance(v, dict) and "ns_per_step" in v and base}
            r["closed_loop"] = _section(closed_loop, ext, name, sz["cl_steps"])
            r["closed_loop_long"] = _section(closed_loop_long, ext, name, sz["cl_long"])
            if exe is None:
                r["callgrind"] = _skip("host harness not built (gcc not found or failed)")
            else:
                cg_in = work / f"inputs_{name}_cg.bin"
                _write_inputs(U[:sz["cg_rows"]], ext.dtype, cg_in)
                r["callgrind"] = _section(callgrind_count, exe, name, cg_in, sz["cg_rows"], work)
            r["cortex_m4f"] = (_skip(m4_missing) if m4_missing else
                               _section(m4_count, model, files_f, name, U[:sz["m4_rows"]], T, work))
            # the worst cases: projection tails and fault samples (stress_record)
            Us, theta = stress_record(block, U[:sz["m4_rows"]])
            r["cortex_m4f_stress"] = (_skip(m4_missing) if m4_missing else
                                      _section(m4_count, model, files_f, name, Us, T, work,
                                               theta=theta, tag="_stress"))
            result["controllers"][name] = r
    result["elapsed_s"] = time.perf_counter() - t_start
    result["section_s"] = dict(SECTION_TIMES)
    SECTION_TIMES.clear()
    (out / "bench.json").write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    (out / "bench.md").write_text(markdown(result))
    return result


# --------------------------------------------------------------------------------
def _fmt(v, digits=3) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        if v == 0:
            return "0"
        a = abs(v)
        if a >= 1e5:
            return f"{v:.3g}"
        if a >= 100:
            return f"{v:.0f}"
        return f"{v:.{digits}g}"
    return str(v)


def _status(d) -> str | None:
    if not isinstance(d, dict):
        return None
    if "skipped" in d:
        return f"skipped: {d['skipped']}"
    if "error" in d:
        return f"ERROR: {d['error']}"
    return None


def markdown(res: dict) -> str:
    m = res["machine"]
    names = list(res["controllers"])
    C = res["controllers"]
    L = [f"Produced by `{res['command']}` (marc-codegen {m['marc_codegen']}, CasADi {m['casadi']}) "
         f"in {res['elapsed_s']:.0f} s.",
         "",
         f"Machine: {m.get('model_name', '?')}, {m['cpus']} CPUs"
         + (f" ({m['hypervisor_vendor']} guest)" if m.get("hypervisor_vendor") else "")
         + f"; {m['platform']}; {m['gcc']}; Python {m['python']}.",
         "",
         "### Host, ns per step (lower is better; (xN) = N times the generated C harness's batch figure)",
         "",
         "| path | " + " | ".join(names) + " |",
         "| --- | " + " | ".join("---" for _ in names) + " |"]

    def row(label, get):
        cells = []
        for n in names:
            try:
                cells.append(get(C[n]))
            except (KeyError, TypeError):
                cells.append("-")
        L.append(f"| {label} | " + " | ".join(cells) + " |")

    def timed(key):
        def get(r):
            d = r[key]
            s = _status(d)
            if s:
                return s
            ratio = r["ratios_to_c"].get(key)
            return f"{_fmt(d['ns_per_step'])} (x{_fmt(ratio)})" if ratio else _fmt(d["ns_per_step"])
        return get

    def c_cell(r, field):
        d = r["c_harness"]
        return _status(d) or _fmt(d[field])
    row("generated C, harness, median", lambda r: c_cell(r, "median_ns"))
    row("generated C, harness, p99", lambda r: c_cell(r, "p99_ns"))
    row("generated C, harness, batch (median pass)", lambda r: c_cell(r, "batch_ns"))
    for key, label in (("cffi_run", "cffi, batch `Controller.run`"),
                       ("cffi_raw_step", "cffi, raw `lib.<ctrl>_step` per call"),
                       ("cffi_step", "cffi, `Controller.step` per call"),
                       ("casadi_jit_mapaccum", "CasADi JIT, mapaccum"),
                       ("casadi_mapaccum", "CasADi, mapaccum"),
                       ("casadi_jit_call", "CasADi JIT, call per step"),
                       ("casadi_call", "CasADi, call per step")):
        row(label, timed(key))
    row("`Controller.step` / raw `lib.<ctrl>_step` (wrapper overhead)",
        lambda r: f"{_fmt(r['cffi_step']['ns_per_step'] / r['cffi_raw_step']['ns_per_step'])}")
    L.append("| numpy/Python implementation | " + " | ".join(
        "none in the project" for _ in names) + " |")
    L += ["", "### Closed loop (plant + controller), steps per second", "",
          "| | " + " | ".join(names) + " |", "| --- | " + " | ".join("---" for _ in names) + " |"]

    def cl(field):
        def get(r):
            d = r["closed_loop"]
            return _status(d) or _fmt(d[field])
        return get
    row("generated C simulator (cffi batch)", cl("c_steps_per_s"))
    row("CasADi mapaccum of the loop", cl("casadi_steps_per_s"))
    row("C / CasADi", cl("speedup"))

    def cl_long(field):
        def get(r):
            d = r.get("closed_loop_long", {"skipped": "not run"})
            return _status(d) or _fmt(d[field])
        return get
    row("generated C simulator, long run, fresh log per run", cl_long("fresh_log_steps_per_s"))
    row("generated C simulator, long run, log reused (`run(E, out=)`)", cl_long("reused_log_steps_per_s"))
    L += ["", "### Deterministic instruction counts per step", "",
          "| | " + " | ".join(names) + " |", "| --- | " + " | ".join("---" for _ in names) + " |"]

    def cg(r):
        d = r["callgrind"]
        return _status(d) or _fmt(d["instructions_per_step"], 5)

    def m4(field, digits=5, scale=1.0, suffix=""):
        def get(r):
            d = r["cortex_m4f"]
            s = _status(d)
            if s:
                return s
            return _fmt(d[field] * scale, digits) + suffix
        return get
    row("host x86-64, callgrind Ir (inclusive, double)", cg)
    row("Cortex-M4F, mean (float)", m4("insns_per_step_mean"))
    row("Cortex-M4F, min / max", lambda r: _status(r["cortex_m4f"]) or
        f"{_fmt(r['cortex_m4f']['insns_per_step_min'])} / {_fmt(r['cortex_m4f']['insns_per_step_max'])}")
    def stress(field):
        def get(r):
            d = r.get("cortex_m4f_stress", {"skipped": "not run"})
            return _status(d) or _fmt(d[field], 5)
        return get
    row("Cortex-M4F, stress record (tails, faults), mean", stress("insns_per_step_mean"))
    row("Cortex-M4F, stress record (tails, faults), worst step", stress("insns_per_step_max"))
    row("Cortex-M4F, controller .text [bytes]", m4("text_bytes"))
    def stack(r):
        d = r["cortex_m4f"]
        s = _status(d)
        if s:
            return s
        st = next((v for k, v in d["stack"].items() if k.endswith("_step")), None)
        return f"{st['bytes']} ({st['kind']})" if st else "-"
    row("Cortex-M4F, `<ctrl>_step` stack [bytes]", stack)
    row("Cortex-M4F, double-precision helpers called", lambda r: _status(r["cortex_m4f"]) or
        (", ".join(r["cortex_m4f"]["double_helpers"]) or "none"))
    row(f"CPU load at 1/T, 168 MHz, worst step, CPI {CPI_FLOOR}",
        m4("load_worst_cpi_floor", 3, 100.0, " %"))
    row(f"CPU load at 1/T, 168 MHz, worst step, CPI {CPI_ASSUMED} (assumed)",
        m4("load_worst_cpi_assumed", 3, 100.0, " %"))
    Ts = sorted({C[n]["sample_period_s"] for n in names})
    L += ["",
          f"Sample period T = {', '.join(f'{t:g} s ({1 / t:g} Hz)' for t in Ts)} from the parameters. "
          f"Host C: `gcc {res['host_cflags']}`, each step timed alone with clock_gettime (timer "
          f"cost subtracted), {res['sizes']['passes']} passes over a {res['sizes']['rows']}-step "
          "closed-loop input record after 2 warm-up passes; batch = median pass. Python per-call "
          f"paths: median over chunks of 20 calls ({res['sizes']['py_steps']} calls); batch and "
          "mapaccum paths: median of repeated runs over the record. "
          f"callgrind: `--toggle-collect=<ctrl>_step`, `GLIBC_TUNABLES={GLIBC_TUNABLES}` "
          "(baseline libm variants), `LD_BIND_NOW=1`. "
          f"Cortex-M4F: `{M4_FLAGS}`, QEMU mps2-an386 + insn_count plugin, window overhead "
          "(2 instructions) subtracted, counts include the call's argument setup and libm code; "
          "instruction counts are not cycles, the load uses the stated CPI.", ""]
    return "\n".join(L)
