"""From kitchen actions to a robot plan (paper 4.3, 4.4).

``assemble(action_plan, profile)`` gives a :class:`BakingPlan`: the sequence of baking
primitives and ask-human states the executor walks, checked with ``validate()``. For each
primitive a :class:`MotionPlanner` (``PyperplanPlanner``) plans motion primitives of the
shipped PDDL domain from the current predicates to the primitive's goal. The
vocabulary shared with the robot is :mod:`bakebot.vocabulary`.

This package imports the kitchen model and the shared vocabulary only.
"""

from bakebot.plan.baking import BakingPlan, BakingStep, assemble
from bakebot.plan.motion import (
    Effects,
    MotionPlanner,
    MotionStep,
    PyperplanPlanner,
    effects,
    operator_names,
    simulate,
)
from bakebot.plan.partner import (
    AutoPartner,
    Partner,
    PartnerAnswer,
    ScriptedPartner,
    TerminalPartner,
)
from bakebot.plan.profiles import Profile, known_profiles, load_profile
from bakebot.vocabulary import Atom, initial_predicates, objects_for, observable

__all__ = [
    "Atom",
    "AutoPartner",
    "BakingPlan",
    "BakingStep",
    "Effects",
    "MotionPlanner",
    "MotionStep",
    "Partner",
    "PartnerAnswer",
    "Profile",
    "PyperplanPlanner",
    "ScriptedPartner",
    "TerminalPartner",
    "assemble",
    "effects",
    "initial_predicates",
    "known_profiles",
    "load_profile",
    "objects_for",
    "observable",
    "operator_names",
    "simulate",
]
