"""Package one generated block as an FMI 2.0 co-simulation FMU (source + linux64 binary).

The FMU holds the generated C of the block unchanged in sources/, a thin FMI
wrapper over its struct/step API (templates/fmi2_wrapper.c.jinja), the FMI 2.0
headers, modelDescription.xml (variables, units and descriptions taken from the
block's signals) and binaries/linux64/<block>.so compiled from exactly those
sources with the project's host flags (toolchain.HOST, toolchain.STRICT).

Timing is the generated step's: outputs at a communication point t come from the
state at t and the inputs set at t (direct feedthrough, as in the ISR on the
target); fmi2DoStep(t, n T) runs n steps with the inputs held.
"""
from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
import uuid
import zipfile
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from xml.sax.saxutils import escape

import casadi as ca
import numpy as np

from . import __version__, emit_c
from . import toolchain
from .block import Block
from .config import Config, ConfigError
from .generate import CBackend, Model, build_model, render_files, with_prefix
from .render import render

FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
WRAPPER = "fmi2_wrapper.c"
PLATFORM = "linux64"
# The host build of the project (bit-exact flags) with its strict warnings, on the
# wrapper and the generated C; any warning fails the build.
CFLAGS = toolchain.HOST + toolchain.STRICT + ("-Wcast-qual", "-Werror")
# The sample period fixes the discretisation the code was generated for (observer
# and filter matrices are computed from it at generation time): not settable.
FIXED_FOREVER = ("T",)


@dataclass(frozen=True)
class Variable:
    vr: int                 # value reference, numbered per type (Real 0.., Integer 0..)
    name: str               # the C struct field
    group: str              # params, inputs, outputs, state (the C struct)
    causality: str
    variability: str
    start: str | None       # XML text of the start value (parameters, inputs)
    unit: str | None        # None: dimensionless ("-")
    description: str
    depends_on: tuple[int, ...] = ()   # outputs: ScalarVariable indices of the inputs they read
    index: int = 0          # the ScalarVariable index (1-based, all types together)
    ctype: str | None = None   # the C field's integer type (an FMI Integer), None: Real

    @property
    def type(self) -> str:
        """The FMI type: an integer field (fault word, flag) is an Integer variable."""
        return "Integer" if self.ctype is not None else "Real"

    @property
    def fmi_name(self) -> str:
        """State shares names with outputs (theta_hat, ...): locals are x.NAME."""
        return f"x.{self.name}" if self.group == "state" else self.name

    @property
    def member(self) -> str:
        """The wrapper's vars_t field holding the variable."""
        return {"params": "p", "inputs": "u", "outputs": "y", "state": "x"}[self.group] + "." + self.name

    @property
    def kind(self) -> str:
        """What the wrapper may do with the variable (its access table)."""
        if self.group == "params":
            return "K_LOCKED" if self.name in FIXED_FOREVER else (
                "K_TUNABLE" if self.variability == "tunable" else "K_FIXED")
        return {"inputs": "K_INPUT", "outputs": "K_OUTPUT", "state": "K_LOCAL"}[self.group]


def _depends(f: ca.Function, n_before: int, n_inputs: int, out_index: int) -> list[int]:
    """Which of the inputs n_before.. n_before+n_inputs-1 of f the output out_index reads."""
    args = f.sx_in()
    expr = f.call(args)[out_index]
    return [i for i in range(n_inputs) if ca.depends_on(expr, args[n_before + i])]


def _depends_all(f: ca.Function, first: int, count: int) -> list[int]:
    """Which of f's inputs first..first+count-1 any output of f reads."""
    args = f.sx_in()
    outs = ca.vertcat(*f.call(args))
    return [i for i in range(count) if ca.depends_on(outs, args[first + i])]


