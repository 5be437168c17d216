"""The marc-codegen command line.

Each command imports what it needs when it runs: `--version` and `--help` load
nothing but argparse (CasADi alone takes a large part of a second to import).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
import warnings
from pathlib import Path

EXIT_BAD_INPUT = 2
MAX_LINE = 300      # an error line, prefix included
PROG = "marc-codegen"


class _Parser(argparse.ArgumentParser):
    """argparse with the project's error rule (one line, exit 2), no abbreviated
    options (an option is exactly its name), and options added on first use for
    the commands whose options live in their own module (`setup`)."""

    def __init__(self, *args, setup=None, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        super().__init__(*args, **kwargs)
        self._setup = setup

    def _ready(self) -> None:
        if self._setup is not None:
            setup, self._setup = self._setup, None
            setup(self)

    def parse_known_args(self, args=None, namespace=None):
        self._ready()
        return super().parse_known_args(args, namespace)

    def format_help(self) -> str:
        self._ready()
        return super().format_help()

    def parse_args(self, args=None, namespace=None):
        # Options left over belong to no part of the command line: refused by the
        # command they were given to, naming the command that has them, if any.
        ns, extra = self.parse_known_args(args, namespace)
        if extra:
            commands = getattr(self, "commands", {})
            name = " ".join(n for n in (getattr(ns, "command", None), getattr(ns, "study_command", None)) if n)
            where = commands.get(name, self)
            owners = sorted((n for n, p in commands.items() if n != name and extra[0] in p._option_string_actions),
                            key=lambda n: n.split()[0] != name.split(" ")[0])   # a sibling first
            also = f"; {extra[0]} belongs to `{PROG} {owners[0]}`" if owners and extra[0].startswith("-") else ""
            where.error(f"unrecognized arguments: {' '.join(extra)}{also}")
        return ns

    def error(self, message: str):
        self.exit(EXIT_BAD_INPUT, one_line(f"{PROG}: error: {self.prog}: {message} "
                                           f"(see {self.prog} --help)") + "\n")


def _load_config(args):
    from . import config
    return config.load(args.config)


def _verify_all(ext, tables: bool = True) -> bool:
    """Verify every closed loop; the full table per loop, or one line (and the table
    of any loop that fails)."""
    from . import verify
    ok = True
    for c in ext.model.controllers:
        rep = verify.verify_loop(ext, c.name)
        text = verify.format_report(rep)
        print(text if tables or not rep.ok else text.splitlines()[0])
        ok &= rep.ok
    return ok


def cmd_build(args) -> int:
    """Render, compile and verify in a staging folder; only a verified result
    replaces --out (codegen.publish)."""
    from . import config, extension, generate, progress, publish
    from .mainloop import stability
    if args.prefix is not None:
        config.check_prefix(args.prefix, "--prefix")
        cfg = config.load(args.config, overrides={"codegen": {"prefix": args.prefix}})
    else:
        cfg = _load_config(args)
    publish.check_parent(Path(args.out), "--out")
    t0 = time.perf_counter()
    designs = stability.gate(cfg)             # every loop, before anything is written
    model = generate.with_prefix(generate.build_model(cfg, designs=designs), cfg["codegen"]["prefix"])
    backend = generate.CBackend(precision=args.precision)
    files = generate.render_files(model, backend)
    meta = {"precision": args.precision, "config_sha256": generate.config_digest(cfg)}
    with publish.Staging(Path(args.out)) as st:
        st.write(files, meta)
        staged = st.read()                    # what is compiled is what is on disk
        ext = extension.load(model, backend, files=staged)
        progress.note(f"compiled the {len(staged)} staged files into {ext.path.name} "
                      f"(cffi, {' '.join(extension.CFLAGS)}); verifying every closed loop ...")
        ok = _verify_all(ext, tables=False)
        if not ok:
            print(f"build FAILED: generated C differs from the symbolic model; {args.out}/ left "
                  f"as it was ({time.perf_counter() - t0:.1f} s)")
            return 1
        st.commit()
    kept = f", kept {len(st.kept)} file(s) it does not own ({', '.join(st.kept)})" if st.kept else ""
    print(f"generated {len(files)} files in {args.out}/ from the {cfg.source} configuration "
          f"({args.precision} precision){kept}")
    print(f"build OK in {time.perf_counter() - t0:.1f} s")
    return 0


def cmd_verify(args) -> int:
    """What is on disk: the manifest's hashes, then the closed loop of the files in --out."""
    from . import extension, generate, ondisk, publish
    out = Path(args.out)
    cfg = _load_config(args)
    disk = ondisk.check_hashes(out)           # exit 1 naming an edited or missing file
    if disk.problems:
        for line in disk.problems:
            print(f"{PROG}: verify: {line}", file=sys.stderr)
        return 1
    print(f"{out}/: {len(disk.files)} files match {publish.MANIFEST}")
    ondisk.check_config(disk, cfg)
    model = generate.build_model(cfg)
    backend = generate.CBackend(precision=disk.precision)
    ext = extension.load(model, backend, files=disk.files)
    print(f"compiled the files of {out}/ into {ext.path.name}")
    return 0 if _verify_all(ext) else 1


