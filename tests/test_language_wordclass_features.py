"""The features of the learned word classes (the ``wordclasses`` group): unseen verbs, inflections,
and ingredients named by their line's head noun."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.cli import main
from bakebot.kitchen import Action, Kind, KitchenState, pour
from bakebot.language.cache import SentenceCache
from bakebot.language.features import FEATURE_GROUPS, SeqContext, in_groups
from bakebot.language.mentions import ingredient_words
from bakebot.language.model import recipe_words
from bakebot.language.text import stem
from bakebot.language.wordclasses import word_class

INGREDIENTS = [("butter", "1/2 cup butter, softened"), ("garlic", "1 clove garlic, minced"),
               ("mayonnaise", "1 cup mayonnaise"), ("flour", "2 cups flour")]


def sf(text: str) -> SentenceCache:
    return SentenceCache.of(text, recipe_words(INGREDIENTS), "words")


def test_a_clause_lead_the_training_never_saw_still_has_a_class_feature() -> None:
    s = sf("Crimp the edges, then chill.")
    state = KitchenState.initial(i for i, _ in INGREDIENTS)
    feats = s.step_features(s.step_key(state, Action(Kind.HUMAN), SeqContext()))
    assert f"human|leadwc={word_class('crimp')}" in feats
    assert "human|leadsfx=base" in feats
    stop = s.stop_features(state, SeqContext())
    assert f"stop|nohuman|leadwc={word_class('crimp')}" in stop
    assert f"empty|leadwc={word_class('crimp')}" in stop
    assert all(in_groups(f, ("wordclasses",)) for f in feats if "wc=" in f or "sfx=" in f)


def test_a_participle_lead_is_marked() -> None:
    s = sf("Using a mixer, beat the butter.")
    state = KitchenState.initial(i for i, _ in INGREDIENTS)
    feats = s.step_features(s.step_key(state, Action(Kind.MIX), SeqContext()))
    assert "mix|leadsfx=ing" in feats


def test_an_ingredient_named_by_its_lines_head_noun() -> None:
    w = ingredient_words("minced-garlic-clove", "1 clove garlic, minced")
    assert w.line_head == stem("garlic")
    assert ingredient_words("nuts", "1 cup chopped pecans (optional)").line_head == stem("pecans")
    # the id names the food by another word: the line's head noun is then a name of its own
    words = recipe_words([("nuts", "1 cup chopped pecans"), ("flour", "2 cups flour")])
    s = SentenceCache.of("Fold in the pecans.", words, "words")
    state = KitchenState.initial(["nuts", "flour"])
    feats = s.step_features(s.step_key(state, pour("nuts"), SeqContext()))
    assert any(f.startswith("pour|linehead|m=") for f in feats)
    assert not any("linehead" in f for f in s.step_features(s.step_key(state, pour("flour"), SeqContext())))


def test_the_group_has_marks_no_other_group_has() -> None:
    marks = FEATURE_GROUPS["wordclasses"]
    others = [m for g, ms in FEATURE_GROUPS.items() if g != "wordclasses" for m in ms]
    assert not any(m in o or o in m for m in marks for o in others)


def test_the_full_features_read_no_word_class() -> None:
    s = SentenceCache.of("Crimp the edges, then chill.", recipe_words(INGREDIENTS), "full")
    state = KitchenState.initial(i for i, _ in INGREDIENTS)
    feats = [*s.step_features(s.step_key(state, Action(Kind.HUMAN), SeqContext())),
             *s.stop_features(state, SeqContext())]
    assert feats and not any(in_groups(f, ("wordclasses",)) for f in feats)
    assert sf("Crimp the edges, then chill.").stop_features(state, SeqContext()) != tuple(
        s.stop_features(state, SeqContext()))


def test_the_folds_measure_the_words_features(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    fixtures = Path(__file__).parent / "fixtures" / "language" / "bakebot"
    with pytest.raises(SystemExit) as e:
        main(["evaluate", "folds", "--features", "words", "--corpus", str(fixtures), "-k", "2", "--out",
              str(tmp_path)])
    assert not e.value.code
    assert "2-fold cross-validation over 6 recipes, seed 0, words features" in capsys.readouterr().out
    with pytest.raises(SystemExit) as e:
        main(["evaluate", "folds", "--features", "spam", "--corpus", str(fixtures), "--out", str(tmp_path)])
    assert e.value.code == 2
    assert "--features must be full or words; got 'spam'" in capsys.readouterr().err
