"""The simulated kitchen: layout and reach, perception, physics, faults, snapshots."""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from typing import Any

import pytest

from bakebot.errors import ConfigError
from bakebot.robot import FaultInjector, SimulatedRobot, Status, World, load_durations, load_fault_profile
from bakebot.robot.faults import FaultProfile, FaultSpec
from bakebot.robot.interface import DetectedObject, Detection, Disturbable, Outcome, Robot
from bakebot.robot.layout import Placement, free_positions, grasp_problem, grid_layout
from bakebot.robot.perception import merge, name_clusters, perceive
from bakebot.vocabulary import GRASP_POSITIONS, OBSERVABLE, OUTCOMES

POUR = [
    ("detect-objects", ("table",)),
    ("grasp-bowl", ("left", "bowl-butter", "p3", "table")),
    ("lift-bowl", ("left", "bowl-butter", "p3")),
    ("move-upright", ("left", "bowl-butter", "p3", "mixing-bowl")),
    ("pour-bowl", ("left", "bowl-butter", "p3", "mixing-bowl")),
    ("shake-bowl", ("left", "bowl-butter", "p3")),
    ("discard-bowl", ("left", "bowl-butter", "p3", "mixing-bowl")),
]


def test_layout_every_bowl_has_a_usable_grasp() -> None:
    for n in (1, 5, 14, 20):
        items = grid_layout([f"i{k}" for k in range(n)])
        for item in items:
            assert free_positions(item, items), item


def test_grasp_blocked_by_neighbour_and_out_of_reach() -> None:
    a = Placement("a", "ingredient-bowl", 0.0, 0.6, 0.08)
    b = Placement("b", "ingredient-bowl", 0.2, 0.6, 0.08)
    assert "blocked by b" in (grasp_problem(a, "3", [a, b]) or "")
    assert grasp_problem(a, "9", [a, b]) is None
    far = Placement("far", "ingredient-bowl", 0.0, 1.2, 0.08)
    assert "out of reach" in (grasp_problem(far, "12", [far]) or "")
    assert set(free_positions(a, [a, b])) == set(GRASP_POSITIONS) - {"3"}


def test_perception_merges_views_and_names_by_the_given_mapping() -> None:
    items = grid_layout(["butter", "sugar", "flour"])
    found = perceive(items, items, random.Random(3))
    assert [o.name for o in found] == [p.name for p in items]
    for obj, item in zip(found, items, strict=True):
        assert abs(obj.x - item.x) < 0.05 and abs(obj.y - item.y) < 0.05
        assert obj.detections >= 2


def test_merge_drops_detections_seen_in_one_view() -> None:
    dets = [Detection(0, 0.0, 0.5, 0.1), Detection(1, 0.01, 0.5, 0.1), Detection(2, 0.5, 0.9, 0.02)]
    merged = merge(dets)
    assert len(merged) == 1 and abs(merged[0].x - 0.005) < 1e-9
    known = [Placement("bowl", "ingredient-bowl", 0.0, 0.5, 0.1)]
    assert [o.name for o in name_clusters(merged, known)] == ["bowl"]


def test_simulated_robot_meets_the_contract_and_pours() -> None:
    robot = SimulatedRobot(["butter", "sugar"], seed=1)
    assert isinstance(robot, Robot)
    robot.perceive()
    assert ("reachable", "bowl-butter", "p6") in robot.predicates()
    for op, args in POUR:
        assert robot.execute(op, args).ok
    assert robot.world.content("mixing-bowl") == ("butter",)
    atoms = robot.predicates()
    assert {("poured", "bowl-butter"), ("discarded", "bowl-butter"), ("nonempty", "mixing-bowl")} <= atoms
    assert not {a for a in atoms if a[0] in OUTCOMES}
    assert {a[0] for a in atoms} <= OBSERVABLE
    assert 4 < robot.clock() < 14  # about 8 minutes (paper 5.1)


def test_physical_precondition_fails_without_changing_the_world() -> None:
    robot = SimulatedRobot(["butter"], seed=0)
    before = robot.world
    out = robot.execute("lift-bowl", ("left", "bowl-butter", "p6"))
    assert out.status is Status.FAILURE and "not holding" in out.reason
    assert robot.world.bowls == before.bowls and robot.clock() > 0


def test_same_seed_same_world() -> None:
    def go(seed: int) -> World:
        robot = SimulatedRobot(["butter", "sugar"], seed=seed)
        robot.perceive()
        for op, args in POUR:
            robot.execute(op, args)
        return robot.world

    assert go(4) == go(4)
    assert go(4).clock != go(5).clock


