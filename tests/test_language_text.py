"""Tokens and the words that lead each clause of a sentence."""

from __future__ import annotations

import pytest

from bakebot.language.text import clause_leads, stem, tokenize


@pytest.mark.parametrize(
    ("text", "leads"),
    [
        ("Slice and enjoy!", ("slice", "enjoy")),
        ("Using a cutter, cut into 10-12 rounds and place on the baking sheet.", ("use", "cut", "place")),
        ("Thinly slice the scallion cross-wise and place in a mixing bowl.", ("slice", "place")),
        ("Then gently fold in the flour.", ("fold",)),
        ("Bake 1.5 hours.", ("bake",)),
        ("", ()),
        ("Makes 24.", ("makes",)),
        ("2. Preheat the oven.", ("preheat",)),
    ],
)
def test_clause_leads_are_the_first_word_of_each_clause(text: str, leads: tuple[str, ...]) -> None:
    assert tuple(s for _, s in clause_leads(text)) == tuple(stem(w) for w in leads)


def test_clause_leads_are_at_their_token_positions() -> None:
    text = "Cream the butter, then zest the lemon and add 1 1/2 cups flour."
    tokens = tokenize(text)
    leads = clause_leads(text)
    assert [tokens[i].word for i, _ in leads] == ["cream", "zest", "add"]
    assert all(tokens[i].stem == s for i, s in leads)


def test_typographic_text_is_made_plain_before_tokens() -> None:
    words = [t.word for t in tokenize("Beat in ½ cup of sugar — don’t overmix")]
    assert words == ["beat", "in", "1/2", "cup", "of", "sugar", "don't", "overmix"]
