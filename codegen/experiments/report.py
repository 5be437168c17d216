"""The Markdown report: each claim of the paper beside the reproduced number.

The experiments' results (the JSON dict runner.py writes) become an `Experiments`
(results.py) here, and templates/REPORT.md.jinja renders it through the one
render helper; the helpers below format single values.
"""
from __future__ import annotations

from .. import render
from .metrics import fmt_bands
from .results import Experiments


def _hz(x) -> str:
    return "n/a (not below -3 dB in the swept range)" if x is None else f"{x:.2f} Hz"


def _bands(b) -> str:
    return fmt_bands([tuple(x) for x in b])


def _pct(x) -> str:
    return "-" if x is None else f"{100 * x:.0f} %"


def _yn(x) -> str:
    return "-" if x is None else "yes" if x else "**no**"


def _n(x, fmt=".3g") -> str:
    return "n/a" if x is None else format(x, fmt)


def _render(template: str, r: dict | Experiments) -> str:
    x = r if isinstance(r, Experiments) else Experiments.from_json(r)
    e = x.estimation
    # the C7/C8 systems on the report's seed, then the other runs
    other = {k: e.at(k, e.seed) for k in e.per_seed} | e.runs
    return render.render(template, r=x, other_runs=list(other.items()), f=format, hz=_hz, bands=_bands,
                         pct=_pct, n=_n, yn=_yn, rounded=lambda xs, d: [round(v, d) for v in xs])


def markdown(r: dict | Experiments) -> str:
    """REPORT.md."""
    return _render("REPORT.md.jinja", r)


def summary(r: dict | Experiments) -> str:
    """The experiments section of docs/results.md: the report's tables under their headings."""
    return _render("results_experiments.md.jinja", r)
