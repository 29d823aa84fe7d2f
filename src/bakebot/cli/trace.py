"""``bakebot trace``: the bundled Afghan Biscuits through the kitchen model, state by state (no model, no robot)."""

from __future__ import annotations

import typer

from bakebot.corpus import load_recipe, validate
from bakebot.data import demo_recipe
from bakebot.kitchen import apply, format_actions


def register(app: typer.Typer) -> None:
    app.command("trace", short_help="The bundled recipe through the kitchen model, step by step.")(trace_cmd)


def trace_cmd() -> None:
    """Trace the bundled Afghan Biscuits through the kitchen model: each sentence's gold actions, the state after.

    A look at the kitchen state-action space alone; `make demo` cooks the same recipe on the robot."""
    recipe = load_recipe(demo_recipe(ext="json"))
    validate(recipe)
    state = recipe.initial_state()
    typer.echo(f"{recipe.title}: {len(recipe.ingredients)} ingredients, {len(recipe.sentences)} sentences")
    typer.echo(f"  start: {state.describe()}")
    for n, s in enumerate(recipe.sentences, 1):
        for a in s.actions or ():
            state = apply(state, a, recipe.space)
        typer.echo(f"{n}. {s.text}\n   -> {format_actions(s.actions or ())}\n   {state.describe()}")
