"""The paper's section 5, reproduced in one run: ``bakebot experiments``.

:func:`run_experiments` computes every figure and returns them as one JSON-ready dict;
:func:`write_results` writes that dict as ``results.json``, the two learning-curve PNGs
and ``RESULTS.md`` (tables with the paper's figure beside ours), each file atomically.

The sections:

1. sentence and recipe accuracy on the 2012 corpus, the paper's protocol (random 45/15
   splits), ``paper`` and ``full`` features, with and without the numbers (5.2);
2. the learning curves of Figures 6 and 7;
3. the shipped model on ``corpus/bakebot/dev``, and how its scores grow with the training recipes;
4. coverage: the share of gold sentences the robot does alone, by capability profile (5.3);
5. repeated trials of the bundled Afghan Biscuits on the simulated robot (5.1).

The slow part (training one model per split and training size) goes through the
resumable cache of :mod:`bakebot.language.protocol`; an interrupted run resumes.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from bakebot.corpus import CorpusRecipe, default_corpus, load_corpus
from bakebot.corpus.stats import UNSUPPORTED_2012
from bakebot.errors import BakebotError
from bakebot.files import write_text_atomic
from bakebot.kitchen import Kind
from bakebot.language.protocol import CURVE_METRICS as PAPER_CURVES
from bakebot.language.protocol import search_errors_text

CURVE_SIZES = (1, 5, 10, 15, 20, 25, 30, 35, 40, 45)
QUICK_CURVE_SIZES = (1, 10, 45)
#: the training sizes of a quick run's data curve on dev (a full run doubles from 5 to all of train)
QUICK_DATA_SIZES = (5, 10)
FEATURE_SETS = ("paper", "full")
PROFILES = ("paper", "extended")
RECOVERIES = ("paper", "full")
TRIALS_RECIPE = "recipes/afghan-biscuits.json"
#: the profile the trials run under: the paper's robot (Afghan Biscuits needs nothing more)
TRIALS_PROFILE = "paper"
#: the corpora whose coverage is counted, as folders under the corpus root
COVERAGE_CORPORA = ("bakebot-2012", "bakebot/train", "bakebot/dev")
#: paper 5.3: 76% of the corpus sentences supported (README: 321 of 422; 84 noop, 17 grease)
PAPER_COVERAGE = 0.76
PAPER_FIGURES_NOTE = (
    "The paper reports one test split of 15 recipes (92 sentences): 49% of the sentences and 4/15 recipes right. "
    "Its public evaluator (`kitchen/evaluatorGui.py` in the authors' `h2r/slu_core` repository) counts a sentence "
    "or a recipe right when it leaves the kitchen in the gold end state: the ingredients on the table, in the "
    "bowl and in the pan as multisets, the pan baked or not, the oven on at any temperature. It does not compare "
    "the order of the pours, the mixing or the numbers. So the paper's figures sit beside the *end state* "
    "columns; the *exact* columns are the corpus README's stricter scoring, the whole sequence in order."
)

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
# coverage


def done_alone_kind(kind: Kind, primitives: frozenset[str]) -> bool:
    """Whether the robot with ``primitives`` does an action of ``kind`` alone (``human()`` never)."""
    return kind is not Kind.HUMAN and kind.value in primitives


def _coverage(recipes: Sequence[CorpusRecipe], lacking: Callable[[CorpusRecipe, int], set[str]]) -> dict[str, Any]:
    """Sentences done alone (``lacking`` gives none of the kinds the robot lacks) and the kinds the rest need."""
    sentences = alone = empty = 0
    kinds: Counter[str] = Counter()
    for r in recipes:
        if not r.labelled:
            continue
        for i, s in enumerate(r.sentences):
            sentences += 1
            empty += not s.actions
            missing = lacking(r, i)
            alone += not missing
            kinds.update(missing)
    return {
        "sentences": sentences,
        "alone": alone,
        "unsupported": sentences - alone,
        "coverage": round(alone / sentences, 4) if sentences else 0.0,
        "empty_sentences": empty,
        "unsupported_kinds": dict(kinds.most_common()),
    }


def coverage_by_profile(recipes: Sequence[CorpusRecipe], primitives: frozenset[str]) -> dict[str, Any]:
    """The share of gold sentences done alone by a robot with ``primitives``, and what the rest need.

    ``unsupported_kinds`` counts the unsupported sentences by each kind of action in them the
    robot lacks (a sentence needing two such kinds is counted under both).
    """
    return _coverage(recipes, lambda r, i: {
        a.kind.value for a in r.sentences[i].actions or () if not done_alone_kind(a.kind, primitives)
    })


def paper_coverage(recipes: Sequence[CorpusRecipe]) -> dict[str, Any]:
    """Coverage by the paper's own count (2012 corpus: a sentence with ``noop`` or ``grease`` is unsupported)."""
    out = _coverage(recipes, lambda r, i: {
        a.kind.value for a in r.sentences[i].actions or () if a.kind in UNSUPPORTED_2012
    })
    del out["empty_sentences"]
    return out


