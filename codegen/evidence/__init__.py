"""`marc-codegen evidence --out DIR`: the evidence report of a build, for a safety
reviewer, every number measured here by the command that writes it.

    DIR/evidence.md, DIR/evidence.html   the report (HTML: markdown-it of the same text)
    DIR/evidence.json                    every number of it
    DIR/eva_boxes.json                   the state boxes EVA showed invariant (reuse: --boxes)
    DIR/eva_NAME.c, eva_NAME_guards.c, eva_libm.h   the EVA harnesses and libm contracts, as analysed

Sections: the compilers and flags the results hold for; back-to-back C vs CasADi in
closed loop (double: bit-exact; float: within the stated bound); PIL in ULP;
statement and branch coverage of each step under the verification vectors
(coverage.py); the MISRA C:2012 findings per rule with their justification
(misra.py); Frama-C EVA on every step (codegen/eva.py); the trace from each equation
of the paper to its function, its C steps and its tests (trace.py).

--against FILE (a recorded evidence.json, e.g. docs/evidence/evidence.json) makes the
command exit 1 when a MISRA count per rule, an EVA alarm or an unproven EVA assertion
differs from the record, or a finding is not in .ci/misra_suppressions.txt: the
unchanged-check CI runs.
"""
from __future__ import annotations

import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from ..extras import script
from .. import __version__, config, eva, extension, generate, progress, publish, spec, toolchain
from ..render import render
from . import b2b, coverage, misra, trace

COMMAND = "marc-codegen evidence"


class EvidenceError(ValueError):
    """Bad input to the evidence command; one line, exit 2."""


def _tool(cmd: list[str]) -> str:
    exe = shutil.which(cmd[0])
    if exe is None:
        return "not installed"
    r = subprocess.run([exe, *cmd[1:]], capture_output=True, text=True)
    return (r.stdout or r.stderr).strip().splitlines()[0]


def toolchain_section() -> dict:
    return dict(
        host_cc=_tool(["cc", "--version"]), host_flags=toolchain.join(toolchain.HOST),
        strict_flags=toolchain.join(toolchain.STRICT),
        m4f_cc=_tool(["arm-none-eabi-gcc", "--version"]), m4f_flags=toolchain.join(toolchain.M4F),
        coverage_flags=" ".join(coverage.FLAGS), gcovr=_tool([script("gcovr") or "gcovr", "--version"]),
        cppcheck=misra.version() or "not installed", frama_c=eva.version() if shutil.which("frama-c") else "not installed",
        eva_options=" ".join(eva.OPTIONS), python=platform.python_version(), machine=platform.machine(),
        qemu=_tool(["qemu-system-arm", "--version"]))


def _gcovr() -> str:
    exe = script("gcovr")
    if exe is None:
        raise EvidenceError("evidence: gcovr not found: pip install 'marc-codegen[evidence]'")
    return exe


def _load_boxes(path: Path | None) -> dict:
    if path is None:
        return {}
    from ..userfile import read_text
    text = read_text(Path(path), "--boxes", "box file", 1 << 20, EvidenceError)
    try:
        data = json.loads(text)
        if not isinstance(data, dict):
            raise ValueError
        return data
    except ValueError:
        raise EvidenceError(f"--boxes: {path}: not a JSON object of boxes (write one with `{COMMAND}`)") from None


def _eva_record(r: eva.Result) -> dict:
    def f(x: eva.Finding) -> dict:
        return dict(where=x.where, text=x.text, source=x.source)
    return dict(controller=r.controller, precision=r.precision, rounds=r.rounds, seconds=round(r.seconds, 1),
                held_as_stated=r.held_as_stated, cases=r.cases, command=r.command, cut=r.cut,
                boxes={k: dict(lo=v.lo, hi=v.hi, kind=v.kind, why=v.why) for k, v in r.boxes.items()},
                alarms=[f(a) for a in r.alarms], unproven=[f(a) for a in r.unproven],
                guard_alarms=[f(a) for a in r.guard_alarms], guard_unproven=[f(a) for a in r.guard_unproven])


