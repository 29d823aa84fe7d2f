"""The predicate and object vocabulary: the contract between the planner, the executor and the robot.

A leaf module (it imports the standard library only): ``plan``, ``robot`` and ``execute``
all speak these words and none of them needs another to do so. The motion-level domain
is ``bakebot/data/pddl/domain.pddl`` (STRIPS, typed, no negative preconditions). This
module names its objects, predicates, operators and grasp positions so that the planner,
the executor and the robot speak the same words.

Ground atoms
    An :data:`Atom` is a tuple ``(predicate, *objects)``, e.g.
    ``("holding", "left", "bowl-flour", "p12")``. A world state is a
    ``frozenset[Atom]``: what is listed is true, everything else is false.

Objects
    ============  ==================================================  ==========
    type          objects                                             meaning
    ============  ==================================================  ==========
    ``arm``       ``left``, ``right``                                 the two end effectors
    ``pos``       ``p12``, ``p3``, ``p6``, ``p9``                     grasp positions on a bowl's rim (o'clock)
    ``bowl``      ``bowl-<ingredient id>``                            one ingredient bowl per ingredient line
    ``mixer``     ``mixing-bowl``                                     the mixing bowl (a ``vessel``)
    ``pan``       ``pan``                                             the baking pan / cookie sheet (a ``vessel``)
    ``spatula``   ``spatula``                                         the spatula
    ``oven``      ``oven``                                            the oven
    ``location``  ``table``, ``oven-front``                           where the base can stand
    ============  ==================================================  ==========

What the robot must report
    Before each baking primitive (and after a failure) the robot reports the atoms of
    :data:`OBSERVABLE` that hold in its world, including the static ones: ``is-table``,
    ``faces-oven`` and, from perception, ``reachable`` for every bowl and grasp
    position that is free and within reach. Dropping ``("reachable", b, p)`` makes the
    planner grasp ``b`` at another position. The :data:`OUTCOMES` (``mixed``,
    ``oven-set``, ``baked``, ``waited``) are never reported: they say "this primitive
    did its work" and hold only inside the primitive that made them true (mixing is
    open loop, the paper says: nobody can see how well mixed a batter is).

What each operator does
    See :data:`OPERATORS`; each entry is the operator's parameters and one line on the
    motion it stands for. Preconditions and effects are in the PDDL file, and
    :func:`bakebot.plan.motion.effects` returns them for a ground step.
"""

from __future__ import annotations

from collections.abc import Iterable

#: a ground atom: ``(predicate, *objects)``
Atom = tuple[str, ...]

ARMS: tuple[str, ...] = ("left", "right")
POSITIONS: tuple[str, ...] = ("p12", "p3", "p6", "p9")
MIXING_BOWL = "mixing-bowl"
PAN = "pan"
SPATULA = "spatula"
OVEN = "oven"
TABLE = "table"
OVEN_FRONT = "oven-front"
LOCATIONS: tuple[str, ...] = (TABLE, OVEN_FRONT)
#: the mixing bowl as a planning object (the ``mixer`` type)
MIXER = MIXING_BOWL

#: o'clock grasp positions on a bowl's rim, in the order they are tried: facing the robot first
GRASP_POSITIONS: tuple[str, ...] = ("6", "3", "9", "12")
_POSITION_OBJECTS = {"12": "p12", "3": "p3", "6": "p6", "9": "p9"}
_CLOCKS = {v: k for k, v in _POSITION_OBJECTS.items()}


def position(clock: str) -> str:
    """The planning object of an o'clock grasp position: ``"6"`` -> ``"p6"``."""
    return _POSITION_OBJECTS[clock]


def clock_of(position_object: str) -> str:
    """The o'clock position of a grasp position object: ``"p6"`` -> ``"6"``."""
    return _CLOCKS[position_object]


def bowl(ingredient_id: str) -> str:
    """The object name of an ingredient's bowl: ``bowl-<id>``."""
    return f"bowl-{ingredient_id}"


def ingredient_of(bowl_name: str) -> str:
    """The ingredient id of a bowl object (inverse of :func:`bowl`)."""
    if not bowl_name.startswith("bowl-"):
        raise ValueError(f"expected a bowl object named bowl-<ingredient id>, got {bowl_name!r}")
    return bowl_name[len("bowl-") :]


