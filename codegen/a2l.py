"""ASAP2 (A2L) calibration descriptions of the generated controllers.

Build time: every output folder gets NAME.a2l per controller (render_files), one
PROJECT with one MODULE: a CHARACTERISTIC for each calibratable field of
NAME_params_t (never the derived terms `d` nor their seal), with its unit, its
limits from the configuration's rules (a2l.rule_interval), its description and
the record layout of the precision built; a MEASUREMENT for each field of the
state, the inputs and the outputs.  The objects are the application's instances
(INSTANCES: NAME_cal.working, NAME_state, NAME_inputs, NAME_outputs), which the
generated example_main.c defines; their addresses are 0 until

    marc-codegen a2l --elf FIRMWARE.elf --out DIR [--from GENERATED] [--controller NAME]

fills them from the ELF the user built (elfcheck: the ELF is read with
pyelftools, its DWARF must describe each instance with the members and sizes
of this build; then a2ltool --update ADDRESSES --update-mode STRICT writes the
addresses, a2ltool being the maintained tool that resolves `var.member` through
DWARF and re-checks each object's data type against the ELF).
"""
from __future__ import annotations

import re
import subprocess
import tempfile
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import config as config_mod
from .block import Block, Signal
from .render import render

# The application's instances the A2L names, by struct group of the block.
# params: the working page of the calibration pages (NAME_cal_t, docs/embedded.md), the
# page a calibration tool writes; the step reads a prepared copy of it.
INSTANCES = (("params", "cal.working"), ("state", "state"), ("inputs", "inputs"), ("outputs", "outputs"))
# Configuration sections a controller parameter can come from, searched in order
# after the law's own section (the block's parameters are named after their keys).
SECTIONS = ("actuator", "limits", "sample", "mainloop")
DATATYPE = {"double": "FLOAT64_IEEE", "float": "FLOAT32_IEEE"}
# The integer fields (fault words and flags, Signal.ctype) by their C type.
INT_DATATYPE = {"uint32_t": "ULONG"}
INT_MAX = {"ULONG": 2 ** 32 - 1}
TYPE_MAX = {"double": float(np.finfo(np.float64).max), "float": float(np.finfo(np.float32).max)}


class A2LError(ValueError):
    """Bad input to the a2l step (an ELF, a folder, a controller); one line, exit 2."""


def instance(block: str, group: str) -> str:
    """The application's object of `group` ("params", "state", "inputs", "outputs"): a
    variable, or a member path in one (NAME_cal.working)."""
    return f"{block}_{dict(INSTANCES)[group]}"


def config_key(cfg: config_mod.Config, b: Block, name: str) -> str | None:
    """The configuration key ("section.key") a parameter of a controller takes its
    value from, None for one computed from others (the main-loop gains, the sampled
    observer).  The block's parameters are named after their keys, in the law's
    section (ForceLaw.section) or in one of SECTIONS."""
    law = getattr(b.spec, "law", None)
    own = getattr(law, "section", None)
    for s in ((own,) if own in cfg.values else ()) + SECTIONS:
        if name in cfg[s]:
            return f"{s}.{name}"
    return None


@lru_cache(maxsize=8)
def _rules(laws: tuple) -> tuple[dict, dict, dict]:
    """(defaults table, positive keys, non-negative keys) of the configuration with laws."""
    positive, non_negative = config_mod._rule_sets(laws)
    return config_mod._schema(laws)[1], positive, non_negative


def rule_interval(dotted: str, cfg: config_mod.Config | None = None) -> tuple[float, float, str]:
    """[lo, hi] the configuration's rules (config.py, and each force law's) allow a key,
    and the rule in words.

    The scalar rules only: RANGES, > 0 and >= 0, the factor MAX_FACTOR from the
    paper's value for the positive keys, MAX_ABS for every number.  The rules that
    relate two keys (theta_1m < theta_1M, theta_hat0 within them, dp_min < P_s) have
    no A2L form: NAME_check_params and the configuration check keep them."""
    section, key = dotted.split(".")
    laws = tuple((cfg.laws if cfg is not None else None) or config_mod.packaged_laws())
    defaults, positive, non_negative = _rules(laws)
    default = defaults[section][key]   # the paper's value: the factor's base
    if isinstance(default, bool):
        return 0.0, 1.0, "flag: 0 or 1"
    if dotted in config_mod.RANGES:
        lo, hi = config_mod.RANGES[dotted]
        return float(lo), float(hi), f"{dotted} in [{lo:g}, {hi:g}]"
    if key in positive.get(section, ()):
        if not default:
            raise ValueError(f"{dotted}: a positive key with a zero default has no closed lower limit")
        f = config_mod.MAX_FACTOR
        return (default / f, min(default * f, config_mod.MAX_ABS),
                f"> 0, within a factor {f:g} of the paper's {default:g}")
    if key in non_negative.get(section, ()):
        return 0.0, float(config_mod.MAX_ABS), f">= 0, at most {config_mod.MAX_ABS:g}"
    return -float(config_mod.MAX_ABS), float(config_mod.MAX_ABS), f"|value| <= {config_mod.MAX_ABS:g}"


