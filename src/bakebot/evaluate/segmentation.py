"""Scoring sentence splitting against the gold sentences of corpus files.

A corpus file's ``sentences`` split its ``instructions``: their texts, concatenated, give
back the steps, white space ignored. A boundary is a place inside a step where one gold
sentence ends and the next begins, counted in characters with white space removed (so a
split where the source has no space, "until juicy.Set aside", counts like any other).
Step ends are not counted: every step ends a sentence, and the splitter is given steps.
Files without instructions (the 2012 corpus) or whose sentences do not rebuild their
steps cannot be scored; they are counted in ``skipped``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

from bakebot.corpus import CorpusRecipe
from bakebot.recipe.model import Recipe
from bakebot.recipe.sentences import split_sentences

_SPACE = re.compile(r"\s+")


@dataclass(frozen=True, slots=True)
class SegmentationCase:
    """One step whose predicted sentences differ from the gold ones."""

    recipe: str
    step: int
    text: str
    gold: tuple[str, ...]
    predicted: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class SegmentationScore:
    """Boundary precision, recall and F1 over all scored steps."""

    recipes: int
    steps: int
    gold_boundaries: int
    predicted_boundaries: int
    correct: int
    skipped: tuple[str, ...] = ()
    mismatches: tuple[SegmentationCase, ...] = field(default=(), compare=False)

    @property
    def precision(self) -> float:
        return self.correct / self.predicted_boundaries if self.predicted_boundaries else 1.0

    @property
    def recall(self) -> float:
        return self.correct / self.gold_boundaries if self.gold_boundaries else 1.0

    @property
    def f1(self) -> float:
        p, r = self.precision, self.recall
        return 2 * p * r / (p + r) if p + r else 0.0

    def as_dict(self) -> dict[str, object]:
        return {
            "recipes": self.recipes,
            "steps": self.steps,
            "gold_boundaries": self.gold_boundaries,
            "predicted_boundaries": self.predicted_boundaries,
            "correct": self.correct,
            "precision": self.precision,
            "recall": self.recall,
            "f1": self.f1,
            "skipped": list(self.skipped),
            "mismatches": [
                {"recipe": m.recipe, "step": m.step, "gold": list(m.gold), "predicted": list(m.predicted)}
                for m in self.mismatches
            ],
        }


def evaluate_segmentation(
    recipes: Iterable[CorpusRecipe | Recipe],
    splitter: Callable[[str], list[str]] = split_sentences,
) -> SegmentationScore:
    """Score ``splitter`` (by default :func:`split_sentences`) on the gold sentences of ``recipes``."""
    n_recipes = n_steps = n_gold = n_pred = n_ok = 0
    skipped: list[str] = []
    cases: list[SegmentationCase] = []
    for recipe in recipes:
        name, steps, gold = _parts(recipe)
        per_step = _gold_per_step(steps, gold) if steps and gold else None
        if per_step is None:
            skipped.append(name)
            continue
        n_recipes += 1
        for i, (step, gold_step) in enumerate(zip(steps, per_step, strict=True)):
            predicted = tuple(splitter(step))
            g, p = _boundaries(gold_step), _boundaries(predicted)
            n_steps += 1
            n_gold += len(g)
            n_pred += len(p)
            n_ok += len(g & p)
            if g != p:
                cases.append(SegmentationCase(name, i, step, gold_step, predicted))
    return SegmentationScore(n_recipes, n_steps, n_gold, n_pred, n_ok, tuple(skipped), tuple(cases))


def _parts(recipe: CorpusRecipe | Recipe) -> tuple[str, tuple[str, ...], tuple[str, ...]]:
    if isinstance(recipe, CorpusRecipe):
        return recipe.path or recipe.id, recipe.instructions, tuple(s.text for s in recipe.sentences)
    return recipe.path or recipe.title, recipe.steps, recipe.gold_sentences or ()


def _squash(text: str) -> str:
    return _SPACE.sub("", text)


def _gold_per_step(steps: Sequence[str], sentences: Sequence[str]) -> list[tuple[str, ...]] | None:
    """Assign the gold sentences to the steps they split; None when they do not rebuild them."""
    out: list[tuple[str, ...]] = []
    queue = [_squash(s) for s in sentences]
    texts = list(sentences)
    k = 0
    for step in steps:
        want = _squash(step)
        got = ""
        mine: list[str] = []
        while len(got) < len(want) and k < len(queue):
            got += queue[k]
            mine.append(texts[k])
            k += 1
        if got != want:
            return None
        out.append(tuple(mine))
    return out if k == len(queue) else None


def _boundaries(sentences: Sequence[str]) -> set[int]:
    """Inner boundaries: white-space-free offsets where a sentence ends and another follows."""
    cuts: set[int] = set()
    pos = 0
    for s in sentences[:-1]:
        pos += len(_squash(s))
        cuts.add(pos)
    return cuts
