"""The executor (paper 4.4): run a baking plan on a robot, primitive by primitive.

For each baking primitive the executor (1) reads the Boolean predicates from the robot,
(2) plans the motion primitives that reach the primitive's goal, (3) parametrizes them
(grasp positions, oven temperature, minutes), and (4) runs them one by one. When a motion
primitive fails it looks at the world again and replans, within the tries of its
:class:`~bakebot.execute.policy.Policy`; a user-interaction state, and under the ``full``
policy a step the robot could not finish, goes to the human :class:`Partner`. After every
baking primitive it writes a checkpoint, so an interrupted run can be resumed and ends
as the uninterrupted one would.

Observers receive every :class:`~bakebot.execute.events.Event`; the executor prints
nothing. An exception raised by an observer, a ``KeyboardInterrupt`` or a signal turned
into one stops the run; the run folder then holds the last checkpoint.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

from bakebot.errors import PlanError
from bakebot.execute import checkpoint
from bakebot.execute.events import Event, EventKind, Observer
from bakebot.execute.policy import Policy
from bakebot.execute.report import RunReport, StepOutcome, StepRecord, StopReason
from bakebot.plan import BakingPlan, BakingStep, MotionPlanner, Partner, PartnerAnswer
from bakebot.robot.interface import DetectedObject, Robot, Status
from bakebot.serialise import from_data, to_data
from bakebot.vocabulary import GRASP_POSITIONS, MIXING_BOWL, TABLE, Atom, position

#: minutes the partner takes for a step (the simulated kitchen's assumption)
HUMAN_MINUTES = 5.0
#: how often a partner's "retry" sends the step back to the robot (or, for a
#: user-interaction state, how often the partner is asked again)
RETRY_ROUNDS = 2


class Executor:
    """Runs ``plan`` on ``robot``. Construct, then :meth:`run`; or :meth:`restore` a checkpoint first."""

    def __init__(
        self,
        plan: BakingPlan,
        robot: Robot,
        planner: MotionPlanner,
        partner: Partner,
        policy: Policy,
        observers: Iterable[Observer] = (),
        run_dir: str | Path | None = None,
        seed: int = 0,
        options: Mapping[str, Any] | None = None,
    ) -> None:
        self.plan = plan
        self.robot = robot
        self.planner = planner
        self.partner = partner
        self.policy = policy
        self.observers = list(observers)
        self.run_dir = Path(run_dir) if run_dir is not None else None
        self.seed = seed
        self.options = dict(options or {})
        self.position = 0
        self.log: list[Event] = []
        self.records: list[StepRecord] = []
        self.faults: list[dict[str, Any]] = []
        self.human_requests: list[dict[str, Any]] = []
        self.outcome: StopReason | None = None
        self.reason = ""

    # --- the run -----------------------------------------------------------------------
    def run(self) -> RunReport:
        """Run from the current position to the end of the plan, or until the run stops."""
        steps = self.plan.steps
        if self.position == 0 and not self.log:
            self._emit(EventKind.RUN_START, None, {"steps": len(steps), "policy": self.policy.name, "seed": self.seed})
        while self.position < len(steps) and self.outcome is None:
            record, stop = self._run_step(steps[self.position])
            self.records.append(record)
            self.position += 1
            if stop is not None:
                self.outcome, self.reason = stop, record.reason
            self._checkpoint()
        if self.outcome is None:
            self.outcome = StopReason.DONE
            self.reason = "the dish is done"
        report = self.report()
        self._emit(EventKind.RUN_END, None, {"outcome": self.outcome.value, "reason": self.reason})
        return report

    def report(self, outcome: StopReason | None = None, reason: str = "") -> RunReport:
        """The report of the run so far; ``outcome`` and ``reason`` override the run's own
        (a run cut off by a signal ends with :attr:`StopReason.SIGNAL`)."""
        return RunReport(
            title=self.plan.title,
            seed=self.seed,
            options=self.options,
            plan=[s.summary() for s in self.plan.steps],
            steps=list(self.records),
            outcome=outcome or self.outcome or StopReason.SIGNAL,
            reason=reason or self.reason,
            minutes=round(self.robot.clock(), 3),
            faults=list(self.faults),
            human_requests=list(self.human_requests),
            final_world=self.robot.describe_world(),
        )

    # --- one baking primitive ------------------------------------------------------------
    def _run_step(self, step: BakingStep) -> tuple[StepRecord, StopReason | None]:
        record = StepRecord(step.index, step.kind, step.label(), step.sentence, self.robot.clock())
        self._emit(EventKind.STEP_START, step.index, step.summary())
        stop = self._user_step(step, record) if step.is_human else self._robot_step(step, record)
        record.end = self.robot.clock()
        assert record.outcome is not None
        self._emit(EventKind.STEP_END, step.index,
                   {"outcome": record.outcome.value, "tries": record.tries, "reason": record.reason})
        return record, stop

    def _robot_step(self, step: BakingStep, record: StepRecord) -> StopReason | None:
        """Run a robot primitive; the reason the run stops here, or None when it goes on."""
        for round_ in range(1 + RETRY_ROUNDS):
            failed = self._attempt(step, record)
            if failed is None:
                record.outcome = StepOutcome.DONE
                return None
            stop, why = failed
            if not self.policy.ask_human:
                record.outcome, record.reason = StepOutcome.STOPPED, why
                return stop
            answer = self._ask(record, step.handover_request(why), why)
            if answer is PartnerAnswer.DONE:
                self.robot.assisted(step.goal, HUMAN_MINUTES)
                record.outcome, record.reason = StepOutcome.HUMAN, why
                return None
            if answer is not PartnerAnswer.RETRY or round_ == RETRY_ROUNDS:
                record.outcome = StepOutcome.STOPPED
                record.reason = f"the partner answered {answer.value} to the step the robot could not finish: {why}"
                return StopReason.PARTNER_REFUSED
        raise AssertionError("unreachable: the last round returns")

    def _attempt(self, step: BakingStep, record: StepRecord) -> tuple[StopReason, str] | None:
        """Plan and run the primitive within the policy's tries; None when the goal holds, else
        why not (out of tries or a serious fault, and the reason in words)."""
        goal = step.goal
        excluded: set[Atom] = set()
        #: outcomes the motion primitives run so far made true (the robot cannot report them)
        achieved: set[Atom] = set()
        failed_rim: set[str] = set()
        tries = 0
        serious = ""
        last = ""
        while tries < self.policy.max_tries:
            tries += 1
            record.tries += 1
            seen = self.robot.perceive() if ("base-at", TABLE) in self.robot.predicates() else ()
            state = _one_grasp_each(self.robot.predicates() - excluded) | achieved
            if goal <= state:
                return None
            try:
                motions = self.planner.solve(state, goal, self.plan.objects)
            except PlanError as e:
                last = f"no motion plan: {e}"
                self._failure(record, {"status": "plan", "reason": last})
                if excluded:
                    excluded.clear()  # every grasp position was ruled out: try them again
                continue
            if tries > 1:
                record.replans += 1
            self._emit(EventKind.PLAN, record.index, {"try": record.tries, "motions": [m.call() for m in motions]})
            failed = False
            for motion in motions:
                operator, args = motion.operator, motion.args
                params = self._parameters(step, operator, seen, failed_rim)
                out = self.robot.execute(operator, args, params)
                record.motions += 1
                self._emit(
                    EventKind.MOTION,
                    record.index,
                    {"operator": operator, "args": list(args), "params": dict(params), "status": out.status.value,
                     "minutes": out.minutes, "reason": out.reason, "cause": out.cause},
                )
                if out.ok:
                    achieved |= motion.outcomes()
                    continue
                entry = {"status": out.status.value, "operator": operator, "args": list(args), "reason": out.reason,
                         "cause": out.cause, "clock": self.robot.clock(), "step": record.index}
                self._failure(record, entry)
                if out.is_fault:
                    self.faults.append({**entry, "severity": "serious" if out.status is Status.FAULT else "minor"})
                if out.status is Status.FAULT:
                    serious = out.reason
                else:
                    last = out.reason
                    if self.policy.other_grasps:
                        self._rule_out(operator, args, params, excluded, failed_rim)
                failed = True
                break
            if serious:
                break
            if not failed:
                if goal <= self.robot.predicates() | achieved:
                    return None
                last = "the motion primitives ran but the goal does not hold"
                self._failure(record, {"status": "goal", "reason": last, "clock": self.robot.clock()})
            if failed:
                self._emit(EventKind.REPLAN, record.index, {"after": last, "try": record.tries})
        if serious:
            return StopReason.SERIOUS_FAULT, f"serious fault: {serious}"
        return StopReason.OUT_OF_TRIES, f"gave up after {tries} tries: {last}"

    def _parameters(
        self, step: BakingStep, operator: str, seen: Sequence[DetectedObject], failed_rim: set[str]
    ) -> dict[str, Any]:
        params: dict[str, Any] = {}
        number = step.number
        if operator == "set-oven" and number is not None:
            params["temperature"] = number
        if operator in ("bake-pan", "wait") and number is not None:
            params["minutes"] = number
        if operator == "grasp-rim":
            free = self.robot.grasp_positions(MIXING_BOWL, seen)
            choice = [p for p in free if p not in failed_rim] or list(free) or list(GRASP_POSITIONS[:1])
            params["grasp"] = choice[0]
        return params

    @staticmethod
    def _rule_out(
        operator: str, args: tuple[str, ...], params: Mapping[str, Any], excluded: set[Atom], failed_rim: set[str]
    ) -> None:
        if operator == "grasp-bowl" and len(args) >= 3:
            excluded.add(("reachable", args[1], args[2]))
        elif operator == "grasp-rim" and "grasp" in params:
            failed_rim.add(str(params["grasp"]))

    def _user_step(self, step: BakingStep, record: StepRecord) -> StopReason | None:
        """A user-interaction state: the partner does the step (asked again on retry)."""
        why = "the robot has no baking primitive for this step"
        answer = PartnerAnswer.RETRY
        for _ in range(1 + RETRY_ROUNDS):
            answer = self._ask(record, step.request, why)
            if answer is not PartnerAnswer.RETRY:
                break
        if answer is PartnerAnswer.DONE:
            self.robot.assisted(step.partner_goal, HUMAN_MINUTES)
            record.outcome, record.reason = StepOutcome.HUMAN, why
            return None
        record.outcome = StepOutcome.STOPPED
        record.reason = f"the partner answered {answer.value} to a step the robot cannot do: {record.action}"
        return StopReason.PARTNER_REFUSED

    def _ask(self, record: StepRecord, request: str, why: str) -> PartnerAnswer:
        answer = self.partner.ask(request)
        self.human_requests.append({"step": record.index, "action": record.action, "sentence": record.sentence,
                                    "request": request, "why": why, "answer": answer.value,
                                    "clock": self.robot.clock()})
        self._emit(EventKind.HUMAN, record.index, {"request": request, "why": why, "answer": answer.value})
        return answer

    def _failure(self, record: StepRecord, entry: dict[str, Any]) -> None:
        entry.setdefault("clock", self.robot.clock())
        record.failures.append(entry)

    # --- events and checkpoints ---------------------------------------------------------
    def _emit(self, kind: EventKind, step: int | None, data: dict[str, Any]) -> None:
        event = Event(kind, step, round(self.robot.clock(), 3), data)
        self.log.append(event)
        for observer in self.observers:
            observer.notify(event)

    def _checkpoint(self) -> None:
        if self.run_dir is None:
            return
        event = Event(EventKind.CHECKPOINT, None, round(self.robot.clock(), 3), {"position": self.position})
        self.log.append(event)
        checkpoint.save(
            self.run_dir,
            {
                "position": self.position,
                "outcome": self.outcome.value if self.outcome is not None else "",
                "reason": self.reason,
                "robot": self.robot.snapshot(),
                "log": to_data(self.log),
                "records": to_data(self.records),
                "faults": self.faults,
                "human_requests": self.human_requests,
                "options": self.options,
                "seed": self.seed,
            },
        )
        for observer in self.observers:
            observer.notify(event)

    def restore(self, data: Mapping[str, Any]) -> Executor:
        """Put the executor (and its robot) back into the state of a checkpoint."""
        self.robot.restore(data["robot"])
        self.position = int(data["position"])
        outcome = str(data.get("outcome", ""))
        self.outcome = StopReason(outcome) if outcome else None
        self.reason = str(data.get("reason", ""))
        self.log = from_data(list[Event], data["log"])
        self.records = from_data(list[StepRecord], data["records"])
        self.faults = list(data["faults"])
        self.human_requests = list(data["human_requests"])
        return self


def _one_grasp_each(state: frozenset[Atom]) -> frozenset[Atom]:
    """``state`` with one ``reachable`` position per bowl: the first free one in the order
    6, 3, 9, 12 o'clock. The executor, not the search, picks the grasp (paper 4.4 step 3)."""
    order = {position(clock): n for n, clock in enumerate(GRASP_POSITIONS)}
    best: dict[str, Atom] = {}
    for atom in state:
        if atom[0] == "reachable" and len(atom) == 3:
            kept = best.get(atom[1])
            if kept is None or order.get(atom[2], 99) < order.get(kept[2], 99):
                best[atom[1]] = atom
    return frozenset(a for a in state if a[0] != "reachable") | frozenset(best.values())
