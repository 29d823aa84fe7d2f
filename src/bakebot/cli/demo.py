"""``bakebot demo``: the most complete job on the bundled Afghan Biscuits."""

from __future__ import annotations

import typer

from bakebot.corpus import load_recipe, validate
from bakebot.data import demo_recipe
from bakebot.kitchen import apply, format_actions


def register(app: typer.Typer) -> None:
    app.command("demo")(demo_cmd)


def demo_cmd() -> None:
    """Run the bundled Afghan Biscuits through the kitchen model, sentence by sentence."""
    recipe = load_recipe(demo_recipe(ext="json"))
    validate(recipe)
    state = recipe.initial_state()
    typer.echo(f"{recipe.title}: {len(recipe.ingredients)} ingredients, {len(recipe.sentences)} sentences")
    typer.echo(f"  start: {state.describe()}")
    for n, s in enumerate(recipe.sentences, 1):
        for a in s.actions or ():
            state = apply(state, a, recipe.space)
        typer.echo(f"{n}. {s.text}\n   -> {format_actions(s.actions or ())}\n   {state.describe()}")
