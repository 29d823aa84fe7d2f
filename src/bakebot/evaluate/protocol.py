"""The paper's experiments on the 2012 corpus: repeated random 45/15 splits (5.2) and the
learning curves of Figures 6 and 7; k-fold cross-validation over any corpus; and how a
fixed test set's scores grow with the number of training recipes (:func:`data_curve`).

Every (feature set, split, training size) is one job; jobs run in parallel processes and
each result is written atomically to a cache folder as it finishes, so an interrupted run
resumes where it stopped and a finished one is read back, not recomputed.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from bakebot.corpus import CorpusRecipe
from bakebot.errors import ModelError
from bakebot.evaluate.grounding import evaluate
from bakebot.files import atomic_path, write_text_atomic
from bakebot.language.model import Grounder, feature_set_version

if TYPE_CHECKING:
    from matplotlib.figure import Figure

METRICS = ("sentence_accuracy", "recipe_accuracy", "sentence_accuracy_no_numbers", "recipe_accuracy_no_numbers",
           "sentence_accuracy_end_state", "recipe_accuracy_end_state")
#: the paper's figures (one test split of 15 recipes): its evaluator counted a sentence or a
#: recipe right when it left the gold end state (:func:`bakebot.evaluate.grounding.end_state`)
PAPER_FIGURES = {"sentence_accuracy_end_state": 0.49, "recipe_accuracy_end_state": 4 / 15}
#: how each feature set searches in the paper's protocol: the ``paper`` features as the
#: paper's code searched (beam 10, depth 7 per sentence; the recipe beam of 2 is the default)
PROTOCOL_SEARCH: dict[str, tuple[tuple[str, Any], ...]] = {"paper": (("beam_width", 10), ("depth", 7)), "full": ()}
#: what the paper's Figures 6 (sentences) and 7 (recipes) plot
CURVE_METRICS = {"sentence": "sentence_accuracy_end_state", "recipe": "recipe_accuracy_end_state"}


@dataclass(frozen=True)
class Job:
    feature_set: str
    split: int
    size: int
    train: tuple[str, ...]
    test: tuple[str, ...]
    seed: int
    config: tuple[tuple[str, Any], ...] = ()  # Grounder settings other than its defaults

    def key(self) -> str:
        # What the model means is part of the key (its feature set's version, the data, the
        # config): results of a model that meant something else are not reused.
        version = feature_set_version(self.feature_set)
        h = hashlib.sha256(json.dumps([self.train, self.test, version, self.config]).encode()).hexdigest()[:10]
        return f"{self.feature_set}-s{self.split}-n{self.size}-seed{self.seed}-{h}"


def splits(ids: Sequence[str], n: int, seed: int, test_size: int = 15) -> list[tuple[list[str], list[str]]]:
    """``n`` random (train, test) splits; the train part is in a random order (for the curves)."""
    if len(ids) <= test_size:
        raise ModelError(f"need more than {test_size} recipes for a split; got {len(ids)}")
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        perm = [ids[i] for i in rng.permutation(len(ids))]
        out.append((perm[test_size:], perm[:test_size]))
    return out


def folds(ids: Sequence[str], k: int, seed: int) -> list[tuple[list[str], list[str]]]:
    """``k`` (train, test) folds: every recipe is tested once, by a model that never saw it."""
    if k < 2 or len(ids) < k:
        raise ModelError(f"need at least 2 folds and a recipe per fold; got {k} folds of {len(ids)} recipes")
    rng = np.random.default_rng(seed)
    perm = [ids[i] for i in rng.permutation(len(ids))]
    return [([r for j, r in enumerate(perm) if j % k != f], perm[f::k]) for f in range(k)]


_RECIPES: dict[str, CorpusRecipe] = {}


def _init(recipes: dict[str, CorpusRecipe]) -> None:
    _RECIPES.clear()
    _RECIPES.update(recipes)


def _run(job: Job) -> dict[str, Any]:
    model = Grounder(feature_set=job.feature_set, random_state=job.seed, **dict(job.config))
    model.fit([_RECIPES[i] for i in job.train])
    # The 2012 corpus has no instruction text of its own: recipes are scored on its sentences.
    sc = evaluate(model, [_RECIPES[i] for i in job.test], splitter=None)
    d = sc.as_dict()
    scores = {k: v for k, v in d.items() if k in METRICS}
    return scores | {"sentences": sc.sentences, "sentences_right": sc.sentence_correct, "errors": d["errors"],
                     "wrong": d["wrong"], "search_errors": sc.search_errors,
                     "predictions": [pr.as_dict() for pr in sc.predictions]}


def run_jobs(
    jobs: Sequence[Job],
    recipes: Sequence[CorpusRecipe],
    cache: Path | None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
    required: Sequence[str] = (),
) -> dict[str, dict[str, Any]]:
    """Each job's result, read from ``cache`` when it holds it (with every key of
    ``required``: an entry from before a result recorded them is recomputed), else computed."""
    by_id = {r.id: r for r in recipes}
    results: dict[str, dict[str, Any]] = {}
    todo = []
    for job in jobs:
        f = cache / f"{job.key()}.json" if cache else None
        if f is not None and f.exists():
            try:
                cached = json.loads(f.read_text())
                if isinstance(cached, dict) and all(k in cached for k in required):
                    results[job.key()] = cached
                    continue
            except (OSError, json.JSONDecodeError):
                pass  # a damaged cache entry is recomputed
        todo.append(job)
    workers = workers or min(len(todo), os.cpu_count() or 1) or 1
    if todo:
        with ProcessPoolExecutor(max_workers=workers, initializer=_init, initargs=(by_id,)) as pool:
            for job, res in zip(todo, pool.map(_run, todo), strict=True):
                results[job.key()] = res
                if cache is not None:
                    write_text_atomic(cache / f"{job.key()}.json", json.dumps(res))
                if progress:
                    progress(job, res)
    return results


def _summary(values: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    return {
        m: {
            "mean": round(float(np.mean([v[m] for v in values])), 4),
            "std": round(float(np.std([v[m] for v in values])), 4),
        }
        for m in METRICS
    }


def _search_errors(values: list[dict[str, Any]]) -> dict[str, int]:
    """The wrong sentences of all the jobs and how many of them are search errors (the gold
    scored above what the search found); nothing when a job's result does not hold them."""
    if not all("search_errors" in v and "wrong" in v for v in values):
        return {}
    return {"sentences_wrong": sum(len(v["wrong"]) for v in values),
            "search_errors": sum(v["search_errors"] for v in values)}


