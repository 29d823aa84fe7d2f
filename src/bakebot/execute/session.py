"""One run, put together: plan assembly, the simulated robot, faults, the partner, the executor.

:func:`prepare` builds an :class:`~bakebot.execute.executor.Executor` for an ActionPlan and
:class:`RunOptions`; given a run folder it writes ``run.json`` (the options) there, and
:func:`resume` rebuilds the same executor from that folder and its last checkpoint.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from pathlib import Path

from bakebot.errors import BakebotError, ConfigError
from bakebot.execute import checkpoint as ckpt
from bakebot.execute.events import Observer
from bakebot.execute.executor import Executor
from bakebot.execute.policy import get_policy
from bakebot.kitchen import ActionPlan
from bakebot.plan import BakingPlan, Partner
from bakebot.robot.faults import FaultInjector, load_fault_profile
from bakebot.robot.interface import Robot
from bakebot.robot.sim import SimulatedRobot

RUN_FILE = "run.json"


@dataclass(frozen=True, slots=True)
class RunOptions:
    """Everything that fixes a run: with one ActionPlan, equal options give identical runs."""

    profile: str = "extended"
    faults: str = "none"
    recovery: str = "full"
    seed: int = 0
    recipe: str = ""
    gold: bool = True
    #: who answers the robot's requests (``auto`` or ``terminal``): the CLI builds the partner
    partner: str = "auto"

    def __post_init__(self) -> None:
        get_policy(self.recovery)
        load_fault_profile(self.faults)


def make_robot(ingredients: Iterable[str], faults: str, seed: int) -> Robot:
    """The simulated robot, wrapped in a fault injector unless the fault profile is ``none``."""
    robot: Robot = SimulatedRobot(tuple(ingredients), seed=seed)
    profile = load_fault_profile(faults)
    return FaultInjector(robot, profile, seed) if profile.faults else robot


def baking_plan(action_plan: ActionPlan, profile: str) -> BakingPlan:
    from bakebot.plan import assemble, load_profile

    return assemble(action_plan, load_profile(profile))


def prepare(
    action_plan: ActionPlan,
    options: RunOptions,
    partner: Partner,
    observers: Iterable[Observer] = (),
    run_dir: str | Path | None = None,
    plan: BakingPlan | None = None,
) -> Executor:
    """An executor ready to :meth:`~Executor.run` the plan of ``action_plan`` under ``options``."""
    from bakebot.plan.motion import PyperplanPlanner
    from bakebot.plan.vocabulary import objects_for

    plan = plan if plan is not None else baking_plan(action_plan, options.profile)
    robot = make_robot(action_plan.ingredient_ids, options.faults, options.seed)
    executor = Executor(
        plan,
        robot,
        PyperplanPlanner(),
        partner,
        get_policy(options.recovery),
        objects_for(action_plan.ingredient_ids),
        observers=observers,
        run_dir=run_dir,
        seed=options.seed,
        options=asdict(options),
    )
    if run_dir is not None:
        ckpt.write_json_atomic(Path(run_dir) / RUN_FILE, asdict(options))
    return executor


def read_options(run_dir: str | Path) -> RunOptions:
    """The options an earlier run was started with (``run.json`` of its folder)."""
    path = Path(run_dir) / RUN_FILE
    if not path.is_file():
        raise BakebotError(f"{run_dir}: no {RUN_FILE}; expected the folder of a run started with --out")
    try:
        return RunOptions(**json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, TypeError) as e:
        raise ConfigError(f"{path}: cannot read the run options: {e}") from None


def resume(
    action_plan: ActionPlan, run_dir: str | Path, partner: Partner, observers: Iterable[Observer] = ()
) -> Executor:
    """The executor of the run in ``run_dir``, back at its last checkpoint."""
    options = read_options(run_dir)
    data = ckpt.load(run_dir)
    executor = prepare(action_plan, options, partner, observers, run_dir)
    return executor.restore(data)
