"""Ingredient lines → kitchen ingredients, and id agreement with the corpus."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.corpus import load_corpus
from bakebot.evaluate.ids import id_agreement
from bakebot.recipe import ingredient_ids, kitchen, parse_line


@pytest.mark.parametrize(
    ("line", "iid"),
    [
        ("2 cups all-purpose flour", "flour"),
        ("1/2 cup (1 stick) unsalted butter, melted", "butter"),
        ("½ cup packed light brown sugar", "brown-sugar"),
        ("2 large eggs", "eggs"),
        ("1 teaspoon pure vanilla extract", "vanilla-extract"),
        ("2 cups confectioners' sugar", "confectioners-sugar"),
        ("1 c. sifted all purpose flour", "all-purpose-flour"),
        ("3 Tbsp. cocoa powder", "cocoa-powder"),
        ("1 (15-ounce) can chickpeas", "chickpeas"),
        ("Salt and pepper, to taste", "salt-pepper"),
        ("Zest from 2 lemons", "lemon-zest"),
        ("1 tbsp chia seeds or hemp seeds", "chia-seeds"),
        ("½ teaspoon almond or vanilla extract", "almond-vanilla-extract"),
        ("Powdered sugar for dusting (optional)", "powdered-sugar"),
        ("1 cup pumpkin purée", "pumpkin-puree"),
    ],
)
def test_derived_ids(line: str, iid: str) -> None:
    assert ingredient_ids([line]) == [iid]


def test_ids_are_unique_in_list_order() -> None:
    assert ingredient_ids(["1 cup butter", "2 tbsp butter, melted", "1 egg", "butter"]) == [
        "butter",
        "butter-2",
        "egg",
        "butter-3",
    ]


def test_ids_for_odd_lines_are_still_ids() -> None:
    for iid in ingredient_ids(["", "!!!", "12", "(optional)", "1/2"]):
        assert iid and iid == iid.lower() and " " not in iid


def test_measure_and_preparation() -> None:
    butter = parse_line("1½ sticks (¾ cup) unsalted butter, softened")
    assert butter.quantity == 1.5 and butter.unit == "stick" and butter.preparation == "softened"
    sugar = parse_line("3 Tbsp. sugar")
    assert sugar.quantity == 3 and sugar.unit == "tablespoon" and sugar.preparation is None
    flour = parse_line("200g flour")
    assert flour.quantity == 200 and flour.unit == "gram" and flour.name == "flour"
    onion = parse_line("½ red onion (thinly sliced)")
    assert onion.quantity == 0.5 and onion.unit is None and onion.preparation == "sliced"
    assert parse_line("salt").quantity is None


def test_kitchen_holds_the_lines() -> None:
    lines = ["2 cups flour", "1 cup butter, melted"]
    bowls = kitchen(lines)
    assert [b.text for b in bowls] == lines
    assert bowls[1].id == "butter" and bowls[1].preparation == "melted" and bowls[1].name == "butter"


def test_id_agreement_on_dev(corpus_root: Path) -> None:
    recipes = load_corpus([corpus_root / "bakebot" / "dev"], check=False).recipes
    score = id_agreement(recipes)
    assert score.lines == sum(len(r.ingredients) for r in recipes)
    assert score.lines - score.matched == len(score.mismatches)
    assert score.share >= 0.85


def test_the_kitchen_measures_names_are_pints_own() -> None:
    from bakebot.recipe.units import PINT_NAMES, canonical_unit, pint_unit

    assert len(PINT_NAMES) > 10
    assert {name: pint_unit(name) for name in PINT_NAMES} == {name: name for name in PINT_NAMES}
    # a unit outside the kitchen measures is pint's to name; a word pint does not know is no unit
    assert canonical_unit("mm") == pint_unit("mm") == "millimeter"
    assert canonical_unit("flour") is None
