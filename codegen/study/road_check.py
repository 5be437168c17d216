"""The chunked road's accuracy and memory, as docs/study.md reports them:

    python -m codegen.study.road_check [--memory SECONDS]

The realised Welch PSD of 2000 s of exogenous.BandWhite (class C at 20 m/s, T = 2 ms)
against the ISO 8608 level, the band-pass's |H|^2, and (--memory) the peak RSS of
one lqg_marc case of that many seconds with the FFT road and with the chunked one,
each in a fresh process.
"""
from __future__ import annotations

import argparse
import subprocess
import sys

import numpy as np


def psd_report() -> str:
    from scipy.signal import sosfreqz
    from .. import exogenous as S
    level, T = S.iso8608_velocity_psd("C", 20.0), 2e-3
    lo, hi = (b * 20.0 for b in S.ISO8608_BAND)
    g = S.BandWhite(level, lo, hi, T, np.random.default_rng(3))
    w, h = sosfreqz(g.sos, worN=2 ** 20, fs=1 / T)
    H2 = abs(h) ** 2
    out = []
    for a, b in ((lo, hi), (0.5, 30.0), (1.0, 15.0)):
        k = (w >= a) & (w <= b)
        out.append(f"|H|^2 over {a:g}-{b:g} Hz: min {H2[k].min():.4f}, mean {H2[k].mean():.4f}")
    out.append(f"|H|^2 at 2 x {hi:g} Hz: {H2[np.searchsorted(w, 2 * hi)]:.4f}, "
               f"at {lo / 2:g} Hz: {H2[np.searchsorted(w, lo / 2)]:.4f}")
    y = np.concatenate([g.next(4096) for _ in range(1_000_000 // 4096)])      # 2000 s
    f, P = S.psd(y, T, nperseg=2 ** 14)
    out.append("Welch / level per octave (2000 s): " + ", ".join(
        f"{a:g}-{2 * a:g} Hz {P[(f >= a) & (f < 2 * a)].mean() / level:.3f}" for a in (0.5, 1, 2, 4, 8, 16)))
    out.append(f"variance {y.var():.5f} (m/s)^2; level |H|^2 integrated {np.trapezoid(level * H2, w):.5f}; "
               f"level (hi - lo) {level * (hi - lo):.5f}")
    return "\n".join(out)


def _case(road: str, duration: float) -> str:
    import resource
    import time
    from . import engine, kernel, spec
    if road == "fft":
        kernel.ROAD_FFT_SECONDS = float("inf")
    s = spec.parse(f"[study]\ncontrollers = [\"lqg_marc\"]\nduration = {duration!r}\nseed = 1\nn = 1\n",
                   "long.toml")
    engine.prepare(s)
    engine.run(spec.parse(s.text.replace(f"duration = {duration!r}", "duration = 1.0"), "warm.toml"))
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024
    t = time.process_time()
    engine.run(s)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024
    return (f"{road} road, one {duration:g} s lqg_marc case: peak RSS {before} MB before it, "
            f"{after} MB after; CPU {time.process_time() - t:.2f} s")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m codegen.study.road_check")
    ap.add_argument("--memory", type=float, metavar="SECONDS", help="also the peak RSS of a case this long")
    ap.add_argument("--case", nargs=2, metavar=("ROAD", "SECONDS"), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.case:
        print(_case(a.case[0], float(a.case[1])))
        return 0
    print(psd_report())
    if a.memory:
        for road in ("fft", "chunked"):
            r = subprocess.run([sys.executable, "-m", "codegen.study.road_check", "--case", road, str(a.memory)],
                               capture_output=True, text=True, check=True)
            print(r.stdout.strip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
