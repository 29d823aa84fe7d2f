"""``bakebot train``, ``calibrate``, ``parse``, ``explain`` and ``bench``: the language model's commands
(``bakebot evaluate`` is :mod:`bakebot.cli.evaluate`)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from bakebot.corpus import CorpusRecipe, default_corpus, load_corpus
from bakebot.errors import BakebotError, CorpusError
from bakebot.kitchen import format_actions
from bakebot.language import Grounder, data_hash, load_model
from bakebot.language.features import FEATURE_GROUPS

if TYPE_CHECKING:
    from bakebot.evaluate.protocol import Job

LOW_P = 0.5


def register(app: typer.Typer) -> None:
    app.command("train", short_help="Train the grounding model on labelled corpora.")(train_cmd)
    app.command("calibrate", short_help="Fit a model's confidence on folds of its training corpus.")(calibrate_cmd)
    app.command("parse", short_help="Each sentence's kitchen actions, with the model's p.")(parse_cmd)
    app.command("explain")(explain_cmd)
    app.command("bench", short_help="Cold start, parse, training and planner timings on this machine.")(bench_cmd)


def _load(dirs: list[Path]) -> list[CorpusRecipe]:
    try:
        res = load_corpus(dirs, check=True)
    except CorpusError as e:
        raise BakebotError(str(e)) from None
    for err in res.errors:
        typer.echo(f"warning: skipped {err}", err=True)
    recipes = [r for r in res.recipes if r.labelled]
    if not recipes:
        raise BakebotError(f"no labelled recipes in {', '.join(map(str, dirs))}")
    return recipes


def _corpus_dirs(corpus: list[Path] | None, default: str) -> list[Path]:
    if corpus:
        return corpus
    root = default_corpus()
    if root is None:
        raise BakebotError("no corpus given and none found at ../shared/corpus; pass --corpus DIR")
    return [root / default]


Corpus = Annotated[list[Path] | None, typer.Option("--corpus", help="Corpus folders (searched for *.json).")]
Ablate = Annotated[
    list[str] | None,
    typer.Option("--ablate", help="A feature group to leave out, to measure what it adds (repeat for more): "
                 + ", ".join(FEATURE_GROUPS) + "."),
]


def _ablate(groups: list[str] | None) -> tuple[str, ...]:
    """The feature groups of ``--ablate``, each of which may be a comma-separated list
    (:class:`Grounder` checks the names)."""
    return tuple(g.strip() for arg in groups or () for g in arg.split(",") if g.strip())


def train_cmd(
    output: Annotated[Path, typer.Option("-o", "--output", help="Model file to write.")],
    corpus: Corpus = None,
    features: Annotated[str, typer.Option(help="Feature set: full or paper.")] = "full",
    seed: Annotated[int, typer.Option(help="Random seed.")] = 0,
    l2: Annotated[float, typer.Option(help="L2 regularisation of every weight.")] = Grounder.l2,
    lexical_l2: Annotated[
        float, typer.Option(help="How many times more L2 the word features get (full features).")
    ] = Grounder.lexical_l2,
    ablate: Ablate = None,
) -> None:
    """Train the grounding model on labelled corpora and write it as a JSON model file."""
    model = Grounder(feature_set=features, random_state=seed, l2=l2, lexical_l2=lexical_l2, ablate=_ablate(ablate))
    recipes = _load(_corpus_dirs(corpus, "bakebot/train"))
    model.fit(recipes)
    model.save(output, data_hash(recipes))
    rounds = model.training_["rounds"]
    typer.echo(
        f"trained {features} model on {len(recipes)} recipes, {model.training_['sentences']} sentences, "
        f"{len(model.weights_)} weights, {len(rounds)} rounds; wrote {output}"
    )


def calibrate_cmd(
    model: Annotated[Path, typer.Argument(help="Model file to calibrate.")],
    corpus: Corpus = None,
    folds: Annotated[int, typer.Option("--folds", "-k", min=2, help="Number of folds.")] = 4,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Model file to write (default: MODEL itself).")
    ] = None,
    out: Annotated[
        Path, typer.Option(help="Folder for the resumable cache of the fold models (that of bakebot evaluate folds).")
    ] = Path("out/evaluate"),
    as_json: Annotated[bool, typer.Option("--json", help="Print the calibration and the folds' bins as JSON.")] = False,
) -> None:
    """Fit the calibration of a model's p on k-fold cross-validation over its training corpus (default:
    corpus/bakebot/train) and write it into the model file; its weights are not changed."""
    from bakebot.evaluate.calibration import calibrate
    from bakebot.language.model import write_calibration

    grounder = Grounder.load(model)
    recipes = _load(_corpus_dirs(corpus, "bakebot/train"))
    trained_on = grounder.training_.get("data_hash")
    if trained_on and trained_on != data_hash(recipes):
        typer.echo(f"warning: {model} was trained on data {trained_on}, not on this corpus "
                   f"({data_hash(recipes)}); the folds should be of the model's own training data", err=True)
    progress = None if as_json else _fold_progress
    fitted = calibrate(grounder, recipes, k=folds, cache=out / "cache", progress=progress)
    target = output if output is not None else model
    write_calibration(model, fitted.calibration, target)
    if as_json:
        typer.echo(json.dumps(fitted.as_dict(), indent=2))
        return
    c = fitted.calibration
    typer.echo(f"temperature T = {c.T:.3f}, fitted on {c.fitted_on} ({c.sentences} sentences)")
    typer.echo(f"ECE on the folds: {fitted.before.ece:.3f} before, {fitted.after.ece:.3f} after "
               f"(per fold: {', '.join(f'{b.ece:.3f} -> {a.ece:.3f}' for b, a in fitted.per_fold)})")
    typer.echo(f"wrote {target}")


def _fold_progress(job: Job, r: dict[str, Any]) -> None:
    typer.echo(f"  {job.key()}: sentence {r['sentence_accuracy']:.3f}", err=True)


def parse_cmd(
    recipe: Annotated[Path, typer.Argument(help="A recipe: text, saved web page or corpus file.")],
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the sentences and their actions as JSON.")] = False,
) -> None:
    """Infer each sentence's kitchen actions, with the model's probability for them."""
    from bakebot.pipeline import infer_action_plan
    from bakebot.recipe import read_recipe

    r = read_recipe(recipe)
    plan = infer_action_plan(r, load_model(model))
    if as_json:
        out = {
            "title": plan.title,
            "ingredients": [{"id": i, "text": t} for i, t in plan.ingredients],
            "sentences": [
                {"text": s.text, "actions": [str(a) for a in s.actions], "p": round(s.p or 0.0, 4)}
                for s in plan.sentences
            ],
            "actions": [str(a) for a in plan.actions],
        }
        typer.echo(json.dumps(out, indent=2, ensure_ascii=False))
        return
    typer.echo(plan.title)
    typer.echo("kitchen: " + ", ".join(i for i, _ in plan.ingredients))
    for n, s in enumerate(plan.sentences, 1):
        mark = "  ?" if (s.p or 0.0) < LOW_P else ""
        typer.echo(f"{n:>3}. {s.text}\n     -> {format_actions(s.actions)}   p={s.p or 0.0:.2f}{mark}")


def explain_cmd(
    recipe: Annotated[Path, typer.Argument(help="A recipe: corpus file, text or saved web page.")],
    sentence: Annotated[int, typer.Option("--sentence", "-s", help="The sentence's number, from 1.")],
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    top: Annotated[int, typer.Option(min=1, help="How many features to list.")] = 15,
    as_json: Annotated[bool, typer.Option("--json", help="Print every feature that tells them apart as JSON.")] = False,
) -> None:
    """Why the model chose a sentence's actions, feature by feature.

    The features that set the chosen actions apart from the gold (a labelled corpus file, from the gold start state)
    or from the runner-up (a recipe without gold, from the state the model's actions for the sentences before it leave).
    """
    from bakebot.language.explain import describe, explain_sentence
    from bakebot.recipe import read_recipe

    e = explain_sentence(load_model(model), read_recipe(recipe), sentence)
    if as_json:
        typer.echo(json.dumps(e.as_dict(), indent=2, ensure_ascii=False))
        return
    for line in describe(e, top):
        typer.echo(line)


def bench_cmd(
    corpus: Corpus = None,
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    repeat: Annotated[int, typer.Option(help="Times each recipe is parsed; the best time counts.")] = 3,
    cold_runs: Annotated[
        int, typer.Option(min=0, help="Fresh `bakebot parse` processes of the demo recipe timed, and as many of "
                          "`python -c pass`; the medians count (0: no cold start).")
    ] = 5,
    as_json: Annotated[bool, typer.Option("--json", help="Print the timings as JSON.")] = False,
) -> None:
    """Cold start, parse time per recipe, training time, and how parse time grows with sentences and ingredients."""
    from bakebot.data import demo_recipe
    from bakebot.evaluate.parse_bench import bench, cold_start
    from bakebot.evaluate.planner_bench import bench_planner
    from bakebot.pipeline import gold_action_plan

    recipes = _load(_corpus_dirs(corpus, "bakebot/dev"))
    grounder = load_model(model)
    result = {"cold_start": cold_start(demo_recipe(), cold_runs, model)} if cold_runs else {}
    result |= bench(recipes, grounder, repeat=repeat,
                    train_dirs=_corpus_dirs(None, "bakebot/train") if corpus is None else None)
    result["motion_planner"] = bench_planner([gold_action_plan(r.path) for r in recipes], repeats=1)
    if as_json:
        typer.echo(json.dumps(result, indent=2))
        return
    for k, v in result.items():
        typer.echo(f"{k:32} {json.dumps(v)}")
