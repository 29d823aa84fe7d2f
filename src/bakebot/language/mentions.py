"""Where a sentence names each ingredient, and how strongly.

A mention is found by the ingredient's id words (``brown-sugar``: "brown sugar" in full,
"sugar" as its head) and, more weakly, by the other words of its line ("pecans" in
"1 cup chopped pecans" whose id is ``nuts``). Where two ingredients claim one word,
the stronger match owns it and the other is *shadowed* ("brown sugar" shadows ``sugar``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from bakebot.language.lexicon import CATEGORIES, STOPWORDS, categories_of
from bakebot.language.text import Token, stem, stems_of, tokenize

FULL, HEAD, MODIFIER, LINE, NONE = "full", "head", "mod", "line", "none"
_STRENGTH = {FULL: 4, HEAD: 3, MODIFIER: 2, LINE: 1, NONE: 0}

_UNITS = frozenset(
    stem(w)
    for w in (
        "cup cups c tablespoon tablespoons tbsp tbs teaspoon teaspoons tsp oz ounce ounces lb lbs pound pounds g "
        "gram grams kg ml l liter pinch dash can cans package packages pkg stick sticks large small medium whole "
        "fresh chopped melted softened room temperature finely divided plus about cold warm packed sifted"
    ).split()
)


#: heads that name a form rather than a food: "cocoa" names ``cocoa-powder``
GENERIC_HEADS = frozenset(
    stem(w)
    for w in "powder extract juice chips chip sauce oil cheese zest leaves seeds flakes paste syrup pieces".split()
)
#: words of an id that describe rather than name the food
DESCRIPTORS = frozenset(
    stem(w)
    for w in (
        "unsweetened unsalted salted large small medium fresh freshly granulated packed pure kosher fine extra "
        "virgin organic room temperature softened melted cold warm whole plain raw allpurpose"
    ).split()
)


#: a part of a food, by its stem, and the head noun of the food it is part of: "the yolks" name
#: the list's eggs when no ingredient is the yolks ("white" is no such part: "white sugar")
PARTS = {stem("yolk"): stem("egg")}


@dataclass(frozen=True, slots=True)
class IngredientWords:
    """The words an ingredient is known by."""

    id: str
    id_stems: tuple[str, ...]
    line_stems: frozenset[str]
    categories: frozenset[str]
    line_words: frozenset[str]
    line_head: str = ""  # the line's head noun: "garlic" of "1 clove garlic, minced"

    @property
    def head(self) -> str:
        return self.id_stems[-1] if self.id_stems else ""

    @property
    def core(self) -> tuple[str, ...]:
        """The id without its descriptive words ("unsweetened-cocoa-powder" -> cocoa powder)."""
        core = tuple(s for s in self.id_stems if s not in DESCRIPTORS)
        return core or self.id_stems

    @property
    def heads(self) -> frozenset[str]:
        """The head noun, and the food before a generic head ("cocoa" of cocoa powder)."""
        out = {self.head}
        core = self.core
        if len(core) > 1 and core[-1] in GENERIC_HEADS:
            out.add(core[-2])
        return frozenset(out)


def ingredient_words(iid: str, line: str) -> IngredientWords:
    parts = [p for p in iid.split("-") if p and not p.isdigit()]
    id_stems = tuple(stems_of(parts))
    toks = {t.stem for t in tokenize(re.sub(r"\([^)]*\)", " ", line))}
    line_stems = frozenset(s for s in toks if s.isalpha() and s not in _UNITS and s not in STOPWORDS) - set(id_stems)
    all_stems = frozenset(id_stems) | line_stems
    line_words = frozenset(t.stem for t in tokenize(line))
    return IngredientWords(iid, id_stems, line_stems, categories_of(all_stems), line_words, _line_head(line))


def _line_head(line: str) -> str:
    """The head noun of an ingredient line: the last naming word before its first comma, its
    quantities, units, descriptions and notes in brackets left out ("1 clove garlic, minced": garlic)."""
    name = re.sub(r"\([^)]*\)", " ", line).split(",")[0]
    words = [t.stem for t in tokenize(name)]
    words = [s for s in words if s.isalpha() and s not in _UNITS and s not in STOPWORDS and s not in DESCRIPTORS]
    return words[-1] if words else ""


@dataclass(frozen=True, slots=True)
class Mention:
    kind: str  # full, head, mod, line, none
    position: int | None
    pre: str  # the word before the mention
    shadowed: bool
    after_except: bool


def _free_parts(ingredients: list[IngredientWords]) -> dict[str, str]:
    """The :data:`PARTS` that name a whole food of the list: those no ingredient's id names."""
    named = {s for w in ingredients for s in w.id_stems}
    return {part: food for part, food in PARTS.items() if part not in named}


