"""A2L: every controller's NAME.a2l, checked by a2ltool --check --strict, filled from the
ELF of a host build and of a Cortex-M4F float build by `marc-codegen a2l`, parsed back with
pya2ldb: each address is the ELF's (symbol + member offset, read here with pyelftools),
each limit and unit the configuration's.  Bad input: one line, exit 2, nothing written."""
from __future__ import annotations

import math
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from codegen import a2l, cli, config, generate, systems
from conftest import need

pytest.importorskip("elftools")
pytest.importorskip("pya2l")


@pytest.fixture(scope="module")
def folders(model, tmp_path_factory):
    """The double and float outputs as `marc-codegen build` publishes them (with manifest)."""
    root = tmp_path_factory.mktemp("a2l")
    out = {}
    for prec in ("double", "float"):
        files = generate.render_files(model, generate.CBackend(prec))
        generate.write_atomic(files, root / f"gen_{prec}")
        out[prec] = (root / f"gen_{prec}", files)
    return out


@pytest.fixture(scope="module")
def elves(folders):
    """example_main built by the generated Makefile: host (double), Cortex-M4F (float)."""
    need("make", "cc")
    gen_d, _ = folders["double"]
    subprocess.run(["make", "-s", "-C", str(gen_d), "example"], check=True, capture_output=True)
    out = {"host": gen_d.parent / "gen_double-build" / "host" / "example_main"}
    if shutil.which("arm-none-eabi-gcc"):
        gen_f, _ = folders["float"]
        subprocess.run(["make", "-s", "-C", str(gen_f), "TARGET=cortex-m4f", "example"], check=True,
                       capture_output=True)
        out["m4f"] = gen_f.parent / "gen_float-build" / "cortex-m4f" / "example_main.elf"
    return out


def _a2ltool_check(path: Path) -> None:
    r = subprocess.run([a2l.a2ltool(), str(path), "--check", "--strict"], capture_output=True, text=True)
    assert r.returncode == 0 and "No problems found" in r.stdout, r.stdout + r.stderr


def test_every_controller_has_an_a2l_that_a2ltool_accepts_strictly(folders, model):
    for prec in ("double", "float"):
        gen, files = folders[prec]
        for c in model.controllers:
            assert f"{c.name}.a2l" in files, (prec, c.name)
            _a2ltool_check(gen / f"{c.name}.a2l")


def test_a_broken_a2l_is_caught_by_the_checker(folders, tmp_path):
    """The checker can fail: a reference to an undefined COMPU_METHOD."""
    gen, files = folders["double"]
    bad = tmp_path / "bad.a2l"
    bad.write_text(files["marc.a2l"].replace(" CM_N ", " CM_nowhere ", 1))
    r = subprocess.run([a2l.a2ltool(), str(bad), "--check", "--strict"], capture_output=True, text=True)
    assert r.returncode != 0 or "No problems found" not in r.stdout


def _elf_addresses(elf: Path) -> dict[str, int]:
    """{variable.member[.member]: address} from the ELF, independently of a2l.py: the
    symbol table's value of each variable plus DWARF's member offsets, nested structs
    followed."""
    from elftools.elf.elffile import ELFFile

    def strip(t):
        while t.tag in ("DW_TAG_typedef", "DW_TAG_const_type", "DW_TAG_volatile_type"):
            t = t.get_DIE_from_attribute("DW_AT_type")
        return t

    def walk(t, prefix, base, out):
        t = strip(t)
        if t.tag != "DW_TAG_structure_type":
            return
        for m in t.iter_children():
            name = f"{prefix}.{m.attributes['DW_AT_name'].value.decode()}"
            addr = base + m.attributes["DW_AT_data_member_location"].value
            out[name] = addr
            walk(m.get_DIE_from_attribute("DW_AT_type"), name, addr, out)

    with elf.open("rb") as fh:
        ef = ELFFile(fh)
        syms = {s.name: s["st_value"] for s in ef.get_section_by_name(".symtab").iter_symbols()
                if s["st_info"]["type"] == "STT_OBJECT"}
        out = {}
        for cu in ef.get_dwarf_info().iter_CUs():
            for die in cu.get_top_DIE().iter_children():
                if die.tag != "DW_TAG_variable" or "DW_AT_location" not in die.attributes:
                    continue
                spec = die.get_DIE_from_attribute("DW_AT_specification") \
                    if "DW_AT_specification" in die.attributes else die
                name = spec.attributes["DW_AT_name"].value.decode()
                if name in syms:
                    walk(spec.get_DIE_from_attribute("DW_AT_type"), name, syms[name], out)
    return out


def _parse(path: Path):
    import pya2l
    from pya2l import model as m
    s = pya2l.import_a2l(str(path), in_memory=True, progress_bar=False, loglevel="ERROR")
    chars = {c.name: c for c in s.query(m.Characteristic).all()}
    meas = {x.name: x for x in s.query(m.Measurement).all()}
    cms = {c.name: c for c in s.query(m.CompuMethod).all()}
    layouts = {r.name: r.fnc_values.datatype for r in s.query(m.RecordLayout).all()}
    return chars, meas, cms, layouts


