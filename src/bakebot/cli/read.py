"""``bakebot read FILE [--json]``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from bakebot.recipe import Recipe, read_recipe


def register(app: typer.Typer) -> None:
    app.command("read", short_help="What was read from one recipe file.")(read_cmd)


def read_cmd(
    path: Annotated[Path, typer.Argument(help="One recipe file (text, saved web page or corpus JSON).")],
    as_json: Annotated[bool, typer.Option("--json", help="Print the recipe as JSON.")] = False,
) -> None:
    """Print what was read from one recipe file: title, the kitchen ingredients and the numbered sentences.

    To score the ingredient ids of a whole corpus, use `bakebot evaluate ids`."""
    recipe = read_recipe(path)
    if as_json:
        typer.echo(json.dumps(recipe_json(recipe), indent=2, ensure_ascii=False))
        return
    for line in describe(recipe):
        typer.echo(line)


def recipe_json(recipe: Recipe) -> dict[str, object]:
    return {
        "title": recipe.title,
        "source": recipe.source,
        "path": recipe.path,
        "ingredients": [i.as_dict() for i in recipe.ingredients],
        "groups": [{"header": g.header, "lines": list(g.lines)} for g in recipe.groups],
        "steps": list(recipe.steps),
        "sentences": list(recipe.sentences),
    }


def describe(recipe: Recipe) -> list[str]:
    out = [recipe.title, f"({recipe.source}: {recipe.path})", "", "Ingredients"]
    width = max((len(i.id) for i in recipe.ingredients), default=0)
    for ing in recipe.ingredients:
        measure = " ".join(x for x in (_number(ing.quantity), ing.unit or "") if x)
        extra = f"  [{ing.preparation}]" if ing.preparation else ""
        out.append(f"  {ing.id:<{width}}  {measure:<16} {ing.name}{extra}")
    out += ["", "Sentences"]
    out += [f"  {n:>3}. {s}" for n, s in enumerate(recipe.sentences, 1)]
    return out


def _number(q: float | None) -> str:
    if q is None:
        return ""
    return str(int(q)) if q == int(q) else f"{q:g}"
