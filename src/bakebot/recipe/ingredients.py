"""Ingredient lines → kitchen ingredients: the food, its measure, its preparation and its id.

``ingreedypy`` reads the measure (quantity and unit); the name, the preparation and the
id come from rules learned from the corpus ids (``ANNOTATION.md``): the id is the food
itself, lower-case and hyphenated, without measures, sizes, brands, notes in brackets,
preparations ("melted", "chopped") and words that do not change which bowl it is
("unsalted", "large", "pure", "granulated"): ``2 large eggs`` → ``eggs``,
``½ cup light brown sugar, packed`` → ``brown-sugar``, a second butter line → ``butter-2``.
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache

from ingreedypy import Ingreedy

from bakebot.recipe.model import KitchenIngredient
from bakebot.recipe.units import canonical_unit, is_count_word, is_unit_word


@dataclass(frozen=True, slots=True)
class ParsedLine:
    """What one ingredient line says."""

    name: str
    words: tuple[str, ...]  # the words of the id
    quantity: float | None
    unit: str | None
    preparation: str | None


_FRACTIONS = {
    "½": "1/2", "⅓": "1/3", "⅔": "2/3", "¼": "1/4", "¾": "3/4", "⅕": "1/5", "⅖": "2/5", "⅗": "3/5",
    "⅘": "4/5", "⅙": "1/6", "⅚": "5/6", "⅛": "1/8", "⅜": "3/8", "⅝": "5/8", "⅞": "7/8",
}  # fmt: skip
_FRACTION_RE = re.compile("[" + "".join(_FRACTIONS) + "]")
_BRACKETS = re.compile(r"\([^()]*\)|\[[^\[\]]*\]")
_OPEN_BRACKET = re.compile(r"[(\[].*$")
#: where the food's name ends and notes or the preparation begin
_NAME_END = re.compile(
    r"\s*(?:[,;:*•]|\s[-–—]\s|\.\s|\s(?:for|to taste|to serve|to decorate|such as|plus extra|plus more|"
    r"if desired|if needed|as needed|at room temperature|room temperature|room temp|divided|optional|"
    r"or more|or to taste|see note|see notes)\b)",
    re.IGNORECASE,
)
_LEADING_NOTE = re.compile(r"^\s*(?:optional|garnish|topping|for the [^:]{0,40})\s*:\s*", re.IGNORECASE)
_TOKEN = re.compile(r"[a-z0-9]+(?:['’][a-z]+)?")
_NUMBERISH = re.compile(r"^\d+(?:[./]\d+)?(?:[a-z]{1,5})?$")

def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: words that never name the food: sizes, qualities, brands, kitchen words
DROP = _words(
    """
    a an the of about approx approximately heaping heaped level scant generous good quality best
    large small medium big jumbo extra-large xl lrg lg med sm whole extra
    fresh freshly cold warm chilled soft room temp temperature
    pure unsalted salted granulated packed firmly lightly loosely
    finely coarsely roughly thinly thickly
    ground freshly-ground jarred
    organic
    king arthur duncan hines lurpak kellogg's kelloggs
    all-purpose
    creamy fluffy velvety tantalizing
    each
    """
)
#: "dark" and "light" name the food only where the food has no other shade: dark chocolate, but brown sugar
SHADES = _words("dark light")
SHADED = _words("brown cocoa corn muscovado")
#: preparations: they describe how the bowl was prepared, not which food it holds
PREPARATIONS = _words(
    """
    melted softened chopped diced minced sliced grated shredded crushed sifted beaten whisked mashed
    cubed halved quartered peeled cored seeded toasted drained rinsed thawed
    zested juiced crumbled torn separated lightly-beaten well-beaten room-temperature
    """
)
#: more preparations, found in the notes after the name ("cut into cubes", "pitted")
NOTE_PREPARATIONS = PREPARATIONS | _words("cut pitted roasted cooked trimmed scooped packed stemmed unwrapped")
#: the food's part that the corpus leaves out of the id: "garlic cloves" → garlic, "parsley leaves" → parsley
PARTS = _words("leaves leaf cloves")
CONNECTORS = _words("and or & plus with")


@lru_cache(maxsize=1)
def _ingreedy() -> Ingreedy:
    return Ingreedy()


def normalise(text: str) -> str:
    """Unicode fractions as ASCII (``1½`` → ``1 1/2``), dashes and spaces made plain."""
    text = _FRACTION_RE.sub(lambda m: " " + _FRACTIONS[m.group(0)], text)
    text = text.replace("⁄", "/").replace("\u00a0", " ")
    text = _UNIT_PERIOD.sub(lambda m: m.group(1) if is_unit_word(m.group(1)) else m.group(0), text)
    return re.sub(r"\s+", " ", text).strip()


def parse_line(text: str) -> ParsedLine:
    """Read one ingredient line: the food's name and id words, the measure, the preparation."""
    plain = normalise(text)
    quantity, unit = _measure(plain)
    head, tail = _split_name(plain)
    words, dropped_prep = _id_words(head)
    name = _name(head) or plain
    prep_parts = [p for p in (", ".join(dropped_prep), _preparation(tail)) if p]
    preparation = ", ".join(prep_parts) or None
    return ParsedLine(name, tuple(words), quantity, unit, preparation)


