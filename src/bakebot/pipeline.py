"""The composition of the parts: recipe file -> ActionPlan.

The CLI calls these; the library parts below them never import this module.
"""

from __future__ import annotations

from pathlib import Path

from bakebot.corpus import load_recipe, validate
from bakebot.errors import BakebotError
from bakebot.kitchen import ActionPlan, SentenceActions


def gold_action_plan(path: str | Path) -> ActionPlan:
    """The ActionPlan of a labelled corpus file, from its gold actions."""
    recipe = load_recipe(path)
    if not recipe.labelled:
        raise BakebotError(f"{path}: has no gold actions; run it through the language model instead")
    validate(recipe)
    return ActionPlan(
        title=recipe.title,
        ingredients=tuple((i.id, i.text) for i in recipe.ingredients),
        sentences=tuple(SentenceActions(s.text, recipe.gold(n)) for n, s in enumerate(recipe.sentences)),
    )


def action_plan(path: str | Path, model: str | Path | None = None, gold: bool = False) -> ActionPlan:
    """The ActionPlan of any recipe file: gold actions when asked for, else the model's."""
    if gold:
        return gold_action_plan(path)
    # The language model (issue 4) takes over here; until then labelled files use their gold.
    return gold_action_plan(path)
