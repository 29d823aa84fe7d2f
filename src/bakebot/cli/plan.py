"""``bakebot plan``: a recipe's baking plan, its motion primitives and the human requests."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from bakebot.pipeline import action_plan
from bakebot.plan import assemble
from bakebot.plan.motions import plan_motions, report
from bakebot.plan.render import draw_png, to_dot


def register(app: typer.Typer) -> None:
    app.command("plan", short_help="Assemble, check and motion-plan a recipe's baking plan.")(plan_cmd)


def plan_cmd(
    recipe: Annotated[Path, typer.Argument(help="a recipe file (corpus JSON, plain text or saved page)")],
    profile: Annotated[str, typer.Option(help="capability profile: paper, extended or a .json file")] = "paper",
    as_json: Annotated[bool, typer.Option("--json", help="print the plan as JSON")] = False,
    dot: Annotated[Path | None, typer.Option(help="write the plan's steps as Graphviz text")] = None,
    png: Annotated[Path | None, typer.Option(help="draw the plan's steps as a PNG")] = None,
    gold: Annotated[
        bool, typer.Option("--gold", help="use a corpus file's gold actions instead of the language model")
    ] = False,
    model: Annotated[Path | None, typer.Option(help="Model file (default: the shipped model).")] = None,
) -> None:
    """Assemble, check and motion-plan a recipe's baking plan."""
    plan = assemble(action_plan(recipe, model=model, gold=gold), profile)
    planned = plan_motions(plan)
    data = report(plan, planned)
    if dot is not None:
        dot.write_text(to_dot(plan, {p.step.index: p.motions for p in planned}), encoding="utf-8")
    if png is not None:
        draw_png(plan, png)
    if as_json:
        typer.echo(json.dumps(data, indent=2))
        return
    typer.echo(f"{plan.title} ({plan.profile.name} profile)")
    for p in planned:
        s = p.step
        if s.is_human:
            typer.echo(f"{s.index:3d}. ask-human  {s.say}")
            continue
        typer.echo(f"{s.index:3d}. {s.label()}")
        for m in p.motions:
            typer.echo(f"       {m}")
    typer.echo("human requests, in order:")
    for n, step in enumerate(plan.human_steps, 1):
        typer.echo(f"  {n}. {step.say}")
    if not plan.human_steps:
        typer.echo("  (none)")
    typer.echo(
        f"the robot does {data['robot_steps']} of {len(plan)} steps alone "
        f"({data['motion_steps']} motion primitives); the human does {data['human_steps']}"
    )
