"""How often the ids derived from ingredient lines match the ids of corpus files."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from bakebot.corpus import CorpusRecipe
from bakebot.recipe.ingredients import ingredient_ids


@dataclass(frozen=True, slots=True)
class IdMismatch:
    recipe: str
    text: str
    gold: str
    derived: str


@dataclass(frozen=True, slots=True)
class IdAgreement:
    """The share of ingredient lines whose derived id equals the corpus id."""

    recipes: int
    lines: int
    matched: int
    mismatches: tuple[IdMismatch, ...] = field(default=(), compare=False)

    @property
    def share(self) -> float:
        return self.matched / self.lines if self.lines else 0.0

    def as_dict(self) -> dict[str, object]:
        return {
            "recipes": self.recipes,
            "lines": self.lines,
            "matched": self.matched,
            "share": self.share,
            "mismatches": [
                {"recipe": m.recipe, "text": m.text, "gold": m.gold, "derived": m.derived} for m in self.mismatches
            ],
        }


def id_agreement(recipes: Iterable[CorpusRecipe]) -> IdAgreement:
    """Compare, line by line, :func:`ingredient_ids` of each recipe's lines with its corpus ids."""
    n_recipes = n_lines = n_ok = 0
    misses: list[IdMismatch] = []
    for recipe in recipes:
        n_recipes += 1
        texts = [i.text for i in recipe.ingredients]
        for ing, derived in zip(recipe.ingredients, ingredient_ids(texts), strict=True):
            n_lines += 1
            if derived == ing.id:
                n_ok += 1
            else:
                misses.append(IdMismatch(recipe.id, ing.text, ing.id, derived))
    return IdAgreement(n_recipes, n_lines, n_ok, tuple(misses))
