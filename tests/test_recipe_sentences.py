"""Sentence splitting for recipes, and its score against the corpus's gold sentences."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.corpus import load_corpus
from bakebot.evaluate.segmentation import evaluate_segmentation
from bakebot.recipe import split_sentences


@pytest.mark.parametrize(
    ("step", "expected"),
    [
        ("Add 1 c. flour and 2 tsp. salt. Stir well.", ["Add 1 c. flour and 2 tsp. salt.", "Stir well."]),
        ("Use 8 oz. cream cheese and approx. 2 c. sugar.", ["Use 8 oz. cream cheese and approx. 2 c. sugar."]),
        ("Open a no. 10 can.", ["Open a no. 10 can."]),
        ("Preheat oven to 350 F. Grease a pan.", ["Preheat oven to 350 F.", "Grease a pan."]),
        ("Bake at 350 F.", ["Bake at 350 F."]),
        ("Add 1 1/2 cups milk. Bake 2.5 hours.", ["Add 1 1/2 cups milk.", "Bake 2.5 hours."]),
        ("Mix well. then add the eggs.", ["Mix well.", "then add the eggs."]),
        ("Cook until juicy.Set aside.", ["Cook until juicy.", "Set aside."]),
        ("Bake 10 min. or until golden.", ["Bake 10 min. or until golden."]),
        ("Bake 10 min. Cool on a rack.", ["Bake 10 min.", "Cool on a rack."]),
        ("Allow to cool (this is key!) then slice.", ["Allow to cool (this is key!) then slice."]),
        ("Preheat oven to 350 degrees. (175 degrees C)", ["Preheat oven to 350 degrees. (175 degrees C)"]),
        ("Stir in the batter.*", ["Stir in the batter.*"]),
        ("", []),
        ("   ", []),
    ],
)
def test_split_sentences(step: str, expected: list[str]) -> None:
    assert split_sentences(step) == expected


def test_pieces_rebuild_the_step() -> None:
    step = "Heat to 350 F. Add 2 tsp. soda.Stir!  Then bake 10 min. or so. Serve."
    assert "".join(split_sentences(step)).replace(" ", "") == step.replace(" ", "")


def _score(corpus_root: Path, split: str) -> float:
    recipes = load_corpus([corpus_root / "bakebot" / split], check=False).recipes
    score = evaluate_segmentation(recipes)
    assert score.recipes > 0 and score.gold_boundaries > 0
    assert len(score.mismatches) <= score.steps
    return score.f1


def test_segmentation_f1_on_dev(corpus_root: Path) -> None:
    assert _score(corpus_root, "dev") >= 0.99


def test_segmentation_f1_on_train(corpus_root: Path) -> None:
    assert _score(corpus_root, "train") >= 0.98


def test_score_counts_a_wrong_splitter(corpus_root: Path) -> None:
    recipes = load_corpus([corpus_root / "bakebot" / "dev"], check=False).recipes
    whole = evaluate_segmentation(recipes, splitter=lambda s: [s])
    assert whole.predicted_boundaries == 0 and whole.recall == 0.0
    assert whole.mismatches and whole.mismatches[0].gold
