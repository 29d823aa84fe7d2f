"""Corpora of annotated recipes: loading, validation and counts."""

from bakebot.corpus.loader import (
    BAKEBOT,
    BAKEBOT_2012,
    CorpusRecipe,
    Ingredient,
    LoadResult,
    Sentence,
    corpus_files,
    default_corpus,
    load_corpus,
    load_recipe,
    recipe_from_dict,
    validate,
)
from bakebot.corpus.stats import CorpusStats, corpus_stats, is_unsupported

__all__ = [
    "BAKEBOT",
    "BAKEBOT_2012",
    "CorpusRecipe",
    "CorpusStats",
    "Ingredient",
    "LoadResult",
    "Sentence",
    "corpus_files",
    "corpus_stats",
    "default_corpus",
    "is_unsupported",
    "load_corpus",
    "load_recipe",
    "recipe_from_dict",
    "validate",
]