#: predicate -> (argument types, meaning)
PREDICATES: dict[str, tuple[tuple[str, ...], str]] = {
    "base-at": (("location",), "the robot's base stands at this location"),
    "arm-free": (("arm",), "the arm holds nothing"),
    "holding": (("arm", "bowl", "pos"), "the arm holds the ingredient bowl, grasped at this rim position"),
    "holding-rim": (("arm", "mixer"), "the arm holds the mixing bowl by its rim"),
    "holding-spatula": (("arm", "spatula"), "the arm holds the spatula"),
    "holding-pan": (("arm", "pan"), "the arm holds the pan"),
    "objects-detected": ((), "the tabletop detection is current (lost when the base moves)"),
    "is-table": (("location",), "static: this location is at the preparation table"),
    "faces-oven": (("location", "oven"), "static: from this location the robot can work the oven"),
    "reachable": (("bowl", "pos"), "perception: the bowl can be grasped at this position"),
    "on-table": (("bowl",), "the ingredient bowl stands on the table"),
    "lifted": (("bowl",), "the ingredient bowl is lifted above the table"),
    "over-mixing-bowl": (("bowl", "mixer"), "the ingredient bowl is held upright over the mixing bowl"),
    "tipped": (("bowl",), "the ingredient bowl is tipped, its contents falling out"),
    "poured": (("bowl",), "the ingredient bowl was emptied into the mixing bowl"),
    "discarded": (("bowl",), "the empty ingredient bowl was put away"),
    "empty": (("vessel",), "the mixing bowl or pan holds nothing"),
    "nonempty": (("vessel",), "the mixing bowl or pan holds something"),
    "mixing-bowl-on-table": (("mixer",), "the mixing bowl stands on the table"),
    "over-pan": (("mixer", "pan"), "the mixing bowl is held over the pan"),
    "mixing-bowl-tipped": (("mixer",), "the mixing bowl is tipped over the pan"),
    "spatula-on-table": (("spatula",), "the spatula lies on the table"),
    "spatula-free": (("spatula",), "the spatula is in no bowl"),
    "spatula-in": (("spatula", "mixer"), "the spatula is plunged into the mixing bowl"),
    "pan-on-table": (("pan",), "the pan is on the table"),
    "pan-in-oven": (("pan", "oven"), "the pan is inside the oven"),
    "greased": (("pan",), "the pan is greased or lined"),
    "door-closed": (("oven",), "the oven door is closed"),
    "door-open": (("oven",), "the oven door is open"),
    "handle-located": (("oven",), "the oven handle was located from where the base stands"),
    "oven-hot": (("oven",), "the oven was set to a temperature"),
    "mixed": (("mixer",), "outcome: the batter was mixed in this primitive"),
    "oven-set": (("oven",), "outcome: the oven was set in this primitive"),
    "baked": (("pan",), "outcome: the pan was baked in this primitive"),
    "waited": ((), "outcome: the robot waited in this primitive"),
}

#: predicates that say "the primitive did its work"; never reported by the robot
OUTCOMES: frozenset[str] = frozenset({"mixed", "oven-set", "baked", "waited"})
#: predicates the robot reports from its world
OBSERVABLE: frozenset[str] = frozenset(PREDICATES) - OUTCOMES
#: predicates no operator changes; the robot reports them (perception for ``reachable``)
STATIC: frozenset[str] = frozenset({"is-table", "faces-oven", "reachable"})

