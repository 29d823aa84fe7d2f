"""How well the model's p means what it says, and the fit that makes it so.

- :func:`reliability`: the expected calibration error (ECE) of sentences' p against
  whether they were right, over 10 equal-width bins of p (the standard definition: the
  bins' gaps between accuracy and mean confidence, weighted by their share of the
  sentences), the maximum calibration error (the largest gap of a non-empty bin) and the
  Brier score (the mean squared difference of p and right);
- :func:`plot_reliability`: the reliability diagram, as a PNG;
- :func:`calibrate`: the temperature of a model, fitted by maximum likelihood on the
  out-of-fold predictions of k-fold cross-validation over its training corpus (never on
  the corpus it is scored on), with the folds' ECE before and after.

The p judged is that of :mod:`bakebot.language.calibration`: each sentence's chosen
sequence, searched from the sentence's gold start state, right when it is the gold
sequence exactly (as the sentence accuracy counts it).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bakebot.corpus import CorpusRecipe
from bakebot.errors import ModelError
from bakebot.files import atomic_path
from bakebot.language.calibration import Calibration, chosen_p, fit_temperature
from bakebot.language.model import Grounder, data_hash

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from bakebot.evaluate.protocol import Job

BINS = 10


@dataclass(frozen=True)
class Bin:
    """One bin of p, ``[lo, hi)`` (the last one includes 1): how many sentences fell in it,
    their mean p and the share of them that were right (0 for an empty bin)."""

    lo: float
    hi: float
    count: int
    confidence: float
    accuracy: float

    def as_dict(self) -> dict[str, Any]:
        return {"lo": round(self.lo, 4), "hi": round(self.hi, 4), "count": self.count,
                "confidence": round(self.confidence, 4), "accuracy": round(self.accuracy, 4)}


@dataclass(frozen=True)
class Reliability:
    """The calibration of a set of sentences' p (see the module's doc)."""

    sentences: int
    ece: float
    mce: float
    brier: float
    accuracy: float
    confidence: float
    bins: tuple[Bin, ...]

    def as_dict(self) -> dict[str, Any]:
        return {"sentences": self.sentences, "ece": round(self.ece, 4), "mce": round(self.mce, 4),
                "brier": round(self.brier, 4), "accuracy": round(self.accuracy, 4),
                "confidence": round(self.confidence, 4), "bins": [b.as_dict() for b in self.bins]}


def reliability(p: Sequence[float], right: Sequence[bool], bins: int = BINS) -> Reliability:
    """The ECE, MCE, Brier score and bins of confidences ``p`` against ``right``."""
    if len(p) != len(right):
        raise ModelError(f"need one p per sentence; got {len(p)} p for {len(right)} sentences")
    if bins < 1:
        raise ModelError(f"need at least one bin; got {bins}")
    if bad := [x for x in p if not 0.0 <= x <= 1.0]:
        raise ModelError(f"p must lie in [0, 1]; got {bad[0]}")
    n = len(p)
    members: list[list[int]] = [[] for _ in range(bins)]
    for i, x in enumerate(p):
        members[min(int(x * bins), bins - 1)].append(i)
    out = []
    ece = mce = 0.0
    for b, idx in enumerate(members):
        conf = sum(p[i] for i in idx) / len(idx) if idx else 0.0
        acc = sum(bool(right[i]) for i in idx) / len(idx) if idx else 0.0
        if idx:
            ece += len(idx) / n * abs(acc - conf)
            mce = max(mce, abs(acc - conf))
        out.append(Bin(b / bins, (b + 1) / bins, len(idx), conf, acc))
    brier = sum((x - bool(y)) ** 2 for x, y in zip(p, right, strict=True)) / n if n else 0.0
    return Reliability(n, ece, mce, brier, sum(map(bool, right)) / n if n else 0.0, sum(p) / n if n else 0.0,
                       tuple(out))


def reliability_figure(rel: Reliability, title: str) -> Figure:
    """The reliability diagram: each bin's accuracy against its mean p (the diagonal is
    perfect calibration), with the number of sentences per bin as a histogram below."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, hist) = plt.subplots(2, 1, figsize=(5.2, 6.2), dpi=120, layout="constrained", sharex=True,
                                   gridspec_kw={"height_ratios": [3, 1]})
    width = 1.0 / len(rel.bins)
    full = [b for b in rel.bins if b.count]
    ax.plot([0, 1], [0, 1], color="grey", linestyle="--", label="perfect calibration")
    ax.bar([b.lo for b in full], [b.accuracy for b in full], width=width, align="edge", alpha=0.35,
           edgecolor="tab:blue", label="accuracy of the bin")
    ax.plot([b.confidence for b in full], [b.accuracy for b in full], marker="o", color="tab:blue",
            label="accuracy against mean p")
    ax.set_ylabel("share of sentences right")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_title(f"{title}\nECE {rel.ece:.3f}, MCE {rel.mce:.3f}, Brier {rel.brier:.3f}, {rel.sentences} sentences")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", frameon=False)
    hist.bar([b.lo for b in rel.bins], [b.count for b in rel.bins], width=width, align="edge", color="tab:grey")
    for b in full:
        hist.annotate(str(b.count), (b.lo + width / 2, b.count), ha="center", va="bottom", fontsize=7)
    hist.set_xlabel("p of the chosen actions")
    hist.set_ylabel("sentences")
    hist.margins(y=0.25)
    return fig


