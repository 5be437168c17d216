"""The marc-codegen command line."""
from __future__ import annotations

import argparse
import os
import sys
import time
import warnings
from pathlib import Path

from . import config, extension, generate, progress, publish, readme, verify
from .replay import LogError, replay

EXIT_BAD_INPUT = 2
MAX_LINE = 300      # an error line, prefix included


def _load_config(args) -> config.Config:
    return config.load(args.config)


def _verify_all(ext: extension.Extension, tables: bool = True) -> bool:
    """Verify every closed loop; the full table per loop, or one line (and the table
    of any loop that fails)."""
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
    from .mainloop import stability
    if args.prefix is not None:
        config.check_prefix(args.prefix, "--prefix")
        cfg = config.load(args.config, overrides={"codegen": {"prefix": args.prefix}})
    else:
        cfg = _load_config(args)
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
    from . import ondisk
    out = Path(args.out)
    cfg = _load_config(args)
    disk = ondisk.check_hashes(out)           # exit 1 naming an edited or missing file
    if disk.problems:
        for line in disk.problems:
            print(f"marc-codegen: verify: {line}", file=sys.stderr)
        return 1
    print(f"{out}/: {len(disk.files)} files match {publish.MANIFEST}")
    ondisk.check_config(disk, cfg)
    model = generate.build_model(cfg)
    backend = generate.CBackend(precision=disk.precision)
    ext = extension.load(model, backend, files=disk.files)
    print(f"compiled the files of {out}/ into {ext.path.name}")
    return 0 if _verify_all(ext) else 1


def cmd_replay(args) -> int:
    cfg = _load_config(args)
    model = generate.build_model(cfg)
    known = [c.name for c in model.controllers]
    if args.controller not in known:
        raise config.ConfigError(f"--controller: unknown controller {args.controller!r} "
                                 f"(known: {', '.join(known)})")
    ext = extension.load(model)
    n = replay(ext, args.controller, Path(args.input), Path(args.output))
    print(f"replayed {n} samples through the generated {args.controller} controller -> {args.output}")
    return 0


def cmd_fmu(args) -> int:
    from . import fmu
    if args.controller is None and not args.rig:
        raise config.ConfigError("--controller: give a controller NAME, or --rig for the simulated rig")
    out = fmu.build_fmu(_load_config(args), args.controller, rig=args.rig, precision=args.precision,
                        out=Path(args.out) if args.out else None)
    print(f"wrote the FMI 2.0 co-simulation FMU {out} (sources + linux64 binary)")
    return 0


def cmd_sample_study(args) -> int:
    from . import sample_study
    if args.readme:
        readme.check(Path(args.readme), "sample-study")
    from .study.engine import executor_for
    with executor_for(args.scheduler, say=progress.note) as ex:
        table = sample_study.format_rows(sample_study.study(cfg_path=args.config, executor=ex,
                                                               progress=True))
    print(table)
    if args.readme:
        readme.replace_section(Path(args.readme), "sample-study", table)
        print(f"updated the sample-period table in {args.readme}")
    return 0


def cmd_bench(args) -> int:
    from . import bench   # imported here: only this subcommand needs it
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
        print(f"marc-codegen: bench: failed sections: {', '.join(errors)}", file=sys.stderr)
    # A section a missing tool kept from running: one line per reason (it names the tool
    # and its Debian package), and the run does not pass as complete.
    skipped: dict[str, list[str]] = {}
    for c, r in res["controllers"].items():
        for k, v in r.items():
            if isinstance(v, dict) and "skipped" in v:
                skipped.setdefault(f"{k}: {v['skipped']}", []).append(c)
    for reason, where in skipped.items():
        print(f"marc-codegen: bench: skipped {reason} ({len(where)} controllers)", file=sys.stderr)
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
    try:
        import matplotlib  # noqa: F401  (an optional extra: say so in one line)
    except ImportError:
        raise config.ConfigError("experiments: the figures need matplotlib, which is not "
                                 "installed: pip install 'marc-codegen[plots]'") from None
    from .experiments.runner import run_all
    seed = args.seed.strip()
    if not seed.isdigit() or int(seed) > 2 ** 32 - 6:
        raise config.ConfigError(f"seed: must be an integer 0..{2 ** 32 - 6}, got {args.seed!r}")
    if args.jobs.strip() not in ("1", "2"):
        raise config.ConfigError(f"jobs: must be 1 or 2, got {args.jobs!r}")
    if args.readme:
        readme.check(Path(args.readme), "experiments")
    cfg = _load_config(args)
    from .study.engine import executor_for
    with executor_for(args.scheduler, say=progress.note) as ex:
        res = run_all(Path(args.out), quick=args.quick, cfg=cfg, seed=int(seed),
                      progress=progress.note, executor=ex, jobs=int(args.jobs))
    if args.readme:
        from .experiments import report
        readme.replace_section(Path(args.readme), "experiments", report.summary(res))
        print(f"updated the experiments summary in {args.readme}")
    return 0