def _ident(text: str) -> str:
    """An A2L identifier from a unit: letters, digits and underscores."""
    t = text.replace("/", "_per_").replace("^", "").replace("*", "_")
    t = re.sub(r"[^A-Za-z0-9]+", "_", t).strip("_")
    return {"": "none", "1": "one"}.get(t, t)


def _number(x: float) -> str:
    """A limit as A2L text that reads back as the same double."""
    return repr(float(x))


@dataclass(frozen=True)
class Item:
    name: str            # the object's symbol: INSTANCE.field
    doc: str
    unit: str
    conversion: str      # its COMPU_METHOD
    datatype: str
    lower: str
    upper: str


def _compu_methods(signals: list[Signal]) -> dict[str, str]:
    """{unit: COMPU_METHOD name}, one per unit, names unique and stable."""
    out: dict[str, str] = {}
    for unit in sorted({s.unit for s in signals}):
        base = "CM_" + _ident(unit)
        name, k = base, 2
        while name in out.values():
            name, k = f"{base}_{k}", k + 1
        out[unit] = name
    return out


def _doc(text: str) -> str:
    """A long identifier: one line, no double quotes."""
    return " ".join(text.replace('"', "'").replace("\\", "/").split())


def context(cfg: config_mod.Config, b: Block, precision: str) -> dict:
    """What block.a2l.jinja lays out for block b."""
    real = DATATYPE[precision]

    def dtype_of(s: Signal) -> str:
        return INT_DATATYPE[s.ctype] if s.is_int else real

    def full_range(s: Signal) -> tuple[float, float]:
        return (0, INT_MAX[dtype_of(s)]) if s.is_int else (-TYPE_MAX[precision], TYPE_MAX[precision])
    everything = list(b.params) + list(b.state) + list(b.inputs) + list(b.outputs)
    cms = _compu_methods(everything)
    chars = []
    for s in b.params:
        key = config_key(cfg, b, s.name)
        if key is None:
            lo, hi = full_range(s)
            rule = "computed by the design, no rule"
        else:
            lo, hi, rule = rule_interval(key, cfg)
        chars.append(Item(f"{instance(b.name, 'params')}.{s.name}",
                          _doc(f"{s.doc} [{s.unit}] ({key or 'derived'}: {rule})"), s.unit,
                          cms[s.unit], dtype_of(s), _number(lo), _number(hi)))
    meas = []
    for group in ("state", "inputs", "outputs"):
        for s in getattr(b, group):
            lo, hi = full_range(s)
            meas.append(Item(f"{instance(b.name, group)}.{s.name}", _doc(f"{s.doc} [{s.unit}]"),
                             s.unit, cms[s.unit], dtype_of(s), _number(lo), _number(hi)))
    groups = []
    for g, _ in INSTANCES:
        inst = instance(b.name, g)
        items = chars if g == "params" else meas
        groups.append((inst, f"{b.name}_{g}_t", "REF_CHARACTERISTIC" if g == "params" else "REF_MEASUREMENT",
                       [i.name for i in items if i.name.startswith(inst + ".")]))
    return dict(n=b.name, doc=_doc(b.doc), characteristics=chars, measurements=meas,
                compu_methods=sorted(cms.items(), key=lambda kv: kv[1]),
                # one record layout per datatype of a CHARACTERISTIC (RL_FLOAT64, RL_ULONG)
                layouts=[(layout_of(t), t) for t in sorted({c.datatype for c in chars})],
                layout_of=layout_of, groups=groups,
                format="%16.10" if precision == "double" else "%12.6")


def layout_of(datatype: str) -> str:
    """The RECORD_LAYOUT of a CHARACTERISTIC of this datatype."""
    return f"RL_{datatype.split('_')[0]}"


