"""What the executor tells the outside world while it runs, and the observers that listen.

The executor keeps no display and prints nothing: every change is an :class:`Event` handed
to each attached :class:`Observer` (a log, a progress bar, a pacer for live demos). The
executor's own log is the list of these events, saved in checkpoints and reports; two
runs with one seed give identical logs.
"""

from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any


class EventKind(enum.Enum):
    """What an event says happened."""

    RUN_START = "run-start"
    STEP_START = "step-start"
    #: motion primitives planned
    PLAN = "plan"
    #: one motion primitive ran
    MOTION = "motion"
    REPLAN = "replan"
    #: the partner was asked
    HUMAN = "human"
    STEP_END = "step-end"
    CHECKPOINT = "checkpoint"
    RUN_END = "run-end"


@dataclass(frozen=True, slots=True)
class Event:
    """One thing that happened: its kind, the baking primitive it belongs to, the simulated clock."""

    kind: EventKind
    step: int | None
    clock: float
    data: dict[str, Any] = field(default_factory=dict)


class Observer:
    """Receives every event. Subclass and override :meth:`notify`; it must not change the run."""

    def notify(self, event: Event) -> None:  # pragma: no cover - the default listens to nothing
        return None


class EventLog(Observer):
    """Keeps every event in a list (for tests and tools)."""

    def __init__(self) -> None:
        self.events: list[Event] = []

    def notify(self, event: Event) -> None:
        self.events.append(event)


class Callback(Observer):
    """Calls a function with each event."""

    def __init__(self, fn: Callable[[Event], object]) -> None:
        self.fn = fn

    def notify(self, event: Event) -> None:
        self.fn(event)
