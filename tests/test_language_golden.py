"""Stored predictions: the shipped model (and a ``paper`` model fitted on the fixtures) still
predict what they predicted when the golden file was written.

The golden file is tests/fixtures/language-golden.json. It is written from the model and code
of the time by::

    .venv/bin/python tests/test_language_golden.py --regen

Regenerate it only when a change is meant to change predictions (a new model, a feature whose
meaning changed), and say so in the commit; a refactor must leave it as it is.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import pytest

from bakebot.corpus import CorpusRecipe, load_corpus
from bakebot.language import Grounder, load_model

FIXTURES = Path(__file__).parent / "fixtures"
GOLDEN = FIXTURES / "language-golden.json"
#: the labelled fixture recipes of the extended action space, and those of the 2012 corpus
EXTENDED_DIRS = (FIXTURES / "language" / "bakebot",)
LEGACY_DIRS = (FIXTURES / "language" / "bakebot-2012",)


def _load(dirs: tuple[Path, ...]) -> list[CorpusRecipe]:
    res = load_corpus(list(dirs), check=True)
    assert not res.errors, res.errors
    return sorted(res.recipes, key=lambda r: r.id)


def _predictions(model: Grounder, recipes: list[CorpusRecipe]) -> dict[str, Any]:
    """Per recipe: the joint prediction, and the best three candidates of each sentence from
    the gold's start state, with their probabilities (to 6 places)."""
    out: dict[str, Any] = {}
    for r in recipes:
        ings = [(i.id, i.text) for i in r.ingredients]
        path = model.predict([s.text for s in r.sentences], ings, r.space)
        sentences: list[list[list[Any]] | None] = []
        for s, (start, ok) in zip(r.sentences, r.start_states(strict=False)[:-1], strict=True):
            if not ok:
                sentences.append(None)
                continue
            cands = model.predict_sentence(s.text, ings, start, r.space)[:3]
            sentences.append([[[str(a) for a in c.actions], round(c.p, 6)] for c in cands])
        out[r.id] = {
            "predicted": [[str(a) for a in step] for step in path.steps],
            "probs": [round(p, 6) for p in path.probs],
            "candidates": sentences,
        }
    return out


def _paper_model(recipes: list[CorpusRecipe]) -> Grounder:
    return Grounder(feature_set="paper", random_state=0, rounds=1).fit(recipes)


def current() -> dict[str, Any]:
    """What the golden file holds, computed by the code and model of now."""
    extended, legacy = _load(EXTENDED_DIRS), _load(LEGACY_DIRS)
    shipped = load_model()
    paper = _paper_model(legacy)
    return {
        "shipped": _predictions(shipped, extended),
        "paper_on_2012_fixtures": _predictions(paper, legacy),
        "paper_weights": {k: round(v, 6) for k, v in sorted(paper.weights_.items())},
    }


@pytest.fixture(scope="module")
def got() -> dict[str, Any]:
    return current()


@pytest.fixture(scope="module")
def golden() -> dict[str, Any]:
    data: dict[str, Any] = json.loads(GOLDEN.read_text(encoding="utf-8"))
    return data


def test_the_shipped_model_reproduces_the_stored_predictions(got: dict[str, Any], golden: dict[str, Any]) -> None:
    assert got["shipped"] == golden["shipped"]


def test_the_paper_features_reproduce_the_stored_fit_and_predictions(
    got: dict[str, Any], golden: dict[str, Any]
) -> None:
    assert got["paper_weights"] == golden["paper_weights"]
    assert got["paper_on_2012_fixtures"] == golden["paper_on_2012_fixtures"]


if __name__ == "__main__":
    if sys.argv[1:] != ["--regen"]:
        sys.exit(f"usage: {sys.argv[0]} --regen  (rewrites {GOLDEN})")
    GOLDEN.write_text(json.dumps(current(), indent=1, sort_keys=True) + "\n", encoding="utf-8")
    print(f"wrote {GOLDEN}")
