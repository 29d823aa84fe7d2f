"""Asking when unsure: the questions, the partners' answers, and the plan they leave."""

from __future__ import annotations

import io
import math
import os
from pathlib import Path

import pytest

from bakebot.data import demo_recipe
from bakebot.errors import ConfigError
from bakebot.kitchen import (
    ActionPlan,
    SentenceActions,
    bake,
    grease,
    human,
    mix,
    parse_actions,
    pour,
    preheat,
    run,
    scrape,
    wait,
)
from bakebot.language import Grounder, load_model
from bakebot.language.confirm import DO_IT_FOR_ME, TRIES, ask, confirm, least_sure, say
from bakebot.pipeline import action_plan
from bakebot.plan import AutoPartner, ScriptedPartner, TerminalPartner
from bakebot.plan import partner as partner_module

NAMES = {"chopped-pecans": "chopped pecans", "flour": "all-purpose flour"}


@pytest.fixture(scope="module")
def model() -> Grounder:
    return load_model()


@pytest.fixture(scope="module")
def afghan(model: Grounder) -> ActionPlan:
    return action_plan(demo_recipe(ext="txt"), model=model)


def test_actions_said_as_a_cook_says_them() -> None:
    assert say([pour("chopped-pecans"), mix()], NAMES) == "pour the chopped pecans into the bowl and mix"
    assert say([pour("chopped-pecans"), pour("flour")], NAMES) == \
        "pour the chopped pecans and the all-purpose flour into the bowl"
    assert say([grease(), scrape(), preheat(350), bake(25), wait(10)], NAMES) == (
        "grease the pan, scrape the batter into the pan, preheat the oven to 350°F, bake it for 25 minutes "
        "and wait 10 minutes")
    assert say([human()], NAMES) == "ask you to do this step"
    assert say([], NAMES) == "do nothing for this step"
    assert say([pour("salt"), bake(), wait(1)], NAMES) == "pour the salt into the bowl, bake it and wait 1 minute"


def _plan(ps: list[float | None]) -> ActionPlan:
    return ActionPlan("t", (("a", "1 cup a"),), tuple(SentenceActions(f"s{n}", (), p) for n, p in enumerate(ps)))


def test_least_sure_picks_the_lowest_p_and_asks_in_recipe_order() -> None:
    plan = _plan([0.9, 0.2, 0.99, 0.5, None, 0.2])
    assert least_sure(plan, 2) == [1, 5]
    assert least_sure(plan, 3) == [1, 3, 5]
    assert least_sure(plan, 0) == []
    assert least_sure(plan, None, 0.6) == [1, 3, 5]
    assert least_sure(plan, 1, 0.6) == [1]
    assert least_sure(plan, 10) == [0, 1, 2, 3, 5]  # the gold sentence (p None) never
    for bad in ({"questions": -1}, {"ask_below": 1.5}, {}):
        with pytest.raises(ConfigError):
            least_sure(plan, **bad)  # type: ignore[arg-type]


def test_the_question_names_the_step_and_offers_the_next_readings(model: Grounder, afghan: ActionPlan) -> None:
    partner = ScriptedPartner(replies=["1"])
    done = confirm(model, afghan, partner, [2])
    text = partner.questions[0]
    assert text == ('Step 3, "Add the flour and the cocoa": I will pour the plain flour and the cocoa powder into '
                    "the bowl. Right?")
    asked = done.asked[0]
    assert asked.choices[0] == "yes" and asked.choices[-1] == DO_IT_FOR_ME
    assert all(c.startswith("no: ") for c in asked.choices[1:-1]) and len(asked.choices) > 2
    assert len(set(asked.choices)) == len(asked.choices)
    assert asked.outcome == "confirmed" and done.plan == afghan


def test_yes_from_any_partner_leaves_the_plan_as_read(model: Grounder, afghan: ActionPlan) -> None:
    auto = AutoPartner()
    done = ask(model, afghan, auto, questions=3)
    assert done.plan == afghan and len(auto.questions) == 3 and done.changed == 0
    assert [a.step for a in done.asked] == [n + 1 for n in least_sure(afghan, 3)]
    assert ask(model, afghan, AutoPartner(), questions=0).asked == ()


