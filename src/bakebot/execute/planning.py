"""The executor's view of the plan package: baking steps, motion planning, the partner.

Everything the executor reads from a :class:`~bakebot.plan.BakingPlan`, a
:class:`~bakebot.plan.BakingStep`, a :class:`~bakebot.plan.MotionStep` or a
:class:`~bakebot.plan.Partner` goes through these small functions, so the executor
depends on that API in one place.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from bakebot.plan.motion import effects
from bakebot.plan.primitives import PRIMITIVES
from bakebot.plan.vocabulary import OUTCOMES, Atom, bowl
from bakebot.robot import names as N


def steps_of(plan: Any) -> list[Any]:
    return list(plan.steps)


def title_of(plan: Any) -> str:
    return str(getattr(plan, "title", "") or "")


def index_of(step: Any, position: int) -> int:
    return int(getattr(step, "index", position))


def kind_of(step: Any) -> str:
    kind = step.kind
    return str(getattr(kind, "value", kind))


def action_text(step: Any) -> str:
    label = getattr(step, "label", None)
    return str(label()) if callable(label) else str(step.action)


def sentence_of(step: Any) -> str:
    return str(getattr(step, "sentence", "") or "")


def goal_of(step: Any) -> frozenset[Atom]:
    return frozenset(tuple(a) for a in step.goal)


def number_of(step: Any) -> int | float | None:
    if getattr(step, "action", None) is None:
        return None
    arg = getattr(step.action, "arg", None)
    return arg if isinstance(arg, int | float) else None


def is_user_interaction(step: Any) -> bool:
    return kind_of(step) in ("ask-human", "human", "user-interaction")


def describe(step: Any) -> dict[str, Any]:
    return {
        "index": index_of(step, 0),
        "kind": kind_of(step),
        "action": action_text(step),
        "sentence": sentence_of(step),
        "goal": sorted(" ".join(a) for a in goal_of(step)),
    }


def grasp_object(clock: str) -> str:
    """The planning object of an o'clock grasp position."""
    return N.position(clock)


def at_table(predicates: frozenset[Atom]) -> bool:
    return ("base-at", N.TABLE) in predicates


def solve(planner: Any, predicates: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]) -> list[Any]:
    """The motion primitives from ``predicates`` to ``goal``; raises PlanError when there are none."""
    return list(planner.solve(predicates, goal, objects))


def outcomes_of(motion: Any) -> set[Atom]:
    """The outcome atoms (``mixed``, ``baked``, ...) a motion primitive makes true when it succeeds."""
    return {a for a in effects(motion).add if a[0] in OUTCOMES}


def motion_parts(motion: Any) -> tuple[str, tuple[str, ...]]:
    return str(motion.operator), tuple(str(a) for a in motion.args)


def motion_text(motion: Any) -> str:
    operator, args = motion_parts(motion)
    return f"{operator}({', '.join(args)})"


def ask(partner: Any, request: str) -> str:
    """The partner's answer to ``request``: ``done``, ``retry`` or ``abort``."""
    raw = partner.ask(request)
    return str(getattr(raw, "value", raw)).lower()


def user_request(step: Any) -> str:
    """What the robot says at a user-interaction state."""
    say = str(getattr(step, "say", "") or "")
    return say or f'I need your help with this step: "{sentence_of(step)}"'


def handover_request(step: Any, why: str) -> str:
    """What the robot says when it hands a step it could not finish to the partner."""
    return (
        f"I could not finish {action_text(step)} ({why}). Please do it for me and answer done; "
        f'retry lets me try again, abort ends the run. The recipe says: "{sentence_of(step)}"'
    )


def human_goal(step: Any) -> frozenset[Atom]:
    """What the partner's hands make true at a user-interaction state: the own atoms of the
    primitive of its kitchen action when there is one (a grease the profile lacks greases
    the pan), nothing otherwise."""
    action: Any = getattr(step, "action", None)
    kind = getattr(getattr(action, "kind", None), "value", None)
    if action is None or kind is None or kind not in PRIMITIVES or kind == "ask-human":
        return frozenset()
    bound = PRIMITIVES[kind].bind(bowl(str(action.arg)) if kind == "pour" else None)
    return bound.target