def derive_id(text: str) -> str:
    """The id of one line before it is made unique: ``2 cups all-purpose flour`` → ``flour``."""
    words = parse_line(text).words
    return "-".join(words) if words else "ingredient"


def ingredient_ids(lines: Iterable[str]) -> list[str]:
    """The unique ids of an ingredient list, in order: a repeated food gets ``-2``, ``-3``..."""
    return _unique_ids([derive_id(line) for line in lines])


def kitchen(lines: Iterable[str]) -> tuple[KitchenIngredient, ...]:
    """One :class:`KitchenIngredient` per line, with unique ids."""
    texts = list(lines)
    parsed = [parse_line(line) for line in texts]
    ids = _unique_ids(["-".join(p.words) or "ingredient" for p in parsed])
    return tuple(
        KitchenIngredient(iid, line, p.name, p.quantity, p.unit, p.preparation)
        for iid, line, p in zip(ids, texts, parsed, strict=True)
    )


def _unique_ids(bases: list[str]) -> list[str]:
    out: list[str] = []
    taken: set[str] = set()
    next_n: dict[str, int] = {}
    for base in bases:
        iid, n = base, next_n.get(base, 2)
        if iid in taken:
            iid = f"{base}-{n}"
            while iid in taken:
                n += 1
                iid = f"{base}-{n}"
            next_n[base] = n + 1
        taken.add(iid)
        out.append(iid)
    return out


def _measure(plain: str) -> tuple[float | None, str | None]:
    """Quantity and unit of the first measure, by ingreedypy; a unit it guessed from a food word is dropped."""
    try:
        parsed = _ingreedy().parse(plain)
    except Exception:  # ingreedypy raises parsimonious errors of several kinds on odd lines
        return None, None
    quantities = parsed.get("quantity") or []
    if not quantities:
        return None, None
    first = quantities[0]
    amount = first.get("amount")
    unit = first.get("unit")
    quantity = float(amount) if isinstance(amount, int | float) else None
    if unit is not None and not is_unit_word(str(unit)):
        unit = None
    if unit is None and quantity is not None:
        m = _COUNT_AFTER.match(plain)
        if m and is_count_word(m.group(1)):
            unit = m.group(1)
    return quantity, canonical_unit(str(unit)) if unit else None


_COUNT_AFTER = re.compile(r"[\d\s/.]+([A-Za-z]+)")


def _split_name(plain: str) -> tuple[str, str]:
    """The part naming the food, and the rest (notes, preparation)."""
    text = _LEADING_NOTE.sub("", plain)
    text = _LINK.sub(r"\1", text)
    text = _LEADING_COUNT.sub("", text)
    brackets: list[str] = []
    for _ in range(3):  # nested brackets, innermost first
        brackets += [m.group(0)[1:-1] for m in _BRACKETS.finditer(text)]
        text = _BRACKETS.sub(" ", text)
    text = _OPEN_BRACKET.sub("", text)
    head, tail = text, ""
    for m in _NAME_END.finditer(text):
        if _words_of(text[: m.start()]):
            head, tail = text[: m.start()], text[m.start() :]
            break
    return head.strip(), " ".join([tail.strip(" ,;:-–—*"), *brackets]).strip()


_LINK = re.compile(r"\[([^\[\]|]*)\|[^\[\]]*\]")
_UNIT_PERIOD = re.compile(r"\b([A-Za-z]{1,6})\.(?=[\s)]|$)")
_LEADING_COUNT = re.compile(r"^\d+\s*,\s*")


