"""``bakebot evaluate EXPERIMENT``: one subcommand per experiment, each a thin wrapper over
one function of :mod:`bakebot.evaluate`.

- ``model``: the model's scores on a labelled corpus (:func:`~bakebot.evaluate.grounding.evaluate`);
- ``folds``: k-fold cross-validation (:func:`~bakebot.evaluate.protocol.cross_validate`);
- ``paper``: the paper's random 45/15 splits (:func:`~bakebot.evaluate.protocol.paper_protocol`);
- ``learning-curve``: the paper's Figures 6 and 7 (:func:`~bakebot.evaluate.protocol.learning_curve`),
  or with ``--test`` fixed test recipes against growing training sets
  (:func:`~bakebot.evaluate.protocol.data_curve`);
- ``segmentation``: sentence splitting (:func:`~bakebot.evaluate.segmentation.evaluate_segmentation`);
- ``ids``: the derived ingredient ids (:func:`~bakebot.evaluate.ids.id_agreement`);
- ``questions``: recipe accuracy against questions asked of a gold partner
  (:func:`~bakebot.evaluate.questions.question_curve`).
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from bakebot.cli.language import Ablate, Corpus, _ablate, _corpus_dirs, _load
from bakebot.corpus import CorpusRecipe, load_corpus
from bakebot.errors import BakebotError
from bakebot.language import load_model

if TYPE_CHECKING:
    from bakebot.evaluate.protocol import Job

evaluate_app = typer.Typer(
    help="Score the model, its training protocols, sentence splitting or ingredient ids against labelled corpora.",
    no_args_is_help=True,
)


def register(app: typer.Typer) -> None:
    app.add_typer(evaluate_app, name="evaluate", short_help="Score the model, its protocols, splitting and ids.")


ModelFile = Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")]
Json = Annotated[bool, typer.Option("--json", help="Print the result as JSON.")]
Seed = Annotated[int, typer.Option(help="Seed of the splits, folds or orders.")]
Out = Annotated[Path, typer.Option(help="Folder for the results and the resumable cache of trained models.")]
L2 = Annotated[float | None, typer.Option(help="The L2 regularisation of the full models trained.")]
LexicalL2 = Annotated[float | None, typer.Option(help="The word features' L2 factor of the full models trained.")]
Margin = Annotated[
    float | None, typer.Option(help="Score margin that ends a prediction's search early, of the full models trained.")
]
DEFAULT_OUT = Path("out/evaluate")


def _config(
    l2: float | None, lexical_l2: float | None, margin: float | None, ablate: list[str] | None
) -> dict[str, object]:
    """The :class:`Grounder` settings of the full models a protocol trains (only those given)."""
    config: dict[str, object] = {k: v for k, v in (("l2", l2), ("lexical_l2", lexical_l2)) if v is not None}
    if groups := _ablate(ablate):
        config["ablate"] = groups
    if margin is not None:
        config["margin"] = _positive_margin(margin)
    return config


def _positive_margin(margin: float) -> float:
    if not margin > 0:
        raise BakebotError(f"--margin must be > 0; got {margin}")
    return margin


@evaluate_app.command("model", short_help="Score a trained model on a labelled corpus.")
def model_cmd(
    corpus: Corpus = None,
    model: ModelFile = None,
    beam: Annotated[
        int | None, typer.Option(min=1, help="Beam width of the sentence search (default: the model's own).")
    ] = None,
    margin: Annotated[
        float | None,
        typer.Option(help="Score margin that ends a prediction's search early (default: the model's own)."),
    ] = None,
    show: Annotated[int, typer.Option(min=0, help="How many wrong sentences to list.")] = 20,
    out: Annotated[Path, typer.Option(help="Folder for the reliability diagram (reliability.png).")] = DEFAULT_OUT,
    as_json: Json = False,
) -> None:
    """Score a trained model on a labelled corpus (default: corpus/bakebot/dev), with the calibration of its p.

    The expected calibration error (10 equal-width bins of p), the maximum calibration error and the Brier score of
    each sentence's p from its gold start state against whether it is right; the reliability diagram is written as
    reliability.png under --out, and --json carries the bins."""
    from bakebot.evaluate.calibration import plot_reliability, reliability
    from bakebot.evaluate.grounding import evaluate
    from bakebot.recipe import split_sentences

    recipes = _load(_corpus_dirs(corpus, "bakebot/dev"))
    grounder = load_model(model)
    if beam is not None:
        grounder.beam_width = beam
    if margin is not None:
        grounder.margin = _positive_margin(margin)
    sc = evaluate(grounder, recipes, splitter=split_sentences)
    d = sc.as_dict()
    rel = reliability([s.p for s in sc.predictions], [s.right for s in sc.predictions])
    c = grounder.calibration_
    d["calibration"] = rel.as_dict() | {"model": None if c.identity else c.to_dict()}
    plot_reliability(rel, out / "reliability.png",
                     f"p of the sentences, {'T = ' + format(c.T, '.3g') if not c.identity else 'uncalibrated'}")
    if as_json:
        typer.echo(json.dumps(d, indent=2, ensure_ascii=False))
        return
    _show_wrong(d["wrong"], show)
    typer.echo(f"recipes {sc.recipes}, sentences {sc.sentences}")
    typer.echo(f"sentence accuracy                      {d['sentence_accuracy']:.1%}")
    typer.echo(f"recipe accuracy (end to end)           {d['recipe_accuracy']:.1%}")
    typer.echo(f"recipe accuracy (gold sentences)       {d['recipe_accuracy_gold_sentences']:.1%}")
    typer.echo(f"coverage (gold / predicted)            {d['coverage']:.1%} / {d['predicted_coverage']:.1%}")
    typer.echo(f"by end state (sentences / recipes)     {d['sentence_accuracy_end_state']:.1%} / "
               f"{d['recipe_accuracy_end_state']:.1%}  (the paper's scoring: the kitchen left as the gold leaves it)")
    _show_errors(d["sentences_wrong"], d["errors"], d["search_errors"])
    typer.echo(f"calibration of p ({'T = ' + format(c.T, '.3f') if not c.identity else 'uncalibrated'})        "
               f"ECE {rel.ece:.3f}, MCE {rel.mce:.3f}, Brier {rel.brier:.3f}; wrote {out / 'reliability.png'}")


@evaluate_app.command("folds", short_help="K-fold cross-validation of full-features models.")
def folds_cmd(
    corpus: Corpus = None,
    folds: Annotated[int, typer.Option("--folds", "-k", help="Number of folds.")] = 4,
    seed: Seed = 0,
    out: Out = DEFAULT_OUT,
    show: Annotated[
        int | None,
        typer.Option(min=0, help="How many wrong sentences to list; given, also what the wrong sentences of all "
                     "folds got wrong (default: neither)."),
    ] = None,
    l2: L2 = None,
    lexical_l2: LexicalL2 = None,
    margin: Margin = None,
    ablate: Ablate = None,
    features: Annotated[
        str, typer.Option(help="Feature set of the models: full, or words (full and the learned word classes).")
    ] = "full",
    as_json: Json = False,
) -> None:
    """K-fold cross-validation of full-features models over a corpus's recipes (default: corpus/bakebot/train)."""
    from bakebot.evaluate.protocol import cross_validate

    if features not in ("full", "words"):
        raise BakebotError(f"--features must be full or words; got {features!r}")
    config = _config(l2, lexical_l2, margin, ablate)
    recipes = _load(_corpus_dirs(corpus, "bakebot/train"))
    res = cross_validate(recipes, k=folds, seed=seed, feature_sets=(features,), cache=out / "cache",
                         progress=_progress(as_json), config=config)
    if as_json:
        typer.echo(json.dumps(res, indent=2))
        return
    f = res[features]
    if show:
        _show_wrong(f["wrong"], show)
    typer.echo(f"{folds}-fold cross-validation over {res['recipes']} recipes, seed {seed}, {features} features"
               f"{_settings(res['config'])}")
    typer.echo(f"{'sentences right, all folds':36}{f['sentences_right']}/{f['sentences']} "
               f"({f['sentences_right'] / f['sentences']:.1%})")
    typer.echo(f"{'sentence accuracy, mean (std)':36}{f['sentence_accuracy']['mean']:.1%} "
               f"({f['sentence_accuracy']['std']:.1%})")
    typer.echo(f"{'recipe accuracy, gold sentences':36}{f['recipe_accuracy']['mean']:.1%} "
               f"({f['recipe_accuracy']['std']:.1%})")
    if "calibration" in f:
        c = f["calibration"]
        typer.echo(f"{'calibration of p, out of fold':36}ECE {c['ece']:.3f}, MCE {c['mce']:.3f}, Brier {c['brier']:.3f}"
                   " (uncalibrated fold models; bakebot calibrate fits a model's on these folds)")
    if show is not None:
        _show_errors(len(f["wrong"]), f["errors"], f["search_errors"])


