"""What the full feature set reads off a sentence and the kitchen state."""

from __future__ import annotations

from bakebot.kitchen import Action, Kind, KitchenState, pour, run
from bakebot.language.cache import SentenceCache
from bakebot.language.features import SeqContext
from bakebot.language.model import recipe_words

INGREDIENTS = [
    ("butter", "1/2 cup butter, softened"),
    ("sugar", "1 cup sugar"),
    ("heavy-cream", "1 cup heavy cream"),
    ("flour", "2 cups flour"),
]


def sf(text: str) -> SentenceCache:
    return SentenceCache.of(text, recipe_words(INGREDIENTS), "full")


def start() -> KitchenState:
    return KitchenState.initial(i for i, _ in INGREDIENTS)


def step(s: SentenceCache, state: KitchenState, action: Action) -> tuple[str, ...]:
    return s.step_features(s.step_key(state, action, SeqContext()))


def test_a_sentence_that_tells_rather_than_asks_is_declarative() -> None:
    assert "declarative" in sf("We remove them before they get browned.").sentence.classes
    assert "declarative" in sf("The bread can be frozen for up to 3 months.").sentence.classes
    assert "declarative" not in sf("Remove the pan from the oven.").sentence.classes


def test_human_knows_how_many_named_ingredients_are_already_poured() -> None:
    s = sf("Sprinkle the sugar and the flour over the top.")
    human = Action(Kind.HUMAN)
    assert "human|used=0" in step(s, start(), human)
    assert "human|used=1" in step(s, run(start(), [pour("sugar")]), human)
    assert "human|used=2" in step(s, run(start(), [pour("sugar"), pour("flour")]), human)
    # and so does a sequence that stops without asking
    after = run(start(), [pour("sugar")])
    assert "stop|nohuman|used=1" in s.stop_features(after, SeqContext())


def test_a_name_in_a_verb_position_is_marked() -> None:
    # "Cream the butter": "cream" leads the clause, so heavy-cream's mention there is a verb
    s = sf("Cream the butter and sugar.")
    cream = step(s, start(), pour("heavy-cream"))
    assert any(f.startswith("pour|m=") and f.endswith("|verb=True") for f in cream)
    butter = step(s, start(), pour("butter"))
    assert any(f.startswith("pour|m=") and f.endswith("|verb=False") for f in butter)


def test_clause_leads_become_features_of_the_first_step_of_a_kind() -> None:
    s = sf("Slice and enjoy!")
    feats = step(s, start(), Action(Kind.HUMAN))
    assert "human|lead=slice" in feats
    assert "human|lead=enjoy" in feats
    assert "human|leadcls=uncovered" in feats


def paper(text: str) -> SentenceCache:
    return SentenceCache.of(text, recipe_words(INGREDIENTS), "paper")


def test_paper_features_count_the_words_that_equal_an_arguments_name() -> None:
    # as in the paper's code: a pour's and a mix's bowl, a scrape's bowl and pan, a bake's
    # pan and minutes, a preheat's degrees; an ingredient's name there equals no word
    s = paper("Put the flour in the bowl, then mix the bowl well.")
    feats = step(s, start(), pour("flour"))
    assert feats.count("arg=word") == 2
    assert "pour(flour)|w=flour" in feats and "pour|w=put" in feats
    assert step(s, start(), Action(Kind.MIX)).count("arg=word") == 2
    assert "arg=word" not in step(paper("Add the flour."), start(), pour("flour"))
    heat = paper("Preheat the oven to 350 degrees.")
    assert step(heat, start(), Action(Kind.PREHEAT, 350)).count("arg=word") == 1
    assert "arg=word" not in step(heat, start(), Action(Kind.PREHEAT, 375))


def test_paper_stop_features_cross_the_last_action_with_the_words() -> None:
    s = paper("Add the flour to the bowl and stir.")
    a = pour("flour")
    ctx = SeqContext().after(a, *s.anchors(a))
    feats = s.stop_features(run(start(), [a]), ctx)
    assert "last=pour|w=stir" in feats and "last=pour|w=flour" in feats
    # which argument names the sentence says, and the words that name none
    assert "arg=bowl|arg=word" in feats
    assert "noarg|w=stir" in feats and "noarg|w=flour" in feats
    assert "noarg|w=bowl" not in feats
    empty = s.stop_features(start(), SeqContext())
    assert "last=^|w=stir" in empty and "noarg|w=bowl" in empty


def test_a_step_knows_the_clause_verbs_since_the_last_anchored_action() -> None:
    s = sf("Stir in the sugar until smooth, then fold in the flour.")
    state = start()
    sugar, flour, mix = pour("sugar"), pour("flour"), Action(Kind.MIX)
    # from the start, "stir" leads a clause before the sugar is named
    assert "pour|span=mix|prev=^" in step(s, state, sugar)
    after_sugar = SeqContext().after(sugar, *s.anchors(sugar))
    poured = run(state, [sugar])
    # "fold" leads a clause between the sugar and the flour: pouring the flour straight on skips it
    assert "pour|span=mix|prev=pour" in s.step_features(s.step_key(poured, flour, after_sugar))
    assert "mix|span=mix|prev=pour" in s.step_features(s.step_key(poured, mix, after_sugar))
    after_flour = after_sugar.after(flour, *s.anchors(flour))
    both = run(poured, [flour])
    assert not any("|span=" in f for f in s.step_features(s.step_key(both, mix, after_flour)))
    plain = sf("Add the sugar and the flour.")
    plain_ctx = SeqContext().after(sugar, *plain.anchors(sugar))
    assert not any("|span=" in f for f in plain.step_features(plain.step_key(poured, flour, plain_ctx)))


def test_a_stop_crosses_the_last_action_with_the_words() -> None:
    s = sf("Bake until golden, rotating the pan.")
    state = start()
    after_bake = s.stop_features(state, SeqContext().after(Action(Kind.BAKE), None, None, None))
    assert {"stop|last=bake|w=rotat", "stop|last=bake|w=golden"} <= set(after_bake)
    assert not any(f.startswith("stop|last=") for f in s.stop_features(state, SeqContext()))
    assert any(f.startswith("empty|w=") for f in s.stop_features(state, SeqContext()))