def variables(b: Block, precision: str = "double") -> list[Variable]:
    """The FMU's variables: parameters, inputs, outputs (the fault word among them), state."""
    P, X, U = b.names("params"), b.names("state"), b.names("inputs")
    step_reads = set(_depends_all(b.step, 0, len(P)))
    # Start values are the values the C holds: float precision, the float nearest.
    start_of = (lambda v: repr(float(v))) if precision == "double" else (
        lambda v: repr(float(np.float32(v))))
    out: list[Variable] = []
    count = {"Real": 0, "Integer": 0}

    def add(group, sig, causality, variability, start=None, depends_on=()):
        t = "Integer" if sig.is_int else "Real"
        if sig.is_int and variability == "continuous":
            variability = "discrete"        # FMI 2.0: an Integer is never continuous
        if sig.is_int and start is not None:
            start = str(int(float(start)))
        out.append(Variable(count[t], sig.name, group, causality, variability, start,
                            None if sig.unit in ("-", "") or sig.is_int else sig.unit, sig.doc,
                            tuple(depends_on), len(out) + 1, sig.ctype))
        count[t] += 1

    for i, s in enumerate(b.params):
        # A parameter the step reads takes effect at the next step: tunable.  One only
        # the reset reads (initial values) is fixed: it acts through the initial state.
        tunable = i in step_reads and s.name not in FIXED_FOREVER
        add("params", s, "parameter", "tunable" if tunable else "fixed", start_of(s.default))
    for s in b.inputs:
        add("inputs", s, "input", "continuous", "0.0")
    first_input = len(P) + 1
    for j, s in enumerate(b.outputs):
        deps = _depends(b.step, len(P) + len(X), len(U), j)
        add("outputs", s, "output", "continuous", depends_on=[first_input + i for i in deps])
    for s in b.state:
        add("state", s, "local", "discrete")
    return out


def _attr(text: str) -> str:
    return escape(text, {'"': "&quot;", "\n": " "})


def _guid(files: dict[str, str]) -> str:
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode() + b"\0" + files[name].encode() + b"\0")
    return "{" + str(uuid.UUID(bytes=h.digest()[:16])) + "}"


@dataclass(frozen=True)
class Package:
    """An FMU's content before it is zipped: {path in the archive: text}."""

    block: Block
    precision: str
    files: dict[str, str]      # sources/... and modelDescription.xml

    @property
    def sources(self) -> dict[str, str]:
        return {n[len("sources/"):]: t for n, t in self.files.items() if n.startswith("sources/")}


def _check_precision(precision: str) -> None:
    if precision not in emit_c.PRECISIONS:
        raise ConfigError(f"--precision: must be one of {', '.join(emit_c.PRECISIONS)}, got {precision!r}")


def select(model: Model, controller: str | None, rig: bool) -> Block:
    """The block to package: a generated controller by name, or (rig) the simulated rig."""
    if rig:
        if controller is not None:
            raise ConfigError("--rig: packages the simulated rig; give no --controller with it")
        return model.plant
    known = [c.name[len(model.prefix):] for c in model.controllers]   # names without [codegen] prefix
    if controller not in known:
        raise ConfigError(f"--controller: unknown controller {controller!r} (known: {', '.join(known)})")
    return model.block(model.prefix + controller)


def package(model: Model, b: Block, precision: str = "double",
            generated: dict[str, str] | None = None) -> Package:
    """Render everything the FMU of block b holds; pure, writes nothing.

    generated: render_files(model, CBackend(precision)) if already rendered."""
    _check_precision(precision)
    if generated is None:
        generated = render_files(model, CBackend(precision=precision))
    src = {n: generated[n] for n in (f"{b.name}.h", f"{b.name}.c", "marc_real.h")}
    for h in FMI_HEADERS:
        src[h] = resources.files("codegen").joinpath("fmi2", h).read_text(encoding="utf-8")
    vs = variables(b, precision)
    rig = b is model.plant
    command = "marc-codegen fmu " + ("--rig" if rig else f"--controller {b.name[len(model.prefix):]}") + (
        f" --precision {precision}" if precision != "double" else "") + (
        "" if model.config.source == "defaults" else f" --config {Path(model.config.source).name}")
    guid = _guid({**src, "command": command})   # the generated C decides the GUID
    src[WRAPPER] = render(f"{WRAPPER}.jinja", n=b.name, vars=[v for v in vs if v.type == "Real"],
                          ints=[v for v in vs if v.type == "Integer"], guid=guid, command=command,
                          version=__version__)
    T = float(b.defaults()["T"])
    from .units import base_unit      # <BaseUnit> (SI exponents) where the unit has one
    units = [(u, base_unit(u)) for u in sorted({v.unit for v in vs if v.unit})]
    cfg = model.config
    xml = render("modelDescription.xml.jinja", n=b.name, guid=guid, vars=vs, units=units,
                 attr=_attr, doc=_attr(b.doc), T=repr(T), precision=precision,
                 version=__version__, command=_attr(command),
                 sources=[n for n in sorted(src) if n.endswith(".c")],
                 outputs=[v for v in vs if v.group == "outputs"],
                 source_cfg=_attr("packaged default" if cfg.source == "defaults" else Path(cfg.source).name))
    files = {f"sources/{n}": t for n, t in src.items()}
    files["modelDescription.xml"] = xml
    return Package(block=b, precision=precision, files=files)


