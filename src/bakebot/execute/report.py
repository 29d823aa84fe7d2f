"""What a run leaves behind: one record per baking primitive and the report of the run.

How a primitive ended is a :class:`StepOutcome`; how the run ended is a :class:`StopReason`
(``DONE``, or why it stopped). Both are written as their values (``"done"``,
``"serious-fault"``) by :func:`~bakebot.serialise.to_data`.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any

from bakebot.serialise import to_data


class StepOutcome(enum.Enum):
    """How one baking primitive ended."""

    DONE = "done"  # the robot reached the goal
    HUMAN = "human"  # the partner did it (a user-interaction state, or a hand-over)
    STOPPED = "stopped"  # the run ended here


class StopReason(enum.Enum):
    """How a run ended: the dish done, or what stopped it."""

    DONE = "done"
    #: a serious fault (a spill, batter on the floor) and no partner to redo the step
    SERIOUS_FAULT = "serious-fault"
    #: every try of a primitive failed (minor failures, or no motion plan)
    OUT_OF_TRIES = "out-of-tries"
    #: the partner answered abort (or retry too often) to a step handed over
    PARTNER_REFUSED = "partner-refused"
    #: an interrupt or a termination signal; the run folder is resumable
    SIGNAL = "signal"


@dataclass(slots=True)
class StepRecord:
    """One baking primitive as it ran."""

    __json_properties__ = ("retries",)

    index: int
    kind: str
    action: str
    sentence: str
    start: float
    end: float = 0.0
    outcome: StepOutcome | None = None
    tries: int = 0
    replans: int = 0
    motions: int = 0
    failures: list[dict[str, Any]] = field(default_factory=list)
    reason: str = ""

    @property
    def retries(self) -> int:
        """Plans made after the first (replans and plans that could not be made)."""
        return max(0, self.tries - 1)


@dataclass(slots=True)
class RunReport:
    """The whole run: the plan, every primitive, the faults, the partner's part, the end state."""

    title: str
    seed: int
    options: dict[str, Any]
    plan: list[dict[str, Any]]
    steps: list[StepRecord]
    #: DONE, or why the run stopped
    outcome: StopReason
    reason: str
    minutes: float
    faults: list[dict[str, Any]]
    human_requests: list[dict[str, Any]]
    final_world: dict[str, Any]

    @property
    def finished(self) -> bool:
        return self.outcome is StopReason.DONE

    def to_json(self) -> dict[str, Any]:
        return dict(to_data(self))
