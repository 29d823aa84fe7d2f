"""The paper's section 5, reproduced in one run: ``bakebot experiments``.

:func:`run_experiments` computes every figure and returns them as one JSON-ready dict;
:func:`bakebot.evaluate.results.write_results` writes that dict as ``results.json``, the two
learning-curve PNGs and ``RESULTS.md`` (tables with the paper's figure beside ours).

The sections:

1. sentence and recipe accuracy on the 2012 corpus, the paper's protocol (random 45/15
   splits), ``paper`` and ``full`` features, with and without the numbers (5.2);
2. the learning curves of Figures 6 and 7;
3. the shipped model on ``corpus/bakebot/dev``, and how its scores grow with the training recipes;
4. coverage: the share of gold sentences the robot does alone, by capability profile (5.3);
5. repeated trials of the bundled Afghan Biscuits on the simulated robot (5.1).

The slow part (training one model per split and training size) goes through the
resumable cache of :mod:`bakebot.evaluate.protocol`; an interrupted run resumes.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from bakebot.corpus import CorpusRecipe, default_corpus, load_corpus
from bakebot.errors import BakebotError
from bakebot.evaluate.coverage import COVERAGE_CORPORA, coverage_by_corpus

CURVE_SIZES = (1, 5, 10, 15, 20, 25, 30, 35, 40, 45)
QUICK_CURVE_SIZES = (1, 10, 45)
#: the training sizes of a quick run's data curve on dev (a full run doubles from 5 to all of train)
QUICK_DATA_SIZES = (5, 10)
FEATURE_SETS = ("paper", "full")
RECOVERIES = ("paper", "full")
TRIALS_RECIPE = "recipes/afghan-biscuits.json"
#: the profile the trials run under: the paper's robot (Afghan Biscuits needs nothing more)
TRIALS_PROFILE = "paper"
#: paper 5.3: 76% of the corpus sentences supported (README: 321 of 422; 84 noop, 17 grease)
PAPER_COVERAGE = 0.76

Progress = Callable[[str], None]


@dataclass(frozen=True, slots=True)
class Settings:
    """What a run of :func:`run_experiments` was asked to do."""

    splits: int = 20
    curve_splits: int = 3
    curve_sizes: tuple[int, ...] = CURVE_SIZES
    trials: int = 27
    seed: int = 0
    quick: bool = False
    data_orders: int = 3  # random orders of the training recipes in the data curve on dev
    data_sizes: tuple[int, ...] | None = None  # its training sizes (None: doubling, 5 to all)

    @classmethod
    def for_mode(
        cls,
        quick: bool = False,
        splits: int | None = None,
        curve_splits: int | None = None,
        trials: int | None = None,
        seed: int = 0,
    ) -> Settings:
        """The defaults of the mode (``quick``: 3 splits, 1 curve split of sizes 1, 10, 45, 5 trials,
        a data curve of 5 and 10 recipes in 1 order), with the given values in their place."""
        base = cls(seed=seed)
        if quick:
            base = replace(base, splits=3, curve_splits=1, curve_sizes=QUICK_CURVE_SIZES, trials=5, quick=True,
                           data_orders=1, data_sizes=QUICK_DATA_SIZES)
        s = replace(
            base,
            splits=base.splits if splits is None else splits,
            curve_splits=base.curve_splits if curve_splits is None else curve_splits,
            trials=base.trials if trials is None else trials,
        )
        for name, value in (("splits", s.splits), ("curve_splits", s.curve_splits), ("trials", s.trials)):
            if value < 1:
                raise BakebotError(f"{name.replace('_', '-')} must be at least 1; got {value}")
        return s

    def command(self, corpus: str | None = None, out: str = "docs") -> str:
        """The ``bakebot experiments`` command line that reproduces these settings."""
        parts = ["bakebot experiments", f"--out {out}"]
        if corpus is not None:
            parts.append(f"--corpus {corpus}")
        if self.quick:
            parts.append("--quick")
        parts += [f"--splits {self.splits}", f"--curve-splits {self.curve_splits}", f"--trials {self.trials}",
                  f"--seed {self.seed}"]
        return " ".join(parts)


# ---------------------------------------------------------------------------------------------
# the experiments


def _load(root: Path, sub: str) -> tuple[list[CorpusRecipe], list[str]]:
    folder = root / sub
    if not folder.is_dir():
        raise BakebotError(f"no corpus folder {folder}; pass --corpus with the folder that holds {sub}/")
    res = load_corpus([folder], check=False)
    recipes = [r for r in res.recipes if r.labelled]
    if not recipes:
        raise BakebotError(f"no labelled recipes in {folder}")
    return recipes, [str(e) for e in res.errors]


def _dev_scores(recipes: Sequence[CorpusRecipe]) -> dict[str, Any]:
    from bakebot.evaluate.grounding import evaluate
    from bakebot.language import default_model_path, load_model
    from bakebot.language.model import feature_set_version
    from bakebot.recipe import split_sentences

    model = load_model()
    d = evaluate(model, recipes, splitter=split_sentences).as_dict(wrong=False)
    d["model"] = default_model_path().name
    d["model_feature_set_version"] = model.training_.get("feature_set_version")
    d["model_is_current"] = model.training_.get("feature_set_version") == feature_set_version(model.feature_set)
    return d


def _trials(n: int, seed: int, workers: int | None) -> dict[str, Any]:
    from bakebot.data import data_path
    from bakebot.evaluate.trials import PAPER_FINISHED, PAPER_MEAN_MINUTES, PAPER_RUNS, trials
    from bakebot.pipeline import gold_action_plan

    plan = gold_action_plan(data_path(TRIALS_RECIPE))
    out: dict[str, Any] = {
        "recipe": plan.title,
        "runs": n,
        "faults": "paper",
        "profile": TRIALS_PROFILE,
        "seeds": [seed, seed + n - 1],
        "reference": {"runs": PAPER_RUNS, "finished": PAPER_FINISHED, "mean_minutes": PAPER_MEAN_MINUTES},
        "recovery": {rec: trials(plan, n, "paper", rec, seed, TRIALS_PROFILE, workers).to_json() for rec in RECOVERIES},
    }
    return out


def run_experiments(
    corpus: Path | None = None,
    settings: Settings | None = None,
    cache: Path | None = None,
    workers: int | None = None,
    progress: Progress | None = None,
    command: str | None = None,
) -> dict[str, Any]:
    """Every figure of the paper's section 5, computed on ``corpus`` (default: :func:`default_corpus`).

    ``cache`` keeps one file per trained model, so an interrupted run resumes; ``progress`` is
    told what is being done. Returns a JSON-ready dict for :func:`bakebot.evaluate.results.write_results`.
    """
    from bakebot.evaluate.protocol import PAPER_FIGURES, data_curve, learning_curve, paper_protocol

    s = settings or Settings()
    root = corpus if corpus is not None else default_corpus()
    if root is None:
        raise BakebotError("no corpus given and none found at ../shared/corpus; pass --corpus DIR")
    say = progress or (lambda _msg: None)
    corpora: dict[str, list[CorpusRecipe]] = {}
    load_errors: dict[str, list[str]] = {}
    for sub in COVERAGE_CORPORA:
        corpora[sub], load_errors[sub] = _load(root, sub)
    old = corpora["bakebot-2012"]

    def job_done(job: Any, res: dict[str, Any]) -> None:
        say(f"  trained {job.feature_set} features on {job.size} recipes (split {job.split}): "
            f"sentence accuracy {res['sentence_accuracy']:.3f}")

    say(f"paper protocol: {s.splits} random 45/15 splits of the 2012 corpus, seed {s.seed}")
    protocol = paper_protocol(old, n_splits=s.splits, seed=s.seed, feature_sets=FEATURE_SETS, cache=cache,
                              workers=workers, progress=job_done)
    say(f"learning curves: sizes {', '.join(map(str, s.curve_sizes))}, {s.curve_splits} split(s)")
    curve = learning_curve(old, sizes=s.curve_sizes, n_splits=s.curve_splits, seed=s.seed,
                           feature_sets=FEATURE_SETS, cache=cache, workers=workers, progress=job_done)
    say("the shipped model on bakebot/dev")
    dev = _dev_scores(corpora["bakebot/dev"])
    say(f"data curve: bakebot/dev against growing sets of bakebot/train, {s.data_orders} order(s)")
    data = data_curve(corpora["bakebot/train"], corpora["bakebot/dev"], sizes=s.data_sizes, n_orders=s.data_orders,
                      seed=s.seed, cache=cache, workers=workers, progress=job_done)
    say("coverage by capability profile")
    cov = coverage_by_corpus(corpora)
    say(f"trials: {s.trials} runs of Afghan Biscuits per recovery policy")
    tri = _trials(s.trials, s.seed, workers)
    return {
        "command": command or s.command(),
        "settings": {
            "splits": s.splits,
            "test_recipes": 15,
            "curve_splits": s.curve_splits,
            "curve_sizes": list(s.curve_sizes),
            "trials": s.trials,
            "seed": s.seed,
            "quick": s.quick,
            "feature_sets": list(FEATURE_SETS),
            "data_orders": s.data_orders,
        },
        "corpora": {k: {"recipes": len(v), "sentences": sum(len(r.sentences) for r in v),
                        "load_errors": load_errors[k]} for k, v in corpora.items()},
        "paper_protocol": protocol,
        "learning_curve": curve,
        "dev": dev,
        "data_curve": data,
        "coverage": cov,
        "trials": tri,
        "paper": {
            **{k: round(v, 4) for k, v in PAPER_FIGURES.items()},
            "coverage": PAPER_COVERAGE,
            "trials": tri["reference"],
        },
    }
