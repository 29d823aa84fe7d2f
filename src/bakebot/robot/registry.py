"""Robots by name, and the fault wrapper put around them: how a run gets its robot.

A run names its robot (``"sim"``, the simulated kitchen) or passes a factory, a callable
from the recipe's ingredient ids and the seed to a :class:`~bakebot.robot.interface.Robot`.
:func:`build_robot` makes it and, unless the fault profile is ``none``, wraps it in a
:class:`~bakebot.robot.faults.FaultInjector`. A new robot plugs in here: add its factory
to :data:`ROBOTS`, or pass the factory to the run.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from bakebot.errors import ConfigError
from bakebot.robot.faults import FaultInjector, load_fault_profile
from bakebot.robot.interface import Robot

#: (ingredient ids, seed) -> a robot in the kitchen of those ingredients
RobotFactory = Callable[[tuple[str, ...], int], Robot]


def _simulated(ingredients: tuple[str, ...], seed: int) -> Robot:
    from bakebot.robot.sim import SimulatedRobot

    return SimulatedRobot(ingredients, seed=seed)


ROBOTS: dict[str, RobotFactory] = {"sim": _simulated}


def robot_factory(robot: str | RobotFactory) -> RobotFactory:
    """The factory of a robot given by name or as a factory."""
    if callable(robot):
        return robot
    try:
        return ROBOTS[robot]
    except KeyError:
        raise ConfigError(f"unknown robot {robot!r}; expected one of {', '.join(ROBOTS)} or a factory") from None


def check_fault_profile(faults: str) -> None:
    """Raise :class:`ConfigError` unless ``faults`` names a fault profile (or a profile file)."""
    load_fault_profile(faults)


def build_robot(robot: str | RobotFactory, ingredients: Iterable[str], seed: int, faults: str = "none") -> Robot:
    """The robot for a run, wrapped in a fault injector unless the fault profile is ``none``."""
    built = robot_factory(robot)(tuple(ingredients), seed)
    profile = load_fault_profile(faults)
    return FaultInjector(built, profile, seed) if profile.faults else built