def cmd_replay(args) -> int:
    from . import config, extension, generate
    from .replay import replay
    cfg = _load_config(args)
    systems = generate.default_systems(cfg)
    known = [s.name for s in systems]
    if args.controller not in known:
        raise config.ConfigError(f"--controller: unknown controller {config.show(args.controller)} "
                                 f"(known: {', '.join(known)})")
    # the one controller's model: its C is the same file as in the whole build, and
    # neither the other blocks nor the main-loop designs of other systems are made
    model = generate.build_model(cfg, selection=[s for s in systems if s.name == args.controller])
    ext = extension.load(model)
    n = replay(ext, args.controller, Path(args.input), Path(args.output), resample=args.resample)
    print(f"replayed {n} samples through the generated {args.controller} controller -> {args.output}")
    return 0


def cmd_fmu(args) -> int:
    from . import config, fmu
    if args.controller is None and not args.rig:
        raise config.ConfigError("--controller: give a controller NAME, or --rig for the simulated rig")
    out = fmu.build_fmu(_load_config(args), args.controller, rig=args.rig, precision=args.precision,
                        out=Path(args.out) if args.out else None)
    print(f"wrote the FMI 2.0 co-simulation FMU {out} (sources + linux64 binary)")
    return 0


def cmd_sample_study(args) -> int:
    from . import extras, progress, readme
    extras.for_scheduler(args.scheduler)
    if args.readme:
        readme.check(Path(args.readme), "sample-study")
    from . import sample_study
    from .study.engine import executor_for
    with executor_for(args.scheduler, say=progress.note) as ex:
        table = sample_study.format_rows(sample_study.study(cfg_path=args.config, executor=ex,
                                                               progress=True))
    print(table)
    if args.readme:
        readme.replace_section(Path(args.readme), "sample-study", table)
        print(f"updated the sample-period table in {args.readme}")
    return 0


BENCH_OUT = "bench/results"


