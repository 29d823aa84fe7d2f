"""The simulated kitchen as an immutable value, and its physics as pure functions (paper 5.1).

:class:`World` is everything the simulator knows: where each item stands on the table
grid, what every container holds, the robot's base and two arms, the spatula, the oven
(door, handle, temperature, what is inside) and the clock. :func:`transition` runs one
motion primitive on a world and returns the next world and an :class:`Outcome`; the only
randomness it uses is how long the motion takes. :func:`predicates` reads the Boolean
planning predicates off a world and the robot's latest perception. :func:`disturb` is
what the world does when something goes wrong (used by the fault injector), and
:func:`assist` what the human partner's hands do. Nothing here knows about faults.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from bakebot import vocabulary as vocab
from bakebot.robot.interface import Atom, DetectedObject, Outcome, Status
from bakebot.robot.layout import Placement, grasp_problem, grid_layout
from bakebot.serialise import AS_MAP, AS_ROWS
from bakebot.vocabulary import GRASP_POSITIONS, MIXING_BOWL, PAN

ROOM_TEMPERATURE = 70.0
#: degrees Fahrenheit per minute while the oven heats
HEATING_RATE = 25.0


@dataclass(frozen=True, slots=True)
class Durations:
    """Minutes per motion primitive: mean and spread of a normal, floored at a tenth of the mean."""

    minutes: Mapping[str, tuple[float, float]]
    default: tuple[float, float] = (1.0, 0.2)

    def sample(self, operator: str, rng: random.Random) -> float:
        mean, sd = self.minutes.get(operator, self.default)
        return round(max(0.1 * mean, rng.gauss(mean, sd)), 3)

    def mean(self, operator: str) -> float:
        return self.minutes.get(operator, self.default)[0]


@dataclass(frozen=True, slots=True)
class World:
    """The whole simulated kitchen. Tuples of pairs stand for maps so the value stays hashable
    (and are written as JSON objects by :func:`~bakebot.serialise.to_data`)."""

    items: tuple[Placement, ...] = field(metadata=AS_ROWS)
    #: container -> what it holds (ingredient ids); ingredient bowls, the mixing bowl, the pan
    contents: tuple[tuple[str, tuple[str, ...]], ...] = field(metadata=AS_MAP)
    #: ingredient bowl -> "table", "lifted", "over" or "discarded"
    bowls: tuple[tuple[str, str], ...] = field(metadata=AS_MAP)
    tipped: frozenset[str] = frozenset()
    poured: frozenset[str] = frozenset()
    base: str = vocab.TABLE
    #: arm -> (what it holds: a bowl, the mixing bowl, the spatula or the pan; the grasp position)
    hands: tuple[tuple[str, tuple[str, str]], ...] = field(default=(), metadata=AS_MAP)
    detected: bool = False
    mixer: str = "table"  # "table" or "over-pan"
    mixer_tipped: bool = False
    spatula: str = "table"  # "table", "hand" or "in-bowl"
    pan: str = "table"  # "table", "hand" or "oven"
    greased: bool = False
    door: str = "closed"
    handle_located: bool = False
    setpoint: float | None = None
    set_at: float = 0.0
    baked_minutes: float = 0.0
    #: what the robot has done that nobody can see (mixed, oven-set, baked, waited); kept, never reported
    outcomes: frozenset[str] = frozenset()
    #: ingredients lost: spilled on the table or scraped onto the floor
    lost: tuple[str, ...] = ()
    clock: float = 0.0

    @classmethod
    def initial(cls, ingredients: Sequence[str]) -> World:
        """Every ingredient in its bowl (named ``bowl-<id>``) on the grid, all else empty and home."""
        bowls = [vocab.bowl(i) for i in ingredients]
        items = grid_layout(bowls)
        contents = tuple((vocab.bowl(i), (i,)) for i in ingredients) + ((MIXING_BOWL, ()), (PAN, ()))
        return cls(items=items, contents=contents, bowls=tuple((b, "table") for b in bowls))

    # --- reading ---------------------------------------------------------------------
    def holding(self, arm: str) -> tuple[str, str] | None:
        return dict(self.hands).get(arm)

    def content(self, container: str) -> tuple[str, ...]:
        return dict(self.contents).get(container, ())

    def bowl(self, name: str) -> str:
        return dict(self.bowls)[name]

    def on_table(self) -> tuple[Placement, ...]:
        """The items standing on the table now."""
        state = dict(self.bowls)
        out = []
        for item in self.items:
            if item.kind == "ingredient-bowl" and state.get(item.name) != "table":
                continue
            if item.name == MIXING_BOWL and self.mixer != "table":
                continue
            if item.name == PAN and self.pan != "table":
                continue
            out.append(item)
        return tuple(out)

    def oven_temperature(self) -> float:
        if self.setpoint is None:
            return ROOM_TEMPERATURE
        return min(self.setpoint, ROOM_TEMPERATURE + HEATING_RATE * (self.clock - self.set_at))

    # --- writing (pure) --------------------------------------------------------------
    def with_hand(self, arm: str, held: tuple[str, str] | None) -> World:
        hands = {a: h for a, h in self.hands if a != arm}
        if held is not None:
            hands[arm] = held
        return replace(self, hands=tuple(sorted(hands.items())))

    def with_bowl(self, name: str, where: str) -> World:
        return replace(self, bowls=tuple((b, where if b == name else w) for b, w in self.bowls))

    def with_content(self, container: str, stuff: tuple[str, ...]) -> World:
        return replace(self, contents=tuple((c, stuff if c == container else s) for c, s in self.contents))


# --- predicates ---------------------------------------------------------------------------


def predicates(world: World, perceived: Iterable[DetectedObject] = ()) -> frozenset[Atom]:
    """The Boolean planning predicates that hold in ``world``.

    The outcomes (``mixed``, ``oven-set``, ``baked``, ``waited``) are never reported, as
    the vocabulary says: the batter's mixing is open loop. ``reachable`` comes from the
    robot's belief: the grasp positions that look free on the objects as last perceived
    (true positions are only used by the physics). Static facts about places
    (``is-table``, ``faces-oven``) are included.
    """
    atoms: set[Atom] = {
        ("is-table", vocab.TABLE), ("faces-oven", vocab.OVEN_FRONT, vocab.OVEN), ("base-at", world.base)
    }
    for arm in vocab.ARMS:
        held = world.holding(arm)
        if held is None:
            atoms.add(("arm-free", arm))
            continue
        what, pos = held
        if what == MIXING_BOWL:
            atoms.add(("holding-rim", arm, vocab.MIXER))
        elif what == vocab.SPATULA:
            atoms.add(("holding-spatula", arm, vocab.SPATULA))
        elif what == PAN:
            atoms.add(("holding-pan", arm, vocab.PAN))
        else:
            atoms.add(("holding", arm, what, vocab.position(pos)))
    if world.detected:
        atoms.add(("objects-detected",))
    perceived = tuple(perceived)
    placements = tuple(Placement(o.name, "", o.x, o.y, o.radius) for o in perceived)
    for obj in placements:
        if obj.name in (MIXING_BOWL, PAN):
            continue
        for pos in GRASP_POSITIONS:
            if grasp_problem(obj, pos, placements) is None:
                atoms.add(("reachable", obj.name, vocab.position(pos)))
    for bowl, where in world.bowls:
        if where == "table":
            atoms.add(("on-table", bowl))
        elif where == "lifted":
            atoms.add(("lifted", bowl))
        elif where == "over":
            atoms.add(("over-mixing-bowl", bowl, vocab.MIXER))
        elif where == "discarded":
            atoms.add(("discarded", bowl))
    atoms.update(("tipped", b) for b in world.tipped)
    atoms.update(("poured", b) for b in world.poured)
    for vessel, name in ((MIXING_BOWL, vocab.MIXER), (PAN, vocab.PAN)):
        atoms.add(("nonempty", name) if world.content(vessel) else ("empty", name))
    atoms.add(("mixing-bowl-on-table", vocab.MIXER) if world.mixer == "table" else ("over-pan", vocab.MIXER, vocab.PAN))
    if world.mixer_tipped:
        atoms.add(("mixing-bowl-tipped", vocab.MIXER))
    if world.spatula == "table":
        atoms.update({("spatula-on-table", vocab.SPATULA), ("spatula-free", vocab.SPATULA)})
    elif world.spatula == "hand":
        atoms.add(("spatula-free", vocab.SPATULA))
    else:
        atoms.add(("spatula-in", vocab.SPATULA, vocab.MIXER))
    if world.pan == "table":
        atoms.add(("pan-on-table", vocab.PAN))
    elif world.pan == "oven":
        atoms.add(("pan-in-oven", vocab.PAN, vocab.OVEN))
    if world.greased:
        atoms.add(("greased", vocab.PAN))
    atoms.add(("door-open", vocab.OVEN) if world.door == "open" else ("door-closed", vocab.OVEN))
    if world.handle_located:
        atoms.add(("handle-located", vocab.OVEN))
    if world.setpoint is not None:
        atoms.add(("oven-hot", vocab.OVEN))
    return frozenset(atoms)


# --- physics ------------------------------------------------------------------------------


def _fail(world: World, minutes: float, reason: str, cause: str) -> tuple[World, Outcome]:
    return replace(world, clock=round(world.clock + minutes, 3)), Outcome(Status.FAILURE, minutes, reason, cause)


def transition(
    world: World,
    operator: str,
    args: tuple[str, ...],
    params: Mapping[str, Any],
    durations: Durations,
    rng: random.Random,
) -> tuple[World, Outcome]:
    """Run one motion primitive on ``world``: the next world and how it went.

    A motion primitive whose physical precondition does not hold (an arm that is not free,
    a grasp position blocked by a neighbouring bowl) fails after part of its time, and
    the world stays as it was.
    """
    minutes = durations.sample(operator, rng)
    handler = _HANDLERS.get(operator)
    if handler is None:
        return _fail(world, 0.0, f"no motion primitive {operator!r} on this robot", "unknown-operator")
    problem = _malformed(world, operator, args)
    if problem:
        return _fail(world, 0.0, problem, "unknown-operator")
    result = handler(world, args, params)
    if isinstance(result, str):
        cause = "precondition"
        if "blocked by" in result:
            cause = "grasp-blocked"
        elif "out of reach" in result:
            cause = "out-of-reach"
        return _fail(world, round(minutes / 2, 3), result, cause)
    # a motion that waits (bake-pan, wait) has moved the clock on by its own minutes already
    new = replace(result, clock=round(result.clock + minutes, 3))
    return new, Outcome(Status.SUCCESS, round(new.clock - world.clock, 3))


Result = World | str


def _malformed(world: World, operator: str, args: tuple[str, ...]) -> str | None:
    """Why ``operator(args)`` is not a motion this kitchen can run (wrong arity, unknown object)."""
    types = vocab.OPERATORS[operator][0]
    if len(args) != len(types):
        return f"{operator} takes {len(types)} arguments ({', '.join(types)}), got {len(args)}"
    known = {"arm": set(vocab.ARMS), "pos": set(vocab.POSITIONS), "bowl": set(dict(world.bowls)),
             "mixer": {vocab.MIXER}, "pan": {vocab.PAN}, "spatula": {vocab.SPATULA}, "oven": {vocab.OVEN},
             "location": {vocab.TABLE, vocab.OVEN_FRONT}}
    for arg, typ in zip(args, types, strict=True):
        if arg not in known.get(typ, set()):
            return f"{operator}: {arg!r} is no {typ} of this kitchen"
    return None


def _need_free(world: World, arm: str) -> str | None:
    held = world.holding(arm)
    return None if held is None else f"the {arm} arm is holding {held[0]}"


def _at_table(world: World) -> str | None:
    return None if world.base == vocab.TABLE else f"the base is at {world.base}, not at the table"


def _at_oven(world: World) -> str | None:
    return None if world.base == vocab.OVEN_FRONT else f"the base is at {world.base}, not in front of the oven"


def _detect(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _at_table(world) or replace(world, detected=True)


def _grasp_bowl(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    arm, bowl, pos = args[0], args[1], vocab.clock_of(args[2])
    problem = _need_free(world, arm) or _at_table(world)
    if problem:
        return problem
    if world.bowl(bowl) != "table":
        return f"{bowl} is not on the table"
    item = next(p for p in world.items if p.name == bowl)
    problem = grasp_problem(item, pos, world.on_table())
    if problem:
        return problem
    return world.with_hand(arm, (bowl, pos))


def _held_bowl(world: World, arm: str, bowl: str) -> str | None:
    held = world.holding(arm)
    return None if held is not None and held[0] == bowl else f"the {arm} arm is not holding {bowl}"


def _lift_bowl(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _held_bowl(world, args[0], args[1]) or world.with_bowl(args[1], "lifted")


def _move_upright(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _held_bowl(world, args[0], args[1]) or world.with_bowl(args[1], "over")


def _pour_bowl(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    bowl = args[1]
    problem = _held_bowl(world, args[0], bowl)
    if problem:
        return problem
    if world.bowl(bowl) != "over":
        return f"{bowl} is not over the mixing bowl"
    moved = world.with_content(MIXING_BOWL, world.content(MIXING_BOWL) + world.content(bowl)).with_content(bowl, ())
    return replace(moved, tipped=world.tipped | {bowl})


def _shake_bowl(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    bowl = args[1]
    problem = _held_bowl(world, args[0], bowl)
    return problem or replace(world, tipped=world.tipped - {bowl}, poured=world.poured | {bowl})


def _discard_bowl(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    arm, bowl = args[0], args[1]
    return _held_bowl(world, arm, bowl) or world.with_bowl(bowl, "discarded").with_hand(arm, None)


def _grasp_rim(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    arm = args[0]
    problem = _need_free(world, arm) or _at_table(world)
    if problem:
        return problem
    pos = str(params.get("grasp", "6"))
    item = next(p for p in world.items if p.name == MIXING_BOWL)
    problem = grasp_problem(item, pos, world.on_table())
    return problem or world.with_hand(arm, (MIXING_BOWL, pos))


def _holds(world: World, arm: str, what: str) -> str | None:
    held = world.holding(arm)
    return None if held is not None and held[0] == what else f"the {arm} arm is not holding the {what}"


def _release_rim(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _holds(world, args[0], MIXING_BOWL) or world.with_hand(args[0], None)


def _grasp_spatula(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _need_free(world, args[0]) or _at_table(world)
    if problem:
        return problem
    if world.spatula != "table":
        return "the spatula is not on the table"
    return replace(world.with_hand(args[0], (vocab.SPATULA, "")), spatula="hand")


def _put_down_spatula(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _holds(world, args[0], vocab.SPATULA) or replace(world.with_hand(args[0], None), spatula="table")


def _plunge(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _holds(world, args[0], vocab.SPATULA) or _holds(world, args[2], MIXING_BOWL)
    return problem or replace(world, spatula="in-bowl")


def _mix(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    if world.spatula != "in-bowl":
        return "the spatula is not in the mixing bowl"
    return _holds(world, args[2], MIXING_BOWL) or replace(world, outcomes=world.outcomes | {"mixed"})


def _wipe(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _holds(world, args[0], vocab.SPATULA) or replace(world, spatula="hand")


def _lift_over_pan(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    if world.pan != "table":
        return "the pan is not on the table"
    return _holds(world, args[0], MIXING_BOWL) or replace(world, mixer="over-pan")


def _pour_batter(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _holds(world, args[0], MIXING_BOWL)
    if problem:
        return problem
    if world.mixer != "over-pan":
        return "the mixing bowl is not over the pan"
    # most of the batter falls; the rest sticks until it is scraped
    return replace(world, mixer_tipped=True)


def _scrape(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    if not world.mixer_tipped:
        return "the mixing bowl is not tipped over the pan"
    moved = world.with_content(PAN, world.content(PAN) + world.content(MIXING_BOWL)).with_content(MIXING_BOWL, ())
    return replace(moved, mixer_tipped=False)


def _lower(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _holds(world, args[0], MIXING_BOWL) or replace(world, mixer="table", mixer_tipped=False)


def _drive(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return replace(world, base=args[1], detected=False, handle_located=False)


def _locate_handle(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _at_oven(world) or replace(world, handle_located=True)


def _open_door(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _at_oven(world) or _need_free(world, args[0])
    if problem:
        return problem
    return "the oven handle has not been located" if not world.handle_located else replace(world, door="open")


def _close_door(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _at_oven(world) or _need_free(world, args[0]) or replace(world, door="closed")


def _grasp_pan(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _at_table(world) or _need_free(world, args[0])
    if problem:
        return problem
    if world.pan != "table":
        return "the pan is not on the table"
    return replace(world.with_hand(args[0], (PAN, "")), pan="hand")


def _insert_pan(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _at_oven(world) or _holds(world, args[0], PAN)
    if problem:
        return problem
    return "the oven door is closed" if world.door != "open" else replace(world.with_hand(args[0], None), pan="oven")


def _remove_pan(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _at_oven(world) or _need_free(world, args[0])
    if problem:
        return problem
    if world.door != "open" or world.pan != "oven":
        return "the pan is not in an open oven"
    return replace(world.with_hand(args[0], (PAN, "")), pan="hand")


def _place_pan(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _at_table(world) or _holds(world, args[0], PAN) or replace(world.with_hand(args[0], None), pan="table")


def _set_oven(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    problem = _at_oven(world)
    if problem:
        return problem
    temp = float(params.get("temperature") or 350)
    return replace(world, setpoint=temp, set_at=world.clock, outcomes=world.outcomes | {"oven-set"})


def _bake(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    if world.pan != "oven" or world.door != "closed":
        return "the pan is not in a closed oven"
    minutes = float(params.get("minutes") or 0)
    heat = 0.0 if world.setpoint is None else max(0.0, (world.setpoint - world.oven_temperature()) / HEATING_RATE)
    return replace(world, baked_minutes=world.baked_minutes + minutes, outcomes=world.outcomes | {"baked"},
                   clock=world.clock + heat + minutes)


def _grease(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    return _at_table(world) or _need_free(world, args[0]) or replace(world, greased=True)


def _wait(world: World, args: tuple[str, ...], params: Mapping[str, Any]) -> Result:
    minutes = float(params.get("minutes") or 0)
    return replace(world, outcomes=world.outcomes | {"waited"}, clock=world.clock + minutes)


_HANDLERS: dict[str, Any] = {
    "detect-objects": _detect,
    "grasp-bowl": _grasp_bowl,
    "lift-bowl": _lift_bowl,
    "move-upright": _move_upright,
    "pour-bowl": _pour_bowl,
    "shake-bowl": _shake_bowl,
    "discard-bowl": _discard_bowl,
    "grasp-rim": _grasp_rim,
    "release-rim": _release_rim,
    "grasp-spatula": _grasp_spatula,
    "put-down-spatula": _put_down_spatula,
    "plunge-spatula": _plunge,
    "mix-batter": _mix,
    "wipe-spatula": _wipe,
    "lift-over-pan": _lift_over_pan,
    "pour-batter": _pour_batter,
    "scrape-bowl": _scrape,
    "lower-mixing-bowl": _lower,
    "drive": _drive,
    "locate-handle": _locate_handle,
    "open-door": _open_door,
    "close-door": _close_door,
    "grasp-pan": _grasp_pan,
    "insert-pan": _insert_pan,
    "remove-pan": _remove_pan,
    "place-pan": _place_pan,
    "set-oven": _set_oven,
    "bake-pan": _bake,
    "grease-pan": _grease,
    "wait": _wait,
}

OPERATORS = tuple(_HANDLERS)


# --- what goes wrong, and what the partner's hands do ---------------------------------------


def disturb(world: World, event: str, minutes: float = 0.0) -> World:
    """The world after ``event``: ``lose-time`` (the motion stopped; time passes), ``spill``
    (what a held ingredient bowl holds falls on the table), ``batter-off`` (the mixing
    bowl's contents land on the floor), ``drop`` (every hand lets go: bowls fall back on the
    table, the spatula on the table)."""
    world = replace(world, clock=round(world.clock + minutes, 3))
    if event == "lose-time":
        return world
    if event == "spill":
        for _arm, (what, _pos) in world.hands:
            if what in dict(world.bowls) and world.content(what):
                world = replace(world.with_content(what, ()), lost=world.lost + world.content(what))
        return world
    if event == "batter-off":
        stuff = world.content(MIXING_BOWL)
        return replace(world.with_content(MIXING_BOWL, ()), lost=world.lost + stuff, mixer_tipped=False)
    if event == "drop":
        return _neutral(world)
    raise ValueError(f"unknown disturbance {event!r}; expected lose-time, spill, batter-off or drop")


def _neutral(world: World) -> World:
    """Hands empty, held bowls back on the table, spatula on the table, mixing bowl down."""
    for _arm, (what, _pos) in world.hands:
        if what in dict(world.bowls) and world.bowl(what) in ("lifted", "over"):
            world = world.with_bowl(what, "discarded" if what in world.poured else "table")
        if what == PAN:
            world = replace(world, pan="table" if world.base == vocab.TABLE else "oven")
    return replace(world, hands=(), spatula="table", mixer="table", mixer_tipped=False, tipped=frozenset())


def assist(world: World, goal: Iterable[Atom], minutes: float) -> World:
    """The world after the human partner made ``goal`` true (bringing a fresh measure of an
    ingredient that was lost), the robot's hands set back to neutral."""
    world = _neutral(replace(world, clock=round(world.clock + minutes, 3)))
    for atom in goal:
        name = atom[0]
        if name in ("poured", "discarded") and atom[1] in dict(world.bowls):
            bowl = atom[1]
            ingredient = vocab.ingredient_of(bowl)
            if ingredient not in world.content(MIXING_BOWL):
                world = world.with_content(MIXING_BOWL, world.content(MIXING_BOWL) + (ingredient,))
            world = replace(world.with_bowl(bowl, "discarded").with_content(bowl, ()), poured=world.poured | {bowl})
        elif name == "mixed":
            world = replace(world, outcomes=world.outcomes | {"mixed"})
        elif name == "empty" and atom[1] == vocab.MIXER:
            world = world.with_content(PAN, world.content(PAN) + world.content(MIXING_BOWL)).with_content(
                MIXING_BOWL, ())
        elif name == "nonempty" and atom[1] == vocab.PAN and not world.content(PAN):
            poured = tuple(vocab.ingredient_of(b) for b, _ in world.bowls if b in world.poured)
            world = world.with_content(PAN, poured or ("batter",))
        elif name in ("oven-set", "oven-hot") and world.setpoint is None:
            world = replace(world, setpoint=350.0, set_at=world.clock, outcomes=world.outcomes | {"oven-set"})
        elif name == "baked":
            world = replace(world, outcomes=world.outcomes | {"baked"}, pan="table")
        elif name == "pan-in-oven":
            world = replace(world, pan="oven")
        elif name == "pan-on-table":
            world = replace(world, pan="table")
        elif name == "greased":
            world = replace(world, greased=True)
        elif name == "waited":
            world = replace(world, outcomes=world.outcomes | {"waited"})
        elif name == "door-closed":
            world = replace(world, door="closed")
        elif name == "door-open":
            world = replace(world, door="open")
        elif name == "base-at":
            world = replace(world, base=atom[1])
    return world


__all__ = ["Durations", "World", "assist", "disturb", "predicates", "transition"]
