"""``bakebot read FILE [--json]`` and ``bakebot read --ids PATH...``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from bakebot.corpus import corpus_files, load_corpus
from bakebot.errors import CorpusError
from bakebot.evaluate.ids import id_agreement
from bakebot.recipe import Recipe, read_recipe


def register(app: typer.Typer) -> None:
    app.command("read")(read_cmd)


def read_cmd(
    paths: Annotated[list[Path], typer.Argument(help="A recipe file (text, saved web page or corpus JSON).")],
    as_json: Annotated[bool, typer.Option("--json", help="Print the recipe as JSON.")] = False,
    ids: Annotated[
        bool, typer.Option("--ids", help="Score the derived ingredient ids against corpus files or folders.")
    ] = False,
    show: Annotated[int, typer.Option("--show", help="With --ids: how many mismatches to list.")] = 20,
) -> None:
    """Print what was read from a recipe: title, the kitchen ingredients and the numbered sentences."""
    if ids:
        _ids(paths, as_json, show)
        return
    if len(paths) != 1:
        raise typer.BadParameter("give one recipe file (or --ids with corpus files or folders)")
    recipe = read_recipe(paths[0])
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


def _ids(paths: list[Path], as_json: bool, show: int) -> None:
    try:
        files = list(corpus_files(paths))
    except CorpusError as e:
        raise typer.BadParameter(str(e)) from None
    loaded = load_corpus(files, check=False)
    # Only files with ids of their own can be compared: unlabelled files (no sentences) list plain lines.
    recipes = [r for r in loaded.recipes if r.sentences]
    score = id_agreement(recipes)
    if as_json:
        typer.echo(json.dumps(score.as_dict(), indent=2, ensure_ascii=False))
        return
    for error in loaded.errors:
        typer.echo(f"skipped: {error}", err=True)
    typer.echo(f"ingredient ids  {score.matched}/{score.lines} lines match the corpus ({score.share:.1%}),"
               f" {score.recipes} recipes")
    for m in score.mismatches[:show]:
        typer.echo(f"  {m.recipe}: {m.text!r}: corpus {m.gold}, derived {m.derived}")
    if len(score.mismatches) > show:
        typer.echo(f"  ... {len(score.mismatches) - show} more")
