"""Code generation: blocks -> C files, written atomically.

CasADi's algorithm of each block function is printed by emit_c; the jinja2
templates put it into typed structs and the init/reset/step API.  Which template
renders to which file is the backend's data (CBackend).
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path

import casadi as ca

from . import __version__, a2l, emit_c, loops, publish, sample_check, spec, systems, toolchain
from .block import Block
from .config import Config, toml_sections
from .render import render

MANIFEST = publish.MANIFEST   # marks a folder as ours, lists what we wrote
COMMAND = publish.COMMAND


@dataclass(frozen=True)
class CBackend:
    """C99 backend: precision and the template -> file map."""

    precision: str = "double"
    block_files: tuple[tuple[str, str], ...] = (("block.h.jinja", "{name}.h"),
                                                ("block.c.jinja", "{name}.c"))
    common_files: tuple[tuple[str, str], ...] = (("marc_real.h.jinja", "marc_real.h"),
                                                 ("sim.h.jinja", "sim.h"),
                                                 ("sim.c.jinja", "sim.c"),
                                                 ("Makefile.jinja", "Makefile"),
                                                 ("CMakeLists.txt.jinja", "CMakeLists.txt"),
                                                 ("toolchain-host.cmake.jinja", "toolchain-host.cmake"),
                                                 ("toolchain-arm-none-eabi-cortex-m4f.cmake.jinja",
                                                  "toolchain-arm-none-eabi-cortex-m4f.cmake"),
                                                 ("config.toml.jinja", "config.toml"),
                                                 ("example_main.c.jinja", "example_main.c"))
    # Files for the target build only, not compiled into the host binding.
    target_only: tuple[str, ...] = ("Makefile", "CMakeLists.txt", "toolchain-host.cmake",
                                    "toolchain-arm-none-eabi-cortex-m4f.cmake", "config.toml",
                                    "example_main.c")

    def __post_init__(self) -> None:
        if self.precision not in emit_c.PRECISIONS:
            raise ValueError(f"precision: must be one of {', '.join(emit_c.PRECISIONS)}, "
                             f"got {self.precision!r}")

    @property
    def ctype(self) -> str:
        return self.precision


@dataclass(frozen=True)
class Model:
    """Everything one configuration generates."""

    controllers: tuple[Block, ...]
    plant: Block
    loops: tuple[loops.Loop, ...]
    config: Config
    prefix: str = ""      # prepended to every block's and loop's C name (with_prefix)
    # (file, template) of common files whose template differs from the backend's
    # (the full car's example_main.c drives four valves)
    templates: tuple[tuple[str, str], ...] = ()

    @property
    def blocks(self) -> tuple[Block, ...]:
        return self.controllers + (self.plant,)

    @property
    def laws(self) -> tuple:
        """The force laws of the model's controllers that the sample-period check judges."""
        return spec.laws_of(c.spec for c in self.controllers if c.spec is not None)

    def block(self, name: str) -> Block:
        for b in self.blocks:
            if b.name == name:
                return b
        raise KeyError(f"{name!r}: no such block (known: {', '.join(b.name for b in self.blocks)})")

    def loop(self, controller: str) -> loops.Loop:
        for L in self.loops:
            if L.controller.name == controller:
                return L
        raise KeyError(f"{controller!r}: no closed loop for it (known: "
                       f"{', '.join(L.controller.name for L in self.loops)})")

    def only(self, *names: str) -> "Model":
        """The same model cut down to the named controllers and their loops."""
        return dataclasses.replace(self, controllers=tuple(self.block(n) for n in names),
                                   loops=tuple(self.loop(n) for n in names))


def default_systems(cfg: Config) -> tuple:
    """The systems `[codegen] systems` names: the quarter car's spec.SYSTEMS, or the
    full car's (codegen.car.spec.SYSTEMS, opt-in: four force loops each)."""
    if cfg["codegen"]["systems"] == "car":
        from .car import spec as car_spec
        return car_spec.SYSTEMS
    return spec.SYSTEMS


