#!/usr/bin/env python3
"""Run a bare-metal mps2-an386 ELF under QEMU with the insn_count plugin.

Library use::

    from run_count import count_instructions
    r = count_instructions("example.elf", "libinsncount.so", n_windows_expected=1)
    r["insns"], r["windows"], r["stdout"], r["returncode"]

CLI::

    python3 run_count.py [--plugin libinsncount.so] [--windows N] [--json]
                         [--timeout S] [--mode tb|insn] ELF [-- extra qemu args]

Standard library only.  The marker addresses (bench_start / bench_stop)
are read with arm-none-eabi-nm; the plugin writes its result line to a
temporary file (out=...), and the program's semihosting console goes to a
temporary file through a QEMU chardev, so `stdout` is exactly what the
program printed.  QEMU is always killed after `timeout` seconds.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from typing import Dict, Iterable, Optional, Sequence, Tuple

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PLUGIN = os.path.join(HERE, "build", "libinsncount.so")   # make plugin
DEFAULT_NM = os.environ.get("ARM_NM", "arm-none-eabi-nm")
DEFAULT_QEMU = os.environ.get("QEMU", "qemu-system-arm")
DEFAULT_MACHINE = "mps2-an386"

_RESULT_RE = re.compile(r"^insns=(\d+) windows=(\d+)\s*$", re.M)


class CountError(RuntimeError):
    """QEMU run failed, timed out, or produced no/unexpected plugin output."""

    def __init__(self, msg: str, result: Optional[dict] = None):
        super().__init__(msg)
        self.result = result


def find_symbols(elf_path: str, names: Iterable[str], nm: str = DEFAULT_NM) -> Dict[str, int]:
    """Return {name: address} for defined symbols (Thumb bit cleared)."""
    wanted = set(names)
    out = subprocess.run([nm, "--defined-only", elf_path], check=True,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         universal_newlines=True, timeout=60).stdout
    found: Dict[str, int] = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[2] in wanted:
            addr = int(parts[0], 16) & ~1
            if parts[2] in found and found[parts[2]] != addr:
                raise CountError("symbol %s defined twice in %s" % (parts[2], elf_path))
            found[parts[2]] = addr
    missing = wanted - set(found)
    if missing:
        raise CountError("symbols not found in %s: %s" % (elf_path, ", ".join(sorted(missing))))
    return found


def find_markers(elf_path: str, start_sym: str = "bench_start", stop_sym: str = "bench_stop",
                 nm: str = DEFAULT_NM) -> Tuple[int, int]:
    syms = find_symbols(elf_path, (start_sym, stop_sym), nm=nm)
    return syms[start_sym], syms[stop_sym]


def count_instructions(elf_path: str, plugin_path: str = DEFAULT_PLUGIN,
                       n_windows_expected: Optional[int] = None,
                       extra_qemu_args: Sequence[str] = (), timeout: float = 120,
                       *, qemu: str = DEFAULT_QEMU, machine: str = DEFAULT_MACHINE,
                       nm: str = DEFAULT_NM, mode: str = "tb",
                       start_sym: str = "bench_start", stop_sym: str = "bench_stop",
                       cwd: Optional[str] = None, per_window: bool = False,
                       cost_table: Optional[str] = None) -> dict:
    """Run `elf_path` under QEMU with the insn_count plugin.

    Returns a dict with keys:
      insns       instructions counted inside all windows (int)
      windows     number of windows opened (int)
      stdout      the program's semihosting console output (str)
      returncode  QEMU's exit status = the program's exit code (int)
      warnings    plugin warnings (window open at exit, stray stop, re-arm),
      stderr      QEMU's own stderr, start/stop marker addresses,
      window_insns (list of per-window counts, only if per_window=True),
      window_cycles, window_fetches (per window: cycles without wait states and
                  fetches that pay them; only with cost_table, the plugin's
                  cost=FILE, "ADDR SIZE BASE TAKEN LS LIT" per line),
      cmd         the QEMU command line used.
    Raises CountError on timeout, missing plugin output, or when
    n_windows_expected is given and differs from the measured count.
    `cwd` is QEMU's working directory (semihosting file paths are relative
    to it); default: the current directory.
    """
    elf_path = os.path.abspath(elf_path)
    plugin_path = os.path.abspath(plugin_path)
    if not os.path.isfile(elf_path):
        raise CountError("no such ELF: %s" % elf_path)
    if not os.path.isfile(plugin_path):
        raise CountError("no such plugin: %s (run `make plugin`)" % plugin_path)
    if shutil.which(qemu) is None and not os.path.isfile(qemu):
        raise CountError("QEMU not found: %s" % qemu)
    start, stop = find_markers(elf_path, start_sym, stop_sym, nm=nm)

    with tempfile.TemporaryDirectory(prefix="insncount.") as tmp:
        out_file = os.path.join(tmp, "count.txt")
        wout_file = os.path.join(tmp, "windows.txt")
        console_file = os.path.join(tmp, "console.txt")
        for p in (out_file, wout_file, console_file):
            if "," in p:
                raise CountError("temporary path contains ',': %s" % p)
        plugin_arg = "%s,start=0x%x,stop=0x%x,out=%s,mode=%s" % (
            plugin_path, start, stop, out_file, mode)
        if per_window:
            plugin_arg += ",wout=%s" % wout_file
        cout_file = os.path.join(tmp, "cycles.txt")
        if cost_table is not None:
            if "," in cost_table:
                raise CountError("cost table path contains ',': %s" % cost_table)
            plugin_arg += ",cost=%s,cout=%s" % (os.path.abspath(cost_table), cout_file)
        cmd = [qemu, "-M", machine, "-nographic",
               "-chardev", "file,id=semihost0,path=%s" % console_file,
               "-semihosting-config", "enable=on,target=native,chardev=semihost0",
               "-kernel", elf_path,
               "-plugin", plugin_arg]
        cmd += list(extra_qemu_args)

        proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, cwd=cwd, universal_newlines=True,
                                start_new_session=True)
        try:
            q_out, q_err = proc.communicate(timeout=timeout)
            timed_out = False
        except subprocess.TimeoutExpired:
            proc.kill()
            q_out, q_err = proc.communicate()
            timed_out = True

        console = _read(console_file)
        result = {
            "insns": None,
            "windows": None,
            "stdout": console + (q_out or ""),
            "returncode": proc.returncode,
            "stderr": q_err or "",
            "start": start,
            "stop": stop,
            "cmd": cmd,
        }
        if timed_out:
            raise CountError("QEMU timed out after %gs running %s" % (timeout, elf_path), result)

        m = _RESULT_RE.search(_read(out_file))
        if not m:
            raise CountError("no plugin result (qemu rc=%s): %s" % (proc.returncode,
                                                                   result["stderr"].strip()),
                             result)
        result["warnings"] = [l for l in _read(out_file).splitlines() if "warning" in l]
        result["insns"] = int(m.group(1))
        result["windows"] = int(m.group(2))
        if per_window:
            result["window_insns"] = [int(x) for x in _read(wout_file).split()]
        if cost_table is not None:
            pairs = [line.split() for line in _read(cout_file).splitlines() if line.strip()]
            result["window_cycles"] = [int(a) for a, _ in pairs]
            result["window_fetches"] = [int(b) for _, b in pairs]

    if n_windows_expected is not None and result["windows"] != n_windows_expected:
        raise CountError("expected %d window(s), got %d" % (n_windows_expected, result["windows"]),
                         result)
    return result


def _read(path: str) -> str:
    try:
        with open(path, "r", errors="replace") as f:
            return f.read()
    except FileNotFoundError:
        return ""


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("elf")
    ap.add_argument("qemu_args", nargs="*", help="extra QEMU arguments (after --)")
    ap.add_argument("--plugin", default=DEFAULT_PLUGIN)
    ap.add_argument("--windows", type=int, default=None, help="expected number of windows")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--mode", choices=("tb", "insn"), default="tb")
    ap.add_argument("--per-window", action="store_true", help="also report per-window counts")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    ap.add_argument("--cwd", default=None, help="QEMU working directory (semihosting files)")
    a = ap.parse_args(argv)
    try:
        r = count_instructions(a.elf, a.plugin, a.windows, a.qemu_args, a.timeout,
                               mode=a.mode, cwd=a.cwd, per_window=a.per_window)
    except CountError as e:
        sys.stderr.write("run_count: %s\n" % e)
        if e.result:
            sys.stderr.write(e.result.get("stdout", ""))
            sys.stderr.write(e.result.get("stderr", ""))
        return 3
    if a.json:
        print(json.dumps(r, indent=2, sort_keys=True))
    else:
        sys.stdout.write(r["stdout"])
        if r["stderr"]:
            sys.stderr.write(r["stderr"])
        for w in r["warnings"]:
            sys.stderr.write(w + "\n")
        print("insns=%d windows=%d returncode=%d" % (r["insns"], r["windows"], r["returncode"]))
        if a.per_window:
            print("window_insns=%s" % " ".join(map(str, r["window_insns"])))
    return r["returncode"]


if __name__ == "__main__":
    sys.exit(main())
