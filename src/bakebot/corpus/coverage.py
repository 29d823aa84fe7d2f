"""Coverage: the share of sentences whose actions the robot does alone (paper 5.3).

:func:`coverage` is the one definition; what differs between its uses is only which kinds
of action the robot does alone:

- :func:`by_profile`: a capability profile's primitives (``human()`` never), on the gold;
- :func:`paper_count`: the paper's own count on the 2012 corpus (``noop`` and ``grease`` unsupported);
- :func:`not_human`: everything but ``human()``, as ``bakebot corpus stats`` counts a corpus in
  our language and the model's scores count gold and predicted actions.

A sentence without actions counts as done alone.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from bakebot.corpus.loader import BAKEBOT_2012, CorpusRecipe
from bakebot.kitchen import Action, Kind

#: what the paper counted as unsupported in the 2012 corpus
UNSUPPORTED_2012 = frozenset({Kind.NOOP, Kind.GREASE})

#: whether the robot does an action of a kind alone
DoneAlone = Callable[[Kind], bool]

#: the corpora whose coverage ``bakebot experiments`` counts, as folders under the corpus root
COVERAGE_CORPORA = ("bakebot-2012", "bakebot/train", "bakebot/dev")
PROFILES = ("paper", "extended")


def not_human(kind: Kind) -> bool:
    """Everything but ``human()``."""
    return kind is not Kind.HUMAN


def paper_count(kind: Kind) -> bool:
    """The paper's count on the 2012 corpus: a sentence with ``noop`` or ``grease`` is unsupported."""
    return kind not in UNSUPPORTED_2012


def by_profile(primitives: frozenset[str]) -> DoneAlone:
    """The robot with ``primitives`` does an action of their kinds alone (``human()`` never)."""
    return lambda kind: kind is not Kind.HUMAN and kind.value in primitives


@dataclass(frozen=True, slots=True)
class Coverage:
    """How many sentences the robot does alone, and the kinds of action the rest lack."""

    sentences: int
    alone: int
    empty_sentences: int
    #: unsupported sentences by each kind the robot lacks (a sentence lacking two kinds counts under both)
    unsupported_kinds: tuple[tuple[str, int], ...]

    @property
    def unsupported(self) -> int:
        return self.sentences - self.alone

    @property
    def share(self) -> float:
        return self.alone / self.sentences if self.sentences else 0.0

    def as_dict(self, empty: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {
            "sentences": self.sentences,
            "alone": self.alone,
            "unsupported": self.unsupported,
            "coverage": round(self.share, 4),
            "empty_sentences": self.empty_sentences,
            "unsupported_kinds": dict(self.unsupported_kinds),
        }
        if not empty:
            del out["empty_sentences"]
        return out


def coverage(sentences: Iterable[Sequence[Action]], done_alone: DoneAlone) -> Coverage:
    """The coverage of ``sentences`` (each its actions) by a robot that does the kinds ``done_alone`` accepts."""
    n = alone = empty = 0
    kinds: Counter[str] = Counter()
    for actions in sentences:
        n += 1
        empty += not actions
        missing = {a.kind.value for a in actions if not done_alone(a.kind)}
        alone += not missing
        kinds.update(missing)
    return Coverage(n, alone, empty, tuple(kinds.most_common()))


def own_count(recipe: CorpusRecipe) -> DoneAlone:
    """How a corpus file's own language counts: the paper's count for a 2012 file, else everything but ``human()``."""
    return paper_count if recipe.language == BAKEBOT_2012 else not_human


def gold_sentences(recipes: Iterable[CorpusRecipe]) -> list[Sequence[Action]]:
    """The gold actions of every sentence of the labelled ``recipes``, in order."""
    return [s.actions or () for r in recipes if r.labelled for s in r.sentences]
