"""Candidate temperatures and times read from a sentence (ANNOTATION.md rules 4 and 5)."""

from __future__ import annotations

import pytest

from bakebot.language.numbers import NumberMention, celsius_to_f, temperatures, times
from bakebot.language.text import tokenize


def temps(sentence: str) -> list[int]:
    return [m.value for m in temperatures(sentence)]


def minutes(sentence: str) -> list[int]:
    return [m.value for m in times(sentence)]


@pytest.mark.parametrize(
    ("sentence", "expected"),
    [
        ("Preheat the oven to 350F.", 350),
        ("Bake at 375 °F until golden.", 375),
        ("Preheat the oven to 350 degrees.", 350),
        ("Preheat the oven to 400 degrees F.", 400),
        ("Bake at 325 degrees Fahrenheit.", 325),
        ("Bake at 350 for 25 minutes.", 350),
    ],
)
def test_fahrenheit_is_read_as_given(sentence: str, expected: int) -> None:
    assert temps(sentence) == [expected]
    assert temperatures(sentence)[0].kind == "temp"


@pytest.mark.parametrize(
    ("sentence", "expected"),
    [
        ("Bake at 180C.", 350),
        ("Bake at 180 °C.", 350),
        ("Heat the oven to 190 degrees Celsius.", 375),
        ("Heat the oven to 160 C.", 325),
        ("Bake at 200 degrees C.", 400),
    ],
)
def test_celsius_alone_is_converted_and_rounded_to_the_nearest_25(sentence: str, expected: int) -> None:
    assert temps(sentence) == [expected]
    assert temperatures(sentence)[0].unit == "C"


def test_celsius_conversion_rounds_to_multiples_of_25() -> None:
    assert celsius_to_f(180) == 350
    assert celsius_to_f(175) == 350
    assert celsius_to_f(220) == 425
    for c in range(100, 260, 5):
        f = celsius_to_f(c)
        assert f % 25 == 0
        assert abs(f - (c * 9 / 5 + 32)) <= 12.5


@pytest.mark.parametrize(
    "sentence",
    [
        "Bake about 15 minutes at 180°C (350°F).",
        "Preheat the oven to 175 degrees C (350 degrees F).",
        "Preheat the oven to 350°F (180°C).",
        "Preheat the oven to 350 degrees Fahrenheit (175 degrees Celsius).",
    ],
)
def test_a_pair_of_celsius_and_fahrenheit_gives_the_fahrenheit_figure_once(sentence: str) -> None:
    assert temps(sentence) == [350]


@pytest.mark.parametrize("sentence", ["Heat the oven to gas mark 4.", "Bake at gas 4 for an hour."])
def test_gas_mark_4_is_350(sentence: str) -> None:
    assert 350 in temps(sentence)


def test_every_temperature_candidate_of_a_mixed_sentence_agrees() -> None:
    assert set(temps("Preheat the oven to 180°C, 350°F, gas mark 4.")) == {350}


@pytest.mark.parametrize(
    "sentence",
    [
        "Grease a 9x13 inch pan.",
        "Grease a 9 x 13-inch baking dish.",
        "Add 2 cups of flour.",
        "Stir in 300 g flour.",
        "Pour in 250 ml milk.",
        "Roll into 1-inch balls.",
        "Use a 10 inch pan.",
        "Stir for 5 minutes.",
        "Makes 24 cookies.",
    ],
)
def test_no_false_temperatures(sentence: str) -> None:
    assert temps(sentence) == []


def test_pan_size_beside_a_real_temperature_is_not_a_candidate() -> None:
    assert temps("Bake in a 9x13-inch pan at 350 degrees for 30 minutes.") == [350]


@pytest.mark.parametrize(
    ("sentence", "first"),
    [
        ("Bake 10 to 12 minutes.", 10),
        ("Bake 10-12 min.", 10),
        ("Bake for 35 to 40 minutes, until set.", 35),
        ("Bake 1 hour 10 minutes.", 70),
        ("Bake 1 hour and 10 minutes.", 70),
        ("Bake for 1 hr 10 mins.", 70),
        ("Bake about 15 minutes.", 15),
        ("Let rest half an hour.", 30),
        ("Let stand an hour.", 60),
        ("Stir for two minutes.", 2),
        ("Bake 20min.", 20),
        ("Bake 1 1/2 hours.", 90),
        ("Chill for 2 hours.", 120),
    ],
)
def test_times_in_whole_minutes_the_lower_end_of_a_range_first(sentence: str, first: int) -> None:
    found = times(sentence)
    assert found, sentence
    assert found[0].value == first
    assert all(m.kind == "time" and isinstance(m.value, int) for m in found)


def test_a_range_offers_its_upper_end_only_after_the_lower() -> None:
    assert minutes("Bake 10 to 12 minutes.") in ([10], [10, 12])


@pytest.mark.parametrize("sentence", ["Add 2 cups flour.", "Preheat the oven to 350F.", "Makes 3 dozen."])
def test_no_false_times(sentence: str) -> None:
    assert times(sentence) == []


def test_two_times_in_one_sentence_keep_text_order() -> None:
    found = times("Cool 5 minutes, then bake 30 minutes.")
    assert [m.value for m in found] == [5, 30]
    assert found[0].word_index < found[1].word_index


def _index_of(sentence: str, word: str) -> int:
    return next(t.index for t in tokenize(sentence) if t.word == word)


@pytest.mark.parametrize(
    ("sentence", "number", "extract"),
    [
        ("Preheat oven to 350F.", "350", temperatures),
        ("Bake about 15 minutes at 180°C (350°F).", "180", temperatures),
        ("Bake in a 9x13-inch pan at 350 degrees for 30 minutes.", "350", temperatures),
        ("Bake in a 9x13-inch pan at 350 degrees for 30 minutes.", "30", times),
        ("Cool on a rack, then bake 12 minutes.", "12", times),
        ("Bake about 15 minutes at 180°C (350°F).", "15", times),
    ],
)
def test_word_position_is_the_token_index_of_the_number(sentence: str, number: str, extract: object) -> None:
    found: list[NumberMention] = extract(sentence)  # type: ignore[operator]
    assert found
    assert found[0].word_index == _index_of(sentence, number)


def test_gas_mark_position_is_where_the_mark_starts() -> None:
    sentence = "Heat the oven to gas mark 4."
    (m,) = [m for m in temperatures(sentence) if m.unit == "gas"]
    assert m.word_index == _index_of(sentence, "gas")


def test_typographic_degree_signs_and_dashes() -> None:
    assert temps("Bake at 180ºC.") == [350]
    assert minutes("Bake 10–12 minutes.")[0] == 10