#: operator -> (parameter types, the motion it stands for)
OPERATORS: dict[str, tuple[tuple[str, ...], str]] = {
    "detect-objects": (("location",), "segment the tabletop and find every bowl, the spatula and the pan"),
    "grasp-bowl": (("arm", "bowl", "pos", "location"), "grasp an ingredient bowl at one of four rim positions"),
    "lift-bowl": (("arm", "bowl", "pos"), "lift the grasped bowl off the table"),
    "move-upright": (("arm", "bowl", "pos", "mixer"), "move the bowl over the mixing bowl, kept upright"),
    "pour-bowl": (("arm", "bowl", "pos", "mixer"), "tip the bowl into the mixing bowl"),
    "shake-bowl": (("arm", "bowl", "pos"), "shake the tipped bowl until it is empty"),
    "discard-bowl": (("arm", "bowl", "pos", "mixer"), "put the empty bowl away and free the arm"),
    "grasp-rim": (("arm", "mixer"), "grasp the mixing bowl's rim to hold it in place"),
    "release-rim": (("arm", "mixer"), "let go of the mixing bowl standing on the table"),
    "grasp-spatula": (("arm", "spatula"), "pick up the spatula"),
    "put-down-spatula": (("arm", "spatula"), "lay the spatula on the table"),
    "plunge-spatula": (("arm", "spatula", "arm", "mixer"), "compliant plunge of the spatula into the batter"),
    "mix-batter": (("arm", "spatula", "arm", "mixer"), "linear and circular mixing trajectories, open loop"),
    "wipe-spatula": (("arm", "spatula", "mixer"), "compliant wipe of the spatula on the rim, out of the bowl"),
    "lift-over-pan": (("arm", "mixer", "pan"), "lift the mixing bowl over the pan"),
    "pour-batter": (("arm", "mixer", "pan"), "tip the mixing bowl into the pan"),
    "scrape-bowl": (("arm", "spatula", "arm", "mixer", "pan"), "compliant scrape of the bowl, pressing batter down"),
    "lower-mixing-bowl": (("arm", "mixer", "pan"), "put the mixing bowl back on the table"),
    "drive": (("location", "location", "oven"), "drive the base (open loop), losing detections"),
    "locate-handle": (("oven", "location"), "find the oven handle in the point cloud and servo to it"),
    "open-door": (("arm", "oven", "location"), "grasp the handle, hybrid force/compliant pull to open"),
    "close-door": (("arm", "oven", "location"), "push the door up along a joint trajectory"),
    "grasp-pan": (("arm", "pan", "location", "oven"), "grasp the pan on the table (only for an open oven)"),
    "insert-pan": (("arm", "pan", "oven", "location"), "insert the pan along end-effector waypoints"),
    "remove-pan": (("arm", "pan", "oven", "location"), "take the pan out of the open oven"),
    "place-pan": (("arm", "pan", "location", "oven"), "put the pan down on the table, the oven closed"),
    "set-oven": (("oven", "location"), "set the oven to the recipe's temperature"),
    "bake-pan": (("pan", "oven"), "leave the pan in the closed, hot oven for the baking time"),
    "grease-pan": (("arm", "pan", "location"), "grease or line the empty pan"),
    "wait": (("location",), "wait the given minutes"),
}

#: the world between two baking primitives: base home, arms free, tools put back
REST: frozenset[Atom] = frozenset(
    {
        ("base-at", TABLE),
        ("arm-free", "left"),
        ("arm-free", "right"),
        ("spatula-on-table", SPATULA),
        ("spatula-free", SPATULA),
        ("mixing-bowl-on-table", MIXING_BOWL),
        ("pan-on-table", PAN),
        ("door-closed", OVEN),
    }
)


def fixed_objects() -> dict[str, str]:
    """Every object that is not an ingredient bowl, with its type."""
    objects = {a: "arm" for a in ARMS}
    objects.update({p: "pos" for p in POSITIONS})
    objects.update({MIXING_BOWL: "mixer", PAN: "pan", SPATULA: "spatula", OVEN: "oven"})
    objects.update({loc: "location" for loc in LOCATIONS})
    return objects


def objects_for(ingredient_ids: Iterable[str]) -> dict[str, str]:
    """The objects of a recipe's kitchen: its ingredient bowls and the fixed objects."""
    objects = {bowl(i): "bowl" for i in ingredient_ids}
    objects.update(fixed_objects())
    return objects


def initial_predicates(ingredient_ids: Iterable[str]) -> frozenset[Atom]:
    """The world before the first primitive.

    Every ingredient bowl on the table and reachable at all four positions; the mixing
    bowl and the pan empty on the table; the spatula on the table; the oven door closed
    and the oven cold; the base at the table with both arms free; nothing detected yet.
    """
    atoms: set[Atom] = set(REST)
    atoms |= {("is-table", TABLE), ("faces-oven", OVEN_FRONT, OVEN)}
    atoms |= {("empty", MIXING_BOWL), ("empty", PAN)}
    for i in ingredient_ids:
        atoms.add(("on-table", bowl(i)))
        atoms |= {("reachable", bowl(i), p) for p in POSITIONS}
    return frozenset(atoms)


def observable(predicates: Iterable[Atom]) -> frozenset[Atom]:
    """The predicates without the :data:`OUTCOMES`: what a new primitive starts from."""
    return frozenset(a for a in predicates if a[0] not in OUTCOMES)


def format_atom(atom: Atom) -> str:
    """``("holding", "left", "bowl-flour", "p12")`` -> ``(holding left bowl-flour p12)``."""
    return "(" + " ".join(atom) + ")"


def parse_atom(text: str) -> Atom:
    """``(holding left bowl-flour p12)`` -> ``("holding", "left", "bowl-flour", "p12")``."""
    inner = text.strip()
    if not (inner.startswith("(") and inner.endswith(")")):
        raise ValueError(f"expected an atom such as '(arm-free left)', got {text!r}")
    parts = tuple(inner[1:-1].split())
    if not parts:
        raise ValueError(f"expected an atom such as '(arm-free left)', got {text!r}")
    return parts