def build_model(cfg: Config, selection: tuple | None = None, designs=None) -> Model:
    """The blocks and loops of `selection` (default: default_systems(cfg), e.g. every
    system of spec.SYSTEMS).  designs: the configuration's main-loop designs
    (mainloop.designs.compute, e.g. the ones stability.gate checked); computed here,
    once, when a full system needs them.  Specs that name a layer of their own (the full
    car's, codegen.car.layer) are built by it: one model holds the systems of one rig."""
    selection = default_systems(cfg) if selection is None else tuple(selection)
    layers = {s.layer for s in selection}
    if len(layers) > 1:
        raise ValueError("one model holds the systems of one rig: "
                         f"{', '.join(s.name for s in selection)} mix quarter-car and full-car systems")
    layer = layers.pop() if layers else None
    if layer is not None:
        return layer.build_model(cfg, selection, designs)
    plant = systems.plant_block(cfg)
    if designs is None and any(s.full for s in selection):
        from .mainloop import designs as main_designs
        designs = main_designs.compute(cfg)
    # The sample period against the gains: refuses (ConfigError) or warns, once per
    # model, before any block is rendered (render_files only renders).
    sample_check.check(cfg, spec.laws_of(selection))
    ctrl = tuple(systems.controller_block(cfg, s, designs) for s in selection)
    return Model(controllers=ctrl, plant=plant, loops=tuple(loops.loop(plant, c) for c in ctrl),
                 config=cfg)


def with_prefix(model: Model, prefix: str) -> Model:
    """The same model with every C name (block types and functions, loop simulators,
    block files) starting with `prefix`: the templates only ever see these names."""
    if not prefix:
        return model
    named = {b.name: dataclasses.replace(b, name=prefix + b.name) for b in model.blocks}
    return dataclasses.replace(
        model, controllers=tuple(named[c.name] for c in model.controllers),
        plant=named[model.plant.name], prefix=model.prefix + prefix,
        loops=tuple(dataclasses.replace(L, name=prefix + L.name, plant=named[L.plant.name],
                                        controller=named[L.controller.name]) for L in model.loops))


def config_digest(cfg: Config) -> str:
    return hashlib.sha256(json.dumps(cfg.values, sort_keys=True).encode()).hexdigest()


# The common files every controller includes (their banner is the controllers').
CONTROLLER_COMMON = ("marc_real.h",)


def controller_digest(cfg: Config) -> str:
    """The digest of what a controller's C is generated from: every section but [rig]
    (the simulated rig's own values, which no controller reads)."""
    return hashlib.sha256(json.dumps({k: v for k, v in cfg.values.items() if k != "rig"},
                                     sort_keys=True).encode()).hexdigest()


def identity(cfg: Config) -> dict:
    """NAME_VERSION and NAME_CONFIG_DIGEST of the headers: the generator's version as
    major * 10000 + minor * 100 + patch, the digest of what the controllers are generated
    from (controller_digest: the firmware's configuration, not the simulated rig's) as
    its first 32 bits."""
    major, minor, patch = (int(v) for v in __version__.split(".")[:3])
    return dict(version_number=f"{major * 10000 + minor * 100 + patch}U", version_text=__version__,
                config_digest32=f"0x{controller_digest(cfg)[:8]}U")


def banner(cfg: Config, precision: str, controller: bool = False) -> str:
    """The generated files' head; a controller's names the digest of the configuration
    without [rig] (so a rig-only change leaves its files byte for byte as they were)."""
    source = "packaged default" if cfg.source == "defaults" else f"'{Path(cfg.source).name}'"
    digest = ("sha256 " + controller_digest(cfg)[:16] + " without [rig]") if controller else \
        ("sha256 " + config_digest(cfg)[:16])
    return ("/* Generated by marc-codegen " + __version__ + " (CasADi " + ca.__version__ + ") with `"
            + COMMAND + "` from the " + source + " configuration\n"
            " * (" + digest + ", " + precision + " precision).\n"
            " * Do not edit: regenerate with `" + COMMAND + " --out DIR`. */")


