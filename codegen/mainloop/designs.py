"""The main-loop designs of one configuration, computed once and passed on: the
stability gate checks them and build_model puts their numbers into the blocks."""
from __future__ import annotations

from dataclasses import dataclass

from ..config import Config
from . import kalman, lq


@dataclass(frozen=True)
class Designs:
    lq: dict          # lq.design(cfg): A, B, K, choice, ...
    observer: dict    # kalman.design(cfg): L, sampled observer, poles, ...


def compute(cfg: Config) -> Designs:
    return Designs(lq.design(cfg), kalman.design(cfg))
