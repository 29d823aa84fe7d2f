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

from bakebot.errors import BakebotError, PlanError
from bakebot.execute import checkpoint as ckpt
from bakebot.execute import planning as P
from bakebot.execute.events import Event, Observer
from bakebot.execute.policy import Policy
from bakebot.execute.report import DONE, HUMAN, STOPPED, RunReport, StepRecord
from bakebot.plan import BakingPlan, MotionPlanner, Partner
from bakebot.robot.interface import Atom, Robot, Status
from bakebot.robot.layout import GRASP_POSITIONS, MIXING_BOWL, Placement, free_positions

#: minutes the partner takes for a step (the simulated kitchen's assumption)
HUMAN_MINUTES = 5.0
#: how often a partner's "retry" sends the step back to the robot (or, for a
#: user-interaction state, how often the partner is asked again)
RETRY_ROUNDS = 2


class Executor:
    """Runs ``plan`` on ``robot``; ``objects`` maps every planning object to its type
    (``vocabulary.objects_for``). Construct, then :meth:`run`; or :meth:`restore` a checkpoint first."""

    def __init__(
        self,
        plan: BakingPlan,
        robot: Robot,
        planner: MotionPlanner,
        partner: Partner,
        policy: Policy,
        objects: Mapping[str, str],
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
        self.objects = dict(objects)
        self.observers = list(observers)
        self.run_dir = Path(run_dir) if run_dir is not None else None
        self.seed = seed
        self.options = dict(options or {})
        self.position = 0
        self.log: list[Event] = []
        self.records: list[StepRecord] = []
        self.faults: list[dict[str, Any]] = []
        self.human_requests: list[dict[str, Any]] = []
        self.outcome = ""
        self.reason = ""

    # --- the run -----------------------------------------------------------------------
    def run(self) -> RunReport:
        """Run from the current position to the end of the plan, or until the run stops."""
        steps = P.steps_of(self.plan)
        if self.position == 0 and not self.log:
            self._emit("run-start", None, {"steps": len(steps), "policy": self.policy.name, "seed": self.seed})
        while self.position < len(steps) and not self.outcome:
            step = steps[self.position]
            record = self._run_step(step)
            self.records.append(record)
            self.position += 1
            if record.outcome == STOPPED:
                self.outcome, self.reason = STOPPED, record.reason
            self._checkpoint()
        if not self.outcome:
            self.outcome = DONE
            self.reason = "the dish is done"
        report = self.report()
        self._emit("run-end", None, {"outcome": self.outcome, "reason": self.reason})
        return report

    def report(self) -> RunReport:
        snapshot = getattr(self.robot, "snapshot", None)
        world = snapshot() if snapshot is not None else {}
        return RunReport(
            title=P.title_of(self.plan),
            seed=self.seed,
            options=self.options,
            plan=[P.describe(s) for s in P.steps_of(self.plan)],
            steps=list(self.records),
            outcome=self.outcome or STOPPED,
            reason=self.reason,
            minutes=round(self.robot.clock(), 3),
            faults=list(self.faults),
            human_requests=list(self.human_requests),
            final_world=_world_of(world),
        )

    # --- one baking primitive ------------------------------------------------------------
    def _run_step(self, step: Any) -> StepRecord:
        index = P.index_of(step, self.position)
        record = StepRecord(index, P.kind_of(step), P.action_text(step), P.sentence_of(step), self.robot.clock())
        self._emit("step-start", index, P.describe(step))
        goal = P.goal_of(step)
        if P.is_user_interaction(step):
            self._user_step(step, record)
        else:
            self._robot_step(step, record, goal)
        record.end = self.robot.clock()
        self._emit("step-end", index, {"outcome": record.outcome, "tries": record.tries, "reason": record.reason})
        return record

    def _robot_step(self, step: Any, record: StepRecord, goal: frozenset[Atom]) -> None:
        for round_ in range(1 + RETRY_ROUNDS):
            why = self._attempt(step, record, goal)
            if why is None:
                record.outcome = DONE
                return
            if not self.policy.ask_human:
                record.outcome, record.reason = STOPPED, why
                return
            answer = self._ask(record, P.handover_request(step, why), why)
            if answer == "done":
                self.robot.assisted(goal, HUMAN_MINUTES)
                record.outcome, record.reason = HUMAN, why
                return
            if answer != "retry" or round_ == RETRY_ROUNDS:
                record.outcome = STOPPED
                record.reason = f"the partner answered {answer} to the step the robot could not finish: {why}"
                return

    def _attempt(self, step: Any, record: StepRecord, goal: frozenset[Atom]) -> str | None:
        """Plan and run the primitive within the policy's tries; None when the goal holds, else why not."""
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
            objects = self.robot.perceive() if P.at_table(self.robot.predicates()) else ()
            state = _one_grasp_each(self.robot.predicates() - excluded) | achieved
            if goal <= state:
                return None
            try:
                motions = P.solve(self.planner, state, goal, self.objects)
            except PlanError as e:
                last = f"no motion plan: {e}"
                self._failure(record, {"status": "plan", "reason": last})
                if excluded:
                    excluded.clear()  # every grasp position was ruled out: try them again
                continue
            if tries > 1:
                record.replans += 1
            self._emit("plan", record.index, {"try": record.tries, "motions": [P.motion_text(m) for m in motions]})
            failed = False
            for motion in motions:
                operator, args = P.motion_parts(motion)
                params = self._parameters(step, operator, args, objects, failed_rim)
                out = self.robot.execute(operator, args, params)
                record.motions += 1
                self._emit(
                    "motion",
                    record.index,
                    {"operator": operator, "args": list(args), "params": dict(params), "status": out.status.value,
                     "minutes": out.minutes, "reason": out.reason, "cause": out.cause},
                )
                if out.ok:
                    achieved |= P.outcomes_of(motion)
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
                self._emit("replan", record.index, {"after": last, "try": record.tries})
        return f"serious fault: {serious}" if serious else f"gave up after {tries} tries: {last}"

    def _parameters(
        self, step: Any, operator: str, args: tuple[str, ...], objects: Sequence[Any], failed_rim: set[str]
    ) -> dict[str, Any]:
        params: dict[str, Any] = {}
        number = P.number_of(step)
        if operator == "set-oven" and number is not None:
            params["temperature"] = number
        if operator in ("bake-pan", "wait") and number is not None:
            params["minutes"] = number
        if operator == "grasp-rim":
            seen = tuple(Placement(o.name, "", o.x, o.y, o.radius) for o in objects)
            mixer = next((p for p in seen if p.name == MIXING_BOWL), None)
            free = free_positions(mixer, seen) if mixer is not None else ("6",)
            choice = [p for p in free if p not in failed_rim] or list(free) or ["6"]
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

    def _user_step(self, step: Any, record: StepRecord) -> None:
        """A user-interaction state: the partner does the step (asked again on retry)."""
        why = "the robot has no baking primitive for this step"
        answer = "retry"
        for _ in range(1 + RETRY_ROUNDS):
            answer = self._ask(record, P.user_request(step), why)
            if answer != "retry":
                break
        if answer == "done":
            self.robot.assisted(P.human_goal(step), HUMAN_MINUTES)
            record.outcome, record.reason = HUMAN, why
        else:
            record.outcome = STOPPED
            record.reason = f"the partner answered {answer} to a step the robot cannot do: {record.action}"

    def _ask(self, record: StepRecord, request: str, why: str) -> str:
        answer = P.ask(self.partner, request)
        self.human_requests.append({"step": record.index, "action": record.action, "sentence": record.sentence,
                                    "request": request, "why": why, "answer": answer, "clock": self.robot.clock()})
        self._emit("human", record.index, {"request": request, "why": why, "answer": answer})
        return answer

    def _failure(self, record: StepRecord, entry: dict[str, Any]) -> None:
        entry.setdefault("clock", self.robot.clock())
        record.failures.append(entry)

    # --- events and checkpoints ---------------------------------------------------------
    def _emit(self, kind: str, step: int | None, data: dict[str, Any]) -> None:
        event = Event(kind, step, round(self.robot.clock(), 3), data)
        self.log.append(event)
        for observer in self.observers:
            observer.notify(event)

    def _checkpoint(self) -> None:
        if self.run_dir is None:
            return
        snapshot = getattr(self.robot, "snapshot", None)
        if snapshot is None:
            raise BakebotError("checkpoints need a robot that can take a snapshot of its state")
        event = Event("checkpoint", None, round(self.robot.clock(), 3), {"position": self.position})
        self.log.append(event)
        ckpt.save(
            self.run_dir,
            {
                "position": self.position,
                "outcome": self.outcome,
                "reason": self.reason,
                "robot": snapshot(),
                "log": [e.to_json() for e in self.log],
                "records": [r.to_json() for r in self.records],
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
        restore = getattr(self.robot, "restore", None)
        if restore is None:
            raise BakebotError("resuming needs a robot whose state can be restored")
        restore(data["robot"])
        self.position = int(data["position"])
        self.outcome = str(data.get("outcome", ""))
        self.reason = str(data.get("reason", ""))
        self.log = [Event.from_json(e) for e in data["log"]]
        self.records = [StepRecord.from_json(r) for r in data["records"]]
        self.faults = list(data["faults"])
        self.human_requests = list(data["human_requests"])
        return self


def _one_grasp_each(state: frozenset[Atom]) -> frozenset[Atom]:
    """``state`` with one ``reachable`` position per bowl: the first free one in the order
    6, 3, 9, 12 o'clock. The executor, not the search, picks the grasp (paper 4.4 step 3)."""
    order = {P.grasp_object(p): n for n, p in enumerate(GRASP_POSITIONS)}
    best: dict[str, Atom] = {}
    for atom in state:
        if atom[0] == "reachable" and len(atom) == 3:
            kept = best.get(atom[1])
            if kept is None or order.get(atom[2], 99) < order.get(kept[2], 99):
                best[atom[1]] = atom
    return frozenset(a for a in state if a[0] != "reachable") | frozenset(best.values())


def _world_of(snapshot: Mapping[str, Any]) -> dict[str, Any]:
    """The world inside a robot's snapshot (a fault injector's snapshot wraps the robot's)."""
    if "world" in snapshot:
        return dict(snapshot["world"])
    inner = snapshot.get("robot")
    return _world_of(inner) if isinstance(inner, Mapping) else {}