def files(model, precision: str, banner: str) -> dict[str, str]:
    """{NAME.a2l: text} for every controller of the model (addresses 0)."""
    from .generate import controller_digest
    from . import __version__
    head = dict(banner=banner, version=__version__, precision=precision,
                digest=controller_digest(model.config)[:16])
    return {f"{b.name}.a2l": render("block.a2l.jinja", **head, **context(model.config, b, precision))
            for b in model.controllers}


# --- the addresses, from the user's ELF ------------------------------------------

SIZES = {"FLOAT64_IEEE": 8, "FLOAT32_IEEE": 4, "ULONG": 4, "UBYTE": 1}
_OBJECT = re.compile(r"^\s*/begin (CHARACTERISTIC|MEASUREMENT) ([\w.]+)\.(\w+) .*? "
                     r"(?:VALUE 0x0 RL_(\w+?) |(FLOAT64_IEEE|FLOAT32_IEEE|ULONG|UBYTE) )", re.M)


@dataclass(frozen=True)
class Member:
    name: str
    size: int
    offset: int


def described(text: str) -> dict[str, list[tuple[str, str]]]:
    """{instance: [(field, datatype), ...]} in the order an A2L of ours lists them."""
    out: dict[str, list[tuple[str, str]]] = {}
    for m in _OBJECT.finditer(text):
        _, inst, fld, layout, dtype = m.groups()
        dtype = dtype or {"FLOAT64": "FLOAT64_IEEE", "FLOAT32": "FLOAT32_IEEE"}.get(layout, layout)
        out.setdefault(inst, []).append((fld, dtype))
    return out


def _elf_error(elf: Path, why: str) -> A2LError:
    return A2LError(f"--elf: {elf}: {why}")


def read_elf(elf: Path, wanted: set[str]) -> dict[str, tuple[str, list[Member]]]:
    """{path: (its struct type's name, members)} for the wanted paths ("var" or
    "var.member") whose global variable the ELF's DWARF defines (with a location, i.e.
    storage in this program)."""
    try:
        from elftools.common.exceptions import ELFError, DWARFError
        from elftools.elf.elffile import ELFFile
    except ImportError:
        raise A2LError("a2l: needs pyelftools and a2ltool: pip install 'marc-codegen[a2l]'") from None
    elf = Path(elf)
    if elf.is_dir():
        raise _elf_error(elf, "is a folder, not an ELF file")
    try:
        fh = elf.open("rb")
    except FileNotFoundError:
        raise _elf_error(elf, "no such file") from None
    except OSError as exc:
        raise _elf_error(elf, f"cannot read it ({exc.strerror or exc})") from None
    tops = {w.split(".")[0]: w for w in wanted}
    with fh:
        try:
            ef = ELFFile(fh)
            if ef.get_section_by_name(".debug_info") is None:
                raise _elf_error(elf, "no DWARF debug information (.debug_info): a stripped ELF? Give "
                                      "the unstripped one, built with -g (the generated Makefile does)")
            found: dict[str, tuple[str, list[Member]]] = {}
            dwarf = ef.get_dwarf_info()
            for cu in dwarf.iter_CUs():
                for die in cu.get_top_DIE().iter_children():
                    if die.tag != "DW_TAG_variable" or "DW_AT_location" not in die.attributes:
                        continue
                    decl = (die.get_DIE_from_attribute("DW_AT_specification")
                            if "DW_AT_specification" in die.attributes else die)
                    name = _name(decl)
                    for path in [w for w in wanted if w.split(".")[0] == name and w not in found]:
                        typed = decl if "DW_AT_type" in decl.attributes else die
                        found[path] = _struct(typed.get_DIE_from_attribute("DW_AT_type"), path.split(".")[1:])
        except A2LError:
            raise
        except (ELFError, DWARFError, ValueError, KeyError, IndexError, EOFError) as exc:
            raise _elf_error(elf, f"not a readable ELF file ({_short(exc)})") from None
    del tops
    return found


def _short(exc: Exception) -> str:
    return " ".join(str(exc).split())[:120] or type(exc).__name__


def _name(die) -> str | None:
    a = die.attributes.get("DW_AT_name")
    return a.value.decode("utf-8", "replace") if a is not None else None


def _strip(die):
    """Through typedefs and qualifiers to the type itself; also the innermost name."""
    name = None
    while die is not None and die.tag in ("DW_TAG_typedef", "DW_TAG_const_type", "DW_TAG_volatile_type"):
        if die.tag == "DW_TAG_typedef" and name is None:
            name = _name(die)
        if "DW_AT_type" not in die.attributes:
            return None, name
        die = die.get_DIE_from_attribute("DW_AT_type")
    return die, name


