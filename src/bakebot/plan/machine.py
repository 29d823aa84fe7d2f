"""The baking plan as an executable state machine (``transitions``).

One state per step (``01-pour-butter``, ``02-mix``, ...), then ``done``; the trigger
``advance`` moves to the next state, ``retry`` stays, ``abort`` goes to ``aborted``
from anywhere. Given the motion plans, each robot state nests one sub-state per motion
primitive (``09-scrape.03-pour-batter``), entered in order by ``advance``. The
machine is hierarchical with ``.`` as the nesting separator (set on a state class of
our own, not on the library's globals).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from transitions.extensions import HierarchicalMachine
from transitions.extensions.nesting import NestedState

from bakebot.plan.baking import BakingPlan
from bakebot.plan.motion import MotionStep

DONE = "done"
ABORTED = "aborted"


class _DotState(NestedState):
    separator = "."


class _Machine(HierarchicalMachine):
    state_cls = _DotState


def state_names(
    plan: BakingPlan, motions: Mapping[int, Sequence[MotionStep]] | None = None
) -> list[str]:
    """The leaf states in execution order, ``done`` last."""
    names: list[str] = []
    for step in plan.steps:
        children = (motions or {}).get(step.index, ())
        if children:
            names += [f"{step.name}.{n:02d}-{m.operator}" for n, m in enumerate(children, 1)]
        else:
            names.append(step.name)
    return [*names, DONE]


def to_machine(
    plan: BakingPlan, model: Any = None, motions: Mapping[int, Sequence[MotionStep]] | None = None
) -> Any:
    """A ``transitions`` machine over the plan; ``model`` gets the triggers (the machine itself if None).

    ``motions`` maps a step's index to its motion primitives, nested as sub-states.
    """
    states: list[Any] = []
    for step in plan.steps:
        children = (motions or {}).get(step.index, ())
        if children:
            kids = [f"{n:02d}-{m.operator}" for n, m in enumerate(children, 1)]
            states.append({"name": step.name, "children": kids, "initial": kids[0]})
        else:
            states.append(step.name)
    states += [DONE, ABORTED]
    leaves = state_names(plan, motions)
    transitions = [
        {"trigger": "advance", "source": src, "dest": dst} for src, dst in zip(leaves, leaves[1:], strict=False)
    ]
    first = leaves[0]
    machine = _Machine(
        model=model if model is not None else HierarchicalMachine.self_literal,
        states=states,
        transitions=transitions,
        initial=first,
        auto_transitions=False,
        ignore_invalid_triggers=False,
    )
    for leaf in leaves[:-1]:
        machine.add_transition("retry", leaf, None)
        machine.add_transition("abort", leaf, ABORTED)
    return machine
