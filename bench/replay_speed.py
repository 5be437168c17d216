"""Replay throughput: the C reader/writer (codegen/fastcsv) against the previous
pure numpy/repr path, on one generated log, outputs compared byte for byte.

    python -m codegen.harness.replay_speed [--rows 1000000] [--controller arc] [--log PATH]

--log also keeps the generated log there (for timing the CLI on it).

The previous path is the one replay.py still takes for logs that are not plain
(np.fromstring, then row by row) with the `"%r"` formatter it used before; both
runs write the same bytes or the script says so.  Prints wall and CPU time; the
machine's load shows in wall time only."""
from __future__ import annotations

import argparse
import hashlib
import tempfile
import time
from pathlib import Path
from unittest import mock

import numpy as np

from codegen import binding, config, fastcsv, generate, replay


def write_log(path: Path, n: int, T: float) -> None:
    """t, F_d, F, v_rel: a 3 Hz force demand and a tracking force with noise (full digits)."""
    rng = np.random.default_rng(1)
    with path.open("wb") as fh:
        fh.write(b"t,F_d,F,v_rel\n")
        for k0 in range(0, n, 100_000):
            k = np.arange(k0, min(n, k0 + 100_000))
            U = np.column_stack([600 * np.sin(2 * np.pi * 3 * k * T) + rng.normal(0, 5, k.size),
                                 580 * np.sin(2 * np.pi * 3 * k * T - 0.1) + rng.normal(0, 5, k.size),
                                 0.05 * np.cos(2 * np.pi * k * T)])
            fh.write(fastcsv.rows(U, k0, T))


def _old_rows(Y: np.ndarray, k0: int, T: float) -> bytes:
    """replay.py's formatter before fastcsv (commit 99fce4e)."""
    fmt = ",".join(["%r"] * (1 + Y.shape[1])) + "\n"
    tk = (np.arange(k0, k0 + len(Y)) * T).tolist()
    return "".join(fmt % (tt, *row) for tt, row in zip(tk, Y.tolist())).encode("utf-8")


def _timed(ext, controller: str, log: Path, out: Path) -> tuple[int, float, float, str]:
    w, c = time.perf_counter(), time.process_time()
    n = replay.replay(ext, controller, log, out)
    w, c = time.perf_counter() - w, time.process_time() - c
    return n, w, c, hashlib.sha256(out.read_bytes()).hexdigest()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--controller", default="arc", choices=("arc", "marc"))
    ap.add_argument("--log", type=Path, help="write the generated log here and keep it")
    args = ap.parse_args(argv)
    ext = binding.load(generate.build_model(config.load(None)))
    T = binding.Controller(ext, args.controller).params["T"]
    with tempfile.TemporaryDirectory() as tmp:
        log, out = args.log or Path(tmp) / "log.csv", Path(tmp) / "out.csv"
        write_log(log, args.rows, T)
        fastcsv.parse(b"0\n", 1)                       # build/load the helper outside the timing
        n, w_new, c_new, h_new = _timed(ext, args.controller, log, out)
        with mock.patch.object(fastcsv, "parse", lambda block, ncols: None), \
             mock.patch.object(fastcsv, "rows", _old_rows):
            _, w_old, c_old, h_old = _timed(ext, args.controller, log, out)
    print(f"replay {args.controller}, {n} rows {T:g} s apart:")
    print(f"  fastcsv (C reader/writer): {w_new:.2f} s = {n / w_new:.3g} rows/s wall, "
          f"{n / c_new:.3g} rows/s CPU")
    print(f"  previous (numpy + repr):   {w_old:.2f} s = {n / w_old:.3g} rows/s wall, "
          f"{n / c_old:.3g} rows/s CPU")
    print(f"  ratio {w_old / w_new:.1f}x wall, {c_old / c_new:.1f}x CPU; "
          f"outputs byte-identical: {h_new == h_old}")
    return 0 if h_new == h_old else 1


if __name__ == "__main__":
    raise SystemExit(main())
