"""Feature functions of the log-linear model (paper 4.2 and beyond).

The score of an action sequence for a sentence is a sum over its steps plus a score for
stopping, so beam search can rank partial sequences:

    score(a_1..a_K) = sum_t w . f(sentence, s_{t-1}, a_t, context_t) + w . g(sentence, s_K, context_K)

``paper`` features are the paper's: bag-of-words crossed with the presence of each action
kind and of each action with its argument in the sequence, and, as the paper's public code
(``kitchen_features.py``) also has them, a count of the words that equal an argument's name
there ("bowl", "pan", "350": see :func:`_paper_arg_names`), which of those names the
sentence says, the last action crossed with the words, and the words that name no
argument of the sequence. ``full`` adds what the paper's
errors call for: how and where the sentence names each ingredient (in full, by its head
noun, by another word of its line, shadowed by a longer name), group phrases ("the dry
ingredients", "the remaining ingredients", "nuts", "the extracts") crossed with the
ingredient's class, text order, the word that leads each clause (its verb: "Slice and
enjoy" leads with "slice" and "enjoy"), the classes of the clause verbs a step comes after
(those between the last action placed in the text and this one: "Stir in the flour, then
fold in the oats" has a mixing verb between the flour and the oats), the words around each
candidate number, the kitchen state, action transitions, and, when a sequence stops, what
it leaves unpoured and its last action crossed with the words (as the paper's code has it).

Each step's features depend only on the sentence and a small hashable *key*, so scores
are cached per sentence and the search costs dictionary look-ups.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

from bakebot.kitchen import Action, Kind, KitchenState
from bakebot.language.lexicon import CATEGORIES, CUES, LINE_WORDS, MIX_WORDS, OPENERS, STOPWORDS, WORD_CLASSES
from bakebot.language.mentions import FULL, HEAD, NONE, IngredientWords, Mention, covered_positions, find_mentions
from bakebot.language.numbers import NumberMention, temperatures, times
from bakebot.language.text import clause_leads, tokenize

FEATURE_SETS = ("paper", "full")

#: what a step's (or a stop's) features depend on, besides the sentence
Key = tuple[Any, ...]


class SeqContext(NamedTuple):
    """What the features need of the sequence so far within one sentence.

    A named tuple rather than a frozen dataclass: one is built for every step the search
    keeps, and a tuple is built in C.
    """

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
        pour, mix = kind is Kind.POUR, kind is Kind.MIX
        return SeqContext(
            _NAME[kind],
            self.seen | {kind, action},
            0 if mix else self.pours_since_mix + pour,
            self.n_mix + mix,
            self.anchor if anchor is None else anchor,
            self.list_index if list_index is None else list_index,
            self.numbers_used if number is None else self.numbers_used | {number},
            self.length + 1,
            self.anchors_used | {anchor} if pour and anchor is not None else self.anchors_used,
            self.n_wait + (kind is Kind.WAIT),
            self.n_human + (kind is Kind.HUMAN),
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
    _lead_cls: tuple[tuple[int, tuple[str, ...]], ...] = field(init=False)  # each classed lead: position, classes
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
    _span_cache: dict[tuple[int, int], tuple[str, ...]] = field(init=False)

    def __post_init__(self) -> None:
        if self.feature_set not in FEATURE_SETS:
            raise ValueError(f"feature_set must be one of {FEATURE_SETS}, got {self.feature_set!r}")
        self.paper = self.feature_set == "paper"
        self._anchors = {}
        tokens = tokenize(self.text)
        stems = [t.stem for t in tokens]
        self.bow = tuple(sorted({s for s in stems if not s[0].isdigit()}))
        # the words as written, numbers too ("350"), for the paper's word-equals-argument features
        self.arg_words = tuple(t.word for t in tokens if t.stem not in STOPWORDS) if self.paper else ()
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
        per_lead = (
            (i, tuple(c for c, words in WORD_CLASSES.items() if v in words) + (("mix",) if v in MIX_WORDS else ()))
            for i, v in lead_at
        )
        self._lead_cls = tuple((i, cs) for i, cs in per_lead if cs)
        self.lead_classes = tuple(c for c in WORD_CLASSES if any(c in cs for _, cs in self._lead_cls))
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
        self._span_cache = {}
        # Candidate generation: a sentence that names no group ("the dry ingredients", "the
        # rest", "the mixture") pours only what it names; the model scores among those.
        self.pourable = None if self.cues or self.paper else frozenset(i for _, i in self.mentioned)

    def temperature_values(self) -> list[int]:
        return [m.value for m in self.temps]

    def minute_values(self) -> list[int]:
        return [m.value for m in self.times]

    # -- the anchor of an action: where in the text it comes from ----------------------

    def _number(self, kind: Kind, arg: Any) -> NumberMention | None:
        if arg is None or kind not in (Kind.PREHEAT, Kind.BAKE, Kind.WAIT):
            return None
        pool = self.temps if kind is Kind.PREHEAT else self.times
        return next((m for m in pool if m.value == arg), None)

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
        num = self._number(action.kind, action.arg)
        if num is not None:
            return num.word_index, None, num.word_index
        return None, None, None

    # -- steps ----------------------------------------------------------------------------

    # A ``paper`` step's key is (action, whether its kind is new, whether the action is new).
    # A ``full`` step's key is three part keys, each with features of its own, so the
    # search scores each part once per sentence and a step is three look-ups:
    #   static: (kind, a pour's ingredient or None, whether the kind is new): the sentence's
    #           words, and how it names the ingredient; the long part;
    #   order:  (kind, previous action, length, text order, the classes of the clause leads
    #           after the last anchored action: up to this step's anchor, or to the end);
    #   detail: the kind and what its features read of the kitchen state and the sequence.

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
        prev = ctx.prev
        span = self._span(ctx.anchor, _END if anchor is None else anchor) if self._lead_cls else ()
        order_key = (kind, prev, ctx.length if ctx.length < 3 else 3, order, span)
        if kind is Kind.POUR:
            iid: str = action.arg  # type: ignore[assignment]  # a pour's argument is its ingredient id
            unused = state.unused
            twins = self.twins.get(iid, ())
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
            detail: Key = (
                kind,
                self._mention(iid).kind,
                prev,
                order,
                bool(twins) and any(t not in unused for t in twins),
                skipped if skipped < 2 else 2,
                anchor is not None and anchor in ctx.anchors_used,
                lskip if lskip < 2 else 2,
            )
            return ((kind, iid, first), order_key, detail)
        used = number in ctx.numbers_used if number is not None else None
        if kind is Kind.WAIT:
            detail = (kind, action.arg, used, ctx.n_wait if ctx.n_wait < 2 else 2)
        elif kind is Kind.HUMAN:
            detail = (kind, prev, ctx.n_human if ctx.n_human < 2 else 2, self._named_used(state))
        elif kind is Kind.PREHEAT:
            detail = (kind, action.arg, used, state.preheated, state.preheated and state.oven_temp == action.arg)
        elif kind is Kind.BAKE:
            detail = (kind, action.arg, used, state.preheated, bool(state.bowl), state.baked)
        elif kind is Kind.MIX or kind is Kind.SCRAPE:
            since, nmix = ctx.pours_since_mix, ctx.n_mix
            detail = (kind, state.mixed, bool(state.pan), since if since < 3 else 3, nmix if nmix < 2 else 2)
        elif kind is Kind.GREASE:
            detail = (kind, state.greased)
        else:
            detail = (kind,)  # the 2012 corpus's no-ops: nothing of the state
        return ((kind, None, first), order_key, detail)

    def _span(self, low: int, high: int) -> tuple[str, ...]:
        """The classes of the clause leads strictly between two text positions."""
        got = self._span_cache.get((low, high))
        if got is None:
            got = tuple(sorted({c for i, cs in self._lead_cls if low < i < high for c in cs}))
            self._span_cache[(low, high)] = got
        return got

    def _named_used(self, state: KitchenState) -> int:
        """How many of the ingredients the sentence names are already poured (0, 1, 2 or more)."""
        return min(2, len(self.named.difference(state.unused))) if self.named else 0

    def step_features(self, key: Key) -> tuple[str, ...]:
        cached = self._cache.get(key)
        if cached is None:
            if self.paper:
                cached = self._paper_step(key)
            else:
                static, order, detail = key
                cached = self.static_features(static) + self.order_features(order) + self.detail_features(detail)
            self._cache[key] = cached
        return cached

    def _paper_step(self, key: Key) -> tuple[str, ...]:
        action, first_kind, first_action = key
        out: list[str] = []
        if first_kind:
            out += [f"{action.kind.value}|w={w}" for w in self.bow]
        if first_action and action.arg is not None:
            out += [f"{action}|w={w}" for w in self.bow]
        # a count, over every step, of the words that equal one of its arguments' names
        names = _paper_arg_names(action)
        out += ["arg=word"] * sum(w in names for w in self.arg_words)
        return tuple(out)

    def static_features(self, skey: Key) -> tuple[str, ...]:
        """A ``full`` step's features of the sentence's words (and of how it names a pour's ingredient)."""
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

    @staticmethod
    def order_features(okey: Key) -> tuple[str, ...]:
        """A ``full`` step's features of the previous action, the length so far and the text order."""
        kind, prev, length, order, span = okey
        k = kind.value
        out: tuple[str, ...] = (f"{k}|prev={prev}", f"{k}|len={length}")
        if order != "na":
            out += (f"{k}|ord={order}", f"{k}|ord={order}|prev={prev}")
        return out + tuple(f"{k}|span={c}|prev={prev}" for c in span)

    def detail_features(self, dkey: Key) -> tuple[str, ...]:
        """A ``full`` step's features of the kitchen state and the sequence, by kind."""
        kind = dkey[0]
        out: list[str] = []
        if kind is Kind.POUR:
            _, mk, prev, order, twin, skipped, samepos, lskip = dkey
            out += [f"pour|m={mk}|prev={prev}", f"pour|m={mk}|ord={order}", f"pour|m={mk}|twin={twin}"]
            out += [f"pour|skip={skipped}", f"pour|skip={skipped}|ord={order}", f"pour|samepos={samepos}"]
            if lskip >= 0:
                out += [f"pour|lskip={lskip}", *(f"pour|lskip={lskip}|cue={c}" for c in self.cues)]
        elif kind is Kind.WAIT:
            _, arg, used, nth = dkey
            out.append(f"wait|nth={nth}|nw={_bucket(self.n_waitwords, 3)}|num={arg is not None}")
            out += self._numbered(kind, arg, used)
        elif kind is Kind.HUMAN:
            _, prev, nth, named_used = dkey
            out.append(f"human|nth={nth}")
            if self.named:
                out.append(f"human|used={named_used}")
                out += [f"human|used={named_used}|lcls={c}" for c in self.lead_classes]
            out += [f"human|prev={prev}|cls={c}" for c in self.classes]
        elif kind is Kind.PREHEAT:
            _, arg, used, preheated, same = dkey
            out += self._numbered(kind, arg, used)
            out += [f"preheat|heated={preheated}", f"preheat|same={same}"]
        elif kind is Kind.BAKE:
            _, arg, used, preheated, bowl, baked = dkey
            out += self._numbered(kind, arg, used)
            out += [f"bake|heated={preheated}", f"bake|bowl={bowl}", f"bake|baked={baked}"]
        elif kind is Kind.MIX or kind is Kind.SCRAPE:
            _, mixed, pan, since, nmix = dkey
            k = kind.value
            mw = _bucket(self.n_mixwords, 3)
            out += [f"{k}|mixed={mixed}", f"{k}|pan={pan}", f"{k}|since={since}", f"{k}|nmix={nmix}|mw={mw}",
                    f"{k}|since={since}|mw={mw}"]
        elif kind is Kind.GREASE:
            out.append(f"grease|greased={dkey[1]}")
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

    def _numbered(self, kind: Kind, arg: Any, used: bool | None) -> list[str]:
        k = kind.value
        num = self._number(kind, arg)
        pool = self.temps if kind is Kind.PREHEAT else self.times
        if num is None:
            return [f"{k}|nonum|has={_bucket(len(pool), 2)}"]
        return [
            f"{k}|unit={num.unit}",
            f"{k}|nth={pool.index(num)}|of={_bucket(len(pool), 3)}",
            f"{k}|used={used}",
            *(f"{k}|nctx={c}" for c in self._num_ctx.get(num.word_index, ())),
        ]

    # -- stopping -------------------------------------------------------------------------

    def stop_key(self, state: KitchenState, ctx: SeqContext) -> Key:
        if self.paper:
            # the last action, and which of the sentence's words name an argument of the sequence
            names = {n for a in ctx.seen if isinstance(a, Action) for n in _paper_arg_names(a)}
            return (ctx.prev, frozenset(w for w in self.arg_words if w in names))
        times_used = any(m.word_index in ctx.numbers_used for m in self.times)
        temps_used = any(m.word_index in ctx.numbers_used for m in self.temps)
        return (state.unused, ctx.prev, min(ctx.length, 6), times_used, temps_used, bool(state.bowl), state.mixed,
                state.preheated, ctx.n_human > 0, ctx.n_wait > 0, Kind.SCRAPE in ctx.seen, self._named_used(state))

    def stop_features(self, state: KitchenState, ctx: SeqContext) -> tuple[str, ...]:
        return self.stop_features_for(self.stop_key(state, ctx))

    def stop_features_for(self, key: Key) -> tuple[str, ...]:
        cached = self._stop_cache.get(key)
        if cached is None:
            if self.paper:
                prev, named = key
                cached = (
                    *(f"last={prev}|w={w}" for w in self.bow),
                    *(f"arg={w}|arg=word" for w in sorted(named)),
                    *(f"noarg|w={w}" for w in sorted(set(self.arg_words) - named)),
                )
            else:
                cached = self.stop_fixed_features(key[1:]) + self.stop_left_features(key[0])
            self._stop_cache[key] = cached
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
        if length > 0:
            # the last action crossed with the words, as the paper's code has it for every stop
            out += [f"stop|last={prev}|w={w}" for w in self.bow]
        else:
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


#: the groups of features an ablation (``Grounder(ablate=...)``) leaves out, each by the marks
#: its feature names carry; a feature of several groups goes with any one of them
FEATURE_GROUPS: dict[str, tuple[str, ...]] = {
    "words": ("|w=",),  # the bag of words, crossed with each kind, stop and empty sequence
    "bigrams": ("|bi=",),
    "leads": ("|lead=", "|leadcls=", "|lcls="),  # the words that lead the clauses, and their classes
    "classes": ("|cls=",),  # the word classes of the sentence's free words
    "span": ("|span=",),  # the clause verbs' classes since the last anchored action
    "groups": ("|cue=", "|leftcue=", "|none|cat="),  # group phrases: "the dry ingredients", "nuts"
    "mentions": ("|m=",),  # how the sentence names a pour's ingredient, and what a stop leaves named
    "lines": ("|line=", "|head="),  # the words of a pour's ingredient line and its head noun
    "numbers": ("|unit=", "|nctx=", "|nonum", "_unused", "|of="),
    "state": ("|mixed=", "|pan=", "|heated=", "|bowl=", "|baked=", "|greased=", "|same=", "|used="),
    "order": ("|ord=", "|skip=", "|lskip=", "|samepos=", "|prev=", "|len=", "|since=", "|nmix=", "|nth="),
}


def in_groups(name: str, groups: tuple[str, ...]) -> bool:
    """Whether the feature ``name`` belongs to any of the :data:`FEATURE_GROUPS` ``groups``."""
    return any(mark in name for g in groups for mark in FEATURE_GROUPS[g])


def _paper_arg_names(action: Action) -> tuple[str, ...]:
    """The names the paper's code gives an action's arguments, which its features compare with
    the sentence's words: the bowl of a pour and a mix, the bowl and pan of a scrape, the pan
    and minutes of a bake, a preheat's degrees. An ingredient argument is named by its
    printed form there ("Ingredients [Flour]"), which no word equals, so it is left out."""
    kind, arg = action.kind, action.arg
    number = () if arg is None else (str(arg),)
    if kind is Kind.POUR or kind is Kind.MIX:
        return ("bowl",)
    if kind is Kind.SCRAPE:
        return ("bowl", "pan")
    if kind is Kind.BAKE:
        return ("pan", *number)
    if kind is Kind.PREHEAT:
        return number
    return ()


#: each kind's name (``Kind.value`` is a Python-level property; this is a dictionary look-up)
_NAME = {k: k.value for k in Kind}
#: a text position after every word: the end of the sentence
_END = 1 << 30
_NO_MENTION = Mention(NONE, None, "", False, False)
_CUE_WORDS = frozenset(w for need, _ in CUES.values() for w in need)

__all__ = ["CATEGORIES", "FEATURE_GROUPS", "FEATURE_SETS", "SentenceFeatures", "SeqContext", "in_groups"]
