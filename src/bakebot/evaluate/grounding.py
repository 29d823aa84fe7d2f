"""Scores of the grounding model against a labelled corpus (paper 5.2, ANNOTATION.md).

- sentence accuracy: each sentence from its gold start state, exact match;
- recipe accuracy end-to-end: from the raw instruction text, with the system's own
  sentence splitting and its own predicted states, the whole sequence exact;
- recipe accuracy with gold sentence boundaries (the paper's end-to-end figure);
- coverage: the share of sentences without ``human()`` (gold and predicted;
  :func:`bakebot.evaluate.coverage.coverage` with :func:`~bakebot.evaluate.coverage.not_human`);
- the wrong sentences, and what they got wrong (an action missed or added, the
  ingredients poured, the numbers, the order): a wrong sentence may count under several;
- sentence and recipe accuracy by end state: whether the predicted actions leave the
  kitchen as the gold ones do, compared as the paper's own evaluator compared its states
  (:func:`end_state`). This is what the paper's 49% and 27% count, so it is the figure to
  set beside them; it forgives a wrong order, a missed ``mix()`` and wrong numbers.

The 2012 corpus is scored as its README says: its skipped kinds are dropped from the
gold, and every figure is also given without the numbers of preheat and bake.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from bakebot.corpus import CorpusRecipe
from bakebot.evaluate.coverage import coverage, not_human
from bakebot.kitchen import Action, Kind, KitchenState, format_actions
from bakebot.language.model import Grounder, recipe_words, search_missed

Splitter = Callable[[str], list[str]]


def _strip_numbers(acts: Sequence[Action]) -> tuple[Action, ...]:
    return tuple(a.without_number() for a in acts)


def end_state(state: KitchenState) -> tuple[Any, ...]:
    """What the paper's evaluator compared of a final state (its ``KitchenState.__eq__``, in
    the authors' public code): the ingredients left on the table, in the bowl and in the
    pan as multisets, whether the pan is baked, and whether the oven is on (at any
    temperature). Mixing, greasing, waiting, asking the human and the order of the pours
    are not compared."""
    return tuple(sorted(state.unused)), tuple(sorted(state.bowl)), tuple(sorted(state.pan)), state.baked, \
        state.preheated


def differences(gold: Sequence[Action], predicted: Sequence[Action]) -> list[str]:
    """What a wrong sentence got wrong: each kind of action missed or added, and else the
    ingredients poured, the numbers or the order ("human() missed", "pour: ingredients")."""
    out = []
    for kind in Kind:
        g = sum(a.kind is kind for a in gold)
        p = sum(a.kind is kind for a in predicted)
        if g != p:
            out.append(f"{kind.value}() {'missed' if g > p else 'added'}")
    if out:
        return out
    plain_gold, plain_predicted = _strip_numbers(gold), _strip_numbers(predicted)
    if sorted(map(str, plain_gold)) != sorted(map(str, plain_predicted)):
        return ["pour: ingredients"]
    return ["numbers"] if plain_gold == plain_predicted else ["order"]


@dataclass
class WrongSentence:
    recipe: str
    index: int
    text: str
    gold: str
    predicted: str
    p: float
    search_error: bool = False  # the model scores the gold higher: the search did not reach it


@dataclass(frozen=True)
class SentencePrediction:
    """One sentence's chosen candidate from its gold start state: its (calibrated) ``p``,
    whether it is the gold, and ``gaps``: how far each other candidate the search found
    scores below it (the model's raw scores), from which the p at any temperature follows."""

    recipe: str
    index: int
    p: float
    right: bool
    gaps: tuple[float, ...]

    def as_dict(self) -> dict[str, Any]:
        return {"recipe": self.recipe, "index": self.index, "p": round(self.p, 6), "right": self.right,
                "gaps": list(self.gaps)}


@dataclass
class Scores:
    recipes: int = 0
    sentences: int = 0
    sentence_correct: int = 0
    sentence_correct_no_numbers: int = 0
    recipe_correct: int = 0
    recipe_correct_gold_sentences: int = 0
    recipe_correct_no_numbers: int = 0
    sentence_correct_end_state: int = 0
    recipe_correct_end_state: int = 0
    gold_unsupported: int = 0
    search_errors: int = 0
    predicted_unsupported: int = 0
    wrong: list[WrongSentence] = field(default_factory=list)
    errors: Counter[str] = field(default_factory=Counter)
    predictions: list[SentencePrediction] = field(default_factory=list)

    @staticmethod
    def _share(n: int, d: int) -> float:
        return n / d if d else 0.0

    def as_dict(self, wrong: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {
            "sentence_accuracy": round(self._share(self.sentence_correct, self.sentences), 4),
            "sentence_accuracy_no_numbers": round(self._share(self.sentence_correct_no_numbers, self.sentences), 4),
            "recipe_accuracy": round(self._share(self.recipe_correct, self.recipes), 4),
            "recipe_accuracy_gold_sentences": round(self._share(self.recipe_correct_gold_sentences, self.recipes), 4),
            "recipe_accuracy_no_numbers": round(self._share(self.recipe_correct_no_numbers, self.recipes), 4),
            "sentence_accuracy_end_state": round(self._share(self.sentence_correct_end_state, self.sentences), 4),
            "recipe_accuracy_end_state": round(self._share(self.recipe_correct_end_state, self.recipes), 4),
            "coverage": round(1 - self._share(self.gold_unsupported, self.sentences), 4),
            "predicted_coverage": round(1 - self._share(self.predicted_unsupported, self.sentences), 4),
            "sentences": self.sentences,
            "recipes": self.recipes,
            "sentences_wrong": len(self.wrong),
            "search_errors": self.search_errors,
            "errors": dict(self.errors.most_common()),
        }
        if wrong:
            out["wrong"] = [w.__dict__ for w in self.wrong]
        return out


def own_sentences(recipe: CorpusRecipe, splitter: Splitter) -> list[str]:
    """The recipe's sentences as the system splits its raw steps (what end-to-end scores read)."""
    steps = recipe.instructions or tuple(s.text for s in recipe.sentences)
    return [s for step in steps for s in splitter(step)]


def evaluate(
    model: Grounder,
    recipes: Sequence[CorpusRecipe],
    splitter: Splitter | None = None,
    end_to_end: bool = True,
) -> Scores:
    """Score ``model`` on labelled ``recipes``; ``splitter`` splits raw steps into sentences."""
    sc = Scores()
    gold_actions: list[tuple[Action, ...]] = []
    predicted_actions: list[tuple[Action, ...]] = []
    for r in recipes:
        if not r.labelled:
            continue
        sc.recipes += 1
        ings = [(i.id, i.text) for i in r.ingredients]
        words = recipe_words(ings)
        space = r.space
        states = r.start_states(strict=False)
        for i, (start, ok) in enumerate(states[:-1]):
            gold = r.gold(i)
            sf = model.sentence_features(r.sentences[i].text, words)
            cands = model.search(sf, start, space)
            best = cands[0]
            sc.predictions.append(SentencePrediction(r.id, i + 1, best.p, best.actions == gold,
                                                     tuple(round(best.score - c.score, 4) for c in cands[1:])))
            sc.sentence_correct_end_state += end_state(best.state) == end_state(states[i + 1][0])
            sc.sentences += 1
            gold_actions.append(gold)
            predicted_actions.append(best.actions)
            if best.actions == gold:
                sc.sentence_correct += 1
            else:
                # a model error, or a search error: the gold scores higher than what the search found
                missed = ok and search_missed(model.score(sf, start, gold, space), best.score)
                sc.search_errors += missed
                sc.wrong.append(WrongSentence(r.id, i + 1, r.sentences[i].text, format_actions(gold),
                                              format_actions(best.actions), round(best.p, 3), missed))
                sc.errors.update(differences(gold, best.actions))
            sc.sentence_correct_no_numbers += _strip_numbers(best.actions) == _strip_numbers(gold)
        gold_flat = tuple(a for acts in r.gold_sequence() for a in acts)
        joint = model.predict([s.text for s in r.sentences], ings, space)
        flat = tuple(a for acts in joint.steps for a in acts)
        sc.recipe_correct_gold_sentences += flat == gold_flat
        sc.recipe_correct_no_numbers += _strip_numbers(flat) == _strip_numbers(gold_flat)
        sc.recipe_correct_end_state += end_state(joint.state) == end_state(states[-1][0])
        if end_to_end and splitter is not None:
            e2e = model.predict(own_sentences(r, splitter), ings, space)
            sc.recipe_correct += tuple(a for acts in e2e.steps for a in acts) == gold_flat
        else:
            sc.recipe_correct += flat == gold_flat
    sc.gold_unsupported = coverage(gold_actions, not_human).unsupported
    sc.predicted_unsupported = coverage(predicted_actions, not_human).unsupported
    return sc
