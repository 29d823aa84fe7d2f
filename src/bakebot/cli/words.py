"""``bakebot train-words``: the word classes the model's ``wordclasses`` features read, from recipe text."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from bakebot.errors import BakebotError


def register(app: typer.Typer) -> None:
    app.command("train-words", short_help="Learn word classes from recipe text (word vectors, clustered).")(
        train_words_cmd
    )


def train_words_cmd(
    corpus: Annotated[
        list[Path], typer.Option("--corpus", help="Corpus folders whose instruction text the vectors learn from "
                                 "(labelled or not; never a test set).")
    ],
    output: Annotated[Path, typer.Option("-o", "--output", help="Word-classes file to write (JSON).")],
    dims: Annotated[int, typer.Option(min=1, help="Dimensions of the word vectors.")] = 50,
    window: Annotated[int, typer.Option(min=1, help="Context window of the word vectors, in words.")] = 5,
    min_count: Annotated[int, typer.Option(min=1, help="Fewest occurrences a word needs to get a class.")] = 2,
    epochs: Annotated[int, typer.Option(min=1, help="Passes over the text.")] = 20,
    clusters: Annotated[int, typer.Option(min=1, help="How many word classes (k-means clusters).")] = 150,
    seed: Annotated[int, typer.Option(help="Seed of the vectors and the clusters.")] = 0,
) -> None:
    """Train skip-gram word vectors on the instruction text of corpus folders and write their k-means
    clusters as word classes (the same text and settings give the same file)."""
    from bakebot.language.wordclasses import WordSettings, train_word_classes

    if not corpus:
        raise BakebotError("give the text's corpus folders with --corpus DIR")
    settings = WordSettings(dims=dims, window=window, min_count=min_count, epochs=epochs, clusters=clusters,
                            seed=seed)
    wc = train_word_classes(corpus, output, settings)
    typer.echo(f"{len(wc.classes)} words in {clusters} classes, from {wc.texts} texts of {wc.tokens} words; "
               f"wrote {output}")
