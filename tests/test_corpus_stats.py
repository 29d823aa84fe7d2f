"""Corpus counts on the fixture files."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.corpus import corpus_stats, is_unsupported, load_recipe

FIXTURES = Path(__file__).parent / "fixtures" / "corpus"


def test_stats_of_a_new_corpus_file_count_human_sentences() -> None:
    r = load_recipe(FIXTURES / "shortbread.json")
    st = corpus_stats([r])
    assert (st.recipes, st.labelled_recipes, st.sentences, st.empty_sentences, st.unsupported) == (1, 1, 7, 1, 1)
    assert st.coverage == pytest.approx(6 / 7)
    assert st.actions == {"preheat": 1, "grease": 1, "pour": 3, "mix": 2, "scrape": 1, "bake": 1, "wait": 1, "human": 1}
    assert [is_unsupported(r, i) for i in range(7)] == [False] * 5 + [True, False]


def test_stats_of_a_2012_file_count_noop_and_grease_as_the_paper_did() -> None:
    r = load_recipe(FIXTURES / "legacy-2012-cookies.json")
    st = corpus_stats([r])
    # unsupported: "Grease nothing." (grease) and "Serve." (noop); line, melt and frost are not counted
    assert (st.sentences, st.unsupported) == (9, 2)
    assert st.coverage == pytest.approx(7 / 9)
    assert st.languages == {"bakebot-2012": 1}


def test_stats_add_up_over_recipes_and_skip_unlabelled_ones() -> None:
    recipes = [load_recipe(FIXTURES / n) for n in ("shortbread.json", "legacy-2012-cookies.json")]
    st = corpus_stats(recipes)
    assert (st.recipes, st.sentences, st.unsupported) == (2, 16, 3)
    d = st.as_dict()
    assert d["coverage"] == round(13 / 16, 4) and d["languages"] == {"bakebot": 1, "bakebot-2012": 1}
    assert list(d["actions"]) == sorted(d["actions"])  # type: ignore[call-overload]


def test_an_empty_corpus_has_zero_coverage() -> None:
    st = corpus_stats([])
    assert st.sentences == 0 and st.coverage == 0.0