def coverage(corpora: Mapping[str, Sequence[CorpusRecipe]], profiles: Sequence[str] = PROFILES) -> dict[str, Any]:
    """Coverage of each corpus under each capability profile (and the paper's count for the 2012 corpus)."""
    from bakebot.plan import load_profile

    prims = {p: load_profile(p).primitives for p in profiles}
    out: dict[str, Any] = {}
    for name, recipes in corpora.items():
        out[name] = {p: coverage_by_profile(recipes, prims[p]) for p in profiles}
        if name == "bakebot-2012":
            out[name]["paper_definition"] = paper_coverage(recipes)
    return out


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
    from bakebot.language import default_model_path, evaluate, load_model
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
    from bakebot.execute.trials import PAPER_FINISHED, PAPER_MEAN_MINUTES, PAPER_RUNS, trials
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
    told what is being done. Returns a JSON-ready dict for :func:`write_results`.
    """
    from bakebot.language.protocol import PAPER_FIGURES, data_curve, learning_curve, paper_protocol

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
    cov = coverage(corpora)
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


# ---------------------------------------------------------------------------------------------
# writing


SENTENCE_PNG = "learning_curve_sentences.png"
RECIPE_PNG = "learning_curve_recipes.png"
#: the curves plot the end-state scores: that is what the paper's figures measure
CURVE_METRICS = {SENTENCE_PNG: PAPER_CURVES["sentence"], RECIPE_PNG: PAPER_CURVES["recipe"]}
_TITLES = {
    SENTENCE_PNG: "Instruction-level inference (paper Fig. 6)",
    RECIPE_PNG: "End-to-end inference (paper Fig. 7)",
}


def write_results(results: dict[str, Any], out_dir: Path) -> list[Path]:
    """Write ``results.json``, the two PNGs and ``RESULTS.md`` into ``out_dir``; returns their paths."""
    from bakebot.language.protocol import plot_learning_curve

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for png, metric in CURVE_METRICS.items():
        plot_learning_curve(results["learning_curve"], metric, out_dir / png, _TITLES[png])
        written.append(out_dir / png)
    write_text_atomic(out_dir / "results.json", json.dumps(results, indent=1, sort_keys=True) + "\n")
    written.append(out_dir / "results.json")
    write_text_atomic(out_dir / "RESULTS.md", render_markdown(results))
    written.append(out_dir / "RESULTS.md")
    return written


def _pct(x: float) -> str:
    return f"{100 * x:.1f}%"


def _ms(d: dict[str, float]) -> str:
    return f"{_pct(d['mean'])} ± {_pct(d['std'])}"


def render_markdown(res: dict[str, Any]) -> str:
    """RESULTS.md: one table per section, the paper's figure beside ours; every number from ``res``."""
    st = res["settings"]
    proto = res["paper_protocol"]
    paper = res["paper"]
    c = res["corpora"]
    L: list[str] = []
    add = L.append
    add("# Results: the paper's section 5, reproduced")
    add("")
    add("This file is generated by `bakebot experiments`; do not edit it by hand. It was written by")
    add("")
    add(f"    {res['command']}")
    add("")
    add(f"Seed {st['seed']} everywhere (splits, training, and the trial runs, seeded {st['seed']} to "
        f"{st['seed'] + st['trials'] - 1}). The paper protocol uses {st['splits']} random splits of the 2012 "
        f"corpus into {c['bakebot-2012']['recipes'] - st['test_recipes']} training and {st['test_recipes']} test "
        f"recipes; the learning curves use the first {st['curve_splits']} of the same splits. The numbers are in "
        "`results.json` beside this file."
        + (" This is a **quick** run (fewer splits, curve sizes and trials): its spreads are rough." if st["quick"]
           else ""))
    add("")

    # 1. accuracy
    add("## 1. Recipe processing on the 2012 corpus (paper 5.2)")
    add("")
    add(f"Mean ± standard deviation over {st['splits']} random 45/15 splits "
        f"({c['bakebot-2012']['recipes']} recipes, {c['bakebot-2012']['sentences']} sentences). Sentence accuracy "
        "scores each sentence from its gold start state; recipe accuracy asks the whole recipe's sequence to be "
        "exact. As the corpus README says, `noop`, `grease`, `frost`, `melt` and `line` are dropped from the gold, "
        "and each score is given with and without the numeric arguments of `preheat` and `bake`. The `paper` "
        "features are searched as the paper's code searched: a beam of 10 and depth 7 per sentence, a beam of 2 "
        "over the recipe's sentences.")
    add("")
    cols = (
        ("sentence_accuracy", "sentence, exact"),
        ("sentence_accuracy_no_numbers", "sentence, exact, no numbers"),
        ("sentence_accuracy_end_state", "sentence, end state"),
        ("recipe_accuracy", "recipe, exact"),
        ("recipe_accuracy_no_numbers", "recipe, exact, no numbers"),
        ("recipe_accuracy_end_state", "recipe, end state"),
    )
    add("| features | " + " | ".join(label for _, label in cols) + " |")
    add("|---|" + "---|" * len(cols))
    for fs, f in proto.items():
        add(f"| {fs} | " + " | ".join(_ms(f[m]) for m, _ in cols) + " |")
    add("| the paper | " + " | ".join(
        (_pct(paper[m]) + (" (4/15)" if m.startswith("recipe") else "")) if m in paper else "" for m, _ in cols) + " |")
    add("")
    add(f"{PAPER_FIGURES_NOTE} " + _accuracy_sentence(proto, paper))
    add("")
    if missed := search_errors_text(proto):
        add(f"Search errors, summed over the {st['splits']} splits: {missed}. The rest of the wrong sentences "
            "are the model's: it scores its own answer above the gold.")
        add("")

    # 2. learning curves
    curve = res["learning_curve"]
    add("## 2. Learning curves (paper Figures 6 and 7)")
    add("")
    add(f"Training sizes {', '.join(map(str, curve['sizes']))} recipes, the test set of each split fixed, the "
        f"training recipes taken in one random order and grown; mean ± std over {curve['splits']} split(s); "
        "scored by end state as the paper's figures are (and, below the curves, exact without numbers), the "
        "paper's 45-recipe figure dashed.")
    add("")
    add(f"![instruction-level learning curve]({SENTENCE_PNG}) ![end-to-end learning curve]({RECIPE_PNG})")
    add("")
    sizes = curve["sizes"]
    add("| training recipes | " + " | ".join(str(n) for n in sizes) + " |")
    add("|---|" + "---|" * len(sizes))
    for fs in FEATURE_SETS:
        if fs not in curve:
            continue
        for metric, label in (("sentence_accuracy_end_state", "sentence, end state"),
                              ("recipe_accuracy_end_state", "recipe, end state"),
                              ("sentence_accuracy_no_numbers", "sentence, exact"),
                              ("recipe_accuracy_no_numbers", "recipe, exact")):
            add(f"| {fs}, {label} | " + " | ".join(_pct(curve[fs][str(n)][metric]["mean"]) for n in sizes) + " |")
    add("")
    add(_curve_sentence(curve))
    add("")

    # 3. dev
    dev = res["dev"]
    add("## 3. The shipped model on corpus/bakebot/dev")
    add("")
    add(f"The default model (`{dev['model']}`, full features, trained on corpus/bakebot/train) on the "
        f"{dev['recipes']} dev recipes ({dev['sentences']} sentences), scored by ANNOTATION.md: with the numbers, "
        "in the extended action language.")
    add("")
    add("| sentence accuracy | recipe accuracy, end to end | recipe accuracy, gold sentences | coverage, gold | "
        "coverage, predicted |")
    add("|---|---|---|---|---|")
    add(f"| {_pct(dev['sentence_accuracy'])} | {_pct(dev['recipe_accuracy'])} | "
        f"{_pct(dev['recipe_accuracy_gold_sentences'])} | {_pct(dev['coverage'])} | "
        f"{_pct(dev['predicted_coverage'])} |")
    add("")
    add("End to end reads the raw instruction text with the system's own sentence splitting; with gold sentences "
        "the recipe is read sentence by sentence as labelled. The paper has no such figure: these are real "
        "published recipes, longer and more varied than the 2012 corpus."
        + ("" if dev.get("model_is_current", True) else
           " The shipped model was trained with an older version of its feature set (`make model` rebuilds it)."))
    errors = dev.get("errors") or {}
    if errors:
        add("")
        add(f"What the {dev['sentences_wrong']} wrong sentences got wrong (`bakebot evaluate` lists them; a "
            "sentence counts under each kind of action it missed or added, and else under the ingredients poured, "
            "the numbers or the order):")
        add("")
        add("| " + " | ".join(errors) + " |")
        add("|" + "---|" * len(errors))
        add("| " + " | ".join(str(n) for n in errors.values()) + " |")
    add("")
    if "data_curve" in res:
        L += _data_curve_lines(res["data_curve"])

    # 4. coverage
    cov = res["coverage"]
    add("## 4. Coverage: what the robot does alone (paper 5.3)")
    add("")
    add("The share of gold sentences whose actions are all primitives of the capability profile: `paper` is "
        "pour, mix, scrape, preheat, bake; `extended` adds grease and wait; `human()` is never done alone, and a "
        "sentence without actions is. The 2012 corpus is labelled in its own language (its `noop` marks any "
        "step the paper's robot skipped), so its rows count `noop` as unsupported under both profiles.")
    add("")
    add("| corpus | sentences | paper profile | extended profile | the paper |")
    add("|---|---|---|---|---|")
    for name, by in cov.items():
        ref = by.get("paper_definition")
        ref_cell = f"{_pct(paper['coverage'])} (ours by its count: {_pct(ref['coverage'])})" if ref else ""
        add(f"| {name} | {by['paper']['sentences']} | {_pct(by['paper']['coverage'])} | "
            f"{_pct(by['extended']['coverage'])} | {ref_cell} |")
    add("")
    add("What the unsupported sentences need (sentences by each kind of action the robot lacks; a sentence "
        "needing two kinds counts under both):")
    add("")
    add("| corpus | profile | unsupported | by kind |")
    add("|---|---|---|---|")
    for name, by in cov.items():
        for prof in ("paper", "extended", "paper_definition"):
            if prof not in by:
                continue
            d = by[prof]
            kinds = ", ".join(f"`{k}` {v}" for k, v in d["unsupported_kinds"].items()) or "none"
            label = "the paper's count (noop or grease)" if prof == "paper_definition" else prof
            add(f"| {name} | {label} | {d['unsupported']} | {kinds} |")
    add("")
    add(_coverage_sentence(cov, paper))
    add("")

    # 5. trials
    tri = res["trials"]
    tp = tri["reference"]
    add("## 5. Repeated trials of Afghan Biscuits (paper 5.1)")
    add("")
    add(f"The bundled recipe's gold actions, {tri['runs']} runs on the simulated robot per recovery policy, "
        f"the paper's fault profile, the `{tri['profile']}` capability profile, seeds {tri['seeds'][0]} to "
        f"{tri['seeds'][1]}. Minutes are simulated, mean ± std over the finished runs (as the paper's average is).")
    add("")
    add("| | runs finished | minutes, finished runs | steps done by the partner | runs stopped by |")
    add("|---|---|---|---|---|")
    add(f"| the paper's PR2 | {tp['finished']}/{tp['runs']} ({_pct(tp['finished'] / tp['runs'])}) | "
        f"{tp['mean_minutes']:.0f} | | |")
    for rec in RECOVERIES:
        t = tri["recovery"][rec]
        stops = ", ".join(f"{k} {v}" for k, v in t["stop_reasons"].items()) or "none"
        mins = f"{t['mean_minutes']:.1f} ± {t['std_minutes']:.1f}" if t["finished"] else "none finished"
        add(f"| {rec} recovery | {t['finished']}/{t['runs']} ({_pct(t['finished_share'])}) | {mins} | "
            f"{t['human_steps']} | {stops} |")
    add("")
    by_kind = tri["recovery"][RECOVERIES[0]]["minutes_by_primitive"]
    add("Minutes per baking primitive (paper recovery): "
        + ", ".join(f"{k} {v:.1f}" for k, v in by_kind.items())
        + "; the paper: pour 8, mix 27, scrape 16, into the oven 18. " + _trials_sentence(tri))
    add("")
    return "\n".join(L)


