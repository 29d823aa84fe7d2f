"""The one serialiser: dataclasses to JSON-ready data and back, led by the type hints."""

from __future__ import annotations

import json

import pytest

from bakebot.data import demo_recipe
from bakebot.evaluate.trials import TrialSummary
from bakebot.execute.events import Event, EventKind
from bakebot.execute.report import StepOutcome, StepRecord
from bakebot.kitchen import ActionPlan
from bakebot.pipeline import action_plan
from bakebot.robot import World
from bakebot.serialise import from_data, to_data


def roundtrip(value: object) -> object:
    return from_data(type(value), json.loads(json.dumps(to_data(value))))


def test_an_action_plan_survives_json_with_its_numbers_and_probabilities() -> None:
    plan = action_plan(demo_recipe(ext="txt"))
    data = to_data(plan)
    assert data["sentences"][0]["actions"][0] == {"kind": "pour", "arg": "butter"}
    back = roundtrip(plan)
    assert back == plan and isinstance(back, ActionPlan)
    assert any(isinstance(a.arg, int) for a in back.actions)  # bake(15), preheat(350)


def test_records_and_events_write_enums_as_their_values() -> None:
    record = StepRecord(1, "mix", "mix()", "Beat.", 0.0, 2.5, StepOutcome.HUMAN, tries=3)
    data = to_data(record)
    assert data["outcome"] == "human" and data["retries"] == 2
    assert roundtrip(record) == record
    event = Event(EventKind.STEP_END, 1, 2.5, {"outcome": "human"})
    assert to_data(event)["kind"] == "step-end" and roundtrip(event) == event
    summary = TrialSummary(3, 2, 1.0, 0.0, {"mix": 2.0}, {}, "paper", "full", 0)
    assert to_data(summary)["finished_share"] == 0.6667 and roundtrip(summary) == summary


def test_the_world_keeps_its_compact_json() -> None:
    world = World.initial(("butter", "sugar")).with_hand("left", ("bowl-butter", "6"))
    data = to_data(world)
    assert data["contents"]["bowl-butter"] == ["butter"] and data["hands"] == {"left": ["bowl-butter", "6"]}
    assert data["items"][0] == ["mixing-bowl", "mixing-bowl", -0.12, 0.42, 0.152]
    assert data["tipped"] == [] and roundtrip(world) == world


def test_unknown_keys_are_named() -> None:
    with pytest.raises(ValueError, match="unknown keys colour"):
        from_data(Event, {"kind": "plan", "step": 1, "clock": 0.0, "data": {}, "colour": "red"})
