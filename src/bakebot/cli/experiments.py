"""``bakebot experiments``: the paper's section 5 in one run, written to DIR/RESULTS.md."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

DEFAULT_OUT = Path("docs")
DEFAULT_CACHE = Path("out/experiments-cache")


def register(app: typer.Typer) -> None:
    app.command("experiments", short_help="Rerun the paper's experiments; write RESULTS.md.")(experiments_cmd)


def experiments_cmd(
    out: Annotated[Path, typer.Option(help="Folder for RESULTS.md, results.json and the PNGs.")] = DEFAULT_OUT,
    corpus: Annotated[
        Path | None, typer.Option(help="Corpus root holding bakebot-2012/ and bakebot/ (default: ../shared/corpus).")
    ] = None,
    splits: Annotated[int | None, typer.Option(help="Random 45/15 splits of the paper protocol [20; quick 3].")] = None,
    curve_splits: Annotated[int | None, typer.Option(help="Splits per learning-curve point [3; quick 1].")] = None,
    trials: Annotated[int | None, typer.Option(help="Afghan Biscuits runs per recovery policy [27; quick 5].")] = None,
    seed: Annotated[int, typer.Option(help="Seed of the splits, the training and the trial runs.")] = 0,
    quick: Annotated[bool, typer.Option("--quick", help="A short run: 3 splits, curve sizes 1, 10, 45 on 1 "
                                                        "split, 5 trials.")] = False,
    cache: Annotated[Path, typer.Option(help="Resumable cache of trained models' scores.")] = DEFAULT_CACHE,
    workers: Annotated[int | None, typer.Option(help="Parallel processes (default: the CPUs).")] = None,
) -> None:
    """Reproduce the paper's experiments (section 5) and write DIR/RESULTS.md beside the paper's figures."""
    from bakebot.evaluate.experiments import Settings, run_experiments
    from bakebot.evaluate.results import write_results

    settings = Settings.for_mode(quick, splits, curve_splits, trials, seed)
    command = settings.command(str(corpus) if corpus is not None else None, str(out))

    def progress(msg: str) -> None:
        typer.echo(msg, err=True)

    results = run_experiments(corpus, settings, cache=cache, workers=workers, progress=progress, command=command)
    for path in write_results(results, out):
        typer.echo(f"wrote {path}")
