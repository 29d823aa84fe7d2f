"""Repeated trials of one recipe on the simulated robot (paper 5.1).

The paper ran Afghan Biscuits 27 times on the PR2: 16 runs finished, in 142 minutes on
average. :func:`trials` runs a recipe ``n`` times (run ``i`` with seed ``seed + i``, in
parallel processes), under a fault profile and a recovery policy, and sums the runs up
in a :class:`TrialSummary`. Mean and spread of the run time are over the finished runs,
as the paper's average is; the minutes per baking primitive are over every primitive
that ended, whoever did it.
"""

from __future__ import annotations

import os
import statistics
from collections import Counter, defaultdict
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from typing import Any

from bakebot.execute.report import RunReport, StepOutcome, StopReason
from bakebot.execute.run import RunOptions, baking_plan, cook
from bakebot.kitchen import ActionPlan
from bakebot.plan import AutoPartner, BakingPlan
from bakebot.robot.interface import PHYSICAL_CAUSES
from bakebot.serialise import to_data

PAPER_RUNS = 27
PAPER_FINISHED = 16
PAPER_MEAN_MINUTES = 142.0


@dataclass(frozen=True, slots=True)
class TrialSummary:
    """The figures of ``runs`` trials. ``stop_reasons`` counts the runs that stopped by
    :class:`~bakebot.execute.report.StopReason` value (``serious-fault``, ``out-of-tries``, ...)."""

    __json_properties__ = ("finished_share",)

    runs: int
    finished: int
    mean_minutes: float
    std_minutes: float
    minutes_by_primitive: dict[str, float]
    faults: dict[str, int]
    fault_profile: str
    recovery: str
    seed: int
    human_steps: int = 0
    #: failures the world explains (a grasp position blocked, a motion in the wrong state), by cause
    failures: dict[str, int] = field(default_factory=dict)
    stop_reasons: dict[str, int] = field(default_factory=dict)
    paper: dict[str, float] = field(
        default_factory=lambda: {"runs": PAPER_RUNS, "finished": PAPER_FINISHED, "mean_minutes": PAPER_MEAN_MINUTES}
    )

    @property
    def finished_share(self) -> float:
        """The share of runs that finished, to four places."""
        return round(self.finished / self.runs, 4) if self.runs else 0.0

    def to_json(self) -> dict[str, Any]:
        return dict(to_data(self))


def _one(job: tuple[ActionPlan, RunOptions, BakingPlan]) -> RunReport:
    action_plan, options, plan = job
    return cook(action_plan, options, partner=AutoPartner(), plan=plan)


def run_trials(
    action_plan: ActionPlan,
    n: int = PAPER_RUNS,
    faults: str = "paper",
    recovery: str = "paper",
    seed: int = 0,
    profile: str = "extended",
    processes: int | None = None,
) -> list[RunReport]:
    """The reports of ``n`` runs of ``action_plan``, run ``i`` seeded with ``seed + i``."""
    base = RunOptions(profile=profile, faults=faults, recovery=recovery, seed=seed)
    plan = baking_plan(action_plan, profile)
    jobs = [(action_plan, replace(base, seed=seed + i), plan) for i in range(n)]
    workers = processes if processes is not None else min(2, os.cpu_count() or 1)
    if workers <= 1 or n <= 1:
        return [_one(j) for j in jobs]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_one, jobs))


def summarise(reports: list[RunReport], faults: str, recovery: str, seed: int) -> TrialSummary:
    done = [r for r in reports if r.finished]
    minutes = [r.minutes for r in done]
    by_kind: dict[str, list[float]] = defaultdict(list)
    seen: Counter[str] = Counter()
    physical: Counter[str] = Counter()
    stops: Counter[str] = Counter()
    human = 0
    for r in reports:
        for s in r.steps:
            if s.outcome in (StepOutcome.DONE, StepOutcome.HUMAN):
                by_kind[s.kind].append(s.end - s.start)
            human += s.outcome is StepOutcome.HUMAN
            for f in s.failures:
                if f.get("cause") in PHYSICAL_CAUSES:
                    physical[str(f["cause"])] += 1
        for f in r.faults:
            seen[str(f.get("cause"))] += 1
        if r.outcome is not StopReason.DONE:
            stops[r.outcome.value] += 1
    return TrialSummary(
        runs=len(reports),
        finished=len(done),
        mean_minutes=round(statistics.fmean(minutes), 1) if minutes else 0.0,
        std_minutes=round(statistics.stdev(minutes), 1) if len(minutes) > 1 else 0.0,
        minutes_by_primitive={k: round(statistics.fmean(v), 1) for k, v in sorted(by_kind.items())},
        faults=dict(sorted(seen.items())),
        fault_profile=faults,
        recovery=recovery,
        seed=seed,
        human_steps=human,
        failures=dict(sorted(physical.items())),
        stop_reasons=dict(sorted(stops.items())),
    )


def trials(
    action_plan: ActionPlan,
    n: int = PAPER_RUNS,
    faults: str = "paper",
    recovery: str = "paper",
    seed: int = 0,
    profile: str = "extended",
    processes: int | None = None,
) -> TrialSummary:
    """Run ``action_plan`` ``n`` times and sum the runs up (the library call behind ``bakebot trials``)."""
    reports = run_trials(action_plan, n, faults, recovery, seed, profile, processes)
    return summarise(reports, faults, recovery, seed)


def compare(
    action_plan: ActionPlan,
    n: int = PAPER_RUNS,
    faults: str = "paper",
    seed: int = 0,
    profile: str = "extended",
    policies: tuple[str, ...] = ("none", "paper", "grasps", "full"),
    processes: int | None = None,
) -> dict[str, TrialSummary]:
    """The same ``n`` seeds under each recovery policy: how much each kind of recovery helps."""
    return {p: trials(action_plan, n, faults, p, seed, profile, processes) for p in policies}
