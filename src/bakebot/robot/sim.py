"""The simulated robot: a stateful adapter around the pure kitchen physics of :mod:`world`.

:class:`SimulatedRobot` keeps the current :class:`~bakebot.robot.world.World`, its belief
about where the objects stand (the latest perception of each), and one seeded random
generator for perception noise and motion durations. It implements
:class:`~bakebot.robot.interface.Robot` and, for the fault injector,
:class:`~bakebot.robot.interface.Disturbable`.
"""

from __future__ import annotations

import json
import random
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from bakebot.errors import ConfigError
from bakebot.robot.interface import Atom, DetectedObject, Outcome
from bakebot.robot.layout import Placement, free_positions
from bakebot.robot.perception import perceive
from bakebot.robot.rng import rng_state, set_rng_state
from bakebot.robot.world import Durations, World, assist, disturb, predicates, transition
from bakebot.serialise import from_data, to_data
from bakebot.vocabulary import GRASP_POSITIONS


def load_durations(path: str | Path | None = None) -> Durations:
    """Minutes per motion primitive from a durations file (default: the shipped one)."""
    if path is None:
        from bakebot.data import data_path

        path = data_path("profiles", "durations.json")
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        minutes = {op: (float(v["mean"]), float(v["sd"])) for op, v in data["operators"].items()}
    except (OSError, ValueError, KeyError, TypeError) as e:
        problem = f"cannot read the durations: {e}; expected {{operators: {{name: {{mean, sd}}}}}}"
        raise ConfigError(f"{path}: {problem}") from None
    return Durations(minutes)


class SimulatedRobot:
    """A robot in the simulated kitchen of ``ingredients`` (one bowl each, in list order)."""

    def __init__(self, ingredients: Sequence[str], durations: Durations | None = None, seed: int = 0) -> None:
        self.ingredients = tuple(ingredients)
        self.durations = durations if durations is not None else load_durations()
        self.world = World.initial(self.ingredients)
        self.rng = random.Random(seed)
        self._belief: dict[str, DetectedObject] = {}

    # --- Robot ---------------------------------------------------------------------------
    def perceive(self) -> tuple[DetectedObject, ...]:
        found = perceive(self.world.on_table(), self.world.items, self.rng)
        for obj in found:
            self._belief[obj.name] = obj
        return found

    def predicates(self) -> frozenset[Atom]:
        standing = {p.name for p in self.world.on_table()}
        belief = [o for name, o in self._belief.items() if name in standing]
        return predicates(self.world, belief)

    def execute(self, operator: str, args: tuple[str, ...], params: Mapping[str, Any] | None = None) -> Outcome:
        self.world, outcome = transition(self.world, operator, args, params or {}, self.durations, self.rng)
        return outcome

    def clock(self) -> float:
        return self.world.clock

    def assisted(self, goal: frozenset[Atom], minutes: float) -> None:
        self.world = assist(self.world, goal, minutes)

    def grasp_positions(self, item: str, seen: Sequence[DetectedObject]) -> tuple[str, ...]:
        placements = tuple(Placement(o.name, "", o.x, o.y, o.radius) for o in seen)
        target = next((p for p in placements if p.name == item), None)
        return free_positions(target, placements) if target is not None else GRASP_POSITIONS[:1]

    def describe_world(self) -> dict[str, Any]:
        return dict(to_data(self.world))

    # --- Disturbable -------------------------------------------------------------------
    def disturb(self, event: str, minutes: float = 0.0) -> None:
        self.world = disturb(self.world, event, minutes)

    def expected_minutes(self, operator: str) -> float:
        return self.durations.mean(operator)

    # --- checkpoints -----------------------------------------------------------------------
    def snapshot(self) -> dict[str, Any]:
        return {
            "world": to_data(self.world),
            "rng": rng_state(self.rng),
            "belief": [[o.name, o.x, o.y, o.radius, o.detections] for o in self._belief.values()],
        }

    def restore(self, data: Mapping[str, Any]) -> None:
        self.world = from_data(World, data["world"])
        set_rng_state(self.rng, data["rng"])
        self._belief = {n: DetectedObject(n, x, y, r, d) for n, x, y, r, d in data["belief"]}