def _words_of(text: str) -> list[str]:
    """The id words of a part of a line (empty when it holds only measures and dropped words)."""
    return _id_words(text)[0]


def _tokens(head: str) -> list[str]:
    out: list[str] = []
    for raw in _fold(head.lower()).split():
        word = raw.strip(".,;:!?*\"'")
        if word:
            out.extend(p for p in word.split("/") if p)
    return out


def _fold(text: str) -> str:
    """Accents off (purée → puree), curly quotes plain."""
    text = text.replace("’", "'").replace("‘", "'")
    return "".join(ch for ch in unicodedata.normalize("NFKD", text) if not unicodedata.combining(ch))


def _is_measure(token: str) -> bool:
    if _NUMBERISH.match(token) or token in {"x", "+", "-", "–"}:
        return True
    parts = [p for p in token.split("-") if p]
    return any(ch.isdigit() for ch in token) and all(_NUMBERISH.match(p) or is_unit_word(p) for p in parts)


def _id_words(head: str) -> tuple[list[str], list[str]]:
    """The words of the id, and the preparations found among the name's words."""
    tokens = _tokens(head)
    # The measure in front: numbers, units, counts ("2 heads", "1 pot"), "of".
    i = 0
    while i < len(tokens) - 1 and (
        _is_measure(tokens[i]) or is_count_word(tokens[i]) or tokens[i] in {"of", "a", "an"}
    ):
        i += 1
    tokens = tokens[i:]
    tokens = _juice_from(tokens)
    alternatives = _alternatives(tokens)
    words: list[str] = []
    preps: list[str] = []
    for n, token in enumerate(alternatives):
        if _is_measure(token) or is_unit_word(token):
            continue
        if token in PREPARATIONS:
            preps.append(token)
            continue
        if token in DROP or token in CONNECTORS:
            continue
        if token in SHADES and n + 1 < len(alternatives) and alternatives[n + 1] in SHADED:
            continue
        if token in PARTS and words:
            continue
        words.extend(p for p in _TOKEN.findall(token.replace("'s", "-s").replace("'", "")) if not p.isdigit())
    if not words:  # only measures and dropped words: keep the last word that is no number
        words = [p for t in alternatives[-1:] for p in _TOKEN.findall(t) if not p.isdigit()]
    return words, preps


def _juice_from(tokens: list[str]) -> list[str]:
    """ "zest from 2 lemons" → "lemon zest", "2 limes juiced" → "lime juice"."""
    if len(tokens) >= 3 and tokens[0] in {"juice", "zest"} and tokens[1] == "from":
        rest = [t for t in tokens[2:] if not _is_measure(t) and t not in DROP]
        if len(rest) == 1:
            return [_singular(rest[0]), tokens[0]]
    if len(tokens) == 2 and tokens[1] in {"juiced", "zested"}:
        return [_singular(tokens[0]), "juice" if tokens[1] == "juiced" else "zest"]
    return tokens


def _singular(word: str) -> str:
    return word[:-1] if word.endswith("s") and not word.endswith("ss") else word


def _alternatives(tokens: list[str]) -> list[str]:
    """ "chia seeds or hemp seeds" → the first food; "almond or vanilla extract" stays whole."""
    if "or" not in tokens:
        return tokens
    k = tokens.index("or")
    before = [t for t in tokens[:k] if _is_name_word(t)]
    after = [t for t in tokens[k + 1 :] if _is_name_word(t)]
    if len(before) >= 2 and len(after) >= 2:
        return tokens[:k]
    return tokens


def _is_name_word(token: str) -> bool:
    return not (token in DROP or token in PREPARATIONS or _is_measure(token) or is_unit_word(token))


def _name(head: str) -> str:
    """The food's name as written, without the measure in front."""
    tokens = head.split()
    i = 0
    while i < len(tokens) - 1:
        t = tokens[i].lower().strip(".,")
        if _is_measure(t) or is_count_word(t) or t in {"of", "a", "an"}:
            i += 1
            continue
        break
    return " ".join(tokens[i:]).strip(" ,;:-")


def _preparation(tail: str) -> str | None:
    """The preparation words of the notes: "melted and cooled slightly" → "melted"."""
    found = [w for w in re.findall(r"[a-z-]+", tail.lower()) if w in NOTE_PREPARATIONS]
    return ", ".join(dict.fromkeys(found)) or None
