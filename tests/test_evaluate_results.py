"""RESULTS.md, rendered from a small hand-made results dict: each figure in its section."""

from __future__ import annotations

import re
from typing import Any

import pytest

from bakebot.evaluate.protocol import METRICS
from bakebot.evaluate.results import RECIPE_PNG, SENTENCE_PNG, render_markdown


def _scores(base: float) -> dict[str, dict[str, float]]:
    """Every metric of a protocol's result: mean ``base`` plus a step per metric, std 0.01."""
    return {m: {"mean": round(base + i / 100, 4), "std": 0.01} for i, m in enumerate(METRICS)}


def _coverage(sentences: int, alone: int, kinds: dict[str, int], empty: int = 0) -> dict[str, Any]:
    return {"sentences": sentences, "alone": alone, "unsupported": sentences - alone,
            "coverage": round(alone / sentences, 4), "empty_sentences": empty, "unsupported_kinds": kinds}


def _trial(finished: int, minutes: float, stops: dict[str, int]) -> dict[str, Any]:
    return {"runs": 4, "finished": finished, "finished_share": finished / 4, "mean_minutes": minutes,
            "std_minutes": 3.25, "human_steps": 2, "stop_reasons": stops,
            "minutes_by_primitive": {"bake": 30.04, "mix": 26.96, "pour": 8.0}}


@pytest.fixture
def results() -> dict[str, Any]:
    return {
        "command": "bakebot experiments --out docs --quick --splits 2 --curve-splits 1 --trials 4 --seed 7",
        "settings": {"splits": 2, "test_recipes": 15, "curve_splits": 1, "curve_sizes": [1, 45], "trials": 4,
                     "seed": 7, "quick": True, "feature_sets": ["paper", "full"], "data_orders": 1},
        "corpora": {"bakebot-2012": {"recipes": 60, "sentences": 422, "load_errors": []},
                    "bakebot/dev": {"recipes": 9, "sentences": 90, "load_errors": []}},
        "paper_protocol": {
            "paper": _scores(0.11) | {"sentences_wrong": 50, "search_errors": 6},
            "full": _scores(0.61) | {"sentences_wrong": 20, "search_errors": 1},
        },
        "learning_curve": {"sizes": [1, 45], "splits": 1, "seed": 7,
                           "paper": {"1": _scores(0.21), "45": _scores(0.31)},
                           "full": {"1": _scores(0.41), "45": _scores(0.71)}},
        "dev": {"model": "model.json", "recipes": 9, "sentences": 90, "sentence_accuracy": 0.7531,
                "recipe_accuracy": 0.1111, "recipe_accuracy_gold_sentences": 0.2222, "coverage": 0.8123,
                "predicted_coverage": 0.8456, "sentences_wrong": 22, "errors": {"human() missed": 9, "order": 3},
                "model_is_current": False},
        "data_curve": {"sizes": [5, 10, 20], "orders": 1, "train_recipes": 20, "test_recipes": 9,
                       "full": {"5": _scores(0.3), "10": _scores(0.4), "20": _scores(0.5)},
                       "sentence_accuracy_per_doubling": 0.0567},
        "coverage": {
            "bakebot-2012": {"paper": _coverage(422, 317, {"noop": 84, "grease": 17, "frost": 4}),
                             "extended": _coverage(422, 334, {"noop": 84, "frost": 4}),
                             "paper_definition": _coverage(422, 321, {"noop": 84, "grease": 17})},
            "bakebot/dev": {"paper": _coverage(90, 60, {"human": 20, "wait": 10}, empty=3),
                            "extended": _coverage(90, 70, {"human": 20}, empty=3)},
        },
        "trials": {"recipe": "Afghan Biscuits", "runs": 4, "faults": "paper", "profile": "paper", "seeds": [7, 10],
                   "reference": {"runs": 27, "finished": 16, "mean_minutes": 142.0},
                   "recovery": {"paper": _trial(3, 151.5, {"serious fault": 1}), "full": _trial(4, 160.25, {})}},
        "paper": {"sentence_accuracy_end_state": 0.49, "recipe_accuracy_end_state": 0.2667, "coverage": 0.76,
                  "trials": {"runs": 27, "finished": 16, "mean_minutes": 142.0}},
    }


def _sections(md: str) -> dict[str, str]:
    """The text under each ``## N.`` heading, by its number (0: what comes before the first)."""
    parts = re.split(r"^## (\d)\. .*$", md, flags=re.M)
    return {"0": parts[0], **dict(zip(parts[1::2], parts[2::2], strict=True))}