def _matches(words: IngredientWords, stems: list[str], parts: dict[str, str]) -> list[tuple[int, int, int]]:
    """(position, length, strength) of each match of the ingredient in the sentence."""
    out: list[tuple[int, int, int]] = []
    ids = words.id_stems
    n = len(ids)
    for full in {ids, words.core}:
        k = len(full)
        if k:
            for i in range(len(stems) - k + 1):
                if tuple(stems[i : i + k]) == full:
                    out.append((i, k, _STRENGTH[FULL]))
    heads = words.heads
    for i, s in enumerate(stems):
        # the head noun; or a part of the food ("the yolks" of ``eggs``)
        if (n > 1 and s in heads) or parts.get(s) == words.head:
            out.append((i, 1, _STRENGTH[HEAD]))
        elif n > 1 and s in ids[:-1]:
            out.append((i, 1, _STRENGTH[MODIFIER]))
        elif s in words.line_stems and len(s) > 2:
            out.append((i, 1, _STRENGTH[LINE]))
    return out


def covered_positions(tokens: tuple[Token, ...], ingredients: list[IngredientWords]) -> frozenset[int]:
    """Word positions inside a full or head-noun mention of some ingredient ("heavy cream")."""
    stems = [t.stem for t in tokens]
    out: set[int] = set()
    parts = _free_parts(ingredients)
    for w in ingredients:
        for pos, length, strength in _matches(w, stems, parts):
            if strength >= _STRENGTH[HEAD]:
                out.update(range(pos, pos + length))
    return frozenset(out)


def find_mentions(tokens: tuple[Token, ...], ingredients: list[IngredientWords]) -> dict[str, Mention]:
    stems = [t.stem for t in tokens]
    owner: dict[int, float] = {}  # token position -> strongest strength claiming it
    found: dict[str, list[tuple[int, int, int]]] = {}
    parts = _free_parts(ingredients)
    for w in ingredients:
        ms = _matches(w, stems, parts)
        found[w.id] = ms
        for pos, length, strength in ms:
            for p in range(pos, pos + length):
                owner[p] = max(owner.get(p, 0.0), strength + (length - 1) * 0.1)
    except_at = next((i for i, s in enumerate(stems) if s in ("except", "but", "reserv")), None)
    out: dict[str, Mention] = {}
    for w in ingredients:
        ms = found[w.id]
        if not ms:
            out[w.id] = Mention(NONE, None, "", False, False)
            continue
        best = max(ms, key=lambda m: (m[2], -m[0]))
        free = [m for m in ms if all(owner.get(p, 0) <= m[2] + (m[1] - 1) * 0.1 for p in range(m[0], m[0] + m[1]))]
        shadowed = not free
        pick = min(free, key=lambda m: (-m[2], m[0])) if free else best
        kind = {v: k for k, v in _STRENGTH.items()}[pick[2]]
        pos = pick[0]
        back = pos - 1
        while back >= 0 and (stems[back] in STOPWORDS or stems[back] in DESCRIPTORS or stems[back] in _UNITS
                             or not stems[back].isalpha()) and pos - back < 5:
            back -= 1
        pre = stems[back] if back >= 0 else "^"
        out[w.id] = Mention(kind, pos, pre, shadowed, except_at is not None and pos > except_at)
    return out


__all__ = [
    "CATEGORIES", "FULL", "HEAD", "LINE", "MODIFIER", "NONE", "IngredientWords", "Mention", "covered_positions",
    "find_mentions", "ingredient_words",
]
