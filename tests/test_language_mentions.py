"""Where a sentence names each ingredient: full, head, modifier and line mentions, shadowing, "except"."""

from __future__ import annotations

from bakebot.language.mentions import (
    FULL,
    HEAD,
    LINE,
    MODIFIER,
    NONE,
    Mention,
    covered_positions,
    find_mentions,
    ingredient_words,
)
from bakebot.language.text import tokenize

LINES = [
    ("butter", "1 cup butter, softened"),
    ("sugar", "1 cup white sugar"),
    ("brown-sugar", "1 cup packed brown sugar"),
    ("nuts", "1 cup chopped pecans"),
    ("flour", "2 cups flour"),
    ("vanilla-extract", "1 teaspoon vanilla extract"),
    ("graham-crackers", "1 cup graham crackers, crushed"),
]
WORDS = [ingredient_words(i, t) for i, t in LINES]


def mentions(sentence: str) -> dict[str, Mention]:
    return find_mentions(tokenize(sentence), WORDS)


def test_every_ingredient_gets_an_entry_and_unnamed_ones_are_none() -> None:
    m = mentions("Preheat the oven.")
    assert set(m) == {i for i, _ in LINES}
    assert all(x.kind == NONE and x.position is None for x in m.values())


def test_full_mention_of_a_one_word_id() -> None:
    m = mentions("Soften the butter.")["butter"]
    assert m.kind == FULL
    assert m.position == 2
    assert not m.shadowed
    assert not m.after_except


def test_full_mention_of_a_two_word_id_starts_at_its_first_word() -> None:
    m = mentions("Stir in the vanilla extract.")["vanilla-extract"]
    assert m.kind == FULL
    assert m.position == 3


def test_head_noun_mention() -> None:
    assert mentions("Add the extract.")["vanilla-extract"].kind == HEAD


def test_modifier_mention() -> None:
    m = mentions("Press the graham crust into the pan.")["graham-crackers"]
    assert m.kind == MODIFIER
    assert m.position == 2


def test_line_word_mention() -> None:
    m = mentions("Stir in the pecans.")["nuts"]
    assert m.kind == LINE
    assert m.position == 3


def test_brown_sugar_shadows_sugar() -> None:
    m = mentions("Cream the butter and brown sugar.")
    assert m["brown-sugar"].kind == FULL
    assert not m["brown-sugar"].shadowed
    assert m["sugar"].shadowed


def test_plain_sugar_is_not_shadowed_and_shadows_the_head_of_brown_sugar() -> None:
    m = mentions("Add the sugar.")
    assert m["sugar"].kind == FULL
    assert not m["sugar"].shadowed
    assert m["brown-sugar"].shadowed


def test_both_sugars_named_apart_are_both_free() -> None:
    m = mentions("Add the sugar, then the brown sugar.")
    assert not m["sugar"].shadowed
    assert not m["brown-sugar"].shadowed
    assert m["sugar"].position is not None and m["brown-sugar"].position is not None
    assert m["sugar"].position < m["brown-sugar"].position


def test_a_mention_after_except_is_flagged() -> None:
    m = mentions("Add all the ingredients except the pecans and flour.")
    assert m["nuts"].after_except
    assert m["flour"].after_except


def test_a_mention_before_except_is_not_flagged() -> None:
    m = mentions("Mix the butter with everything except the flour.")
    assert not m["butter"].after_except
    assert m["flour"].after_except


def test_pre_is_the_word_before_the_mention_skipping_a_stopword() -> None:
    m = mentions("Cream the butter.")["butter"]
    assert m.pre == "cream"
    assert mentions("Butter a pan.")["butter"].pre == "^"


def test_mentions_ignore_case_and_plural() -> None:
    assert mentions("ADD THE PECAN.")["nuts"].kind == LINE
    assert mentions("Add the butters.")["butter"].kind == FULL


def test_quantity_words_of_a_line_are_not_mentions() -> None:
    m = mentions("Measure 1 cup carefully.")
    assert all(x.kind == NONE for x in m.values())


def test_covered_positions_span_full_and_head_mentions_only() -> None:
    tokens = tokenize("Beat in the brown sugar and the graham crust.")
    covered = covered_positions(tokens, WORDS)
    brown = next(t.index for t in tokens if t.word == "brown")
    assert {brown, brown + 1} <= covered
    graham = next(t.index for t in tokens if t.word == "graham")
    assert graham not in covered


def test_ingredient_words_leave_units_and_parentheses_out() -> None:
    w = ingredient_words("nuts", "1 cup (4 oz) chopped pecans")
    assert w.id_stems == ("nut",)
    assert w.head == "nut"
    assert "pecan" in w.line_stems
    assert not {"cup", "oz", "4", "1"} & set(w.line_stems)


def test_numbered_ids_drop_the_number() -> None:
    assert ingredient_words("butter-2", "2 tablespoons butter").id_stems == ("butter",)


def _found(lines: list[tuple[str, str]], sentence: str) -> dict[str, tuple[str, int | None, bool]]:
    got = find_mentions(tokenize(sentence), [ingredient_words(i, t) for i, t in lines])
    return {i: (m.kind, m.position, m.shadowed) for i, m in got.items()}


def test_an_egg_and_an_egg_yolk_are_two_ingredients() -> None:
    lines = [("egg", "1 large egg"), ("egg-yolk", "1 egg yolk")]
    assert _found(lines, "Add in egg, egg yolk and vanilla.") == {"egg": (FULL, 2, False), "egg-yolk": (FULL, 3, False)}
    # the yolks are the egg yolk's, not the egg's
    assert _found(lines, "Whisk the yolks with sugar.") == {"egg": (NONE, None, False), "egg-yolk": (HEAD, 2, False)}


def test_the_yolks_and_whites_of_listed_eggs() -> None:
    eggs = [("eggs", "3 eggs, separated"), ("sugar", "1 cup white sugar")]
    assert _found(eggs, "Whisk the yolks with sugar.")["eggs"] == (HEAD, 2, False)
    # "white" is no part of an egg here: white sugar is sugar
    assert _found(eggs, "Cream the butter and white sugar.")["eggs"] == (NONE, None, False)
    whites = [("egg-whites", "2 egg whites"), ("eggs", "2 eggs")]
    assert _found(whites, "Beat the egg whites.") == {"egg-whites": (FULL, 2, False), "eggs": (FULL, 2, True)}


def test_a_sugar_named_another_way_is_that_sugar_before_sugar_only() -> None:
    lines = [("powdered-sugar", "1 cup powdered sugar"), ("granulated-sugar", "1/2 cup granulated sugar")]
    assert _found(lines, "Sift in the icing sugar.")["powdered-sugar"] == (FULL, 3, False)
    assert _found(lines, "Beat in the confectioners' sugar.")["powdered-sugar"] == (FULL, 3, False)
    assert _found(lines, "Add the caster sugar.")["granulated-sugar"] == (FULL, 2, False)
    # the icing alone is a frosting, no sugar
    assert _found(lines, "Spread the icing on the cake.")["powdered-sugar"] == (NONE, None, False)
    assert [t.stem for t in tokenize("icing sugar, icing")] == ["powder", "sugar", "ice"]
