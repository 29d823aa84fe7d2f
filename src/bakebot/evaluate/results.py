"""Writing what ``bakebot experiments`` computed: ``results.json``, the two learning-curve
PNGs and ``RESULTS.md``, each file atomically.

``RESULTS.md`` is laid out by the template ``templates/RESULTS.md.j2`` (package data);
:func:`figures` gives it the results and the few figures derived from them, and the
template's filters only format numbers.
"""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path
from typing import Any

import jinja2

from bakebot.evaluate.experiments import FEATURE_SETS, RECOVERIES
from bakebot.evaluate.protocol import CURVE_METRICS, plot_learning_curve, search_errors_text
from bakebot.files import write_text_atomic

SENTENCE_PNG = "learning_curve_sentences.png"
RECIPE_PNG = "learning_curve_recipes.png"
#: the curves plot the end-state scores: that is what the paper's figures measure
CURVE_PNGS = {
    SENTENCE_PNG: (CURVE_METRICS["sentence"], "Instruction-level inference (paper Fig. 6)"),
    RECIPE_PNG: (CURVE_METRICS["recipe"], "End-to-end inference (paper Fig. 7)"),
}
TEMPLATE = "RESULTS.md.j2"


def write_curve_pngs(curve: dict[str, Any], out_dir: Path) -> list[Path]:
    """The learning curve's two PNGs (paper Figures 6 and 7) in ``out_dir``; returns their paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for png, (metric, title) in CURVE_PNGS.items():
        plot_learning_curve(curve, metric, out_dir / png, title)
        paths.append(out_dir / png)
    return paths


def write_results(results: dict[str, Any], out_dir: Path) -> list[Path]:
    """Write the two PNGs, ``results.json`` and ``RESULTS.md`` into ``out_dir``; returns their paths."""
    out_dir = Path(out_dir)
    written = write_curve_pngs(results["learning_curve"], out_dir)
    write_text_atomic(out_dir / "results.json", json.dumps(results, indent=1, sort_keys=True) + "\n")
    written.append(out_dir / "results.json")
    write_text_atomic(out_dir / "RESULTS.md", render_markdown(results))
    written.append(out_dir / "RESULTS.md")
    return written


def figures(results: dict[str, Any]) -> dict[str, Any]:
    """What the template lays out: ``results`` as they are, and the figures derived from them."""
    st = results["settings"]
    return {
        **results,
        "last_seed": st["seed"] + st["trials"] - 1,
        "train_recipes": results["corpora"]["bakebot-2012"]["recipes"] - st["test_recipes"],
        "search_errors": search_errors_text(results["paper_protocol"]),
        "curve_metric": CURVE_METRICS["sentence"],
        "feature_sets": FEATURE_SETS,
        "recoveries": RECOVERIES,
        "sentence_png": SENTENCE_PNG,
        "recipe_png": RECIPE_PNG,
    }


def render_markdown(results: dict[str, Any]) -> str:
    """RESULTS.md: one table per section, the paper's figure beside ours; every number from ``results``."""
    return _template().render(figures(results))


def _pct(x: float) -> str:
    return f"{100 * x:.1f}%"


def _ms(d: dict[str, float]) -> str:
    return f"{_pct(d['mean'])} ± {_pct(d['std'])}"


def _unwrap(text: str) -> str:
    """A paragraph written over several template lines, as one line."""
    return " ".join(text.split())


def _template() -> jinja2.Template:
    env = jinja2.Environment(
        undefined=jinja2.StrictUndefined,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        autoescape=False,
    )
    env.filters.update(pct=_pct, ms=_ms, fmt=format, unwrap=_unwrap)
    source = resources.files("bakebot.evaluate").joinpath("templates", TEMPLATE).read_text(encoding="utf-8")
    return env.from_string(source)
