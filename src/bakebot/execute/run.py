"""A run as one library call: an ActionPlan cooked by a robot, in a folder the run owns.

:func:`cook` does the whole job: it assembles the baking plan once, builds the robot (by
name through :mod:`bakebot.robot.registry`, ``"sim"`` today, or from a factory) with the
fault profile's injector around it, runs the :class:`~bakebot.execute.executor.Executor`
and, given a run folder, writes ``run.json``, a checkpoint after every primitive and
``report.json`` at the end. :func:`start` and :func:`resume` are the same in two steps,
for a caller that shows the plan before it cooks (the CLI): each returns a :class:`Run`
holding the folder's lock until it is closed.

``run.json`` stores the options and the ActionPlan itself, so a resumed run never reads
or infers the recipe again: a changed recipe file or model cannot change a saved run.
A run owns its folder: a second run on it while the first runs is refused (an
``fcntl.flock`` on ``run.lock``, held for the run's life), and a finished run (its
``report.json``) is replaced only when asked to (``force``).
"""

from __future__ import annotations

import fcntl
import os
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from pathlib import Path
from types import TracebackType
from typing import IO, Any

from bakebot.errors import BakebotError, ConfigError
from bakebot.execute import checkpoint
from bakebot.execute.events import Event, Observer
from bakebot.execute.executor import Executor
from bakebot.execute.policy import get_policy
from bakebot.execute.report import RunReport, StopReason
from bakebot.execute.timeline import TIMELINE
from bakebot.kitchen import ActionPlan
from bakebot.plan import AutoPartner, BakingPlan, Partner, PyperplanPlanner, assemble, load_profile
from bakebot.robot.registry import RobotFactory, build_robot, check_fault_profile
from bakebot.serialise import from_data, to_data

RUN_FILE = "run.json"
REPORT = "report.json"
LOCK = "run.lock"
RUN_FILE_VERSION = 2


@dataclass(frozen=True, slots=True)
class RunOptions:
    """Everything that fixes a run: with one ActionPlan, equal options give identical runs."""

    profile: str = "extended"
    faults: str = "none"
    recovery: str = "full"
    seed: int = 0
    #: where the ActionPlan came from (a record only: the plan itself is in ``run.json``)
    recipe: str = ""
    gold: bool = True
    #: who answers the robot's requests (``auto`` or ``terminal``): the CLI builds the partner
    partner: str = "auto"

    def __post_init__(self) -> None:
        get_policy(self.recovery)
        check_fault_profile(self.faults)


class _FolderLock:
    """An exclusive ``flock`` on the run folder's lock file, which names the process holding it."""

    def __init__(self, run_dir: Path) -> None:
        self.path = run_dir / LOCK
        self.file: IO[str] | None = None

    def acquire(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        f = open(self.path, "a+", encoding="utf-8")  # noqa: SIM115 - held open for the run's life
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.seek(0)
            holder = f.read().strip() or "unknown"
            f.close()
            raise BakebotError(
                f"{self.path.parent}: another bakebot run (process {holder}) is using this run folder; "
                "wait for it to end, or give this run another --out"
            ) from None
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()}\n")
        f.flush()
        self.file = f

    def release(self) -> None:
        if self.file is not None:
            fcntl.flock(self.file.fileno(), fcntl.LOCK_UN)
            self.file.close()
            self.file = None


class Run:
    """One run of an ActionPlan: its options, its baking plan (assembled once) and its folder.

    Made by :func:`start` or :func:`resume`; :meth:`cook` runs it to its end. A run with a
    folder holds the folder's lock until :meth:`close` (or the end of a ``with`` block).
    """

    def __init__(
        self,
        action_plan: ActionPlan,
        options: RunOptions,
        plan: BakingPlan,
        run_dir: Path | None = None,
        robot: str | RobotFactory = "sim",
        saved: dict[str, Any] | None = None,
        lock: _FolderLock | None = None,
    ) -> None:
        self.action_plan = action_plan
        self.options = options
        self.plan = plan
        self.run_dir = run_dir
        self.robot = robot
        self._saved = saved
        self._lock = lock

    @property
    def position(self) -> int:
        """The baking primitives already done (0 for a new run)."""
        return int(self._saved["position"]) if self._saved is not None else 0

    @property
    def log(self) -> list[Event]:
        """The events of the run so far (empty for a new run)."""
        return from_data(list[Event], self._saved["log"]) if self._saved is not None else []

    def cook(self, partner: Partner | None = None, observers: Iterable[Observer] = ()) -> RunReport:
        """Run to the end of the plan, or until the run stops; write ``report.json`` when it ends.

        ``partner`` answers the robot's requests (default: an :class:`AutoPartner` when the
        options say ``auto``). An interrupt (``KeyboardInterrupt``, or a signal the caller
        turned into one) ends the cooking with a report whose outcome is
        :attr:`StopReason.SIGNAL`; the folder then holds the last checkpoint, no report,
        and :func:`resume` goes on from there.
        """
        if partner is None:
            if self.options.partner != "auto":
                raise ConfigError(f"the run's partner is {self.options.partner!r}: pass the partner to cook")
            partner = AutoPartner()
        robot = build_robot(self.robot, self.action_plan.ingredient_ids, self.options.seed, self.options.faults)
        executor = Executor(
            self.plan,
            robot,
            PyperplanPlanner(),
            partner,
            get_policy(self.options.recovery),
            observers=observers,
            run_dir=self.run_dir,
            seed=self.options.seed,
            options=asdict(self.options),
        )
        if self._saved is not None:
            executor.restore(self._saved)
        try:
            report = executor.run()
        except KeyboardInterrupt:
            return executor.report(StopReason.SIGNAL, "interrupted; the run folder holds the last checkpoint")
        if self.run_dir is not None:
            checkpoint.write_json_atomic(self.run_dir / REPORT, report.to_json())
        return report

    def close(self) -> None:
        """Let go of the run folder."""
        if self._lock is not None:
            self._lock.release()
            self._lock = None

    def __enter__(self) -> Run:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, value: BaseException | None, traceback: TracebackType | None
    ) -> None:
        self.close()


