"""What is on disk: a generated folder checked against its MANIFEST.json.

`marc-codegen verify --out DIR` first compares every file the manifest lists
with its sha256 (an edited, missing or unreadable file is named: exit 1), then
compiles those very files and runs the closed-loop check (cli.cmd_verify).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import emit_c, publish
from .config import Config, ConfigError


@dataclass
class Disk:
    folder: Path
    manifest: dict
    files: dict[str, str] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)

    @property
    def precision(self) -> str:
        p = self.manifest.get("precision", "double")
        if p not in emit_c.PRECISIONS:
            raise ConfigError(f"{self.folder / publish.MANIFEST}: precision: unknown {p!r}")
        return p


def check_hashes(folder: Path) -> Disk:
    folder = Path(folder)
    if not folder.is_dir():
        raise ConfigError(f"--out: {folder}: no such folder")
    try:
        m = publish.read_manifest(folder)
    except publish.PublishError as exc:
        raise ConfigError(str(exc)) from None
    if m is None:
        raise ConfigError(f"--out: {folder}: no {publish.MANIFEST}; not a folder marc-codegen wrote")
    disk = Disk(folder, m)
    for name, want in sorted(m["files"].items()):
        p = folder / name
        if p.exists() and not p.is_file():     # a FIFO would block a read: never opened
            disk.problems.append(f"{p}: not a regular file (listed in {publish.MANIFEST})")
            continue
        try:
            data = p.read_bytes()
        except FileNotFoundError:
            disk.problems.append(f"{p}: missing (listed in {publish.MANIFEST})")
            continue
        except OSError as exc:
            disk.problems.append(f"{p}: unreadable ({exc.strerror or exc})")
            continue
        if publish.digest(data) != want:
            disk.problems.append(f"{p}: differs from {publish.MANIFEST} (edited after the build; "
                                 "regenerate with `marc-codegen build`)")
            continue
        disk.files[name] = data.decode("utf-8")
    return disk


def check_config(disk: Disk, cfg: Config) -> None:
    """The configuration given must be the one the folder was built from."""
    from .generate import config_digest
    want = disk.manifest.get("config_sha256")
    if want is not None and want != config_digest(cfg):
        raise ConfigError(f"--config: {disk.folder}/ was built from another configuration "
                          f"(sha256 {want[:16]}, this one {config_digest(cfg)[:16]}); pass its --config")
