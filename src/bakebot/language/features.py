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

Each feature set is a class behind the :class:`FeatureSet` protocol, chosen by name from
:data:`FEATURE_SETS`; it reads a :class:`~bakebot.language.analysis.SentenceAnalysis`. Each
step's features depend only on the sentence and a small hashable *key*, so features and
scores are cached per sentence (:mod:`bakebot.language.cache`) and the search costs
dictionary look-ups.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from dataclasses import dataclass
from typing import Any, ClassVar, NamedTuple, Protocol

from bakebot.errors import ModelError
from bakebot.kitchen import Action, Kind, KitchenState
from bakebot.language.analysis import Anchors, SentenceAnalysis
from bakebot.language.lexicon import CATEGORIES, CUES, LINE_WORDS
from bakebot.language.mentions import NONE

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


#: the features of one part of a step or a stop, from that part's key
PartFeatures = Callable[[Key], tuple[str, ...]]


class FeatureSet(Protocol):
    """What the search and the training need of a feature set, for one analysed sentence.

    A step's (and a stop's) key is a tuple of *parts*, one key per function of
    :meth:`step_parts` (:meth:`stop_parts`); a part's features depend only on its key and
    the sentence, so :mod:`bakebot.language.cache` computes and scores each part once per
    sentence. A step's features are its parts' features in order, and so are a stop's.

    ``version`` names what the features mean: bump it by hand whenever a change makes any
    feature of the set mean something else (another name, another value, a new or a dropped
    feature, another analysis of the words they read), so that a model trained before is
    known to be stale; a change that leaves every feature of every sentence as it was (a
    refactor, a faster cache) leaves it alone. The model file records it
    (:meth:`bakebot.language.model.Grounder.to_dict`).
    """

    name: ClassVar[str]
    version: ClassVar[int]
    #: whether a sentence's search depth grows with the ingredients left to pour
    grows_depth: ClassVar[bool]
    #: whether the word features get ``lexical_l2`` times the L2 penalty of the others
    lexical_penalty: ClassVar[bool]
    #: the step parts whose features do not depend on the sentence (scored once per recipe)
    shared_step_parts: ClassVar[frozenset[int]]

    def __init__(self, sentence: SentenceAnalysis) -> None: ...

    @property
    def sentence(self) -> SentenceAnalysis:
        """The sentence the features read."""
        ...

    def pourable(self) -> frozenset[str] | None:
        """The ingredients the sentence can pour, or ``None`` for all of them."""
        ...

    def step_key(
        self, state: KitchenState, action: Action, ctx: SeqContext, anchors: Anchors, memo: dict[Hashable, Any]
    ) -> tuple[Key, ...]:
        """The key of a step, one part per :meth:`step_parts`; ``anchors`` are the action's
        (:meth:`SentenceAnalysis.anchors`), ``memo`` a table the sentence's cache keeps for
        the feature set's own intermediate values."""
        ...

    def step_parts(self) -> tuple[PartFeatures, ...]: ...

    def stop_key(self, state: KitchenState, ctx: SeqContext) -> tuple[Key, ...]: ...

    def stop_parts(self) -> tuple[PartFeatures, ...]: ...


