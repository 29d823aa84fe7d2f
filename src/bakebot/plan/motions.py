"""Motion plans for a whole baking plan, simulated symbolically step to step.

:func:`plan_motions` validates the plan, then for each robot primitive asks the motion
planner for steps from the current predicates to the primitive's goal and applies
their effects to get the predicates the next primitive starts from. Nothing moves: it
is the check that every primitive of a plan can be planned, and the ``bakebot plan``
listing.
"""

from __future__ import annotations

from dataclasses import dataclass

from bakebot.errors import PlanError
from bakebot.plan.baking import BakingPlan, BakingStep
from bakebot.plan.motion import MotionPlanner, MotionStep, PyperplanPlanner, simulate
from bakebot.vocabulary import Atom, observable


@dataclass(frozen=True, slots=True)
class PlannedStep:
    step: BakingStep
    motions: tuple[MotionStep, ...]
    before: frozenset[Atom]
    after: frozenset[Atom]


def plan_motions(plan: BakingPlan, planner: MotionPlanner | None = None) -> list[PlannedStep]:
    """Every step with its motion primitives; raises :class:`PlanError` naming the step."""
    plan.validate()
    planner = planner if planner is not None else PyperplanPlanner()
    state = plan.initial_predicates()
    out: list[PlannedStep] = []
    for step in plan.steps:
        before = observable(state)
        if step.is_human:
            out.append(PlannedStep(step, (), before, before))
            state = before
            continue
        try:
            motions = tuple(planner.solve(before, step.goal, plan.objects))
            after = simulate(before, motions)
        except PlanError as e:
            raise PlanError(f"{plan.title}: step {step.index} {step.label()}: {e}") from None
        if not step.goal <= after:
            raise PlanError(f"{plan.title}: step {step.index} {step.label()}: the motion plan misses its goal")
        out.append(PlannedStep(step, motions, before, after))
        state = after
    return out


def report(plan: BakingPlan, planned: list[PlannedStep]) -> dict[str, object]:
    """The plan as JSON-ready data: steps with motion primitives, human requests, counts."""
    steps = []
    for p in planned:
        s = p.step
        entry: dict[str, object] = {
            "index": s.index,
            "kind": s.kind,
            "action": str(s.action) if s.action is not None else None,
            "sentence": s.sentence,
        }
        if s.is_human:
            entry["say"] = s.say
        else:
            entry["goal"] = sorted(" ".join(a) for a in s.goal)
            entry["motions"] = [str(m) for m in p.motions]
        steps.append(entry)
    return {
        "title": plan.title,
        "profile": plan.profile.name,
        "steps": steps,
        "human_requests": [s.say for s in plan.human_steps],
        "robot_steps": len(plan.robot_steps),
        "human_steps": len(plan.human_steps),
        "motion_steps": sum(len(p.motions) for p in planned),
    }
