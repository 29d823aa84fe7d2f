"""Every dev recipe, from its gold actions, under both profiles: a plan that validates and whose
motion plans are found, simulated symbolically from step to step."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.pipeline import gold_action_plan
from bakebot.plan import PyperplanPlanner, assemble
from bakebot.plan.motions import plan_motions
from bakebot.vocabulary import observable

#: predicates of the robot's own bookkeeping that baking-level effects do not track
_BOOKKEEPING = {"objects-detected", "handle-located"}


def _dev_files(corpus_root: Path) -> list[Path]:
    dev = corpus_root / "bakebot" / "dev"
    if not dev.is_dir():
        pytest.skip(f"no dev split at {dev}")
    files = sorted(dev.glob("*.json"))
    assert files, f"{dev} holds no recipe files"
    return files


def test_every_dev_recipe_plans_with_both_profiles(corpus_root: Path) -> None:
    planner = PyperplanPlanner()
    files = _dev_files(corpus_root)
    for path in files:
        ap = gold_action_plan(path)
        for profile in ("paper", "extended"):
            plan = assemble(ap, profile).validate()
            planned = plan_motions(plan, planner)
            assert len(planned) == len(plan.steps)
            symbolic = plan.initial_predicates()
            for p in planned:
                assert p.step.goal <= p.after, f"{path.name} {profile}: step {p.step.index} misses its goal"
                symbolic = p.step.after(symbolic)
                want = {a for a in observable(symbolic) if a[0] not in _BOOKKEEPING}
                got = {a for a in observable(p.after) if a[0] not in _BOOKKEEPING}
                assert got == want, f"{path.name} {profile} step {p.step.index}: {sorted(got ^ want)}"
                if not p.step.is_human:
                    assert p.motions or p.step.kind == "grease", f"{path.name}: step {p.step.index} has no motion"
    # the same problems recur (mix, scrape, bake under both profiles): the cache answers them
    assert planner.stats.hits > planner.stats.solves


def test_profiles_differ_only_in_grease_and_wait(corpus_root: Path) -> None:
    for path in _dev_files(corpus_root):
        ap = gold_action_plan(path)
        paper, extended = assemble(ap, "paper"), assemble(ap, "extended")
        assert len(paper) == len(extended) == len(ap.actions)
        for a, b in zip(paper.steps, extended.steps, strict=True):
            if a.kind != b.kind:
                assert a.kind == "ask-human" and b.kind in ("grease", "wait"), (path.name, a.index)
            if a.action is not None and a.action.name == "human":
                assert a.is_human and b.is_human
