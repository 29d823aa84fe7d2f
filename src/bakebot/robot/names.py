"""The object names the simulated robot uses in its predicates, from the plan's vocabulary."""

from __future__ import annotations

ARMS = ("left", "right")
TABLE = "table"
OVEN_FRONT = "oven-front"
OVEN = "oven"
MIXER = "mixing-bowl"
PAN = "pan"
SPATULA = "spatula"
_POSITIONS = {"12": "p12", "3": "p3", "6": "p6", "9": "p9"}
_CLOCKS = {v: k for k, v in _POSITIONS.items()}


def position(clock: str) -> str:
    """The planning object of an o'clock grasp position."""
    return _POSITIONS[clock]


def clock_of(position_object: str) -> str:
    """The o'clock position of a grasp position object."""
    return _CLOCKS[position_object]
