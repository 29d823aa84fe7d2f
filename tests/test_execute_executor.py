"""The executor on the simulated robot, with hand-built baking steps.

The steps are built from the plan package's primitives (goals with the rest pose), not
assembled from a recipe, so these tests pin the executor's behaviour alone:
determinism, replanning, the partner, checkpoints and resuming.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import pytest

from bakebot.execute import checkpoint
from bakebot.execute.events import Callback, Event, EventKind, EventLog, Observer
from bakebot.execute.executor import Executor
from bakebot.execute.policy import FULL, PAPER, Policy
from bakebot.execute.report import StepOutcome, StopReason
from bakebot.execute.timeline import Timeline
from bakebot.kitchen import Action, Kind
from bakebot.plan import BakingPlan, BakingStep, PartnerAnswer, ScriptedPartner, load_profile
from bakebot.plan.motion import PyperplanPlanner
from bakebot.plan.primitives import PRIMITIVES
from bakebot.robot import FaultInjector, SimulatedRobot, load_fault_profile
from bakebot.robot.faults import FaultProfile, FaultSpec
from bakebot.robot.interface import Robot
from bakebot.vocabulary import Atom, bowl, objects_for

INGREDIENTS = ("butter", "sugar")
PLANNER = PyperplanPlanner()


def goal(kind: str, ingredient: str | None = None) -> frozenset[Atom]:
    return PRIMITIVES[kind].bind(bowl(ingredient) if ingredient else None).goal


class Partner:
    """Gives one answer to every request, and keeps the requests."""

    def __init__(self, answer: PartnerAnswer = PartnerAnswer.DONE) -> None:
        self.answer = answer
        self.asked: list[str] = []

    def ask(self, request: str) -> PartnerAnswer:
        self.asked.append(request)
        return self.answer


def pour(i: int, ing: str) -> BakingStep:
    return BakingStep(i, "pour", Action(Kind.POUR, ing), f"Add the {ing}.", goal("pour", ing))


def baking_plan(steps: Sequence[BakingStep], ingredients: Sequence[str] = INGREDIENTS) -> BakingPlan:
    ids = tuple(ingredients)
    return BakingPlan("test", tuple(steps), load_profile("extended"), ids, objects_for(ids))


def plan(human: bool = False) -> BakingPlan:
    steps = [
        pour(0, "butter"),
        BakingStep(1, "mix", Action(Kind.MIX), "Beat.", goal("mix")),
        pour(2, "sugar"),
        BakingStep(3, "scrape", Action(Kind.SCRAPE), "Spread.", goal("scrape")),
        BakingStep(4, "preheat", Action(Kind.PREHEAT, 350), "Heat.", goal("preheat")),
        BakingStep(5, "bake", Action(Kind.BAKE, 15), "Bake.", goal("bake")),
    ]
    if human:
        steps.insert(2, BakingStep(2, "ask-human", Action(Kind.HUMAN), "Chop the walnuts.", frozenset()))
        steps = [BakingStep(n, s.kind, s.action, s.sentence, s.goal) for n, s in enumerate(steps)]
    return baking_plan(steps)


def executor(seed: int = 0, faults: FaultProfile | None = None, policy: Policy = PAPER, partner: Any = None,
             observers: Iterable[Observer] = (), run_dir: Path | None = None, human: bool = False) -> Executor:
    robot: Robot = SimulatedRobot(INGREDIENTS, seed=seed)
    if faults is not None:
        robot = FaultInjector(robot, faults, seed)
    return Executor(plan(human), robot, PLANNER, partner or Partner(), policy,
                    observers=observers, run_dir=run_dir, seed=seed)


def test_a_clean_run_finishes_with_the_dish_baked() -> None:
    report = executor().run()
    assert report.finished and report.outcome is StopReason.DONE, report.reason
    world = report.final_world
    assert world["contents"]["pan"] == ["butter", "sugar"] and world["baked_minutes"] == 15
    assert [s.outcome for s in report.steps] == [StepOutcome.DONE] * 6
    assert report.to_json()["outcome"] == "done" and report.to_json()["steps"][0]["outcome"] == "done"


def test_one_seed_gives_identical_logs() -> None:
    paper = load_fault_profile("paper")
    a, b = EventLog(), EventLog()
    ra = executor(7, paper, FULL, observers=[a]).run()
    rb = executor(7, paper, FULL, observers=[b]).run()
    assert a.events == b.events and ra.to_json() == rb.to_json()
    assert executor(8, paper, FULL).run().to_json() != ra.to_json()


def test_minor_failures_are_replanned() -> None:
    slips = FaultProfile("t", (FaultSpec("grasp-failed", "minor", ("grasp-bowl",), 0.5),))
    reports = [executor(s, slips, PAPER).run() for s in range(6)]
    assert any(s.replans for r in reports for s in r.steps)
    assert all(r.finished or r.outcome is StopReason.OUT_OF_TRIES for r in reports)
    assert all(r.finished == ("gave up" not in r.reason) for r in reports)


def test_serious_fault_ends_a_paper_run_and_the_partner_redoes_it_under_full() -> None:
    spill = FaultProfile("t", (FaultSpec("ingredient-spilled", "serious", ("pour-bowl",), 1.0, effect="spill"),))
    stopped = executor(0, spill, PAPER).run()
    assert stopped.outcome is StopReason.SERIOUS_FAULT and stopped.faults[0]["severity"] == "serious"
    assert "serious fault" in stopped.reason and stopped.steps[-1].outcome is StepOutcome.STOPPED
    partner = Partner()
    rescued = executor(0, spill, FULL, partner=partner).run()
    assert rescued.finished and len(partner.asked) == 2
    assert rescued.final_world["contents"]["pan"] == ["butter", "sugar"]


def test_unsupported_step_goes_to_the_partner_or_stops_cleanly() -> None:
    done = executor(human=True).run()
    assert done.finished and done.steps[2].outcome is StepOutcome.HUMAN and done.human_requests[0]["answer"] == "done"
    refused = executor(human=True, partner=Partner(PartnerAnswer.ABORT)).run()
    assert refused.outcome is StopReason.PARTNER_REFUSED and "answered abort" in refused.reason
    assert len(refused.steps) == 3


def test_a_partner_who_refuses_a_handed_over_step_stops_the_run() -> None:
    spill = FaultProfile("t", (FaultSpec("ingredient-spilled", "serious", ("pour-bowl",), 1.0, effect="spill"),))
    report = executor(0, spill, FULL, partner=ScriptedPartner(["retry", "abort"])).run()
    assert report.outcome is StopReason.PARTNER_REFUSED and len(report.steps) == 1
    assert [r["answer"] for r in report.human_requests] == ["retry", "abort"]


def test_killed_midway_and_resumed_reaches_the_same_end(tmp_path: Path) -> None:
    paper = load_fault_profile("paper")
    whole = executor(3, paper, FULL, run_dir=tmp_path / "whole").run()

    def boom(event: Event) -> None:
        if event.kind is EventKind.MOTION and event.step == 3:
            raise RuntimeError("killed")

    with pytest.raises(RuntimeError):
        executor(3, paper, FULL, observers=[Callback(boom)], run_dir=tmp_path / "cut").run()
    data = checkpoint.load(tmp_path / "cut")
    assert data["position"] == 3
    resumed = executor(3, paper, FULL, run_dir=tmp_path / "cut").restore(data).run()
    assert resumed.final_world == whole.final_world
    assert resumed.to_json() == whole.to_json()


def test_checkpoint_is_written_atomically(tmp_path: Path) -> None:
    checkpoint.write_json_atomic(tmp_path / "x.json", {"a": 1})
    checkpoint.write_json_atomic(tmp_path / "x.json", {"a": 2})
    assert checkpoint.json.loads((tmp_path / "x.json").read_text()) == {"a": 2}
    assert [p.name for p in tmp_path.iterdir()] == ["x.json"]


def test_full_recovery_tries_another_grasp_position_after_a_blocked_one() -> None:
    # In the five-bowl layout the flour bowl's 6 o'clock side is just too close to the
    # mixing bowl; noisy perception sometimes shows it free.
    ingredients = ("butter", "sugar", "flour", "cocoa", "cornflakes")
    plan = baking_plan([pour(0, "flour")], ingredients)
    seen = {"paper": 0, "full": 0}
    for policy in (PAPER, FULL):
        for seed in range(12):
            log = EventLog()
            robot = SimulatedRobot(ingredients, seed=seed)
            Executor(plan, robot, PLANNER, Partner(), policy, observers=[log], seed=seed).run()
            grasps = [e.data for e in log.events if e.kind is EventKind.MOTION and e.data["operator"] == "grasp-bowl"]
            for before, after in zip(grasps, grasps[1:], strict=False):
                if before["cause"] == "grasp-blocked":
                    seen[policy.name] += 1
                    if policy is FULL:
                        assert after["args"][2] != before["args"][2]
    assert seen["full"] >= 1


def test_timeline_observer_rebuilds_the_steps_and_draws(tmp_path: Path) -> None:
    timeline = Timeline()
    report = executor(4, load_fault_profile("paper"), FULL, observers=[timeline]).run()
    rebuilt = timeline.records()
    assert [(r.index, r.start, r.end, r.outcome) for r in rebuilt] == [
        (s.index, s.start, s.end, s.outcome) for s in report.steps
    ]
    assert timeline.draw(tmp_path / "t.png").stat().st_size > 1000
