"""Faults, injected by a wrapper around a robot, driven by a seed (paper 5.1).

A fault profile lists, per fault, the motion primitives it can strike (``fnmatch``
patterns over operator names), its probability per execution, whether it is ``minor``
(recovered at run time: the motion stops and the executor replans) or ``serious`` (the
run ends unless a human steps in), and what it does to the world. The shipped profiles
are in ``bakebot/data/profiles/faults/``; ``paper.json`` documents how each rate follows
from the paper's observations.

:class:`FaultInjector` wraps any :class:`~bakebot.robot.interface.Robot`. Before each
motion primitive it draws one number per fault of the profile that matches the operator
(always the same draws, whatever happens, so a seed fixes the faults); when one strikes,
the motion is not run: a robot that is :class:`~bakebot.robot.interface.Disturbable` (the
simulated one) has its world disturbed as the profile says, any other only loses the
motion, and the executor is told. Nothing inside the simulator branches on faults.

The ``paper`` profile is set from the paper's observations, not tuned to its totals.
Of its 27 runs of Afghan Biscuits 16 finished; the other 11 were ended by serious
faults, a hazard of -ln(16/27) = 0.523 per run. The paper names two serious failures,
spilling an ingredient and scraping the batter onto the floor or the table, once each,
so each gets half of that hazard, spread evenly over the baking primitives of the recipe
where it can happen: the spill over the 5 pours (0.051 per ``pour-bowl``), the lost
batter over the 1 scrape (0.230 per ``scrape-bowl``). The minor faults it names (the
fingers slipping off the oven door halfway, the inverse-kinematics planner needing a
restart) and a failed grasp come without rates in the paper; the profile's rates are
assumptions that make them common and cheap to recover from, as the paper describes.
"""

from __future__ import annotations

import fnmatch
import json
import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bakebot.errors import ConfigError
from bakebot.robot.interface import Atom, DetectedObject, Disturbable, Outcome, Robot, Status
from bakebot.robot.rng import rng_state, set_rng_state

SEVERITIES = ("minor", "serious")
EFFECTS = ("lose-time", "spill", "batter-off", "drop")


@dataclass(frozen=True, slots=True)
class FaultSpec:
    """One kind of fault: where it strikes, how often, how bad, what it does."""

    name: str
    severity: str
    operators: tuple[str, ...]
    p: float
    effect: str = "lose-time"
    #: the share of the motion's expected time spent before it went wrong
    lost: float = 0.5
    #: extra minutes to recover (e.g. restarting the inverse-kinematics planner)
    extra: float = 0.0
    description: str = ""

    def matches(self, operator: str) -> bool:
        return any(fnmatch.fnmatchcase(operator, pattern) for pattern in self.operators)


@dataclass(frozen=True, slots=True)
class FaultProfile:
    name: str
    faults: tuple[FaultSpec, ...]

    def for_operator(self, operator: str) -> tuple[FaultSpec, ...]:
        return tuple(f for f in self.faults if f.matches(operator))


FAULT_PROFILES = ("none", "paper")


def load_fault_profile(name_or_path: str | Path) -> FaultProfile:
    """A shipped profile by name (``none``, ``paper``) or a profile file by path."""
    text = str(name_or_path)
    if text in FAULT_PROFILES:
        from bakebot.data import data_path

        path = data_path("profiles", "faults", f"{text}.json")
    else:
        path = Path(text)
        if not path.is_file():
            raise ConfigError(f"unknown fault profile {text!r}; expected one of {', '.join(FAULT_PROFILES)} or a file")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        faults = tuple(_spec(f, path) for f in data["faults"])
        return FaultProfile(str(data["name"]), faults)
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise ConfigError(f"{path}: cannot read the fault profile: {e}") from None


def _spec(d: Mapping[str, Any], path: Path) -> FaultSpec:
    spec = FaultSpec(
        name=str(d["name"]),
        severity=str(d["severity"]),
        operators=tuple(d["operators"]),
        p=float(d["p"]),
        effect=str(d.get("effect", "lose-time")),
        lost=float(d.get("lost", 0.5)),
        extra=float(d.get("extra", 0.0)),
        description=str(d.get("description", "")),
    )
    if spec.severity not in SEVERITIES:
        raise ConfigError(f"{path}: fault {spec.name}: severity {spec.severity!r}; expected one of {SEVERITIES}")
    if spec.effect not in EFFECTS:
        raise ConfigError(f"{path}: fault {spec.name}: effect {spec.effect!r}; expected one of {EFFECTS}")
    if not 0.0 <= spec.p <= 1.0:
        raise ConfigError(f"{path}: fault {spec.name}: p must be in [0, 1]; got {spec.p}")
    return spec


class FaultInjector:
    """``robot`` with the faults of ``profile`` injected, drawn from a generator seeded by ``seed``."""

    def __init__(self, robot: Robot, profile: FaultProfile | str | Path, seed: int = 0) -> None:
        self.robot = robot
        self._disturbable: Disturbable | None = robot if isinstance(robot, Disturbable) else None
        self.profile = profile if isinstance(profile, FaultProfile) else load_fault_profile(profile)
        self.rng = random.Random(f"faults-{seed}")

    def perceive(self) -> tuple[DetectedObject, ...]:
        return self.robot.perceive()

    def predicates(self) -> frozenset[Atom]:
        return self.robot.predicates()

    def clock(self) -> float:
        return self.robot.clock()

    def assisted(self, goal: frozenset[Atom], minutes: float) -> None:
        self.robot.assisted(goal, minutes)

    def execute(self, operator: str, args: tuple[str, ...], params: Mapping[str, Any] | None = None) -> Outcome:
        struck = [f for f in self.profile.for_operator(operator) if self.rng.random() < f.p]
        if not struck:
            return self.robot.execute(operator, args, params)
        fault = max(struck, key=lambda f: SEVERITIES.index(f.severity))
        before = self.robot.clock()
        if self._disturbable is not None:
            minutes = round(fault.lost * self._disturbable.expected_minutes(operator) + fault.extra, 3)
            self._disturbable.disturb(fault.effect, minutes)
        status = Status.FAULT if fault.severity == "serious" else Status.FAILURE
        return Outcome(status, round(self.robot.clock() - before, 3), fault.description or fault.name, fault.name)

    def grasp_positions(self, item: str, seen: Sequence[DetectedObject]) -> tuple[str, ...]:
        return self.robot.grasp_positions(item, seen)

    def describe_world(self) -> dict[str, Any]:
        return self.robot.describe_world()

    def snapshot(self) -> dict[str, Any]:
        return {"robot": self.robot.snapshot(), "faults_rng": rng_state(self.rng)}

    def restore(self, data: Mapping[str, Any]) -> None:
        self.robot.restore(data["robot"])
        set_rng_state(self.rng, data["faults_rng"])