def search_errors_text(result: Mapping[str, Any]) -> str:
    """The search errors of each feature set of a protocol's result, as one line of text; empty
    when a feature set's result does not hold them."""
    sets = {fs: f for fs, f in result.items() if fs != "config"}
    if not all("search_errors" in f for f in sets.values()):
        return ""
    counts = ", ".join(f"{fs} {f['search_errors']} of {f['sentences_wrong']} wrong sentences" for fs, f in sets.items())
    return counts + " (a search error: the model scores the gold above what the search found)"


def _checked(config: Mapping[str, Any] | None, feature_sets: Sequence[str]) -> tuple[tuple[str, Any], ...]:
    """``config`` as a job's settings (sorted pairs), checked by building each feature set's
    model with them: a bad setting fails here, not in a worker."""
    settings = tuple(sorted((config or {}).items()))
    for fs in feature_sets:
        Grounder(feature_set=fs, **dict(settings))
    return settings


def paper_protocol(
    recipes: Sequence[CorpusRecipe],
    n_splits: int = 20,
    seed: int = 0,
    feature_sets: Sequence[str] = ("paper", "full"),
    cache: Path | None = None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
    config: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Mean and spread of the scores over ``n_splits`` random 45/15 splits, per feature set.

    ``config`` sets :class:`Grounder` parameters (``ablate``, ``l2``, ...) of the ``full``
    models, to compare settings on the same splits; the ``paper`` baseline stays as the
    paper's code ran it. With a ``config``, the result records it under ``"config"``."""
    settings = _checked(config, [fs for fs in feature_sets if fs == "full"])
    search = {fs: PROTOCOL_SEARCH.get(fs, ()) for fs in feature_sets}
    if settings and "full" in search:
        search["full"] = tuple(sorted((dict(search["full"]) | dict(settings)).items()))
    ids = sorted(r.id for r in recipes)
    parts = splits(ids, n_splits, seed)
    jobs = [
        Job(fs, s, len(tr), tuple(tr), tuple(te), seed, search[fs])
        for fs in feature_sets
        for s, (tr, te) in enumerate(parts)
    ]
    res = run_jobs(jobs, recipes, cache, workers, progress)
    out: dict[str, Any] = {}
    for fs in feature_sets:
        values = [res[j.key()] for j in jobs if j.feature_set == fs]
        out[fs] = _summary(values) | _search_errors(values)
    if settings:
        out["config"] = dict(settings)
    return out


def cross_validate(
    recipes: Sequence[CorpusRecipe],
    k: int = 4,
    seed: int = 0,
    feature_sets: Sequence[str] = ("full",),
    cache: Path | None = None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
    config: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """``k``-fold cross-validation over recipes: mean and spread over the folds, the share
    of all sentences right (each sentence scored once, on its gold sentence boundaries), and
    the wrong sentences of all folds with what they got wrong (as ``bakebot evaluate model`` lists them),
    and the calibration of the fold models' p on the sentences they did not see (ECE, MCE, Brier).

    ``config`` sets :class:`Grounder` parameters (``l2``, ``lexical_l2``, ``beam_width``, ...)
    for every fold's model, to compare settings on the same folds."""
    settings = _checked(config, feature_sets)
    ids, jobs = _fold_jobs(recipes, k, seed, feature_sets, settings)
    res = run_jobs(jobs, recipes, cache, workers, progress)
    out: dict[str, Any] = {"folds": k, "seed": seed, "recipes": len(ids), "config": dict(settings)}
    for fs in feature_sets:
        values = [res[j.key()] for j in jobs if j.feature_set == fs]
        total = {n: sum(v[n] for v in values) for n in ("sentences", "sentences_right")} | _search_errors(values)
        errors = sum((Counter(v["errors"]) for v in values), Counter[str]())
        # every sentence of the corpus is tested once: the wrong ones of all folds, in corpus order
        wrong = sorted((w for v in values for w in v["wrong"]), key=lambda w: (w["recipe"], w["index"]))
        out[fs] = _summary(values) | total | {"errors": dict(errors.most_common()), "wrong": wrong}
        if all("predictions" in v for v in values):
            # the fold models are not calibrated: this is their p as the search gives it
            from bakebot.evaluate.calibration import reliability

            preds = [s for v in values for s in v["predictions"]]
            rel = reliability([s["p"] for s in preds], [s["right"] for s in preds])
            out[fs]["calibration"] = {k: round(getattr(rel, k), 4) for k in ("ece", "mce", "brier")}
    return out


def _fold_jobs(
    recipes: Sequence[CorpusRecipe], k: int, seed: int, feature_sets: Sequence[str],
    settings: tuple[tuple[str, Any], ...],
) -> tuple[list[str], list[Job]]:
    ids = sorted(r.id for r in recipes)
    parts = folds(ids, k, seed)
    return ids, [Job(fs, f, len(tr), tuple(tr), tuple(te), seed, settings)
                 for fs in feature_sets for f, (tr, te) in enumerate(parts)]


def out_of_fold(
    recipes: Sequence[CorpusRecipe],
    k: int = 4,
    seed: int = 0,
    feature_set: str = "full",
    cache: Path | None = None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
    config: Mapping[str, Any] | None = None,
) -> list[list[dict[str, Any]]]:
    """Each fold's sentence predictions (:class:`~bakebot.evaluate.grounding.SentencePrediction`
    as dicts, each sentence from its gold start state by the model of the fold that did not
    see it): the folds and the jobs of :func:`cross_validate`, sharing its cache."""
    settings = _checked(config, [feature_set])
    _, jobs = _fold_jobs(recipes, k, seed, [feature_set], settings)
    res = run_jobs(jobs, recipes, cache, workers, progress, required=("predictions",))
    return [res[j.key()]["predictions"] for j in jobs]


def learning_curve(
    recipes: Sequence[CorpusRecipe],
    sizes: Sequence[int] = (1, 5, 10, 15, 20, 25, 30, 35, 40, 45),
    n_splits: int = 5,
    seed: int = 0,
    feature_sets: Sequence[str] = ("paper", "full"),
    cache: Path | None = None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
) -> dict[str, Any]:
    """Scores against training size, the test set fixed per split (paper Figures 6 and 7)."""
    ids = sorted(r.id for r in recipes)
    parts = splits(ids, n_splits, seed)
    jobs = [
        Job(fs, s, n, tuple(tr[:n]), tuple(te), seed, PROTOCOL_SEARCH.get(fs, ()))
        for fs in feature_sets
        for s, (tr, te) in enumerate(parts)
        for n in sizes
        if n <= len(tr)
    ]
    res = run_jobs(jobs, recipes, cache, workers, progress)
    out: dict[str, Any] = {"sizes": list(sizes), "splits": n_splits, "seed": seed}
    for fs in feature_sets:
        out[fs] = {
            str(n): _summary([res[j.key()] for j in jobs if j.feature_set == fs and j.size == n]) for n in sizes
        }
    return out


def doubling_sizes(n: int, start: int = 5) -> list[int]:
    """Training sizes for :func:`data_curve`: ``start``, doubled while below ``n``, then ``n``."""
    if n < 1:
        raise ModelError("need at least one training recipe")
    sizes = []
    size = start
    while size < n:
        sizes.append(size)
        size *= 2
    return [*sizes, n]


def per_doubling(curve: Mapping[str, Any], metric: str = "sentence_accuracy", smallest: int = 10) -> float | None:
    """How much ``metric`` gains with each doubling of the training recipes: the least-squares
    slope of its mean against log2(size), over the sizes of at least ``smallest`` recipes
    (the first few recipes gain far more than the rest); ``None`` below two such sizes."""
    points = [(np.log2(n), curve["full"][str(n)][metric]["mean"]) for n in curve["sizes"] if n >= smallest]
    if len(points) < 2:
        return None
    x, y = np.array(points).T
    return round(float(np.polyfit(x, y, 1)[0]), 4)


def data_curve(
    train: Sequence[CorpusRecipe],
    test: Sequence[CorpusRecipe],
    sizes: Sequence[int] | None = None,
    n_orders: int = 3,
    seed: int = 0,
    cache: Path | None = None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
) -> dict[str, Any]:
    """Scores of ``full`` models on a fixed ``test`` set against the number of ``train``
    recipes they learn from: how accuracy grows with labelled data.

    The training recipes are put in ``n_orders`` random orders (seeded) and each order is
    grown through ``sizes`` (default :func:`doubling_sizes`); every size is one model, mean
    and spread over the orders. All the recipes are one training set whatever the order, so
    that size is trained once."""
    ids = sorted(r.id for r in train)
    test_ids = tuple(sorted(r.id for r in test))
    if not ids or not test_ids:
        raise ModelError(f"need training and test recipes; got {len(ids)} and {len(test_ids)}")
    if overlap := set(ids) & set(test_ids):
        raise ModelError(f"{len(overlap)} recipe(s) in both the training and the test set, e.g. {min(overlap)}")
    if n_orders < 1:
        raise ModelError(f"need at least one order of the training recipes; got {n_orders}")
    sizes = list(sizes) if sizes is not None else doubling_sizes(len(ids))
    if bad := [n for n in sizes if not 1 <= n <= len(ids)]:
        raise ModelError(f"training sizes must lie in 1..{len(ids)} (the training recipes); got {bad}")
    rng = np.random.default_rng(seed)
    orders = [[ids[i] for i in rng.permutation(len(ids))] for _ in range(n_orders)]
    jobs = {(o, n): Job("full", o if n < len(ids) else 0, n, tuple(sorted(order[:n])), test_ids, seed)
            for o, order in enumerate(orders) for n in sizes}
    res = run_jobs(list(dict.fromkeys(jobs.values())), [*train, *test], cache, workers, progress)
    by_size = {n: [res[jobs[o, n].key()] for o in range(n_orders)] for n in sizes}
    out: dict[str, Any] = {"sizes": sizes, "orders": n_orders, "seed": seed, "train_recipes": len(ids),
                           "test_recipes": len(test_ids)}
    out["full"] = {str(n): _summary(v) | {"sentences_right": [r["sentences_right"] for r in v]}
                   for n, v in by_size.items()}
    out["sentences"] = by_size[sizes[0]][0]["sentences"]
    out["sentence_accuracy_per_doubling"] = per_doubling(out)
    return out


def learning_curve_figure(curve: dict[str, Any], metric: str, title: str) -> Figure:
    """The learning curve's ``metric`` against the training size, one line per feature set, the
    paper's figure dashed; the legend sits below the axes, so it hides no point."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.4), dpi=120, layout="constrained")
    sizes = curve["sizes"]
    for fs in ("paper", "full"):
        if fs not in curve:
            continue
        mean = [curve[fs][str(n)][metric]["mean"] for n in sizes]
        std = [curve[fs][str(n)][metric]["std"] for n in sizes]
        ax.errorbar(sizes, mean, yerr=std, marker="o", capsize=3, label=f"{fs} features")
    ref = PAPER_FIGURES.get(metric)
    if ref is not None:
        ax.axhline(ref, color="grey", linestyle="--", label="paper, 45 recipes")
    ax.set_xlabel("training recipes")
    ax.set_ylabel(metric.replace("_", " "))
    ax.set_ylim(0, 1)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    fig.legend(loc="outside lower center", ncols=3, frameon=False)
    return fig


def plot_learning_curve(curve: dict[str, Any], metric: str, path: Path, title: str) -> None:
    """:func:`learning_curve_figure` written as a PNG at ``path``, atomically."""
    import matplotlib.pyplot as plt

    fig = learning_curve_figure(curve, metric, title)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
