"""Plan assembly, profiles, symbolic validation and the pictures of a plan."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bakebot.errors import ConfigError, PlanError
from bakebot.evaluate.planner_bench import bench_planner, demo_action_plan
from bakebot.kitchen import ActionPlan, SentenceActions, parse_actions
from bakebot.plan import assemble, known_profiles, load_profile
from bakebot.plan.motions import plan_motions
from bakebot.plan.render import draw_png, to_dot


def kitchen(*sentences: tuple[str, list[str]], ids: tuple[str, ...] = ("butter", "flour")) -> ActionPlan:
    return ActionPlan(
        "Test", tuple((i, f"1 cup {i}") for i in ids), tuple(SentenceActions(t, parse_actions(a)) for t, a in sentences)
    )


def test_shipped_profiles() -> None:
    assert known_profiles() == ("extended", "paper")
    assert load_profile("paper").primitives == {"pour", "mix", "scrape", "preheat", "bake"}
    assert load_profile("extended").primitives == {"pour", "mix", "scrape", "preheat", "bake", "grease", "wait"}


def test_unknown_profile_lists_the_known_ones() -> None:
    with pytest.raises(ConfigError, match="unknown capability profile 'robot9'; known profiles: extended, paper"):
        load_profile("robot9")


def test_profile_file(tmp_path: Path) -> None:
    path = tmp_path / "mixer.json"
    path.write_text(json.dumps({"name": "mixer", "primitives": ["mix"]}))
    assert load_profile(path).primitives == {"mix"}
    path.write_text(json.dumps({"name": "bad", "primitives": ["fly"]}))
    with pytest.raises(ConfigError, match="unknown primitives fly"):
        load_profile(path)


def test_human_grease_and_wait_under_each_profile() -> None:
    ap = kitchen(
        ("Grease a pan.", ["grease()"]),
        ("Melt the butter.", ["pour(butter)", "human()"]),
        ("Let it rest 5 minutes.", ["wait(5)"]),
    )
    paper = assemble(ap, "paper")
    assert [s.kind for s in paper.steps] == ["ask-human", "pour", "ask-human", "ask-human"]
    assert "grease the pan" in paper.steps[0].say and "Grease a pan." in paper.steps[0].say
    assert "Melt the butter." in paper.steps[2].say
    assert "5 minutes" in paper.steps[3].say
    extended = assemble(ap, "extended")
    assert [s.kind for s in extended.steps] == ["grease", "pour", "ask-human", "wait"]
    assert [s.index for s in extended.steps] == [1, 2, 3, 4]
    assert all(s.goal for s in extended.robot_steps) and not extended.steps[2].goal
    plan_motions(extended.validate())


def test_mix_of_an_empty_bowl_is_refused_naming_the_step() -> None:
    ap = kitchen(("Add butter.", ["pour(butter)"]), ("Scrape.", ["scrape()"]), ("Mix.", ["mix()"]))
    plan = assemble(ap, "paper")
    assert plan.problem() == "step 3 mix(): the mixing bowl is empty"
    with pytest.raises(PlanError, match=r"step 3 mix\(\): the mixing bowl is empty"):
        plan.validate()
    with pytest.raises(PlanError, match="step 3"):
        plan_motions(plan)


def test_bake_with_an_empty_pan_is_refused_naming_the_step() -> None:
    ap = kitchen(("Preheat.", ["preheat(350)"]), ("Bake.", ["bake(20)"]))
    with pytest.raises(PlanError, match=r"step 2 bake\(20\): the pan is empty"):
        assemble(ap, "extended").validate()


def test_pouring_twice_and_greasing_a_full_pan_are_refused() -> None:
    twice = kitchen(("Add butter.", ["pour(butter)"]), ("And again.", ["pour(butter)"]))
    with pytest.raises(PlanError, match=r"step 2 pour\(butter\): bowl-butter is not on the table"):
        assemble(twice, "paper").validate()
    full = kitchen(("Add.", ["pour(butter)", "scrape()", "grease()"]))
    assert assemble(full, "extended").problem() == "step 3 grease(): the pan is not empty"
    assert assemble(full, "paper").problem() is None  # the human greases: nothing to check


def test_dot_draws_the_steps_in_order_with_their_motion_primitives() -> None:
    plan = assemble(demo_action_plan(), "paper")
    motions = {p.step.index: p.motions for p in plan_motions(plan)}
    dot = to_dot(plan, motions)
    assert dot.startswith('digraph "Afghan Biscuits"') and "(shake-bowl left bowl-sugar p12)" in dot
    assert dot.count("subgraph") == len(plan)
    assert '"01-pour-butter.01" [shape=box, label="(detect-objects table)"];' in dot
    edges = [line for line in dot.splitlines() if "->" in line and line.startswith("  \"")]
    first_step_edge = f'"01-pour-butter.{len(motions[1]):02d}" -> "02-mix.01"'
    assert any(first_step_edge in e for e in edges)
    assert edges[-1].endswith('-> "done";')
    plain = to_dot(plan)
    assert '"01-pour-butter" -> "02-mix";' in plain and "subgraph" not in plain


def test_png(tmp_path: Path) -> None:
    out = draw_png(assemble(demo_action_plan(), "extended"), tmp_path / "plan.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bench_planner_reports_times_per_primitive() -> None:
    result = bench_planner(repeats=2)
    table = result["per_primitive"]
    assert isinstance(table, dict)
    assert set(table) == {"pour", "mix", "scrape", "preheat", "bake"}
    assert all(row["median_ms"] > 0 for row in table.values())
    assert result["cache"] == {"solves": 9, "hits": 13}