def _struct(type_die, path: list[str]) -> tuple[str, list[Member]]:
    """(type name, members) of the struct a DWARF type is, after following the member
    names of `path` (["working"]: the struct of its member `working`)."""
    t, tname = _strip(type_die)
    for step in path:
        if t is None or t.tag != "DW_TAG_structure_type":
            return tname or "?", []
        m = next((m for m in t.iter_children() if m.tag == "DW_TAG_member" and _name(m) == step), None)
        if m is None:
            return tname or "?", []
        t, tname = _strip(m.get_DIE_from_attribute("DW_AT_type"))
    if t is None or t.tag != "DW_TAG_structure_type":
        return tname or "?", []
    members = []
    for m in t.iter_children():
        if m.tag != "DW_TAG_member":
            continue
        mt, _ = _strip(m.get_DIE_from_attribute("DW_AT_type"))
        size = mt.attributes["DW_AT_byte_size"].value if mt is not None and "DW_AT_byte_size" in mt.attributes else 0
        loc = m.attributes.get("DW_AT_data_member_location")
        members.append(Member(_name(m) or "?", int(size), int(loc.value) if loc is not None and
                              isinstance(loc.value, int) else -1))
    return tname or _name(t) or "?", members


def a2ltool() -> str:
    """The a2ltool executable (its PyPI package installs it beside the interpreter)."""
    from .extras import script
    exe = script("a2ltool")
    if exe is None:
        raise A2LError("a2l: a2ltool not found: pip install 'marc-codegen[a2l]'")
    return exe


def _check_layout(elf: Path, a2l_name: str, inst: str, want: list[tuple[str, str]], extra: tuple[str, ...],
                  got: tuple[str, list[Member]]) -> None:
    """The ELF's struct of `inst` is the one this A2L describes: the same members in the
    same order (plus the derived terms `extra`), each of the described size."""
    tname, members = got
    names = [m.name for m in members]
    expect = [f for f, _ in want] + list(extra)
    if names != expect:
        diff = next((i for i, (a, b) in enumerate(zip(names, expect)) if a != b), min(len(names), len(expect)))
        have = names[diff] if diff < len(names) else "(end)"
        need = expect[diff] if diff < len(expect) else "(end)"
        raise _elf_error(elf, f"{inst} ({tname}) has member {diff + 1} {have!r} where {a2l_name} describes "
                              f"{need!r}: an ELF of another build (configuration, version or prefix)")
    for (f, dtype), m in zip(want, members):
        if m.size != SIZES[dtype]:
            raise _elf_error(elf, f"{inst}.{f} is {m.size} bytes in the ELF, {SIZES[dtype]} ({dtype}) in "
                                  f"{a2l_name}: an ELF of another build (the other precision?)")


_A2LTOOL_ERROR = re.compile(r"Error updating (\w+) ([\w.\[\]]+) on line \d+: (.*)")


def _a2ltool_message(elf: Path, text: str) -> str:
    for line in text.splitlines():
        m = _A2LTOOL_ERROR.search(line)
        if m:
            kind, name, why = m.groups()
            if "does not exist" in why or "There is no member" in why:
                return f"--elf: {elf}: symbol {name.rsplit('.', 1)[0]} not found ({kind} {name})"
            if "data type has changed" in why:
                return f"--elf: {elf}: {name} has another data type in the ELF: an ELF of another build"
            return f"--elf: {elf}: {name}: {why} (a2ltool)"
    first = next((ln.strip() for ln in text.splitlines() if ln.strip()), "no message")
    return f"--elf: {elf}: a2ltool: {first}"