def test_snapshot_restore_continues_identically() -> None:
    a = SimulatedRobot(["butter"], seed=2)
    inj = FaultInjector(a, load_fault_profile("paper"), seed=2)
    for op, args in POUR[:3]:
        inj.execute(op, args)
    snap = inj.snapshot()
    rest_a = [inj.execute(op, args) for op, args in POUR[3:]]
    b = FaultInjector(SimulatedRobot(["butter"], seed=99), load_fault_profile("paper"), seed=99)
    b.restore(snap)
    rest_b = [b.execute(op, args) for op, args in POUR[3:]]
    assert rest_a == rest_b and a.world == b.robot.world  # type: ignore[attr-defined]


def test_fault_injector_minor_and_serious() -> None:
    always = FaultProfile(
        "test",
        (
            FaultSpec("slip", "minor", ("grasp-*",), 1.0, lost=0.5),
            FaultSpec("spill", "serious", ("pour-bowl",), 1.0, effect="spill"),
        ),
    )
    robot = SimulatedRobot(["butter"], seed=0)
    inj = FaultInjector(robot, always, seed=0)
    inj.execute(*POUR[0])
    out = inj.execute(*POUR[1])
    assert out.status is Status.FAILURE and out.cause == "slip" and robot.world.holding("left") is None
    robot.execute(*POUR[1])
    robot.execute(*POUR[2])
    robot.execute(*POUR[3])
    out = inj.execute(*POUR[4])
    assert out.status is Status.FAULT and robot.world.lost == ("butter",)
    assert robot.world.content("mixing-bowl") == ()


def test_the_robot_chooses_grasp_positions_from_what_it_saw() -> None:
    robot = SimulatedRobot(["butter", "sugar", "flour", "cocoa", "cornflakes"], seed=0)
    seen = robot.perceive()
    assert "mixing-bowl" in {o.name for o in seen}
    free = robot.grasp_positions("mixing-bowl", seen)
    assert free and set(free) <= set(GRASP_POSITIONS)
    assert list(free) == sorted(free, key=GRASP_POSITIONS.index)  # in the order they are tried
    assert robot.grasp_positions("mixing-bowl", ()) == ("6",)  # not seen: the side facing the robot


class _PlainRobot:
    """A robot with no simulated world to disturb: every motion succeeds in one minute."""

    def __init__(self) -> None:
        self.minutes = 0.0

    def perceive(self) -> tuple[DetectedObject, ...]:
        return ()

    def predicates(self) -> frozenset[tuple[str, ...]]:
        return frozenset()

    def execute(self, operator: str, args: tuple[str, ...], params: Mapping[str, Any] | None = None) -> Outcome:
        self.minutes += 1.0
        return Outcome(Status.SUCCESS, 1.0)

    def clock(self) -> float:
        return self.minutes

    def assisted(self, goal: frozenset[tuple[str, ...]], minutes: float) -> None:
        self.minutes += minutes

    def grasp_positions(self, item: str, seen: Sequence[DetectedObject]) -> tuple[str, ...]:
        return ("6",)

    def snapshot(self) -> dict[str, Any]:
        return {"minutes": self.minutes}

    def restore(self, data: Mapping[str, Any]) -> None:
        self.minutes = float(data["minutes"])

    def describe_world(self) -> dict[str, Any]:
        return {}


def test_the_fault_injector_wraps_any_robot() -> None:
    plain = _PlainRobot()
    assert isinstance(plain, Robot) and not isinstance(plain, Disturbable)
    always = FaultProfile("test", (FaultSpec("slip", "minor", ("grasp-*",), 1.0),))
    inj = FaultInjector(plain, always, seed=0)
    out = inj.execute("grasp-rim", ("left", "mixing-bowl"))
    assert out.status is Status.FAILURE and out.cause == "slip" and plain.minutes == 0.0  # the motion did not run
    assert inj.execute("release-rim", ("left", "mixing-bowl")).ok and plain.minutes == 1.0
    snap = inj.snapshot()
    again = FaultInjector(_PlainRobot(), always, seed=5)
    again.restore(snap)
    assert again.clock() == 1.0 and again.snapshot() == snap


def test_fault_draws_depend_only_on_the_seed() -> None:
    def causes(seed: int) -> list[str | None]:
        inj = FaultInjector(SimulatedRobot(["a"], seed=0), load_fault_profile("paper"), seed=seed)
        return [inj.execute("grasp-rim", ("left", "mixing-bowl")).cause for _ in range(200)]

    assert causes(1) == causes(1)
    assert causes(1) != causes(2)


def test_profiles_load_and_bad_ones_are_named() -> None:
    paper = load_fault_profile("paper")
    assert {f.severity for f in paper.faults} == {"minor", "serious"}
    assert load_fault_profile("none").faults == ()
    with pytest.raises(ConfigError, match="expected one of none, paper"):
        load_fault_profile("sometimes")
    durations = load_durations()
    pour = sum(durations.mean(op) for op, _ in POUR[1:])
    assert pour == pytest.approx(8.0)
