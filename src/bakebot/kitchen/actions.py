"""The action language: ``pour(ID) mix() scrape() preheat(F) bake(M) grease() wait(M) human()``.

An :class:`Action` is an immutable value. :func:`parse_action` reads its written form
and ``str(action)`` writes it back. The 2012 corpus of the paper has a language of its
own (``noop``, ``frost``, ``melt``, ``line`` and decimal minutes); ``parse_action(...,
language="bakebot-2012")`` reads it.
"""

from __future__ import annotations

import enum
import re
from dataclasses import dataclass

from bakebot.errors import ActionSyntaxError


class Kind(enum.Enum):
    """The kinds of kitchen action."""

    POUR = "pour"
    MIX = "mix"
    SCRAPE = "scrape"
    PREHEAT = "preheat"
    BAKE = "bake"
    GREASE = "grease"
    WAIT = "wait"
    HUMAN = "human"
    # Only in the 2012 corpus's language: steps the paper's robot skipped.
    NOOP = "noop"
    FROST = "frost"
    MELT = "melt"
    LINE = "line"

    # Members are singletons: hash by identity, in C, not by name in Python (an action's
    # kind is hashed in every cache look-up of the search).
    __hash__ = object.__hash__


#: kinds that take an ingredient id
ID_KINDS = frozenset({Kind.POUR})
#: kinds that take an optional whole number
NUMBER_KINDS = frozenset({Kind.PREHEAT, Kind.BAKE, Kind.WAIT})
#: the 2012 corpus's unsupported kinds, scored as "do nothing" by the paper
LEGACY_KINDS = frozenset({Kind.NOOP, Kind.FROST, Kind.MELT, Kind.LINE})

LANGUAGES = ("bakebot", "bakebot-2012")

_FORMS = {
    Kind.POUR: "pour(ID) with an ingredient id such as pour(brown-sugar)",
    Kind.MIX: "mix()",
    Kind.SCRAPE: "scrape()",
    Kind.PREHEAT: "preheat(F) with whole degrees Fahrenheit, or preheat()",
    Kind.BAKE: "bake(M) with whole minutes, or bake()",
    Kind.GREASE: "grease()",
    Kind.WAIT: "wait(M) with whole minutes, or wait()",
    Kind.HUMAN: "human()",
}

_ACTION_RE = re.compile(r"^\s*([a-z_]+)\s*\((.*)\)\s*$", re.S)
_ID_RE = re.compile(r"^[a-z0-9]+(?:-[a-z0-9]+)*$")
_LEGACY_ID_RE = re.compile(r"^[A-Za-z0-9_-]+$")
_INT_RE = re.compile(r"^[0-9]+$")
_DECIMAL_RE = re.compile(r"^[0-9]+(?:\.[0-9]+)?$")

Arg = str | int | float | None


@dataclass(frozen=True, slots=True, order=True)
class Action:
    """One kitchen action: a kind and its argument (an ingredient id, a number or none)."""

    kind: Kind
    arg: Arg = None

    def __str__(self) -> str:
        arg = "" if self.arg is None else str(self.arg)
        return f"{self.kind.value}({arg})"

    def __repr__(self) -> str:
        return f"Action<{self}>"

    @property
    def name(self) -> str:
        return self.kind.value

    def without_number(self) -> Action:
        """The action with its numeric argument dropped (for scoring without numbers)."""
        if self.kind in NUMBER_KINDS and self.arg is not None:
            return Action(self.kind)
        return self


def pour(ingredient: str) -> Action:
    return Action(Kind.POUR, ingredient)


def mix() -> Action:
    return Action(Kind.MIX)


def scrape() -> Action:
    return Action(Kind.SCRAPE)


def preheat(fahrenheit: int | None = None) -> Action:
    return Action(Kind.PREHEAT, fahrenheit)


def bake(minutes: int | None = None) -> Action:
    return Action(Kind.BAKE, minutes)


def grease() -> Action:
    return Action(Kind.GREASE)


def wait(minutes: int | None = None) -> Action:
    return Action(Kind.WAIT, minutes)


def human() -> Action:
    return Action(Kind.HUMAN)


def parse_action(text: str, language: str = "bakebot") -> Action:
    """Read one action in its written form, e.g. ``pour(brown-sugar)`` or ``bake(25)``.

    Raises :class:`ActionSyntaxError` naming the text and the expected form.
    """
    if language not in LANGUAGES:
        raise ValueError(f"unknown action language {language!r}; expected one of {', '.join(LANGUAGES)}")
    if not isinstance(text, str):
        raise ActionSyntaxError(repr(text), "expected a string such as 'pour(flour)'")
    m = _ACTION_RE.match(text)
    if not m:
        raise ActionSyntaxError(text, "expected NAME(ARGUMENT), e.g. pour(flour), mix(), bake(25)")
    name, raw = m.group(1), m.group(2).strip()
    legacy = language == "bakebot-2012"
    try:
        kind = Kind(name)
    except ValueError:
        raise ActionSyntaxError(text, f"unknown action {name!r}; expected one of {_known(language)}") from None
    if kind in LEGACY_KINDS and not legacy:
        raise ActionSyntaxError(text, f"unknown action {name!r}; expected one of {_known(language)}")
    if kind in ID_KINDS:
        pattern = _LEGACY_ID_RE if legacy else _ID_RE
        if not raw or not pattern.match(raw):
            raise ActionSyntaxError(
                text, f"expected {_FORMS[kind]}: an id is lower-case words joined by hyphens"
            )
        return Action(kind, raw)
    if kind in NUMBER_KINDS:
        if not raw:
            return Action(kind)
        if _INT_RE.match(raw):
            return Action(kind, int(raw))
        if legacy and _DECIMAL_RE.match(raw):
            value = float(raw)
            return Action(kind, int(value) if value.is_integer() else value)
        raise ActionSyntaxError(text, f"expected {_FORMS[kind]}")
    if raw and not legacy:
        raise ActionSyntaxError(text, f"expected {_FORMS[kind]}: it takes no argument")
    if legacy and raw:
        # The 2012 corpus writes e.g. melt(butter), grease(pan); the argument carries no meaning.
        return Action(kind)
    return Action(kind)


def parse_actions(texts: list[str] | tuple[str, ...], language: str = "bakebot") -> tuple[Action, ...]:
    return tuple(parse_action(t, language) for t in texts)


def format_actions(actions: tuple[Action, ...] | list[Action]) -> str:
    """Actions written as in the corpus, separated by spaces; ``(none)`` when empty."""
    return " ".join(str(a) for a in actions) if actions else "(none)"


def _known(language: str) -> str:
    kinds = [k for k in Kind if language == "bakebot-2012" or k not in LEGACY_KINDS]
    return ", ".join(f"{k.value}()" for k in kinds)
