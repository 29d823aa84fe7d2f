"""``bakebot run`` and ``bakebot trials``: cook a recipe on the simulated robot, once or many times."""

from __future__ import annotations

import json
import signal
import sys
import time
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn
from rich.table import Table

from bakebot.errors import BakebotError
from bakebot.evaluate.trials import PAPER_FINISHED, PAPER_MEAN_MINUTES, PAPER_RUNS, TrialSummary, compare, trials
from bakebot.execute.events import Event, EventKind, Observer
from bakebot.execute.report import RunReport, StepOutcome, StopReason
from bakebot.execute.run import REPORT, Run, RunOptions, resume, start
from bakebot.execute.timeline import TIMELINE, Timeline
from bakebot.kitchen import ActionPlan, format_actions
from bakebot.plan import AutoPartner, BakingPlan, Partner, PartnerAnswer, TerminalPartner
from bakebot.robot.world import World

if TYPE_CHECKING:
    from bakebot.language import Grounder

LOW_P = 0.5  # sentences the model is less sure of are marked
#: sentences asked about before cooking when neither --questions nor --ask-below is given: a
#: few questions are worth a dish, more than a handful a cook stops reading
QUESTIONS = 3
#: exit statuses of a run cut off by Ctrl-C (SIGINT) and by SIGTERM: 128 + the signal's number
EXIT_INTERRUPTED = 128 + signal.SIGINT
EXIT_TERMINATED = 128 + signal.SIGTERM


def register(app: typer.Typer) -> None:
    app.command("run", short_help="Cook a recipe on the simulated robot.")(run_cmd)
    app.command("trials", short_help="Cook a recipe many times; compare with the paper's 27 runs.")(trials_cmd)


class LiveProgress(Observer):
    """A rich progress bar: the baking primitive, the motion primitive, the simulated clock."""

    def __init__(self, console: Console, total: int) -> None:
        self.progress = Progress(
            TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
            TextColumn("{task.fields[motion]}"), TextColumn("t={task.fields[clock]:.1f} min"),
            console=console, transient=False,
        )
        self.task = self.progress.add_task("starting", total=total, motion="", clock=0.0)
        self.step = ""

    def __enter__(self) -> LiveProgress:
        self.progress.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.progress.stop()

    def notify(self, event: Event) -> None:
        if event.kind is EventKind.STEP_START:
            self.step = f"{event.step}. {event.data.get('action', '')}"
            self.progress.update(self.task, description=self.step, motion="", clock=event.clock)
        elif event.kind is EventKind.MOTION:
            status = "" if event.data["status"] == "success" else f" [red]{event.data['status']}[/red]"
            self.progress.update(self.task, motion=f"{event.data['operator']}{status}", clock=event.clock)
        elif event.kind is EventKind.HUMAN:
            self.progress.update(self.task, motion=f"[yellow]partner: {event.data['answer']}[/yellow]")
        elif event.kind is EventKind.STEP_END:
            self.progress.advance(self.task)
            self.progress.update(self.task, clock=event.clock)


class Pacer(Observer):
    """Sleeps after every motion primitive, so a live run can be watched (and interrupted)."""

    def __init__(self, seconds: float) -> None:
        self.seconds = seconds

    def notify(self, event: Event) -> None:
        if event.kind is EventKind.MOTION:
            time.sleep(self.seconds)


class PausingPartner:
    """A partner that stops the live progress bar while the person reads and answers."""

    def __init__(self, partner: Partner, live: LiveProgress) -> None:
        self.partner = partner
        self.live = live

    def ask(self, request: str) -> PartnerAnswer:
        self.live.progress.stop()
        try:
            return self.partner.ask(request)
        finally:
            self.live.progress.start()


def _partner(name: str, as_json: bool) -> AutoPartner | TerminalPartner:
    if name == "auto":
        return AutoPartner()
    if name == "terminal":
        return TerminalPartner(output=sys.stderr if as_json else sys.stdout)
    raise BakebotError(f"unknown partner {name!r}; expected terminal or auto")


