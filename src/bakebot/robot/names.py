"""The object names the simulated robot uses, taken from the plan's vocabulary."""

from __future__ import annotations

from bakebot.plan.vocabulary import (
    ARMS,
    MIXING_BOWL,
    OPERATORS,
    OUTCOMES,
    OVEN,
    OVEN_FRONT,
    PAN,
    POSITIONS,
    SPATULA,
    TABLE,
    bowl,
    ingredient_of,
)

MIXER = MIXING_BOWL
_POSITIONS = {"12": "p12", "3": "p3", "6": "p6", "9": "p9"}
_CLOCKS = {v: k for k, v in _POSITIONS.items()}


def position(clock: str) -> str:
    """The planning object of an o'clock grasp position."""
    return _POSITIONS[clock]


def clock_of(position_object: str) -> str:
    """The o'clock position of a grasp position object."""
    return _CLOCKS[position_object]


__all__ = [
    "ARMS",
    "MIXER",
    "MIXING_BOWL",
    "OPERATORS",
    "OUTCOMES",
    "OVEN",
    "OVEN_FRONT",
    "PAN",
    "POSITIONS",
    "SPATULA",
    "TABLE",
    "bowl",
    "clock_of",
    "ingredient_of",
    "position",
]