def test_every_figure_sits_in_its_section(results: dict[str, Any]) -> None:
    md = render_markdown(results)
    s = _sections(md)
    assert sorted(s) == ["0", "1", "2", "3", "4", "5"]
    # the heading: the command, the seeds, the split sizes, a quick run said so
    assert f"    {results['command']}\n" in s["0"]
    assert "seeded 7 to 10" in s["0"] and "into 45 training and 15 test recipes" in s["0"]
    assert "This is a **quick** run" in s["0"]
    # 1: one row per feature set, mean ± std per column, the paper's end-state figures and search errors
    # the columns: sentence exact, without numbers, end state, then the same of recipes
    assert "| paper | 11.0% ± 1.0% | 13.0% ± 1.0% | 15.0% ± 1.0% | 12.0% ± 1.0% | 14.0% ± 1.0% | 16.0% ± 1.0% |" \
        in s["1"]
    assert "| full | 61.0% ± 1.0% |" in s["1"]
    assert "| the paper |  |  |" in s["1"] and "49.0%" in s["1"] and "26.7% (4/15)" in s["1"]
    assert "(60 recipes, 422 sentences)" in s["1"]
    assert "paper 6 of 50 wrong sentences, full 1 of 20 wrong sentences" in s["1"]
    assert "Search errors, summed over the 2 splits" in s["1"]
    # 2: the curve's table, its PNGs and the sentence on its ends (end state: the fifth metric)
    assert "| training recipes | 1 | 45 |" in s["2"]
    assert f"]({SENTENCE_PNG})" in s["2"] and f"]({RECIPE_PNG})" in s["2"]
    end = METRICS.index("sentence_accuracy_end_state") / 100
    assert f"| full, sentence, end state | {100 * (0.41 + end):.1f}% | {100 * (0.71 + end):.1f}% |" in s["2"]
    assert f"full features go from {100 * (0.41 + end):.1f}% with 1 recipe(s) to {100 * (0.71 + end):.1f}% " \
           "with 45." in s["2"]
    # 3: the dev scores, what the wrong sentences got wrong, the data curve and its slope
    assert "| 75.3% | 11.1% | 22.2% | 81.2% | 84.6% |" in s["3"]
    assert "The shipped model was trained with an older version of its feature set" in s["3"]
    assert "What the 22 wrong sentences got wrong" in s["3"]
    assert "| human() missed | order |\n|---|---|\n| 9 | 3 |" in s["3"]
    assert "| training recipes | 5 | 10 | 20 |" in s["3"] and "| dev sentence accuracy | 30.0% ± 1.0% |" in s["3"]
    assert "adds 5.7 points of sentence accuracy" in s["3"]
    # 4: coverage by profile, the paper's count beside the 2012 row, what the rest need
    assert "| bakebot-2012 | 422 | 75.1% | 79.1% | 76.0% (ours by its count: 76.1%) |" in s["4"]
    assert "| bakebot/dev | 90 | 66.7% | 77.8% |  |" in s["4"]
    assert "| bakebot-2012 | the paper's count (noop or grease) | 101 | `noop` 84, `grease` 17 |" in s["4"]
    assert "| bakebot/dev | paper | 30 | `human` 20, `wait` 10 |" in s["4"]
    assert "321 of the 422 sentences of the 2012 corpus are supported (76.1%; the paper: 76.0%)" in s["4"]
    assert "the extended profile does 77.8% of bakebot/dev alone (the paper profile 66.7%)" in s["4"]
    # 5: the trials beside the paper's PR2, minutes per primitive, stops
    assert "| the paper's PR2 | 16/27 (59.3%) | 142 | | |" in s["5"]
    assert "| paper recovery | 3/4 (75.0%) | 151.5 ± 3.2 | 2 | serious fault 1 |" in s["5"]
    assert "| full recovery | 4/4 (100.0%) | 160.2 ± 3.2 | 2 | none |" in s["5"]
    assert "Minutes per baking primitive (paper recovery): bake 30.0, mix 27.0, pour 8.0; the paper:" in s["5"]
    assert "With the paper's recovery 3 of 4 runs finish (the paper: 16 of 27), in 152 simulated minutes" in s["5"]
    assert md.endswith("finishes 4 of 4.\n")
    # every paragraph is one line
    assert all(line == line.strip() or line.startswith("    bakebot") for line in md.splitlines())


def test_what_is_absent_is_left_out(results: dict[str, Any]) -> None:
    for fs in ("paper", "full"):
        del results["paper_protocol"][fs]["search_errors"]
    del results["data_curve"]
    results["dev"] |= {"errors": {}, "model_is_current": True}
    results["settings"]["quick"] = False
    results["trials"]["recovery"]["paper"] |= {"finished": 0, "finished_share": 0.0}
    md = render_markdown(results)
    s = _sections(md)
    assert "**quick**" not in s["0"]
    assert "Search errors" not in s["1"]
    assert "older version" not in s["3"] and "wrong sentences got wrong" not in s["3"]
    assert "How the dev scores grow" not in s["3"]
    assert "| paper recovery | 0/4 (0.0%) | none finished |" in s["5"]
    assert "runs finish (the paper: 16 of 27); full recovery" in s["5"]


def test_the_learning_curve_legend_hides_no_point(results: dict[str, Any]) -> None:
    import matplotlib.pyplot as plt

    from bakebot.evaluate.protocol import learning_curve_figure

    for metric in ("sentence_accuracy_end_state", "recipe_accuracy_end_state"):
        fig = learning_curve_figure(results["learning_curve"], metric, "title")
        fig.canvas.draw()
        legend = fig.legends[0].get_window_extent()
        axes = fig.axes[0].get_window_extent()
        assert legend.y1 <= axes.y0, "the legend sits below the axes, outside the plotted area"
        assert {t.get_text() for t in fig.legends[0].get_texts()} >= {"paper features", "full features"}
        plt.close(fig)


def test_only_the_cli_imports_the_evaluate_package() -> None:
    import ast
    from pathlib import Path

    import bakebot

    root = Path(bakebot.__file__).parent
    upward = []
    for path in root.rglob("*.py"):
        if path.parent.name in ("cli", "evaluate"):
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ""] if isinstance(node, ast.ImportFrom) else []
            upward += [f"{path.relative_to(root)}: {n}" for n in names if n.startswith("bakebot.evaluate")]
    assert not upward
