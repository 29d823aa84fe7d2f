"""Steps the robot cannot do go to the partner: done by a scripted partner, refused cleanly."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bakebot.cli import app
from bakebot.execute.report import StepOutcome, StopReason
from bakebot.execute.run import RunOptions, cook
from bakebot.pipeline import action_plan
from bakebot.plan import ScriptedPartner

RECIPE = {
    "id": "walnut-squares",
    "title": "Walnut Squares",
    "category": "cookies",
    "source": {"note": "written for the BakeBot tests"},
    "ingredients": [
        {"id": "butter", "text": "100 g butter"},
        {"id": "sugar", "text": "50 g sugar"},
        {"id": "walnuts", "text": "40 g walnuts"},
    ],
    "instructions": ["Cream the butter and sugar.", "Chop the walnuts and add them.", "Spread in the pan."],
    "sentences": [
        {"text": "Cream the butter and sugar.", "actions": ["pour(butter)", "pour(sugar)", "mix()"]},
        {"text": "Chop the walnuts and add them.", "actions": ["human()", "pour(walnuts)"]},
        {"text": "Spread in the pan.", "actions": ["scrape()"]},
    ],
}


@pytest.fixture()
def recipe(tmp_path: Path) -> Path:
    path = tmp_path / "walnut-squares.json"
    path.write_text(json.dumps(RECIPE), encoding="utf-8")
    return path


def test_scripted_partner_does_the_unsupported_step(recipe: Path) -> None:
    partner = ScriptedPartner(["done"])
    report = cook(action_plan(recipe, gold=True), RunOptions(), partner=partner)
    assert report.finished, report.reason
    assert [s.outcome for s in report.steps].count(StepOutcome.HUMAN) == 1
    assert len(partner.requests) == 1 and "Chop the walnuts" in partner.requests[0]
    assert report.final_world["contents"]["pan"] == ["butter", "sugar", "walnuts"]


def test_a_refusing_partner_stops_the_run_cleanly(recipe: Path, tmp_path: Path) -> None:
    report = cook(action_plan(recipe, gold=True), RunOptions(), partner=ScriptedPartner(["abort"]))
    assert report.outcome is StopReason.PARTNER_REFUSED and "abort" in report.reason
    assert report.steps[-1].outcome is StepOutcome.STOPPED
    out = tmp_path / "run"
    result = CliRunner().invoke(app, ["run", str(recipe), "--gold", "--out", str(out)], input="abort\n")
    assert result.exit_code == 1, result.output
    saved = json.loads((out / "report.json").read_text())
    assert saved["outcome"] == "partner-refused" and "abort" in saved["reason"]
    assert saved["steps"][-1]["outcome"] == "stopped"
    assert saved["human_requests"][0]["answer"] == "abort"


def test_the_partner_asked_again_on_retry(recipe: Path) -> None:
    partner = ScriptedPartner(["retry", "done"])
    report = cook(action_plan(recipe, gold=True), RunOptions(), partner=partner)
    assert report.finished and len(partner.requests) == 2
