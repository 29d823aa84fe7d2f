"""Splitting instruction steps into sentences, with the fixes recipes need.

``pysbd`` proposes the boundaries; recipe rules then judge every boundary after a
period, and add the ones ``pysbd`` misses:

- no split after a measure or other abbreviation that goes on (``1 c. flour``,
  ``2 tsp. salt``, ``8 oz. cream``, ``approx. 2``, ``a no. 10 can``);
- no split inside a number (``1 1/2``, ``2.5``) or an enumeration mark;
- a split after ``350 F.`` when a new sentence follows it (``350 F. Grease the pan.``);
- a split where a lower-case instruction follows a period (``Mix well. then add``);
- a split where the source has no space (``until juicy.Set aside``).

Every pattern here is linear: no nested quantifiers, so no input can make it backtrack.
``pysbd`` takes time quadratic in the length of its text, so a step longer than
:data:`PYSBD_MAX_CHARS` is split by the recipe rules alone.
"""

from __future__ import annotations

import re
from functools import lru_cache

import pysbd

PYSBD_MAX_CHARS = 2000


def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: abbreviations after which the sentence goes on (measures, "approx.", "no.")
CONTINUING = _words(
    """
    c cs t ts tsp tsps tbsp tbsps tbs tbl tblsp tbls oz ozs fl lb lbs pkg pkgs pk env qt qts pt pts gal
    approx appr abt no nos vs e g i ie eg etc doz sq med lg sm pkt ctn
    """
)
#: abbreviations that end a sentence when a capitalised word follows ("Bake 10 min. Cool.")
#: but not otherwise ("10 min. or until done")
TERMINAL = _words("min mins hr hrs sec secs f c deg degs cm mm in ins ft g kg ml l")
#: honorifics and the like: never a boundary
NEVER = _words("dr mr mrs ms st mt approx")

_WORD_BEFORE = re.compile(r"([A-Za-z]+)\.$")
_NO_SPACE = re.compile(r"(?<=[a-z)][.!?])(?=[A-Z][a-z]|[A-Z]{2,}:)")
_PERIOD_SPACE = re.compile(r"(?<=[.!?])[\"'”’)]?\s+")


@lru_cache(maxsize=1)
def _segmenter() -> pysbd.Segmenter:
    return pysbd.Segmenter(language="en", clean=False, char_span=False)


def split_sentences(step: str) -> list[str]:
    """The sentences of one instruction step, stripped; an empty step has none."""
    text = step.strip()
    if not text:
        return []
    out: list[str] = []
    start = 0
    for cut in sorted(_candidates(text)):
        if _keep(text[start:cut].strip(), text[cut:]):
            out.append(text[start:cut].strip())
            start = cut
    rest = text[start:].strip()
    if rest:
        out.append(rest)
    return out


def _candidates(text: str) -> set[int]:
    """Positions where a sentence may start: pysbd's, after ``. `` and after ``.X`` with no space."""
    cuts: set[int] = set()
    pos = 0
    for piece in _segmenter().segment(text) if len(text) <= PYSBD_MAX_CHARS else ():
        found = text.find(piece, pos)
        if found < 0:
            continue
        pos = found + len(piece)
        cuts.add(_skip_space(text, pos))
    for m in _PERIOD_SPACE.finditer(text):
        cuts.add(m.end())
    for m in _NO_SPACE.finditer(text):
        cuts.add(m.start())
    return {c for c in cuts if 0 < c < len(text)}


def _skip_space(text: str, pos: int) -> int:
    while pos < len(text) and text[pos].isspace():
        pos += 1
    return pos


def _keep(left: str, right: str) -> bool:
    """Whether the sentence ``left`` ends here and a new one starts with ``right``."""
    if not left or not any(ch.isalnum() for ch in right):
        return False  # nothing before, or only a footnote mark or stray punctuation after ("batter.*")
    # Closing quotes and brackets after the mark: judge the mark itself.
    core = left.rstrip("\"'”’)")
    mark = core[-1:]
    if mark not in ".!?":
        return False  # pysbd split without a final mark (a colon, a dash, an emoji)
    if _MARK.fullmatch(left):
        return False  # only an enumeration mark so far: "1." or "Step 2."
    first = right[:1]
    if first.islower() and (left.endswith(")") or core.endswith("..")):
        return False  # "(this is key so they set!) then slice", "Mix... then add"
    if _CONVERSION.match(right):
        return False  # a conversion after the sentence: "350 degrees. (180 degrees C)"
    if mark != ".":
        return True
    word = _word_before(core)
    lower = word.lower()
    if lower in NEVER:
        return False
    if lower in CONTINUING:
        return _next_word(right) in VERBS and first.isupper()
    if lower in TERMINAL or (len(word) == 1 and word.isupper()):
        return not first.islower() or _next_word(right) in VERBS
    return True


_MARK = re.compile(r"(?:step\s*)?(?:\d{1,3}|[a-zA-Z])[.)]", re.IGNORECASE)
_CONVERSION = re.compile(r"\(\s*\d")
_FIRST_WORD = re.compile(r"[A-Za-z]+")


def _word_before(core: str) -> str:
    m = _WORD_BEFORE.search(core)
    return m.group(1) if m else ""


def _next_word(right: str) -> str:
    m = _FIRST_WORD.match(right)
    return m.group(0).lower() if m else ""


#: words that open an instruction: after an abbreviation they start a new sentence
VERBS = _words(
    """
    add allow bake beat blend boil bring chill combine cook cool cover cream cut divide drain drizzle drop
    fold form freeze garnish grease heat knead let line melt mix place pour preheat press put refrigerate
    remove repeat roll serve set shape sift slice spoon spread sprinkle stir store then top transfer turn
    whisk
    """
)
