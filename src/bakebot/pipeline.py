"""The composition of the parts: recipe file -> Recipe -> ActionPlan.

The CLI calls these; the library parts below them never import this module.
"""

from __future__ import annotations

from pathlib import Path

from bakebot.errors import BakebotError
from bakebot.kitchen import ActionPlan, ActionSpace, SentenceActions
from bakebot.language import Grounder, load_model
from bakebot.recipe import Recipe, read_recipe


def gold_action_plan(recipe: Recipe | str | Path) -> ActionPlan:
    """The ActionPlan of a labelled corpus file, from its gold actions."""
    r = recipe if isinstance(recipe, Recipe) else read_recipe(recipe)
    c = r.corpus
    if c is None or not c.labelled:
        raise BakebotError(f"{r.path}: has no gold actions; leave out --gold to infer them with the model")
    from bakebot.corpus import validate

    validate(c)
    return ActionPlan(
        title=c.title,
        ingredients=tuple((i.id, i.text) for i in c.ingredients),
        sentences=tuple(SentenceActions(s.text, c.gold(n)) for n, s in enumerate(c.sentences)),
    )


def infer_action_plan(recipe: Recipe, model: Grounder, space: ActionSpace | None = None) -> ActionPlan:
    """The model's ActionPlan for a recipe: each sentence's actions and their probability."""
    ingredients = tuple((i.id, i.text) for i in recipe.ingredients)
    sentences = list(recipe.sentences)
    path = model.predict(sentences, ingredients, space)
    return ActionPlan(
        title=recipe.title,
        ingredients=ingredients,
        sentences=tuple(
            SentenceActions(t, acts, p) for t, acts, p in zip(sentences, path.steps, path.probs, strict=True)
        ),
    )


def action_plan(path: str | Path, model: str | Path | Grounder | None = None, gold: bool = False) -> ActionPlan:
    """The ActionPlan of any recipe file: its gold actions when asked for, else the model's."""
    recipe = read_recipe(path)
    if gold:
        return gold_action_plan(recipe)
    grounder = model if isinstance(model, Grounder) else load_model(model)
    return infer_action_plan(recipe, grounder)
