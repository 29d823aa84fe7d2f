"""Tokens of a sentence: lower-case words with their stems and positions."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

import snowballstemmer

_WORD_RE = re.compile(r"[a-z]+(?:'[a-z]+)?|\d+(?:[./]\d+)?|[°%&]")
_STEMMER = snowballstemmer.stemmer("english")


@dataclass(frozen=True, slots=True)
class Token:
    word: str
    stem: str
    index: int


#: stems read as another: the same food under another spelling
SYNONYMS = {"yoghurt": "yogurt"}
#: the names of a sugar read as another's, before "sugar" only: "icing sugar" is powdered
#: sugar, "icing" alone is a frosting, "caster sugar" is granulated
SUGARS = {"confection": "powder", "ice": "powder", "caster": "granul", "superfin": "granul"}
_SUGAR = "sugar"


@lru_cache(maxsize=65536)
def stem(word: str) -> str:
    s = str(_STEMMER.stemWord(word))
    return SYNONYMS.get(s, s)


def stems_of(words: list[str] | tuple[str, ...]) -> list[str]:
    """The stems of a run of words, a sugar's other name read as its usual one ("icing sugar")."""
    out = [stem(w) for w in words]
    for i in range(len(out) - 1):
        if out[i + 1] == _SUGAR and out[i] in SUGARS:
            out[i] = SUGARS[out[i]]
    return out


_PLAIN = (
    ("’", "'"), ("‘", "'"), ("–", "-"), ("—", "-"), ("½", " 1/2"), ("¼", " 1/4"), ("¾", " 3/4"), ("⅓", " 1/3"),
    ("⅔", " 2/3"), ("º", "°"), ("˚", "°"), ("℉", "°f"), ("℃", "°c"), ("all-purpose", "allpurpose"),
    ("all purpose", "allpurpose"),
)


def normalise(text: str) -> str:
    """Lower case, with typographic quotes, dashes and fractions made plain."""
    t = text.lower()
    for a, b in _PLAIN:
        t = t.replace(a, b)
    return t


def word_count(text: str) -> int:
    """How many tokens ``text`` (already normalised) holds: the word position of what follows it."""
    return len(_WORD_RE.findall(text))


_CLAUSE_RE = re.compile(r"[,;:()!?.]+(?!\d)|\b(?:then|and|or|before|after|while|until)\b")
_NOT_LEAD = frozenset("the a an then and also next now first finally gently carefully lightly well again just "
                      "immediately quickly slowly thinly evenly to".split())


def clause_leads(text: str) -> tuple[tuple[int, str], ...]:
    """The word position and stem of each clause's first word: its verb, in an imperative sentence.

    Positions count the tokens of :func:`tokenize`, so a lead can be matched to a mention.
    """
    t = normalise(text)
    bounds = [(m.start(), m.end()) for m in _CLAUSE_RE.finditer(t)]
    out = []
    b, sep_end, need = 0, -1, True
    for i, m in enumerate(_WORD_RE.finditer(t)):
        while b < len(bounds) and bounds[b][0] <= m.start():  # a clause begins at or before this word
            sep_end, need = bounds[b][1], True
            b += 1
        w = m.group()
        if need and m.start() >= sep_end and w.isalpha() and w not in _NOT_LEAD:
            out.append((i, stem(w)))
            need = False
    return tuple(out)


def tokenize(text: str) -> tuple[Token, ...]:
    words = _WORD_RE.findall(normalise(text))
    return tuple(Token(w, s, i) for i, (w, s) in enumerate(zip(words, stems_of(words), strict=True)))
