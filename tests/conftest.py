import os
import shutil
from pathlib import Path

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


def have(tool: str) -> bool:
    return shutil.which(tool) is not None


STRICT_GCC = ["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion",
              "-Wdouble-promotion", "-Wshadow", "-Werror"]
STRICT_CLANG = ["clang", "-std=c99", "-Wall", "-Wextra", "-Werror"]
