"""Properties of the simulated kitchen's physics, over random motion sequences (Hypothesis)."""

from __future__ import annotations

import json
import random
from collections import Counter

from hypothesis import given, settings
from hypothesis import strategies as st

from bakebot.robot import World, load_durations
from bakebot.robot.faults import EFFECTS
from bakebot.robot.interface import Status
from bakebot.robot.world import assist, disturb, predicates, transition
from bakebot.serialise import from_data, to_data
from bakebot.vocabulary import ARMS, LOCATIONS, OBSERVABLE, OPERATORS, POSITIONS, bowl

INGREDIENTS = ("butter", "sugar", "flour")
OBJECTS = {
    "arm": list(ARMS), "pos": list(POSITIONS), "bowl": [bowl(i) for i in INGREDIENTS], "mixer": ["mixing-bowl"],
    "pan": ["pan"], "spatula": ["spatula"], "oven": ["oven"], "location": list(LOCATIONS),
}
DURATIONS = load_durations()


@st.composite
def motion(draw: st.DrawFn) -> tuple[str, tuple[str, ...], dict[str, object]]:
    operator = draw(st.sampled_from(sorted(OPERATORS)))
    args = tuple(draw(st.sampled_from(OBJECTS[t])) for t in OPERATORS[operator][0])
    params: dict[str, object] = {"grasp": draw(st.sampled_from(["12", "3", "6", "9"])), "minutes": 5,
                                 "temperature": 350}
    return operator, args, params


def everything(world: World) -> Counter[str]:
    stuff: Counter[str] = Counter(world.lost)
    for _container, inside in world.contents:
        stuff.update(inside)
    return stuff


@settings(max_examples=60, deadline=None)
@given(st.lists(motion(), max_size=40), st.integers(0, 2**16), st.lists(st.sampled_from(EFFECTS), max_size=3))
def test_physics_conserves_ingredients_and_time_only_moves_on(
    motions: list[tuple[str, tuple[str, ...], dict[str, object]]], seed: int, events: list[str]
) -> None:
    rng = random.Random(seed)
    world = World.initial(INGREDIENTS)
    for n, (operator, args, params) in enumerate(motions):
        before = world
        world, out = transition(world, operator, args, params, DURATIONS, rng)
        assert out.status in (Status.SUCCESS, Status.FAILURE)
        assert world.clock >= before.clock and out.minutes >= 0
        if not out.ok:
            assert world.contents == before.contents and world.hands == before.hands
        if events and n % 7 == 3:
            world = disturb(world, events[n % len(events)], 1.0)
        assert everything(world) == Counter(INGREDIENTS)  # nothing appears, nothing vanishes
        assert {a[0] for a in predicates(world)} <= OBSERVABLE
        assert from_data(World, json.loads(json.dumps(to_data(world)))) == world


def test_unknown_objects_and_wrong_arity_are_failures_not_crashes() -> None:
    world = World.initial(INGREDIENTS)
    rng = random.Random(0)
    for args in [("left", "bowl-walnuts", "p6", "table"), ("left",), ("third-arm", "bowl-butter", "p6", "table")]:
        _, out = transition(world, "grasp-bowl", args, {}, DURATIONS, rng)
        assert out.status is Status.FAILURE and out.cause == "unknown-operator"


def test_the_partner_brings_a_fresh_measure_after_a_spill() -> None:
    world = World.initial(INGREDIENTS)
    rng = random.Random(0)
    for operator, args in [
        ("grasp-bowl", ("left", "bowl-butter", "p3", "table")),
        ("lift-bowl", ("left", "bowl-butter", "p3")),
        ("move-upright", ("left", "bowl-butter", "p3", "mixing-bowl")),
    ]:
        world, out = transition(world, operator, args, {}, DURATIONS, rng)
        assert out.ok
    world = disturb(world, "spill")
    assert world.lost == ("butter",) and world.content("mixing-bowl") == ()
    world = assist(world, {("poured", "bowl-butter"), ("discarded", "bowl-butter"), ("arm-free", "left")}, 5.0)
    assert world.content("mixing-bowl") == ("butter",) and world.holding("left") is None
    assert ("discarded", "bowl-butter") in predicates(world)
