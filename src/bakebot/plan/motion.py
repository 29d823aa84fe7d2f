"""Motion primitives and the symbolic motion planner (paper 4.4, step 2).

A :class:`MotionStep` is one ground operator of ``data/pddl/domain.pddl``;
:func:`effects` gives its preconditions, add and delete effects. A
:class:`MotionPlanner` turns (current predicates, goal) into a list of steps;
:class:`PyperplanPlanner` does it in-process with pyperplan (parse, ground, greedy
best-first search with the hAdd heuristic) and caches the answers.

Two choices keep it fast and repeatable:

- *Relevant objects only.* Ingredient bowls that rest on the table or were discarded,
  and that the goal does not name, cannot help reach the goal (each bowl's facts only
  concern that bowl and the arm holding it), so the problem leaves them out. The
  cache key is the predicates restricted to the kept objects, so ``mix()`` after
  different pours is one problem.
- *Deterministic search.* pyperplan groups objects in sets, whose order changes with
  the interpreter's hash seed; the grounded operators are sorted by name before the
  search, and hAdd's value does not depend on the order. The plan found is then
  shortened by dropping every step the rest of the plan does not need.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any, Protocol

from bakebot.errors import PlanError
from bakebot.vocabulary import OUTCOMES, Atom, format_atom, parse_atom

DOMAIN_NAME = "bakebot-kitchen"

#: predicates that tie a bowl to the work in progress (the bowl is relevant)
_BUSY_BOWL = frozenset({"holding", "lifted", "over-mixing-bowl", "tipped"})


@dataclass(frozen=True, slots=True, order=True)
class MotionStep:
    """One ground motion primitive, e.g. ``(grasp-bowl left bowl-flour p12 table)``."""

    operator: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return "(" + " ".join((self.operator, *self.args)) + ")"

    @classmethod
    def parse(cls, text: str) -> MotionStep:
        atom = parse_atom(text)
        return cls(atom[0], tuple(atom[1:]))

    def call(self) -> str:
        """``grasp-bowl(left, bowl-flour, p12, table)``: how an event names the step."""
        return f"{self.operator}({', '.join(self.args)})"

    def outcomes(self) -> frozenset[Atom]:
        """The outcome atoms (``mixed``, ``baked``, ...) the step makes true when it succeeds."""
        return frozenset(a for a in effects(self).add if a[0] in OUTCOMES)


@dataclass(frozen=True, slots=True)
class Effects:
    """A ground operator's STRIPS description."""

    preconditions: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]

    def applicable(self, state: frozenset[Atom]) -> bool:
        return self.preconditions <= state

    def apply(self, state: frozenset[Atom]) -> frozenset[Atom]:
        """The state after the step (add wins over delete, as in pyperplan)."""
        return (state - self.delete) | self.add


def domain_text() -> str:
    """The shipped PDDL domain."""
    return resources.files("bakebot.data").joinpath("pddl/domain.pddl").read_text(encoding="utf-8")


@cache
def _domain() -> Any:
    from pyperplan.pddl.parser import Parser

    parser = Parser(None)
    parser.domInput = domain_text()
    return parser.parse_domain(read_from_file=False)


def operator_names() -> tuple[str, ...]:
    """The operators of the shipped domain, in file order."""
    return tuple(_domain().actions)


def effects(step: MotionStep) -> Effects:
    """The preconditions, add and delete effects of a ground step.

    Raises :class:`PlanError` when the operator is unknown or the arity is wrong.
    """
    actions = _domain().actions
    if step.operator not in actions:
        raise PlanError(f"unknown motion primitive {step.operator!r}; expected one of {', '.join(actions)}")
    action = actions[step.operator]
    names = [name for name, _types in action.signature]
    if len(names) != len(step.args):
        raise PlanError(
            f"{step}: {step.operator} takes {len(names)} arguments ({' '.join(names)}), got {len(step.args)}"
        )
    binding = dict(zip(names, step.args, strict=True))

    def ground(predicates: Iterable[Any]) -> frozenset[Atom]:
        return frozenset((p.name, *(binding.get(n, n) for n, _t in p.signature)) for p in predicates)

    return Effects(
        ground(action.precondition), ground(action.effect.addlist), ground(action.effect.dellist)
    )


def simulate(state: frozenset[Atom], steps: Sequence[MotionStep]) -> frozenset[Atom]:
    """Apply ``steps`` in order; raises :class:`PlanError` naming the first inapplicable one."""
    for n, step in enumerate(steps, 1):
        e = effects(step)
        missing = e.preconditions - state
        if missing:
            lacks = ", ".join(format_atom(a) for a in sorted(missing))
            raise PlanError(f"motion step {n} {step} is not applicable: {lacks} do not hold")
        state = e.apply(state)
    return state


