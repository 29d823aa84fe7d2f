"""Numbers read from a sentence as candidate arguments of preheat, bake and wait.

The extractors only propose; the model chooses. Temperatures follow ANNOTATION.md rule
4 (Fahrenheit when given; Celsius converted and rounded to the nearest 25; gas marks by
the usual table), times rule 5 (whole minutes; a range takes its lower end).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from bakebot.language.text import normalise, word_count

GAS_MARKS = {1: 275, 2: 300, 3: 325, 4: 350, 5: 375, 6: 400, 7: 425, 8: 450, 9: 475}


@dataclass(frozen=True, slots=True)
class NumberMention:
    """A value, what it measures (``temp`` or ``time``), and where it starts (word index)."""

    value: int
    kind: str
    word_index: int
    unit: str  # F, C, gas, bare; min, hour


def celsius_to_f(c: float) -> int:
    return int(round((c * 9 / 5 + 32) / 25.0) * 25)


_NUM = r"(\d+(?:\.\d+)?(?:\s+\d+/\d+)?|\d+/\d+)"
_TEMP_RE = re.compile(
    _NUM + r"\s*(?:°|degrees?|deg\.?)?\s*(?:(f|fahrenheit|c|celsius|centigrade)\b)?(?:\s*\(\s*" + _NUM
    + r"\s*(?:°|degrees?)?\s*(f|fahrenheit|c|celsius)?\b)?"
)
_GAS_RE = re.compile(r"gas\s*(?:mark)?\s*(\d)")
_WORDS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
    "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20, "thirty": 30, "forty": 40,
    "forty-five": 45, "sixty": 60, "ninety": 90,
}
_TIME_RE = re.compile(
    r"(?:\b(an?|half an?|" + "|".join(_WORDS) + r")\s+)?(?:\b" + _NUM
    + r"\s*(?:(?:-|\bto\b|\bor\b|\band\b|–)\s*" + _NUM + r")?)?\s*"
    r"(?<![a-z])(hours?|hrs?|h|minu?t?e?s?|mins?|m)\b"
    r"(?:\s*(?:and\s*)?" + _NUM + r"\s*(?:minutes?|mins?))?"
)


def _num(text: str) -> float:
    total = Fraction(0)
    for part in text.split():
        total += Fraction(part) if "/" in part else Fraction(part)
    return float(total)


def _word_index(text: str, pos: int) -> int:
    return word_count(text[:pos])


def temperatures(sentence: str) -> list[NumberMention]:
    t = normalise(sentence)
    out: list[NumberMention] = []
    for m in _GAS_RE.finditer(t):
        mark = int(m.group(1))
        if mark in GAS_MARKS:
            out.append(NumberMention(GAS_MARKS[mark], "temp", _word_index(t, m.start()), "gas"))
    for m in _TEMP_RE.finditer(t):
        raw, unit, raw2, unit2 = m.group(1), m.group(2), m.group(3), m.group(4)
        text = m.group(0)
        has_degree = "°" in text or "deg" in text
        try:
            value = _num(raw)
        except (ValueError, ZeroDivisionError):
            continue
        start = _word_index(t, m.start())
        unit = (unit or "")[:1]
        unit2 = (unit2 or "")[:1]
        # "180C (350F)": prefer the Fahrenheit figure of the pair
        if unit == "c" and raw2 and unit2 == "f":
            out.append(NumberMention(int(_num(raw2)), "temp", start, "F"))
            continue
        if unit == "f" or (unit == "" and has_degree and 200 <= value <= 550):
            if 150 <= value <= 600:
                out.append(NumberMention(int(value), "temp", start, "F"))
            continue
        if unit == "c":
            if 50 <= value <= 300:
                out.append(NumberMention(celsius_to_f(value), "temp", start, "C"))
            continue
        if unit == "" and not has_degree and 250 <= value <= 550 and value % 5 == 0:
            following = t[m.end(): m.end() + 12]
            if not re.match(r"\s*(?:g|grams?|ml|x|-?inch|cm|mm|minutes?|mins?|hours?)\b", following):
                out.append(NumberMention(int(value), "temp", start, "bare"))
    return out


_WORD_NUMBERS = {"an": 1, "a": 1, **_WORDS}


def times(sentence: str) -> list[NumberMention]:
    t = normalise(sentence)
    out: list[NumberMention] = []
    for m in _TIME_RE.finditer(t):
        article, low, high, unit, extra = m.group(1), m.group(2), m.group(3), m.group(4), m.group(5)
        if low is None and article is None:
            continue
        try:
            if low is not None:
                value = _num(low)
            elif article and article.startswith("half"):
                value = 0.5
            else:
                value = float(_WORD_NUMBERS.get(article or "", 1))
        except (ValueError, ZeroDivisionError):
            continue
        if unit.startswith("h"):
            minutes = value * 60 + (_num(extra) if extra else 0)
            u = "hour"
        else:
            if unit == "m" and low is None:
                continue
            minutes = value
            u = "min"
        if minutes <= 0 or minutes > 60 * 48:
            continue
        start = _word_index(t, m.start())
        out.append(NumberMention(int(round(minutes)), "time", start, u))
        if high is not None and not unit.startswith("h"):
            # the upper end of a range, a candidate the model may learn to take
            try:
                out.append(NumberMention(int(round(_num(high))), "time", start, "high"))
            except (ValueError, ZeroDivisionError):
                pass
    return out