def _action_plan(recipe: str, gold: bool, model: Path | Grounder | None) -> ActionPlan:
    from bakebot.pipeline import action_plan

    if not Path(recipe).is_file():
        raise BakebotError(f"no recipe file {recipe}; expected a recipe (.json, .txt or a saved page)")
    return action_plan(recipe, model=model, gold=gold)


def _confirmed(
    action_plan: ActionPlan, grounder: Grounder, partner: AutoPartner | TerminalPartner, questions: int | None,
    ask_below: float | None, console: Console,
) -> ActionPlan:
    """The ActionPlan after asking the partner about the sentences the model is least sure of."""
    from bakebot.language.confirm import ask

    if questions is None and ask_below is None:
        questions = QUESTIONS
    if questions == 0:
        return action_plan
    confirmation = ask(grounder, action_plan, partner, questions, ask_below)
    for a in confirmation.asked:
        console.print(f"step {a.step} (p {a.p:.2f}): {a.outcome}, {format_actions(a.actions)}",
                      markup=False, highlight=False)
    return confirmation.plan


def _show_kitchen(console: Console, action_plan: ActionPlan, plan: BakingPlan) -> None:
    table = Table(title=f"{action_plan.title}: the kitchen", show_lines=False)
    for col in ("item", "ingredient id", "x (m)", "y (m)", "radius (m)", "holds"):
        table.add_column(col)
    lines = dict(action_plan.ingredients)
    for item in World.initial(action_plan.ingredient_ids).items:
        ingredient = item.name[len("bowl-"):] if item.kind == "ingredient-bowl" else ""
        table.add_row(item.name, ingredient, f"{item.x:+.2f}", f"{item.y:.2f}", f"{item.radius:.3f}",
                      lines.get(ingredient, ""))
    console.print(table)
    read = Table(title="the recipe as read: sentence -> actions (p: the model's probability; ? below 0.5)")
    for col in ("#", "sentence", "actions", "p"):
        read.add_column(col)
    for n, s in enumerate(action_plan.sentences, 1):
        p = "gold" if s.p is None else f"{s.p:.2f}" + (" ?" if s.p < LOW_P else "")
        read.add_row(str(n), s.text[:70], format_actions(s.actions), p)
    console.print(read)
    steps = Table(title="the plan: baking primitives")
    for col in ("#", "primitive", "sentence"):
        steps.add_column(col)
    for step in plan.steps:
        steps.add_row(str(step.index), step.label() + (" (partner)" if step.is_human else ""), step.sentence[:70])
    console.print(steps)


class _Terminated(KeyboardInterrupt):
    """SIGTERM, turned into an interrupt so the run stops as it does on Ctrl-C."""


def _on_sigterm(signum: int, frame: FrameType | None) -> None:
    raise _Terminated()