def plot_reliability(rel: Reliability, path: Path, title: str) -> None:
    """:func:`reliability_figure` written as a PNG at ``path``, atomically."""
    import matplotlib.pyplot as plt

    fig = reliability_figure(rel, title)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)


@dataclass(frozen=True)
class Fitted:
    """A fitted calibration and the folds' reliability before and after it, overall and per fold."""

    calibration: Calibration
    before: Reliability
    after: Reliability
    per_fold: tuple[tuple[Reliability, Reliability], ...]

    def as_dict(self) -> dict[str, Any]:
        return {"calibration": self.calibration.to_dict(), "before": self.before.as_dict(),
                "after": self.after.as_dict(),
                "folds": [{"ece_before": round(b.ece, 4), "ece_after": round(a.ece, 4), "sentences": b.sentences}
                          for b, a in self.per_fold]}


def fold_config(model: Grounder) -> dict[str, Any]:
    """The settings of ``model`` other than the defaults (its feature set and seed apart): the
    fold models are trained as it was."""
    defaults = Grounder().config()
    out = {k: v for k, v in model.config().items() if k not in ("feature_set", "random_state") and v != defaults[k]}
    if "ablate" in out:
        out["ablate"] = tuple(out["ablate"])
    return out


def fit_predictions(folds: Sequence[Sequence[Mapping[str, Any]]], fitted_on: str) -> Fitted:
    """The temperature fitted on out-of-fold ``folds`` (each a list of sentence predictions:
    ``right`` and ``gaps``), and the folds' reliability before (T = 1) and after it."""
    flat = [s for f in folds for s in f]
    if not flat:
        raise ModelError("no out-of-fold sentences to fit the calibration on")
    gaps = [s["gaps"] for s in flat]
    right = [bool(s["right"]) for s in flat]
    T = fit_temperature(gaps, right)

    def rel(sents: Sequence[Mapping[str, Any]], t: float) -> Reliability:
        return reliability([chosen_p(s["gaps"], t) for s in sents], [bool(s["right"]) for s in sents])

    before, after = rel(flat, 1.0), rel(flat, T)
    calibration = Calibration("temperature", T, fitted_on, len(flat), round(before.ece, 4), round(after.ece, 4))
    return Fitted(calibration, before, after, tuple((rel(f, 1.0), rel(f, T)) for f in folds))


def calibrate(
    model: Grounder,
    recipes: Sequence[CorpusRecipe],
    k: int = 4,
    cache: Path | None = None,
    workers: int | None = None,
    progress: Callable[[Job, dict[str, Any]], None] | None = None,
) -> Fitted:
    """The calibration of ``model``, fitted on ``k``-fold cross-validation over ``recipes``
    (its training corpus): models of its settings and seed are trained on each fold's
    training part and predict the sentences of the rest, and the temperature is fitted to
    those out-of-fold predictions (:func:`fit_predictions`). The folds and their cache are
    those of ``bakebot evaluate folds`` with the same seed and settings. ``model`` itself
    is not changed."""
    from bakebot.evaluate.protocol import out_of_fold

    folds = out_of_fold(recipes, k=k, seed=model.random_state, feature_set=model.feature_set, cache=cache,
                        workers=workers, progress=progress, config=fold_config(model))
    return fit_predictions(folds, f"{k}-fold cross-validation over {data_hash(recipes)}")


__all__ = ["BINS", "Bin", "Fitted", "Reliability", "calibrate", "fit_predictions", "fold_config",
           "plot_reliability", "reliability", "reliability_figure"]