def cmd_bench(args) -> int:
    from . import bench, publish, readme
    from .bench.casadi_paths import JIT_QUICK
    if args.out == BENCH_OUT:
        # the default (the repository's bench/results) is no typo: its folder is made
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    publish.check_out(Path(args.out), "--out")           # before the minutes of measuring
    if args.readme:
        readme.check(Path(args.readme), "bench")
    res = bench.run(Path(args.out), quick=args.quick, cfg=_load_config(args))
    table = (Path(args.out) / "bench.md").read_text()
    print(table)
    print(f"wrote {args.out}/bench.json and {args.out}/bench.md")
    if args.readme:
        readme.replace_section(Path(args.readme), "bench", table)
        print(f"updated the benchmark table in {args.readme}")
    errors = [f"{c}.{k}" for c, r in res["controllers"].items() for k, v in r.items()
              if isinstance(v, dict) and "error" in v]
    errors += ["study_speedup"] if "error" in res.get("study_speedup", {}) else []
    if errors:
        print(f"{PROG}: bench: failed sections: {', '.join(errors)}", file=sys.stderr)
    # A section a missing tool kept from running: one line per reason (it names the tool
    # and its Debian package), and the run does not pass as complete.
    skipped: dict[str, list[str]] = {}
    for c, r in res["controllers"].items():
        for k, v in r.items():
            if isinstance(v, dict) and "skipped" in v and v["skipped"] != JIT_QUICK:   # --quick's choice
                skipped.setdefault(f"{k}: {v['skipped']}", []).append(c)
    for reason, where in skipped.items():
        print(f"{PROG}: bench: skipped {reason} ({len(where)} controllers)", file=sys.stderr)
    return 1 if errors or skipped else 0


def cmd_pil(args) -> int:
    from . import pil
    return pil.command(args, _load_config(args))


def cmd_design(args) -> int:
    from .mainloop import report    # scipy only when asked for
    r = report.design_report(_load_config(args))
    print(report.to_json(r) if args.json else report.format_report(r))
    return 0


def cmd_experiments(args) -> int:
    from . import config, extras, progress, publish, readme
    publish.check_out(Path(args.out), "--out")           # before the seconds to minutes of running
    seed = args.seed.strip()
    if not seed.isdigit() or int(seed) > 2 ** 32 - 6:
        raise config.ConfigError(f"--seed: must be an integer 0..{2 ** 32 - 6}, got {config.show(args.seed)}")
    if args.jobs.strip() not in ("1", "2"):
        raise config.ConfigError(f"--jobs: must be 1 or 2, got {config.show(args.jobs)}")
    if not args.no_plots:
        extras.require("plots", ["matplotlib"], "experiments: the figures", hint="or --no-plots")
    extras.for_scheduler(args.scheduler)
    if args.readme:
        readme.check(Path(args.readme), "experiments")
    cfg = _load_config(args)
    from .experiments import report
    from .experiments.runner import results_text, run_all
    from .study.engine import executor_for
    with executor_for(args.scheduler, say=progress.note) as ex:
        res = run_all(Path(args.out), quick=args.quick, cfg=cfg, seed=int(seed),
                      progress=progress.note, executor=ex, jobs=int(args.jobs), figures=not args.no_plots,
                      logs=args.logs)
    print(results_text(res))              # the results: stdout (progress went to stderr)
    if args.readme:
        readme.replace_section(Path(args.readme), "experiments", report.summary(res))
        print(f"updated the experiments summary in {args.readme}")
    return 0


def cmd_cache(args) -> int:
    from . import extension, refcache
    if args.action == "clear":
        gone = extension.prune(keep=0)
        refs = refcache.prune(keep=0)
        print(f"removed {len(gone)} cache entries and {refs} reference-run digests from {extension.cache_dir()}")
        return 0
    info = extension.cache_info()
    print(f"cache: {info['path']} (set MARC_CODEGEN_CACHE to move it)")
    print(f"entries: {info['entries']}, {info['bytes'] / 1e6:.1f} MB, corrupt: {len(info['corrupt'])}"
          + (f" ({', '.join(info['corrupt'])}; rebuilt at next use)" if info["corrupt"] else ""))
    print(f"reference-run digests: {len(refcache.entries())} (a verification whose C log has one skips CasADi)")
    return 0


def cmd_study_run(args) -> int:
    from . import extras
    extras.require("study", ["pyarrow"], "study run: the results (Parquet)")
    extras.for_scheduler(args.scheduler)
    from .study import command   # Dask, pyarrow and tqdm only when asked for
    return command.cmd_run(args)


def cmd_a2l(args) -> int:
    from . import a2l
    return a2l.command(args)


def cmd_evidence(args) -> int:
    from . import evidence
    return evidence.command(args)