def baking_plan(action_plan: ActionPlan, profile: str) -> BakingPlan:
    """The checked baking plan of ``action_plan`` under a capability profile."""
    return assemble(action_plan, load_profile(profile)).validate()


def start(
    action_plan: ActionPlan,
    options: RunOptions,
    run_dir: str | Path | None = None,
    *,
    robot: str | RobotFactory = "sim",
    force: bool = False,
    plan: BakingPlan | None = None,
) -> Run:
    """A new run of ``action_plan``, ready to :meth:`~Run.cook`.

    Given a folder, the run takes its lock (refused while another run holds it), refuses
    a finished run there unless ``force``, clears what an earlier run left and writes
    ``run.json``. ``plan`` is the baking plan when the caller assembled it already (trials
    assemble once for all their runs); otherwise it is assembled and checked here.
    """
    the_plan = plan if plan is not None else baking_plan(action_plan, options.profile)
    if run_dir is None:
        return Run(action_plan, options, the_plan, robot=robot)
    folder = Path(run_dir)
    lock = _FolderLock(folder)
    lock.acquire()
    try:
        if (folder / REPORT).exists() and not force:
            raise BakebotError(
                f"{folder}: holds a finished run ({REPORT}); use --force to replace it, "
                "or --resume to go on with the run there"
            )
        for stale in (checkpoint.CHECKPOINT, REPORT, TIMELINE):
            (folder / stale).unlink(missing_ok=True)
        data = {"version": RUN_FILE_VERSION, "options": asdict(options), "action_plan": to_data(action_plan)}
        checkpoint.write_json_atomic(folder / RUN_FILE, data)
    except BaseException:
        lock.release()
        raise
    return Run(action_plan, options, the_plan, folder, robot, lock=lock)


def read_run(run_dir: str | Path) -> tuple[RunOptions, ActionPlan]:
    """The options and the ActionPlan a run was started with (``run.json`` of its folder)."""
    path = Path(run_dir) / RUN_FILE
    data = checkpoint.read_versioned(path, RUN_FILE_VERSION, "run", "expected the folder of a run started with --out")
    try:
        return RunOptions(**data["options"]), from_data(ActionPlan, data["action_plan"])
    except (ValueError, TypeError, KeyError, AttributeError) as e:
        raise ConfigError(f"{path}: cannot read the run: {e}") from None


def resume(run_dir: str | Path, *, robot: str | RobotFactory = "sim") -> Run:
    """The run in ``run_dir``, back at its last checkpoint, from what ``run.json`` saved."""
    folder = Path(run_dir)
    read_run(folder)  # a folder that is no run's is not locked (nor created)
    lock = _FolderLock(folder)
    lock.acquire()
    try:
        options, action_plan = read_run(folder)
        saved = checkpoint.load(folder)
        plan = baking_plan(action_plan, options.profile)
    except BaseException:
        lock.release()
        raise
    return Run(action_plan, options, plan, folder, robot, saved=saved, lock=lock)


def cook(
    action_plan: ActionPlan,
    options: RunOptions,
    *,
    robot: str | RobotFactory = "sim",
    partner: Partner | None = None,
    observers: Iterable[Observer] = (),
    run_dir: str | Path | None = None,
    force: bool = False,
    plan: BakingPlan | None = None,
) -> RunReport:
    """Cook ``action_plan`` under ``options`` and return the report (see :func:`start` and :meth:`Run.cook`)."""
    with start(action_plan, options, run_dir, robot=robot, force=force, plan=plan) as run:
        return run.cook(partner, observers)
