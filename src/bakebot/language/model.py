"""The grounding model: a log-linear reward over (sentence, start state, action sequence).

:class:`Grounder` follows the estimator contract: the constructor stores the
hyperparameters, :meth:`Grounder.fit` learns ``weights_`` by maximising the conditional
likelihood of the gold sequences against negatives found by beam search (paper 4.2:
trajectories that end in a wrong final state; with ``full`` features every other
sequence), with L2 regularisation, by L-BFGS (``scipy.optimize``). Training alternates
search and optimisation for a few rounds, so the negatives are the sequences the current
model would wrongly prefer. The result does not depend on anything but the data and the
hyperparameters; ``random_state`` orders the data.
"""

from __future__ import annotations

import functools
import hashlib
import itertools
import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from bakebot import __version__
from bakebot.corpus import CorpusRecipe
from bakebot.errors import ModelError, PreconditionError
from bakebot.files import write_text_atomic
from bakebot.kitchen import EXTENDED, Action, ActionSpace, KitchenState, apply, run
from bakebot.kitchen.state import SPACES, transition
from bakebot.language.analysis import SentenceAnalysis
from bakebot.language.cache import ScoreCache, SentenceCache
from bakebot.language.calibration import IDENTITY, Calibration
from bakebot.language.features import FEATURE_GROUPS, FeatureSet, SeqContext, feature_set, in_groups
from bakebot.language.mentions import IngredientWords, ingredient_words
from bakebot.language.search import Candidate, RecipePath, search_recipe, search_sentence

if TYPE_CHECKING:  # numpy and scipy only train: a process that only reads recipes does not import them
    import numpy as np
    import scipy.sparse

MODEL_FORMAT = 1

#: the marks of word features (bag of words, bigrams, clause-leading words): many, each seen rarely
_LEXICAL = (*FEATURE_GROUPS["words"], *FEATURE_GROUPS["bigrams"], "|lead=")


@dataclass(frozen=True)
class Example:
    """One labelled sentence with its start state."""

    sf: SentenceCache
    start: KitchenState
    gold: tuple[Action, ...]
    space: ActionSpace
    final: KitchenState


def sequence_features(
    sf: SentenceCache, start: KitchenState, acts: Sequence[Action], space: ActionSpace
) -> list[str]:
    """The features of a whole candidate sequence (the sum of its steps and its stop)."""
    out: list[str] = []
    state, ctx = start, SeqContext()
    for a in acts:
        out += sf.step_features(sf.step_key(state, a, ctx))
        anchor, list_index, number = sf.anchors(a)
        ctx = ctx.after(a, anchor, list_index, number)
        state = transition(state, a, space)
    out += sf.stop_features(state, ctx)
    return out


def search_missed(gold_score: float, found_score: float) -> bool:
    """Whether a search error, not the model, got a sentence wrong: the gold scores above the
    sequence the search found (beyond the rounding of sums taken in another order)."""
    return gold_score > found_score + 1e-6


def recipe_words(ingredients: Iterable[tuple[str, str]]) -> list[IngredientWords]:
    return [ingredient_words(i, t) for i, t in ingredients]


def lenient_states(recipe: CorpusRecipe) -> list[tuple[KitchenState, bool]]:
    """The start state of each sentence following the gold, and whether its gold is reachable."""
    return recipe.start_states(strict=False)[:-1]


