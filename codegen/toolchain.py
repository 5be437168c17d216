"""Every compiler flag the project uses, in one place.

The cffi binding, the host benchmark harness, the generated Makefile and
CMakeLists.txt, the bare-metal runtime (bench/target) that PIL and the
Cortex-M4F benchmark build with, and the fuzz script all read these tuples, so a
flag changed here changes every build that must agree on it.

BITEXACT is what makes the generated C round like the CasADi reference: no FMA
contraction, no value-changing optimisation.  It is part of every build.
"""
from __future__ import annotations

import functools
import os
import shlex
import shutil
import subprocess
import sysconfig

# Each C statement rounds as written (verify.py's bit-exact check relies on it).
BITEXACT = ("-ffp-contract=off", "-fno-fast-math")
STD = ("-std=c99",)
OPT = ("-O2",)
# The warnings the generated C is clean under (tests build it with -Werror).
STRICT = ("-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wdouble-promotion", "-Wshadow")
# One section per function and object, so the linker drops what is unused.
SECTIONS = ("-ffunction-sections", "-fdata-sections")

# Host: the cffi extension and the C benchmark harness (the same flags, so the
# harness times exactly the code that was verified).
HOST = STD + OPT + BITEXACT

# Cortex-M4F: Thumb-2, hard-float ABI, single-precision FPU.
M4F_ARCH = ("-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16")
M4F = M4F_ARCH + STD + OPT + BITEXACT + SECTIONS
M4F_CROSS = "arm-none-eabi-"
# Bare-metal link on QEMU mps2-an386 (bench/target: own start-up code, newlib-nano).
M4F_LDFLAGS = M4F_ARCH + ("-nostartfiles", "--specs=nano.specs", "-Wl,--gc-sections")
M4F_LDLIBS = ("-Wl,--start-group", "-lm", "-lc", "-lnosys", "-lgcc", "-Wl,--end-group")

# libFuzzer + sanitizers (fuzz/run_fuzz.sh, clang).
FUZZ = STD + ("-g", "-O1") + BITEXACT + ("-fsanitize=fuzzer,address,undefined",
                                         "-fno-sanitize-recover=all")

# The Debian package that provides each external tool, for one-line "missing" messages.
DEBIAN_PACKAGE = {
    "gcc": "gcc", "cc": "gcc", "make": "make", "cmake": "cmake", "valgrind": "valgrind",
    "arm-none-eabi-gcc": "gcc-arm-none-eabi", "arm-none-eabi-nm": "binutils-arm-none-eabi",
    "arm-none-eabi-size": "binutils-arm-none-eabi", "qemu-system-arm": "qemu-system-arm",
    "clang": "clang",
}


class ToolchainError(RuntimeError):
    """No usable C compiler; the message names it and what to install (exit 2)."""


def compiler() -> list[str]:
    """The host C compiler, the one choice every host build makes (cffi through
    setuptools, the FMU, the bench harness): $CC (it may hold a launcher, e.g.
    "ccache gcc"), else the interpreter's CC."""
    cc = os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc"
    return shlex.split(cc)


@functools.lru_cache(maxsize=8)
def compiler_identity(cc: tuple[str, ...]) -> str:
    """First line of `cc --version`: part of the cache key, and the missing-compiler check."""
    exe = shutil.which(cc[0]) if cc else None
    if exe is None:
        raise ToolchainError(f"CC: C compiler {cc[0] if cc else '(none)'!r} not found; install one "
                             "(Debian/Ubuntu: apt-get install gcc) or set CC")
    try:
        r = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError) as exc:
        raise ToolchainError(f"CC: {exe} cannot be run ({exc})") from None
    return exe + ": " + (r.stdout.splitlines() or ["?"])[0].strip()


def join(flags: tuple[str, ...]) -> str:
    return " ".join(flags)


def missing_tool(tool: str) -> str:
    """One line naming a missing tool and the Debian package that provides it."""
    return f"{tool} not found (Debian: apt install {DEBIAN_PACKAGE.get(tool, tool)})"


def bare_metal_make_vars() -> list[str]:
    """Variables that make bench/target/Makefile compile with the flags above."""
    return [f"ARCH_FLAGS={join(M4F_ARCH)}", f"OPT={join(OPT)}", f"C_STD={join(STD)}",
            f"FP_FLAGS={join(BITEXACT)}", "WARN=-Wall -Wextra -Wdouble-promotion"]


def template_context() -> dict[str, str]:
    """The flags as the generated Makefile and CMake files spell them."""
    return dict(tc_std=join(STD), tc_opt=join(OPT), tc_warn=join(STRICT), tc_fp=join(BITEXACT),
                tc_sections=join(SECTIONS), tc_m4f_arch=join(M4F_ARCH), tc_cross=M4F_CROSS)


def main() -> None:   # `python -m codegen.toolchain fuzz`: flags for shell scripts
    import sys
    names = {"host": HOST, "strict": STRICT, "m4f": M4F, "fuzz": FUZZ, "bitexact": BITEXACT}
    print(join(names[sys.argv[1]]) if len(sys.argv) == 2 and sys.argv[1] in names
          else f"usage: python -m codegen.toolchain {{{','.join(names)}}}")


if __name__ == "__main__":
    main()