def test_a_correction_fixes_the_sentence_and_searches_the_rest_again(model: Grounder, afghan: ActionPlan) -> None:
    partner = ScriptedPartner(replies=["2"])
    done = confirm(model, afghan, partner, [1])
    asked = done.asked[0]
    assert asked.outcome == "corrected" and asked.actions != afghan.sentences[1].actions
    plan = done.plan
    assert plan.sentences[0] == afghan.sentences[0]
    assert plan.sentences[1].actions == asked.actions
    # the rest is the joint search from the state the corrected reading leaves
    state = run(plan.initial_state(), [*plan.sentences[0].actions, *asked.actions], model.space_)
    rest = model.predict([s.text for s in plan.sentences[2:]], plan.ingredients, start=state)
    assert [s.actions for s in plan.sentences[2:]] == list(rest.steps)
    assert [s.p for s in plan.sentences[2:]] == list(rest.probs)
    plan.states(model.space_)  # the whole plan is allowed in the kitchen


@pytest.mark.parametrize("reply", ["the last number", "do it for me", "Human", DO_IT_FOR_ME])
def test_do_it_for_me_makes_the_sentence_human(model: Grounder, afghan: ActionPlan, reply: str) -> None:
    if reply == "the last number":
        reply = str(len(confirm(model, afghan, AutoPartner(), [3]).asked[0].choices))
    done = confirm(model, afghan, ScriptedPartner(replies=[reply]), [3])
    assert done.plan.sentences[3].actions == (human(),) and done.asked[0].outcome == "corrected"
    plan_states = done.plan.states(model.space_)
    assert len(plan_states) == len(done.plan.actions) + 1


def test_nonsense_or_nothing_is_asked_again_then_goes_to_human(model: Grounder, afghan: ActionPlan) -> None:
    partner = ScriptedPartner(replies=["maybe", "", "1"])
    done = confirm(model, afghan, partner, [2])
    assert done.asked[0].answers == ("maybe", "", "1") and done.asked[0].outcome == "confirmed"
    assert done.plan == afghan
    for replies in (["what", "no", "99"], [None, None, None], [], ["0", "  ", "-1"]):
        partner = ScriptedPartner(replies=replies)
        done = confirm(model, afghan, partner, [2])
        assert len(partner.questions) == TRIES
        assert done.asked[0].outcome == "unanswered"
        assert done.plan.sentences[2].actions == (human(),)


def test_an_ended_input_asks_again_and_then_hands_over(model: Grounder, afghan: ActionPlan) -> None:
    out = io.StringIO()
    partner = TerminalPartner(input=io.StringIO(""), output=out, speech=False)
    done = ask(model, afghan, partner, questions=2)
    assert [a.outcome for a in done.asked] == ["unanswered", "unanswered"]
    assert out.getvalue().count("(got no answer)") == 2 * (TRIES - 1)
    assert all(done.plan.sentences[a.step - 1].actions == (human(),) for a in done.asked)


def test_the_terminal_partner_shows_numbered_choices_and_reads_a_line(model: Grounder, afghan: ActionPlan) -> None:
    out = io.StringIO()
    partner = TerminalPartner(input=io.StringIO("perhaps\nyes\n"), output=out, speech=False)
    done = confirm(model, afghan, partner, [2])
    text = out.getvalue()
    assert 'ROBOT: Step 3, "Add the flour and the cocoa": I will pour' in text
    assert "  1. yes\n" in text and f". {DO_IT_FOR_ME}\n" in text
    assert "please answer with a number from 1 to" in text and "(got 'perhaps')" in text
    assert done.asked[0].outcome == "confirmed"


