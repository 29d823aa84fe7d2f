"""Reading recipes: plain text, saved web pages and corpus files, into one :class:`Recipe` value.

- :func:`read_recipe` / :func:`read_text`: any source, chosen by content;
- :func:`ingredient_ids`, :func:`kitchen`, :func:`parse_line`: ingredient lines → kitchen ingredients;
- :func:`split_sentences`: instruction steps → sentences.

Their scores against the corpus are in :mod:`bakebot.evaluate`.
"""

from bakebot.recipe.ingredients import ParsedLine, derive_id, ingredient_ids, kitchen, parse_line
from bakebot.recipe.model import CORPUS, HTML, TEXT, IngredientGroup, KitchenIngredient, Recipe
from bakebot.recipe.reader import MAX_PAGE_BYTES, MAX_TEXT_BYTES, detect, read_bytes, read_recipe, read_text
from bakebot.recipe.sentences import split_sentences

__all__ = [
    "CORPUS",
    "HTML",
    "MAX_PAGE_BYTES",
    "MAX_TEXT_BYTES",
    "TEXT",
    "IngredientGroup",
    "KitchenIngredient",
    "ParsedLine",
    "Recipe",
    "derive_id",
    "detect",
    "ingredient_ids",
    "kitchen",
    "parse_line",
    "read_bytes",
    "read_recipe",
    "read_text",
    "split_sentences",
]
