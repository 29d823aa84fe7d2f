"""The action language: parse/print round trip, malformed actions, the 2012 language."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from bakebot.errors import ActionSyntaxError, BakebotError
from bakebot.kitchen import (
    Action,
    Kind,
    bake,
    format_actions,
    grease,
    human,
    mix,
    parse_action,
    parse_actions,
    pour,
    preheat,
    scrape,
    wait,
)

LEGACY = "bakebot-2012"

ids = st.from_regex(r"[a-z0-9]{1,8}(-[a-z0-9]{1,6}){0,2}", fullmatch=True)
numbers = st.none() | st.integers(min_value=0, max_value=10_000)
new_actions = st.one_of(
    ids.map(pour),
    st.sampled_from([mix(), scrape(), grease(), human()]),
    numbers.map(preheat),
    numbers.map(bake),
    numbers.map(wait),
)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("pour(brown-sugar)", pour("brown-sugar")),
        ("pour(butter-2)", pour("butter-2")),
        ("bake(25)", bake(25)),
        ("bake()", bake()),
        ("mix()", mix()),
        ("scrape()", scrape()),
        ("preheat()", preheat()),
        ("preheat(350)", preheat(350)),
        ("grease()", grease()),
        ("wait(10)", wait(10)),
        ("wait()", wait()),
        ("human()", human()),
    ],
)
def test_parse_and_print_round_trip(text: str, action: Action) -> None:
    assert parse_action(text) == action
    assert str(action) == text
    assert parse_action(str(parse_action(text))) == action


@given(new_actions)
def test_any_action_prints_to_text_that_parses_back(action: Action) -> None:
    assert parse_action(str(action)) == action
    assert parse_action(str(action), language=LEGACY) == action


def test_white_space_around_the_parts_is_allowed() -> None:
    assert parse_action("  bake( 25 ) ") == bake(25)
    assert parse_action("pour( flour )") == pour("flour")


def test_parse_actions_and_format_actions() -> None:
    acts = parse_actions(["pour(flour)", "mix()", "bake(25)"])
    assert acts == (pour("flour"), mix(), bake(25))
    assert format_actions(acts) == "pour(flour) mix() bake(25)"
    assert format_actions(()) == "(none)"


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("pour()", "pour(ID)"),
        ("pour(Brown Sugar)", "pour(ID)"),
        ("pour(brown_sugar)", "pour(ID)"),
        ("bake(ten)", "bake(M)"),
        ("bake(37.5)", "bake(M)"),
        ("bake(-5)", "bake(M)"),
        ("preheat(350F)", "preheat(F)"),
        ("wait(a while)", "wait(M)"),
        ("mix(well)", "mix()"),
        ("human(chop)", "human()"),
        ("mix", "NAME(ARGUMENT)"),
        ("", "NAME(ARGUMENT)"),
        ("pour(flour", "NAME(ARGUMENT)"),
        ("fry(10)", "pour(), mix()"),
        ("Mix()", "NAME(ARGUMENT)"),
    ],
)
def test_malformed_action_names_the_text_and_the_expected_form(text: str, expected: str) -> None:
    with pytest.raises(ActionSyntaxError) as info:
        parse_action(text)
    err = info.value
    assert err.text == text
    assert repr(text) in str(err)
    assert expected in err.reason
    assert isinstance(err, BakebotError) and isinstance(err, ValueError)


def test_an_action_that_is_not_a_string_is_a_syntax_error() -> None:
    with pytest.raises(ActionSyntaxError, match="expected a string"):
        parse_action(5)  # type: ignore[arg-type]


def test_an_unknown_language_is_refused_with_the_valid_options() -> None:
    with pytest.raises(ValueError, match="bakebot, bakebot-2012"):
        parse_action("mix()", language="klingon")


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("noop()", Action(Kind.NOOP)),
        ("melt(butter)", Action(Kind.MELT)),
        ("frost(cake)", Action(Kind.FROST)),
        ("line(pan)", Action(Kind.LINE)),
        ("grease(pan)", grease()),
        ("bake(37.5)", Action(Kind.BAKE, 37.5)),
        ("bake(40.0)", bake(40)),
        ("pour(brown_sugar)", pour("brown_sugar")),
        ("pour(flour)", pour("flour")),
        ("preheat(350)", preheat(350)),
    ],
)
def test_the_2012_language_accepts_its_own_forms(text: str, action: Action) -> None:
    assert parse_action(text, language=LEGACY) == action


@pytest.mark.parametrize("text", ["noop()", "melt(butter)", "bake(37.5)", "frost(cake)", "line(pan)"])
def test_the_new_language_refuses_the_2012_forms(text: str) -> None:
    with pytest.raises(ActionSyntaxError) as info:
        parse_action(text)
    assert info.value.text == text


def test_unknown_action_lists_the_known_ones_of_each_language() -> None:
    with pytest.raises(ActionSyntaxError) as new:
        parse_action("fry()")
    assert "noop" not in new.value.reason and "human()" in new.value.reason
    with pytest.raises(ActionSyntaxError) as old:
        parse_action("fry()", language=LEGACY)
    assert "noop()" in old.value.reason


def test_legacy_decimal_minutes_print_back() -> None:
    assert str(parse_action("bake(37.5)", language=LEGACY)) == "bake(37.5)"


def test_without_number_drops_only_numbers() -> None:
    assert bake(25).without_number() == bake()
    assert preheat(350).without_number() == preheat()
    assert wait(5).without_number() == wait()
    assert pour("flour").without_number() == pour("flour")


@given(new_actions)
def test_actions_are_hashable_values(action: Action) -> None:
    copy = parse_action(str(action))
    assert copy == action and hash(copy) == hash(action)
    assert len({action, copy}) == 1
    with pytest.raises(AttributeError):
        action.arg = "changed"  # type: ignore[misc]


def test_actions_sort_by_their_written_form() -> None:
    acts = [pour("flour"), mix(), bake(), bake(25), preheat(350)]
    assert [str(a) for a in sorted(acts, key=str)] == ["bake()", "bake(25)", "mix()", "pour(flour)", "preheat(350)"]
