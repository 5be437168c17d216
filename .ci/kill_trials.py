#!/usr/bin/env python3
"""kill -9 trials: `marc-codegen build` and `marc-codegen replay` killed at random
moments must leave the output either as it was or completely new, and the next
run must clean what the killed one left.

    python .ci/kill_trials.py [--build N] [--replay N] [--seed S]

Build: an output folder from a good build; each trial starts a build of another
valid configuration (a different output), SIGKILLs it after a random delay in
[0, 1.3 x a warm build's time] (some finish first), then checks that the folder's files match its manifest and are
all old or all new, and after a complete build, that no hidden stage is left.
Replay: a log of 2e5 rows; each trial SIGKILLs a replay to an existing output (after a
random delay in [0, a warm replay's time]),
checks that the output is the old or the new complete file, and that the next
replay leaves no temporary behind.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

CLI = [sys.executable, "-m", "codegen.cli"]


def _run(args, cwd):
    return subprocess.run(CLI + args, cwd=cwd, capture_output=True, text=True)


def _state(folder: Path) -> str:
    """'old'/'new' by the manifest digest; raises if files and manifest disagree."""
    m = json.loads((folder / "MANIFEST.json").read_text())
    for n, h in m["files"].items():
        if hashlib.sha256((folder / n).read_bytes()).hexdigest() != h:
            raise AssertionError(f"{folder}/{n} does not match its manifest")
    return m["config_sha256"]


def _kill_after(args, cwd, delay):
    p = subprocess.Popen(CLI + args, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(delay)
    p.send_signal(signal.SIGKILL)
    return p.wait()


def build_trials(n: int, rng: random.Random, tmp: Path) -> tuple[int, dict]:
    (tmp / "b.toml").write_text("[arc]\nc1 = 120.0\n")
    out = tmp / "gen"
    assert _run(["build", "--out", str(out)], tmp).returncode == 0
    old = _state(out)
    assert _run(["build", "--config", "b.toml", "--out", str(out)], tmp).returncode == 0
    new = _state(out)
    # the delays from a warm build's time (both extensions compiled, the reference runs'
    # digests kept), as every trial's build is: a cold first build's would let most
    # trials finish before the kill
    t0 = time.perf_counter()
    assert _run(["build", "--out", str(out)], tmp).returncode == 0        # back to old
    duration = time.perf_counter() - t0
    outcome = {"old": 0, "new": 0, "finished": 0}
    for _ in range(n):
        cfg = rng.choice([[], ["--config", "b.toml"]])
        rc = _kill_after(["build", *cfg, "--out", str(out)], tmp, rng.uniform(0, 1.3 * duration))
        s = _state(out)
        assert s in (old, new)
        outcome["finished" if rc == 0 else ("old" if s == old else "new")] += 1
    assert _run(["build", "--out", str(out)], tmp).returncode == 0
    left = [p.name for p in tmp.iterdir() if ".stage-" in p.name]
    assert not left, left
    return n, outcome


def replay_trials(n: int, rng: random.Random, tmp: Path) -> tuple[int, dict]:
    T = 2e-4
    k = np.arange(200000)
    with open(tmp / "log.csv", "w") as fh:
        fh.write("t,F_d,F,v_rel\n")
        for i in range(0, k.size, 20000):
            kk = k[i:i + 20000]
            rows = np.column_stack([kk * T, 800 * np.sin(kk * T * 12), 780 * np.sin(kk * T * 12 - .1),
                                    0.05 * np.cos(kk * T * 6)])
            fh.write("".join(",".join(repr(float(v)) for v in r) + "\n" for r in rows))
    args = ["replay", "--controller", "arc", "--input", "log.csv", "--output", "out.csv"]
    (tmp / "out.csv").write_text("old\n")
    assert _run(args[:-1] + ["ref.csv"], tmp).returncode == 0          # compiles the extension
    t0 = time.perf_counter()
    assert _run(args[:-1] + ["ref2.csv"], tmp).returncode == 0         # a warm run's time
    duration = time.perf_counter() - t0
    ref = (tmp / "ref.csv").read_bytes()
    assert (tmp / "ref2.csv").read_bytes() == ref
    outcome = {"old": 0, "new": 0}
    for _ in range(n):
        (tmp / "out.csv").write_text("old\n")
        _kill_after(args, tmp, rng.uniform(0, duration))
        got = (tmp / "out.csv").read_bytes()
        assert got in (b"old\n", ref), "replay output is neither the old nor the new file"
        outcome["old" if got == b"old\n" else "new"] += 1
    assert _run(args, tmp).returncode == 0 and (tmp / "out.csv").read_bytes() == ref
    left = [p.name for p in tmp.iterdir() if p.name.endswith(".tmp")]
    assert not left, left
    return n, outcome


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", type=int, default=10)
    ap.add_argument("--replay", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    os.environ.setdefault("MARC_CODEGEN_CACHE", tempfile.mkdtemp(prefix="marc-kill-cache-"))
    with tempfile.TemporaryDirectory(prefix="marc-kill-") as tmp:
        (Path(tmp) / "b").mkdir()
        (Path(tmp) / "r").mkdir()
        if a.build:
            n, o = build_trials(a.build, rng, Path(tmp) / "b")
            print(f"build: {n} kill -9 trials, output intact in all ({o['old']} old, {o['new']} new, "
                  f"{o['finished']} finished before the kill); no stage left after the next build")
        if a.replay:
            n, o = replay_trials(a.replay, rng, Path(tmp) / "r")
            print(f"replay: {n} kill -9 trials, output intact in all ({o['old']} old, {o['new']} new); "
                  "no temporary left after the next replay")
    return 0


if __name__ == "__main__":
    sys.exit(main())
