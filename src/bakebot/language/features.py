"""Feature functions of the log-linear model (paper 4.2 and beyond).

The score of an action sequence for a sentence is a sum over its steps plus a score for
stopping, so beam search can rank partial sequences:

    score(a_1..a_K) = sum_t w . f(sentence, s_{t-1}, a_t, context_t) + w . g(sentence, s_K, context_K)

``paper`` features are the paper's: bag-of-words crossed with the presence of each action
kind and of each action with its argument in the sequence. ``full`` adds what the paper's
errors call for: how and where the sentence names each ingredient (in full, by its head
noun, by another word of its line, shadowed by a longer name), group phrases ("the dry
ingredients", "the remaining ingredients", "nuts", "the extracts") crossed with the
ingredient's class, text order, the word that leads each clause (its verb: "Slice and
enjoy" leads with "slice" and "enjoy"), the words around each candidate number, the
kitchen state, action transitions, and what a sequence leaves unpoured when it stops.

Each step's features depend only on the sentence and a small hashable *key*, so scores
are cached per sentence and the search costs dictionary look-ups.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from bakebot.kitchen import Action, Kind, KitchenState
from bakebot.language.lexicon import CATEGORIES, CUES, LINE_WORDS, MIX_WORDS, OPENERS, STOPWORDS, WORD_CLASSES
from bakebot.language.mentions import FULL, HEAD, NONE, IngredientWords, Mention, covered_positions, find_mentions
from bakebot.language.numbers import NumberMention, temperatures, times
from bakebot.language.text import clause_leads, tokenize

FEATURE_SETS = ("paper", "full")

#: what a step's (or a stop's) features depend on, besides the sentence
Key = tuple[Any, ...]


@dataclass(frozen=True, slots=True)
class SeqContext:
    """What the features need of the sequence so far within one sentence."""

    prev: str = "^"
    seen: frozenset[Kind | Action] = frozenset()  # kinds, and actions, already in the sequence
    pours_since_mix: int = 0
    n_mix: int = 0
    anchor: int = -1  # text position of the last anchored action
    list_index: int = -1  # list position of the last unmentioned pour
    numbers_used: frozenset[int] = frozenset()
    length: int = 0
    anchors_used: frozenset[int] = frozenset()
    n_wait: int = 0
    n_human: int = 0

    def after(self, action: Action, anchor: int | None, list_index: int | None, number: int | None) -> SeqContext:
        kind = action.kind
        return SeqContext(
            prev=kind.value,
            seen=self.seen | {kind, action},
            pours_since_mix=0 if kind is Kind.MIX else self.pours_since_mix + (kind is Kind.POUR),
            n_mix=self.n_mix + (kind is Kind.MIX),
            anchor=self.anchor if anchor is None else anchor,
            list_index=self.list_index if list_index is None else list_index,
            numbers_used=self.numbers_used | ({number} if number is not None else set()),
            length=self.length + 1,
            anchors_used=self.anchors_used | ({anchor} if anchor is not None and kind is Kind.POUR else set()),
            n_wait=self.n_wait + (kind is Kind.WAIT),
            n_human=self.n_human + (kind is Kind.HUMAN),
        )


def _bucket(n: int, top: int) -> str:
    return str(n) if n < top else f"{top}+"


@dataclass
class SentenceFeatures:
    """A sentence analysed once against a recipe's ingredients; features for its steps."""

    text: str
    ingredients: list[IngredientWords]
    feature_set: str = "full"
    bow: tuple[str, ...] = field(init=False)
    mentions: dict[str, Mention] = field(init=False)
    temps: list[NumberMention] = field(init=False)
    times: list[NumberMention] = field(init=False)
    cues: tuple[str, ...] = field(init=False)
    list_pos: dict[str, int] = field(init=False)
    words: dict[str, IngredientWords] = field(init=False)
    twins: dict[str, tuple[str, ...]] = field(init=False)
    classes: tuple[str, ...] = field(init=False)
    uncovered_words: tuple[str, ...] = field(init=False)
    bigrams: tuple[str, ...] = field(init=False)
    leads: tuple[str, ...] = field(init=False)
    lead_classes: tuple[str, ...] = field(init=False)
    lead_positions: frozenset[int] = field(init=False)
    mentioned: list[tuple[int, str]] = field(init=False)
    named: frozenset[str] = field(init=False)
    pourable: frozenset[str] | None = field(init=False)
    n_mixwords: int = field(init=False)
    n_waitwords: int = field(init=False)
    _num_ctx: dict[int, tuple[str, ...]] = field(init=False)
    paper: bool = field(init=False)  # the paper's features only
    _anchors: dict[Action, tuple[int | None, int | None, int | None]] = field(init=False)
    _cache: dict[Key, tuple[str, ...]] = field(init=False)
    _static_cache: dict[Key, tuple[str, ...]] = field(init=False)
    _stop_cache: dict[Key, tuple[str, ...]] = field(init=False)
    _left_cache: dict[tuple[str, ...], tuple[str, ...]] = field(init=False)
    _fixed_cache: dict[Key, tuple[str, ...]] = field(init=False)

    def __post_init__(self) -> None:
        if self.feature_set not in FEATURE_SETS:
            raise ValueError(f"feature_set must be one of {FEATURE_SETS}, got {self.feature_set!r}")
        self.paper = self.feature_set == "paper"
        self._anchors = {}
        tokens = tokenize(self.text)
        stems = [t.stem for t in tokens]
        self.bow = tuple(sorted({s for s in stems if not s[0].isdigit()}))
        words = [s for s in stems if s.isalpha() and s not in STOPWORDS]
        self.bigrams = tuple(sorted({f"{a}_{b}" for a, b in zip(words, words[1:], strict=False)}))
        self.mentions = find_mentions(tokens, self.ingredients)
        self.temps = temperatures(self.text)
        self.times = times(self.text)
        present = set(stems)
        self.cues = tuple(c for c, (need, _) in CUES.items() if present & need)
        self.list_pos = {w.id: n for n, w in enumerate(self.ingredients)}
        self.words = {w.id: w for w in self.ingredients}
        self.twins = {
            w.id: tuple(o.id for o in self.ingredients if o.id != w.id and o.id_stems == w.id_stems)
            for w in self.ingredients
        }
        covered = covered_positions(tokens, self.ingredients)
        self.n_mixwords = sum(s in MIX_WORDS for i, s in enumerate(stems) if i not in covered)
        free = {s for i, s in enumerate(stems) if i not in covered}
        classes = [c for c, words in WORD_CLASSES.items() if free & words]
        opener = next((s for s in stems if s.isalpha()), "")
        if opener in OPENERS:
            classes.append("declarative")  # "The bread can be frozen.", "We remove them ...": no step
        self.classes = tuple(classes)
        self.n_waitwords = sum(s in WORD_CLASSES["wait"] for s in stems)
        self.uncovered_words = tuple(sorted(free & WORD_CLASSES["uncovered"]))
        lead_at = clause_leads(self.text)
        leads = {s for _, s in lead_at}
        self.leads = tuple(sorted(leads))
        self.lead_positions = frozenset(i for i, _ in lead_at)
        self.lead_classes = tuple(c for c, words in WORD_CLASSES.items() if leads & words)
        self.mentioned = sorted(
            (m.position, iid) for iid, m in self.mentions.items() if m.kind != NONE and m.position is not None
        )
        self.named = frozenset(
            iid for iid, m in self.mentions.items() if m.kind in (FULL, HEAD) and not m.shadowed
        )
        self._num_ctx = {}
        for m in (*self.temps, *self.times):
            before = [s for s in stems[max(0, m.word_index - 5) : m.word_index] if s not in STOPWORDS and s.isalpha()]
            self._num_ctx[m.word_index] = tuple(before[-3:])
        self._cache = {}
        self._static_cache = {}
        self._stop_cache = {}
        self._left_cache = {}
        self._fixed_cache = {}
        # Candidate generation: a sentence that names no group ("the dry ingredients", "the
        # rest", "the mixture") pours only what it names; the model scores among those.
        self.pourable = None if self.cues or self.paper else frozenset(i for _, i in self.mentioned)

    def temperature_values(self) -> list[int]:
        return [m.value for m in self.temps]

    def minute_values(self) -> list[int]:
        return [m.value for m in self.times]

    # -- the anchor of an action: where in the text it comes from ----------------------

    def _number(self, action: Action) -> NumberMention | None:
        if action.arg is None or action.kind not in (Kind.PREHEAT, Kind.BAKE, Kind.WAIT):
            return None
        pool = self.temps if action.kind is Kind.PREHEAT else self.times
        return next((m for m in pool if m.value == action.arg), None)

    def anchors(self, action: Action) -> tuple[int | None, int | None, int | None]:
        """(text anchor, list index of an unmentioned pour, number position)."""
        got = self._anchors.get(action)
        if got is None:
            got = self._anchors[action] = self._find_anchors(action)
        return got

    def _find_anchors(self, action: Action) -> tuple[int | None, int | None, int | None]:
        if action.kind is Kind.POUR:
            m = self._mention(str(action.arg))
            if m.kind != NONE:
                return m.position, None, None
            return None, self.list_pos.get(str(action.arg)), None
        num = self._number(action)
        if num is not None:
            return num.word_index, None, num.word_index
        return None, None, None

    # -- steps ----------------------------------------------------------------------------

    def step_key(self, state: KitchenState, action: Action, ctx: SeqContext) -> Key:
        kind = action.kind
        first = kind not in ctx.seen
        if self.paper:
            return (action, first, action not in ctx.seen)
        anchor, list_index, number = self.anchors(action)
        order = "na"
        if anchor is not None and ctx.anchor >= 0:
            order = "inc" if anchor >= ctx.anchor else "dec"
        elif list_index is not None and ctx.list_index >= 0:
            order = "linc" if list_index > ctx.list_index else "ldec"
        extra: tuple[Any, ...] = ()
        if kind is Kind.POUR:
            unused = state.unused
            twins = self.twins.get(str(action.arg), ())
            skipped = 0
            if anchor is not None:
                low = ctx.anchor
                for p, i in self.mentioned:  # named between the last anchor and this one, not poured
                    if low < p < anchor and i in unused:
                        skipped += 1
            lskip = -1
            if list_index is not None:
                lskip = 0
                low, pos = ctx.list_index, self.list_pos
                for u in unused:  # listed between the last unnamed pour and this one, not poured
                    if low < pos.get(u, -1) < list_index:
                        lskip += 1
            extra = (
                bool(twins) and any(t not in unused for t in twins),
                min(skipped, 2),
                anchor is not None and anchor in ctx.anchors_used,
                min(lskip, 2),
            )
        elif kind is Kind.WAIT:
            extra = (min(ctx.n_wait, 2),)
        elif kind is Kind.HUMAN:
            extra = (min(ctx.n_human, 2), self._named_used(state))
        elif kind is Kind.PREHEAT:
            extra = (state.preheated, state.preheated and state.oven_temp == action.arg)
        elif kind is Kind.BAKE:
            extra = (state.preheated, bool(state.bowl), state.baked)
        elif kind in (Kind.MIX, Kind.SCRAPE):
            extra = (state.mixed, bool(state.pan), min(ctx.pours_since_mix, 3), min(ctx.n_mix, 2))
        elif kind is Kind.GREASE:
            extra = (state.greased,)
        used = number in ctx.numbers_used if number is not None else None
        return (action, first, ctx.prev, order, used, min(ctx.length, 3), extra)

    def _named_used(self, state: KitchenState) -> int:
        """How many of the ingredients the sentence names are already poured (0, 1, 2 or more)."""
        return min(2, len(self.named.difference(state.unused))) if self.named else 0

    def step_features(self, key: Key) -> tuple[str, ...]:
        cached = self._cache.get(key)
        if cached is None:
            if self.paper:
                cached = self._paper_step(key)
            else:
                cached = self.static_features(self.static_key(key)) + self.context_features(key)
            self._cache[key] = cached
        return cached

    def _paper_step(self, key: Key) -> tuple[str, ...]:
        action, first_kind, first_action = key
        out: list[str] = []
        if first_kind:
            out += [f"{action.kind.value}|w={w}" for w in self.bow]
        if first_action and action.arg is not None:
            out += [f"{action}|w={w}" for w in self.bow]
        return tuple(out)

    # A ``full`` step's features are a static part, which depends only on the action (its
    # kind, and a pour's ingredient) and on whether its kind is new in the sequence (the
    # sentence's words), and a context part (previous action, text order, kitchen state).
    # The static part is the long one, so it is built and scored once per sentence.

    @staticmethod
    def static_key(key: Key) -> Key:
        """(kind, a pour's ingredient or None, whether the kind is new): what the static part depends on."""
        action, first = key[0], key[1]
        return (action.kind, str(action.arg) if action.kind is Kind.POUR else None, first)

    def static_features(self, skey: Key) -> tuple[str, ...]:
        cached = self._static_cache.get(skey)
        if cached is None:
            kind, iid, first = skey
            k = kind.value
            out = [f"{k}|bias", f"{k}|first={first}"]
            if first:
                out += [f"{k}|w={w}" for w in self.bow]
                out += [f"{k}|cls={c}" for c in self.classes]
                out += [f"{k}|lead={v}" for v in self.leads]
                out += [f"{k}|leadcls={c}" for c in self.lead_classes]
                if kind in (Kind.HUMAN, Kind.WAIT, Kind.SCRAPE):
                    out += [f"{k}|bi={b}" for b in self.bigrams]
            if iid is not None:
                out += self._pour_static(iid)
            cached = self._static_cache[skey] = tuple(out)
        return cached

    def context_features(self, key: Key) -> tuple[str, ...]:
        """The features of a ``full`` step besides its :meth:`static_features`."""
        action, first, prev, order, used, length, extra = key
        k = action.kind.value
        out = [f"{k}|prev={prev}", f"{k}|len={length}"]
        if order != "na":
            out.append(f"{k}|ord={order}")
            out.append(f"{k}|ord={order}|prev={prev}")
        if action.kind is Kind.POUR:
            twin, skipped, samepos, lskip = extra
            mk = self._mention(str(action.arg)).kind
            out += [f"pour|m={mk}|prev={prev}", f"pour|m={mk}|ord={order}", f"pour|m={mk}|twin={twin}"]
            out += [f"pour|skip={skipped}", f"pour|skip={skipped}|ord={order}", f"pour|samepos={samepos}"]
            if lskip >= 0:
                out += [f"pour|lskip={lskip}", *(f"pour|lskip={lskip}|cue={c}" for c in self.cues)]
        elif action.kind is Kind.WAIT:
            out.append(f"wait|nth={extra[0]}|nw={_bucket(self.n_waitwords, 3)}|num={action.arg is not None}")
            out += self._numbered(action, used, ())
        elif action.kind is Kind.HUMAN:
            out.append(f"human|nth={extra[0]}")
            if self.named:
                out.append(f"human|used={extra[1]}")
                out += [f"human|used={extra[1]}|lcls={c}" for c in self.lead_classes]
            out += [f"human|prev={prev}|cls={c}" for c in self.classes]
        elif action.kind in (Kind.PREHEAT, Kind.BAKE, Kind.WAIT):
            out += self._numbered(action, used, extra)
        elif action.kind in (Kind.MIX, Kind.SCRAPE):
            mixed, pan, since, nmix = extra
            mw = _bucket(self.n_mixwords, 3)
            out += [f"{k}|mixed={mixed}", f"{k}|pan={pan}", f"{k}|since={since}", f"{k}|nmix={nmix}|mw={mw}",
                    f"{k}|since={since}|mw={mw}"]
        elif action.kind is Kind.GREASE:
            out.append(f"grease|greased={extra[0]}")
        return tuple(out)

    def _mention(self, iid: str) -> Mention:
        return self.mentions.get(iid, _NO_MENTION)

    def _pour_static(self, iid: str) -> list[str]:
        m = self._mention(iid)
        w = self.words.get(iid)
        mk = m.kind
        out = [
            f"pour|m={mk}",
            f"pour|m={mk}|sh={m.shadowed}",
            f"pour|m={mk}|pre={m.pre}",
            f"pour|m={mk}|exc={m.after_except}",
            f"pour|m={mk}|mw={min(self.n_mixwords, 2)}",
            # a name where a clause's verb stands: "cream the butter", "whip the cream cheese"
            f"pour|m={mk}|verb={m.position in self.lead_positions}",
        ]
        cats = w.categories if w else frozenset()
        for c in self.cues:
            target = CUES[c][1]
            inside = "na" if target is None else str(target in cats)
            out.append(f"pour|cue={c}|in={inside}|m={mk}")
        if w is not None:
            out += [f"pour|line={lw}|m={mk}" for lw in sorted(w.line_words & LINE_WORDS)]
            if mk == NONE:
                out += [f"pour|none|cat={c}|w={b}" for c in sorted(cats) for b in self.bow if b in _CUE_WORDS]
            out.append(f"pour|head={w.head}|m={mk}")
        return out

    def _numbered(self, action: Action, used: bool | None, extra: tuple[Any, ...]) -> list[str]:
        k = action.kind.value
        num = self._number(action)
        pool = self.temps if action.kind is Kind.PREHEAT else self.times
        out: list[str] = []
        if num is None:
            out.append(f"{k}|nonum|has={_bucket(len(pool), 2)}")
        else:
            out.append(f"{k}|unit={num.unit}")
            out.append(f"{k}|nth={pool.index(num)}|of={_bucket(len(pool), 3)}")
            out.append(f"{k}|used={used}")
            out += [f"{k}|nctx={c}" for c in self._num_ctx.get(num.word_index, ())]
        if action.kind is Kind.PREHEAT:
            preheated, same = extra
            out += [f"preheat|heated={preheated}", f"preheat|same={same}"]
        elif action.kind is Kind.BAKE:
            preheated, bowl, baked = extra
            out += [f"bake|heated={preheated}", f"bake|bowl={bowl}", f"bake|baked={baked}"]
        return out

    # -- stopping -------------------------------------------------------------------------

    def stop_key(self, state: KitchenState, ctx: SeqContext) -> Key | None:
        if self.paper:
            return None
        times_used = any(m.word_index in ctx.numbers_used for m in self.times)
        temps_used = any(m.word_index in ctx.numbers_used for m in self.temps)
        return (state.unused, ctx.prev, min(ctx.length, 6), times_used, temps_used, bool(state.bowl), state.mixed,
                state.preheated, ctx.n_human > 0, ctx.n_wait > 0, Kind.SCRAPE in ctx.seen, self._named_used(state))

    def stop_features(self, state: KitchenState, ctx: SeqContext) -> tuple[str, ...]:
        return self.stop_features_for(self.stop_key(state, ctx))

    def stop_features_for(self, key: Key | None) -> tuple[str, ...]:
        if key is None:
            return ()
        cached = self._stop_cache.get(key)
        if cached is None:
            cached = self._stop_cache[key] = self.stop_fixed_features(key[1:]) + self.stop_left_features(key[0])
        return cached

    # A stop's features are those of what is left unpoured (its key's first part) and the
    # rest; each part is built once per sentence and scored apart by the search's cache.

    def stop_left_features(self, unused: tuple[str, ...]) -> tuple[str, ...]:
        """The features of the ingredients a stopping sequence leaves unpoured."""
        cached = self._left_cache.get(unused)
        if cached is not None:
            return cached
        out: list[str] = []
        for iid in unused:
            m = self._mention(iid)
            if m.kind == NONE:
                continue
            out += [f"stop|left|m={m.kind}|sh={m.shadowed}|exc={m.after_except}", f"stop|left|m={m.kind}|pre={m.pre}"]
        if self.cues:
            unused_cats = {c for iid in unused if iid in self.words for c in self.words[iid].categories}
            for c in self.cues:
                target = CUES[c][1]
                if (target is None and unused) or (target is not None and target in unused_cats):
                    out.append(f"stop|leftcue={c}")
        result = self._left_cache[unused] = tuple(out)
        return result

    def stop_fixed_features(self, fkey: Key) -> tuple[str, ...]:
        """The features of a stop besides :meth:`stop_left_features` (``fkey``: its key less ``unused``)."""
        cached = self._fixed_cache.get(fkey)
        if cached is not None:
            return cached
        prev, length, times_used, temps_used, bowl, mixed, preheated, asked, waited, scraped, used = fkey
        out = [f"stop|prev={prev}", f"stop|len={length}"]
        # what the sentence's words ask for that the sequence does not do
        for flag, name in ((asked, "human"), (waited, "wait"), (scraped, "scrape")):
            if not flag:
                out += [f"stop|no{name}|cls={c}" for c in self.classes]
                out += [f"stop|no{name}|leadcls={c}" for c in self.lead_classes]
                if name == "human":
                    out += [f"stop|nohuman|w={w}" for w in self.uncovered_words]
                    out += [f"stop|nohuman|lead={v}" for v in self.leads]
                    if self.named:
                        out.append(f"stop|nohuman|used={used}")
        if length == 0:
            out += [f"empty|w={w}" for w in self.bow]
            out += [f"empty|cls={c}" for c in self.classes]
            out += [f"empty|lead={v}" for v in self.leads]
            out += [f"empty|bi={b}" for b in self.bigrams]
        if self.times and not times_used:
            out.append("stop|time_unused")
        if self.temps and not temps_used:
            out.append(f"stop|temp_unused|heated={preheated}")
        out.append(f"stop|bowl={bowl}|mixed={mixed}|mw={min(self.n_mixwords, 2)}")
        result = self._fixed_cache[fkey] = tuple(out)
        return result


_NO_MENTION = Mention(NONE, None, "", False, False)
_CUE_WORDS = frozenset(w for need, _ in CUES.values() for w in need)

__all__ = ["CATEGORIES", "FEATURE_SETS", "SentenceFeatures", "SeqContext"]
