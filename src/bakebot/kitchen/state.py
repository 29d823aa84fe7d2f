"""The kitchen state-action space (paper 4.1, extended as in ANNOTATION.md).

A :class:`KitchenState` is an immutable, hashable value; :func:`actions` enumerates what
is allowed in a state and :func:`apply` returns the next state, or raises
:class:`PreconditionError` naming the broken rule. Both are pure functions.

The kitchen is *mise en place*: each ingredient line sits in its own bowl; beside them
one mixing bowl, one pan and one oven.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Iterator
from dataclasses import dataclass, field

from bakebot.errors import PreconditionError
from bakebot.kitchen.actions import LEGACY_KINDS, NUMBER_KINDS, Action, Kind

Number = int | float


@dataclass(frozen=True, slots=True)
class ActionSpace:
    """Which actions exist, and how strict the oven is.

    ``paper`` is the paper's robot (pour, mix, scrape, preheat, bake; a bake needs only a
    full pan), ``extended`` adds grease, wait and human and requires a preheated oven, as
    ANNOTATION.md says.

    ``bakebot-2012`` is the space the 2012 corpus was annotated in: the paper's actions
    plus its unsupported ones (noop, grease, frost, melt, line) as always-allowed steps
    that change nothing. Its annotators did not hold scrape and bake to the paper's
    preconditions on the bowl and the pan (fudge-crinkles scrapes twice,
    healthy-turkey-meatloaf and pan-fudge-cake bake a pan nothing was scraped into), so
    that space does not check them; ``paper-2012`` is the same looseness with only the
    paper's five actions, the space a model searches on that corpus.
    """

    name: str
    kinds: frozenset[Kind]
    bake_needs_preheat: bool
    bake_needs_pan: bool = True
    scrape_needs_bowl: bool = True
    grease_needs_empty_pan: bool = True

    def allows(self, kind: Kind) -> bool:
        return kind in self.kinds


_PAPER_KINDS = frozenset({Kind.POUR, Kind.MIX, Kind.SCRAPE, Kind.PREHEAT, Kind.BAKE})

PAPER = ActionSpace("paper", _PAPER_KINDS, bake_needs_preheat=False)
EXTENDED = ActionSpace(
    "extended", _PAPER_KINDS | {Kind.GREASE, Kind.WAIT, Kind.HUMAN}, bake_needs_preheat=True
)
_LOOSE = {"bake_needs_preheat": False, "bake_needs_pan": False, "scrape_needs_bowl": False}
LEGACY_2012 = ActionSpace(
    "bakebot-2012", _PAPER_KINDS | LEGACY_KINDS | {Kind.GREASE}, grease_needs_empty_pan=False, **_LOOSE
)
PAPER_2012 = ActionSpace("paper-2012", _PAPER_KINDS, **_LOOSE)

SPACES = {s.name: s for s in (PAPER, EXTENDED, LEGACY_2012, PAPER_2012)}


@dataclass(frozen=True, slots=True)
class KitchenState:
    """Everything the action language can change.

    ``unused`` keeps the ingredient-list order (groups pour in that order); ``bowl`` and
    ``pan`` keep the order things went in. ``oven_temp`` is ``None`` until a preheat that
    names a temperature; ``preheated`` says whether any preheat happened. ``elapsed``
    counts the minutes of ``wait`` and ``bake``; ``asked`` counts the human's steps.
    """

    unused: tuple[str, ...]
    bowl: tuple[str, ...] = ()
    mixed: bool = False
    pan: tuple[str, ...] = ()
    greased: bool = False
    baked: bool = False
    oven: tuple[str, ...] = ()
    preheated: bool = False
    oven_temp: Number | None = None
    elapsed: Number = 0
    asked: int = 0
    ingredients: tuple[str, ...] = field(default=(), compare=False, hash=False)

    @classmethod
    def initial(cls, ingredients: Iterable[str]) -> KitchenState:
        """The kitchen before the first step: every ingredient in its own bowl."""
        ids = tuple(ingredients)
        if len(set(ids)) != len(ids):
            dupes = sorted({i for i in ids if ids.count(i) > 1})
            raise ValueError(f"ingredient ids must be unique; repeated: {', '.join(dupes)}")
        return cls(unused=ids, ingredients=ids)

    @property
    def used(self) -> tuple[str, ...]:
        return tuple(i for i in self.ingredients if i not in self.unused)

    def describe(self) -> str:
        """One line a person can read."""
        oven = "off" if not self.preheated else f"{self.oven_temp if self.oven_temp is not None else '?'}F"
        pan = ",".join(self.pan) or "empty"
        return (
            f"unused=[{','.join(self.unused)}] bowl=[{','.join(self.bowl)}]{' mixed' if self.mixed else ''} "
            f"pan=[{pan}]{' greased' if self.greased else ''}{' baked' if self.baked else ''} "
            f"oven={oven} t={self.elapsed}min"
        )


# -- the rules -------------------------------------------------------------------------
#
# Each kind's precondition on the state is written once, in RULES: check() reads it for one
# action, actions() for every kind at once, so the two cannot disagree. A pour's argument
# must also be an unused ingredient: check() tests it, actions() offers exactly those.

#: a kind's precondition: the broken rule in a state of a space, or ``None``
Rule = Callable[[KitchenState, ActionSpace], str | None]


def _always(state: KitchenState, space: ActionSpace) -> str | None:
    return None


def _bowl_full(state: KitchenState, space: ActionSpace) -> str | None:
    return None if state.bowl else "the mixing bowl is empty"


def _scrape(state: KitchenState, space: ActionSpace) -> str | None:
    return _bowl_full(state, space) if space.scrape_needs_bowl else None


def _oven_free(state: KitchenState, space: ActionSpace) -> str | None:
    return None if not state.oven else "the oven is not empty"


def _bake(state: KitchenState, space: ActionSpace) -> str | None:
    if state.oven:
        return "the oven is not empty"
    if space.bake_needs_preheat and not state.preheated:
        return "the oven was never preheated"
    if space.bake_needs_pan and not state.pan:
        return "the pan is empty"
    return None


def _grease(state: KitchenState, space: ActionSpace) -> str | None:
    return None if not state.pan or not space.grease_needs_empty_pan else "the pan is not empty"


#: every kind's precondition on the state, in the order :func:`actions` offers the kinds
RULES: dict[Kind, Rule] = {
    Kind.POUR: _always,  # and its ingredient unused: _pour()
    Kind.MIX: _bowl_full,
    Kind.SCRAPE: _scrape,
    Kind.PREHEAT: _oven_free,
    Kind.BAKE: _bake,
    Kind.GREASE: _grease,
    Kind.WAIT: _always,
    Kind.HUMAN: _always,
    # the 2012 corpus's no-ops: always allowed where the space has them, never offered by
    # actions() (the model never searches for them; they only check that corpus's labels)
    Kind.NOOP: _always,
    Kind.FROST: _always,
    Kind.MELT: _always,
    Kind.LINE: _always,
}
#: the kinds actions() offers, in its order
OFFERED = tuple(k for k in RULES if k not in LEGACY_KINDS)


def _pour(state: KitchenState, ingredient: object) -> str | None:
    """The broken rule of pouring ``ingredient``: it must be one of ``state.unused``."""
    if ingredient in state.unused:
        return None
    if ingredient in state.ingredients or ingredient in state.bowl or ingredient in state.pan:
        return f"{ingredient!r} was already poured"
    return f"{ingredient!r} is not an ingredient of this recipe"


def check(state: KitchenState, action: Action, space: ActionSpace = EXTENDED) -> str | None:
    """The broken precondition of ``action`` in ``state``, or ``None`` when it is allowed."""
    kind = action.kind
    if not space.allows(kind):
        return f"the {space.name} action space has no {kind.value}()"
    broken = RULES[kind](state, space)
    if broken is None and kind is Kind.POUR:
        return _pour(state, action.arg)
    return broken


def apply(state: KitchenState, action: Action, space: ActionSpace = EXTENDED) -> KitchenState:
    """The state after ``action``; raises :class:`PreconditionError` when it is not allowed."""
    broken = check(state, action, space)
    if broken is not None:
        raise PreconditionError(str(action), broken)
    return transition(state, action, space)


def transition(state: KitchenState, action: Action, space: ActionSpace = EXTENDED) -> KitchenState:
    """The state after ``action`` without checking it: for searches over :func:`actions` only."""
    kind = action.kind
    s = state
    # Built field by field rather than with dataclasses.replace, which is twice as slow:
    # this is the inner loop of the language model's search.
    if kind is Kind.POUR:
        ing = str(action.arg)
        return KitchenState(tuple(i for i in s.unused if i != ing), (*s.bowl, ing), False, s.pan, s.greased,
                            s.baked, s.oven, s.preheated, s.oven_temp, s.elapsed, s.asked, s.ingredients)
    if kind is Kind.MIX:
        return KitchenState(s.unused, s.bowl, True, s.pan, s.greased, s.baked, s.oven, s.preheated, s.oven_temp,
                            s.elapsed, s.asked, s.ingredients)
    if kind is Kind.SCRAPE:
        return KitchenState(s.unused, (), False, (*s.pan, *s.bowl), s.greased, s.baked, s.oven, s.preheated,
                            s.oven_temp, s.elapsed, s.asked, s.ingredients)
    if kind is Kind.PREHEAT:
        temp = action.arg if isinstance(action.arg, int | float) else None
        return KitchenState(s.unused, s.bowl, s.mixed, s.pan, s.greased, s.baked, s.oven, True, temp, s.elapsed,
                            s.asked, s.ingredients)
    if kind is Kind.BAKE or kind is Kind.WAIT:
        minutes = action.arg if isinstance(action.arg, int | float) else 0
        return KitchenState(s.unused, s.bowl, s.mixed, s.pan, s.greased, s.baked or kind is Kind.BAKE, s.oven,
                            s.preheated, s.oven_temp, s.elapsed + minutes, s.asked, s.ingredients)
    if kind is Kind.GREASE:
        if not space.grease_needs_empty_pan:
            return s
        return KitchenState(s.unused, s.bowl, s.mixed, s.pan, True, s.baked, s.oven, s.preheated, s.oven_temp,
                            s.elapsed, s.asked, s.ingredients)
    if kind is Kind.HUMAN:
        return KitchenState(s.unused, s.bowl, s.mixed, s.pan, s.greased, s.baked, s.oven, s.preheated, s.oven_temp,
                            s.elapsed, s.asked + 1, s.ingredients)
    return s  # the 2012 no-ops


def actions(
    state: KitchenState,
    space: ActionSpace = EXTENDED,
    temperatures: Iterable[int] = (),
    minutes: Iterable[int] = (),
    pourable: Collection[str] | None = None,
) -> Iterator[Action]:
    """Every action allowed in ``state``.

    Numeric arguments are open-ended, so ``preheat``, ``bake`` and ``wait`` are offered
    without a number and with each of the candidate ``temperatures`` or ``minutes``
    (read from the text by the language model). ``pourable``, when given, limits the
    pours to those ingredients (the ones a sentence can mean).
    """
    temps = tuple(dict.fromkeys(temperatures))
    mins = tuple(dict.fromkeys(minutes))
    return iter(_allowed(state, space, temps, mins, pourable))


_SIMPLE = {k: Action(k) for k in Kind}


def _allowed(
    state: KitchenState,
    space: ActionSpace,
    temps: tuple[int, ...],
    mins: tuple[int, ...],
    pourable: Collection[str] | None,
) -> list[Action]:
    # RULES decided once per kind, then each allowed kind with its arguments
    kinds = space.kinds
    out: list[Action] = []
    for kind in OFFERED:
        if kind not in kinds or RULES[kind](state, space) is not None:
            continue
        if kind is Kind.POUR:  # the unused ingredients: those _pour() accepts
            out += [Action(kind, i) for i in state.unused if pourable is None or i in pourable]
            continue
        out.append(_SIMPLE[kind])
        if kind is Kind.PREHEAT:
            out += [Action(kind, t) for t in temps]
        elif kind in NUMBER_KINDS:
            out += [Action(kind, m) for m in mins]
    return out


def run(
    state: KitchenState, steps: Iterable[Action], space: ActionSpace = EXTENDED
) -> KitchenState:
    """Apply ``steps`` in order."""
    for a in steps:
        state = apply(state, a, space)
    return state