def cmd_study_replay(args) -> int:
    from . import extras
    extras.require("study", ["pyarrow"], "study replay: the stored rows and logs (Parquet)")
    from .study import command
    return command.cmd_replay(args)


def _version() -> str:
    import platform
    from importlib import metadata
    from . import __version__
    try:
        casadi = metadata.version("casadi")        # without importing it (a large part of a second)
    except metadata.PackageNotFoundError:
        casadi = "not installed"
    return f"{PROG} {__version__} (CasADi {casadi}, Python {platform.python_version()})"


class _Version(argparse.Action):
    """--version, computed only when asked for."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, default=argparse.SUPPRESS,
                         help="print the package, CasADi and Python versions and exit")

    def __call__(self, parser, namespace, values, option_string=None):
        print(_version())
        parser.exit()


SCHEDULER_HELP = ("where the cases run: serial (this process), processes:K (K local processes), "
                  "local:K (a Dask LocalCluster of K workers) or tcp://HOST:PORT (a running Dask scheduler)")


def _examples(*lines: str) -> str:
    return "examples:\n" + "\n".join(f"  {line}" for line in lines)


def parser() -> argparse.ArgumentParser:
    ap = _Parser(prog=PROG, description=__doc__.split("\n\n")[0] + " Bad input: one error line, exit 2.",
                 epilog=_examples(f"{PROG} build                       # generated/ for the paper's rig",
                                  f"{PROG} build --config my_rig.toml --out my_rig_c",
                                  f"{PROG} study run --n 20 --out study-results",
                                  f"{PROG} <command> --help             # the options of one command"))
    ap.add_argument("--version", action=_Version)
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name, help, examples, setup=None):
        return sub.add_parser(name, help=help, description=help, epilog=_examples(*examples), setup=setup)

    def with_config(p, what="TOML file overriding the paper's rig defaults (default: the packaged "
                            "defaults, codegen/defaults.toml)"):
        p.add_argument("--config", metavar="FILE", help=what)
        return p

    b = with_config(command("build", "generate C, compile it, verify it in closed loop against CasADi; only "
                                     "a verified result replaces --out",
                            [f"{PROG} build", f"{PROG} build --config my_rig.toml --out my_rig_c --precision float",
                             f"{PROG} build --prefix acme_ --out acme_c"]))
    b.add_argument("--out", default="generated", metavar="DIR",
                   help="output folder; its parent folder must exist (default: generated)")
    b.add_argument("--precision", choices=("double", "float"), default="double",
                   help="C floating-point type of every value: double, or float for an FPU without "
                        "double (default: double)")
    b.add_argument("--prefix", metavar="ID", help="prepend ID to every generated C name and block "
                   "file (overrides [codegen] prefix; a C identifier, e.g. acme_; default: none)")
    b.set_defaults(func=cmd_build)

    v = with_config(command("verify", "check the files in DIR against their manifest, then their closed "
                                      "loop against CasADi (exit 1 on a difference)",
                            [f"{PROG} verify", f"{PROG} verify --config my_rig.toml --out my_rig_c"]))
    v.add_argument("--out", default="generated", metavar="DIR",
                   help="the output folder of a build (default: generated)")
    v.set_defaults(func=cmd_verify)

    c = command("cache", "the compiled-extension cache and the reference-run digests (MARC_CODEGEN_CACHE moves it)",
                [f"{PROG} cache info", f"{PROG} cache clear"])
    c.add_argument("action", choices=("info", "clear"), metavar="info|clear",
                   help="info: where the cache is, its entries, size, corrupt entries and reference-run "
                        "digests; clear: remove every entry and digest (rebuilt at next use)")
    c.set_defaults(func=cmd_cache)

    d = with_config(command("design", "LQ / LQG main-loop design report (gains K and L with units, poles)",
                            [f"{PROG} design", f"{PROG} design --config my_rig.toml --json > design.json"]))
    d.add_argument("--json", action="store_true", help="print the report as JSON instead of text")
    d.set_defaults(func=cmd_design)

    r = with_config(command("replay", "run a measurement log (CSV) through a generated controller",
                            [f"{PROG} replay --controller marc --input rig_log.csv --output marc_out.csv"]))
    r.add_argument("--controller", required=True, metavar="NAME",
                   help="arc, marc, marc_pf, or a full system (lq_arc, lqg_marc, ...); the log's "
                        "columns are the controller's inputs (arc/marc: F_d, F, v_rel; marc_pf: "
                        "F_d, F, F_m, v_rel)")
    r.add_argument("--input", required=True, metavar="LOG.csv|LOG.mf4",
                   help="the log: a header row naming at least the controller's inputs (SI units: N, "
                        "m/s, m; each listed in the generated NAME.h), an optional t column (s), one "
                        "row per sample period; or MDF4 (.mf4): channels named after the inputs, with "
                        "their units, at T (docs/trust.md)")
    r.add_argument("--output", required=True, metavar="OUT.csv|OUT.mf4",
                   help="written when the whole log has run: t (s) and every controller output, in the "
                        "units of the generated NAME.h (docs/README 'The generated C API'); .mf4: MDF4 "
                        "with the master time and units")
    r.add_argument("--resample", action="store_true",
                   help="MF4 input: resample the channels to T (else a log at another rate is refused)")
    r.set_defaults(func=cmd_replay)

    f = with_config(command("fmu", "an FMI 2.0 co-simulation FMU of a generated controller (or, --rig, "
                                   "of the simulated rig)",
                            [f"{PROG} fmu --controller marc", f"{PROG} fmu --rig --out fmus/rig.fmu",
                             f"{PROG} fmu --controller lqg_marc --precision float"]))
    f.add_argument("--controller", metavar="NAME", help="arc, marc, marc_pf or a full system (lqg_marc, ...)")
    f.add_argument("--rig", action="store_true", help="the simulated rig instead of a controller")
    f.add_argument("--precision", default="double", metavar="double|float",
                   help="C floating-point type of the FMU's code (default: double)")
    f.add_argument("--out", metavar="FILE.fmu",
                   help="output file; its parent folder must exist (default: NAME.fmu here)")
    f.set_defaults(func=cmd_fmu)

    s = with_config(command("sample-study", "ARC tracking on the rig against the sample period",
                            [f"{PROG} sample-study", f"{PROG} sample-study --scheduler processes:2"]))
    s.add_argument("--readme", metavar="FILE", help="also replace the marked sample-period section of FILE")
    s.add_argument("--scheduler", default="serial", metavar="S",
                   help=SCHEDULER_HELP + "; the table does not depend on it (default: serial)")
    s.set_defaults(func=cmd_sample_study)

    be = with_config(command("bench", "loop-timing benchmark: host C, cffi, CasADi, callgrind and "
                                      "Cortex-M4F counts",
                             [f"{PROG} bench --quick --out /tmp/bench", f"{PROG} bench --readme docs/results.md"]))
    be.add_argument("--out", default=BENCH_OUT, metavar="DIR",
                    help=f"folder for bench.json and bench.md (default: {BENCH_OUT}, its folder made if missing; "
                         "a folder given must be in one that exists)")
    be.add_argument("--quick", action="store_true", help="small records and fewer samples (the sizes are in bench.json), "
                         "the Cortex-M4F builds and counts on two threads beside the timed jobs, "
                         "the CasADi JIT rows not measured (the full bench measures them); "
                         "about 30 s on an idle 2-core machine")
    be.add_argument("--readme", metavar="FILE", help="also replace the marked benchmark section of FILE")
    be.set_defaults(func=cmd_bench)

    def pil_options(p):
        from . import pil
        pil.add_arguments(p)

    pl = with_config(command("pil", "processor-in-the-loop: the float controller on an emulated Cortex-M4F "
                                    "(QEMU) against the host float build, in ULP",
                             [f"{PROG} pil", f"{PROG} pil --controller lqg_marc --steps 2000"],
                             setup=pil_options))
    pl.set_defaults(func=cmd_pil)

    def a2l_options(p):
        from . import a2l
        a2l.add_arguments(p)

    a2 = command("a2l", "NAME.a2l (ASAP2) with the addresses of a firmware's ELF, for calibration and "
                        "measurement tools (docs/embedded.md)",
                 [f"{PROG} a2l --elf gen_float-build/cortex-m4f/example_main.elf --from gen_float --out cal"],
                 setup=a2l_options)
    a2.set_defaults(func=cmd_a2l)

    def evidence_options(p):
        from . import evidence
        evidence.add_arguments(p)

    ev = with_config(command("evidence", "the evidence report of a build: back-to-back, PIL, coverage, "
                                         "MISRA, Frama-C EVA, trace (docs/evidence/evidence.md)",
                             [f"{PROG} evidence --out evidence",
                              f"{PROG} evidence --out /tmp/ev --boxes docs/evidence/eva_boxes.json "
                              "--against docs/evidence/evidence.json"],
                             setup=evidence_options))
    ev.set_defaults(func=cmd_evidence)

    x = with_config(command("experiments", "the paper's Section 4 experiments on the generated C: figures, "
                                           "JSON, claims.json, Markdown report; the results table on stdout",
                            [f"{PROG} experiments --quick --out /tmp/exp",
                             f"{PROG} experiments --no-plots --out exp   # claims.json without matplotlib"]))
    x.add_argument("--out", default="experiments", metavar="DIR", help="output folder (default: experiments)")
    x.add_argument("--quick", action="store_true", help="fewer frequencies and short runs (< 30 s); the "
                   "figures say so")
    x.add_argument("--no-plots", action="store_true", help="no figures (matplotlib not needed): JSON, "
                   "claims.json and the report only")
    x.add_argument("--readme", metavar="FILE", help="also replace the marked experiments section of FILE")
    x.add_argument("--seed", default="9", metavar="S",
                   help="road and noise seed of the estimation runs; C7 and C8 use S .. S+4 (default: 9)")
    x.add_argument("--scheduler", default="serial", metavar="S",
                   help=SCHEDULER_HELP + "; the PD gain searches run there, the results do not depend "
                        "on it (default: serial)")
    x.add_argument("--jobs", default="2" if (os.cpu_count() or 1) > 1 else "1", metavar="N",
                   help="2: the estimation experiment in a second process beside the other two; 1: one "
                        "after the other (default: 2 on a machine with 2 or more CPUs; the results do "
                        "not depend on it)")
    x.add_argument("--logs", choices=("mf4",), help="also write every run's log as MDF4 into DIR/logs/")
    x.set_defaults(func=cmd_experiments)

    st = command("study", "many closed-loop cases (Monte Carlo, grids) on Dask: `study run`, and "
                          "`study replay` to rerun one case (docs/study.md)",
                 [f"{PROG} study run --n 20 --out study-results",
                  f"{PROG} study replay --case 3 --out study-results"])
    st_sub = st.add_subparsers(dest="study_command", required=True, metavar="run|replay")

    def study_file(p):
        p.add_argument("--config", metavar="FILE",
                       help="study file (default: the packaged rig-robustness study, codegen/studies/)")

    sr = st_sub.add_parser("run", help="run the study's cases, write Parquet rows, summary and plots",
                           description="run the study's cases, write Parquet rows, summary.md and plots "
                                       "(a bare `study` means `study run`)",
                           epilog=_examples(f"{PROG} study run --n 20",
                                            f"{PROG} study run --config my_study.toml --scheduler local:2 "
                                            "--out my_study",
                                            f"{PROG} study run --config my_study.toml --out my_study --resume"))
    study_file(sr)
    sr.add_argument("--n", type=int, metavar="N",
                    help="number of cases, 1 .. 100000 (default: the study's n)")
    sr.add_argument("--scheduler", default="serial", metavar="S",
                    help=SCHEDULER_HELP + "; the rows do not depend on it (default: serial)")
    sr.add_argument("--out", default="study-results", metavar="DIR",
                    help="Parquet dataset, summary.md and plots (default: study-results)")
    sr.add_argument("--resume", action="store_true", help="skip the cases already written in --out")
    sr.add_argument("--no-plots", action="store_true", help="summary only, no figures")
    sr.set_defaults(func=cmd_study_run)

    sp = st_sub.add_parser("replay", help="one case again with its full logs, checked bit for bit "
                                          "against its stored row",
                           description="one case again with its full logs (Parquet, in --out/replay/), "
                                       "checked bit for bit against its row in --out; a case without a "
                                       "stored row is reported as not checked (exit 1)",
                           epilog=_examples(f"{PROG} study replay --case 3",
                                            f"{PROG} study replay --config my_study.toml --out my_study --case 17"))
    study_file(sp)
    sp.add_argument("--case", type=int, required=True, metavar="I", help="the case to rerun (0-based)")
    sp.add_argument("--out", default="study-results", metavar="DIR",
                    help="the folder of the study's `study run` (its rows are the reference; the logs go "
                         "to DIR/replay/) (default: study-results)")
    sp.add_argument("--log-format", choices=("parquet", "mf4"), default="parquet",
                    help="the logs' format: Parquet, or MDF4 with units and t = k T (default: parquet)")
    sp.set_defaults(func=cmd_study_replay)
    ap.commands = {**{n: p for n, p in sub.choices.items() if n != "study"},
                   "study run": sr, "study replay": sp}
    return ap


def _study_default(argv: list[str]) -> list[str]:
    """A bare `study [options]` is `study run [options]` (what it always meant); an
    option of `study replay` given there is then refused by `study run`."""
    argv = list(argv)
    i = next((k for k, a in enumerate(argv) if not a.startswith("-")), None)   # the command
    if i is not None and argv[i] == "study":
        nxt = argv[i + 1] if i + 1 < len(argv) else None
        if nxt not in ("run", "replay", "-h", "--help"):
            argv.insert(i + 1, "run")
    return argv


def one_line(text: str, limit: int = MAX_LINE) -> str:
    """A message as one line of at most `limit` characters."""
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _show_warning(message, category, filename, lineno, file=None, line=None):
    # Our warnings are for the user: one line, no source location.
    print(one_line(f"{PROG}: warning: {message}"), file=sys.stderr)


def _error(msg: str) -> int:
    print(one_line(f"{PROG}: error: {msg}"), file=sys.stderr)
    return EXIT_BAD_INPUT


# The errors that are the user's input, by module: a module not imported raised none.
_USER_ERRORS = (("codegen.config", "ConfigError"), ("codegen.replay", "LogError"),
                ("codegen.readme", "MarkerError"), ("codegen.publish", "PublishError"),
                ("codegen.toolchain", "ToolchainError"), ("codegen.a2l", "A2LError"),
                ("codegen.evidence", "EvidenceError"))


def _user_errors() -> tuple[type[BaseException], ...]:
    return tuple(getattr(sys.modules[m], n) for m, n in _USER_ERRORS if m in sys.modules) + (FileExistsError,)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parser().parse_args(_study_default(argv))   # SystemExit: --help, --version, usage (exit 2)
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            rc = args.func(args)
            sys.stdout.flush()          # a closed pipe shows here, not at interpreter exit
            return rc
        except BrokenPipeError:
            # The reader of stdout went away (`| head`): not an error of ours to report.
            # Point stdout at /dev/null so that the exit's own flush stays quiet.
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            return 1
        except Exception as exc:        # noqa: BLE001 (ours are one line; the rest re-raised)
            if isinstance(exc, _user_errors()):
                return _error(str(exc))
            if isinstance(exc, OSError):
                where = exc.filename if exc.filename else "file system"
                return _error(f"{where}: {exc.strerror or exc}")
            raise


if __name__ == "__main__":
    sys.exit(main())
