"""Executing a baking plan on a robot (paper 4.4, 5.1).

* :mod:`~bakebot.execute.executor`: per baking primitive, read the predicates, plan the
  motion primitives, run them, replan on failure, hand steps to the partner, checkpoint.
* :mod:`~bakebot.execute.policy`: the recovery policies ``paper`` (replan after minor
  failures; a serious fault or running out of tries ends the run) and ``full`` (also rule
  out a grasp position that failed, and ask the partner to redo a step after a serious
  fault or when the tries run out).
* :mod:`~bakebot.execute.events`: events and the observers attached from outside.
* :mod:`~bakebot.execute.run`: the run as one library call, :func:`cook` (or
  :func:`start` / :func:`resume` and :meth:`Run.cook`): the plan assembled once, the robot
  built by name or factory with its faults, the run folder locked, run.json, report.json.
* :mod:`~bakebot.execute.checkpoint`: atomic checkpoints; :mod:`bakebot.evaluate.trials`
  repeats one recipe many times.
* :mod:`~bakebot.execute.report` and :mod:`~bakebot.execute.timeline`: what a run leaves.

Choices where the paper is silent: a grasp position is chosen at planning time among
those the latest perception shows free (both policies: "if planning ... from a bowl grasp
pose fails another pose is attempted", 4.4.1); what ``full`` adds is ruling out, for the
rest of the primitive, a position at which a grasp failed at run time. Tries are bounded
at four plans per baking primitive. The partner takes five simulated minutes per step.
"""

from bakebot.execute.events import Callback, Event, EventKind, EventLog, Observer
from bakebot.execute.executor import Executor
from bakebot.execute.policy import FULL, PAPER, POLICIES, Policy, get_policy
from bakebot.execute.report import RunReport, StepOutcome, StepRecord, StopReason
from bakebot.execute.run import Run, RunOptions, cook, resume, start

__all__ = [
    "FULL",
    "PAPER",
    "POLICIES",
    "Callback",
    "Event",
    "EventKind",
    "EventLog",
    "Executor",
    "Observer",
    "Policy",
    "Run",
    "RunOptions",
    "RunReport",
    "StepOutcome",
    "StepRecord",
    "StopReason",
    "cook",
    "get_policy",
    "resume",
    "start",
]
