"""Asking when unsure: the partner confirms or corrects the readings the model is least sure of.

Before a recipe is cooked, :func:`least_sure` picks the sentences whose reading has the
lowest ``p`` (the probability of the joint beam search, as ``bakebot parse`` shows it): at
most ``questions`` of them, or every one below ``ask_below``, or both. :func:`confirm`
asks about them in the order of the recipe, in words a cook understands (:func:`say`)::

    Step 4, "Fold in the nuts": I will pour the chopped pecans into the bowl and mix. Right?
      1. yes
      2. no: pour the chopped pecans into the bowl
      3. something else: do it for me

The choices after "yes" are the model's next best readings (distinct candidates of the
sentence's search from the state the sentences before it leave); the last one makes the
sentence ``human()``. An answer fixes the sentence's actions; when they differ from the
reading, the sentences after it are searched again, jointly, from the state the fixed
actions leave (:meth:`~bakebot.language.model.Grounder.predict` with ``start``). The
sentences before it are kept as they were: nothing the partner was shown or answered
changes behind them. A confirmed reading changes nothing, so a partner who always says yes
(``AutoPartner``) leaves the plan as the model read it.

A partner answers with the text of a line (:class:`Answerer`): a choice's number, ``yes``
or ``y`` for the first, ``human`` or ``do it for me`` for the last, or the words of a
choice. Anything else, an empty line or no answer at all (``None``: the input ended) is
asked again, up to ``tries`` times in all; then the sentence goes to ``human()``. Nothing
here raises for a partner's answer.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Protocol

from bakebot.errors import ConfigError
from bakebot.kitchen import Action, ActionPlan, ActionSpace, Kind, KitchenState, SentenceActions, human, run
from bakebot.language.model import Grounder

#: how often a question is put before the sentence goes to ``human()``
TRIES = 3
#: the model's readings offered besides the one it would cook
ALTERNATIVES = 3
DO_IT_FOR_ME = "something else: do it for me"
_YES = frozenset({"y", "yes", "right", "ok", "okay", "correct", "yes, right"})
_HUMAN = frozenset({"h", "human", "do it for me", "something else", DO_IT_FOR_ME, "you do it"})


class Answerer(Protocol):
    """A partner who answers a question with a line of text (``None`` when no answer can come)."""

    def answer(self, question: str, choices: Sequence[str], retry: str | None = None) -> str | None:
        """Put ``question`` with its numbered ``choices``; ``retry`` says why it is asked again."""
        ...


# -- words a cook understands ---------------------------------------------------------------


def ingredient_names(ingredients: Sequence[tuple[str, str]]) -> dict[str, str]:
    """Each ingredient id's food as its line names it ("1 cup chopped pecans" -> "chopped pecans")."""
    from bakebot.recipe.ingredients import parse_line  # the measure reader: loaded only to ask

    out = {}
    for iid, line in ingredients:
        name = parse_line(line).name.strip() if line.strip() else ""
        out[iid] = name or iid.replace("-", " ")
    return out