@dataclass
class Grounder:
    """Maps a recipe's sentences to kitchen action sequences.

    ``max_depth`` caps the search depth; the depth for a sentence is at least ``depth``
    and grows with the number of unused ingredients (a sentence may pour them all).
    ``l2`` is the L2 penalty of every weight; the word features (bag of words, bigrams)
    get ``lexical_l2`` times more with ``full`` features, since they are many and each is
    seen rarely (the ``paper`` features are all word features: one penalty for all).
    Words that lead a clause count as word features too.

    ``margin`` cuts a prediction's search once its best partial sequence scores that far
    below the best finished one (training searches without the cut). 6 was chosen by
    4-fold cross-validation over train and dev (``bakebot evaluate --folds 4 --margin X``,
    shown in the README): it gets as many sentences right as 8 and parses faster.

    ``ablate`` names :data:`~bakebot.language.features.FEATURE_GROUPS` to leave out: their
    features get no weight, so what each group adds can be measured
    (``bakebot evaluate --folds 4 --ablate span``).
    """

    feature_set: str = "full"
    beam_width: int = 8
    depth: int = 7
    max_depth: int = 16
    recipe_beam: int = 2
    l2: float = 0.3
    lexical_l2: float = 6.0
    rounds: int = 3
    negatives: int = 30
    margin: float = 6.0
    paper_negatives: bool = False
    random_state: int = 0
    ablate: tuple[str, ...] = ()
    # learned by fit() or read by load(), never passed to the constructor
    weights_: dict[str, float] = field(init=False, default_factory=dict, repr=False)
    training_: dict[str, Any] = field(init=False, default_factory=dict, repr=False)
    space_: ActionSpace = field(init=False, default=EXTENDED, repr=False)
    #: what the p of a prediction means (:mod:`bakebot.language.calibration`): fitted after
    #: training (:func:`bakebot.evaluate.calibration.calibrate`), the identity until then
    calibration_: Calibration = field(init=False, default=IDENTITY, repr=False)

    def __post_init__(self) -> None:
        feature_set(self.feature_set)  # raises ModelError naming the feature sets
        for name in ("beam_width", "depth", "max_depth", "recipe_beam", "rounds", "negatives"):
            if getattr(self, name) < 1:
                raise ModelError(f"{name} must be at least 1; got {getattr(self, name)}")
        if not self.margin > 0:
            raise ModelError(f"margin must be > 0; got {self.margin}")
        if self.l2 < 0 or self.lexical_l2 < 0:
            raise ModelError(f"l2 and lexical_l2 must be >= 0; got {self.l2} and {self.lexical_l2}")
        if isinstance(self.ablate, str):
            raise ModelError(f"ablate must be a list of feature groups; got the string {self.ablate!r}")
        unknown = sorted(set(self.ablate) - set(FEATURE_GROUPS))
        if unknown:
            raise ModelError(f"unknown feature group {', '.join(map(repr, unknown))} to ablate; "
                             f"the groups are {', '.join(FEATURE_GROUPS)}")
        self.ablate = tuple(sorted(set(self.ablate)))

    # -- configuration ------------------------------------------------------------------

    def config(self) -> dict[str, Any]:
        """The hyperparameters, as the model file holds them (JSON: the ablated groups as a list)."""
        out = {k: getattr(self, k) for k in (
            "feature_set", "beam_width", "depth", "max_depth", "recipe_beam", "l2", "lexical_l2", "rounds", "negatives",
            "margin", "paper_negatives", "random_state")}
        return out | {"ablate": list(self.ablate)}

    @property
    def _features(self) -> type[FeatureSet]:
        return feature_set(self.feature_set)

    def depth_for(self, state: KitchenState) -> int:
        if not self._features.grows_depth:
            return self.depth
        return max(self.depth, min(self.max_depth, len(state.unused) + 3))

    def sentence_features(self, text: str, words: list[IngredientWords]) -> SentenceCache:
        """``text`` analysed against the recipe's ingredient ``words``, under the model's feature set."""
        return SentenceCache(self._features(SentenceAnalysis.of(text, words)))

    # -- training -------------------------------------------------------------------------

    def examples(self, recipes: Iterable[CorpusRecipe]) -> list[Example]:
        out = []
        for r in recipes:
            if not r.labelled:
                continue
            words = recipe_words((i.id, i.text) for i in r.ingredients)
            for i, (start, ok) in enumerate(lenient_states(r)):
                if not ok:
                    continue
                gold = r.gold(i)
                final = start
                for a in gold:
                    final = transition(final, a, r.space)
                out.append(Example(self.sentence_features(r.sentences[i].text, words), start, gold, r.space, final))
        return out

    def fit(self, recipes: Sequence[CorpusRecipe]) -> Grounder:
        spaces = {r.space.name for r in recipes if r.labelled}
        if len(spaces) > 1:
            raise ModelError(f"the recipes are labelled in different action spaces ({', '.join(sorted(spaces))}); "
                             "train on one corpus language at a time")
        examples = self.examples(recipes)
        if not examples:
            raise ModelError("no labelled sentences to train on")
        import numpy as np

        self.space_ = examples[0].space
        rng = np.random.default_rng(self.random_state)
        order = rng.permutation(len(examples))
        examples = [examples[i] for i in order]
        pools: list[dict[tuple[Action, ...], None]] = [dict.fromkeys([ex.gold]) for ex in examples]
        for ex, pool in zip(examples, pools, strict=True):
            for neg in _edits(ex):
                pool.setdefault(neg)
        index: dict[str, int] = {}
        weights: dict[str, float] = {}
        w = np.zeros(0)
        history = []
        for rnd in range(self.rounds + 1):
            added = 0
            for ex, pool in zip(examples, pools, strict=True):
                cache = ScoreCache(ex.sf, weights)
                for c in search_sentence(ex.sf, ex.start, ex.space, cache, self.beam_width, self.depth_for(ex.start))[
                    : self.negatives
                ]:
                    if c.actions not in pool and self._negative(ex, c):
                        pool[c.actions] = None
                        added += 1
            if rnd > 0 and added == 0:
                break
            X, groups, gold_rows = self._design(examples, pools, index)
            w = np.concatenate([w, np.zeros(len(index) - len(w))])
            # (the paper's features are all words: one penalty for all of them)
            names = sorted(index, key=index.__getitem__)
            lexical = np.array([any(m in n for m in _LEXICAL) for n in names])
            scale = self.lexical_l2 if self._features.lexical_penalty else 1.0
            penalty = np.where(lexical, self.l2 * scale, self.l2)
            w, loss = _optimise(X, groups, gold_rows, w, penalty)
            weights = {n: float(v) for n, v in zip(names, w, strict=True) if v != 0.0}
            history.append({"round": rnd, "new_negatives": added, "loss": round(loss, 4), "features": len(index)})
        self.weights_ = weights
        self.training_ = {"sentences": len(examples), "rounds": history}
        self.calibration_ = IDENTITY  # a calibration fitted to other weights means nothing for these
        return self

    def _negative(self, ex: Example, c: Candidate) -> bool:
        if self.paper_negatives:
            return c.state != ex.final  # the paper's negatives: a wrong final state
        return c.actions != ex.gold

    def _design(
        self,
        examples: list[Example],
        pools: list[dict[tuple[Action, ...], None]],
        index: dict[str, int],
    ) -> tuple[scipy.sparse.csr_matrix, np.ndarray, np.ndarray]:
        import numpy as np
        import scipy.sparse

        rows: list[int] = []
        cols: list[int] = []
        vals: list[float] = []
        groups = [0]
        gold_rows = []
        r = 0
        kept = functools.cache(lambda name: not in_groups(name, self.ablate))  # outside the ablated groups
        for ex, pool in zip(examples, pools, strict=True):
            gold_rows.append(r)  # the gold is each pool's first entry
            for acts in pool:
                counts: dict[int, float] = {}
                feats = sequence_features(ex.sf, ex.start, acts, ex.space)
                if self.ablate:
                    feats = [f for f in feats if kept(f)]
                for f in feats:
                    j = index.setdefault(f, len(index))
                    counts[j] = counts.get(j, 0.0) + 1.0
                for j, v in counts.items():
                    rows.append(r)
                    cols.append(j)
                    vals.append(v)
                r += 1
            groups.append(r)
        X = scipy.sparse.csr_matrix((vals, (rows, cols)), shape=(r, len(index)))
        return X, np.asarray(groups), np.asarray(gold_rows)

    # -- prediction -----------------------------------------------------------------------

    def _check_fitted(self) -> None:
        if not self.weights_ and not self.training_:
            raise ModelError("the model is not trained: call fit() or load a model file")

    def predict_sentence(
        self, text: str, ingredients: Sequence[tuple[str, str]], state: KitchenState, space: ActionSpace | None = None
    ) -> list[Candidate]:
        """Candidate action sequences for one sentence from ``state``, best first."""
        return self.search(self.sentence_features(text, recipe_words(ingredients)), state, space)

    def search(self, sf: SentenceCache, state: KitchenState, space: ActionSpace | None = None) -> list[Candidate]:
        """:meth:`predict_sentence` for a sentence already analysed (``sentence_features``); the
        candidates' ``p`` are calibrated by :attr:`calibration_`."""
        self._check_fitted()
        space = space or self.space_
        return self.calibration_.apply(search_sentence(
            sf, state, space, ScoreCache(sf, self.weights_), self.beam_width, self.depth_for(state), self.margin
        ))

    def score(
        self, sf: SentenceCache, state: KitchenState, actions: Sequence[Action], space: ActionSpace | None = None
    ) -> float:
        """The model's score of one action sequence for an analysed sentence from ``state``: the
        score the search ranks it by (raises :class:`~bakebot.errors.PreconditionError` if the
        sequence is not allowed from ``state``)."""
        self._check_fitted()
        space = space or self.space_
        run(state, actions, space)
        return self.score_features(sequence_features(sf, state, actions, space))

    def score_features(self, features: Iterable[str]) -> float:
        """The sum of the weights of ``features`` (a sequence's, repeats counted)."""
        return sum(map(self.weights_.get, features, itertools.repeat(0.0)))

    def predict(
        self,
        sentences: Sequence[str],
        ingredients: Sequence[tuple[str, str]],
        space: ActionSpace | None = None,
        start: KitchenState | None = None,
    ) -> RecipePath:
        """The best action sequence for a whole recipe, jointly over its sentences; its ``probs``
        are calibrated by :attr:`calibration_` (the joint search ranks by the model's own).

        ``start`` is the kitchen before the first sentence (default: every ingredient on the
        table); given, the sentences are a recipe's rest, searched from a state reached by the
        ones before (a reading the partner corrected: :mod:`bakebot.language.confirm`)."""
        self._check_fitted()
        space = space or self.space_
        words = recipe_words(ingredients)
        sfs = [self.sentence_features(t, words) for t in sentences]
        if start is None:
            start = KitchenState.initial(i for i, _ in ingredients)
        return search_recipe(
            sfs, start, space, self.weights_, self.beam_width, self.depth_for, self.recipe_beam, self.margin,
            None if self.calibration_.identity else self.calibration_.apply,
        )

    # -- files ----------------------------------------------------------------------------

    def to_dict(self, data_hash: str | None = None) -> dict[str, Any]:
        """The model file's content; a calibration other than the identity is its ``calibration``
        (a file without one means the identity)."""
        calibration = {} if self.calibration_ == IDENTITY else {"calibration": self.calibration_.to_dict()}
        return calibration | {
            "format": MODEL_FORMAT,
            "bakebot_version": __version__,
            "feature_set_version": self._features.version,
            "data_hash": data_hash,
            "config": self.config(),
            "space": self.space_.name,
            "training": self.training_,
            "weights": {k: round(v, 6) for k, v in sorted(self.weights_.items()) if abs(v) >= 1e-6},
        }

    def save(self, path: str | Path, data_hash: str | None = None) -> None:
        write_text_atomic(path, json.dumps(self.to_dict(data_hash), indent=0, sort_keys=True))

    @classmethod
    def load(cls, path: str | Path) -> Grounder:
        p = Path(path)
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise ModelError(f"{p}: no such model file") from None
        except (OSError, json.JSONDecodeError, UnicodeDecodeError) as e:
            raise ModelError(f"{p}: not a model file ({e})") from None
        if not isinstance(data, dict) or data.get("format") != MODEL_FORMAT or "weights" not in data:
            raise ModelError(f"{p}: not a BakeBot model file of format {MODEL_FORMAT}")
        config = data.get("config")
        if not isinstance(config, dict):
            raise ModelError(f"{p}: the model file has no 'config' object")
        try:
            model = cls(**config)
        except (TypeError, ModelError) as e:
            raise ModelError(f"{p}: bad config in model file: {e}") from None
        weights = data["weights"]
        if not isinstance(weights, dict):
            raise ModelError(f"{p}: 'weights' must be an object of feature names to numbers")
        try:
            model.weights_ = {str(k): float(v) for k, v in weights.items()}
        except (TypeError, ValueError) as e:
            raise ModelError(f"{p}: bad weight in model file: {e}") from None
        space = data.get("space", EXTENDED.name)
        if space not in SPACES:
            raise ModelError(f"{p}: unknown action space {space!r}; expected one of {', '.join(SPACES)}")
        model.space_ = SPACES[space]
        model.training_ = dict(data.get("training") or {}) or {"loaded": str(p)}
        model.training_["data_hash"] = data.get("data_hash")
        model.training_["feature_set_version"] = data.get("feature_set_version")
        model.calibration_ = Calibration.from_dict(data.get("calibration"), str(p))
        return model