def _header_units(header: str, type_name: str) -> dict[str, str]:
    """{field: unit} from the C header's struct, as its comments print them."""
    body = re.search(r"typedef struct \{\n([^{}]*?)\n\} " + type_name + ";", header).group(1)
    return {m.group(1): m.group(2) for m in re.finditer(r"\b(\w+); /\* \[(.*?)\]", body)}


@pytest.mark.parametrize("build", ["host", "m4f"])
def test_addresses_limits_and_units_from_the_elf_parsed_back(build, folders, elves, model, cfg, tmp_path, capsys):
    if build not in elves:
        pytest.skip("arm-none-eabi-gcc not installed")
    prec = "double" if build == "host" else "float"
    gen, files = folders[prec]
    elf = elves[build]
    out = tmp_path / "cal"
    assert cli.main(["a2l", "--elf", str(elf), "--from", str(gen), "--out", str(out)]) == 0
    assert "wrote" in capsys.readouterr().out
    # the example defines the marc controller's instances only: marc.a2l, nothing else
    assert sorted(p.name for p in out.iterdir()) == ["marc.a2l"]
    filled = out / "marc.a2l"
    _a2ltool_check(filled)
    text = filled.read_text()
    assert text.startswith("/* Generated by `marc-codegen a2l --elf")
    chars, meas, cms, layouts = _parse(filled)
    addr = _elf_addresses(elf)
    b = model.block("marc")
    assert sorted(chars) == sorted(f"marc_cal.working.{s.name}" for s in b.params)   # no d, no seal
    assert sorted(meas) == sorted(f"marc_{g}.{s.name}" for g in ("state", "inputs", "outputs")
                                  for s in getattr(b, g))
    real = "FLOAT64_IEEE" if prec == "double" else "FLOAT32_IEEE"
    ints = {f"marc_cal.working.{n}" for n in b.int_fields("params")} | {
        f"marc_{g}.{n}" for g in ("state", "inputs", "outputs") for n in b.int_fields(g)}
    assert {"marc_outputs.fault", "marc_cal.working.adapt"} <= ints   # fault words and flags: uint32_t
    for name, c in chars.items():
        assert c.address == addr[name] != 0, name
        assert layouts[c.deposit] == ("ULONG" if name in ints else real), name
    for name, x in meas.items():
        assert x.ecu_address.address == addr[name] != 0, name
        assert x.datatype == ("ULONG" if name in ints else real), name
    # units: the C header's for every object, the configuration's for every configured key
    header = files["marc.h"]
    for group, objs in (("params", chars), ("state", meas), ("inputs", meas), ("outputs", meas)):
        units = _header_units(header, f"marc_{group}_t")
        for f, unit in units.items():
            o = objs[f"marc_{'cal.working' if group == 'params' else group}.{f}"]
            assert o.phys_unit.unit == unit and cms[o.conversion].unit == unit, (group, f)
    for s in b.params:
        key = a2l.config_key(cfg, b, s.name)
        if key is not None and not isinstance(cfg.get(key), bool):
            sec, k = key.split(".")
            assert chars[f"marc_cal.working.{s.name}"].phys_unit.unit == cfg.units[sec][k], key
    # limits: the configuration's rules (test below); here, as the parse gives them back
    for s in b.params:
        c = chars[f"marc_cal.working.{s.name}"]
        key = a2l.config_key(cfg, b, s.name)
        lo, hi, _ = a2l.rule_interval(key, cfg)
        assert (c.lowerLimit, c.upperLimit) == (lo, hi), s.name
    # the same ELF, the same file
    again = tmp_path / "again"
    assert cli.main(["a2l", "--elf", str(elf), "--from", str(gen), "--out", str(again)]) == 0
    assert (again / "marc.a2l").read_text() == text


def test_every_parameter_maps_to_the_configuration_key_that_sets_it(cfg):
    """config_key names the key whose value the parameter takes: changing that key (within
    its rules) changes that parameter's configured value and no other."""
    for system in ("marc", "arc", "pd", "lqg_marc", "lq_pd"):
        base = systems.controller_block(cfg, system)
        for s in base.params:
            key = a2l.config_key(cfg, base, s.name)
            if key is None:
                assert re.fullmatch(r"K\d|Phi\d\d|GF\d|Ld\d\d", s.name), (system, s.name)
                continue
            sec, k = key.split(".")
            v = cfg.get(key)
            if isinstance(v, bool):
                new = not v
            elif k == "theta_hat0":
                new = (cfg[sec]["theta_1m"] + cfg[sec]["theta_1M"]) / 2
            else:
                new = v * 1.01 if v else 1e-3
            c2 = config.load(overrides={sec: {k: new}})
            changed = systems.controller_block(c2, system)
            diff = [a.name for a, b in zip(base.params, changed.params) if a.default != b.default
                    and a2l.config_key(cfg, base, a.name) is not None]   # the design's follow T
            if k in ("theta_1m", "theta_1M") and cfg[sec]["Pi_1"] == 0:
                diff.remove("Pi_1")        # Pi_1 = 0 means theta_1M - theta_1m
            assert diff == [s.name], (system, s.name, key, diff)