def _listed(items: Sequence[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _minutes(m: object) -> str:
    return "1 minute" if m == 1 else f"{m} minutes"


def say(actions: Sequence[Action], names: dict[str, str]) -> str:
    """``actions`` in plain English: "pour the chopped pecans and the flour into the bowl and mix".

    Pours in a row are said as one pour of their foods; an empty sequence is "do nothing for
    this step".
    """
    if not actions:
        return "do nothing for this step"
    parts: list[str] = []
    i = 0
    while i < len(actions):
        a = actions[i]
        if a.kind is Kind.POUR:
            foods = []
            while i < len(actions) and actions[i].kind is Kind.POUR:
                arg = str(actions[i].arg)
                foods.append("the " + names.get(arg, arg.replace("-", " ")))
                i += 1
            parts.append(f"pour {_listed(foods)} into the bowl")
            continue
        parts.append(_say_one(a))
        i += 1
    return _listed(parts)


def _say_one(a: Action) -> str:
    if a.kind is Kind.MIX:
        return "mix"
    if a.kind is Kind.SCRAPE:
        return "scrape the batter into the pan"
    if a.kind is Kind.PREHEAT:
        return "preheat the oven" + ("" if a.arg is None else f" to {a.arg}°F")
    if a.kind is Kind.BAKE:
        return "bake it" + ("" if a.arg is None else f" for {_minutes(a.arg)}")
    if a.kind is Kind.GREASE:
        return "grease the pan"
    if a.kind is Kind.WAIT:
        return "wait" + ("" if a.arg is None else f" {_minutes(a.arg)}")
    if a.kind is Kind.HUMAN:
        return "ask you to do this step"
    return str(a)  # the 2012 corpus's kinds, never cooked


# -- the questions ------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Question:
    """One sentence's question: the reading the robot would cook and the others it offers."""

    step: int  # the sentence's number in the recipe, from 1
    sentence: str
    p: float
    options: tuple[tuple[Action, ...], ...]  # the reading first, then the alternatives, then human()
    words: tuple[str, ...]  # each option in plain English
    probs: tuple[float, ...]  # each option's p as the model gives it (0 for human() it did not offer)

    @property
    def text(self) -> str:
        return f'Step {self.step}, "{self.sentence.strip().rstrip(".")}": I will {self.words[0]}. Right?'

    @property
    def choices(self) -> tuple[str, ...]:
        return ("yes", *(f"no: {w}" for w in self.words[1:-1]), DO_IT_FOR_ME)

    def choice(self, answer: str | None) -> int | None:
        """The option an answer picks (0 is the reading), or None when it picks none."""
        if answer is None:
            return None
        text = " ".join(answer.strip().lower().rstrip(".!").split())
        if text.isdigit():
            n = int(text)
            return n - 1 if 1 <= n <= len(self.options) else None
        if text in _YES:
            return 0
        if text in _HUMAN:
            return len(self.options) - 1
        for n, c in enumerate(self.choices):
            if text in (c, c.removeprefix("no: ")):
                return n
        return None


def question(
    model: Grounder,
    plan: ActionPlan,
    index: int,
    state: KitchenState,
    space: ActionSpace,
    names: dict[str, str],
    alternatives: int = ALTERNATIVES,
) -> Question:
    """The question about sentence ``index`` of ``plan``, whose start state is ``state``."""
    s = plan.sentences[index]
    reading = s.actions
    seen = {say(reading, names), say((human(),), names)}
    cands = model.predict_sentence(s.text, plan.ingredients, state, space)
    p_of = {c.actions: c.p for c in reversed(cands)}
    options: list[tuple[Action, ...]] = [reading]
    for c in cands:
        if len(options) > alternatives:
            break
        w = say(c.actions, names)
        if w not in seen:
            seen.add(w)
            options.append(c.actions)
    options.append((human(),))
    p = s.p if s.p is not None else math.nan
    probs = (p, *(p_of.get(o, 0.0) for o in options[1:]))
    return Question(index + 1, s.text, p, tuple(options), tuple(say(o, names) for o in options), probs)


@dataclass(frozen=True, slots=True)
class Asked:
    """What happened to one question: the answers given and the actions the sentence got."""

    step: int
    sentence: str
    p: float
    question: str
    choices: tuple[str, ...]
    answers: tuple[str | None, ...]
    #: ``confirmed`` (the reading), ``corrected`` (another reading, or the partner's hands) or
    #: ``unanswered`` (no usable answer in ``tries``: the partner's hands)
    outcome: str
    actions: tuple[Action, ...]


@dataclass(frozen=True, slots=True)
class Confirmation:
    """The plan after the questions, and the questions."""

    plan: ActionPlan
    asked: tuple[Asked, ...]

    @property
    def changed(self) -> int:
        return sum(a.outcome != "confirmed" for a in self.asked)


def least_sure(plan: ActionPlan, questions: int | None = None, ask_below: float | None = None) -> list[int]:
    """The sentences to ask about, in the order of the recipe: those with ``p`` below
    ``ask_below`` (every one when it is None), at most ``questions`` of them (no limit when
    None), the least sure first; ties go to the earlier sentence. Gold sentences (``p`` None)
    are never asked about."""
    if questions is not None and questions < 0:
        raise ConfigError(f"questions must be at least 0; got {questions}")
    if ask_below is not None and not 0.0 <= ask_below <= 1.0:
        raise ConfigError(f"ask_below must be a probability from 0 to 1; got {ask_below}")
    if questions is None and ask_below is None:
        raise ConfigError("give the number of questions, a probability to ask below, or both")
    unsure = [(s.p, n) for n, s in enumerate(plan.sentences)
              if s.p is not None and (ask_below is None or s.p < ask_below)]
    unsure.sort()
    return sorted(n for _, n in unsure[:questions])


def confirm(
    model: Grounder,
    plan: ActionPlan,
    partner: Answerer,
    which: Sequence[int],
    space: ActionSpace | None = None,
    tries: int = TRIES,
    alternatives: int = ALTERNATIVES,
    on_question: Callable[[Question], None] | None = None,
) -> Confirmation:
    """Ask ``partner`` about the sentences ``which`` of ``plan``, in the order of the recipe.

    ``plan`` is the model's reading (its sentences' ``p`` as the search gave them). Every
    answer fixes its sentence; an answer other than the reading searches the sentences after
    it again from the state it leaves. A sentence whose ``p`` changed is kept as the model
    scores it: a confirmed sentence keeps its ``p``, a corrected one gets its candidate's
    ``p`` (0 for ``human()`` when the search did not offer it).
    """
    space = space or model.space_
    if not space.allows(Kind.HUMAN):
        raise ConfigError(f"asking needs an action space with human(); the model's space is {space.name}")
    if tries < 1:
        raise ConfigError(f"tries must be at least 1; got {tries}")
    order = sorted(set(which))
    if order and not 0 <= order[0] <= order[-1] < len(plan.sentences):
        raise ConfigError(f"sentence numbers must be from 0 to {len(plan.sentences) - 1}; got {list(which)}")
    names = ingredient_names(plan.ingredients)
    asked: list[Asked] = []
    for index in order:
        state = run(plan.initial_state(), [a for s in plan.sentences[:index] for a in s.actions], space)
        q = question(model, plan, index, state, space, names, alternatives)
        if on_question is not None:
            on_question(q)
        answers, pick = _ask(q, partner, tries)
        chosen = q.options[pick] if pick is not None else (human(),)
        outcome = "unanswered" if pick is None else "confirmed" if pick == 0 else "corrected"
        asked.append(Asked(q.step, q.sentence, q.p, q.text, q.choices, answers, outcome, chosen))
        if chosen != q.options[0]:
            p = q.probs[pick] if pick is not None else q.probs[-1]
            plan = _corrected(model, plan, index, chosen, p, state, space)
    return Confirmation(plan, tuple(asked))


def ask(
    model: Grounder,
    plan: ActionPlan,
    partner: Answerer,
    questions: int | None = None,
    ask_below: float | None = None,
    space: ActionSpace | None = None,
    tries: int = TRIES,
) -> Confirmation:
    """:func:`confirm` of the sentences :func:`least_sure` picks."""
    return confirm(model, plan, partner, least_sure(plan, questions, ask_below), space, tries)


def _ask(q: Question, partner: Answerer, tries: int) -> tuple[tuple[str | None, ...], int | None]:
    answers: list[str | None] = []
    retry: str | None = None
    for _ in range(tries):
        answer = partner.answer(q.text, q.choices, retry)
        answers.append(answer)
        pick = q.choice(answer)
        if pick is not None:
            return tuple(answers), pick
        got = "no answer" if answer is None or not answer.strip() else f"{answer.strip()!r}"
        retry = f"please answer with a number from 1 to {len(q.choices)} (got {got})"
    return tuple(answers), None


def _corrected(
    model: Grounder, plan: ActionPlan, index: int, chosen: tuple[Action, ...], p: float, state: KitchenState,
    space: ActionSpace,
) -> ActionPlan:
    """``plan`` with sentence ``index`` fixed to ``chosen`` (its ``p``) and the sentences after it
    searched again from the state ``chosen`` leaves."""
    s = plan.sentences[index]
    after = run(state, chosen, space)
    rest = plan.sentences[index + 1:]
    path = model.predict([t.text for t in rest], plan.ingredients, space, start=after)
    fixed = SentenceActions(s.text, chosen, p)
    redone = tuple(replace(t, actions=acts, p=q) for t, acts, q in zip(rest, path.steps, path.probs, strict=True))
    return replace(plan, sentences=(*plan.sentences[:index], fixed, *redone))
