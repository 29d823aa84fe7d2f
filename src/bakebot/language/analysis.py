"""A sentence analysed once against a recipe's ingredients: what every feature set reads of it.

:class:`SentenceAnalysis` is a frozen value computed by :meth:`SentenceAnalysis.of`: the
words, how the sentence names each ingredient, its numbers, group cues, word classes and
clause leads. It holds no cache and knows no feature set; the feature sets
(:mod:`bakebot.language.features`) read it, and :mod:`bakebot.language.cache` keeps what
they compute.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from bakebot.kitchen import Action, Kind
from bakebot.language.lexicon import CUES, MIX_WORDS, OPENERS, STOPWORDS, WORD_CLASSES
from bakebot.language.mentions import FULL, HEAD, NONE, IngredientWords, Mention, covered_positions, find_mentions
from bakebot.language.numbers import NumberMention, temperatures, times
from bakebot.language.text import clause_leads, tokenize
from bakebot.language.wordclasses import UNKNOWN, word_class

#: an action's anchors: (text anchor, list index of an unmentioned pour, number position)
Anchors = tuple[int | None, int | None, int | None]

NO_MENTION = Mention(NONE, None, "", False, False)


@dataclass(frozen=True, eq=False)
class SentenceAnalysis:
    """What a sentence says, read once: its fields are never changed after :meth:`of`."""

    text: str
    ingredients: tuple[IngredientWords, ...]
    bow: tuple[str, ...]  # the stems, numbers left out, sorted and unique
    arg_words: tuple[str, ...]  # the words as written, numbers too ("350"), stopwords left out
    bigrams: tuple[str, ...]
    mentions: Mapping[str, Mention]
    temps: tuple[NumberMention, ...]
    times: tuple[NumberMention, ...]
    cues: tuple[str, ...]  # the group phrases of CUES the sentence has
    list_pos: Mapping[str, int]  # each ingredient's line in the list
    words: Mapping[str, IngredientWords]
    twins: Mapping[str, tuple[str, ...]]  # the other ingredients of the same id stems
    classes: tuple[str, ...]  # the word classes of the words that name no ingredient
    n_mixwords: int
    n_waitwords: int
    uncovered_words: tuple[str, ...]
    leads: tuple[str, ...]  # the words that lead a clause
    lead_positions: frozenset[int]
    lead_cls: tuple[tuple[int, tuple[str, ...]], ...]  # each classed lead: position, classes
    lead_classes: tuple[str, ...]
    mentioned: tuple[tuple[int, str], ...]  # (text position, ingredient) of the named ingredients, in text order
    named: frozenset[str]  # the ingredients named in full or by their head, not shadowed
    num_ctx: Mapping[int, tuple[str, ...]]  # the words before each number, by its word index
    # learned word classes (bakebot.language.wordclasses): of the clause leads, and of the free words
    lead_wc: tuple[str, ...]
    free_wc: tuple[str, ...]
    lead_sfx: tuple[str, ...]  # the inflection of each clause lead as written: "ing", "ed", or "base"
    line_head: frozenset[str]  # the ingredients whose line's head noun the sentence says, when not their id's
    wc_named: frozenset[str]  # the ingredients whose head noun's class a free word of the sentence has

    @classmethod
    def of(cls, text: str, ingredients: Sequence[IngredientWords]) -> SentenceAnalysis:
        ings = tuple(ingredients)
        tokens = tokenize(text)
        stems = [t.stem for t in tokens]
        words = [s for s in stems if s.isalpha() and s not in STOPWORDS]
        mentions = find_mentions(tokens, list(ings))
        temps, mins = tuple(temperatures(text)), tuple(times(text))
        present = set(stems)
        covered = covered_positions(tokens, list(ings))
        free = {s for i, s in enumerate(stems) if i not in covered}
        classes = [c for c, ws in WORD_CLASSES.items() if free & ws]
        opener = next((s for s in stems if s.isalpha()), "")
        if opener in OPENERS:
            classes.append("declarative")  # "The bread can be frozen.", "We remove them ...": no step
        lead_at = clause_leads(text)
        per_lead = (
            (i, tuple(c for c, ws in WORD_CLASSES.items() if v in ws) + (("mix",) if v in MIX_WORDS else ()))
            for i, v in lead_at
        )
        lead_cls = tuple((i, cs) for i, cs in per_lead if cs)
        num_ctx = {}
        for m in (*temps, *mins):
            before = [s for s in stems[max(0, m.word_index - 5) : m.word_index] if s not in STOPWORDS and s.isalpha()]
            num_ctx[m.word_index] = tuple(before[-3:])
        free_words = {s for i, s in enumerate(stems) if i not in covered and s.isalpha() and s not in STOPWORDS}
        free_wc = {word_class(s) for s in free_words}
        return cls(
            text=text,
            ingredients=ings,
            bow=tuple(sorted({s for s in stems if not s[0].isdigit()})),
            arg_words=tuple(t.word for t in tokens if t.stem not in STOPWORDS),
            bigrams=tuple(sorted({f"{a}_{b}" for a, b in zip(words, words[1:], strict=False)})),
            mentions=mentions,
            temps=temps,
            times=mins,
            cues=tuple(c for c, (need, _) in CUES.items() if present & need),
            list_pos={w.id: n for n, w in enumerate(ings)},
            words={w.id: w for w in ings},
            twins={w.id: tuple(o.id for o in ings if o.id != w.id and o.id_stems == w.id_stems) for w in ings},
            classes=tuple(classes),
            n_mixwords=sum(s in MIX_WORDS for i, s in enumerate(stems) if i not in covered),
            n_waitwords=sum(s in WORD_CLASSES["wait"] for s in stems),
            uncovered_words=tuple(sorted(free & WORD_CLASSES["uncovered"])),
            leads=tuple(sorted({s for _, s in lead_at})),
            lead_positions=frozenset(i for i, _ in lead_at),
            lead_cls=lead_cls,
            lead_classes=tuple(c for c in WORD_CLASSES if any(c in cs for _, cs in lead_cls)),
            mentioned=tuple(sorted(
                (m.position, iid) for iid, m in mentions.items() if m.kind != NONE and m.position is not None
            )),
            named=frozenset(iid for iid, m in mentions.items() if m.kind in (FULL, HEAD) and not m.shadowed),
            num_ctx=num_ctx,
            lead_wc=tuple(sorted({word_class(v) for _, v in lead_at})),
            free_wc=tuple(sorted(free_wc)),
            lead_sfx=tuple(sorted({_inflection(tokens[i].word) for i, _ in lead_at if i < len(tokens)})),
            line_head=frozenset(w.id for w in ings if w.line_head and w.line_head not in w.id_stems
                                and w.line_head in present),
            wc_named=frozenset(w.id for w in ings
                               if any((c := word_class(h)) != UNKNOWN and c in free_wc for h in w.heads)),
        )

    def temperature_values(self) -> list[int]:
        return [m.value for m in self.temps]

    def minute_values(self) -> list[int]:
        return [m.value for m in self.times]

    def mention(self, iid: str) -> Mention:
        return self.mentions.get(iid, NO_MENTION)

    def number(self, kind: Kind, arg: object) -> NumberMention | None:
        """The number of the text a preheat, bake or wait's argument is, if any."""
        if arg is None or kind not in (Kind.PREHEAT, Kind.BAKE, Kind.WAIT):
            return None
        pool = self.temps if kind is Kind.PREHEAT else self.times
        return next((m for m in pool if m.value == arg), None)

    def anchors(self, action: Action) -> Anchors:
        """Where in the text ``action`` comes from: (text anchor, list index of an unmentioned
        pour, number position)."""
        if action.kind is Kind.POUR:
            m = self.mention(str(action.arg))
            if m.kind != NONE:
                return m.position, None, None
            return None, self.list_pos.get(str(action.arg)), None
        num = self.number(action.kind, action.arg)
        if num is not None:
            return num.word_index, None, num.word_index
        return None, None, None


def _inflection(word: str) -> str:
    """A word's inflection class, as written: a participle ("baked", "using") or its base form."""
    if len(word) > 4 and word.endswith("ing"):
        return "ing"
    if len(word) > 3 and word.endswith("ed"):
        return "ed"
    return "base"


__all__ = ["NO_MENTION", "Anchors", "SentenceAnalysis"]
