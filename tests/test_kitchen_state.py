"""The kitchen state model: property tests (Hypothesis) and tiny hand-built kitchens."""

from __future__ import annotations

import copy
from collections import Counter

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bakebot.errors import PreconditionError
from bakebot.kitchen import (
    EXTENDED,
    LEGACY_2012,
    PAPER,
    PAPER_2012,
    SPACES,
    Action,
    ActionSpace,
    Kind,
    KitchenState,
    actions,
    apply,
    bake,
    check,
    grease,
    human,
    mix,
    pour,
    preheat,
    run,
    scrape,
    wait,
)
from bakebot.kitchen.state import transition

ingredient_ids = st.lists(
    st.from_regex(r"[a-z]{1,6}(-[a-z0-9]{1,3})?", fullmatch=True), min_size=0, max_size=6, unique=True
)
temperatures = st.lists(st.integers(min_value=150, max_value=500), max_size=3)
minutes = st.lists(st.integers(min_value=0, max_value=120), max_size=3)
walk_spaces = st.sampled_from([PAPER, EXTENDED])


def snapshot(state: KitchenState) -> tuple[object, ...]:
    return tuple(getattr(state, f) for f in KitchenState.__dataclass_fields__)


def every_candidate(state: KitchenState, temps: list[int], mins: list[int]) -> list[Action]:
    """Every action of the language with the given arguments, allowed or not."""
    out = [pour(i) for i in state.ingredients] + [pour("not-listed"), mix(), scrape(), grease(), human()]
    out += [preheat(), *(preheat(t) for t in temps)]
    out += [f(m) for f in (bake, wait) for m in (None, *mins)]
    return out


@st.composite
def walks(draw: st.DrawFn, space: ActionSpace | None = None) -> tuple[ActionSpace, list[KitchenState], list[Action]]:
    """A random walk of allowed actions: the states visited and the actions taken."""
    sp = space or draw(walk_spaces)
    temps, mins = draw(temperatures), draw(minutes)
    state = KitchenState.initial(draw(ingredient_ids))
    states, taken = [state], []
    for _ in range(draw(st.integers(min_value=0, max_value=25))):
        allowed = list(actions(state, sp, temps, mins))
        assert allowed, f"no action is allowed in {state.describe()}"
        a = draw(st.sampled_from(allowed))
        state = apply(state, a, sp)
        states.append(state)
        taken.append(a)
    return sp, states, taken


@settings(max_examples=150, deadline=None)
@given(st.data(), walk_spaces, ingredient_ids, temperatures, minutes)
def test_applying_an_allowed_action_never_raises_and_never_changes_the_state(
    data: st.DataObject, space: ActionSpace, ids: list[str], temps: list[int], mins: list[int]
) -> None:
    state = KitchenState.initial(ids)
    for _ in range(data.draw(st.integers(min_value=0, max_value=20), label="steps")):
        allowed = list(actions(state, space, temps, mins))
        before, before_hash = snapshot(state), hash(state)
        frozen = copy.deepcopy(state)
        for a in allowed:
            assert check(state, a, space) is None
            apply(state, a, space)  # must not raise
        assert snapshot(state) == before and hash(state) == before_hash and state == frozen
        state = apply(state, data.draw(st.sampled_from(allowed), label="action"), space)


@settings(max_examples=150, deadline=None)
@given(walks(), temperatures, minutes)
def test_offered_actions_are_exactly_the_ones_apply_accepts(
    walk: tuple[ActionSpace, list[KitchenState], list[Action]], temps: list[int], mins: list[int]
) -> None:
    space, states, _ = walk
    for state in states:
        offered = set(actions(state, space, temps, mins))
        for a in every_candidate(state, temps, mins):
            rule = check(state, a, space)
            assert (rule is None) == (a in offered), f"{a} in {state.describe()}: {rule}"
            if rule is not None:
                with pytest.raises(PreconditionError) as info:
                    apply(state, a, space)
                assert info.value.rule == rule and info.value.action == str(a)


@settings(max_examples=150, deadline=None)
@given(walks())
def test_random_walks_keep_every_ingredient_in_exactly_one_place(
    walk: tuple[ActionSpace, list[KitchenState], list[Action]],
) -> None:
    space, states, taken = walk
    for state in states:
        assert Counter(state.unused) + Counter(state.bowl) + Counter(state.pan) == Counter(state.ingredients)
        assert state.oven == ()
    final = states[-1]
    assert final.asked == sum(a.kind is Kind.HUMAN for a in taken)
    timed = [a.arg for a in taken if a.kind in (Kind.BAKE, Kind.WAIT) and isinstance(a.arg, int)]
    assert final.elapsed == sum(timed)
    if space is PAPER:
        assert not {a.kind for a in taken} & {Kind.GREASE, Kind.WAIT, Kind.HUMAN}


