"""Plain-text recipes: a title line, an ingredient list, then the instructions.

Two layouts are read:

- with headers ("Ingredients", "Instructions", "Directions", "Method", "Preparation",
  "Steps", in any case, with or without a colon or a Markdown ``#``);
- without them, as in Figure 4 of the paper: the title, then the lines that look like
  ingredient lines (a quantity in front, or a short noun phrase with no final period),
  then the instructions from the first line that reads like a sentence.

Steps may be numbered ("1.", "2)", "Step 3:") or bulleted ("-", "*", "•"); with numbers,
a line without one continues the step before it. Section headers inside the ingredient
list ("For the frosting:") start a group; they are not ingredients.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from bakebot.errors import RecipeReadError
from bakebot.recipe.ingredients import kitchen
from bakebot.recipe.model import TEXT, IngredientGroup, Recipe

_INGREDIENTS_HEADER = re.compile(r"^#{0,6}\s*(?:the\s+)?ingredients?\s*(?:list)?\s*:?\s*$", re.IGNORECASE)
_STEPS_HEADER = re.compile(
    r"^#{0,6}\s*(?:instructions?|directions?|method|preparation|steps|how to make it)\s*:?\s*$", re.IGNORECASE
)
_STEP_MARK = re.compile(r"^(?:step\s*\d{1,3}\s*[:.)-]?|\d{1,3}\s*[.)]|\d{1,3}\s+-)\s*", re.IGNORECASE)
_BULLET = re.compile(r"^[-*•·–—▢□◦]\s*")
_QUANTITY_FRONT = re.compile(
    r"^(?:\d|[½⅓⅔¼¾⅕⅖⅗⅘⅙⅚⅛⅜⅝⅞]|a\s|an\s|one\s|two\s|three\s|half\s|pinch\s|dash\s)", re.IGNORECASE
)
_GROUP_HEADER = re.compile(r"^(?:for\s+(?:the\s+)?)?[A-Za-z][\w '’&/-]{0,50}:$", re.IGNORECASE)
_FOR_THE = re.compile(r"^for\s+(?:the\s+)?[a-z][\w '’&/-]{0,50}$", re.IGNORECASE)

def _words(text: str) -> frozenset[str]:
    return frozenset(text.split())


#: words an instruction opens with
_VERBS = _words(
    """
    add allow arrange bake beat blend boil break bring brush butter chill chop coat combine cook cool cover
    cream crumble cut decorate dip dissolve divide drain drizzle drop dust fill flatten flip fold form freeze
    frost garnish gently grate grease heat in knead layer leave let line make mash measure melt microwave mix
    oil on once open place pour preheat pre-heat prepare press put refrigerate reduce remove repeat rinse
    roll rub scoop scrape season serve set shape sift simmer slice soak soften spoon spray spread sprinkle
    squeeze stir store strain take then to top toss transfer turn using wash when whip whisk while with wrap
    """
)


#: a longer ingredient list is refused (each line costs a parse)
MAX_INGREDIENT_LINES = 500


@dataclass(frozen=True, slots=True)
class _Parts:
    title: str
    groups: tuple[IngredientGroup, ...]
    steps: tuple[str, ...]


def parse_text(text: str, name: str = "<text>") -> Recipe:
    """Read a plain-text recipe; raises :class:`RecipeReadError` when it has no instructions."""
    parts = _parse(text, name)
    lines = tuple(line for g in parts.groups for line in g.lines)
    return Recipe(
        title=parts.title,
        ingredient_lines=lines,
        steps=parts.steps,
        source=TEXT,
        path=name,
        groups=parts.groups,
        ingredients=kitchen(lines),
    )


def _parse(text: str, name: str) -> _Parts:
    lines = [line.strip() for line in text.replace("\r\n", "\n").replace("\r", "\n").split("\n")]
    lines = [line for line in lines if line]
    if not lines:
        raise RecipeReadError(name, "the text is empty")
    ing_at = next((i for i, line in enumerate(lines) if _INGREDIENTS_HEADER.match(line)), None)
    steps_at = next((i for i, line in enumerate(lines) if _STEPS_HEADER.match(line) and i > (ing_at or -1)), None)
    if ing_at is not None or steps_at is not None:
        title_lines = lines[: min(i for i in (ing_at, steps_at) if i is not None)]
        if steps_at is None:
            ing_block, step_block = _split_by_shape(lines[ing_at + 1 :] if ing_at is not None else [])
        else:
            ing_block = lines[ing_at + 1 : steps_at] if ing_at is not None else []
            step_block = lines[steps_at + 1 :]
            if ing_at is None and title_lines:
                # "Title / lines... / Instructions": the ingredients have no header of their own.
                title_lines, ing_block = title_lines[:1], title_lines[1:]
    else:
        title_lines = lines[:1]
        ing_block, step_block = _split_by_shape(lines[1:])
    if len(ing_block) > MAX_INGREDIENT_LINES:
        raise RecipeReadError(name, f"more than {MAX_INGREDIENT_LINES} ingredient lines: this is no recipe")
    title = _title(title_lines, name)
    steps = _steps(step_block)
    if not steps:
        raise RecipeReadError(name, "no instructions found (expected steps after the ingredient list)")
    return _Parts(title, _groups(ing_block), steps)


def _title(lines: list[str], name: str) -> str:
    for line in lines:
        cleaned = line.lstrip("#").strip()
        if cleaned:
            return cleaned
    return ""


def _split_by_shape(lines: list[str]) -> tuple[list[str], list[str]]:
    """Without a steps header: ingredient lines run until the first line that reads like an instruction."""
    for i, line in enumerate(lines):
        if looks_like_instruction(line):
            return lines[:i], lines[i:]
    return lines, []


def looks_like_instruction(line: str) -> bool:
    """A numbered line, or a sentence: ends with a period, opens with a verb, or is long."""
    if _STEP_MARK.match(line) and not _QUANTITY_FRONT.match(_STEP_MARK.sub("", line, count=1)):
        return True
    body = _BULLET.sub("", line)
    if _QUANTITY_FRONT.match(body) and len(body.split()) <= 16:
        return False
    if _is_group_header(body):
        return False
    words = body.split()
    first = words[0].lower().strip(",.:;") if words else ""
    if first in _VERBS and len(words) >= 2:
        return True
    return body.endswith((".", "!", "?")) or len(words) > 14


def _is_group_header(line: str) -> bool:
    return bool(_GROUP_HEADER.match(line) or _FOR_THE.match(line)) and not _QUANTITY_FRONT.match(line)


def _groups(lines: list[str]) -> tuple[IngredientGroup, ...]:
    groups: list[IngredientGroup] = []
    header, current = "", list[str]()
    for raw in lines:
        line = _BULLET.sub("", raw).strip()
        if not line:
            continue
        if _is_group_header(line):
            if current or header:
                groups.append(IngredientGroup(header, tuple(current)))
            header, current = line.rstrip(":").strip(), []
            continue
        current.append(line)
    if current or header:
        groups.append(IngredientGroup(header, tuple(current)))
    return tuple(g for g in groups if g.lines or g.header)


def _steps(lines: list[str]) -> tuple[str, ...]:
    numbered = any(_STEP_MARK.match(line) for line in lines)
    steps: list[str] = []
    for line in lines:
        if numbered:
            if _STEP_MARK.match(line):
                body = _STEP_MARK.sub("", line, count=1).strip()
                if body:
                    steps.append(body)
                else:
                    steps.append("")  # "Step 1" alone on its line: the text follows
            elif steps:
                steps[-1] = f"{steps[-1]} {line}".strip()
            else:
                steps.append(line)
        else:
            body = _BULLET.sub("", line).strip()
            if body:
                steps.append(body)
    return tuple(s for s in steps if s)
