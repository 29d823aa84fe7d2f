"""Every cache of the language model, in one place.

A :class:`SentenceCache` is one sentence analysed and put behind a feature set; it keeps
what the feature set computes for that sentence (each action's anchors, each part's
features), which depends on nothing else, so it serves every search and every round of
training. A :class:`ScoreCache` keeps the scores of those parts under one set of weights;
the parts a feature set marks as the same for every sentence
(:attr:`~bakebot.language.features.FeatureSet.shared_step_parts`) may share their table
with the other sentences of a recipe.
"""

from __future__ import annotations

import itertools
from collections.abc import Hashable, Sequence
from typing import Any

from bakebot.kitchen import Action, KitchenState
from bakebot.language.analysis import Anchors, SentenceAnalysis
from bakebot.language.features import FeatureSet, Key, PartFeatures, SeqContext, feature_set
from bakebot.language.mentions import IngredientWords


class SentenceCache:
    """One analysed sentence under one feature set, with the features computed so far."""

    def __init__(self, features: FeatureSet) -> None:
        self.features = features
        self.sentence: SentenceAnalysis = features.sentence
        self.pourable: frozenset[str] | None = features.pourable()
        self.step_parts: tuple[PartFeatures, ...] = features.step_parts()
        self.stop_parts: tuple[PartFeatures, ...] = features.stop_parts()
        self._anchors: dict[Action, Anchors] = {}
        self.memo: dict[Hashable, Any] = {}  # the feature set's own intermediate values
        self._steps: dict[Key, tuple[str, ...]] = {}
        self._stops: dict[Key, tuple[str, ...]] = {}
        self._step_parts: tuple[dict[Key, tuple[str, ...]], ...] = tuple({} for _ in self.step_parts)
        self._stop_parts: tuple[dict[Key, tuple[str, ...]], ...] = tuple({} for _ in self.stop_parts)

    @classmethod
    def of(cls, text: str, ingredients: Sequence[IngredientWords], feature_set_name: str = "full") -> SentenceCache:
        """``text`` analysed against ``ingredients`` under the feature set of that name."""
        return cls(feature_set(feature_set_name)(SentenceAnalysis.of(text, ingredients)))

    def temperature_values(self) -> list[int]:
        return self.sentence.temperature_values()

    def minute_values(self) -> list[int]:
        return self.sentence.minute_values()

    def anchors(self, action: Action) -> Anchors:
        """(text anchor, list index of an unmentioned pour, number position) of ``action``."""
        got = self._anchors.get(action)
        if got is None:
            got = self._anchors[action] = self.sentence.anchors(action)
        return got

    def step_key(self, state: KitchenState, action: Action, ctx: SeqContext) -> Key:
        return self.features.step_key(state, action, ctx, self.anchors(action), self.memo)

    def step_part(self, n: int, key: Key) -> tuple[str, ...]:
        table = self._step_parts[n]
        got = table.get(key)
        if got is None:
            got = table[key] = self.step_parts[n](key)
        return got

    def step_features(self, key: Key) -> tuple[str, ...]:
        """A step's features: its parts' features in order."""
        got = self._steps.get(key)
        if got is None:
            got = self._steps[key] = tuple(f for n, part in enumerate(key) for f in self.step_part(n, part))
        return got

    def stop_key(self, state: KitchenState, ctx: SeqContext) -> Key:
        return self.features.stop_key(state, ctx)

    def stop_part(self, n: int, key: Key) -> tuple[str, ...]:
        table = self._stop_parts[n]
        got = table.get(key)
        if got is None:
            got = table[key] = self.stop_parts[n](key)
        return got

    def stop_features_for(self, key: Key) -> tuple[str, ...]:
        got = self._stops.get(key)
        if got is None:
            got = self._stops[key] = tuple(f for n, part in enumerate(key) for f in self.stop_part(n, part))
        return got

    def stop_features(self, state: KitchenState, ctx: SeqContext) -> tuple[str, ...]:
        return self.stop_features_for(self.stop_key(state, ctx))


#: score tables a recipe's sentences share: by step part
SharedScores = dict[int, dict[Hashable, float]]


class ScoreCache:
    """Scores of step and stop features for one sentence under fixed weights.

    Each part of a step (a stop) is scored once; a step's score is its parts' scores summed
    in order. ``shared`` holds the tables of the parts the feature set marks as the same
    for every sentence, shared by the caches of one recipe's sentences under the same weights.
    """

    def __init__(self, sentence: SentenceCache, weights: dict[str, float], shared: SharedScores | None = None) -> None:
        self.sentence = sentence
        self.weights = weights
        fs = sentence.features
        shared = {} if shared is None else shared
        self._step_tables: tuple[dict[Hashable, float], ...] = tuple(
            shared.setdefault(n, {}) if n in fs.shared_step_parts else {} for n in range(len(sentence.step_parts))
        )
        self._stop_tables: tuple[dict[Hashable, float], ...] = tuple({} for _ in sentence.stop_parts)
        self._stops: dict[Hashable, float] = {}
        # bound once: a step is scored for every action the search considers
        self._step_key = fs.step_key
        self._anchors = sentence.anchors
        self._memo = sentence.memo
        self._steps = tuple(zip(self._step_tables, range(len(self._step_tables)), strict=True))

    def _sum(self, feats: tuple[str, ...]) -> float:
        return sum(map(self.weights.get, feats, itertools.repeat(0.0)))

    def step(self, state: KitchenState, action: Action, ctx: SeqContext) -> float:
        key = self._step_key(state, action, ctx, self._anchors(action), self._memo)
        total = 0.0
        for (table, n), part in zip(self._steps, key):  # noqa: B905  (one key part per table)
            s = table.get(part)
            if s is None:
                s = table[part] = self._sum(self.sentence.step_part(n, part))
            total += s
        return total

    def stop(self, state: KitchenState, ctx: SeqContext) -> float:
        sc = self.sentence
        key = sc.stop_key(state, ctx)
        total = self._stops.get(key)
        if total is None:
            total = 0.0
            for n, (table, part) in enumerate(zip(self._stop_tables, key, strict=True)):
                s = table.get(part)
                if s is None:
                    s = table[part] = self._sum(sc.stop_part(n, part))
                total += s
            self._stops[key] = total
        return total


__all__ = ["ScoreCache", "SentenceCache", "SharedScores"]
