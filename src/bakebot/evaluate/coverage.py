"""Coverage of the corpora under each capability profile (paper 5.3), for ``bakebot experiments``.

The one definition of coverage, and the rules of what the robot does alone, are in
:mod:`bakebot.corpus.coverage`; this module counts the corpora with them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from bakebot.corpus import CorpusRecipe
from bakebot.corpus.coverage import (
    Coverage,
    DoneAlone,
    by_profile,
    coverage,
    gold_sentences,
    not_human,
    own_count,
    paper_count,
)

#: the corpora whose coverage ``bakebot experiments`` counts, as folders under the corpus root
COVERAGE_CORPORA = ("bakebot-2012", "bakebot/train", "bakebot/dev")
PROFILES = ("paper", "extended")


def coverage_by_corpus(
    corpora: Mapping[str, Sequence[CorpusRecipe]], profiles: Sequence[str] = PROFILES
) -> dict[str, Any]:
    """Coverage of each corpus's gold under each capability profile (and the paper's count for the 2012 corpus)."""
    from bakebot.plan import load_profile

    rules = {p: by_profile(load_profile(p).primitives) for p in profiles}
    out: dict[str, Any] = {}
    for name, recipes in corpora.items():
        gold = gold_sentences(recipes)
        out[name] = {p: coverage(gold, rule).as_dict() for p, rule in rules.items()}
        if name == "bakebot-2012":
            out[name]["paper_definition"] = coverage(gold, paper_count).as_dict(empty=False)
    return out


__all__ = [
    "COVERAGE_CORPORA",
    "PROFILES",
    "Coverage",
    "DoneAlone",
    "by_profile",
    "coverage",
    "coverage_by_corpus",
    "gold_sentences",
    "not_human",
    "own_count",
    "paper_count",
]
