"""Units of ingredient lines: which words are units, and their canonical names (by ``pint``).

Kitchen counts that are no physical unit ("can", "stick", "pinch", "clove") are units of
the line too; they keep their singular spelling.

``pint`` is imported only for a unit outside the kitchen measures below: building its unit
registry takes longer than reading a whole recipe, and the measures' names are pint's own
(``tests/test_recipe_ingredients.py`` checks that pint gives each of them unchanged).
"""

from __future__ import annotations

from functools import lru_cache
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import pint

#: spellings of kitchen measures, as they appear in ingredient lines → the name pint knows
_ALIASES = {
    "c": "cup", "cup": "cup", "cups": "cup",
    "t": "teaspoon", "ts": "teaspoon", "tsp": "teaspoon", "tsps": "teaspoon", "teaspoon": "teaspoon",
    "teaspoons": "teaspoon", "teaspoonful": "teaspoon", "teaspoonfuls": "teaspoon",
    "tbsp": "tablespoon", "tbsps": "tablespoon", "tbs": "tablespoon", "tbl": "tablespoon", "tblsp": "tablespoon",
    "tbls": "tablespoon", "tablespoon": "tablespoon", "tablespoons": "tablespoon", "tablespoonful": "tablespoon",
    "oz": "ounce", "ozs": "ounce", "ounce": "ounce", "ounces": "ounce",
    "fl": "fluid_ounce", "floz": "fluid_ounce",
    "lb": "pound", "lbs": "pound", "pound": "pound", "pounds": "pound",
    "g": "gram", "gm": "gram", "gms": "gram", "gr": "gram", "gram": "gram", "grams": "gram", "gramme": "gram",
    "grammes": "gram", "kg": "kilogram", "kgs": "kilogram", "kilogram": "kilogram", "kilograms": "kilogram",
    "ml": "milliliter", "millilitre": "milliliter", "milliliter": "milliliter", "millilitres": "milliliter",
    "milliliters": "milliliter", "l": "liter", "litre": "liter", "liter": "liter", "litres": "liter",
    "liters": "liter", "dl": "deciliter", "cl": "centiliter",
    "pt": "pint", "pint": "pint", "pints": "pint", "qt": "quart", "quart": "quart", "quarts": "quart",
    "gal": "gallon", "gallon": "gallon", "gallons": "gallon",
    "inch": "inch", "inches": "inch", "in": "inch", "cm": "centimeter",
}  # fmt: skip
#: the names above: pint's canonical names of those units, so no registry is needed for them
PINT_NAMES = frozenset(_ALIASES.values())
#: counts of the kitchen that pint does not know: word → singular
_COUNTS = {
    "can": "can", "cans": "can", "tin": "tin", "tins": "tin", "jar": "jar", "jars": "jar",
    "package": "package", "packages": "package", "pkg": "package", "pkgs": "package", "packet": "packet",
    "packets": "packet", "pack": "pack", "box": "box", "boxes": "box", "bag": "bag", "bags": "bag",
    "bottle": "bottle", "envelope": "envelope", "envelopes": "envelope", "carton": "carton", "pot": "pot",
    "stick": "stick", "sticks": "stick", "pinch": "pinch", "pinches": "pinch", "dash": "dash", "dashes": "dash",
    "handful": "handful", "handfuls": "handful", "sprig": "sprig", "sprigs": "sprig", "bunch": "bunch",
    "clove": "clove", "cloves": "clove", "piece": "piece", "pieces": "piece", "slice": "slice",
    "slices": "slice", "sheet": "sheet", "sheets": "sheet", "drop": "drop", "drops": "drop", "scoop": "scoop",
    "scoops": "scoop", "sleeve": "sleeve", "rasher": "rasher", "splash": "splash", "knob": "knob",
    "dozen": "dozen", "head": "head", "heads": "head", "ear": "ear", "ears": "ear", "stalk": "stalk",
    "stalks": "stalk", "bar": "bar", "bars": "bar", "square": "square", "squares": "square",
    "bunches": "bunch", "container": "container", "containers": "container", "pc": "piece", "pcs": "piece",
    "pots": "pot", "rashers": "rasher", "tub": "tub",
}  # fmt: skip
#: counts that are also foods or parts of a food's name: a unit only where a measure says so
_AMBIGUOUS = frozenset({"clove", "cloves", "bar", "bars", "square", "squares", "head", "heads", "ear", "ears",
                        "slice", "slices", "drop", "drops", "in", "t", "c", "l", "g", "pot", "rasher"})


@lru_cache(maxsize=1)
def _registry() -> pint.UnitRegistry:
    import pint

    return pint.UnitRegistry()


def is_unit_word(word: str) -> bool:
    """Whether ``word`` (lower-case) is a measure or a kitchen count an id never keeps."""
    w = word.lower().strip(".")
    return (w in _ALIASES or w in _COUNTS) and w not in _AMBIGUOUS or w in {"g", "c", "t"}


def is_count_word(word: str) -> bool:
    """Whether ``word`` counts a food when it follows a number ("2 heads cauliflower", "1 pot yogurt")."""
    return word.lower().strip(".") in _COUNTS or is_unit_word(word)


def canonical_unit(word: str) -> str | None:
    """The unit's name: pint's for physical units (``tbsp`` → ``tablespoon``), the singular for counts."""
    w = word.lower().strip(".")
    if w in _COUNTS:
        return _COUNTS[w]
    name = _ALIASES.get(w, w)
    if name in PINT_NAMES:
        return name
    return pint_unit(name)


def pint_unit(name: str) -> str | None:
    """The canonical name pint's unit registry gives ``name``, or None if it knows no such unit."""
    import pint

    try:
        return str(_registry().parse_units(name))
    except (pint.errors.UndefinedUnitError, ValueError, AttributeError, TypeError, AssertionError):
        return None