def _refused(dotted: str, value: float) -> str | None:
    sec, k = dotted.split(".")
    try:
        config.load(overrides={sec: {k: value}})
        return None
    except config.ConfigError as exc:
        return str(exc)


def test_limits_are_the_configurations_rules(cfg, model):
    """Each CHARACTERISTIC's [lower, upper] are the configuration's own bounds: just
    outside is refused by config.load naming the key; the bound itself only by a rule
    that relates two keys (which A2L cannot express; NAME_check_params keeps it)."""
    seen = set()
    for b in model.controllers:
        for s in b.params:
            key = a2l.config_key(cfg, b, s.name)
            if key is None or key in seen:
                continue
            seen.add(key)
            lo, hi, _ = a2l.rule_interval(key, cfg)
            if isinstance(cfg.get(key), bool):
                assert (lo, hi) == (0.0, 1.0)
                continue
            for bound, outside in ((lo, math.nextafter(lo, -math.inf)), (hi, math.nextafter(hi, math.inf))):
                err = _refused(key, outside)
                assert err is not None and err.startswith(key + ":"), (key, outside, err)
                err = _refused(key, bound)
                assert err is None or not err.startswith(key + ": must be >") and (
                    "must be <" in err or "must lie in [" in err and "," in err.split("[")[1]
                    and not err.startswith(key + ": must lie within")), (key, bound, err)
    assert {"sample.T", "marc.c1", "actuator.k_p", "limits.F_max", "mainloop.kp"} <= seen


# --- bad input --------------------------------------------------------------------

def _bad(args, capsys, out: Path, *needles):
    assert cli.main(["a2l", *args, "--out", str(out)]) == cli.EXIT_BAD_INPUT
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and len(err) <= 300 and err.startswith("marc-codegen: error: "), err
    for n in needles:
        assert n in err, (n, err)
    assert not out.exists(), "nothing written"
    return err


def test_bad_elves_are_one_line_exit_2_nothing_written(folders, elves, tmp_path, capsys):
    gen_d, _ = folders["double"]
    out = tmp_path / "cal"
    host = elves["host"]
    _bad(["--elf", str(tmp_path / "none.elf"), "--from", str(gen_d)], capsys, out, "none.elf", "no such file")
    stripped = tmp_path / "stripped.elf"
    subprocess.run(["strip", "-o", str(stripped), str(host)], check=True)
    _bad(["--elf", str(stripped), "--from", str(gen_d)], capsys, out, "stripped.elf", "no DWARF")
    junk = tmp_path / "junk.elf"
    junk.write_bytes(b"\x7fELF" + b"\0" * 20)
    _bad(["--elf", str(junk), "--from", str(gen_d)], capsys, out, "junk.elf", "not a readable ELF")
    # symbol not found: a controller the ELF has no instance of, or an ELF with none at all
    _bad(["--elf", str(host), "--from", str(gen_d), "--controller", "arc"], capsys, out,
         "symbol arc_cal not found")
    src = tmp_path / "other.c"
    src.write_text("int main(void) { return 0; }\n")
    other = tmp_path / "other.elf"
    subprocess.run(["cc", "-g", "-o", str(other), str(src)], check=True)
    _bad(["--elf", str(other), "--from", str(gen_d)], capsys, out, "other.elf", "symbol not found")
    # an ELF of another build: the same names with other members, or the other precision
    src.write_text("typedef struct { double c1; double T; } marc_params_t;\n"
                   "typedef struct { marc_params_t working; } marc_cal_t;\nmarc_cal_t marc_cal;\n"
                   "int main(void) { return (int)marc_cal.working.c1; }\n")
    subprocess.run(["cc", "-g", "-o", str(other), str(src)], check=True)
    _bad(["--elf", str(other), "--from", str(gen_d)], capsys, out, "other.elf", "another build")
    if "m4f" in elves:
        _bad(["--elf", str(elves["m4f"]), "--from", str(gen_d)], capsys, out, "example_main.elf",
             "another build", "4 bytes in the ELF, 8")
    gen_f, _ = folders["float"]
    _bad(["--elf", str(host), "--from", str(gen_f)], capsys, out, "another build", "8 bytes in the ELF, 4")


def test_bad_folders_are_one_line_exit_2_nothing_written(folders, elves, tmp_path, capsys):
    gen_d, files = folders["double"]
    out = tmp_path / "cal"
    host = str(elves["host"])
    _bad(["--elf", host, "--from", str(tmp_path / "nowhere")], capsys, out, "nowhere")
    _bad(["--elf", host, "--from", str(gen_d), "--controller", "pid"], capsys, out, "'pid'")
    edited = tmp_path / "edited"
    generate.write_atomic(files, edited)
    (edited / "marc.a2l").write_text(files["marc.a2l"].replace("0.015", "0.0"))
    _bad(["--elf", host, "--from", str(edited)], capsys, out, "marc.a2l", "differs from MANIFEST.json")
    assert cli.main(["a2l", "--elf", host, "--from", str(gen_d), "--out", str(gen_d)]) == 2
    assert "--out" in capsys.readouterr().err