@settings(max_examples=100, deadline=None)
@given(walks(EXTENDED))
def test_extended_space_never_bakes_a_cold_oven_or_an_empty_pan(
    walk: tuple[ActionSpace, list[KitchenState], list[Action]],
) -> None:
    _, states, taken = walk
    for state, a in zip(states, taken, strict=False):
        if a.kind is Kind.BAKE:
            assert state.preheated and state.pan
        if a.kind is Kind.GREASE:
            assert not state.pan


@settings(max_examples=100, deadline=None)
@given(walks())
def test_pour_of_a_used_ingredient_is_refused_naming_the_rule(
    walk: tuple[ActionSpace, list[KitchenState], list[Action]],
) -> None:
    space, states, _ = walk
    final = states[-1]
    for ing in final.used:
        with pytest.raises(PreconditionError) as info:
            apply(final, pour(ing), space)
        assert info.value.rule == f"{ing!r} was already poured"
        assert str(info.value) == f"pour({ing}) is not allowed: {ing!r} was already poured"


@settings(max_examples=100, deadline=None)
@given(walks())
def test_states_are_hashable_and_equal_states_hash_equal(
    walk: tuple[ActionSpace, list[KitchenState], list[Action]],
) -> None:
    space, states, taken = walk
    again = run(KitchenState.initial(states[0].ingredients), taken, space)
    assert again == states[-1] and hash(again) == hash(states[-1])
    closed = set(states)
    assert again in closed
    assert all(hash(s) == hash(copy.deepcopy(s)) for s in states)
    assert len(closed) == len({snapshot(s) for s in states})


def test_a_state_cannot_be_changed_in_place() -> None:
    state = KitchenState.initial(["flour"])
    with pytest.raises(AttributeError):
        state.bowl = ("flour",)  # type: ignore[misc]


def test_equal_states_reached_by_different_paths_are_one_state() -> None:
    start = KitchenState.initial(["flour", "sugar"])
    a = run(start, [preheat(350), pour("flour"), pour("sugar"), mix()])
    b = run(start, [pour("flour"), pour("sugar"), mix(), preheat(350)])
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1


# Tiny hand-built kitchens


def test_initial_state() -> None:
    s = KitchenState.initial(["butter", "sugar"])
    assert s.unused == ("butter", "sugar") and s.used == ()
    assert s.bowl == () and s.pan == () and not s.preheated and s.oven_temp is None
    assert list(actions(s, PAPER)) == [pour("butter"), pour("sugar"), preheat()]


def test_initial_state_refuses_repeated_ids() -> None:
    with pytest.raises(ValueError, match="repeated: flour"):
        KitchenState.initial(["flour", "sugar", "flour"])


def test_a_whole_recipe_in_the_extended_space() -> None:
    s = run(
        KitchenState.initial(["butter", "sugar", "flour"]),
        [preheat(350), grease(), pour("butter"), pour("sugar"), mix(), pour("flour")],
    )
    assert s.bowl == ("butter", "sugar", "flour") and not s.mixed and s.greased
    s = run(s, [mix(), scrape(), bake(25), wait(10), human()])
    assert s.bowl == () and s.pan == ("butter", "sugar", "flour") and s.baked
    assert s.oven_temp == 350 and s.elapsed == 35 and s.asked == 1
    assert s.used == ("butter", "sugar", "flour") and s.unused == ()


@pytest.mark.parametrize(
    ("steps", "action", "rule"),
    [
        ([], pour("pepper"), "'pepper' is not an ingredient of this recipe"),
        ([pour("flour")], pour("flour"), "'flour' was already poured"),
        ([], mix(), "the mixing bowl is empty"),
        ([], scrape(), "the mixing bowl is empty"),
        ([pour("flour"), scrape()], bake(20), "the oven was never preheated"),
        ([preheat(350)], bake(20), "the pan is empty"),
        ([pour("flour"), scrape()], grease(), "the pan is not empty"),
    ],
)
def test_extended_space_refuses_naming_the_rule(steps: list[Action], action: Action, rule: str) -> None:
    s = run(KitchenState.initial(["flour"]), steps)
    assert check(s, action) == rule
    with pytest.raises(PreconditionError, match="is not allowed: " + rule):
        apply(s, action)


def test_paper_space_bakes_without_a_preheat_but_has_no_grease() -> None:
    s = run(KitchenState.initial(["flour"]), [pour("flour"), scrape()], PAPER)
    assert apply(s, bake(20), PAPER).baked
    for a in (grease(), wait(5), human()):
        assert check(s, a, PAPER) == f"the paper action space has no {a.kind.value}()"


