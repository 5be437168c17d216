import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from codegen import binding, config, generate, spec

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def cfg():
    return config.load()


@pytest.fixture(scope="session")
def model(cfg):
    """Every system of the spec; MARC_CODEGEN_SYSTEMS=a,b: only those (the mutation
    check runs one controller's tests on a model, and an extension, of that one)."""
    only = os.environ.get("MARC_CODEGEN_SYSTEMS")
    if only:
        return generate.build_model(cfg, tuple(spec.get(n) for n in only.split(",")))
    return generate.build_model(cfg)


@pytest.fixture(scope="session")
def ext(model):
    return binding.load(model)


def quarter_car_by_hand(p):
    """Eq. (1)-(3) written out by hand, X = [x_r - x_w, x_w', x_w - x_c, x_c']:
    X' = A X + B F + G x_r', Y = [x_w - x_c, x_w'', x_c''] = C X + D F (+ E x_r')."""
    ms, mus, ks, cs, kus, cus = (p[k] for k in ("m_s", "m_us", "k_s", "c_s", "k_us", "c_us"))
    A = np.array([[0, -1, 0, 0],
                  [kus / mus, -(cs + cus) / mus, -ks / mus, cs / mus],
                  [0, 1, 0, -1],
                  [0, cs / ms, ks / ms, -cs / ms]])
    B = np.array([[0], [-1 / mus], [0], [1 / ms]])
    G = np.array([[1], [cus / mus], [0], [0]])
    C = np.vstack([[0, 0, 1, 0], A[1], A[3]])
    D = np.array([[0], [-1 / mus], [1 / ms]])
    return A, B, G, C, D


def have(tool: str) -> bool:
    return shutil.which(tool) is not None


def need(*tools: str) -> None:
    """Skip the test unless every tool is on PATH (CI installs them all: a skip there fails
    the run unless .ci/allowed_skips.txt lists it)."""
    for t in tools:
        if not have(t):
            pytest.skip(f"{t} not installed")


STRICT_GCC = ["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion",
              "-Wdouble-promotion", "-Wshadow", "-Werror"]
STRICT_CLANG = ["clang", "-std=c99", "-Wall", "-Wextra", "-Werror"]


def unprivileged() -> tuple[str, ...]:
    """The command prefix that runs a process as a user whom mode bits bind: nothing for a
    plain user; as root (CI runs as root), setpriv to nobody where nobody can read this
    checkout and its interpreter, else root without the capabilities that override mode
    bits (a clone under /root, say).  Either way a read-only folder stays read-only."""
    if os.geteuid() != 0:
        return ()
    import subprocess
    import sys
    nobody = ("setpriv", "--reuid=65534", "--regid=65534", "--clear-groups")
    probe = subprocess.run([*nobody, sys.executable, "-c", "import codegen.cli"], cwd="/",
                           capture_output=True, env={**os.environ, "HOME": "/tmp"})
    if probe.returncode == 0:
        return nobody
    return ("setpriv", "--inh-caps=-all", "--bounding-set=-dac_override,-dac_read_search,-fowner")


# --- CI: no test skips unless the allow-list says why ---------------------------------------
# With MARC_CODEGEN_NO_SKIPS=1 (set by .ci/run) the session fails if a test skipped that is
# not in the allow-list (.ci/allowed_skips.txt: `node id  # reason`, a reason required).

ALLOWED_SKIPS = ROOT / ".ci" / "allowed_skips.txt"


def allowed_skips(path: Path) -> dict[str, str]:
    """{node id: reason}; a line without a reason is an error (a skip must say why)."""
    out = {}
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1) if path.exists() else ():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        node, _, reason = line.partition("#")
        if not reason.strip():
            raise ValueError(f"{path}:{n}: {node.strip()} has no reason (`node id  # reason`)")
        out[node.strip()] = reason.strip()
    return out


def unexpected_skips(skipped: list[str], allowed: dict[str, str]) -> list[str]:
    """The skipped node ids that the allow-list does not name (a parametrized test may be
    named without its [params])."""
    return [s for s in skipped if s not in allowed and s.split("[")[0] not in allowed]


_SKIPPED: list[str] = []


def pytest_runtest_logreport(report):
    if report.skipped:
        _SKIPPED.append(report.nodeid)


def pytest_sessionfinish(session, exitstatus):
    if os.environ.get("MARC_CODEGEN_NO_SKIPS") != "1":
        return
    path = Path(os.environ.get("MARC_CODEGEN_ALLOWED_SKIPS", ALLOWED_SKIPS))
    bad = unexpected_skips(_SKIPPED, allowed_skips(path))
    if bad:
        print(f"\nCI: {len(bad)} test(s) skipped that {path.name} does not allow: " + ", ".join(bad))
        session.exitstatus = 1
