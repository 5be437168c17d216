"""The one bare-metal build path: sources + the Cortex-M4F runtime of bench/target
(start-up code, linker script for QEMU mps2-an386, semihosting, bench markers),
built by bench/target/Makefile with the flags of codegen/toolchain.py.

Used by the benchmark (instruction counts) and by PIL.  The runtime is package
data (codegen.harness.target); its folder is only read, everything built goes
to the caller's build folder.
"""
from __future__ import annotations

import shutil
import subprocess
from importlib import resources
from pathlib import Path

from . import toolchain

RUNTIME = Path(str(resources.files("codegen.harness.target")))
TOOLS = ("make", "arm-none-eabi-gcc", "arm-none-eabi-nm", "arm-none-eabi-size", "qemu-system-arm", "gcc")
QEMU = ("qemu-system-arm", "-M", "mps2-an386", "-nographic", "-semihosting-config",
        "enable=on,target=native")


def missing() -> str | None:
    """One line naming the first missing tool and its Debian package, or None."""
    for tool in TOOLS:
        if shutil.which(tool) is None:
            return toolchain.missing_tool(tool)
    return None


def _make(args: list[str], build: Path) -> None:
    cmd = ["make", "-s", "-C", str(RUNTIME), f"BUILD_DIR={build}", *toolchain.bare_metal_make_vars(), *args]
    subprocess.run(cmd, check=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                   universal_newlines=True, timeout=600)


def elf(app: str, sources: list[Path], cflags: list[str], build: Path) -> Path:
    """Link build/APP.elf from `sources` (objects in build/APP/) and the runtime; also
    builds the QEMU instruction-count plugin, build/libinsncount.so."""
    build = Path(build).resolve()
    _make(["plugin"], build)
    _make([f"APP_NAME={app}", f"APP_SRCS={' '.join(str(Path(s).resolve()) for s in sources)}",
           f"APP_CFLAGS={' '.join(cflags)}", "app"], build)
    return build / f"{app}.elf"


def prepare(build: Path) -> None:
    """The plugin and the runtime objects of a build folder, built once: after this,
    several harnesses can be built into the folder at the same time (each app has its
    own objects; only these are shared)."""
    _make(["plugin", "runtime"], Path(build).resolve())


def plugin(build: Path) -> Path:
    return Path(build).resolve() / "libinsncount.so"


IN_FILE, OUT_FILE = "m4_in.bin", "m4_out.bin"   # the harness's semihosting files
THETA_FILE = "m4_theta.bin"   # the bench's stress record: theta_hat set before each step


def controller_elf(files: dict[str, str], controller: str, work: Path, max_steps: int,
                   cflags: tuple[str, ...] = (), theta_record: bool = False,
                   step: str | None = None, extra_sources: tuple[Path, ...] = (),
                   build: Path | None = None, app: str | None = None) -> Path:
    """The one Cortex-M4F harness (templates/m4_main.c.jinja) for `controller`, with
    the generated float sources written to work/gen: work/build/<controller>_m4.elf.
    Run it with work/ as QEMU's working directory after writing work/m4_in.bin (and,
    with theta_record, work/m4_theta.bin: one float32 theta_hat per row, set into the
    state before each step, so the projection's tails are driven).  `step`, linked
    from `extra_sources`, replaces <controller>_step (the bench's hand-written floor).
    build, app: another build folder (one shared by several harnesses builds the
    runtime and the plugin once) and the harness's name in it (default <controller>_m4)."""
    from .render import render
    gen = Path(work) / "gen"
    gen.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        if name.endswith((".c", ".h")):
            (gen / name).write_text(text, encoding="utf-8")
    main = gen / "m4_main.c"
    main.write_text(render("m4_main.c.jinja", n=controller, max_steps=max_steps,
                           theta_record=theta_record, step=step or f"{controller}_step"),
                    encoding="utf-8")
    return elf(app or f"{controller}_m4", [gen / f"{controller}.c", *extra_sources, main],
               [f"-I{gen}", *cflags], Path(build) if build is not None else Path(work) / "build")


def object_of(work: Path, controller: str, build: Path | None = None, app: str | None = None) -> Path:
    """The controller's object in controller_elf's build (for nm, size, .su)."""
    folder = Path(build) if build is not None else Path(work) / "build"
    return folder.resolve() / (app or f"{controller}_m4") / f"{controller}.o"