def cmd_cache(args) -> int:
    if args.action == "clear":
        gone = extension.prune(keep=0)
        print(f"removed {len(gone)} cache entries from {extension.cache_dir()}")
        return 0
    info = extension.cache_info()
    print(f"cache: {info['path']} (set MARC_CODEGEN_CACHE to move it)")
    print(f"entries: {info['entries']}, {info['bytes'] / 1e6:.1f} MB, corrupt: {len(info['corrupt'])}"
          + (f" ({', '.join(info['corrupt'])}; rebuilt at next use)" if info["corrupt"] else ""))
    return 0


def cmd_study(args) -> int:
    from .study import command   # Dask, pyarrow and tqdm only when asked for
    return command.main(args)


def _version() -> str:
    import platform
    import casadi
    from . import __version__
    return (f"marc-codegen {__version__} (CasADi {casadi.__version__}, "
            f"Python {platform.python_version()})")


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="marc-codegen", description=__doc__)
    ap.add_argument("--version", action="version", version=_version())
    sub = ap.add_subparsers(dest="command", required=True)

    def with_config(p):
        p.add_argument("--config", metavar="FILE", help="TOML file overriding the paper's rig defaults")
        return p

    b = with_config(sub.add_parser("build", help="generate C, compile it, verify it in closed loop"))
    b.add_argument("--out", default="generated", metavar="DIR", help="output folder (default: generated)")
    b.add_argument("--precision", choices=("double", "float"), default="double")
    b.add_argument("--prefix", metavar="ID", help="prepend ID to every generated C name and block "
                   "file (overrides [codegen] prefix; a C identifier, e.g. acme_)")
    b.set_defaults(func=cmd_build)

    v = with_config(sub.add_parser("verify", help="check the files in DIR against their manifest, then "
                                                  "their closed loop against CasADi"))
    v.add_argument("--out", default="generated", metavar="DIR", help="output folder (default: generated)")
    v.set_defaults(func=cmd_verify)

    c = sub.add_parser("cache", help="the compiled-extension cache: info (location, size) or clear")
    c.add_argument("action", choices=("info", "clear"))
    c.set_defaults(func=cmd_cache)

    d = with_config(sub.add_parser("design", help="LQ / LQG main-loop design report (gains, poles, L)"))
    d.add_argument("--json", action="store_true", help="print the report as JSON")
    d.set_defaults(func=cmd_design)

    r = with_config(sub.add_parser("replay", help="run a measurement log through a generated controller"))
    r.add_argument("--controller", required=True, metavar="NAME",
                   help="arc, marc, marc_pf, or a full system (lq_arc, lqg_marc, ...); the log's "
                        "columns are the controller's inputs (arc/marc: F_d, F, v_rel; marc_pf: "
                        "F_d, F, F_m, v_rel)")
    r.add_argument("--input", required=True, metavar="LOG.csv")
    r.add_argument("--output", required=True, metavar="OUT.csv")
    r.set_defaults(func=cmd_replay)

    f = with_config(sub.add_parser("fmu", help="an FMI 2.0 co-simulation FMU of a generated controller "
                                               "(or, --rig, of the simulated rig)"))
    f.add_argument("--controller", metavar="NAME", help="arc, marc, marc_pf or a full system")
    f.add_argument("--rig", action="store_true", help="the simulated rig instead of a controller")
    f.add_argument("--precision", default="double", metavar="double|float")
    f.add_argument("--out", metavar="FILE.fmu", help="output file (default: NAME.fmu)")
    f.set_defaults(func=cmd_fmu)

    s = with_config(sub.add_parser("sample-study", help="ARC tracking on the rig against the sample period"))
    s.add_argument("--readme", metavar="FILE", help="also replace the marked sample-period section of FILE")
    s.add_argument("--scheduler", default="serial", metavar="S",
                   help="where the cases run: serial, processes:K, local:K or tcp://HOST:PORT "
                        "(the table does not depend on it)")
    s.set_defaults(func=cmd_sample_study)

    be = with_config(sub.add_parser("bench", help="loop-timing benchmark: host C, cffi, CasADi, "
                                                  "callgrind and Cortex-M4F counts"))
    be.add_argument("--out", default="bench/results", metavar="DIR",
                    help="folder for bench.json and bench.md (default: bench/results)")
    be.add_argument("--quick", action="store_true", help="small sizes (well under a minute)")
    be.add_argument("--readme", metavar="FILE", help="also replace the marked benchmark section of FILE")
    be.set_defaults(func=cmd_bench)
    pl = with_config(sub.add_parser("pil", help="processor-in-the-loop: the float controller on an emulated "
                                                "Cortex-M4F (QEMU) against the host float build, in ULP"))
    from . import pil as _pil
    _pil.add_arguments(pl)
    pl.set_defaults(func=cmd_pil)
    x = with_config(sub.add_parser("experiments", help="the paper's Section 4 experiments on the generated C: "
                                                       "figures, JSON, Markdown report"))
    x.add_argument("--out", default="experiments", metavar="DIR", help="output folder (default: experiments)")
    x.add_argument("--quick", action="store_true", help="fewer frequencies and short runs (< 30 s)")
    x.add_argument("--readme", metavar="FILE", help="also replace the marked experiments section of FILE")
    x.add_argument("--seed", default="9", metavar="S",
                   help="road and noise seed of the estimation runs; C7 and C8 use S .. S+4 (default 9)")
    x.add_argument("--scheduler", default="serial", metavar="S",
                   help="where the PD gain searches run: serial, processes:K, local:K or tcp://HOST:PORT "
                        "(the results do not depend on it)")
    x.add_argument("--jobs", default="2" if (os.cpu_count() or 1) > 1 else "1", metavar="N",
                   help="2: the estimation experiment in a second process beside the other two; 1: one "
                        "after the other (default: 2 on a machine with 2 or more CPUs; the results do "
                        "not depend on it)")
    x.set_defaults(func=cmd_experiments)
    st = sub.add_parser("study", help="many closed-loop cases (Monte Carlo, grids) on Dask; "
                                      "`study replay --case I` reruns one")
    st.add_argument("action", nargs="?", choices=("run", "replay"), default="run")
    st.add_argument("--config", metavar="FILE", help="study file (default: the packaged rig-robustness study)")
    st.add_argument("--n", type=int, metavar="N", help="number of cases (default: the study's n)")
    st.add_argument("--scheduler", default="serial", metavar="S",
                    help="serial, processes:K, local:K (Dask LocalCluster) or tcp://HOST:PORT")
    st.add_argument("--out", default="study-results", metavar="DIR",
                    help="Parquet dataset, summary and plots (default: study-results)")
    st.add_argument("--resume", action="store_true", help="skip the cases already written in --out")
    st.add_argument("--no-plots", action="store_true", help="summary only, no figures")
    st.add_argument("--case", type=int, metavar="I", help="replay: the case to rerun")
    st.set_defaults(func=cmd_study)
    return ap


def one_line(text: str, limit: int = MAX_LINE) -> str:
    """A message as one line of at most `limit` characters."""
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _show_warning(message, category, filename, lineno, file=None, line=None):
    # Our warnings are for the user: one line, no source location.  Library
    print(one_line(f"marc-codegen: warning: {message}"), file=sys.stderr)


def _error(msg: str) -> int:
    print(one_line(f"marc-codegen: error: {msg}"), file=sys.stderr)
    return EXIT_BAD_INPUT


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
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
        except (config.ConfigError, LogError, readme.MarkerError, publish.PublishError,
                extension.ToolchainError, FileExistsError) as exc:
            return _error(str(exc))
        except OSError as exc:
            where = exc.filename if exc.filename else "file system"
            return _error(f"{where}: {exc.strerror or exc}")


if __name__ == "__main__":
    sys.exit(main())