@dataclass(frozen=True)
class PaperFeatures:
    """The paper's features: the words crossed with each action kind and each action with its
    argument the first time the sequence has them, the count of words that equal an argument's
    name; when stopping, the last action crossed with the words, which argument names the
    sentence says, and the words that name none."""

    name: ClassVar[str] = "paper"
    version: ClassVar[int] = 1
    grows_depth: ClassVar[bool] = False
    lexical_penalty: ClassVar[bool] = False
    shared_step_parts: ClassVar[frozenset[int]] = frozenset()

    sentence: SentenceAnalysis

    def pourable(self) -> frozenset[str] | None:
        return None

    # A step's key is one part: (action, whether its kind is new, whether the action is new).

    def step_key(
        self, state: KitchenState, action: Action, ctx: SeqContext, anchors: Anchors, memo: dict[Hashable, Any]
    ) -> tuple[Key, ...]:
        return ((action, action.kind not in ctx.seen, action not in ctx.seen),)

    def step_parts(self) -> tuple[PartFeatures, ...]:
        return (self.step_features,)

    def step_features(self, key: Key) -> tuple[str, ...]:
        action, first_kind, first_action = key
        bow = self.sentence.bow
        out: list[str] = []
        if first_kind:
            out += [f"{action.kind.value}|w={w}" for w in bow]
        if first_action and action.arg is not None:
            out += [f"{action}|w={w}" for w in bow]
        # a count, over every step, of the words that equal one of its arguments' names
        names = _paper_arg_names(action)
        out += ["arg=word"] * sum(w in names for w in self.sentence.arg_words)
        return tuple(out)

    # A stop's key is one part: the last action, and which of the sentence's words name an
    # argument of the sequence.

    def stop_key(self, state: KitchenState, ctx: SeqContext) -> tuple[Key, ...]:
        names = {n for a in ctx.seen if isinstance(a, Action) for n in _paper_arg_names(a)}
        return ((ctx.prev, frozenset(w for w in self.sentence.arg_words if w in names)),)

    def stop_parts(self) -> tuple[PartFeatures, ...]:
        return (self.stop_features,)

    def stop_features(self, key: Key) -> tuple[str, ...]:
        prev, named = key
        s = self.sentence
        return (
            *(f"last={prev}|w={w}" for w in s.bow),
            *(f"arg={w}|arg=word" for w in sorted(named)),
            *(f"noarg|w={w}" for w in sorted(set(s.arg_words) - named)),
        )


