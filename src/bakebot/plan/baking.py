"""Plan assembly: an :class:`ActionPlan` becomes a :class:`BakingPlan` (paper 4.3).

A baking plan is a sequence of states, each a baking primitive the robot does or an
ask-human state carrying the sentence to say. It is data: the executor walks its steps
in order. :meth:`BakingPlan.validate` checks it symbolically before anything moves,
naming the first unmet precondition and its step.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from bakebot.errors import PlanError
from bakebot.kitchen import Action, ActionPlan, Kind
from bakebot.plan.primitives import PRIMITIVES, Primitive
from bakebot.plan.profiles import Profile, load_profile
from bakebot.vocabulary import Atom, bowl, initial_predicates, objects_for, observable


@dataclass(frozen=True, slots=True)
class BakingStep:
    """One state of the plan.

    ``index`` counts from 1, as people read plans. ``kind`` is a baking primitive or
    ``"ask-human"``; ``action`` is the kitchen action it comes from; ``sentence`` is the
    recipe sentence; ``goal`` is the motion planner's goal (empty for ask-human);
    ``say`` is the request to the human partner (empty for robot primitives).
    """

    index: int
    kind: str
    action: Action | None
    sentence: str
    goal: frozenset[Atom] = frozenset()
    say: str = ""

    @property
    def is_human(self) -> bool:
        return self.kind == "ask-human"

    @property
    def primitive(self) -> Primitive:
        """The primitive's STRIPS description, bound to this step's bowl."""
        return PRIMITIVES[self.kind].bind(self.bowl)

    @property
    def bowl(self) -> str | None:
        """The ingredient bowl a pour empties."""
        if self.action is not None and self.action.kind is Kind.POUR and self.kind == "pour":
            return bowl(str(self.action.arg))
        return None

    @property
    def name(self) -> str:
        """A state name: ``03-mix``, ``01-pour-butter``."""
        base = f"{self.index:02d}-{self.kind}"
        return f"{base}-{self.action.arg}" if self.kind == "pour" and self.action is not None else base

    def label(self) -> str:
        """``mix()`` or ``ask-human[grease()]``."""
        act = str(self.action) if self.action is not None else ""
        return f"ask-human[{act}]" if self.is_human else act

    @property
    def number(self) -> int | float | None:
        """The action's numeric argument (degrees, minutes), if it has one."""
        arg = self.action.arg if self.action is not None else None
        return arg if isinstance(arg, int | float) else None

    def after(self, state: frozenset[Atom]) -> frozenset[Atom]:
        """The predicates after this step, from ``state`` and the primitive's symbolic effects."""
        prim = self.primitive
        return (observable(state) - prim.delete) | prim.add

    @property
    def partner_goal(self) -> frozenset[Atom]:
        """What the partner's hands make true at an ask-human state: the own atoms of the
        primitive of its kitchen action when there is one (a grease the profile lacks greases
        the pan), nothing otherwise."""
        action = self.action
        if action is None or action.kind.value not in PRIMITIVES or action.kind.value == "ask-human":
            return frozenset()
        kind = action.kind.value
        return PRIMITIVES[kind].bind(bowl(str(action.arg)) if kind == "pour" else None).target

    @property
    def request(self) -> str:
        """What the robot says at an ask-human state."""
        return self.say or f'I need your help with this step: "{self.sentence}"'

    def handover_request(self, why: str) -> str:
        """What the robot says when it hands this step, which it could not finish, to the partner."""
        return (
            f"I could not finish {self.label()} ({why}). Please do it for me and answer done; "
            f'retry lets me try again, abort ends the run. The recipe says: "{self.sentence}"'
        )

    def summary(self) -> dict[str, object]:
        """The step as JSON-ready data: index, kind, action, sentence, goal (as ``pred arg ...``)."""
        return {
            "index": self.index,
            "kind": self.kind,
            "action": self.label(),
            "sentence": self.sentence,
            "goal": sorted(" ".join(a) for a in self.goal),
        }


