"""The executor's view of the plan package (issue 5): baking steps, motion planning, the partner.

Everything the executor reads from a :class:`~bakebot.plan.BakingPlan`, a
:class:`~bakebot.plan.BakingStep`, a :class:`~bakebot.plan.MotionStep` or a
:class:`~bakebot.plan.Partner` goes through these small functions, so the executor
depends on that API in one place.
"""

from __future__ import annotations

from typing import Any

from bakebot.robot import names as N
from bakebot.robot.interface import Atom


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
    return str(step.action)


def sentence_of(step: Any) -> str:
    return str(getattr(step, "sentence", "") or "")


def goal_of(step: Any) -> frozenset[Atom]:
    return frozenset(tuple(a) for a in step.goal)


def number_of(step: Any) -> int | float | None:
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


def solve(planner: Any, predicates: frozenset[Atom], goal: frozenset[Atom], plan: Any) -> list[Any]:
    """The motion primitives from ``predicates`` to ``goal``; raises PlanError when there are none."""
    return list(planner.solve(predicates, goal, objects_of(plan)))


def objects_of(plan: Any) -> Any:
    return getattr(plan, "objects", None)


def motion_parts(motion: Any) -> tuple[str, tuple[str, ...]]:
    return str(motion.operator), tuple(str(a) for a in motion.args)


def motion_text(motion: Any) -> str:
    operator, args = motion_parts(motion)
    return f"{operator}({', '.join(args)})"


def ask(partner: Any, step: Any, why: str) -> str:
    """Ask the partner to do ``step``; the answer as ``done``, ``retry`` or ``abort``.

    A ``retry`` (the partner wants to be asked again) is asked again up to three times.
    """
    answer = "abort"
    for _ in range(3):
        raw = partner.ask(step, why)
        answer = str(getattr(raw, "value", raw)).lower()
        if answer != "retry":
            break
    return answer