def run(out: Path, cfg: config.Config, controllers: list[str] | None = None, boxes: Path | None = None,
        pil_steps: int = 2000, say=progress.note, no_eva: list[str] | None = None) -> dict:
    """Measure everything and write the report into out/ (a transaction: out/ is replaced
    only when every section was measured)."""
    t0 = time.perf_counter()
    stated = _load_boxes(boxes)
    gcovr = _gcovr()
    model = generate.build_model(cfg)
    known = [c.name for c in model.controllers]
    for opt, names in (("--controller", controllers), ("--no-eva", no_eva)):
        for c in names or []:
            if c not in known:
                raise EvidenceError(f"{opt}: unknown controller {c!r} (known: {', '.join(known)})")
    chosen = model.only(*controllers) if controllers else model
    # steps EVA is not run on (by request: the report lists them, nothing is claimed for them)
    skipped = [c.name for c in chosen.controllers if c.name in (no_eva or [])]
    files = {p: generate.render_files(model, generate.CBackend(p)) for p in ("double", "float")}
    res: dict = dict(version=__version__, command=COMMAND, config=cfg.source,
                     config_sha256=generate.config_digest(cfg), controllers=[c.name for c in chosen.controllers])
    res["toolchain"] = toolchain_section()
    with tempfile.TemporaryDirectory(prefix="marc-evidence-") as tmp:
        work = Path(tmp)
        say("back-to-back: every closed loop, C against CasADi (double, float) ...")
        res["b2b"] = {p: b2b.closed_loop(chosen, p, files[p]) for p in ("double", "float")}
        say(f"processor in the loop: {len(chosen.controllers)} controllers on QEMU ...")
        res["pil"] = b2b.processor_in_the_loop(chosen, cfg, pil_steps)
        say("coverage of each step under the verification vectors (gcov, gcovr) ...")
        ext = extension.load(model, files=files["double"])
        res["coverage"] = [coverage.measure(ext, files["double"], c.name, work / "cov" / c.name, gcovr)
                           for c in chosen.controllers]
        say("MISRA C:2012 (cppcheck) over the double and float builds ...")
        for p in ("double", "float"):
            d = work / f"misra_{p}"
            d.mkdir()
            for n, t in files[p].items():
                if n.endswith((".c", ".h")):
                    (d / n).write_text(t, encoding="utf-8")
        with ThreadPoolExecutor(2) as ex:
            counts = dict(zip(("double", "float"), ex.map(misra.count, [work / "misra_double", work / "misra_float"])))
        res["misra"] = dict(rows=misra.table(counts, misra.justifications()), counts=counts,
                            files=sorted(n for n in files["double"] if n.endswith(".c")))
        res["eva"] = {"nan_probe": eva.nan_probe(work / "eva" / "probe"), "libm": eva.LIBM_SPEC, "runs": [],
                      "not_run": skipped}
        def analysed(c):
            say(f"Frama-C EVA: {c.name} (double) ...")
            derived = generate.block_functions(c, "double", False)["step"].derived
            return _eva_record(eva.analyse(files["double"], c, derived, "double", work / "eva" / c.name,
                                           say=say, stated=stated.get("double", {}).get(c.name)))
        # one frama-c per CPU, the controllers' runs independent (each its own folder)
        with ThreadPoolExecutor(max(1, min(len(os.sched_getaffinity(0)), 4))) as ex:
            res["eva"]["runs"] = list(ex.map(analysed, [c for c in chosen.controllers if c.name not in skipped]))
        say("trace: equations -> models/ -> C -> tests ...")
        res["trace"] = trace.rows(cfg)
        res["seconds"] = round(time.perf_counter() - t0, 1)
        md = render("evidence.md.jinja", r=res, spec=spec)
        outputs = {"evidence.md": md, "evidence.json": json.dumps(res, indent=1, sort_keys=True) + "\n",
                   "eva_boxes.json": json.dumps({"double": {x["controller"]: {k: [v["lo"], v["hi"]]
                                                for k, v in x["boxes"].items() if v["kind"] == "invariant"}
                                                for x in res["eva"]["runs"]}}, indent=1, sort_keys=True) + "\n"}
        outputs["evidence.html"] = _html(md)
        for c in chosen.controllers:
            if c.name in skipped:
                continue
            for suffix in ("", "_guards"):
                p = work / "eva" / c.name / f"eva_{c.name}{suffix}.c"
                outputs[f"eva_{c.name}{suffix}.c"] = p.read_text(encoding="utf-8")
        outputs["eva_libm.h"] = eva.LIBM_SPEC
    _publish(Path(out), outputs)
    return res


def _html(md: str) -> str:
    try:
        from markdown_it import MarkdownIt
    except ImportError:
        return ""
    body = MarkdownIt("commonmark").enable("table").render(md)
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>marc-codegen evidence</title>\n"
            "<style>body{font-family:sans-serif;max-width:72em;margin:auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #999;padding:2px 6px;font-size:90%}code{font-size:90%}</style>"
            "</head><body>\n" + body + "</body></html>\n")