def run_cmd(
    recipe: str = typer.Argument("", help="recipe file; leave out with --resume"),
    profile: str = typer.Option("extended", help="baking primitives the robot has: paper or extended"),
    faults: str = typer.Option("none", help="fault profile: none or paper (or a profile file)"),
    recovery: str = typer.Option("full", help="recovery policy: none, paper, grasps or full"),
    partner: Annotated[
        str | None,
        typer.Option(help="the human partner: terminal or auto (confirms every request); default terminal, "
                     "or the interrupted run's when resuming"),
    ] = None,
    seed: int = typer.Option(0, help="seed of perception noise, durations and faults"),
    out: Annotated[Path | None, typer.Option("--out", help="run folder (default runs/<recipe-id>-<seed>)")] = None,
    resume_dir: Annotated[
        Path | None, typer.Option("--resume", help="continue the interrupted run in this folder")
    ] = None,
    force: bool = typer.Option(False, "--force", help="replace a finished run in the --out folder"),
    as_json: bool = typer.Option(False, "--json", help="print the report as JSON"),
    gold: bool = typer.Option(False, "--gold", help="use the recipe's gold actions instead of the language model"),
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
    pace: float = typer.Option(0.0, help="real seconds to pause after each motion primitive (for watching)"),
    questions: Annotated[
        int | None,
        typer.Option(min=0, help=f"before cooking, ask the partner about at most N sentences, the least sure first; "
                     f"0 never asks [default {QUESTIONS}; no limit with --ask-below]", metavar="N"),
    ] = None,
    ask_below: Annotated[
        float | None,
        typer.Option(min=0.0, max=1.0, help="before cooking, ask about every sentence the model gives a p below P",
                     metavar="P"),
    ] = None,
) -> None:
    """Cook RECIPE on the simulated robot; exit 0 when the dish is done, 1 when the run stopped."""
    err = Console(stderr=True)
    the_partner = None
    try:
        if resume_dir is not None:
            run = resume(resume_dir)  # the saved ActionPlan, as the partner confirmed it: nothing is asked again
        else:
            if not recipe:
                raise BakebotError("expected a RECIPE file, or --resume RUN_DIR")
            options = RunOptions(profile=profile, faults=faults, recovery=recovery, seed=seed,
                                 recipe=str(Path(recipe).resolve()), gold=gold, partner=partner or "terminal")
            the_partner = _partner(options.partner, as_json)
            from bakebot.language import load_model

            grounder = None if gold else load_model(model)
            action_plan = _action_plan(recipe, gold, grounder)
            if grounder is not None:
                action_plan = _confirmed(action_plan, grounder, the_partner, questions, ask_below,
                                         Console(stderr=as_json))
            run = start(action_plan, options, out if out is not None else Path("runs") / f"{Path(recipe).stem}-{seed}",
                        force=force)
    except BakebotError as e:
        err.print(f"bakebot: {e}", markup=False, highlight=False, soft_wrap=True)
        raise typer.Exit(2) from None
    with run:
        _cook(run, partner, as_json, pace, err, the_partner)


def _cook(run: Run, partner: str | None, as_json: bool, pace: float, err: Console,
          built: Partner | None = None) -> None:
    run_dir = run.run_dir
    assert run_dir is not None
    try:
        the_partner = built if built is not None else _partner(partner or run.options.partner, as_json)
    except BakebotError as e:
        err.print(f"bakebot: {e}", markup=False, highlight=False, soft_wrap=True)
        raise typer.Exit(2) from None
    console = Console(stderr=as_json)
    if not as_json:
        _show_kitchen(console, run.action_plan, run.plan)
    live = LiveProgress(Console(stderr=True), len(run.plan.steps))
    timeline = Timeline(run.log)
    observers: list[Observer] = [live] + ([Pacer(pace)] if pace > 0 else []) + [timeline]
    live.progress.update(live.task, completed=run.position)
    terminated: list[bool] = []

    def on_sigterm(signum: int, frame: FrameType | None) -> None:
        terminated.append(True)
        _on_sigterm(signum, frame)

    previous = signal.signal(signal.SIGTERM, on_sigterm)
    try:
        with live:
            report = run.cook(PausingPartner(the_partner, live), observers)
    except BakebotError as e:
        err.print(f"bakebot: {e}", markup=False, highlight=False, soft_wrap=True)
        raise typer.Exit(2) from None
    finally:
        signal.signal(signal.SIGTERM, previous)
    if report.outcome is StopReason.SIGNAL:
        err.print(f"bakebot: {'terminated' if terminated else 'interrupted'}; the run folder {run_dir} is "
                  f"resumable:\n  bakebot run --resume {run_dir}", markup=False, highlight=False)
        raise typer.Exit(EXIT_TERMINATED if terminated else EXIT_INTERRUPTED)
    _finish(report, timeline, run_dir, console, as_json)
    raise typer.Exit(0 if report.finished else 1)


def _finish(report: RunReport, timeline: Timeline, run_dir: Path, console: Console, as_json: bool) -> None:
    timeline.draw(run_dir / TIMELINE, title=f"{report.title} (seed {report.seed})")
    if as_json:
        sys.stdout.write(json.dumps(report.to_json(), indent=1, sort_keys=True) + "\n")
        return
    human = sum(1 for s in report.steps if s.outcome is StepOutcome.HUMAN)
    retries = sum(s.retries for s in report.steps)
    console.print(
        f"{report.title}: {report.outcome.value} after {report.minutes:.1f} simulated minutes - {report.reason}\n"
        f"  {len(report.steps)} baking primitives, {retries} replans, {len(report.faults)} faults, "
        f"{human} done by the partner\n  report: {run_dir / REPORT}  timeline: {run_dir / TIMELINE}",
        markup=False, highlight=False,
    )


