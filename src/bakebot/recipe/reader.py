"""One reader for every source: plain text, saved web pages and corpus files.

The source is chosen by the content, not the file name: a JSON object with
``ingredients``, ``instructions`` or ``sentences`` is a corpus file (other JSON is a
page's data, as some sites serve it); markup (``<!doctype``, ``<html``, ``<head``,
``<body``, schema.org data) is a web page; anything else is plain text.

Limits, so that no input can make the reader hang or eat the memory: a file larger than
:data:`MAX_PAGE_BYTES` (4 MB) is refused unread; a page may use all of it, a text or
corpus file at most :data:`MAX_TEXT_BYTES` (2 MB). A file with NUL bytes or mostly
control characters is binary and refused; so is an ingredient list of more than 500
lines. Every refusal is a :class:`RecipeReadError`.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from bakebot.errors import RecipeReadError
from bakebot.recipe.corpus_file import parse_corpus
from bakebot.recipe.model import Recipe
from bakebot.recipe.text import parse_text

MAX_TEXT_BYTES = 2 * 1024 * 1024
MAX_PAGE_BYTES = 4 * 1024 * 1024

_MARKUP = re.compile(r"<!doctype\s+html|<html[\s>]|<head[\s>]|<body[\s>]|<script[^>]{0,200}ld\+json", re.IGNORECASE)


def read_recipe(path: str | Path) -> Recipe:
    """Read a recipe file of any source; raises :class:`RecipeReadError` naming the file and the problem."""
    p = Path(path)
    name = str(p)
    try:
        with p.open("rb") as f:
            raw = f.read(MAX_PAGE_BYTES + 1)
    except IsADirectoryError:
        raise RecipeReadError(name, "it is a folder, not a file") from None
    except OSError as e:
        raise RecipeReadError(name, e.strerror or str(e)) from None
    if len(raw) > MAX_PAGE_BYTES:
        raise RecipeReadError(name, f"the file is larger than {MAX_PAGE_BYTES // (1024 * 1024)} MB")
    recipe = read_bytes(raw, name)
    if not recipe.title:
        return _titled(recipe, p.stem)
    return recipe


def read_bytes(raw: bytes, name: str = "<bytes>") -> Recipe:
    """Read a recipe from the bytes of a file (the checks of :func:`read_recipe` but the size on disk)."""
    if not raw.strip():
        raise RecipeReadError(name, "the file is empty")
    if _is_binary(raw):
        raise RecipeReadError(name, "the file is binary, not text, HTML or JSON")
    text = raw.decode("utf-8", errors="replace").lstrip("\ufeff")
    kind = detect(text)
    if kind != "html" and len(raw) > MAX_TEXT_BYTES:
        raise RecipeReadError(name, f"a {kind} file larger than {MAX_TEXT_BYTES // (1024 * 1024)} MB is refused")
    if kind == "corpus":
        try:
            data = json.loads(text)
        except json.JSONDecodeError as e:
            raise RecipeReadError(name, f"bad JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
        if _is_corpus(data):
            return parse_corpus(data, name)
        kind = "html"  # the JSON data of a web page (some sites serve their recipes so)
    if kind == "html":
        from bakebot.recipe.html import parse_html  # recipe-scrapers, imported only for a web page

        return parse_html(text, name)
    return parse_text(text, name)


def read_text(text: str, name: str = "<text>") -> Recipe:
    """Read a recipe given as a string (plain text, a page or corpus JSON, chosen by content)."""
    if len(text) > MAX_PAGE_BYTES:
        raise RecipeReadError(name, f"the text is longer than {MAX_PAGE_BYTES // (1024 * 1024)} MB")
    if "\x00" in text:
        raise RecipeReadError(name, "the text is binary (it holds NUL characters)")
    return read_bytes(text.encode("utf-8", errors="replace"), name)


def detect(text: str) -> str:
    """``"corpus"`` (a JSON object), ``"html"`` (markup) or ``"text"``."""
    head = text.lstrip()[:4096]
    if head.startswith("{"):
        return "corpus"
    if head.startswith("<") or _MARKUP.search(head):
        return "html"
    return "text"


def _is_corpus(data: object) -> bool:
    return isinstance(data, dict) and ("ingredients" in data or "sentences" in data or "instructions" in data)


def _is_binary(raw: bytes) -> bool:
    sample = raw[:8192]
    if b"\x00" in sample:
        return True
    control = sum(1 for b in sample if b < 32 and b not in (9, 10, 12, 13))
    if control > len(sample) // 20:
        return True
    try:
        sample.decode("utf-8")
    except UnicodeDecodeError as e:
        # a cut in the middle of a character at the end of the sample is fine
        if e.start < len(sample) - 4:
            return _mostly_undecodable(sample)
    return False


def _mostly_undecodable(sample: bytes) -> bool:
    text = sample.decode("utf-8", errors="replace")
    return text.count("\ufffd") > len(text) // 20


def _titled(recipe: Recipe, title: str) -> Recipe:
    from dataclasses import replace

    return replace(recipe, title=title)
