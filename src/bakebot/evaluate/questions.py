"""Asking when unsure, measured: recipe accuracy end to end against questions asked per recipe.

Each recipe is read as ``bakebot run`` reads it, from its raw steps with the system's own
sentence splitting (:func:`~bakebot.evaluate.grounding.own_sentences`), and scored as
:func:`~bakebot.evaluate.grounding.evaluate` scores recipe accuracy end to end: the whole
predicted sequence equals the gold one. Before it is scored, :func:`bakebot.language.confirm.confirm`
asks a :class:`GoldPartner` about N of its sentences: the N least sure (``least-sure``,
what ``bakebot run --questions N`` asks) or N drawn at random (``random``, seeded per
recipe and N), for every N of ``budgets``.

The gold partner answers as a person could with the choices ``bakebot run`` offers: the
gold reading when it is among them, else "something else: do it for me" (right only when
the gold is ``human()``; otherwise the sentence goes to the partner's hands and the
recipe is not exact). It does not state actions the robot did not offer: the run has no
way to take them, and this measures the run. A sentence of the system's splitting whose
gold the corpus cannot tell (its boundaries cut a gold sentence) is confirmed as read.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bakebot.corpus import CorpusRecipe
from bakebot.errors import ConfigError
from bakebot.evaluate.grounding import Splitter, own_sentences
from bakebot.files import atomic_path
from bakebot.kitchen import Action, ActionPlan, SentenceActions, human
from bakebot.language.confirm import Question, confirm, least_sure
from bakebot.language.model import Grounder

BUDGETS = (0, 1, 2, 3, 5)
POLICIES = ("least-sure", "random")


class GoldPartner:
    """Answers each question from the gold actions of its sentence (see the module's text).

    :meth:`see` is given each question before it is put (``confirm``'s ``on_question``).
    """

    def __init__(self, gold: Sequence[tuple[Action, ...] | None]) -> None:
        self.gold = list(gold)
        self.question: Question | None = None
        self.offered = 0  # questions whose gold was among the choices
        self.unknown = 0  # questions about a sentence without a gold of its own

    def see(self, question: Question) -> None:
        self.question = question

    def answer(self, question: str, choices: Sequence[str], retry: str | None = None) -> str | None:
        q = self.question
        assert q is not None, "the gold partner answers only questions it was shown (see)"
        gold = self.gold[q.step - 1]
        if gold is None:
            self.unknown += 1
            return "1"
        if gold in q.options[:-1]:
            self.offered += 1
            return str(q.options.index(gold) + 1)
        self.offered += gold == (human(),)
        return str(len(choices))


def gold_of_sentences(recipe: CorpusRecipe, sentences: Sequence[str]) -> list[tuple[Action, ...] | None]:
    """The gold actions of each of the system's ``sentences`` of ``recipe``: a sentence made of
    whole gold sentences has theirs in order; one that cuts a gold sentence has None."""
    gold_texts = [s.text for s in recipe.sentences]
    if list(sentences) == gold_texts:
        return [recipe.gold(i) for i in range(len(gold_texts))]

    def squeezed(texts: Sequence[str]) -> list[int]:
        ends, n = [], 0
        for t in texts:
            n += len("".join(t.split()))
            ends.append(n)
        return ends

    if "".join("".join(t.split()) for t in sentences) != "".join("".join(t.split()) for t in gold_texts):
        return [None] * len(sentences)  # the splitting dropped or changed text: no span to align
    gold_ends = squeezed(gold_texts)
    out: list[tuple[Action, ...] | None] = []
    start = 0
    for end in squeezed(sentences):
        if (start == 0 or start in gold_ends) and end in gold_ends:
            first = 0 if start == 0 else gold_ends.index(start) + 1
            out.append(tuple(a for i in range(first, gold_ends.index(end) + 1) for a in recipe.gold(i)))
        else:
            out.append(None)
        start = end
    return out


@dataclass
class Point:
    """One policy at one budget, over the recipes."""

    recipes: int = 0
    exact: int = 0
    asked: int = 0
    changed: int = 0
    offered: int = 0
    unknown: int = 0

    def as_dict(self) -> dict[str, Any]:
        share = self.exact / self.recipes if self.recipes else 0.0
        return {
            "recipe_accuracy": round(share, 4),
            "recipes_exact": self.exact,
            "questions": self.asked,
            "questions_per_recipe": round(self.asked / self.recipes, 4) if self.recipes else 0.0,
            "readings_changed": self.changed,
            "gold_offered": self.offered,
            "no_gold": self.unknown,
        }


@dataclass
class QuestionCurve:
    budgets: tuple[int, ...]
    seed: int
    recipes: int = 0
    sentences: int = 0
    points: dict[str, dict[int, Point]] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return {
            "recipes": self.recipes,
            "sentences": self.sentences,
            "seed": self.seed,
            "budgets": list(self.budgets),
            "partner": "gold: the gold reading when offered, else do it for me",
            **{policy: {str(n): p.as_dict() for n, p in by.items()} for policy, by in self.points.items()},
        }


def question_curve(
    model: Grounder,
    recipes: Sequence[CorpusRecipe],
    splitter: Splitter,
    budgets: Sequence[int] = BUDGETS,
    seed: int = 0,
) -> QuestionCurve:
    """Recipe accuracy end to end of ``model`` on labelled ``recipes`` when a gold partner is asked
    about N sentences per recipe, for each N of ``budgets``, the least sure or at random."""
    if not budgets or any(n < 0 for n in budgets):
        raise ConfigError(f"budgets must be numbers of questions, at least 0; got {list(budgets)}")
    curve = QuestionCurve(tuple(sorted(set(budgets))), seed)
    curve.points = {policy: {n: Point() for n in curve.budgets} for policy in POLICIES}
    for r in recipes:
        if not r.labelled:
            continue
        curve.recipes += 1
        sentences = own_sentences(r, splitter)
        curve.sentences += len(sentences)
        ings = tuple((i.id, i.text) for i in r.ingredients)
        path = model.predict(sentences, ings, r.space)
        plan = ActionPlan(r.title, ings, tuple(
            SentenceActions(t, acts, p) for t, acts, p in zip(sentences, path.steps, path.probs, strict=True)))
        gold = gold_of_sentences(r, sentences)
        gold_flat = tuple(a for acts in r.gold_sequence() for a in acts)
        for n in curve.budgets:
            for policy in POLICIES:
                if policy == "least-sure":
                    which = least_sure(plan, n)
                else:
                    rng = random.Random(f"{seed}/{r.id}/{n}")
                    which = sorted(rng.sample(range(len(sentences)), min(n, len(sentences))))
                partner = GoldPartner(gold)
                done = confirm(model, plan, partner, which, r.space, on_question=partner.see)
                point = curve.points[policy][n]
                point.recipes += 1
                point.exact += done.plan.actions == gold_flat
                point.asked += len(done.asked)
                point.changed += done.changed
                point.offered += partner.offered
                point.unknown += partner.unknown
    return curve


def draw_curve(curve: QuestionCurve, path: str | Path) -> None:
    """Recipe accuracy against questions per recipe, both policies, as a PNG written atomically."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for policy, style in zip(POLICIES, ("o-", "s--"), strict=True):
        by = curve.points[policy]
        xs = [by[n].asked / by[n].recipes if by[n].recipes else 0.0 for n in curve.budgets]
        ys = [100 * by[n].exact / by[n].recipes if by[n].recipes else 0.0 for n in curve.budgets]
        ax.plot(xs, ys, style, label=f"{policy} sentences asked")
    ax.set_xlabel("questions asked per recipe (mean)")
    ax.set_ylabel("recipes exact end to end (%)")
    ax.set_ylim(0, 100)
    ax.set_title(f"asking a gold partner: {curve.recipes} recipes")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=100, bbox_inches="tight")
    plt.close(fig)
