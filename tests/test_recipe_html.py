"""Saved web pages with schema.org Recipe data."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.errors import RecipeReadError
from bakebot.recipe import read_recipe

FIXTURES = Path(__file__).parent / "fixtures" / "recipes"


def test_schema_org_page_with_entities() -> None:
    r = read_recipe(FIXTURES / "lemon-bars.html")
    assert r.source == "html" and r.title == "Lemon & Butter Bars"
    assert r.ingredient_lines[2] == "1/4 cup confectioners' sugar"
    assert r.ingredient_ids == ("flour", "butter", "confectioners-sugar", "eggs", "lemon-juice")
    assert r.sentences[0] == "Preheat the oven to 350°F." and len(r.steps) == 3
    assert "Bake for 20 min." in r.sentences


def test_page_without_recipe_data() -> None:
    with pytest.raises(RecipeReadError, match="no schema.org Recipe data"):
        read_recipe(FIXTURES / "no-recipe.html")


@pytest.mark.slow
def test_saved_pages_are_read(html_dir: Path) -> None:
    pages = sorted(html_dir.glob("*.html"))
    assert pages, f"no pages in {html_dir}"
    complete = []
    for page in pages:
        try:
            r = read_recipe(page)
        except RecipeReadError:
            continue
        if r.title and r.ingredients and r.sentences:
            complete.append(page)
    assert len(complete) / len(pages) >= 0.98, f"{len(complete)} of {len(pages)} pages read completely"