@dataclass(frozen=True)
class FullFeatures:
    """The paper's features and what its errors call for (see the module's docstring)."""

    name: ClassVar[str] = "full"
    version: ClassVar[int] = 1
    grows_depth: ClassVar[bool] = True
    lexical_penalty: ClassVar[bool] = True
    shared_step_parts: ClassVar[frozenset[int]] = frozenset({1})  # the order part
    #: whether the features read the learned word classes (the ``wordclasses`` group: :class:`WordFeatures`)
    word_classes: ClassVar[bool] = False

    sentence: SentenceAnalysis

    def pourable(self) -> frozenset[str] | None:
        # Candidate generation: a sentence that names no group ("the dry ingredients", "the
        # rest", "the mixture") pours only what it names; the model scores among those.
        s = self.sentence
        return None if s.cues else frozenset(i for _, i in s.mentioned)

    # -- steps ----------------------------------------------------------------------------

    # A step's key is three parts, each with features of its own, so the search scores each
    # part once per sentence and a step is three look-ups:
    #   static: (kind, a pour's ingredient or None, whether the kind is new): the sentence's
    #           words, and how it names the ingredient; the long part;
    #   order:  (kind, previous action, length, text order, the classes of the clause leads
    #           after the last anchored action: up to this step's anchor, or to the end);
    #   detail: the kind and what its features read of the kitchen state and the sequence.

    def step_parts(self) -> tuple[PartFeatures, ...]:
        return (self.static_features, order_features, self.detail_features)

    def step_key(
        self, state: KitchenState, action: Action, ctx: SeqContext, anchors: Anchors, memo: dict[Hashable, Any]
    ) -> tuple[Key, ...]:
        s = self.sentence
        kind = action.kind
        first = kind not in ctx.seen
        anchor, list_index, number = anchors
        order = "na"
        if anchor is not None and ctx.anchor >= 0:
            order = "inc" if anchor >= ctx.anchor else "dec"
        elif list_index is not None and ctx.list_index >= 0:
            order = "linc" if list_index > ctx.list_index else "ldec"
        prev = ctx.prev
        span: tuple[str, ...] = ()
        if s.lead_cls:
            # the classes of the clause leads strictly between the last anchor and this one
            low, high = ctx.anchor, _END if anchor is None else anchor
            span = memo.get((low, high))  # type: ignore[assignment]
            if span is None:
                span = memo[(low, high)] = tuple(sorted({c for i, cs in s.lead_cls if low < i < high for c in cs}))
        order_key = (kind, prev, ctx.length if ctx.length < 3 else 3, order, span)
        if kind is Kind.POUR:
            iid: str = action.arg  # type: ignore[assignment]  # a pour's argument is its ingredient id
            unused = state.unused
            twins = s.twins.get(iid, ())
            skipped = 0
            if anchor is not None:
                low = ctx.anchor
                for p, i in s.mentioned:  # named between the last anchor and this one, not poured
                    if low < p < anchor and i in unused:
                        skipped += 1
            lskip = -1
            if list_index is not None:
                lskip = 0
                low, pos = ctx.list_index, s.list_pos
                for u in unused:  # listed between the last unnamed pour and this one, not poured
                    if low < pos.get(u, -1) < list_index:
                        lskip += 1
            detail: Key = (
                kind,
                s.mention(iid).kind,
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

    def _named_used(self, state: KitchenState) -> int:
        """How many of the ingredients the sentence names are already poured (0, 1, 2 or more)."""
        named = self.sentence.named
        return min(2, len(named.difference(state.unused))) if named else 0

    def static_features(self, skey: Key) -> tuple[str, ...]:
        """A step's features of the sentence's words (and of how it names a pour's ingredient)."""
        s = self.sentence
        kind, iid, first = skey
        k = kind.value
        out = [f"{k}|bias", f"{k}|first={first}"]
        if first:
            out += [f"{k}|w={w}" for w in s.bow]
            out += [f"{k}|cls={c}" for c in s.classes]
            out += [f"{k}|lead={v}" for v in s.leads]
            out += [f"{k}|leadcls={c}" for c in s.lead_classes]
            if self.word_classes:
                out += [f"{k}|leadwc={c}" for c in s.lead_wc]
                out += [f"{k}|leadsfx={x}" for x in s.lead_sfx]
                if kind is Kind.HUMAN:
                    out += [f"{k}|wc={c}" for c in s.free_wc]
            if kind in (Kind.HUMAN, Kind.WAIT, Kind.SCRAPE):
                out += [f"{k}|bi={b}" for b in s.bigrams]
        if iid is not None:
            out += self._pour_static(iid)
        return tuple(out)

    def detail_features(self, dkey: Key) -> tuple[str, ...]:
        """A step's features of the kitchen state and the sequence, by kind."""
        s = self.sentence
        kind = dkey[0]
        out: list[str] = []
        if kind is Kind.POUR:
            _, mk, prev, order, twin, skipped, samepos, lskip = dkey
            out += [f"pour|m={mk}|prev={prev}", f"pour|m={mk}|ord={order}", f"pour|m={mk}|twin={twin}"]
            out += [f"pour|skip={skipped}", f"pour|skip={skipped}|ord={order}", f"pour|samepos={samepos}"]
            if lskip >= 0:
                out += [f"pour|lskip={lskip}", *(f"pour|lskip={lskip}|cue={c}" for c in s.cues)]
        elif kind is Kind.WAIT:
            _, arg, used, nth = dkey
            out.append(f"wait|nth={nth}|nw={_bucket(s.n_waitwords, 3)}|num={arg is not None}")
            out += self._numbered(kind, arg, used)
        elif kind is Kind.HUMAN:
            _, prev, nth, named_used = dkey
            out.append(f"human|nth={nth}")
            if s.named:
                out.append(f"human|used={named_used}")
                out += [f"human|used={named_used}|lcls={c}" for c in s.lead_classes]
            out += [f"human|prev={prev}|cls={c}" for c in s.classes]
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
            mw = _bucket(s.n_mixwords, 3)
            out += [f"{k}|mixed={mixed}", f"{k}|pan={pan}", f"{k}|since={since}", f"{k}|nmix={nmix}|mw={mw}",
                    f"{k}|since={since}|mw={mw}"]
        elif kind is Kind.GREASE:
            out.append(f"grease|greased={dkey[1]}")
        return tuple(out)

    def _pour_static(self, iid: str) -> list[str]:
        s = self.sentence
        m = s.mention(iid)
        w = s.words.get(iid)
        mk = m.kind
        out = [
            f"pour|m={mk}",
            f"pour|m={mk}|sh={m.shadowed}",
            f"pour|m={mk}|pre={m.pre}",
            f"pour|m={mk}|exc={m.after_except}",
            f"pour|m={mk}|mw={min(s.n_mixwords, 2)}",
            # a name where a clause's verb stands: "cream the butter", "whip the cream cheese"
            f"pour|m={mk}|verb={m.position in s.lead_positions}",
        ]
        cats = w.categories if w else frozenset()
        for c in s.cues:
            target = CUES[c][1]
            inside = "na" if target is None else str(target in cats)
            out.append(f"pour|cue={c}|in={inside}|m={mk}")
        if w is not None:
            out += [f"pour|line={lw}|m={mk}" for lw in sorted(w.line_words & LINE_WORDS)]
            if mk == NONE:
                out += [f"pour|none|cat={c}|w={b}" for c in sorted(cats) for b in s.bow if b in _CUE_WORDS]
            out.append(f"pour|head={w.head}|m={mk}")
        if self.word_classes:
            if iid in s.line_head:
                out.append(f"pour|linehead|m={mk}")  # its line's head noun: "garlic" of "1 clove garlic, minced"
            if iid in s.wc_named:
                out.append(f"pour|headwc|m={mk}")  # a word of its head noun's class: "mayo" for mayonnaise
        return out

    def _numbered(self, kind: Kind, arg: Any, used: bool | None) -> list[str]:
        s = self.sentence
        k = kind.value
        num = s.number(kind, arg)
        pool = s.temps if kind is Kind.PREHEAT else s.times
        if num is None:
            return [f"{k}|nonum|has={_bucket(len(pool), 2)}"]
        return [
            f"{k}|unit={num.unit}",
            f"{k}|nth={pool.index(num)}|of={_bucket(len(pool), 3)}",
            f"{k}|used={used}",
            *(f"{k}|nctx={c}" for c in s.num_ctx.get(num.word_index, ())),
        ]

    # -- stopping -------------------------------------------------------------------------

    # A stop's key is two parts: the rest of the stop, and what it leaves unpoured.

    def stop_key(self, state: KitchenState, ctx: SeqContext) -> tuple[Key, ...]:
        s = self.sentence
        times_used = any(m.word_index in ctx.numbers_used for m in s.times)
        temps_used = any(m.word_index in ctx.numbers_used for m in s.temps)
        fixed = (ctx.prev, min(ctx.length, 6), times_used, temps_used, bool(state.bowl), state.mixed,
                 state.preheated, ctx.n_human > 0, ctx.n_wait > 0, Kind.SCRAPE in ctx.seen, self._named_used(state))
        return (fixed, state.unused)

    def stop_parts(self) -> tuple[PartFeatures, ...]:
        return (self.stop_fixed_features, self.stop_left_features)

    def stop_left_features(self, unused: Key) -> tuple[str, ...]:
        """The features of the ingredients a stopping sequence leaves unpoured."""
        s = self.sentence
        out: list[str] = []
        for iid in unused:
            m = s.mention(iid)
            if m.kind == NONE:
                continue
            out += [f"stop|left|m={m.kind}|sh={m.shadowed}|exc={m.after_except}", f"stop|left|m={m.kind}|pre={m.pre}"]
        if s.cues:
            unused_cats = {c for iid in unused if iid in s.words for c in s.words[iid].categories}
            for c in s.cues:
                target = CUES[c][1]
                if (target is None and unused) or (target is not None and target in unused_cats):
                    out.append(f"stop|leftcue={c}")
        return tuple(out)

    def stop_fixed_features(self, fkey: Key) -> tuple[str, ...]:
        """The features of a stop besides :meth:`stop_left_features`."""
        s = self.sentence
        prev, length, times_used, temps_used, bowl, mixed, preheated, asked, waited, scraped, used = fkey
        out = [f"stop|prev={prev}", f"stop|len={length}"]
        # what the sentence's words ask for that the sequence does not do
        for flag, name in ((asked, "human"), (waited, "wait"), (scraped, "scrape")):
            if not flag:
                out += [f"stop|no{name}|cls={c}" for c in s.classes]
                out += [f"stop|no{name}|leadcls={c}" for c in s.lead_classes]
                if name == "human":
                    out += [f"stop|nohuman|w={w}" for w in s.uncovered_words]
                    out += [f"stop|nohuman|lead={v}" for v in s.leads]
                    if self.word_classes:
                        out += [f"stop|nohuman|leadwc={c}" for c in s.lead_wc]
                        out += [f"stop|nohuman|wc={c}" for c in s.free_wc]
                        out += [f"stop|nohuman|leadsfx={x}" for x in s.lead_sfx]
                    if s.named:
                        out.append(f"stop|nohuman|used={used}")
        if length > 0:
            # the last action crossed with the words, as the paper's code has it for every stop
            out += [f"stop|last={prev}|w={w}" for w in s.bow]
        else:
            out += [f"empty|w={w}" for w in s.bow]
            out += [f"empty|cls={c}" for c in s.classes]
            out += [f"empty|lead={v}" for v in s.leads]
            if self.word_classes:
                out += [f"empty|leadwc={c}" for c in s.lead_wc]
            out += [f"empty|bi={b}" for b in s.bigrams]
        if s.times and not times_used:
            out.append("stop|time_unused")
        if s.temps and not temps_used:
            out.append(f"stop|temp_unused|heated={preheated}")
        out.append(f"stop|bowl={bowl}|mixed={mixed}|mw={min(s.n_mixwords, 2)}")
        return tuple(out)


@dataclass(frozen=True)
class WordFeatures(FullFeatures):
    """The ``full`` features and the learned word classes (:mod:`bakebot.language.wordclasses`): the
    class of each clause's lead verb crossed with each kind and with a stop that asks no ``human()``
    (so a verb no training sentence has, "crimp", is scored by the verbs of its class), the
    classes of the free words for ``human()``, the leads' inflections ("using", "baked"), and a
    pour's ingredient named by its line's head noun or by a word of its head noun's class.

    A feature set of its own, beside ``full``: 4-fold cross-validation over train and dev did not
    show it helping (``bakebot evaluate folds --features words``), so the shipped model does not
    read it."""

    name: ClassVar[str] = "words"
    version: ClassVar[int] = 1
    word_classes: ClassVar[bool] = True


def order_features(okey: Key) -> tuple[str, ...]:
    """A ``full`` step's features of the previous action, the length so far and the text order:
    the same for every sentence."""
    kind, prev, length, order, span = okey
    k = kind.value
    out: tuple[str, ...] = (f"{k}|prev={prev}", f"{k}|len={length}")
    if order != "na":
        out += (f"{k}|ord={order}", f"{k}|ord={order}|prev={prev}")
    return out + tuple(f"{k}|span={c}|prev={prev}" for c in span)


#: the feature sets by name
FEATURE_SETS: dict[str, type[FeatureSet]] = {f.name: f for f in (PaperFeatures, FullFeatures, WordFeatures)}


def feature_set(name: str) -> type[FeatureSet]:
    """The feature set called ``name``; raises :class:`~bakebot.errors.ModelError` naming the others."""
    try:
        return FEATURE_SETS[name]
    except KeyError:
        raise ModelError(f"feature_set must be one of {', '.join(FEATURE_SETS)}; got {name!r}") from None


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
    # learned word classes (bakebot.language.wordclasses) of the clause leads and the free words, the leads'
    # inflections, and an ingredient named by its line's head noun or by a word of its head's class (``words``
    # features only)
    "wordclasses": ("|wc=", "|leadwc=", "|leadsfx=", "|linehead", "|headwc"),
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
_CUE_WORDS = frozenset(w for need, _ in CUES.values() for w in need)

__all__ = [
    "CATEGORIES",
    "FEATURE_GROUPS",
    "FEATURE_SETS",
    "FeatureSet",
    "FullFeatures",
    "PaperFeatures",
    "SeqContext",
    "WordFeatures",
    "feature_set",
    "in_groups",
]
