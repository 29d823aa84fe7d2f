"""The run as a library call: cook, start and resume, run.json holding the ActionPlan."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from bakebot.data import demo_recipe
from bakebot.errors import BakebotError, ConfigError
from bakebot.execute.events import Callback, Event, EventKind
from bakebot.execute.report import StopReason
from bakebot.execute.run import RunOptions, cook, read_run, resume, start
from bakebot.pipeline import action_plan
from bakebot.robot.interface import Robot
from bakebot.robot.sim import SimulatedRobot


def test_resume_cooks_the_saved_plan_even_after_the_recipe_file_changed(tmp_path: Path) -> None:
    recipe = tmp_path / "afghan.json"
    shutil.copy(demo_recipe(ext="json"), recipe)
    options = RunOptions(faults="paper", recovery="full", seed=3, recipe=str(recipe), gold=True)
    whole = cook(action_plan(recipe, gold=True), options, run_dir=tmp_path / "whole")

    def stop(event: Event) -> None:
        if event.kind is EventKind.STEP_START and event.step == 4:
            raise KeyboardInterrupt

    cut = tmp_path / "cut"
    stopped = cook(action_plan(recipe, gold=True), options, run_dir=cut, observers=[Callback(stop)])
    assert stopped.outcome is StopReason.SIGNAL and not (cut / "report.json").exists()
    # the recipe changes (a different dish, then no file at all): the saved run does not
    data = json.loads(recipe.read_text())
    data["sentences"] = data["sentences"][:2]
    recipe.write_text(json.dumps(data))
    assert len(action_plan(recipe, gold=True).actions) < len(whole.steps)
    recipe.unlink()
    saved_options, saved_plan = read_run(cut)
    assert saved_options == options and len(saved_plan.actions) == len(whole.steps)
    with resume(cut) as run:
        assert run.position == 3 and run.log
        resumed = run.cook()
    assert resumed.to_json() == whole.to_json()
    assert json.loads((cut / "report.json").read_text()) == whole.to_json()


def test_a_robot_by_factory_and_unknown_names(tmp_path: Path) -> None:
    made: list[tuple[str, ...]] = []

    def factory(ingredients: tuple[str, ...], seed: int) -> Robot:
        made.append(ingredients)
        return SimulatedRobot(ingredients, seed=seed)

    plan = action_plan(demo_recipe(ext="json"), gold=True)
    by_factory = cook(plan, RunOptions(seed=2), robot=factory)
    assert made == [plan.ingredient_ids]
    assert by_factory.to_json() == cook(plan, RunOptions(seed=2), robot="sim").to_json()
    with pytest.raises(ConfigError, match="unknown robot 'pr2'; expected one of sim"):
        cook(plan, RunOptions(), robot="pr2")


def test_a_finished_folder_is_replaced_only_with_force(tmp_path: Path) -> None:
    plan = action_plan(demo_recipe(ext="json"), gold=True)
    cook(plan, RunOptions(seed=0), run_dir=tmp_path)
    with pytest.raises(BakebotError, match="--force"):
        start(plan, RunOptions(seed=1), tmp_path)
    assert cook(plan, RunOptions(seed=1), run_dir=tmp_path, force=True).seed == 1
    assert json.loads((tmp_path / "report.json").read_text())["seed"] == 1