def trials_cmd(
    recipe: str = typer.Argument(..., help="recipe file"),
    n: int = typer.Option(PAPER_RUNS, "-n", help="number of runs"),
    faults: str = typer.Option("paper", help="fault profile: none or paper"),
    recovery: str = typer.Option("paper", help="recovery policy: none, paper, grasps or full"),
    seed: int = typer.Option(0, help="run i is seeded with SEED + i"),
    profile: str = typer.Option("extended", help="baking primitives the robot has: paper or extended"),
    processes: int = typer.Option(2, help="parallel processes"),
    as_json: bool = typer.Option(False, "--json", help="print the figures as JSON"),
    compare_all: bool = typer.Option(False, "--compare", help="run the same seeds under every recovery policy"),
    gold: bool = typer.Option(False, "--gold", help="use the recipe's gold actions instead of the language model"),
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
) -> None:
    """Run RECIPE many times on the simulated robot and compare with the paper's 27 trials."""
    try:
        if n < 1:
            raise BakebotError(f"-n must be at least 1; got {n}")
        RunOptions(profile=profile, faults=faults, recovery=recovery, seed=seed)
        plan = _action_plan(recipe, gold, model)
        if compare_all:
            summaries = compare(plan, n, faults, seed, profile, processes=processes)
        else:
            summaries = {recovery: trials(plan, n, faults, recovery, seed, profile, processes)}
    except BakebotError as e:
        Console(stderr=True).print(f"bakebot: {e}", markup=False, highlight=False, soft_wrap=True)
        raise typer.Exit(2) from None
    if as_json:
        data = {k: v.to_json() for k, v in summaries.items()} if compare_all else summaries[recovery].to_json()
        sys.stdout.write(json.dumps(data, indent=1, sort_keys=True) + "\n")
        return
    c = Console(soft_wrap=True)  # a summary line is one line, whatever the width
    if compare_all:
        table = Table(title=f"{n} runs per recovery policy, faults={faults}, seeds {seed}..{seed + n - 1}")
        for col in ("recovery", "finished", "share", "mean min", "sd min", "partner steps"):
            table.add_column(col)
        table.add_row("paper's robot", f"{PAPER_FINISHED}/{PAPER_RUNS}", f"{PAPER_FINISHED / PAPER_RUNS:.0%}",
                      f"{PAPER_MEAN_MINUTES:.0f}", "", "")
        for name, s in summaries.items():
            table.add_row(name, f"{s.finished}/{s.runs}", f"{s.finished_share:.0%}", f"{s.mean_minutes:.1f}",
                          f"{s.std_minutes:.1f}", str(s.human_steps))
        c.print(table)
        return
    _print_summary(c, summaries[recovery], faults, recovery, seed, n)


def _print_summary(c: Console, summary: TrialSummary, faults: str, recovery: str, seed: int, n: int) -> None:
    c.print(f"{summary.runs} runs, faults={faults}, recovery={recovery}, seeds {seed}..{seed + n - 1}")
    c.print(f"  finished: {summary.finished}/{summary.runs} ({summary.finished_share:.0%})   "
            f"paper: {PAPER_FINISHED}/{PAPER_RUNS} ({PAPER_FINISHED / PAPER_RUNS:.0%})")
    c.print(f"  run time of finished runs: {summary.mean_minutes:.1f} +- {summary.std_minutes:.1f} min   "
            f"paper: {PAPER_MEAN_MINUTES:.0f} min")
    c.print("  minutes per baking primitive: "
            + ", ".join(f"{k} {v:.1f}" for k, v in summary.minutes_by_primitive.items())
            + "   paper: pour 8, mix 27, scrape 16, oven 18")
    c.print("  faults seen: " + (", ".join(f"{k} {v}" for k, v in summary.faults.items()) or "none"))
    if summary.human_steps:
        c.print(f"  steps done by the partner: {summary.human_steps}")
    if summary.stop_reasons:
        c.print("  runs stopped by: " + ", ".join(f"{k} ({v})" for k, v in summary.stop_reasons.items()))