def test_the_speech_partner_speaks_the_question(
    model: Grounder, afghan: ActionPlan, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    said = tmp_path / "said.txt"
    espeak = tmp_path / "espeak-ng"
    espeak.write_text(f'#!/bin/sh\nprintf "%s\\n" "$3" >> {said}\nprintf RIFF > "$2"\n')
    os.chmod(espeak, 0o755)
    monkeypatch.setattr(partner_module, "play", lambda wav: True)
    partner = TerminalPartner(input=io.StringIO("2\n"), output=io.StringIO(), espeak=str(espeak),
                              audio_dir=tmp_path / "audio")
    done = confirm(model, afghan, partner, [2])
    spoken = said.read_text()
    assert spoken.startswith('Step 3, "Add the flour and the cocoa": I will pour')
    assert "1: yes." in spoken and f": {DO_IT_FOR_ME}." in spoken
    assert partner.spoken == [tmp_path / "audio" / "request-001.wav"]
    assert done.asked[0].outcome == "corrected"


def test_gold_plans_and_a_space_without_human_are_not_asked(model: Grounder, afghan: ActionPlan) -> None:
    gold = ActionPlan("t", afghan.ingredients, tuple(SentenceActions(s.text, s.actions) for s in afghan.sentences))
    assert least_sure(gold, 3) == []
    paper = Grounder(feature_set="paper")
    paper.weights_ = {"x": 1.0}
    from bakebot.kitchen import PAPER

    with pytest.raises(ConfigError, match="human"):
        confirm(paper, afghan, AutoPartner(), [0], space=PAPER)
    with pytest.raises(ConfigError, match="sentence numbers"):
        confirm(model, afghan, AutoPartner(), [len(afghan.sentences)])


def test_a_reading_of_human_is_said_and_confirmed(model: Grounder, afghan: ActionPlan) -> None:
    plan = ActionPlan(afghan.title, afghan.ingredients, (
        SentenceActions(afghan.sentences[0].text, (human(),), 0.3), *afghan.sentences[1:]))
    partner = ScriptedPartner(replies=["1"])
    done = confirm(model, plan, partner, [0])
    assert "I will ask you to do this step. Right?" in partner.questions[0]
    assert done.plan == plan and not math.isnan(done.asked[0].p)
    assert parse_actions(["human()"]) == done.asked[0].actions


# -- bakebot run --------------------------------------------------------------------------

def _run_plan(folder: Path) -> list[list[str]]:
    from bakebot.execute.run import read_run

    return [[str(a) for a in s.actions] for s in read_run(folder)[1].sentences]


def test_bakebot_run_asks_the_terminal_partner_and_saves_the_confirmed_plan(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from bakebot.cli import app

    recipe = str(demo_recipe(ext="txt"))
    runner = CliRunner()
    auto, none = tmp_path / "auto", tmp_path / "none"
    assert runner.invoke(app, ["run", recipe, "--partner", "auto", "--out", str(auto)]).exit_code == 0
    assert runner.invoke(app, ["run", recipe, "--partner", "auto", "--questions", "0", "--out", str(none)]).exit_code \
        == 0
    assert _run_plan(auto) == _run_plan(none)  # the auto partner confirms the reading
    asked = tmp_path / "asked"
    # the two least sure sentences (3 and 4, p 0.83 and 0.89): step 3 gets the partner's hands,
    # step 4 nonsense then yes; then cooking
    result = runner.invoke(app, ["run", recipe, "--partner", "terminal", "--questions", "2", "--out", str(asked)],
                           input="do it for me\nwhat\n1\n" + "done\n" * 20)
    assert "ROBOT: Step 3," in result.output and "please answer with a number" in result.output
    assert "ROBOT: Step 2," not in result.output
    plan = _run_plan(asked)
    assert plan[2] == ["human()"] and plan[3] == _run_plan(none)[3]
    assert result.exit_code == 0, result.output
    resumed = runner.invoke(app, ["run", "--resume", str(asked), "--partner", "auto"])
    assert "ROBOT: Step" not in resumed.output  # the saved plan: nothing is asked again
    below = tmp_path / "below"
    result = runner.invoke(app, ["run", recipe, "--partner", "terminal", "--ask-below", "0.95", "--out",
                                 str(below)], input="\n\n\n" * 3 + "done\n" * 20)
    # the two sentences below 0.95, each put TRIES times without an answer
    assert result.output.count("ROBOT: Step") == 2 * TRIES, result.output
    assert [s for s in _run_plan(below) if s == ["human()"]] == [["human()"]] * 2