@dataclass
class _Fn:
    prologue: list[str] = field(default_factory=list)
    lines: list[str] = field(default_factory=list)
    prepare: list[str] = field(default_factory=list)   # fills the derived parameters
    derived: list[str] = field(default_factory=list)   # their field names in p->d


DERIVED = "p->d."


def _emit_fn(f: ca.Function, groups: list[tuple[str, tuple]], outputs: list[tuple[str, object]],
             precision: str, hoist_first: int = 0, held_from: int | None = None,
             state_type: str = "") -> _Fn:
    """Emit f whose inputs are the concatenation of `groups` (C pointer, field names).
    hoist_first: the first inputs (the parameters) whose terms go to NAME_prepare.
    held_from: outputs from this index on are the next state, computed and stored
    only on a sample without fault (`bad == 0U`, the guarded step's mask), into a
    local `xn` of type state_type declared in that block.  The fields are Signals:
    an integer one (a fault word or flag, Signal.ctype) is read as marc_real_t and
    stored with a cast, at the struct boundary; the maths between is real."""
    inputs = [f"((marc_real_t){ptr}->{s.name})" if s.is_int else f"{ptr}->{s.name}"
              for ptr, sigs in groups for s in sigs]
    casts = {i: s.ctype for i, (_, s) in enumerate(outputs) if s.is_int}
    outputs = [lv for lv, _ in outputs]
    held = {} if held_from is None else dict(
        guard="bad == 0U", guarded=range(held_from, len(outputs)),
        guard_head=[f"{state_type} xn;"], guard_tail=["*x = xn;"])
    e = emit_c.emit(f, inputs, outputs, precision, real="marc_real_t",
                    hoist=range(hoist_first), derived=DERIVED + "d", casts=casts, **held)
    fn = _Fn(lines=e.lines,
             prepare=e.prepare, derived=[d[len(DERIVED):] for d in e.derived])
    # Silence nothing: a struct argument the maths does not read is cast to void.
    offset = 0
    for ptr, names in groups:
        if not any(offset <= i < offset + len(names) for i in e.used_inputs):
            fn.prologue.insert(0, f"(void){ptr};")
        offset += len(names)
    return fn


def block_functions(b: Block, precision: str, split: bool) -> dict[str, _Fn]:
    P, X, U, Y = b.params, b.state, b.inputs, b.outputs

    def to(ptr, sigs):
        return [(f"{ptr}{s.name}", s) for s in sigs]
    fns = {"reset": _emit_fn(b.reset, [("p", P)], to("x->", X), precision)}
    if split:
        # the step is output then update (block.c.jinja): each printed once.  The same
        # expressions as b.step, so the same values; the verification compares them.
        fns["output"] = _emit_fn(b.output, [("p", P), ("x", X), ("u", U)], to("y->", Y), precision)
        fns["update"] = _emit_fn(b.update, [("p", P), ("x", X), ("u", U)], to("xn.", X), precision)
        fns["prepare"] = _Fn()                     # nothing derived: the rig's terms stay in place
    else:
        # parameter-only terms of a controller's step are computed by NAME_prepare
        fns["step"] = fns["prepare"] = _emit_fn(
            b.printed_step, [("p", P), ("x", X), ("u", U)], to("y->", Y) + to("xn.", X), precision,
            hoist_first=len(P), held_from=len(Y) if b.guarded else None, state_type=f"{b.name}_state_t")
    return fns


def _loop_context(model: Model, zero: str) -> list[dict]:
    return [dict(name=L.name, doc=L.doc, exo=L.exo, plant=L.plant.name,
                 controller=L.controller.name, lines=L.c_lines(zero)) for L in model.loops]


# The generated code's own namespace (marc_real.h, marc_real_t, the CMake project,
# the library of the simulated rig): the project's name, not a controller's.
LIBRARY = "marc"


