"""The kitchen's rules are written once: what actions() offers is what check() accepts.

Property tests (Hypothesis) over random reachable states of every action space, and over
arbitrary hand-built states.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from bakebot.kitchen import SPACES, Action, ActionSpace, Kind, KitchenState, actions, check, run
from bakebot.kitchen.actions import LEGACY_KINDS, NUMBER_KINDS
from bakebot.kitchen.state import OFFERED, RULES

ids = st.lists(st.from_regex(r"[a-z]{1,6}", fullmatch=True), max_size=5, unique=True)
numbers = st.lists(st.integers(min_value=0, max_value=500), max_size=3)
spaces = st.sampled_from(sorted(SPACES.values(), key=lambda s: s.name))


def universe(state: KitchenState, temps: list[int], mins: list[int]) -> list[Action]:
    """Every action of every kind with the arguments actions() can offer, and a few it cannot."""
    out = [Action(Kind.POUR, i) for i in (*state.ingredients, *state.bowl, *state.pan, "not-listed")]
    for kind in Kind:
        if kind is Kind.POUR:
            continue
        out.append(Action(kind))
        if kind in NUMBER_KINDS:
            out += [Action(kind, n) for n in (temps if kind is Kind.PREHEAT else mins)]
    return out


def assert_rules_agree(state: KitchenState, space: ActionSpace, temps: list[int], mins: list[int]) -> None:
    offered = list(actions(state, space, temps, mins))
    assert len(offered) == len(set(offered)), offered
    for a in offered:  # everything offered passes the check
        assert check(state, a, space) is None, f"{a} offered in {state.describe()}: {check(state, a, space)}"
    for a in universe(state, temps, mins):  # everything the check accepts is offered
        if check(state, a, space) is None and a.kind not in LEGACY_KINDS:
            assert a in offered, f"{a} accepted but not offered in {state.describe()} ({space.name})"
    # the 2012 no-ops: accepted where the space has them, never offered
    assert not {a.kind for a in offered} & LEGACY_KINDS


@st.composite
def reachable(draw: st.DrawFn) -> tuple[ActionSpace, KitchenState, list[int], list[int]]:
    """A space, a state reached from a recipe's start by a random walk of allowed actions
    (the 2012 no-ops among them where the space has them), and candidate numbers."""
    space, temps, mins = draw(spaces), draw(numbers), draw(numbers)
    state = KitchenState.initial(draw(ids))
    legacy = [Action(k) for k in sorted(LEGACY_KINDS, key=lambda k: k.value) if space.allows(k)]
    for _ in range(draw(st.integers(min_value=0, max_value=20))):
        a = draw(st.sampled_from([*actions(state, space, temps, mins), *legacy]))
        state = run(state, [a], space)
    return space, state, temps, mins


@settings(max_examples=300, deadline=None)
@given(reachable())
def test_offered_actions_and_the_check_agree_on_reachable_states(
    case: tuple[ActionSpace, KitchenState, list[int], list[int]],
) -> None:
    space, state, temps, mins = case
    assert_rules_agree(state, space, temps, mins)


@st.composite
def any_state(draw: st.DrawFn) -> KitchenState:
    """A state with any contents, reachable or not (an oven in use, a pan before a bowl...)."""
    names = draw(ids)
    split = sorted(draw(st.lists(st.integers(0, len(names)), min_size=2, max_size=2)))
    unused, bowl, pan = names[: split[0]], names[split[0] : split[1]], names[split[1] :]
    return KitchenState(
        unused=tuple(unused), bowl=tuple(bowl), mixed=draw(st.booleans()), pan=tuple(pan),
        greased=draw(st.booleans()), baked=draw(st.booleans()), oven=tuple(draw(st.lists(st.just("pan"), max_size=1))),
        preheated=draw(st.booleans()), ingredients=tuple(names),
    )


@settings(max_examples=300, deadline=None)
@given(spaces, any_state(), numbers, numbers)
def test_offered_actions_and_the_check_agree_on_any_state(
    space: ActionSpace, state: KitchenState, temps: list[int], mins: list[int]
) -> None:
    assert_rules_agree(state, space, temps, mins)


def test_every_kind_has_one_rule_and_the_offered_kinds_keep_the_kitchens_order() -> None:
    assert set(RULES) == set(Kind)
    assert OFFERED == (Kind.POUR, Kind.MIX, Kind.SCRAPE, Kind.PREHEAT, Kind.BAKE, Kind.GREASE, Kind.WAIT, Kind.HUMAN)


def test_an_oven_in_use_refuses_preheat_and_bake_in_both_rules() -> None:
    state = KitchenState(unused=(), pan=("flour",), preheated=True, oven=("pan",), ingredients=("flour",))
    space = SPACES["extended"]
    assert check(state, Action(Kind.BAKE), space) == "the oven is not empty"
    assert check(state, Action(Kind.PREHEAT, 350), space) == "the oven is not empty"
    offered = {a.kind for a in actions(state, space, [350], [20])}
    assert not offered & {Kind.BAKE, Kind.PREHEAT}