def fill(src: Path, elf: Path, out: Path, controllers: list[str] | None = None) -> list[Path]:
    """Write out/NAME.a2l, the A2L of src/ (a generated folder, checked against its
    manifest) with every address taken from `elf`, for each controller given, or for
    every controller of src/ whose instances the ELF defines.  Nothing is written
    unless every file was made."""
    from . import ondisk, publish
    src, out, elf = Path(src), Path(out), Path(elf)
    if out.resolve() == src.resolve():
        raise A2LError(f"--out: {out} is the generated folder --from (its files are checked against "
                       f"{publish.MANIFEST}); give another folder")
    if out.exists() and not out.is_dir():
        raise A2LError(f"--out: {out} exists and is not a folder")
    try:
        disk = ondisk.check_hashes(src)
    except config_mod.ConfigError as exc:
        raise A2LError(str(exc).replace("--out:", "--from:", 1)) from None
    if disk.problems:
        raise A2LError(f"--from: {disk.problems[0]}")
    texts = {n[:-4]: t for n, t in disk.files.items() if n.endswith(".a2l")}
    if not texts:
        raise A2LError(f"--from: {src}: no NAME.a2l in it (built by an older marc-codegen?); run "
                       "`marc-codegen build` again")
    if controllers:
        unknown = [c for c in controllers if c not in texts]
        if unknown:
            raise A2LError(f"--controller: {unknown[0]!r}: no {unknown[0]}.a2l in {src} "
                           f"(known: {', '.join(sorted(texts))})")
    layouts = {c: described(t) for c, t in texts.items()}
    wanted = {inst for d in layouts.values() for inst in d}
    found = read_elf(elf, wanted)
    chosen = list(controllers) if controllers else [c for c in sorted(texts) if instance(c, "params") in found]
    if not chosen:
        raise _elf_error(elf, "symbol not found: it defines no instance of the controllers of "
                              f"{src} ({', '.join(instance(c, 'params') for c in sorted(texts)[:4])}, ...); "
                              "define them as example_main.c does")
    exe = a2ltool()
    made: dict[str, str] = {}
    with tempfile.TemporaryDirectory(prefix="marc-a2l-") as tmp:
        for c in chosen:
            a2l_name = f"{src}/{c}.a2l"
            for inst, want in layouts[c].items():
                if inst not in found:
                    raise _elf_error(elf, f"symbol {inst.split('.')[0]} not found (the {c} controller's "
                                          f"{inst[len(c) + 1:]}, which {c}.a2l names)")
                extra = ("d",) if inst == instance(c, "params") else ()
                _check_layout(elf, a2l_name, inst, want, extra, found[inst])
            i, o = Path(tmp) / f"{c}.a2l", Path(tmp) / f"{c}.out.a2l"
            i.write_text(texts[c], encoding="utf-8")
            r = subprocess.run([exe, str(i), "--elffile", str(elf.resolve()), "--update", "ADDRESSES",
                                "--update-mode", "STRICT", "--strict", "-o", str(o)],
                               capture_output=True, text=True, timeout=300)
            if r.returncode != 0 or not o.exists():
                raise A2LError(_a2ltool_message(elf, r.stdout + "\n" + r.stderr))
            made[c] = _stamp(o.read_text(encoding="utf-8"), elf, src, c)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for c, text in made.items():
        p = out / f"{c}.a2l"
        tmp_p = out / f".{c}.a2l.tmp"
        tmp_p.write_text(text, encoding="utf-8")
        tmp_p.replace(p)
        written.append(p)
    return written


def _stamp(text: str, elf: Path, src: Path, controller: str) -> str:
    """The filled file says what made it: a2ltool's own first line replaced by ours."""
    import hashlib
    lines = text.splitlines()
    tool = lines[0].strip("/* ") if lines and lines[0].startswith("/* a2ltool") else "a2ltool"
    digest = hashlib.sha256(elf.read_bytes()).hexdigest()[:16]
    head = (f"/* Generated by `marc-codegen a2l --elf {elf.name}` from {src.name}/{controller}.a2l: the "
            f"addresses of {elf.name} (sha256 {digest}), by {tool} from its DWARF. */")
    body = lines[1:] if lines and lines[0].startswith("/* a2ltool") else lines
    return "\n".join([head] + body) + "\n"


def add_arguments(p) -> None:
    p.add_argument("--elf", required=True, metavar="FIRMWARE.elf",
                   help="the firmware built from the generated C with -g (DWARF), defining the "
                        "instances NAME_cal, NAME_state, NAME_inputs, NAME_outputs as example_main.c does")
    p.add_argument("--out", required=True, metavar="DIR", help="folder for the NAME.a2l with addresses")
    p.add_argument("--from", dest="src", default="generated", metavar="GENERATED",
                   help="the generated folder the firmware was built from (default: generated)")
    p.add_argument("--controller", action="append", metavar="NAME",
                   help="a controller to describe (repeatable; default: every one whose instances the ELF defines)")


def command(args) -> int:
    written = fill(Path(args.src), Path(args.elf), Path(args.out), args.controller)
    for p in written:
        print(f"wrote {p} (addresses from {args.elf})")
    return 0
