"""``bakebot plan`` end to end on the bundled Afghan Biscuits."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bakebot.cli import app, main
from bakebot.data import demo_recipe

RECIPE = str(demo_recipe(ext="json"))


def test_plan_lists_primitives_and_motions() -> None:
    result = CliRunner().invoke(app, ["plan", RECIPE, "--gold"])
    assert result.exit_code == 0, result.output
    assert "Afghan Biscuits (paper profile)" in result.output
    assert "(shake-bowl left bowl-cornflakes p12)" in result.output
    assert "the robot does 11 of 11 steps alone" in result.output


def test_plan_json_dot_png(tmp_path: Path) -> None:
    dot, png = tmp_path / "plan.dot", tmp_path / "plan.png"
    result = CliRunner().invoke(
        app, ["plan", RECIPE, "--gold", "--profile", "extended", "--json", "--dot", str(dot), "--png", str(png)]
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["profile"] == "extended" and data["robot_steps"] == 11 and data["human_requests"] == []
    assert data["steps"][0]["motions"][1] == "(grasp-bowl left bowl-butter p12 table)"
    assert dot.read_text().startswith("digraph")
    assert png.read_bytes()[:4] == b"\x89PNG"


def test_unknown_profile_is_one_line_and_status_2(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(["plan", RECIPE, "--profile", "robot9"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "known profiles: extended, paper" in err and err.count("\n") == 1
