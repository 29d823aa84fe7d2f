"""Golden file: the paper's Afghan Biscuits (Figure 4) planned from its gold actions.

The motion plans follow paper 4.4: each pour is grasp, lift, move, pour, shake, discard
(the first one detects the objects first); mix holds the rim and works the spatula;
scrape lifts the bowl over the pan, pours and scrapes; bake drives to the oven, opens
it, fetches the pan, inserts it, closes, bakes and takes the pan out. The expected text
is kept in this module; regenerate it with ``bakebot plan`` when the domain changes on
purpose.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from bakebot.evaluate.planner_bench import demo_action_plan
from bakebot.plan import assemble
from bakebot.plan.motions import plan_motions

GOLDEN = """\
pour(butter)
  (detect-objects table)
  (grasp-bowl left bowl-butter p12 table)
  (lift-bowl left bowl-butter p12)
  (move-upright left bowl-butter p12 mixing-bowl)
  (pour-bowl left bowl-butter p12 mixing-bowl)
  (shake-bowl left bowl-butter p12)
  (discard-bowl left bowl-butter p12 mixing-bowl)
mix()
  (grasp-rim left mixing-bowl)
  (grasp-spatula right spatula)
  (plunge-spatula right spatula left mixing-bowl)
  (mix-batter right spatula left mixing-bowl)
  (wipe-spatula right spatula mixing-bowl)
  (put-down-spatula right spatula)
  (release-rim left mixing-bowl)
pour(sugar)
  (grasp-bowl left bowl-sugar p12 table)
  (lift-bowl left bowl-sugar p12)
  (move-upright left bowl-sugar p12 mixing-bowl)
  (pour-bowl left bowl-sugar p12 mixing-bowl)
  (shake-bowl left bowl-sugar p12)
  (discard-bowl left bowl-sugar p12 mixing-bowl)
mix()
  (grasp-rim left mixing-bowl)
  (grasp-spatula right spatula)
  (plunge-spatula right spatula left mixing-bowl)
  (mix-batter right spatula left mixing-bowl)
  (wipe-spatula right spatula mixing-bowl)
  (put-down-spatula right spatula)
  (release-rim left mixing-bowl)
pour(flour)
  (grasp-bowl left bowl-flour p12 table)
  (lift-bowl left bowl-flour p12)
  (move-upright left bowl-flour p12 mixing-bowl)
  (pour-bowl left bowl-flour p12 mixing-bowl)
  (shake-bowl left bowl-flour p12)
  (discard-bowl left bowl-flour p12 mixing-bowl)
pour(cocoa)
  (grasp-bowl left bowl-cocoa p12 table)
  (lift-bowl left bowl-cocoa p12)
  (move-upright left bowl-cocoa p12 mixing-bowl)
  (pour-bowl left bowl-cocoa p12 mixing-bowl)
  (shake-bowl left bowl-cocoa p12)
  (discard-bowl left bowl-cocoa p12 mixing-bowl)
pour(cornflakes)
  (grasp-bowl left bowl-cornflakes p12 table)
  (lift-bowl left bowl-cornflakes p12)
  (move-upright left bowl-cornflakes p12 mixing-bowl)
  (pour-bowl left bowl-cornflakes p12 mixing-bowl)
  (shake-bowl left bowl-cornflakes p12)
  (discard-bowl left bowl-cornflakes p12 mixing-bowl)
mix()
  (grasp-rim left mixing-bowl)
  (grasp-spatula right spatula)
  (plunge-spatula right spatula left mixing-bowl)
  (mix-batter right spatula left mixing-bowl)
  (wipe-spatula right spatula mixing-bowl)
  (put-down-spatula right spatula)
  (release-rim left mixing-bowl)
scrape()
  (grasp-rim left mixing-bowl)
  (lift-over-pan left mixing-bowl pan)
  (pour-batter left mixing-bowl pan)
  (grasp-spatula right spatula)
  (plunge-spatula right spatula left mixing-bowl)
  (scrape-bowl right spatula left mixing-bowl pan)
  (wipe-spatula right spatula mixing-bowl)
  (lower-mixing-bowl left mixing-bowl pan)
  (put-down-spatula right spatula)
  (release-rim left mixing-bowl)
preheat(350)
  (drive table oven-front oven)
  (set-oven oven oven-front)
  (drive oven-front table oven)
bake(15)
  (drive table oven-front oven)
  (locate-handle oven oven-front)
  (open-door left oven oven-front)
  (drive oven-front table oven)
  (grasp-pan left pan table oven)
  (drive table oven-front oven)
  (insert-pan left pan oven oven-front)
  (close-door left oven oven-front)
  (bake-pan pan oven)
  (locate-handle oven oven-front)
  (open-door left oven oven-front)
  (remove-pan left pan oven oven-front)
  (close-door right oven oven-front)
  (drive oven-front table oven)
  (place-pan left pan table oven)
"""


def render(profile: str) -> str:
    lines = []
    for p in plan_motions(assemble(demo_action_plan(), profile)):
        lines.append(p.step.label())
        lines += [f"  {m}" for m in p.motions]
    return "\n".join(lines) + "\n"


def test_afghan_biscuits_matches_the_golden_plan() -> None:
    assert render("paper") == GOLDEN


def test_both_profiles_give_the_same_plan_for_afghan_biscuits() -> None:
    assert render("extended") == GOLDEN


def test_kinds_in_the_order_of_figure_4() -> None:
    plan = assemble(demo_action_plan(), "paper")
    assert [s.kind for s in plan.steps] == [
        "pour", "mix", "pour", "mix", "pour", "pour", "pour", "mix", "scrape", "preheat", "bake",
    ]


def test_every_pour_is_grasp_lift_move_pour_shake_discard() -> None:
    for p in plan_motions(assemble(demo_action_plan(), "paper")):
        if p.step.kind != "pour":
            continue
        ops = [m.operator for m in p.motions if m.operator != "detect-objects"]
        assert ops == ["grasp-bowl", "lift-bowl", "move-upright", "pour-bowl", "shake-bowl", "discard-bowl"]
        assert all(p.step.bowl in m.args for m in p.motions if m.operator != "detect-objects")


def test_the_plan_does_not_depend_on_the_hash_seed() -> None:
    code = (
        "from tests.test_plan_golden import render; import sys; sys.stdout.write(render('paper'))"
    )
    for seed in ("1", "2"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        out = subprocess.run(
            [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True,
            cwd=Path(__file__).resolve().parent.parent,
        )
        assert out.stdout == GOLDEN, f"PYTHONHASHSEED={seed} gives another plan"