def _data_curve_lines(curve: dict[str, Any]) -> list[str]:
    """Section 3's table of the dev scores against the number of training recipes."""
    sizes, full = curve["sizes"], curve["full"]
    out = [
        f"How the dev scores grow with labelled data: full-features models trained on {', '.join(map(str, sizes))} "
        f"of the {curve['train_recipes']} training recipes (the training recipes in {curve['orders']} random "
        "order(s), each grown; mean ± std over the orders; all of them is the shipped model's training set), "
        "scored on the dev recipes' gold sentences.",
        "",
        "| training recipes | " + " | ".join(map(str, sizes)) + " |",
        "|---|" + "---|" * len(sizes),
        "| dev sentence accuracy | " + " | ".join(_ms(full[str(n)]["sentence_accuracy"]) for n in sizes) + " |",
        "| dev recipe accuracy, gold sentences | " + " | ".join(_ms(full[str(n)]["recipe_accuracy"]) for n in sizes)
        + " |",
        "",
    ]
    slope = curve.get("sentence_accuracy_per_doubling")
    if slope is not None:
        out += [f"From 10 recipes up, each doubling of the training recipes adds {100 * slope:.1f} points of sentence "
                "accuracy (least squares on log2 of the size).", ""]
    return out


def _accuracy_sentence(proto: dict[str, Any], paper: dict[str, Any]) -> str:
    state, exact = "sentence_accuracy_end_state", "sentence_accuracy_no_numbers"
    parts = [f"{fs} features {_pct(proto[fs][state]['mean'])} ({_pct(proto[fs][exact]['mean'])} exact)"
             for fs in proto]
    recipes = [f"{fs} {_pct(proto[fs]['recipe_accuracy_end_state']['mean'])} "
               f"({_pct(proto[fs]['recipe_accuracy_no_numbers']['mean'])} exact)" for fs in proto]
    return (
        "Test sentences right by end state: " + ", ".join(parts) + f" (the paper: {_pct(paper[state])}); recipes: "
        + ", ".join(recipes) + f" (the paper: {_pct(paper['recipe_accuracy_end_state'])}). A recipe is exact only "
        "when all its sentences are, so exact recipe accuracy is far below sentence accuracy and varies much more "
        "between splits."
    )


