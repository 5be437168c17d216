"""The optional extras (pyproject.toml): a command that needs one says so at once,
before any loading, with the install line for a wheel and for a clone."""
from __future__ import annotations

import importlib.util
import shutil
import sys
import sysconfig
from pathlib import Path

from .config import ConfigError


def missing(modules: list[str]) -> list[str]:
    """The modules of the list that are not installed (found without importing them)."""
    return [m for m in modules if importlib.util.find_spec(m) is None]


def install_line(extra: str) -> str:
    return (f"pip install 'marc-codegen[{extra}]' (from a clone of the repository: "
            f"pip install -e '.[{extra}]')")


def require(extra: str, modules: list[str], what: str, hint: str = "") -> None:
    """ConfigError naming what needs the extra, the missing modules and the install line."""
    gone = missing(modules)
    if gone:
        raise ConfigError(f"{what}: needs {', '.join(gone)} (the '{extra}' extra), not installed: "
                          f"{install_line(extra)}" + (f"; {hint}" if hint else ""))


def for_scheduler(spec: str) -> None:
    """The --scheduler's form (checked at once, codegen.study.engine), then its extra:
    local:K and tcp:// need Dask (the study extra); serial and processes:K do not."""
    from .scheduler import check_scheduler
    check_scheduler(spec)
    if spec.startswith(("local:", "tcp://")):
        require("study", ["distributed"], f"--scheduler {spec[:40]}")


def script(name: str) -> str | None:
    """The executable an extra's PyPI package installs (a2ltool, gcovr): beside this
    interpreter first (a venv that is not activated), else on PATH; None if absent."""
    for folder in (sysconfig.get_path("scripts"), str(Path(sys.executable).parent)):
        exe = Path(folder) / name
        if exe.is_file():
            return str(exe)
    return shutil.which(name)
