"""The values the reader produces: :class:`Recipe` and its :class:`KitchenIngredient` bowls."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from bakebot.corpus import CorpusRecipe
from bakebot.recipe.sentences import split_sentences

TEXT = "text"
HTML = "html"
CORPUS = "corpus"


@dataclass(frozen=True, slots=True)
class KitchenIngredient:
    """One line of the ingredient list as a bowl of the kitchen.

    ``id`` names the bowl in the action language (``pour(brown-sugar)``); ``name`` is the
    food, ``quantity`` and ``unit`` the measure when the line gives one (``unit`` as the
    line spells it out, singular: "cup", "gram"), ``preparation`` what was done to it
    ("melted", "chopped").
    """

    id: str
    text: str
    name: str
    quantity: float | None = None
    unit: str | None = None
    preparation: str | None = None

    def as_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "text": self.text,
            "name": self.name,
            "quantity": self.quantity,
            "unit": self.unit,
            "preparation": self.preparation,
        }


@dataclass(frozen=True, slots=True)
class IngredientGroup:
    """A section of the ingredient list ("For the frosting:") and the lines under it.

    Lines before the first header belong to a group with an empty ``header``.
    """

    header: str
    lines: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class Recipe:
    """A recipe as read from any source, with its kitchen."""

    title: str
    ingredient_lines: tuple[str, ...]
    steps: tuple[str, ...]
    source: str
    path: str = "<text>"
    groups: tuple[IngredientGroup, ...] = ()
    ingredients: tuple[KitchenIngredient, ...] = ()
    gold_sentences: tuple[str, ...] | None = None
    corpus: CorpusRecipe | None = field(default=None, compare=False, repr=False)

    @property
    def sentences(self) -> tuple[str, ...]:
        """The gold sentences when the source gives them, else the steps split into sentences."""
        if self.gold_sentences is not None:
            return self.gold_sentences
        return tuple(s for step in self.steps for s in split_sentences(step))

    @property
    def ingredient_ids(self) -> tuple[str, ...]:
        return tuple(i.id for i in self.ingredients)

    def as_dict(self) -> dict[str, Any]:
        return {
            "title": self.title,
            "source": self.source,
            "path": self.path,
            "groups": [{"header": g.header, "lines": list(g.lines)} for g in self.groups],
            "ingredients": [i.as_dict() for i in self.ingredients],
            "steps": list(self.steps),
            "sentences": list(self.sentences),
        }
