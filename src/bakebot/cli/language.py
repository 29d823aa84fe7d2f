"""``bakebot train``, ``parse``, ``evaluate`` and ``bench``: the language model's commands."""

from __future__ import annotations

import json
from collections.abc import Callable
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
    app.command("train")(train_cmd)
    app.command("parse")(parse_cmd)
    app.command("evaluate")(evaluate_cmd)
    app.command("explain")(explain_cmd)
    app.command("bench")(bench_cmd)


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


def parse_cmd(
    recipe: Annotated[Path, typer.Argument(help="A recipe: text, saved web page or corpus file.")],
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    as_json: Annotated[bool, typer.Option("--json")] = False,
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
    as_json: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """Why the model chose a sentence's actions: the features that set them apart from the
    gold (a labelled corpus file, from the gold start state) or from the runner-up (a recipe
    without gold, from the state the model's actions for the sentences before it leave)."""
    from bakebot.language.explain import describe, explain_sentence
    from bakebot.recipe import read_recipe

    e = explain_sentence(load_model(model), read_recipe(recipe), sentence)
    if as_json:
        typer.echo(json.dumps(e.as_dict(), indent=2, ensure_ascii=False))
        return
    for line in describe(e, top):
        typer.echo(line)


def evaluate_cmd(
    corpus: Corpus = None,
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    protocol: Annotated[
        str | None, typer.Option(help="'paper': repeated random 45/15 splits, both feature sets.")
    ] = None,
    splits: Annotated[
        int, typer.Option(help="Number of random splits (paper protocol, learning curve); with --test, of random "
                          "orders [3].")
    ] = 20,
    seed: Annotated[int, typer.Option(help="Seed of the splits.")] = 0,
    learning_curve: Annotated[
        bool,
        typer.Option("--learning-curve", help="Paper Figures 6 and 7; with --test, the --corpus recipes grown as "
                     "training data against the fixed --test recipes."),
    ] = False,
    test: Annotated[
        list[Path] | None,
        typer.Option("--test", help="With --learning-curve: the test corpus folders; --corpus is then the "
                     "training recipes, taken in --splits random orders (default 3), each grown 5, 10, 20, ... "
                     "up to all of them."),
    ] = None,
    folds: Annotated[
        int | None, typer.Option(help="K-fold cross-validation over the --corpus folders' recipes (full features).")
    ] = None,
    segmentation: Annotated[bool, typer.Option("--segmentation", help="Score sentence splitting.")] = False,
    out: Annotated[Path, typer.Option(help="Folder for PNG, JSON and the resumable cache.")] = Path("out/evaluate"),
    as_json: Annotated[bool, typer.Option("--json")] = False,
    show: Annotated[
        int | None,
        typer.Option(min=0, help="How many wrong sentences to list (default 20; with --folds, none unless given, "
                     "and given, also what the wrong sentences of all folds got wrong)."),
    ] = None,
    beam: Annotated[
        int | None, typer.Option(min=1, help="Beam width of the sentence search (default: the model's own).")
    ] = None,
    l2: Annotated[
        float | None, typer.Option(help="With --folds or --protocol paper: the L2 of the full models trained.")
    ] = None,
    lexical_l2: Annotated[
        float | None,
        typer.Option(help="With --folds or --protocol paper: the word features' L2 factor of the full models trained."),
    ] = None,
    margin: Annotated[
        float | None,
        typer.Option(help="Score margin that ends a prediction's search early (default: the model's own; "
                     "with --folds or --protocol paper: of the full models trained)."),
    ] = None,
    ablate: Ablate = None,
) -> None:
    """Score the model (or sentence splitting) against a labelled corpus."""
    config: dict[str, object] = {k: v for k, v in (("l2", l2), ("lexical_l2", lexical_l2)) if v is not None}
    groups = _ablate(ablate)
    if groups:
        config["ablate"] = groups
    if config and folds is None and protocol is None:
        raise BakebotError("--l2, --lexical-l2 and --ablate set the full models that --folds or --protocol paper "
                           "trains; add --folds K or --protocol paper")
    if margin is not None:
        if not margin > 0:
            raise BakebotError(f"--margin must be > 0; got {margin}")
        config["margin"] = margin
    if config and learning_curve:
        raise BakebotError("--learning-curve takes none of --l2, --lexical-l2, --ablate and --margin: "
                           "it trains the models as bakebot experiments does")
    if test and not learning_curve:
        raise BakebotError("--test gives the fixed test recipes of --learning-curve; add --learning-curve")
    if test:
        if protocol is not None:
            raise BakebotError("--test and --protocol are two experiments; give one")
        _data_curve(_corpus_dirs(corpus, "bakebot/train"), test, 3 if splits == 20 else splits, seed, out, as_json)
        return
    if segmentation:
        _segmentation(_corpus_dirs(corpus, "bakebot/dev"), as_json)
        return
    if folds is not None:
        _cross_validate(_corpus_dirs(corpus, "bakebot/train"), folds, seed, out, as_json, config, show)
        return
    if protocol is not None or learning_curve:
        if protocol not in (None, "paper"):
            raise BakebotError(f"unknown protocol {protocol!r}; the known one is 'paper'")
        _paper(_corpus_dirs(corpus, "bakebot-2012"), splits, seed, learning_curve, out, as_json, config)
        return
    from bakebot.evaluate.grounding import evaluate
    from bakebot.recipe import split_sentences

    recipes = _load(_corpus_dirs(corpus, "bakebot/dev"))
    grounder = load_model(model)
    if beam is not None:
        grounder.beam_width = beam
    if margin is not None:
        grounder.margin = margin
    sc = evaluate(grounder, recipes, splitter=split_sentences)
    d = sc.as_dict()
    if as_json:
        typer.echo(json.dumps(d, indent=2, ensure_ascii=False))
        return
    _show_wrong(d["wrong"], 20 if show is None else show)
    typer.echo(f"recipes {sc.recipes}, sentences {sc.sentences}")
    typer.echo(f"sentence accuracy                      {d['sentence_accuracy']:.1%}")
    typer.echo(f"recipe accuracy (end to end)           {d['recipe_accuracy']:.1%}")
    typer.echo(f"recipe accuracy (gold sentences)       {d['recipe_accuracy_gold_sentences']:.1%}")
    typer.echo(f"coverage (gold / predicted)            {d['coverage']:.1%} / {d['predicted_coverage']:.1%}")
    typer.echo(f"by end state (sentences / recipes)     {d['sentence_accuracy_end_state']:.1%} / "
               f"{d['recipe_accuracy_end_state']:.1%}  (the paper's scoring: the kitchen left as the gold leaves it)")
    _show_errors(d["sentences_wrong"], d["errors"], d["search_errors"])


def _show_wrong(wrong: list[dict[str, Any]], show: int) -> None:
    """The first ``show`` wrong sentences, each with its gold and predicted actions."""
    for w in wrong[:show]:
        typer.echo(f"{w['recipe']} #{w['index']}: {w['text']}\n   gold      {w['gold']}\n"
                   f"   predicted {w['predicted']}  p={w['p']:.2f}")
    if len(wrong) > show:
        typer.echo(f"... and {len(wrong) - show} more wrong sentences (--show N, or --json for all)")


def _show_errors(n_wrong: int, errors: dict[str, int], search_errors: int) -> None:
    if errors:
        typer.echo(f"wrong sentences ({n_wrong}) by what they got wrong: "
                   + ", ".join(f"{k} {n}" for k, n in errors.items()))
        typer.echo(f"search errors: {search_errors} of the {n_wrong} (the model scores the gold higher than what "
                   "the search found; the rest are the model's errors)")


def _segmentation(dirs: list[Path], as_json: bool) -> None:
    from bakebot.evaluate.segmentation import evaluate_segmentation

    score = evaluate_segmentation(_load(dirs))
    d = score.as_dict()
    if as_json:
        typer.echo(json.dumps(d, indent=2, ensure_ascii=False))
        return
    typer.echo(
        f"sentence boundaries: precision {score.precision:.4f}  recall {score.recall:.4f}  F1 {score.f1:.4f}"
    )


def _progress(as_json: bool) -> Callable[[Job, dict[str, Any]], None] | None:
    """A line on stderr for each model a protocol trains (none with ``--json``)."""
    if as_json:
        return None

    def say(job: Job, r: dict[str, Any]) -> None:
        typer.echo(f"  {job.key()}: sentence {r['sentence_accuracy']:.3f}", err=True)

    return say


def _cross_validate(
    dirs: list[Path], k: int, seed: int, out: Path, as_json: bool, config: dict[str, object], show: int | None
) -> None:
    from bakebot.evaluate.protocol import cross_validate

    recipes = _load(dirs)
    res = cross_validate(recipes, k=k, seed=seed, cache=out / "cache", progress=_progress(as_json), config=config)
    if as_json:
        typer.echo(json.dumps(res, indent=2))
        return
    f = res["full"]
    if show:
        _show_wrong(f["wrong"], show)
    typer.echo(f"{k}-fold cross-validation over {res['recipes']} recipes, seed {seed}, full features"
               f"{_settings(res['config'])}")
    typer.echo(f"{'sentences right, all folds':36}{f['sentences_right']}/{f['sentences']} "
               f"({f['sentences_right'] / f['sentences']:.1%})")
    typer.echo(f"{'sentence accuracy, mean (std)':36}{f['sentence_accuracy']['mean']:.1%} "
               f"({f['sentence_accuracy']['std']:.1%})")
    typer.echo(f"{'recipe accuracy, gold sentences':36}{f['recipe_accuracy']['mean']:.1%} "
               f"({f['recipe_accuracy']['std']:.1%})")
    if show is not None:
        _show_errors(len(f["wrong"]), f["errors"], f["search_errors"])


def _data_curve(train_dirs: list[Path], test_dirs: list[Path], orders: int, seed: int, out: Path,
                as_json: bool) -> None:
    from bakebot.evaluate.protocol import data_curve
    from bakebot.files import write_text_atomic

    train, test = _load(train_dirs), _load(test_dirs)
    c = data_curve(train, test, n_orders=orders, seed=seed, cache=out / "cache", progress=_progress(as_json))
    write_text_atomic(out / "data_curve.json", json.dumps(c, indent=2))
    if as_json:
        typer.echo(json.dumps(c, indent=2))
        return
    typer.echo(f"{c['test_recipes']} test recipes ({c['sentences']} sentences), full features trained on growing "
               f"sets of the {c['train_recipes']} training recipes, {orders} random order(s), seed {seed}: mean (std)")
    typer.echo(f"{'training recipes':>18}{'sentence accuracy':>20}{'recipe accuracy, gold sentences':>34}")
    for n in c["sizes"]:
        f = c["full"][str(n)]
        typer.echo(f"{n:>18}" + f"{f['sentence_accuracy']['mean']:.1%} ({f['sentence_accuracy']['std']:.1%})".rjust(20)
                   + f"{f['recipe_accuracy']['mean']:.1%} ({f['recipe_accuracy']['std']:.1%})".rjust(34))
    if (slope := c["sentence_accuracy_per_doubling"]) is not None:
        typer.echo(f"each doubling of the training recipes (from 10 up) adds {100 * slope:.1f} points of sentence "
                   "accuracy (least squares on log2 of the size)")
    typer.echo(f"wrote {out}/data_curve.json")


def _settings(config: dict[str, object], lead: str = "") -> str:
    """The non-default settings of the models trained, for a result's heading: ", ablate numbers"."""
    if not config:
        return ""
    return lead + "".join(f", {name} {'+'.join(v) if isinstance(v, tuple) else v}" for name, v in config.items())


def _paper(
    dirs: list[Path], splits: int, seed: int, curve: bool, out: Path, as_json: bool, config: dict[str, object]
) -> None:
    from bakebot.evaluate.protocol import (
        CURVE_METRICS,
        METRICS,
        PAPER_FIGURES,
        learning_curve,
        paper_protocol,
        plot_learning_curve,
        search_errors_text,
    )

    res = load_corpus(dirs, check=False)
    recipes = res.recipes
    if not recipes:
        raise BakebotError(f"no recipes in {', '.join(map(str, dirs))}")
    cache = out / "cache"

    if curve:
        c = learning_curve(recipes, n_splits=min(splits, 5) if splits == 20 else splits, seed=seed, cache=cache,
                           progress=_progress(as_json))
        from bakebot.files import write_text_atomic

        write_text_atomic(out / "learning_curve.json", json.dumps(c, indent=2))
        plot_learning_curve(c, CURVE_METRICS["sentence"], out / "learning_curve_sentences.png",
                            "Instruction-level inference (paper Fig. 6)")
        plot_learning_curve(c, CURVE_METRICS["recipe"], out / "learning_curve_recipes.png",
                            "End-to-end inference (paper Fig. 7)")
        if as_json:
            typer.echo(json.dumps(c, indent=2))
        else:
            typer.echo(f"wrote {out}/learning_curve.json and the two PNGs beside it")
        return
    result = paper_protocol(recipes, n_splits=splits, seed=seed, cache=cache, progress=_progress(as_json),
                            config=config)
    if as_json:
        typer.echo(json.dumps(result, indent=2))
        return
    settings = result.pop("config", {})
    typer.echo(f"2012 corpus, {splits} random 45/15 splits, seed {seed}{_settings(settings, ', full features')}: "
               "mean (std); exact sequences, and end states as the paper's evaluator compared them")
    typer.echo(f"{'features':10}" + "".join(f"{m.replace('_accuracy', '').replace('_', ' '):>21}" for m in METRICS))
    for fs, f in result.items():
        typer.echo(f"{fs:10}" + "".join(f"{f[m]['mean']:.1%} ({f[m]['std']:.1%})".rjust(21) for m in METRICS))
    paper = [f"{PAPER_FIGURES[m]:.1%}" if m in PAPER_FIGURES else "" for m in METRICS]
    typer.echo(f"{'the paper':10}" + "".join(f"{c:>21}" for c in paper))
    if errors := search_errors_text(result):
        typer.echo(f"search errors, all {splits} splits: {errors}")


def bench_cmd(
    corpus: Corpus = None,
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    repeat: Annotated[int, typer.Option(help="Times each recipe is parsed; the best time counts.")] = 3,
    as_json: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """Parse time per recipe, training time, and how parse time grows with sentences and ingredients."""
    from bakebot.evaluate.parse_bench import bench
    from bakebot.evaluate.planner_bench import bench_planner
    from bakebot.pipeline import gold_action_plan

    recipes = _load(_corpus_dirs(corpus, "bakebot/dev"))
    result = bench(recipes, load_model(model), repeat=repeat,
                   train_dirs=_corpus_dirs(None, "bakebot/train") if corpus is None else None)
    result["motion_planner"] = bench_planner([gold_action_plan(r.path) for r in recipes], repeats=1)
    if as_json:
        typer.echo(json.dumps(result, indent=2))
        return
    for k, v in result.items():
        typer.echo(f"{k:32} {json.dumps(v)}")
