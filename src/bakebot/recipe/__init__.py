"""Reading recipes: plain text, saved web pages and corpus files, into one :class:`Recipe` value.

- :func:`read_recipe` / :func:`read_text`: any source, chosen by content;
- :func:`ingredient_ids`, :func:`kitchen`, :func:`parse_line`: ingredient lines → kitchen ingredients;
- :func:`split_sentences`: instruction steps → sentences;
- :func:`evaluate_segmentation`, :func:`id_agreement`: scores against the corpus.
"""

from bakebot.recipe.id_eval import IdAgreement, IdMismatch, id_agreement
from bakebot.recipe.ingredients import ParsedLine, derive_id, ingredient_ids, kitchen, parse_line
from bakebot.recipe.model import CORPUS, HTML, TEXT, IngredientGroup, KitchenIngredient, Recipe
from bakebot.recipe.reader import MAX_PAGE_BYTES, MAX_TEXT_BYTES, detect, read_bytes, read_recipe, read_text
from bakebot.recipe.segmentation_eval import SegmentationCase, SegmentationScore, evaluate_segmentation
from bakebot.recipe.sentences import split_sentences

__all__ = [
    "CORPUS",
    "HTML",
    "MAX_PAGE_BYTES",
    "MAX_TEXT_BYTES",
    "TEXT",
    "IdAgreement",
    "IdMismatch",
    "IngredientGroup",
    "KitchenIngredient",
    "ParsedLine",
    "Recipe",
    "SegmentationCase",
    "SegmentationScore",
    "derive_id",
    "detect",
    "evaluate_segmentation",
    "id_agreement",
    "ingredient_ids",
    "kitchen",
    "parse_line",
    "read_bytes",
    "read_recipe",
    "read_text",
    "split_sentences",
]
