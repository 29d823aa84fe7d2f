"""What a run leaves behind: one record per baking primitive and the report of the run."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

#: outcomes of a baking primitive
DONE = "done"  # the robot reached the goal
HUMAN = "human"  # the partner did it (a user-interaction state, or a hand-over)
STOPPED = "stopped"  # the run ended here


@dataclass(slots=True)
class StepRecord:
    """One baking primitive as it ran."""

    index: int
    kind: str
    action: str
    sentence: str
    start: float
    end: float = 0.0
    outcome: str = ""
    tries: int = 0
    replans: int = 0
    motions: int = 0
    failures: list[dict[str, Any]] = field(default_factory=list)
    reason: str = ""

    @property
    def retries(self) -> int:
        """Plans made after the first (replans and plans that could not be made)."""
        return max(0, self.tries - 1)

    def to_json(self) -> dict[str, Any]:
        return {**asdict(self), "retries": self.retries}

    @classmethod
    def from_json(cls, d: dict[str, Any]) -> StepRecord:
        return cls(**{k: v for k, v in d.items() if k != "retries"})


@dataclass(slots=True)
class RunReport:
    """The whole run: the plan, every primitive, the faults, the partner's part, the end state."""

    title: str
    seed: int
    options: dict[str, Any]
    plan: list[dict[str, Any]]
    steps: list[StepRecord]
    outcome: str  # "done" or "stopped"
    reason: str
    minutes: float
    faults: list[dict[str, Any]]
    human_requests: list[dict[str, Any]]
    final_world: dict[str, Any]

    @property
    def finished(self) -> bool:
        return self.outcome == DONE

    def to_json(self) -> dict[str, Any]:
        d = {k: getattr(self, k) for k in self.__slots__}
        d["steps"] = [s.to_json() for s in self.steps]
        return d