@evaluate_app.command("paper", short_help="The paper's protocol: repeated 45/15 splits.")
def paper_cmd(
    corpus: Corpus = None,
    splits: Annotated[int, typer.Option(min=1, help="Number of random 45/15 splits.")] = 20,
    seed: Seed = 0,
    out: Out = DEFAULT_OUT,
    l2: L2 = None,
    lexical_l2: LexicalL2 = None,
    margin: Margin = None,
    ablate: Ablate = None,
    as_json: Json = False,
) -> None:
    """The paper's protocol: both feature sets on repeated random 45/15 splits (default: corpus/bakebot-2012)."""
    from bakebot.evaluate.protocol import METRICS, PAPER_FIGURES, paper_protocol, search_errors_text

    config = _config(l2, lexical_l2, margin, ablate)
    recipes = _unchecked(_corpus_dirs(corpus, "bakebot-2012"))
    result = paper_protocol(recipes, n_splits=splits, seed=seed, cache=out / "cache", progress=_progress(as_json),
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


@evaluate_app.command("learning-curve", short_help="Scores against the number of training recipes.")
def learning_curve_cmd(
    corpus: Corpus = None,
    test: Annotated[
        list[Path] | None,
        typer.Option("--test", help="Fixed test recipes (corpus folders): the --corpus recipes are then the training "
                     "recipes, taken in --splits random orders, each grown 5, 10, 20, ... up to all of them."),
    ] = None,
    splits: Annotated[
        int | None, typer.Option(min=1, help="Number of random splits [5]; with --test, of random orders [3].")
    ] = None,
    seed: Seed = 0,
    out: Out = DEFAULT_OUT,
    as_json: Json = False,
) -> None:
    """Scores against the number of training recipes (paper Figures 6 and 7), or with --test of fixed test recipes.

    Without --test: the paper's Figures 6 and 7 on the 2012 corpus (default: corpus/bakebot-2012), written as
    learning_curve.json and two PNGs. With --test: how the --test recipes' scores grow with the number of training
    recipes (default: corpus/bakebot/train), written as data_curve.json."""
    if test:
        _data_curve(_corpus_dirs(corpus, "bakebot/train"), test, 3 if splits is None else splits, seed, out, as_json)
        return
    from bakebot.evaluate.protocol import learning_curve
    from bakebot.evaluate.results import write_curve_pngs
    from bakebot.files import write_text_atomic

    recipes = _unchecked(_corpus_dirs(corpus, "bakebot-2012"))
    c = learning_curve(recipes, n_splits=5 if splits is None else splits, seed=seed, cache=out / "cache",
                       progress=_progress(as_json))
    write_text_atomic(out / "learning_curve.json", json.dumps(c, indent=2))
    write_curve_pngs(c, out)
    if as_json:
        typer.echo(json.dumps(c, indent=2))
    else:
        typer.echo(f"wrote {out}/learning_curve.json and the two PNGs beside it")


@evaluate_app.command("segmentation", short_help="Score sentence splitting against gold sentences.")
def segmentation_cmd(corpus: Corpus = None, as_json: Json = False) -> None:
    """Score sentence splitting against the gold sentences of a corpus (default: corpus/bakebot/dev)."""
    from bakebot.evaluate.segmentation import evaluate_segmentation

    score = evaluate_segmentation(_load(_corpus_dirs(corpus, "bakebot/dev")))
    if as_json:
        typer.echo(json.dumps(score.as_dict(), indent=2, ensure_ascii=False))
        return
    typer.echo(
        f"sentence boundaries: precision {score.precision:.4f}  recall {score.recall:.4f}  F1 {score.f1:.4f}"
    )


@evaluate_app.command("ids", short_help="Score ingredient ids against the corpus's ids.")
def ids_cmd(
    corpus: Annotated[
        list[Path] | None, typer.Option("--corpus", help="Corpus files or folders (searched for *.json).")
    ] = None,
    show: Annotated[int, typer.Option(min=0, help="How many mismatches to list.")] = 20,
    as_json: Json = False,
) -> None:
    """Score the ingredient ids derived from the ingredient lines against a corpus's (default: corpus/bakebot/dev)."""
    from bakebot.corpus import corpus_files
    from bakebot.evaluate.ids import id_agreement

    # a missing path is a CorpusError: one line, status 2
    loaded = load_corpus(list(corpus_files(_corpus_dirs(corpus, "bakebot/dev"))), check=False)
    # Only files with ids of their own can be compared: unlabelled files (no sentences) list plain lines.
    score = id_agreement([r for r in loaded.recipes if r.sentences])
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


@evaluate_app.command("questions", short_help="Recipe accuracy against questions asked of a gold partner.")
def questions_cmd(
    corpus: Corpus = None,
    model: ModelFile = None,
    budget: Annotated[
        list[int] | None,
        typer.Option("--questions", min=0, help="A number of questions per recipe (repeat for more; default 0, 1, 2, "
                     "3 and 5)."),
    ] = None,
    seed: Annotated[int, typer.Option(help="Seed of the sentences asked at random.")] = 0,
    out: Annotated[Path, typer.Option(help="Folder for questions.json and questions.png.")] = DEFAULT_OUT,
    as_json: Json = False,
) -> None:
    """Recipe accuracy end to end against the questions asked per recipe (default corpus: corpus/bakebot/dev).

    Before each recipe is scored, a partner who answers from the gold labels (the gold reading when it is among
    the choices, else "do it for me") is asked about the N sentences the model is least sure of, and, beside it,
    about N sentences drawn at random. Writes questions.json and questions.png under --out."""
    from bakebot.evaluate.questions import BUDGETS, draw_curve, question_curve
    from bakebot.files import write_text_atomic
    from bakebot.recipe import split_sentences

    recipes = _load(_corpus_dirs(corpus, "bakebot/dev"))
    curve = question_curve(load_model(model), recipes, split_sentences, tuple(budget or BUDGETS), seed)
    d = curve.as_dict()
    write_text_atomic(out / "questions.json", json.dumps(d, indent=2))
    draw_curve(curve, out / "questions.png")
    if as_json:
        typer.echo(json.dumps(d, indent=2))
        return
    typer.echo(f"{d['recipes']} recipes, {d['sentences']} sentences; a gold partner answers (the gold reading when "
               f"offered, else do it for me); random seed {seed}")
    typer.echo(f"{'questions':>10}{'asked/recipe':>14}{'least sure: exact':>20}{'changed':>9}{'gold offered':>14}"
               f"{'random: exact':>16}{'changed':>9}")
    for n in d["budgets"]:
        ls, rnd = d["least-sure"][str(n)], d["random"][str(n)]
        typer.echo(f"{n:>10}{ls['questions_per_recipe']:>14.2f}"
                   + f"{ls['recipe_accuracy']:.1%} ({ls['recipes_exact']})".rjust(20)
                   + f"{ls['readings_changed']:>9}{ls['gold_offered']:>8}/{ls['questions']:<5}"
                   + f"{rnd['recipe_accuracy']:.1%} ({rnd['recipes_exact']})".rjust(16)
                   + f"{rnd['readings_changed']:>9}")
    typer.echo(f"wrote {out}/questions.json and {out}/questions.png")


def _unchecked(dirs: list[Path]) -> list[CorpusRecipe]:
    """The recipes of ``dirs`` as the paper's protocols read them: not validated (the 2012 corpus's gold)."""
    recipes = load_corpus(dirs, check=False).recipes
    if not recipes:
        raise BakebotError(f"no recipes in {', '.join(map(str, dirs))}")
    return list(recipes)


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


def _progress(as_json: bool) -> Callable[[Job, dict[str, Any]], None] | None:
    """A line on stderr for each model a protocol trains (none with ``--json``)."""
    if as_json:
        return None

    def say(job: Job, r: dict[str, Any]) -> None:
        typer.echo(f"  {job.key()}: sentence {r['sentence_accuracy']:.3f}", err=True)

    return say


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
