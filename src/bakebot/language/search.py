"""Beam search over the kitchen's state-action space (paper 4.2).

:func:`search_sentence` runs forward from a sentence's start state over sequences of
allowed actions, keeping the ``beam`` best partial sequences at each depth; every
partial sequence may also stop, and the stopped ones are the candidates, scored with
their stop features. :func:`search_recipe` runs a beam jointly over the sentences of a
recipe, the state carrying from one sentence to the next, and maximises the sum of the
sentences' log-probabilities (equation 1 of the paper).
"""

from __future__ import annotations

import heapq
import itertools
import math
import operator
from collections.abc import Callable
from dataclasses import dataclass

from bakebot.kitchen import Action, ActionSpace, Kind, KitchenState, actions
from bakebot.kitchen.state import transition
from bakebot.language.cache import ScoreCache, SentenceCache, SharedScores
from bakebot.language.features import SeqContext


@dataclass(frozen=True, slots=True)
class Candidate:
    actions: tuple[Action, ...]
    score: float
    state: KitchenState
    p: float = 0.0


def search_sentence(
    sf: SentenceCache,
    start: KitchenState,
    space: ActionSpace,
    cache: ScoreCache,
    beam: int = 10,
    depth: int = 7,
    margin: float = math.inf,
) -> list[Candidate]:
    """Candidates for one sentence, best first, with probabilities normalised over them.

    Each depth scores every allowed extension of the frontier (a cached look-up) and
    builds next states only for the ``beam`` best; ties keep the order of generation, so
    the search is deterministic. With a finite ``margin`` the search stops early once the
    best partial sequence scores ``margin`` below the best finished one (a heuristic cut:
    later steps could in principle still gain).
    """
    temps = sf.temperature_values()
    mins = sf.minute_values()
    pourable = sf.pourable
    Item = tuple[float, tuple[Action, ...], KitchenState, SeqContext]
    frontier: list[Item] = [(0.0, (), start, SeqContext())]
    # Every frontier sequence is new (distinct parents, distinct actions, one length per
    # depth), so each one stops once, with no check for repeats.
    done: list[Candidate] = []
    best_done = -math.inf
    step, stop = cache.step, cache.stop
    for d in range(depth + 1):
        scored: list[tuple[float, float, int, Action]] = []
        append = scored.append
        if frontier[0][0] < best_done - margin:
            break  # no partial sequence is within reach of the best finished one
        for n, (score, acts, state, ctx) in enumerate(frontier):
            total = score + stop(state, ctx)
            done.append(Candidate(acts, total, state))
            if total > best_done:
                best_done = total
            if d == depth:
                continue
            for a in actions(state, space, temps, mins, pourable):
                s = score + step(state, a, ctx)
                append((round(s, 9), s, n, a))
        if not scored:
            break
        # stable: ties (to rounding) keep the order of generation, pours in list order first
        best = heapq.nlargest(beam, scored, key=_ROUNDED)
        nxt: list[Item] = []
        for _, s, n, a in best:
            _, acts, state, ctx = frontier[n]
            anchor, list_index, number = sf.anchors(a)
            nxt.append((s, (*acts, a), transition(state, a, space), ctx.after(a, anchor, list_index, number)))
        frontier = nxt
    # Equal scores (to rounding: sums in another order differ in the last bits) go to the
    # shorter sequence: a repeated action that adds no feature is not preferred by noise;
    # then to the kitchen's order (features of presence only, as the paper's, score every
    # reordering alike: "bake(60) scrape()" ties with "scrape() bake(60)").
    cands = _best_first(done, _canonical_rank(start))
    top = cands[0].score
    weights = [math.exp(c.score - top) for c in cands]
    z = sum(weights)
    return [Candidate(c.actions, c.score, c.state, w / z) for c, w in zip(cands, weights, strict=True)]


_ROUNDED = operator.itemgetter(0)


def _best_first(cands: list[Candidate], rank: Callable[[Action], tuple[int, int]]) -> list[Candidate]:
    """Sorted by score (to rounding), then length, then the kitchen's order of the actions.

    The kitchen's order is only needed within ties, so it is computed only for them.
    """
    def primary(c: Candidate) -> tuple[float, int]:
        return -round(c.score, 9), len(c.actions)

    out: list[Candidate] = []
    for _, group in itertools.groupby(sorted(cands, key=primary), key=primary):
        tied = list(group)
        out += sorted(tied, key=lambda c: tuple(map(rank, c.actions))) if len(tied) > 1 else tied
    return out


#: the kitchen's own order of action kinds, which breaks exact ties between reorderings
_KIND_ORDER = {k: n for n, k in enumerate((Kind.GREASE, Kind.POUR, Kind.MIX, Kind.SCRAPE, Kind.PREHEAT, Kind.BAKE,
                                            Kind.WAIT, Kind.HUMAN))}


def _canonical_rank(start: KitchenState) -> Callable[[Action], tuple[int, int]]:
    """Sort key of an action: its kind in the kitchen's order, a pour by its line in the list."""
    line = {i: n for n, i in enumerate(start.ingredients)}

    def rank(a: Action) -> tuple[int, int]:
        return _KIND_ORDER.get(a.kind, len(_KIND_ORDER)), line.get(str(a.arg), -1) if a.kind is Kind.POUR else -1

    return rank


@dataclass(frozen=True, slots=True)
class RecipePath:
    """One hypothesis of the joint beam: actions per sentence, their probabilities, the state."""

    steps: tuple[tuple[Action, ...], ...]
    probs: tuple[float, ...]
    logp: float
    state: KitchenState


def search_recipe(
    sentences: list[SentenceCache],
    start: KitchenState,
    space: ActionSpace,
    weights: dict[str, float],
    beam: int = 10,
    depth_for: Callable[[KitchenState], int] = lambda s: 7,
    recipe_beam: int = 5,
    margin: float = math.inf,
    calibrate: Callable[[list[Candidate]], list[Candidate]] | None = None,
) -> RecipePath:
    """The best joint sequence over a recipe's sentences.

    ``calibrate`` maps a sentence's candidates to calibrated probabilities: the path's
    ``probs`` are then the calibrated ones, while the joint search still ranks by the
    model's own (so a calibration changes no prediction)."""
    shared: SharedScores = {}  # the scores of the parts of a step that are the same for every sentence
    caches = [ScoreCache(sf, weights, shared) for sf in sentences]
    paths = [RecipePath((), (), 0.0, start)]
    memo: dict[tuple[int, KitchenState], tuple[list[Candidate], list[Candidate]]] = {}
    for i, sf in enumerate(sentences):
        grown: dict[tuple[tuple[Action, ...], ...], RecipePath] = {}
        for path in paths:
            key = (i, path.state)
            found = memo.get(key)
            if found is None:
                cands = search_sentence(sf, path.state, space, caches[i], beam, depth_for(path.state), margin)
                found = memo[key] = (cands, calibrate(cands) if calibrate else cands)
            for c, shown in zip(*(f[:recipe_beam] for f in found), strict=True):
                steps = (*path.steps, c.actions)
                lp = path.logp + math.log(max(c.p, 1e-300))
                if steps not in grown or grown[steps].logp < lp:
                    grown[steps] = RecipePath(steps, (*path.probs, shown.p), lp, c.state)
        paths = sorted(grown.values(), key=lambda p: -p.logp)[:recipe_beam]
    return paths[0]