class MotionPlanner(Protocol):
    """Plans motion primitives from the current predicates to a goal."""

    def solve(
        self, predicates: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]
    ) -> list[MotionStep]:
        """The steps that reach ``goal``; raises :class:`PlanError` when there are none.

        ``objects`` maps every object name to its type (``vocabulary.objects_for``).
        """
        ...


def relevant_objects(
    predicates: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]
) -> dict[str, str]:
    """The objects a problem needs: all but the idle ingredient bowls."""
    named = {x for atom in goal for x in atom[1:]}
    busy = {atom[2] if atom[0] == "holding" else atom[1] for atom in predicates if atom[0] in _BUSY_BOWL}
    return {o: t for o, t in objects.items() if t != "bowl" or o in named or o in busy}


def problem_text(predicates: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]) -> str:
    """The PDDL problem from ``predicates`` to ``goal``."""
    by_type: dict[str, list[str]] = {}
    for name, typ in objects.items():
        by_type.setdefault(typ, []).append(name)
    decl = " ".join(f"{' '.join(sorted(names))} - {typ}" for typ, names in sorted(by_type.items()))
    init = " ".join(format_atom(a) for a in sorted(predicates))
    goals = " ".join(format_atom(a) for a in sorted(goal))
    return (
        f"(define (problem step) (:domain {DOMAIN_NAME})\n"
        f"  (:objects {decl})\n  (:init {init})\n  (:goal (and {goals})))\n"
    )


@dataclass
class SolveStats:
    """What the planner did: solves, cache hits and the time each solve took (seconds)."""

    solves: int = 0
    hits: int = 0
    times: list[float] = field(default_factory=list)


class PyperplanPlanner:
    """A :class:`MotionPlanner` over the shipped domain, solved with pyperplan, cached."""

    def __init__(self, max_cache: int = 4096) -> None:
        self.max_cache = max_cache
        self.stats = SolveStats()
        self._cache: dict[tuple[frozenset[Atom], frozenset[Atom]], tuple[MotionStep, ...]] = {}

    def solve(
        self, predicates: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]
    ) -> list[MotionStep]:
        kept = relevant_objects(predicates, goal, objects)
        state = frozenset(a for a in predicates if all(x in kept for x in a[1:]))
        unknown = sorted({x for a in goal for x in a[1:] if x not in objects})
        if unknown:
            raise PlanError(f"the goal names unknown objects: {', '.join(unknown)}")
        key = (state, frozenset(goal))
        if key in self._cache:
            self.stats.hits += 1
            return list(self._cache[key])
        start = time.perf_counter()
        steps = tuple(_solve(state, frozenset(goal), kept))
        self.stats.times.append(time.perf_counter() - start)
        self.stats.solves += 1
        if len(self._cache) >= self.max_cache:
            self._cache.pop(next(iter(self._cache)))
        self._cache[key] = steps
        return list(steps)


def _solve(state: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]) -> list[MotionStep]:
    from pyperplan import grounding, search
    from pyperplan.heuristics.relaxation import hAddHeuristic
    from pyperplan.pddl.parser import Parser

    if goal <= state:
        return []
    parser = Parser(None)
    parser.probInput = problem_text(state, goal, objects)
    problem = parser.parse_problem(_domain(), read_from_file=False)
    task = grounding.ground(problem)
    task.operators = sorted(task.operators, key=lambda op: op.name)
    solution = search.greedy_best_first_search(task, hAddHeuristic(task))
    if solution is None:
        lacks = ", ".join(format_atom(a) for a in sorted(goal - state))
        raise PlanError(f"no motion plan reaches {lacks} from the current predicates")
    steps = [MotionStep.parse(op.name) for op in solution]
    return shorten(state, goal, steps)


def shorten(state: frozenset[Atom], goal: frozenset[Atom], steps: list[MotionStep]) -> list[MotionStep]:
    """Drop every step the plan can do without (greedy, front to back)."""

    def works(candidate: list[MotionStep]) -> bool:
        s = state
        for step in candidate:
            e = effects(step)
            if not e.applicable(s):
                return False
            s = e.apply(s)
        return goal <= s

    out = list(steps)
    i = 0
    while i < len(out):
        trial = out[:i] + out[i + 1 :]
        if works(trial):
            out = trial
        else:
            i += 1
    return out
