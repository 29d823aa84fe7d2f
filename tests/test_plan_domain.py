"""The PDDL domain, the vocabulary and the motion planner."""

from __future__ import annotations

import re

import pytest

from bakebot.errors import PlanError
from bakebot.plan import MotionStep, PyperplanPlanner, effects, initial_predicates, objects_for, simulate
from bakebot.plan.motion import domain_text, operator_names, problem_text, relevant_objects
from bakebot.plan.primitives import PRIMITIVES
from bakebot.vocabulary import OBSERVABLE, OPERATORS, OUTCOMES, PREDICATES, REST, bowl, parse_atom

IDS = ("butter", "flour")


def test_operators_and_predicates_match_the_vocabulary() -> None:
    assert set(operator_names()) == set(OPERATORS)
    declared = set(re.findall(r"^\s+\((\S+?)[\s)]", domain_text().split("(:predicates")[1].split("(:action")[0], re.M))
    assert declared == set(PREDICATES)
    for name, (types, _meaning) in OPERATORS.items():
        step = MotionStep(name, tuple(f"x{i}" for i in range(len(types))))
        assert effects(step)  # arity matches the PDDL parameters


def test_no_negative_preconditions_in_the_domain() -> None:
    for block in domain_text().split(":precondition")[1:]:
        precondition = block.split(":effect")[0]
        assert "(not" not in precondition


def test_motion_step_prints_as_pddl_and_parses_back() -> None:
    step = MotionStep("grasp-bowl", ("left", "bowl-flour", "p12", "table"))
    assert str(step) == "(grasp-bowl left bowl-flour p12 table)"
    assert MotionStep.parse(str(step)) == step
    e = effects(step)
    assert ("reachable", "bowl-flour", "p12") in e.preconditions
    assert e.add == {("holding", "left", "bowl-flour", "p12")}
    assert e.delete == {("arm-free", "left")}


def test_effects_refuses_unknown_operators_and_wrong_arity() -> None:
    with pytest.raises(PlanError, match="unknown motion primitive 'fly'"):
        effects(MotionStep("fly"))
    with pytest.raises(PlanError, match="takes 4 arguments"):
        effects(MotionStep("grasp-bowl", ("left",)))


def test_initial_predicates_are_observable_and_at_rest() -> None:
    world = initial_predicates(IDS)
    assert world >= REST
    assert {a[0] for a in world} <= OBSERVABLE
    assert not {a[0] for a in world} & OUTCOMES
    assert ("on-table", "bowl-flour") in world
    assert {a for a in world if a[0] == "reachable" and a[1] == "bowl-flour"} == {
        ("reachable", "bowl-flour", p) for p in ("p12", "p3", "p6", "p9")
    }
    assert parse_atom("(holding left bowl-flour p12)") == ("holding", "left", "bowl-flour", "p12")


def _pour_goal(ingredient: str) -> frozenset[tuple[str, ...]]:
    return PRIMITIVES["pour"].bind(bowl(ingredient)).goal


def test_a_blocked_grasp_position_makes_the_planner_use_another() -> None:
    planner = PyperplanPlanner()
    world = initial_predicates(IDS)
    first = planner.solve(world, _pour_goal("flour"), objects_for(IDS))
    grasp = next(m for m in first if m.operator == "grasp-bowl")
    assert grasp.args[2] == "p12"
    blocked = world - {("reachable", "bowl-flour", "p12")}
    second = planner.solve(blocked, _pour_goal("flour"), objects_for(IDS))
    assert next(m for m in second if m.operator == "grasp-bowl").args[2] == "p3"
    assert _pour_goal("flour") <= simulate(blocked, second)


def test_no_reachable_position_means_no_plan() -> None:
    world = frozenset(a for a in initial_predicates(IDS) if a[:2] != ("reachable", "bowl-flour"))
    with pytest.raises(PlanError, match="no motion plan reaches"):
        PyperplanPlanner().solve(world, _pour_goal("flour"), objects_for(IDS))


def test_the_cache_answers_a_repeated_problem() -> None:
    planner = PyperplanPlanner()
    world = initial_predicates(IDS)
    a = planner.solve(world, _pour_goal("butter"), objects_for(IDS))
    b = planner.solve(world, _pour_goal("butter"), objects_for(IDS))
    assert a == b and planner.stats.solves == 1 and planner.stats.hits == 1


def test_idle_bowls_are_left_out_of_the_problem() -> None:
    world = initial_predicates(("a", "b", "c"))
    kept = relevant_objects(world, _pour_goal("b"), objects_for(("a", "b", "c")))
    assert [o for o, t in kept.items() if t == "bowl"] == ["bowl-b"]
    text = problem_text(world, _pour_goal("b"), kept)
    assert "bowl-b - bowl" in text and "(:goal (and" in text


def test_recovery_from_a_held_bowl_finishes_the_pour() -> None:
    # The robot dropped out mid-pour: the left arm holds the bowl over the mixing bowl.
    world = initial_predicates(IDS) | {
        ("objects-detected",),
        ("holding", "left", "bowl-butter", "p6"),
        ("over-mixing-bowl", "bowl-butter", "mixing-bowl"),
    }
    world = world - {("arm-free", "left"), ("on-table", "bowl-butter")}
    steps = PyperplanPlanner().solve(world, _pour_goal("butter"), objects_for(IDS))
    assert [m.operator for m in steps] == ["pour-bowl", "shake-bowl", "discard-bowl"]


def test_simulate_names_the_inapplicable_step() -> None:
    with pytest.raises(PlanError, match=r"motion step 1 \(lift-bowl left bowl-flour p12\)"):
        simulate(initial_predicates(IDS), [MotionStep("lift-bowl", ("left", "bowl-flour", "p12"))])