def example_controller(model: Model) -> Block:
    """The controller example_main.c runs: the first force loop alone whose law
    identifies the rig (the whole API in use: estimates, fault word), else the
    first force loop alone, else the first controller."""
    specs = [(c, c.spec) for c in model.controllers if c.spec is not None]
    for pick in (lambda s: not s.full and s.law.identifies, lambda s: not s.full):
        for c, s in specs:
            if pick(s):
                return c
    return model.controllers[0]


def render_files(model: Model, backend: CBackend = CBackend()) -> dict[str, str]:
    """All generated files as {relative name: text}; pure, writes nothing (the
    configuration was checked when build_model made the model)."""
    prec = backend.precision
    head = banner(model.config, prec)
    head_ctrl = banner(model.config, prec, controller=True)
    files: dict[str, str] = {}
    for b in model.blocks:
        split = b is model.plant
        ctx = dict(banner=head if split else head_ctrl, b=b, n=b.name, split=split,
                   fns=block_functions(b, prec, split),
                   literals={s.name: f"{int(s.default)}U" if s.is_int else emit_c.literal(s.default, prec)
                             for s in b.params},
                   zero=emit_c.literal(0.0, prec), seal="0x4D415243U",
                   rule_rhs=[f"p->{r.rhs}" if isinstance(r.rhs, str) else emit_c.literal(r.rhs, prec)
                             for r in b.rules],
                   fault_literals={o: emit_c.literal(v, prec) for o, v in b.fault_values},
                   param_fault_literal=emit_c.literal(float(b.param_fault_bit), prec),
                   **identity(model.config))
        for template, pattern in backend.block_files:
            files[pattern.format(name=b.name)] = render(template, **ctx)
    zero = emit_c.literal(0.0, prec)
    loop_ctx = _loop_context(model, zero)
    includes = [f"{b.name}.h" for b in model.blocks]
    names = [c.name for c in model.controllers]
    example = example_controller(model)
    target = dict(banner_plain="\n# ".join(line.strip(" /*") for line in head.splitlines()),
                  precision=prec, lib=model.prefix + LIBRARY, prefix=model.prefix, zero=zero, c=example,
                  command="i_sv" if "i_sv" in example.names("outputs") else "x_sp",
                  ctrl_sources=[f"{n}.c" for n in names],
                  ctrl_libraries=[(n, f"{n}.c") for n in names], ctrl_targets=names,
                  example_target=example.name,
                  sim_sources=sorted({f"{model.plant.name}.c", "sim.c"}),
                  config_sections=toml_sections(model.config), **identity(model.config),
                  **toolchain.template_context())
    own = dict(model.templates)
    for template, name in backend.common_files:
        # the controllers' shared header depends on the precision only: the controllers' banner
        files[name] = render(own.get(name, template), banner=head_ctrl if name in CONTROLLER_COMMON else head,
                             ctype=backend.ctype, loops=loop_ctx, includes=includes, **target)
    files.update(a2l.files(model, prec, head_ctrl))   # NAME.a2l per controller (codegen/a2l.py)
    return files


def cdef(model: Model, backend: CBackend = CBackend()) -> str:
    """Declarations for cffi, rendered from the same templates as the headers."""
    parts = [f"typedef {backend.ctype} marc_real_t;"]
    for b in model.blocks:
        parts.append(render("block_decls.h.jinja", b=b, n=b.name, split=b is model.plant, cffi=True))
    parts.append(render("sim_decls.h.jinja", loops=_loop_context(model, "0.0")))
    return "\n".join(parts)


def write_atomic(files: dict[str, str], out: Path) -> list[Path]:
    """Publish files as the folder `out`, replacing it in one step, or leave it as it
    was (codegen.publish: lock, stage, swap).  No compilation or verification here;
    `marc-codegen build` does those inside the transaction before it commits."""
    with publish.Staging(out) as st:
        st.write(files)
        st.commit()
    return [Path(out) / n for n in sorted(files)]


def generate(cfg: Config, out: Path, backend: CBackend = CBackend()) -> list[Path]:
    model = with_prefix(build_model(cfg), cfg["codegen"]["prefix"])
    files = render_files(model, backend)   # everything that can fail, before writing
    return write_atomic(files, out)