def compile_binary(pkg: Package, work: Path) -> Path:
    """The shared library of the FMU, compiled from its sources/ exactly."""
    src = work / "sources"
    src.mkdir(parents=True, exist_ok=True)
    for name, text in pkg.sources.items():
        (src / name).write_text(text, encoding="utf-8")
    lib = work / f"{pkg.block.name}.so"
    cmd = [*toolchain.compiler(), *CFLAGS, "-shared", "-fPIC", "-I", str(src),
           *sorted(str(src / n) for n in pkg.sources if n.endswith(".c")), "-o", str(lib), "-lm"]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(f"compiling the FMU binary failed: {' '.join(cmd)}\n{run.stderr}")
    return lib


def write_fmu(pkg: Package, out: Path) -> Path:
    """Compile and zip the FMU into `out`, atomically: temp file + rename, nothing left on
    failure.  The folder of `out` must exist (as for build's --out); a folder that cannot be
    written, or a full disk, is a ConfigError naming `out`."""
    out = Path(out)
    _check_parent(out)
    try:
        with tempfile.TemporaryDirectory(prefix=f".{out.name}.", dir=out.parent) as tmp:
            lib = compile_binary(pkg, Path(tmp) / "build")
            staged = Path(tmp) / out.name
            with zipfile.ZipFile(staged, "w", zipfile.ZIP_DEFLATED) as z:
                entries = {**{n: t.encode("utf-8") for n, t in pkg.files.items()},
                           f"binaries/{PLATFORM}/{pkg.block.name}.so": lib.read_bytes()}
                for name in sorted(entries):   # fixed dates: the archive depends on its content only
                    info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
                    info.external_attr = 0o644 << 16
                    z.writestr(info, entries[name], zipfile.ZIP_DEFLATED)
            os.replace(staged, out)
    except OSError as exc:
        # a temporary beside `out` is an implementation detail: the user's path is named
        raise ConfigError(f"--out: {out}: cannot write it ({exc.strerror or exc}); nothing written") from None
    return out


def _check_parent(out: Path) -> None:
    parent = Path(os.path.abspath(out)).parent
    if not parent.is_dir():
        why = "is not a folder" if parent.exists() else "does not exist (create it first; marc-codegen " \
                                                        "makes no parent folders)"
        raise ConfigError(f"--out: {out}: its folder {parent} {why}")


def build_fmu(cfg: Config, controller: str | None = None, *, rig: bool = False,
              precision: str = "double", out: Path | None = None) -> Path:
    """marc-codegen fmu from Python: returns the path of the .fmu written.

    Refuses (ConfigError) an unknown controller or precision before anything is written."""
    _check_precision(precision)
    if out is not None and (Path(out).suffix != ".fmu" or Path(out).is_dir()):
        raise ConfigError(f"--out: must name a file ending in .fmu, got {str(out)!r}")
    if out is not None:
        _check_parent(Path(out))                      # before the minutes of building
    model = with_prefix(build_model(cfg), cfg["codegen"]["prefix"])
    pkg = package(model, select(model, controller, rig), precision)   # everything that can be refused
    return write_fmu(pkg, Path(out) if out is not None else Path(f"{pkg.block.name}.fmu"))