def _publish(out: Path, outputs: dict[str, str]) -> None:
    outputs = {k: v for k, v in outputs.items() if v}
    with publish.Staging(out) as st:
        st.write(outputs, {"command": COMMAND})
        st.commit()


def differences(res: dict, recorded: dict) -> list[str]:
    """What differs from a recorded evidence.json: MISRA counts per rule and precision,
    EVA alarms and unproven assertions per controller (by text and C statement); and
    any finding .ci/misra_suppressions.txt does not accept (.ci/static_analysis.sh's
    rule, so that CI runs cppcheck once)."""
    out = []
    rc, now = recorded.get("misra", {}).get("counts", {}), res["misra"]["counts"]
    why = misra.justifications()
    for p in sorted(now):
        for rule, n in sorted(now[p].items()):
            if n and rule not in why:
                out.append(f"MISRA {rule} ({p}): {n} findings not accepted by .ci/misra_suppressions.txt")
    for p in sorted(set(rc) | set(now)):
        for rule in sorted(set(rc.get(p, {})) | set(now.get(p, {}))):
            a, b = rc.get(p, {}).get(rule, 0), now.get(p, {}).get(rule, 0)
            if a != b:
                out.append(f"MISRA {rule} ({p}): {b} findings, recorded {a}")
    rec = {x["controller"]: x for x in recorded.get("eva", {}).get("runs", [])}
    now_names = {x["controller"] for x in res["eva"]["runs"]}
    for name in sorted(set(rec) - now_names):
        if name in res["controllers"]:
            out.append(f"EVA {name}: not run, recorded as analysed")
    for x in res["eva"]["runs"]:
        r = rec.get(x["controller"])
        if r is None:
            continue
        for key in ("alarms", "unproven", "guard_alarms", "guard_unproven"):
            def keyed(items):
                return sorted((i["text"], i["source"]) for i in items)
            if keyed(x[key]) != keyed(r[key]):
                out.append(f"EVA {x['controller']}: {len(x[key])} {key.replace('_', ' ')}, recorded {len(r[key])}")
    return out


def add_arguments(p) -> None:
    p.add_argument("--out", required=True, metavar="DIR", help="folder for the report (replaced whole)")
    p.add_argument("--controller", action="append", metavar="NAME", help="only these controllers (repeatable)")
    p.add_argument("--boxes", metavar="FILE", help="EVA state boxes to start from (an eva_boxes.json)")
    p.add_argument("--against", metavar="FILE", help="a recorded evidence.json: exit 1 if a MISRA count or "
                                                     "an EVA result differs from it")
    p.add_argument("--pil-steps", type=int, default=2000, metavar="N", help="samples per PIL run (default 2000)")
    p.add_argument("--no-eva", action="append", metavar="NAME",
                   help="do not run Frama-C EVA on this controller's step (repeatable; the report lists it "
                        "as not analysed)")


def command(args) -> int:
    recorded = None
    if args.against:
        from ..userfile import read_text
        try:
            recorded = json.loads(read_text(Path(args.against), "--against", "evidence record", 1 << 24,
                                            EvidenceError))
        except ValueError as exc:
            if isinstance(exc, EvidenceError):
                raise
            raise EvidenceError(f"--against: {args.against}: not JSON (an evidence.json)") from None
    publish.check_out(Path(args.out), "--out")          # before the minutes of measuring
    if not 1 <= args.pil_steps <= 20000:
        raise EvidenceError(f"--pil-steps: must lie in [1, 20000], got {args.pil_steps}")
    for tool in ("frama-c", "cppcheck", "cc"):
        if shutil.which(tool) is None:
            print(f"marc-codegen: evidence: cannot run: {toolchain.missing_tool(tool) if tool != 'frama-c' else 'frama-c not found (Debian: apt install frama-c-base)'}",
                  file=sys.stderr)
            return 1
    res = run(Path(args.out), config.load(args.config), args.controller, Path(args.boxes) if args.boxes else None,
              args.pil_steps, no_eva=args.no_eva)
    print(f"wrote {args.out}/evidence.md, evidence.html, evidence.json in {res['seconds']:.0f} s")
    if recorded is not None:
        diff = differences(res, recorded)
        for line in diff:
            print(f"marc-codegen: evidence: changed: {line}", file=sys.stderr)
        if diff:
            return 1
        print(f"MISRA counts and EVA results equal {args.against}")
    return 0
