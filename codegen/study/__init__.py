"""Studies: many closed-loop cases (Monte Carlo, grids, sample periods) on any executor.

    s = study.load("my_study.toml")      # or study.load() for the packaged example
    rows = study.run(s, n=200, executor=client.get_executor(), out="results/")
"""
from .engine import executor_for, run
from .spec import Study, load, parse

__all__ = ["Study", "load", "parse", "run", "executor_for"]
