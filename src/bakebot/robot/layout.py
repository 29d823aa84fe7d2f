"""The preparation table as a grid (paper 5.1) and the reach of the two arms (paper 4.4.1).

The robot's base stands in front of the table (y = 0), facing it along +y, and drives
sideways along the table to face the item it works on, so an arm's reach is measured from
a shoulder beside the item. Items sit on grid cells
whose positions are known to the ingredient-resolution program: the mixing bowl and the
pan in the front row, the ingredient bowls in the rows behind, in the order of the
ingredient list. A bowl is grasped at one of four cardinal positions around its rim,
12, 3, 6 and 9 o'clock (12 is the far side, 6 faces the robot). A grasp position is
unusable when a neighbouring object leaves less than the gripper's clearance there, or
when it lies beyond the reach of both arms.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from bakebot.vocabulary import GRASP_POSITIONS, MIXING_BOWL, PAN

_DIRECTIONS = {"12": (0.0, 1.0), "3": (1.0, 0.0), "6": (0.0, -1.0), "9": (-1.0, 0.0)}

#: metres
CELL = 0.24
FRONT_ROW = 0.42
SHOULDER = 0.19
REACH = 1.0
FINGER = 0.03
CLEARANCE = 0.035
MIN_COLUMNS = 7


@dataclass(frozen=True, slots=True)
class Placement:
    """An item on the table: its name, kind, centre and radius (metres)."""

    name: str
    kind: str  # "ingredient-bowl", "mixing-bowl" or "pan"
    x: float
    y: float
    radius: float


def grid_layout(ingredients: Sequence[str]) -> tuple[Placement, ...]:
    """The mise en place for ``ingredients``: bowls of varying size in two rows behind the front row.

    Bowl sizes cycle through a fixed list (the paper's bowls are "of various sizes"), so a
    layout is a function of the ingredient list alone.
    """
    sizes = (0.075, 0.06, 0.09, 0.065, 0.08, 0.07)
    items = [
        Placement(MIXING_BOWL, "mixing-bowl", -CELL / 2, FRONT_ROW, 0.152),
        Placement(PAN, "pan", CELL * 1.25, FRONT_ROW, 0.11),
    ]
    columns = max(MIN_COLUMNS, math.ceil(len(ingredients) / 2))
    for n, name in enumerate(ingredients):
        row, col = divmod(n, columns)
        x = (col - (columns - 1) / 2) * CELL
        y = FRONT_ROW + CELL * (row + 1) + 0.02
        items.append(Placement(name, "ingredient-bowl", round(x, 4), round(y, 4), sizes[n % len(sizes)]))
    return tuple(items)


def grasp_point(item: Placement, position: str) -> tuple[float, float]:
    dx, dy = _DIRECTIONS[position]
    r = item.radius + FINGER
    return item.x + dx * r, item.y + dy * r


def grasp_problem(item: Placement, position: str, others: Iterable[Placement]) -> str | None:
    """Why ``position`` on ``item`` cannot be used, or ``None`` when it can."""
    gx, gy = grasp_point(item, position)
    for other in others:
        if other.name == item.name:
            continue
        gap = math.hypot(gx - other.x, gy - other.y) - other.radius
        if gap < CLEARANCE:
            return f"the {position} o'clock grasp on {item.name} is blocked by {other.name}"
    if math.hypot(SHOULDER, gy) > REACH:
        return f"the {position} o'clock grasp on {item.name} is out of reach"
    return None


def free_positions(item: Placement, others: Iterable[Placement]) -> tuple[str, ...]:
    """The grasp positions on ``item`` that look usable, in the order they are tried."""
    others = tuple(others)
    return tuple(p for p in GRASP_POSITIONS if grasp_problem(item, p, others) is None)
