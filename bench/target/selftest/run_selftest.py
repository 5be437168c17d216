#!/usr/bin/env python3
"""Self-test of bench/target: build, run and check the runtime + plugin.

    python3 bench/target/selftest/run_selftest.py

Checks: example determinism and scaling, tb vs insn plugin modes,
single precision, semihosting file read/write (bit-exact vs host),
exit-status propagation, fault -> exit 131, multi-window counting,
the QEMU timeout.  Standard library only.
"""
import math
import os
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TARGET = os.path.dirname(HERE)
sys.path.insert(0, TARGET)
from run_count import CountError, count_instructions, find_symbols  # noqa: E402

BUILD = os.path.join(TARGET, "build")        # the Makefile's default BUILD_DIR
PLUGIN = os.path.join(BUILD, "libinsncount.so")


def make(*args):
    subprocess.run(["make", "-s", "-C", TARGET] + list(args), check=True,
                   stdout=subprocess.DEVNULL)


def f32(v):
    return struct.unpack("<f", struct.pack("<f", v))[0]


def check(cond, msg):
    print(("ok   " if cond else "FAIL ") + msg)
    if not cond:
        sys.exit(1)


def main():
    make("plugin")

    # --- example: determinism, linearity, modes ---------------------------
    counts = {}
    for n in (100, 200):
        make("example", "EXAMPLE_N=%d" % n)
        elf = os.path.join(BUILD, "example.elf")
        a = count_instructions(elf, PLUGIN, n_windows_expected=1)
        b = count_instructions(elf, PLUGIN, n_windows_expected=1)
        c = count_instructions(elf, PLUGIN, n_windows_expected=1, mode="insn")
        check(a["returncode"] == 0 and "check=ok" in a["stdout"],
              "example N=%d exits 0: %r" % (n, a["stdout"].strip()))
        check(a["insns"] == b["insns"] == c["insns"],
              "example N=%d deterministic, tb == insn mode: %d %d %d"
              % (n, a["insns"], b["insns"], c["insns"]))
        counts[n] = a["insns"]
    ratio = counts[200] / counts[100]
    check(1.8 < ratio < 2.2, "N=200/N=100 ratio %.3f" % ratio)
    make("check-single-precision")
    make("example", "EXAMPLE_N=100")

    # --- selftest app through APP_SRCS --------------------------------------
    src = os.path.join(HERE, "semihost_selftest.c")
    make("APP_NAME=selftest", "APP_SRCS=%s" % src, "APP_CFLAGS=-DSELFTEST=1",
         "app")
    elf = os.path.join(BUILD, "selftest.elf")

    xs = [f32(0.5 + 1.37 * i) for i in range(64)] + [0.0, f32(1e-30), 4.0]

    def run(exit_code=0, action=0, **kw):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "selftest_in.bin"), "wb") as f:
                f.write(struct.pack("<4I", 0x48434E42, len(xs), exit_code, action))
                f.write(struct.pack("<%df" % len(xs), *xs))
            r = count_instructions(elf, PLUGIN, cwd=d, per_window=True, **kw)
            outp = os.path.join(d, "selftest_out.bin")
            ys = None
            if os.path.exists(outp):
                with open(outp, "rb") as f:
                    data = f.read()
                ys = list(struct.unpack("<%df" % (len(data) // 4), data))
            return r, ys

    r, ys = run(n_windows_expected=len(xs))
    check(r["returncode"] == 0, "selftest exit 0: %r" % r["stdout"].strip())
    want = [f32(2.0 * f32(math.sqrt(x))) for x in xs]
    check(ys is not None and [struct.pack("<f", y) for y in ys] ==
          [struct.pack("<f", y) for y in want],
          "semihosting read/write round trip, bit-exact vs host (%d values)" % len(xs))
    check("i32=-2147483648 u64=18446744073709551615 i64=-9223372036854775808 "
          "hex64=0123456789abcdef" in r["stdout"], "integer/hex formatting")
    w = r["window_insns"]
    check(len(w) == len(xs) and sum(w) == r["insns"],
          "per-window counts: %d windows, sum %d == total, distinct values %s"
          % (len(w), sum(w), sorted(set(w))))

    r, _ = run(exit_code=42)
    check(r["returncode"] == 42, "exit status 42 propagated (got %r)" % r["returncode"])

    r, _ = run(action=1)
    pc = int(r["stdout"].split("pc=0x")[1].split()[0], 16) if "pc=0x" in r["stdout"] else -1
    main_addr = find_symbols(elf, ["main"])["main"]
    check(main_addr <= pc < main_addr + 0x200, "fault pc 0x%x is inside main (0x%x)" % (pc, main_addr))
    check(r["returncode"] == 131 and "unexpected exception 3" in r["stdout"],
          "UDF -> HardFault report, exit 131 (got %r, %r)"
          % (r["returncode"], r["stdout"].strip().splitlines()[-1:]))

    # --- timeout: "-S" keeps the CPU stopped, so QEMU would never exit --------
    try:
        count_instructions(elf, PLUGIN, timeout=3, extra_qemu_args=["-S"])
        check(False, "timeout raised")
    except CountError as e:
        check("timed out" in str(e), "QEMU killed after timeout: %s" % e)

    print("all selftests passed")


if __name__ == "__main__":
    main()
