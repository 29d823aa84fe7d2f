"""Beam search per sentence and jointly per recipe: valid sequences, normalised, deterministic."""

from __future__ import annotations

import math

import pytest

from bakebot.errors import PreconditionError
from bakebot.kitchen import (
    EXTENDED,
    PAPER_2012,
    ActionSpace,
    Kind,
    KitchenState,
    actions,
    bake,
    grease,
    mix,
    pour,
    preheat,
    run,
    scrape,
)
from bakebot.language import Grounder, load_model
from bakebot.language.cache import ScoreCache, SentenceCache, SharedScores
from bakebot.language.features import SeqContext
from bakebot.language.model import recipe_words
from bakebot.language.search import Candidate, RecipePath, search_recipe, search_sentence

INGREDIENTS = [
    ("butter", "1/2 cup butter, softened"),
    ("sugar", "1 cup sugar"),
    ("eggs", "2 eggs"),
    ("flour", "1 1/2 cups flour"),
    ("walnuts", "1/2 cup chopped walnuts"),
]
IDS = [i for i, _ in INGREDIENTS]
SENTENCES = [
    "Preheat the oven to 350°F and grease a 9x13 inch pan.",
    "Cream the butter and sugar, then beat in the eggs.",
    "Stir in the flour and walnuts.",
    "Spread the batter in the pan.",
    "Bake 25 to 30 minutes.",
    "Let cool 10 minutes before cutting into squares.",
]


@pytest.fixture(scope="module")
def model() -> Grounder:
    return load_model()


def features(model: Grounder, text: str) -> SentenceCache:
    return model.sentence_features(text, recipe_words(INGREDIENTS))


def start() -> KitchenState:
    return KitchenState.initial(IDS)


def _search(
    model: Grounder,
    text: str,
    state: KitchenState,
    weights: dict[str, float] | None = None,
    space: ActionSpace = EXTENDED,
) -> list[Candidate]:
    sf = features(model, text)
    w = model.weights_ if weights is None else weights
    return search_sentence(sf, state, space, ScoreCache(sf, w), model.beam_width, model.depth_for(state))


def gold_prefix_state(upto: int) -> KitchenState:
    """A plausible state before sentence ``upto`` of SENTENCES (written by hand, not predicted)."""
    steps = [
        [preheat(350), grease()],
        [pour("butter"), pour("sugar"), mix(), pour("eggs"), mix()],
        [pour("flour"), pour("walnuts"), mix()],
        [scrape()],
        [bake(25)],
    ]
    return run(start(), [a for s in steps[:upto] for a in s])


@pytest.mark.parametrize("index", range(len(SENTENCES)))
@pytest.mark.parametrize("weights", ["model", "zero"])
def test_every_candidate_replays_in_the_kitchen_model(model: Grounder, index: int, weights: str) -> None:
    state = gold_prefix_state(index)
    cands = _search(model, SENTENCES[index], state, {} if weights == "zero" else None)
    assert cands
    for c in cands:
        replay = run(state, c.actions, EXTENDED)  # raises PreconditionError on an invalid step
        assert replay == c.state
        assert len(c.actions) <= model.depth_for(state)


@pytest.mark.parametrize("index", range(len(SENTENCES)))
def test_probabilities_are_a_distribution_best_first(model: Grounder, index: int) -> None:
    cands = _search(model, SENTENCES[index], gold_prefix_state(index))
    ps = [c.p for c in cands]
    assert all(0.0 <= p <= 1.0 for p in ps)
    assert math.isclose(sum(ps), 1.0, rel_tol=1e-9)
    # best first; scores equal to rounding go to the shorter sequence
    scores = [round(c.score, 9) for c in cands]
    assert scores == sorted(scores, reverse=True)
    for a, b in zip(cands, cands[1:], strict=False):
        if round(a.score, 9) == round(b.score, 9):
            assert len(a.actions) <= len(b.actions)


def test_candidates_are_distinct_and_include_doing_nothing(model: Grounder) -> None:
    cands = _search(model, SENTENCES[1], start())
    seqs = [c.actions for c in cands]
    assert len(seqs) == len(set(seqs))
    assert () in seqs


@pytest.mark.parametrize("weights", ["model", "zero"])
def test_search_is_deterministic(model: Grounder, weights: str) -> None:
    w = {} if weights == "zero" else None
    for i, text in enumerate(SENTENCES):
        state = gold_prefix_state(i)
        a = _search(model, text, state, w)
        b = _search(model, text, state, w)
        assert a == b


def test_a_used_ingredient_is_never_poured_again(model: Grounder) -> None:
    state = run(start(), [pour("butter")])
    for c in _search(model, "Add the butter and the sugar.", state):
        assert pour("butter") not in c.actions


def test_no_bake_is_offered_before_the_oven_is_preheated_in_the_extended_space(model: Grounder) -> None:
    state = run(start(), [pour("butter"), mix(), scrape()])
    for c in _search(model, "Bake 20 minutes.", state):
        bakes = [n for n, a in enumerate(c.actions) if a.kind is Kind.BAKE]
        if bakes:
            assert any(a.kind is Kind.PREHEAT for a in c.actions[: bakes[0]])


def test_search_in_the_paper_2012_space_offers_only_its_actions(model: Grounder) -> None:
    for c in _search(model, "Grease a pan, then cool and frost it.", start(), space=PAPER_2012):
        assert {a.kind for a in c.actions} <= set(PAPER_2012.kinds)


