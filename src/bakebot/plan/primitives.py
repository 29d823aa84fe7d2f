"""Baking primitives as data (paper 4.3).

Each :class:`Primitive` has STRIPS preconditions at the level of baking (each with the
sentence to say when it is unmet), its symbolic effects on the predicates, and its goal
for the motion planner: the primitive's own atoms plus :data:`~vocabulary.REST` (base at
the table, arms free, tools back), so every primitive starts and ends in the same pose.
``{bowl}`` in an atom stands for the bowl of the poured ingredient.
"""

from __future__ import annotations

from dataclasses import dataclass

from bakebot.vocabulary import MIXING_BOWL, OVEN, PAN, REST, Atom

KINDS: tuple[str, ...] = ("pour", "mix", "scrape", "preheat", "bake", "grease", "wait", "ask-human")
ROBOT_KINDS: tuple[str, ...] = KINDS[:-1]


@dataclass(frozen=True, slots=True)
class Primitive:
    kind: str
    needs: tuple[tuple[Atom, str], ...]  # (atom, what is wrong when it does not hold)
    add: frozenset[Atom]
    delete: frozenset[Atom]
    target: frozenset[Atom]  # the primitive's own goal atoms, without REST

    def bind(self, bowl: str | None) -> Primitive:
        """The primitive with ``{bowl}`` replaced by a bowl object."""

        def sub(atom: Atom) -> Atom:
            return tuple(bowl if (x == "{bowl}" and bowl is not None) else x for x in atom)

        return Primitive(
            self.kind,
            tuple((sub(a), msg.replace("{bowl}", bowl or "?")) for a, msg in self.needs),
            frozenset(map(sub, self.add)),
            frozenset(map(sub, self.delete)),
            frozenset(map(sub, self.target)),
        )

    @property
    def goal(self) -> frozenset[Atom]:
        return self.target | REST if self.target else frozenset()


_B = "{bowl}"
PRIMITIVES: dict[str, Primitive] = {
    "pour": Primitive(
        "pour",
        needs=((("on-table", _B), "{bowl} is not on the table (already poured?)"),),
        add=frozenset({("poured", _B), ("discarded", _B), ("nonempty", MIXING_BOWL)}),
        delete=frozenset({("on-table", _B), ("empty", MIXING_BOWL)}),
        target=frozenset({("poured", _B), ("discarded", _B)}),
    ),
    "mix": Primitive(
        "mix",
        needs=((("nonempty", MIXING_BOWL), "the mixing bowl is empty"),),
        add=frozenset({("mixed", MIXING_BOWL)}),
        delete=frozenset(),
        target=frozenset({("mixed", MIXING_BOWL)}),
    ),
    "scrape": Primitive(
        "scrape",
        needs=((("nonempty", MIXING_BOWL), "the mixing bowl is empty"),),
        add=frozenset({("empty", MIXING_BOWL), ("nonempty", PAN)}),
        delete=frozenset({("nonempty", MIXING_BOWL), ("empty", PAN)}),
        target=frozenset({("empty", MIXING_BOWL), ("nonempty", PAN)}),
    ),
    "preheat": Primitive(
        "preheat",
        needs=((("pan-on-table", PAN), "the oven is not empty"),),
        add=frozenset({("oven-hot", OVEN), ("oven-set", OVEN)}),
        delete=frozenset(),
        target=frozenset({("oven-set", OVEN)}),
    ),
    "bake": Primitive(
        "bake",
        needs=(
            (("pan-on-table", PAN), "the oven is not empty"),
            (("oven-hot", OVEN), "the oven was never preheated"),
            (("nonempty", PAN), "the pan is empty"),
        ),
        add=frozenset({("baked", PAN)}),
        delete=frozenset(),
        target=frozenset({("baked", PAN)}),
    ),
    "grease": Primitive(
        "grease",
        needs=((("empty", PAN), "the pan is not empty"),),
        add=frozenset({("greased", PAN)}),
        delete=frozenset(),
        target=frozenset({("greased", PAN)}),
    ),
    "wait": Primitive(
        "wait",
        needs=(),
        add=frozenset({("waited",)}),
        delete=frozenset(),
        target=frozenset({("waited",)}),
    ),
    "ask-human": Primitive("ask-human", needs=(), add=frozenset(), delete=frozenset(), target=frozenset()),
}