def write_calibration(path: str | Path, calibration: Calibration, output: str | Path | None = None) -> None:
    """The model file at ``path`` with its ``calibration`` set (the identity removes it), written
    atomically to ``output`` (default: ``path`` itself); nothing else in the file changes."""
    Grounder.load(path)  # a model file, or a ModelError naming what is wrong with it
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    data.pop("calibration", None)
    if calibration != IDENTITY:
        data["calibration"] = calibration.to_dict()
    write_text_atomic(output if output is not None else path, json.dumps(data, indent=0, sort_keys=True))


def _edits(ex: Example) -> list[tuple[Action, ...]]:
    """Valid near misses of the gold: one action left out, or two neighbours swapped."""
    g = ex.gold
    cands = [g[:i] + g[i + 1 :] for i in range(len(g))]
    cands += [g[:i] + (g[i + 1], g[i]) + g[i + 2 :] for i in range(len(g) - 1) if g[i] != g[i + 1]]
    out = []
    for c in cands:
        try:
            state = ex.start
            for a in c:
                state = apply(state, a, ex.space)
        except PreconditionError:
            continue
        out.append(c)
    return out


def _optimise(
    X: scipy.sparse.csr_matrix, groups: np.ndarray, gold_rows: np.ndarray, w0: np.ndarray, l2: np.ndarray
) -> tuple[np.ndarray, float]:
    import numpy as np
    import scipy.optimize

    starts = groups[:-1]
    sizes = np.diff(groups)
    group_of = np.repeat(np.arange(len(sizes)), sizes)
    XT = X.T.tocsr()

    def objective(w: np.ndarray) -> tuple[float, np.ndarray]:
        s = X @ w
        m = np.maximum.reduceat(s, starts)
        e = np.exp(s - m[group_of])
        z = np.add.reduceat(e, starts)
        logz = m + np.log(z)
        loss = float(np.sum(logz - s[gold_rows]) + 0.5 * (l2 * w) @ w)
        p = e / z[group_of]
        p[gold_rows] -= 1.0
        grad = XT @ p + l2 * w
        return loss, grad

    res = scipy.optimize.minimize(objective, w0, jac=True, method="L-BFGS-B", options={"maxiter": 300})
    return res.x, float(res.fun)


def feature_set_version(name: str) -> int:
    """The version of the meaning of the feature set ``name`` (:attr:`FeatureSet.version`)."""
    return feature_set(name).version


def data_hash(recipes: Iterable[CorpusRecipe]) -> str:
    h = hashlib.sha256()
    for r in sorted(recipes, key=lambda r: r.id):
        h.update(json.dumps([r.id, [i.id for i in r.ingredients], [i.text for i in r.ingredients],
                             [(s.text, [str(a) for a in s.actions or ()]) for s in r.sentences]]).encode())
    return h.hexdigest()[:16]


__all__ = ["Example", "Grounder", "data_hash", "feature_set_version", "lenient_states", "write_calibration"]
