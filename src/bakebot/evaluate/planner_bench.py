"""Solve times of the motion planner, per baking primitive (for ``bakebot bench``)."""

from __future__ import annotations

import json
import statistics
from collections.abc import Iterable, Mapping, Sequence
from importlib import resources

from bakebot.kitchen import ActionPlan, SentenceActions, parse_actions
from bakebot.plan.baking import assemble
from bakebot.plan.motion import MotionStep, PyperplanPlanner
from bakebot.plan.motions import plan_motions
from bakebot.vocabulary import Atom


def demo_action_plan() -> ActionPlan:
    """The bundled Afghan Biscuits from its gold actions (read here: plan imports kitchen only)."""
    raw = resources.files("bakebot.data").joinpath("recipes/afghan-biscuits.json").read_text(encoding="utf-8")
    data = json.loads(raw)
    return ActionPlan(
        title=data["title"],
        ingredients=tuple((i["id"], i["text"]) for i in data["ingredients"]),
        sentences=tuple(SentenceActions(s["text"], parse_actions(s["actions"])) for s in data["sentences"]),
    )


_SIGNS = (("poured", "pour"), ("mixed", "mix"), ("oven-set", "preheat"), ("baked", "bake"),
          ("greased", "grease"), ("waited", "wait"), ("nonempty", "scrape"))


def kind_of_goal(goal: frozenset[Atom]) -> str:
    """Which baking primitive a goal belongs to (its own atoms tell)."""
    names = {a[0] for a in goal}
    return next((kind for sign, kind in _SIGNS if sign in names), "other")


class _Timed:
    """Wraps a planner and files each fresh solve time under the goal's primitive."""

    def __init__(self, inner: PyperplanPlanner) -> None:
        self.inner = inner
        self.times: dict[str, list[float]] = {}

    def solve(
        self, predicates: frozenset[Atom], goal: frozenset[Atom], objects: Mapping[str, str]
    ) -> list[MotionStep]:
        before = len(self.inner.stats.times)
        out = self.inner.solve(predicates, goal, objects)
        if len(self.inner.stats.times) > before:
            self.times.setdefault(kind_of_goal(goal), []).append(self.inner.stats.times[-1])
        return out


def bench_planner(
    action_plans: Iterable[ActionPlan] | None = None,
    profiles: Sequence[str] = ("paper", "extended"),
    repeats: int = 3,
) -> dict[str, object]:
    """Median and spread of solve times (ms) per baking primitive, and cache hits.

    Each repeat plans every recipe under every profile with a fresh, empty cache, so
    the times are of real solves; ``cache`` counts solves and hits of one repeat.
    Default recipe: the bundled Afghan Biscuits.
    """
    plans = list(action_plans) if action_plans is not None else [demo_action_plan()]
    per_kind: dict[str, list[float]] = {}
    solves = hits = 0
    for _ in range(max(1, repeats)):
        timed = _Timed(PyperplanPlanner())
        for ap in plans:
            for profile in profiles:
                plan_motions(assemble(ap, profile), timed)
        for kind, ts in timed.times.items():
            per_kind.setdefault(kind, []).extend(ts)
        solves, hits = timed.inner.stats.solves, timed.inner.stats.hits
    table = {}
    for kind, ts in sorted(per_kind.items()):
        ms = sorted(t * 1000 for t in ts)
        q = statistics.quantiles(ms, n=4) if len(ms) >= 2 else [ms[0], ms[0], ms[0]]
        table[kind] = {
            "solves": len(ms),
            "median_ms": round(statistics.median(ms), 3),
            "iqr_ms": round(q[2] - q[0], 3),
            "min_ms": round(ms[0], 3),
            "max_ms": round(ms[-1], 3),
        }
    return {
        "recipes": len(plans),
        "profiles": list(profiles),
        "repeats": repeats,
        "per_primitive": table,
        "cache": {"solves": solves, "hits": hits},
    }
