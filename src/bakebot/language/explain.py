"""Why the model chose a sentence's actions: the features that set two sequences apart.

A sequence's score is the sum of the weights of its features (its steps' and its stop's),
so the difference between the chosen sequence and another one is a sum over features of
weight x (count in the chosen - count in the other). :func:`explain_sentence` lists those
terms, largest first, against the gold sequence when the recipe is labelled (or against
the runner-up when the model got it right or there is no gold).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Any

from bakebot.errors import BakebotError
from bakebot.kitchen import Action, KitchenState, format_actions
from bakebot.language.model import Grounder, recipe_words, search_missed, sequence_features
from bakebot.recipe.model import Recipe


@dataclass(frozen=True)
class Contribution:
    """One feature's part in the difference of two sequences' scores."""

    feature: str
    weight: float
    chosen: int  # how often the chosen sequence has it
    other: int  # how often the other sequence has it

    @property
    def effect(self) -> float:
        return self.weight * (self.chosen - self.other)


@dataclass(frozen=True)
class Scored:
    actions: tuple[Action, ...]
    score: float
    p: float | None  # None: the search did not reach it
    rank: int | None  # its place among the search's candidates, from 1


@dataclass(frozen=True)
class Explanation:
    path: str
    index: int  # the sentence's number, from 1
    text: str
    chosen: Scored
    other: Scored | None  # None: the search found no other sequence
    other_is: str  # "gold" or "runner-up"
    candidates: int
    contributions: tuple[Contribution, ...]  # every feature that tells them apart, largest effect first

    @property
    def search_error(self) -> bool:
        """The gold scores higher than the chosen sequence: the search did not reach it."""
        return self.other_is == "gold" and self.other is not None and search_missed(self.other.score, self.chosen.score)

    def as_dict(self, top: int | None = None) -> dict[str, Any]:
        def seq(s: Scored | None) -> dict[str, Any] | None:
            if s is None:
                return None
            return {"actions": [str(a) for a in s.actions], "score": round(s.score, 6),
                    "p": None if s.p is None else round(s.p, 6), "rank": s.rank}

        shown = self.contributions if top is None else self.contributions[:top]
        return {
            "file": self.path,
            "sentence": self.index,
            "text": self.text,
            "chosen": seq(self.chosen),
            "other": seq(self.other),
            "other_is": self.other_is,
            "candidates": self.candidates,
            "search_error": self.search_error,
            "features": [
                {"feature": c.feature, "weight": round(c.weight, 6), "chosen": c.chosen, "other": c.other,
                 "effect": round(c.effect, 6)}
                for c in shown
            ],
            "features_total": len(self.contributions),
        }


def explain_sentence(model: Grounder, recipe: Recipe, number: int) -> Explanation:
    """The features that make the model choose sentence ``number`` (from 1)'s actions.

    A labelled corpus file's sentence is explained from its gold start state, as ``bakebot
    evaluate`` scores it, against its gold actions; any other recipe's sentence from the
    state the model's own actions for the sentences before it leave, against the runner-up.
    """
    sentences = list(recipe.sentences)
    if not 1 <= number <= len(sentences):
        raise BakebotError(f"{recipe.path}: no sentence {number}; the recipe has {len(sentences)} "
                           f"(numbered from 1)")
    ingredients = [(i.id, i.text) for i in recipe.ingredients]
    space = model.space_
    gold: tuple[Action, ...] | None = None
    corpus = recipe.corpus
    if corpus is not None and corpus.labelled:
        space = corpus.space
        start, reachable = corpus.start_states(strict=False)[number - 1]
        gold = corpus.gold(number - 1) if reachable else None
    elif number == 1:
        start = KitchenState.initial(i for i, _ in ingredients)
    else:
        start = model.predict(sentences[: number - 1], ingredients, space).state
    text = sentences[number - 1]
    sf = model.sentence_features(text, recipe_words(ingredients))
    cands = model.search(sf, start, space)

    def features(acts: tuple[Action, ...]) -> Counter[str]:
        return Counter(sequence_features(sf, start, acts, space))

    def scored(acts: tuple[Action, ...], feats: Counter[str]) -> Scored:
        rank = next((n for n, c in enumerate(cands, 1) if c.actions == acts), None)
        return Scored(acts, model.score_features(feats.elements()), None if rank is None else cands[rank - 1].p, rank)

    best = cands[0].actions
    if gold is not None and gold != best:
        other_acts: tuple[Action, ...] | None = gold
        other_is = "gold"
    else:
        other_acts = cands[1].actions if len(cands) > 1 else None
        other_is = "runner-up"
    fb = features(best)
    fo = features(other_acts) if other_acts is not None else Counter[str]()
    contributions = [
        Contribution(f, w, fb[f], fo[f])
        for f in fb.keys() | fo.keys()
        if (w := model.weights_.get(f, 0.0)) != 0.0 and fb[f] != fo[f]
    ]
    contributions.sort(key=lambda c: (-abs(c.effect), c.feature))
    return Explanation(
        path=recipe.path,
        index=number,
        text=text,
        chosen=scored(best, fb),
        other=None if other_acts is None else scored(other_acts, fo),
        other_is=other_is,
        candidates=len(cands),
        contributions=tuple(contributions),
    )


def describe(e: Explanation, top: int) -> list[str]:
    """The explanation as lines of text."""

    def line(label: str, s: Scored) -> str:
        found = "not reached by the search" if s.rank is None else f"p={s.p:.2f}, candidate {s.rank} of {e.candidates}"
        return f"{label:<10}{format_actions(s.actions):<40} score {s.score:+.2f}  ({found})"

    out = [f"{e.path} #{e.index}: {e.text}", line("chosen", e.chosen)]
    if e.other is None:
        out.append("the search found no other sequence")
        return out
    out.append(line(e.other_is, e.other))
    if e.search_error:
        out.append("the gold scores higher than the chosen sequence: a search error (beam, depth, margin or the "
                   "pours the search considers), not the model's")
    out.append(f"features that tell them apart (weight x (count chosen - count {e.other_is})), largest first:")
    for c in e.contributions[:top]:
        out.append(f"  {c.effect:+7.2f}  {c.feature}   weight {c.weight:+.2f}, chosen {c.chosen}, "
                   f"{e.other_is} {c.other}")
    if len(e.contributions) > top:
        out.append(f"  ... and {len(e.contributions) - top} more (--top N, or --json for all)")
    total = e.chosen.score - e.other.score
    out.append(f"  {total:+7.2f}  in all: the chosen sequence's score less the {e.other_is}'s")
    return out
