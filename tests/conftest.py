import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from codegen import binding, config, generate

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def cfg():
    return config.load()


@pytest.fixture(scope="session")
def model(cfg):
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


STRICT_GCC = ["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion",
              "-Wdouble-promotion", "-Wshadow", "-Werror"]
STRICT_CLANG = ["clang", "-std=c99", "-Wall", "-Wextra", "-Werror"]
