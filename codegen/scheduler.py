"""The --scheduler option's forms, checked without importing or contacting
anything (the study engine turns a checked one into an executor):
serial, processes:K, local:K (Dask LocalCluster) or tcp://HOST:PORT."""
from __future__ import annotations

from .config import ConfigError

SCHEDULERS = "serial, processes:K, local:K or tcp://HOST:PORT"


MAX_WORKERS = 64            # local worker processes (processes:K, local:K)


def workers(spec: str, prefix: str) -> int:
    text = spec[len(prefix):]
    k = int(text) if text.isascii() and text.isdigit() and len(text) < 6 else 0
    if not 1 <= k <= MAX_WORKERS:
        raise ConfigError(f"--scheduler: {prefix}K needs a worker count K in 1..{MAX_WORKERS}, "
                          f"got {spec[:60]!r}")
    return k


def check_scheduler(spec: str) -> str:
    """The --scheduler text checked by its form alone (nothing imported, nothing
    contacted): serial, processes:K, local:K or tcp://HOST:PORT."""
    if spec == "serial":
        return spec
    for prefix in ("processes:", "local:"):
        if spec.startswith(prefix):
            workers(spec, prefix)
            return spec
    if spec.startswith("tcp://"):
        from urllib.parse import urlsplit
        bad = f"--scheduler: {spec[:80]!r} is not tcp://HOST:PORT (a host name or address, a port 1..65535)"
        try:
            u = urlsplit(spec)
            port = u.port
        except ValueError:
            raise ConfigError(bad) from None
        if (not u.hostname or port is None or not 1 <= port <= 65535 or u.path not in ("", "/")
                or u.query or u.fragment or u.username or u.password or any(c.isspace() for c in spec)):
            raise ConfigError(bad)
        return spec
    raise ConfigError(f"--scheduler: must be {SCHEDULERS}, got {spec[:80]!r}")
