"""The action plan: what the language model hands to plan assembly.

An :class:`ActionPlan` is the recipe's kitchen (ingredient ids and their lines) and, per
sentence, the inferred actions with the model's probability for them (``None`` when the
actions are gold labels, not predictions).
"""

from __future__ import annotations

from dataclasses import dataclass

from bakebot.kitchen.actions import Action
from bakebot.kitchen.state import EXTENDED, ActionSpace, KitchenState, apply


@dataclass(frozen=True, slots=True)
class SentenceActions:
    text: str
    actions: tuple[Action, ...]
    p: float | None = None


@dataclass(frozen=True, slots=True)
class ActionPlan:
    title: str
    ingredients: tuple[tuple[str, str], ...]  # (id, ingredient line)
    sentences: tuple[SentenceActions, ...]

    @property
    def ingredient_ids(self) -> tuple[str, ...]:
        return tuple(i for i, _ in self.ingredients)

    @property
    def actions(self) -> tuple[Action, ...]:
        return tuple(a for s in self.sentences for a in s.actions)

    def initial_state(self) -> KitchenState:
        return KitchenState.initial(self.ingredient_ids)

    def states(self, space: ActionSpace = EXTENDED) -> list[KitchenState]:
        """The kitchen state before each action and after the last."""
        state = self.initial_state()
        out = [state]
        for a in self.actions:
            state = apply(state, a, space)
            out.append(state)
        return out