def test_predicted_numbers_come_from_the_sentence(model: Grounder) -> None:
    state = gold_prefix_state(4)
    for c in _search(model, SENTENCES[4], state):
        for a in c.actions:
            if a.kind in (Kind.BAKE, Kind.WAIT) and a.arg is not None:
                assert a.arg in (25, 30)


# -- the joint search over a recipe ------------------------------------------------------


def _joint(model: Grounder, sentences: list[str], weights: dict[str, float] | None = None) -> RecipePath:
    sfs = [features(model, t) for t in sentences]
    w = model.weights_ if weights is None else weights
    return search_recipe(sfs, start(), EXTENDED, w, model.beam_width, model.depth_for, model.recipe_beam)


@pytest.mark.parametrize("weights", ["model", "zero"])
def test_joint_search_carries_the_state_across_sentences(model: Grounder, weights: str) -> None:
    path = _joint(model, SENTENCES, {} if weights == "zero" else None)
    assert len(path.steps) == len(SENTENCES) == len(path.probs)
    flat = [a for acts in path.steps for a in acts]
    assert run(start(), flat, EXTENDED) == path.state  # the whole recipe replays from the start
    poured = [a.arg for a in flat if a.kind is Kind.POUR]
    assert len(poured) == len(set(poured))
    assert all(0.0 < p <= 1.0 for p in path.probs)
    assert math.isclose(path.logp, sum(math.log(p) for p in path.probs), rel_tol=1e-9, abs_tol=1e-9)


def test_a_second_sentence_cannot_pour_what_the_first_poured(model: Grounder) -> None:
    repeated = ["Cream the butter and sugar.", "Cream the butter and sugar."]
    path = _joint(model, repeated)
    first = {a.arg for a in path.steps[0] if a.kind is Kind.POUR}
    second = {a.arg for a in path.steps[1] if a.kind is Kind.POUR}
    assert not first & second
    run(start(), [a for acts in path.steps for a in acts], EXTENDED)


def test_each_sentence_of_the_joint_path_is_a_candidate_of_its_own_start_state(model: Grounder) -> None:
    path = _joint(model, SENTENCES)
    state = start()
    for text, acts in zip(SENTENCES, path.steps, strict=True):
        cands = _search(model, text, state)
        assert acts in [c.actions for c in cands]
        state = run(state, acts, EXTENDED)


def test_joint_search_is_deterministic(model: Grounder) -> None:
    assert _joint(model, SENTENCES) == _joint(model, SENTENCES)


def test_predict_replays_like_search_recipe(model: Grounder) -> None:
    path = model.predict(SENTENCES, INGREDIENTS)
    try:
        run(start(), [a for acts in path.steps for a in acts], model.space_)
    except PreconditionError as e:  # pragma: no cover - the assertion below reports it
        pytest.fail(f"predict returned an invalid sequence: {e}")
    assert path == model.predict(SENTENCES, INGREDIENTS)


def test_reorderings_that_tie_go_to_the_kitchen_order() -> None:
    # Presence-only features (the paper's) score "bake scrape" and "scrape bake" alike; the
    # greedy search finds bake first, as its words weigh more, but the tie goes to the order
    # in which the kitchen does them.
    sf = SentenceCache.of("Bake for 1 hour.", recipe_words(INGREDIENTS), "paper")
    state = run(start(), [pour("butter"), mix()], PAPER_2012)
    weights = {"bake|w=bake": 3.0, "bake(60)|w=bake": 1.0, "scrape|w=bake": 1.0}
    cands = search_sentence(sf, state, PAPER_2012, ScoreCache(sf, weights), beam=10, depth=3)
    assert cands[0].actions == (scrape(), bake(60))
    tied = [c.actions for c in cands if round(c.score, 9) == round(cands[0].score, 9)]
    assert (bake(60), scrape()) in tied


@pytest.mark.parametrize("index", range(len(SENTENCES)))
@pytest.mark.parametrize("feature_set", ["paper", "full"])
def test_cached_scores_are_the_weights_of_the_features(model: Grounder, index: int, feature_set: str) -> None:
    """The cache scores a step's parts apart; the sum is its features' weight.

    The order part's scores are shared with another sentence's cache, as in a recipe's search.
    """
    sf = SentenceCache.of(SENTENCES[index], recipe_words(INGREDIENTS), feature_set)
    other = SentenceCache.of(SENTENCES[index - 1], recipe_words(INGREDIENTS), feature_set)
    w = model.weights_
    shared: SharedScores = {}
    cache, other_cache = ScoreCache(sf, w, shared), ScoreCache(other, w, shared)
    state, ctx, checked = gold_prefix_state(index), SeqContext(), 0
    for _ in range(4):  # a few steps deep, every offered action at each
        offered = list(actions(state, EXTENDED, sf.temperature_values(), sf.minute_values()))
        for a in offered:
            other_cache.step(state, a, ctx)  # fills the shared part first
            expected = sum(w.get(f, 0.0) for f in sf.step_features(sf.step_key(state, a, ctx)))
            assert cache.step(state, a, ctx) == pytest.approx(expected, abs=1e-9), str(a)
            checked += 1
        assert cache.stop(state, ctx) == pytest.approx(sum(w.get(f, 0.0) for f in sf.stop_features(state, ctx)))
        a = offered[-1] if len(offered) < 3 else offered[1]
        ctx = ctx.after(a, *sf.anchors(a))
        state = run(state, [a])
    assert checked > 10
