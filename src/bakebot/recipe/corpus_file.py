"""Corpus files as recipes: the labelled corpus, the 2012 corpus and the unlabelled files.

A labelled file keeps its own ids and texts for the kitchen and its own sentences
(``gold_sentences``); the 2012 files have sentences but no instructions, so their steps
are their sentences. The unlabelled files list plain lines: their ids are derived here.
"""

from __future__ import annotations

from typing import Any

from bakebot.corpus import CorpusRecipe, recipe_from_dict
from bakebot.errors import CorpusError, RecipeReadError
from bakebot.recipe.ingredients import kitchen, parse_line
from bakebot.recipe.model import CORPUS, IngredientGroup, KitchenIngredient, Recipe


def parse_corpus(data: Any, name: str = "<corpus>") -> Recipe:
    """A recipe from the parsed JSON of a corpus file; raises :class:`RecipeReadError` for a bad file."""
    try:
        loaded = recipe_from_dict(data, name)
    except CorpusError as e:
        raise RecipeReadError(name, f"not a valid corpus file: {e.problem}") from None
    return from_corpus(loaded, plain_lines=_plain_lines(data))


def from_corpus(loaded: CorpusRecipe, plain_lines: bool = False) -> Recipe:
    """A :class:`Recipe` of a loaded corpus file (``plain_lines``: the file gave no ids)."""
    lines = tuple(i.text for i in loaded.ingredients)
    # Unlabelled files give no ids: derive them; labelled files keep their own.
    ingredients = kitchen(lines) if plain_lines else tuple(_bowl(i.id, i.text) for i in loaded.ingredients)
    sentences = tuple(s.text for s in loaded.sentences)
    steps = loaded.instructions or sentences
    return Recipe(
        title=loaded.title,
        ingredient_lines=lines,
        steps=tuple(steps),
        source=CORPUS,
        path=loaded.path,
        groups=(IngredientGroup("", lines),),
        ingredients=ingredients,
        gold_sentences=sentences or None,
        corpus=loaded,
    )


def _bowl(iid: str, text: str) -> KitchenIngredient:
    p = parse_line(text)
    return KitchenIngredient(iid, text, p.name, p.quantity, p.unit, p.preparation)


def _plain_lines(data: Any) -> bool:
    items = data.get("ingredients") if isinstance(data, dict) else None
    return isinstance(items, list) and any(isinstance(i, str) for i in items)