@dataclass(frozen=True, slots=True)
class BakingPlan:
    title: str
    steps: tuple[BakingStep, ...]
    profile: Profile
    ingredient_ids: tuple[str, ...] = ()
    objects: dict[str, str] = field(default_factory=dict, compare=False, hash=False)

    def __iter__(self) -> Iterator[BakingStep]:
        return iter(self.steps)

    def __len__(self) -> int:
        return len(self.steps)

    @property
    def robot_steps(self) -> tuple[BakingStep, ...]:
        return tuple(s for s in self.steps if not s.is_human)

    @property
    def human_steps(self) -> tuple[BakingStep, ...]:
        return tuple(s for s in self.steps if s.is_human)

    def initial_predicates(self) -> frozenset[Atom]:
        return initial_predicates(self.ingredient_ids)

    def problem(self) -> str | None:
        """The first unmet precondition, as ``step 3 mix(): the mixing bowl is empty``, or None."""
        state = self.initial_predicates()
        for step in self.steps:
            for atom, message in step.primitive.needs:
                if atom not in state:
                    return f"step {step.index} {step.label()}: {message}"
            state = step.after(state)
        return None

    def validate(self) -> BakingPlan:
        """Raise :class:`PlanError` naming the first unmet precondition; return self when sound."""
        problem = self.problem()
        if problem is not None:
            raise PlanError(f"{self.title}: {problem}")
        return self


def _request(action: Action, sentence: str, ingredients: dict[str, str]) -> str:
    """What the robot says when it hands ``action`` to its partner."""
    kind = action.kind
    quoted = f'"{sentence.strip()}"' if sentence.strip() else "this step"
    if kind is Kind.HUMAN:
        return f"I need your help with this step: {quoted}"
    if kind is Kind.POUR:
        line = ingredients.get(str(action.arg), str(action.arg))
        what = f"please pour the {line} into the mixing bowl"
    elif kind is Kind.MIX:
        what = "please mix the mixing bowl"
    elif kind is Kind.SCRAPE:
        what = "please move the mixture from the mixing bowl onto the pan"
    elif kind is Kind.PREHEAT:
        what = "please preheat the oven" + (f" to {action.arg} degrees" if action.arg is not None else "")
    elif kind is Kind.BAKE:
        what = f"please bake it for {action.arg} minutes" if action.arg is not None else "please bake it"
    elif kind is Kind.GREASE:
        what = "please grease the pan"
    elif kind is Kind.WAIT:
        what = f"please let it stand {action.arg} minutes" if action.arg is not None else "please let it stand"
    else:
        what = "please do this step"
    return f"I cannot do this myself; {what}. The recipe says: {quoted}"


def assemble(action_plan: ActionPlan, profile: str | Path | Profile = "paper") -> BakingPlan:
    """The baking plan of ``action_plan`` under a capability profile.

    Each action whose primitive the profile supports becomes that primitive; every other
    action, ``human()`` always, becomes an ask-human state with the sentence to say.
    The plan is not validated here: call :meth:`BakingPlan.validate`.
    """
    prof = load_profile(profile)
    ingredients = dict(action_plan.ingredients)
    steps: list[BakingStep] = []
    for sentence in action_plan.sentences:
        for action in sentence.actions:
            index = len(steps) + 1
            kind = action.kind.value
            if kind in PRIMITIVES and kind != "ask-human" and prof.supports(kind):
                bound = PRIMITIVES[kind].bind(bowl(str(action.arg)) if action.kind is Kind.POUR else None)
                steps.append(BakingStep(index, kind, action, sentence.text, bound.goal))
            else:
                say = _request(action, sentence.text, ingredients)
                steps.append(BakingStep(index, "ask-human", action, sentence.text, frozenset(), say))
    ids = action_plan.ingredient_ids
    return BakingPlan(action_plan.title, tuple(steps), prof, ids, objects_for(ids))
