"""The contract between the executor and a robot (paper 4.4).

A driver for a real robot (ROS or other) implements :class:`Robot`; the simulated kitchen
(:mod:`bakebot.robot.sim`) is one implementation and :class:`~bakebot.robot.faults.FaultInjector`
wraps any implementation. The executor only ever talks to this interface:

* :meth:`Robot.perceive` looks at the table and returns the objects found, merged over
  several views, each with the name the ingredient-resolution mapping gives it;
* :meth:`Robot.predicates` returns the Boolean planning predicates that hold now, in the
  vocabulary of the PDDL domain (``bakebot.vocabulary``: its ``OBSERVABLE`` atoms,
  the static ones included, never the ``OUTCOMES``);
* :meth:`Robot.execute` runs one motion primitive and says how it went: done, failed with
  a reason (the world may have changed; estimate it again and replan), or a fault that
  ends the run;
* :meth:`Robot.clock` is the robot's clock in minutes since the run started;
* :meth:`Robot.assisted` tells the robot that the human partner did a step, so that it can
  account for it (a real driver waits for the partner and looks again; the simulator
  changes its world as the partner's hands would);
* :meth:`Robot.grasp_positions` chooses, from the robot's own perception, the grasp
  positions on an object that look usable (the executor picks the first it has not seen
  fail);
* :meth:`Robot.snapshot` and :meth:`Robot.restore` save and restore the robot's whole
  state for checkpoints, and :meth:`Robot.describe_world` says what it knows of the world
  for the run's report.

A driver must not print, exit or block on a human; it raises nothing for an ordinary
failure (that is an :class:`Outcome`), only :class:`~bakebot.errors.BakebotError` for a
request it cannot understand.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from bakebot.vocabulary import Atom


class Status(enum.Enum):
    """How a motion primitive ended."""

    SUCCESS = "success"
    #: it did not reach its effects; the run goes on after the state is estimated again
    FAILURE = "failure"
    #: something happened that ends the run unless a human steps in (a spill, batter on the floor)
    FAULT = "fault"


#: causes of a failure that come from the world itself (a motion asked for in the wrong
#: state, a grasp position blocked or out of reach), not from a fault of the robot
PHYSICAL_CAUSES = frozenset({"precondition", "unknown-operator", "grasp-blocked", "out-of-reach"})


@dataclass(frozen=True, slots=True)
class Outcome:
    """The result of one motion primitive: its status, why, and the minutes it took."""

    status: Status
    minutes: float = 0.0
    reason: str = ""
    #: the name of the injected fault or the physical cause (``grasp-blocked``), if any
    cause: str | None = None

    @property
    def ok(self) -> bool:
        return self.status is Status.SUCCESS

    @property
    def is_fault(self) -> bool:
        """A fault of the robot (minor or serious), not a failure the world explains."""
        return not self.ok and self.cause not in PHYSICAL_CAUSES


@dataclass(frozen=True, slots=True)
class Detection:
    """One point-cloud cluster seen from one view: its centre and radius on the table, in metres."""

    view: int
    x: float
    y: float
    radius: float


@dataclass(frozen=True, slots=True)
class DetectedObject:
    """An object on the table after merging the views, with the name the mapping gives it."""

    name: str
    x: float
    y: float
    radius: float
    detections: int


@runtime_checkable
class Robot(Protocol):
    """What the executor needs from a robot. See the module docstring for the contract."""

    def perceive(self) -> tuple[DetectedObject, ...]:
        """The objects on the table now (noisy), merged over several views and named."""
        ...

    def predicates(self) -> frozenset[Atom]:
        """The Boolean planning predicates true now, e.g. ``("on-table", "bowl-butter")``."""
        ...

    def execute(self, operator: str, args: tuple[str, ...], params: Mapping[str, Any] | None = None) -> Outcome:
        """Run one motion primitive (a ground operator of the domain) with its parameters.

        ``params`` carries what the symbolic plan leaves open: ``grasp`` (the o'clock
        position, ``"6"``, of a ``grasp-rim``; an ingredient bowl's grasp position is an
        argument), ``temperature`` (degrees Fahrenheit, for ``set-oven``) and ``minutes``
        (for ``bake-pan`` and ``wait``). A motion the robot cannot run at all (an unknown
        operator, a wrong number of arguments, an object it does not know) is a failure
        with the cause ``unknown-operator``, not an exception.
        """
        ...

    def clock(self) -> float:
        """Minutes since the start of the run."""
        ...

    def assisted(self, goal: frozenset[Atom], minutes: float) -> None:
        """The human partner made ``goal`` true, taking ``minutes``."""
        ...

    def grasp_positions(self, item: str, seen: Sequence[DetectedObject]) -> tuple[str, ...]:
        """The o'clock grasp positions (``GRASP_POSITIONS``) on ``item`` that look usable among
        the objects ``seen`` (what :meth:`perceive` returned), in the order to try them; when
        ``item`` is not among them, the position facing the robot."""
        ...

    def snapshot(self) -> dict[str, Any]:
        """The robot's whole state (world, belief, random generators) as JSON-ready data."""
        ...

    def restore(self, data: Mapping[str, Any]) -> None:
        """Put the robot back into the state of a :meth:`snapshot`."""
        ...

    def describe_world(self) -> dict[str, Any]:
        """What the robot can tell of the world now, JSON-ready (the run report's ``final_world``)."""
        ...


@runtime_checkable
class Disturbable(Protocol):
    """What a fault injector can use of the robot it wraps: things going wrong, expected times.

    A robot that is not disturbable can still be wrapped: a fault then only stops the motion.
    """

    def disturb(self, event: str, minutes: float = 0.0) -> None: ...

    def expected_minutes(self, operator: str) -> float: ...
