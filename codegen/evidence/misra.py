"""MISRA C:2012 with cppcheck's addon over the generated C (every .c of a build):
findings per rule, each with the justification of .ci/misra_suppressions.txt (the
list CI accepts: any other finding fails `evidence --against` and this module's check).

    .ci/static_analysis.sh [FOLDER ...]     (main())

checks each FOLDER, or generated/ (double) and a float render of the default
configuration side by side: exit 1 on any finding the list does not accept."""
from __future__ import annotations

import re
import shutil
import subprocess
from collections import Counter
from pathlib import Path

ARGS = ("--enable=all", "--inconclusive", "--std=c99", "--addon=misra", "--suppress=missingIncludeSystem", "-q")
TEMPLATE = "{file}:{line}:{severity}:{id}:{message}"
JUSTIFICATIONS = Path(__file__).resolve().parents[2] / ".ci" / "misra_suppressions.txt"


def version() -> str:
    exe = shutil.which("cppcheck")
    if exe is None:
        return ""
    return subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.strip()


def justifications(path: Path = JUSTIFICATIONS) -> dict[str, str]:
    """{finding id: justification} of the accepted list (empty if the file is absent)."""
    if not Path(path).exists():
        return {}
    out = {}
    for line in Path(path).read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fid, _, why = line.partition("#")
        out[fid.strip()] = why.strip()
    return out


def findings(folder: Path) -> list[tuple[str, str, str, str]]:
    """[(file:line, severity, finding id, message)] of cppcheck + MISRA over folder/*.c."""
    exe = shutil.which("cppcheck")
    if exe is None:
        raise RuntimeError("cppcheck not found (Debian: apt install cppcheck)")
    srcs = sorted(str(p) for p in Path(folder).glob("*.c"))
    r = subprocess.run([exe, *ARGS, f"--template={TEMPLATE}", *srcs], capture_output=True, text=True,
                       timeout=1800)
    out = []
    for line in r.stderr.splitlines():
        parts = line.split(":", 4)
        if len(parts) == 5 and re.fullmatch(r"[\w.-]+", parts[3]):
            out.append((f"{Path(parts[0]).name}:{parts[1]}", parts[2], parts[3], parts[4]))
    return out


def count(folder: Path) -> dict[str, int]:
    """{finding id: count} of cppcheck + MISRA over folder/*.c."""
    return dict(sorted(Counter(f[2] for f in findings(folder)).items()))


def table(counts: dict[str, dict[str, int]], why: dict[str, str]) -> list[dict]:
    """One row per finding id over the precisions: counts, accepted, justification."""
    ids = sorted({i for c in counts.values() for i in c})
    return [dict(id=i, counts={p: c.get(i, 0) for p, c in counts.items()}, accepted=i in why,
                 justification=why.get(i, "")) for i in ids]


def _written(d: Path, files: dict[str, str]) -> Path:
    d.mkdir()
    for n, t in files.items():
        if n.endswith((".c", ".h")):
            (d / n).write_text(t, encoding="utf-8")
    return d


def main(argv: list[str] | None = None) -> int:
    """The check of .ci/static_analysis.sh over each FOLDER given, or over generated/
    (double) and a float render of the default configuration: counts per finding id,
    then every finding the list does not accept (exit 1 if any)."""
    import sys
    import tempfile
    from concurrent.futures import ThreadPoolExecutor

    args = sys.argv[1:] if argv is None else argv
    given = {a: Path(a) for a in args} or {"generated (double)": Path(__file__).resolve().parents[2] / "generated"}
    with tempfile.TemporaryDirectory(prefix="marc-misra-") as tmp:
        # each folder analysed in a copy: cppcheck leaves .dump and .ctu-info files beside its sources
        folders = {}
        for i, (name, d) in enumerate(given.items()):
            files = {p.name: p.read_text(encoding="utf-8") for p in sorted(d.glob("*.[ch]"))} if d.is_dir() else {}
            if not any(n.endswith(".c") for n in files):
                print(f"static analysis: {name}: no .c files there", file=sys.stderr)
                return 2
            folders[name] = _written(Path(tmp) / str(i), files)
        if not args:
            from .. import config, generate
            files = generate.render_files(generate.build_model(config.load()), generate.CBackend("float"))
            folders["float render"] = _written(Path(tmp) / "float", files)
        with ThreadPoolExecutor(2) as ex:          # cppcheck is single-threaded: one per folder
            found = dict(zip(folders, ex.map(findings, folders.values())))
    why = justifications()
    status = 0
    for name, fs in found.items():
        left = [f for f in fs if f[2] not in why]
        print(f"cppcheck {name}: {len(fs)} findings, {len(left)} not accepted by .ci/misra_suppressions.txt")
        for (sev, fid), n in sorted(Counter((f[1], f[2]) for f in fs).items(), key=lambda x: (-x[1], x[0])):
            print(f"    {n:5d} {sev}:{fid}")
        for f in left:
            print(f"  not accepted: {f[0]}: {f[1]}: {f[2]}: {f[3]}")
        status |= bool(left)
    print("static analysis OK" if status == 0 else "static analysis FAILED")
    return status


if __name__ == "__main__":
    raise SystemExit(main())
