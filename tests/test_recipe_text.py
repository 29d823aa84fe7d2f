"""The plain-text reader: layouts, groups, steps, the corpus round trip and fuzzing."""

from __future__ import annotations

import re
from collections.abc import Iterable
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bakebot.corpus import corpus_files, load_recipe
from bakebot.errors import RecipeReadError
from bakebot.recipe import Recipe, read_recipe, read_text
from bakebot.recipe.text import _is_group_header

FIXTURES = Path(__file__).parent / "fixtures" / "recipes"


def test_headers_groups_and_numbered_steps() -> None:
    r = read_recipe(FIXTURES / "oat-squares.txt")
    assert r.source == "text" and r.title == "Honey Oat Squares"
    assert [g.header for g in r.groups] == ["For the base", "For the topping"]
    assert len(r.ingredient_lines) == 5 and not any(line.endswith(":") for line in r.ingredient_lines)
    assert r.ingredient_ids == ("rolled-oats", "butter", "brown-sugar", "honey", "walnuts")
    assert len(r.steps) == 4
    assert r.steps[1] == "Stir the oats, butter and sugar together in a bowl. Press the mixture into the pan."
    assert r.sentences[0] == "Preheat the oven to 350 F." and r.sentences[4] == "Bake for 20 min."
    assert r.gold_sentences is None


def test_no_headers_as_in_figure_4() -> None:
    r = read_recipe(FIXTURES / "butter-biscuits.txt")
    assert r.title == "Butter Biscuits"
    assert r.ingredient_ids == ("butter", "sugar", "flour", "egg", "salt")
    assert r.steps[0] == "Soften the butter." and len(r.steps) == 5


def test_markdown_and_bullets() -> None:
    r = read_recipe(FIXTURES / "cocoa-mug-cake.md")
    assert r.title == "Cocoa Mug Cake"
    assert r.ingredient_lines[0] == "4 tbsp. self-raising flour"
    assert len(r.steps) == 2 and r.sentences[-1] == "then let it stand 1 minute."


@pytest.mark.parametrize("header", ["INGREDIENTS", "ingredients:", "Ingredients"])
@pytest.mark.parametrize("steps", ["Method", "PREPARATION:", "directions", "Instructions:"])
def test_header_words_in_any_case(header: str, steps: str) -> None:
    r = read_text(f"Cake\n{header}\n2 eggs\n1 cup sugar\n{steps}\nBeat the eggs. Add the sugar.")
    assert r.ingredient_lines == ("2 eggs", "1 cup sugar")
    assert r.sentences == ("Beat the eggs.", "Add the sugar.")


def test_no_instructions_is_an_error() -> None:
    with pytest.raises(RecipeReadError, match="no instructions"):
        read_text("Cake\n2 eggs\n1 cup sugar")


def _as_text(title: str, lines: list[str], steps: tuple[str, ...]) -> str:
    numbered = [f"{n}. {s}" for n, s in enumerate(steps, 1)]
    return "\n".join([title, "", "Ingredients", *lines, "", "Instructions", *numbered])


def _squash(texts: Iterable[str]) -> list[str]:
    """The lines with their spacing normalised and a leading list mark ("▢ 1 cup water", as some
    pages print a checkbox before each ingredient) dropped, as the plain-text reader drops it."""
    return [s for s in (re.sub(r"\s+", " ", re.sub(r"^\s*[-*•·–—▢□◦]\s*", "", t)).strip() for t in texts) if s]


def test_round_trip_over_the_corpus(corpus_root: Path) -> None:
    files = list(corpus_files([corpus_root / "bakebot", corpus_root / "unlabeled"]))
    checked = 0
    for f in files:
        c = load_recipe(f)
        if not c.instructions:
            continue
        lines = [i.text for i in c.ingredients]
        r = read_text(_as_text(c.title, lines, c.instructions), str(f))
        assert r.title == c.title, f
        # a group header among the lines ("For the Yogurt Ranch:") becomes a group, not a line
        assert _squash(r.ingredient_lines) == [x for x in _squash(lines) if not _is_group_header(x)], f
        assert _squash(r.steps) == _squash(c.instructions), f
        checked += 1
    assert checked >= 100


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=400))
def test_any_text_reads_or_fails_clearly(text: str) -> None:
    try:
        r = read_text(text)
    except RecipeReadError as e:
        assert str(e).startswith("cannot read recipe <text>: ") and "\n" not in e.problem
        return
    assert isinstance(r, Recipe) and r.steps
    assert all(isinstance(s, str) and s for s in r.sentences)


lines_st = st.lists(
    st.sampled_from(["2 cups flour", "1 egg", "For the glaze:", "- 1 tsp. salt", "Mix well.", "1. Bake 10 min.", ""]),
    max_size=12,
)


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=40), lines_st)
def test_recipe_shaped_text_reads_or_fails_clearly(title: str, lines: list[str]) -> None:
    try:
        r = read_text("\n".join([title, *lines]))
    except RecipeReadError:
        return
    assert len(r.ingredients) == len(r.ingredient_lines)
    assert len(set(r.ingredient_ids)) == len(r.ingredient_ids)