def test_2012_spaces_are_loose_about_bowl_and_pan() -> None:
    s = KitchenState.initial(["flour"])
    for space in (LEGACY_2012, PAPER_2012):
        assert run(s, [scrape(), bake(10)], space).baked
    assert run(s, [pour("flour"), scrape(), grease(), Action(Kind.NOOP)], LEGACY_2012).pan == ("flour",)
    assert check(s, Action(Kind.NOOP), EXTENDED) == "the extended action space has no noop()"
    assert Action(Kind.NOOP) not in set(actions(s, LEGACY_2012))


def test_preheat_and_numbers() -> None:
    s = run(KitchenState.initial([]), [preheat(350)])
    assert s.oven_temp == 350 and s.preheated
    s = apply(s, preheat())
    assert s.preheated and s.oven_temp is None
    assert list(actions(s, EXTENDED, temperatures=[350, 350, 375], minutes=[5])) == [
        preheat(),
        preheat(350),
        preheat(375),
        grease(),
        wait(),
        wait(5),
        human(),
    ]


def test_a_hand_built_state_pours_its_unused_ingredients() -> None:
    s = KitchenState(unused=("flour",), bowl=("butter",))
    assert check(s, pour("flour")) is None
    assert apply(s, pour("flour")).bowl == ("butter", "flour")
    assert check(s, pour("butter")) == "'butter' was already poured"
    assert check(s, pour("pepper")) == "'pepper' is not an ingredient of this recipe"


def test_the_spaces_by_name() -> None:
    assert SPACES == {"paper": PAPER, "extended": EXTENDED, "bakebot-2012": LEGACY_2012, "paper-2012": PAPER_2012}


def test_describe_is_one_line() -> None:
    s = run(KitchenState.initial(["flour"]), [preheat(350), pour("flour"), mix()])
    line = s.describe()
    assert "\n" not in line and "bowl=[flour] mixed" in line and "oven=350F" in line


# A state where every field differs from its default, so a field an action should leave
# alone cannot be mistaken for one it resets.
BUSY = KitchenState(
    unused=("flour", "salt"), bowl=("butter",), mixed=True, pan=("eggs",), greased=True, baked=True,
    oven=("tray",), preheated=True, oven_temp=350, elapsed=7, asked=2, ingredients=("flour", "salt", "butter", "eggs"),
)


@pytest.mark.parametrize(
    ("action", "changes"),
    [
        (pour("flour"), {"unused": ("salt",), "bowl": ("butter", "flour"), "mixed": False}),
        (mix(), {"mixed": True}),
        (scrape(), {"bowl": (), "pan": ("eggs", "butter"), "mixed": False}),
        (preheat(375), {"oven_temp": 375}),
        (preheat(), {"oven_temp": None}),
        (bake(30), {"elapsed": 37}),
        (wait(5), {"elapsed": 12}),
        (wait(), {}),
        (grease(), {}),
        (human(), {"asked": 3}),
    ],
)
def test_each_action_changes_only_its_own_fields(action: Action, changes: dict[str, object]) -> None:
    after = transition(BUSY, action, EXTENDED)
    for name in KitchenState.__dataclass_fields__:
        assert getattr(after, name) == changes.get(name, getattr(BUSY, name)), name


def test_a_first_bake_and_a_first_grease_set_their_flags() -> None:
    s = KitchenState(unused=(), pan=("batter",), preheated=True, ingredients=("batter",))
    assert transition(s, bake(), EXTENDED).baked and transition(s, bake(), EXTENDED).elapsed == 0
    assert transition(KitchenState.initial(["a"]), grease(), EXTENDED).greased
    assert transition(KitchenState.initial(["a"]), grease(), LEGACY_2012) == KitchenState.initial(["a"])


def test_pourable_limits_the_pours_offered_and_nothing_else() -> None:
    s = KitchenState(
        unused=("flour", "salt", "sugar"), bowl=("butter",), ingredients=("flour", "salt", "sugar", "butter")
    )
    every = list(actions(s, EXTENDED))
    some = list(actions(s, EXTENDED, pourable={"sugar", "butter", "flour"}))
    assert [a for a in some if a.kind is Kind.POUR] == [pour("flour"), pour("sugar")]
    assert [a for a in some if a.kind is not Kind.POUR] == [a for a in every if a.kind is not Kind.POUR]
    assert [a for a in actions(s, EXTENDED, pourable=()) if a.kind is Kind.POUR] == []