def _curve_sentence(curve: dict[str, Any]) -> str:
    sizes = curve["sizes"]
    lo, hi = str(sizes[0]), str(sizes[-1])
    m = PAPER_CURVES["sentence"]
    parts = [
        f"{fs} features go from {_pct(curve[fs][lo][m]['mean'])} with {lo} recipe(s) to "
        f"{_pct(curve[fs][hi][m]['mean'])} with {hi}"
        for fs in FEATURE_SETS
        if fs in curve
    ]
    return "Sentence accuracy: " + "; ".join(parts) + ". The paper saw a large gain from the first recipes and " \
        "a smaller one with each further step; compare the shape of the curves above."


def _coverage_sentence(cov: dict[str, Any], paper: dict[str, Any]) -> str:
    out = []
    old = cov.get("bakebot-2012")
    if old and "paper_definition" in old:
        d = old["paper_definition"]
        out.append(f"Counted as the paper did, {d['alone']} of the {d['sentences']} sentences of the 2012 corpus are "
                   f"supported ({_pct(d['coverage'])}; the paper: {_pct(paper['coverage'])}).")
    new = [n for n in cov if n != "bakebot-2012"]
    if new:
        out.append("On our corpus the extended profile does " + ", ".join(
            f"{_pct(cov[n]['extended']['coverage'])} of {n}" for n in new
        ) + " alone (the paper profile " + ", ".join(f"{_pct(cov[n]['paper']['coverage'])}" for n in new)
            + "); what is left is mostly `human()`, steps no profile of this robot has.")
    return " ".join(out)


def _trials_sentence(tri: dict[str, Any]) -> str:
    p, ours, f = tri["reference"], tri["recovery"]["paper"], tri["recovery"]["full"]
    return (f"With the paper's recovery {ours['finished']} of {ours['runs']} runs finish (the paper: "
            f"{p['finished']} of {p['runs']})"
            + (f", in {ours['mean_minutes']:.0f} simulated minutes on average (the paper: {p['mean_minutes']:.0f})"
               if ours["finished"] else "")
            + f"; full recovery, which also rules out failed grasp positions and asks the "
            f"partner to redo a step after a serious fault, finishes {f['finished']} of {f['runs']}.")
