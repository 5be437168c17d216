"""Stability gate: every loop the build generates is checked before anything is written.

* LQ main loop, with the gain in use (published or computed) on the configured
  suspension: eig(A - B K) in the open left half plane, and the sampled loop
  (state sampled, F_d = -K X held over T, ZOH of (A, B)) inside the unit circle.
  The force loop is taken as ideal here; its own sampled conditions are the next item.
* LQG observer, with the L in use: eig(A - L C) in the left half plane and the
  sampled observer Phi = expm((A - L C) T) the C runs inside the unit circle.
* The sampled force loop: codegen.sample_check's errors (kappa, c1 T, RK4 step).

A failure is a ConfigError naming the key to change (mainloop.K, mainloop.L, or
the one sample_check names) and the worst pole.  A suspension that differs from
the paper's with gain or observer = "published" keeps the paper's numbers as asked,
with a warning (StabilityWarning) giving the computed alternative's key.
"""
from __future__ import annotations

import warnings

import numpy as np

from .. import sample_check
from ..linear import LinearSystem
from ..config import Config, ConfigError, load as load_config
from . import designs as main_designs, kalman, lq


class StabilityWarning(UserWarning):
    """A published gain used on a rig it was not designed for (stable, but not optimal)."""


def _worst(poles: np.ndarray, discrete: bool) -> complex:
    poles = np.asarray(poles, dtype=complex)
    return complex(poles[np.argmax(np.abs(poles) if discrete else poles.real)])


def _z(p: complex) -> str:
    return f"{p.real:.6g}{p.imag:+.6g}j"


def _key(choice: str, published: str, computed: str) -> str:
    return published if choice == "published" else computed


def check_lq(cfg: Config, design: dict | None = None) -> None:
    d = design or lq.design(cfg)
    A, B, K = d["A"], d["B"], d["K"]
    key = _key(d["choice"], "mainloop.K", "mainloop.gain")
    what = "the published gain K" if d["choice"] == "published" else "the computed LQ gain"
    p = _worst(np.linalg.eigvals(A - B @ K), discrete=False)
    if not (np.isfinite(p.real) and p.real < 0):
        raise ConfigError(f"{key}: {what} does not stabilise the configured suspension: "
                          f"closed-loop pole eig(A - B K) at {_z(p)} rad/s (need Re < 0)")
    T = float(cfg["sample"]["T"])
    Phi, Gam = LinearSystem(A, B, np.eye(A.shape[0]), np.zeros_like(B), ()).zoh(T)
    z = _worst(np.linalg.eigvals(Phi - Gam @ K), discrete=True)
    if not abs(z) < 1:
        raise ConfigError(f"{key}: {what} sampled at T = {T:g} s is unstable: pole of "
                          f"Phi - Gam K at z = {_z(z)}, |z| = {abs(z):.6g} (need |z| < 1)")


def check_observer(cfg: Config, design: dict | None = None) -> None:
    d = design or kalman.design(cfg)
    key = _key(d["choice"], "mainloop.L", "mainloop.Q")
    what = "the published observer gain L" if d["choice"] == "published" else "the computed Kalman gain"
    p = _worst(np.linalg.eigvals(d["A"] - d["L"] @ d["C"]), discrete=False)
    if not (np.isfinite(p.real) and p.real < 0):
        raise ConfigError(f"{key}: {what} gives an unstable observer: pole of A - L C at "
                          f"{_z(p)} rad/s (need Re < 0)")
    z = _worst(d["poles_sampled"], discrete=True)
    if not abs(z) < 1:
        raise ConfigError(f"{key}: the sampled observer Phi = expm((A - L C) T) at T = {d['T']:g} s "
                          f"is unstable: pole at z = {_z(z)}, |z| = {abs(z):.6g} (need |z| < 1)")


def check_force_loop(cfg: Config, laws=None) -> None:
    errors = [f for f in sample_check.findings(cfg, laws) if f.severity == "error"]
    if errors:
        raise ConfigError(f"{errors[0].key}: " + "; ".join(f.message for f in errors))


def warn_published_on_other_rig(cfg: Config) -> list[str]:
    """Warnings for published numbers kept on a suspension other than the paper's."""
    paper = load_config()["suspension"]
    changed = [k for k in paper if cfg["suspension"][k] != paper[k]]
    if not changed:
        return []
    out = []
    m = cfg["mainloop"]
    rig = ", ".join(f"suspension.{k}" for k in changed)
    if m["gain"] == "published":
        out.append(f"mainloop.gain: \"published\" keeps the paper's K although {rig} differ(s) from "
                   "the paper's rig; set gain = \"computed\" for the LQ gain of this rig")
    if m["observer"] == "published":
        out.append(f"mainloop.observer: \"published\" keeps the paper's L although {rig} differ(s) "
                   "from the paper's rig; set observer = \"computed\" for this rig's Kalman gain")
    for msg in out:
        warnings.warn(msg, StabilityWarning, stacklevel=2)
    return out


def gate(cfg: Config, laws=None) -> main_designs.Designs:
    """All checks, in the order a user fixes them: force loop, main loop, observer.
    Returns the main-loop designs it checked, for build_model (designed once)."""
    check_force_loop(cfg, laws)
    try:
        d = main_designs.compute(cfg)
    except ConfigError as exc:
        raise ConfigError(f"suspension: the main-loop design fails for the configured rig: {exc}") from None
    check_lq(cfg, d.lq)
    check_observer(cfg, d.observer)
    warn_published_on_other_rig(cfg)
    return d
