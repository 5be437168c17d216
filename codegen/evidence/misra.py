"""MISRA C:2012 with cppcheck's addon over the generated C (every .c of a build):
findings per rule, each with the justification of .ci/misra_suppressions.txt (the
list CI accepts; .ci/static_analysis.sh fails on any other finding)."""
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


def count(folder: Path) -> dict[str, int]:
    """{finding id: count} of cppcheck + MISRA over folder/*.c."""
    exe = shutil.which("cppcheck")
    if exe is None:
        raise RuntimeError("cppcheck not found (Debian: apt install cppcheck)")
    srcs = sorted(str(p) for p in Path(folder).glob("*.c"))
    r = subprocess.run([exe, *ARGS, f"--template={TEMPLATE}", *srcs], capture_output=True, text=True,
                       timeout=1800)
    ids = Counter()
    for line in r.stderr.splitlines():
        parts = line.split(":")
        if len(parts) >= 5 and re.fullmatch(r"[\w.-]+", parts[3]):
            ids[parts[3]] += 1
    return dict(sorted(ids.items()))


def table(counts: dict[str, dict[str, int]], why: dict[str, str]) -> list[dict]:
    """One row per finding id over the precisions: counts, accepted, justification."""
    ids = sorted({i for c in counts.values() for i in c})
    return [dict(id=i, counts={p: c.get(i, 0) for p, c in counts.items()}, accepted=i in why,
                 justification=why.get(i, "")) for i in ids]
