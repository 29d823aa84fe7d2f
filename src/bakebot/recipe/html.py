"""Saved recipe web pages: the schema.org Recipe data, read offline by ``recipe-scrapers``.

Any site is read (``supported_only=False``): a site ``recipe-scrapers`` knows gets its own
scraper, any other the generic schema.org reader. The page's address, which picks the
scraper, comes from its canonical link or ``og:url``, else from a file name that starts
with a domain (``site.com-recipe-name.html``). HTML entities left in the data are decoded.
"""

from __future__ import annotations

import html as htmllib
import re
from pathlib import Path

from recipe_scrapers import scrape_html

from bakebot.errors import RecipeReadError
from bakebot.recipe.ingredients import kitchen
from bakebot.recipe.model import HTML, IngredientGroup, Recipe
from bakebot.recipe.text import MAX_INGREDIENT_LINES, parse_text

_CANONICAL = re.compile(r"<link[^>]{0,300}?rel=[\"']canonical[\"'][^>]{0,300}?>", re.IGNORECASE)
_OG_URL = re.compile(r"<meta[^>]{0,300}?property=[\"']og:url[\"'][^>]{0,300}?>", re.IGNORECASE)
_HREF = re.compile(r"(?:href|content)=[\"'](https?://[^\"'\s]{1,500})[\"']", re.IGNORECASE)
_DOMAIN_NAME = re.compile(r"^((?:[a-z0-9-]{1,63}\.){1,4}[a-z]{2,12})-", re.IGNORECASE)
_TAG = re.compile(r"<[^<>]{0,2000}>")
_FALLBACK_URL = "https://recipe.invalid/"


def parse_html(page: str, name: str = "<html>") -> Recipe:
    """Read the recipe data of a saved page; raises :class:`RecipeReadError` when there is none."""
    url = page_url(page, name)
    try:
        scraper = scrape_html(page, org_url=url, supported_only=False)
    except Exception as e:  # recipe-scrapers raises its own and parser errors for pages without data
        raise RecipeReadError(name, f"no schema.org Recipe data in the page ({type(e).__name__})") from None
    title = _field(scraper.title)
    lines = tuple(x for x in (_clean(i) for i in _list(scraper.ingredients)) if x)
    if len(lines) > MAX_INGREDIENT_LINES:
        raise RecipeReadError(name, f"more than {MAX_INGREDIENT_LINES} ingredient lines: this is no recipe")
    groups = _groups(scraper, lines)
    steps = tuple(x for x in (_clean(s) for s in _steps(scraper)) if x)
    if not title and not lines and not steps:
        raise RecipeReadError(name, "no schema.org Recipe data in the page (no title, ingredients or steps)")
    if not steps:
        raise RecipeReadError(name, "the page's recipe data has no instructions")
    return Recipe(
        title=title,
        ingredient_lines=lines,
        steps=steps,
        source=HTML,
        path=name,
        groups=groups,
        ingredients=kitchen(lines),
    )


def page_url(page: str, name: str) -> str:
    """The page's own address, or one made from a file name that starts with a domain."""
    head = page[:200_000]
    for pattern in (_CANONICAL, _OG_URL):
        tag = pattern.search(head)
        if tag:
            href = _HREF.search(tag.group(0))
            if href:
                return htmllib.unescape(href.group(1))
    m = _DOMAIN_NAME.match(Path(name).name)
    if m:
        return f"https://{m.group(1)}/"
    return _FALLBACK_URL


def _clean(text: object) -> str:
    """Entities decoded (twice: pages often escape ``&amp;amp;``), tags dropped, white space made plain."""
    s = htmllib.unescape(htmllib.unescape(str(text)))
    s = _TAG.sub(" ", s).replace("\u00a0", " ")
    return re.sub(r"\s+", " ", s).strip()


def _field(getter: object) -> str:
    try:
        value = getter() if callable(getter) else getter
    except Exception:  # a field the page does not give
        return ""
    return _clean(value) if value else ""


def _list(getter: object) -> list[object]:
    try:
        value = getter() if callable(getter) else getter
    except Exception:  # a field the page does not give
        return []
    return list(value) if isinstance(value, list | tuple) else []


def _steps(scraper: object) -> list[object]:
    steps = _list(getattr(scraper, "instructions_list", None))
    if steps:
        return steps
    text = _field(getattr(scraper, "instructions", None))
    if not text:
        return []
    try:
        return list(parse_text(f"x\nInstructions\n{text}").steps)
    except RecipeReadError:
        return []


def _groups(scraper: object, lines: tuple[str, ...]) -> tuple[IngredientGroup, ...]:
    out: list[IngredientGroup] = []
    for g in _list(getattr(scraper, "ingredient_groups", None)):
        members = tuple(x for x in (_clean(i) for i in getattr(g, "ingredients", []) or []) if x)
        header = _clean(getattr(g, "purpose", None) or "")
        if members:
            out.append(IngredientGroup(header, members))
    if not out or sum(len(g.lines) for g in out) != len(lines):
        return (IngredientGroup("", lines),) if lines else ()
    return tuple(out)
