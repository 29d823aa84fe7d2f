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


#: stems read as another: the same food under another name
SYNONYMS = {"confection": "powder", "yolk": "egg", "icing": "powder", "caster": "granul", "superfin": "granul",
            "yoghurt": "yogurt"}


@lru_cache(maxsize=65536)
def stem(word: str) -> str:
    s = str(_STEMMER.stemWord(word))
    return SYNONYMS.get(s, s)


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


def clause_leads(text: str) -> tuple[str, ...]:
    """The stem of each clause's first word: its verb, in an imperative recipe sentence."""
    out = []
    for clause in _CLAUSE_RE.split(normalise(text)):
        words = [w for w in _WORD_RE.findall(clause or "") if w.isalpha()]
        lead = next((w for w in words if w not in _NOT_LEAD), None)
        if lead is not None:
            out.append(stem(lead))
    return tuple(out)


def tokenize(text: str) -> tuple[Token, ...]:
    words = _WORD_RE.findall(normalise(text))
    return tuple(Token(w, stem(w), i) for i, w in enumerate(words))
