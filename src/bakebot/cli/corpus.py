"""``bakebot corpus check|stats PATH...``."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from bakebot.corpus import corpus_files, corpus_stats, load_recipe, validate
from bakebot.errors import CorpusError

corpus_app = typer.Typer(help="Check and count annotated corpora.", no_args_is_help=True)


def register(app: typer.Typer) -> None:
    app.add_typer(corpus_app, name="corpus")


Paths = Annotated[list[Path], typer.Argument(help="Corpus files or folders (searched recursively for *.json).")]


@corpus_app.command("check", short_help="Validate every file by simulating its gold actions.")
def check_cmd(paths: Paths) -> None:
    """Validate every file by simulating its gold actions; one line per invalid file."""
    valid = invalid = 0
    for f in _files(paths):
        try:
            validate(load_recipe(f))
            valid += 1
        except CorpusError as e:
            invalid += 1
            typer.echo(str(e))
    typer.echo(f"{valid} valid, {invalid} invalid")
    raise typer.Exit(1 if invalid else 0)


@corpus_app.command("stats", short_help="Recipes, sentences, actions by kind, coverage.")
def stats_cmd(
    paths: Paths, as_json: Annotated[bool, typer.Option("--json", help="Print the counts as JSON.")] = False
) -> None:
    """Counts: recipes, sentences, actions by kind, coverage (what the robot does alone)."""
    recipes, errors = [], []
    for f in _files(paths):
        try:
            recipes.append(load_recipe(f))
        except CorpusError as e:
            errors.append(str(e))
    st = corpus_stats(recipes)
    if as_json:
        typer.echo(json.dumps({**st.as_dict(), "unreadable": errors}, indent=2))
        return
    for message in errors:
        typer.echo(f"skipped: {message}", err=True)
    typer.echo(f"recipes      {st.recipes} ({st.labelled_recipes} labelled)")
    typer.echo(f"sentences    {st.sentences} ({st.empty_sentences} with no action)")
    typer.echo(f"unsupported  {st.unsupported} (sentences the human partner does)")
    typer.echo(f"coverage     {st.coverage:.1%}")
    typer.echo("actions      " + ", ".join(f"{k} {v}" for k, v in sorted(st.actions.items())))
    if "bakebot-2012" in st.languages:
        typer.echo("             (2012 corpus: unsupported = sentences with noop or grease, as in the paper)")


def _files(paths: list[Path]) -> list[Path]:
    return list(corpus_files(paths))  # a missing path is a CorpusError: one line, status 2
