"""Repeated trials (paper 5.1): the library call, the paper's fault rates, recovery helping."""

from __future__ import annotations

import math
from collections import Counter

import pytest

from bakebot.data import demo_recipe
from bakebot.evaluate.trials import (
    PAPER_FINISHED,
    PAPER_RUNS,
    TrialSummary,
    compare,
    run_trials,
    summarise,
    trials,
)
from bakebot.execute.report import StopReason
from bakebot.kitchen import ActionPlan
from bakebot.pipeline import action_plan
from bakebot.robot import load_fault_profile


@pytest.fixture(scope="module")
def afghan() -> ActionPlan:
    return action_plan(demo_recipe(ext="json"), gold=True)


def test_paper_serious_rates_follow_from_16_of_27() -> None:
    faults = {f.name: f for f in load_fault_profile("paper").faults}
    hazard = -math.log(PAPER_FINISHED / PAPER_RUNS)
    # half the hazard to each named serious failure, spread over the recipe's 5 pours and 1 scrape
    assert faults["ingredient-spilled"].p == pytest.approx(1 - math.exp(-hazard / 2 / 5), abs=1e-4)
    assert faults["batter-on-floor"].p == pytest.approx(1 - math.exp(-hazard / 2), abs=1e-4)
    survive = (1 - faults["ingredient-spilled"].p) ** 5 * (1 - faults["batter-on-floor"].p)
    assert survive == pytest.approx(16 / 27, abs=1e-3)


def test_trials_returns_the_figures_and_is_seeded(afghan: ActionPlan) -> None:
    a = trials(afghan, n=4, faults="paper", recovery="paper", seed=11, processes=1)
    assert isinstance(a, TrialSummary) and a.runs == 4 and 0 <= a.finished <= 4
    assert set(a.minutes_by_primitive) >= {"pour", "mix", "scrape", "preheat", "bake"}
    assert 6 < a.minutes_by_primitive["pour"] < 11 and 20 < a.minutes_by_primitive["mix"] < 34
    d = a.to_json()
    assert {"runs", "finished", "mean_minutes", "std_minutes", "minutes_by_primitive", "faults"} <= set(d)
    b = trials(afghan, n=4, faults="paper", recovery="paper", seed=11, processes=2)
    assert a == b  # in parallel processes or not, one seed gives one result


def test_stopped_runs_are_counted_by_why_they_stopped(afghan: ActionPlan) -> None:
    reports = run_trials(afghan, n=8, faults="paper", recovery="paper", seed=0, processes=1)
    summary = summarise(reports, "paper", "paper", 0)
    stopped = [r for r in reports if not r.finished]
    assert stopped and sum(summary.stop_reasons.values()) == len(stopped) == summary.runs - summary.finished
    assert summary.stop_reasons == dict(Counter(r.outcome.value for r in stopped))
    assert set(summary.stop_reasons) <= {StopReason.SERIOUS_FAULT.value, StopReason.OUT_OF_TRIES.value}


def test_no_faults_every_run_finishes(afghan: ActionPlan) -> None:
    reports = run_trials(afghan, n=2, faults="none", recovery="paper", processes=1)
    assert all(r.finished for r in reports) and not any(r.faults for r in reports)


def test_recovery_raises_the_finished_share(afghan: ActionPlan) -> None:
    got = compare(afghan, n=10, faults="paper", seed=0, policies=("none", "paper", "full"), processes=2)
    assert got["none"].finished <= got["paper"].finished <= got["full"].finished
    assert got["full"].finished == 10 and got["full"].human_steps > 0
    assert got["none"].finished < got["full"].finished
