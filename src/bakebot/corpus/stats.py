"""Counts over a corpus: recipes, sentences, actions by kind, coverage."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from bakebot.corpus.coverage import coverage, own_count
from bakebot.corpus.loader import CorpusRecipe


@dataclass
class CorpusStats:
    recipes: int = 0
    labelled_recipes: int = 0
    sentences: int = 0
    empty_sentences: int = 0
    unsupported: int = 0
    actions: Counter[str] = field(default_factory=Counter)
    languages: Counter[str] = field(default_factory=Counter)

    @property
    def coverage(self) -> float:
        """The share of labelled sentences the robot does alone."""
        return 1 - self.unsupported / self.sentences if self.sentences else 0.0

    def as_dict(self) -> dict[str, object]:
        return {
            "recipes": self.recipes,
            "labelled_recipes": self.labelled_recipes,
            "sentences": self.sentences,
            "empty_sentences": self.empty_sentences,
            "unsupported": self.unsupported,
            "coverage": round(self.coverage, 4),
            "actions": dict(sorted(self.actions.items())),
            "languages": dict(self.languages),
        }


def is_unsupported(recipe: CorpusRecipe, index: int) -> bool:
    """Whether gold sentence ``index`` needs the human, as its file's language counts it
    (:func:`~bakebot.corpus.coverage.own_count`: 2012, the paper's noop or grease; ours, ``human()``)."""
    return coverage([recipe.sentences[index].actions or ()], own_count(recipe)).unsupported > 0


def corpus_stats(recipes: list[CorpusRecipe]) -> CorpusStats:
    st = CorpusStats()
    for r in recipes:
        st.recipes += 1
        st.languages[r.language] += 1
        if not r.labelled:
            continue
        st.labelled_recipes += 1
        for i, s in enumerate(r.sentences):
            st.sentences += 1
            acts = s.actions or ()
            st.empty_sentences += not acts
            st.unsupported += is_unsupported(r, i)
            st.actions.update(a.kind.value for a in acts)
    return st
