"""Recovery policies: what the executor does when a motion primitive fails (paper 4.4, 5.1)."""

from __future__ import annotations

from dataclasses import dataclass

from bakebot.errors import ConfigError


@dataclass(frozen=True, slots=True)
class Policy:
    """How hard the executor tries before it gives a baking primitive up.

    ``max_tries`` bounds the plans made for one baking primitive (the first and each
    replan after a failure). ``other_grasps`` rules out, for the rest of the primitive, a
    grasp position at which a grasp failed, so the replan uses another of the four.
    ``ask_human`` hands the step to the partner after a serious fault or when the tries
    run out, instead of ending the run.
    """

    name: str
    max_tries: int = 4
    other_grasps: bool = False
    ask_human: bool = False

    def __post_init__(self) -> None:
        if self.max_tries < 1:
            raise ConfigError(f"policy {self.name}: max_tries must be at least 1; got {self.max_tries}")


#: no recovery at all: the first failure ends the run (a baseline for the others)
NONE = Policy("none", max_tries=1)
#: the paper's runs: minor failures replanned at run time; a serious fault ends the run
PAPER = Policy("paper", max_tries=4)
#: the paper's, and a grasp position that failed is ruled out for the replan
GRASPS = Policy("grasps", max_tries=4, other_grasps=True)
#: replanning, the other grasp positions, and the human partner redoing a step
FULL = Policy("full", max_tries=4, other_grasps=True, ask_human=True)

POLICIES = {p.name: p for p in (NONE, PAPER, GRASPS, FULL)}


def get_policy(name: str) -> Policy:
    try:
        return POLICIES[name]
    except KeyError:
        raise ConfigError(f"unknown recovery policy {name!r}; expected one of {', '.join(POLICIES)}") from None
