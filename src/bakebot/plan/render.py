"""Pictures of a baking plan: Graphviz text and a PNG drawn with matplotlib.

The states drawn are the plan's steps in order (robot primitives and ask-human states),
then ``done``; with motion plans, a robot step holds its motion primitives.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from bakebot.plan.baking import BakingPlan
from bakebot.plan.motion import MotionStep

#: the state after the last step
DONE = "done"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(plan: BakingPlan, motions: Mapping[int, Sequence[MotionStep]] | None = None) -> str:
    """The plan's steps as Graphviz text: robot steps as boxes, ask-human states as ellipses.

    With ``motions`` each robot state is a cluster holding its motion primitives.
    """
    lines = [f"digraph {_quote(plan.title or 'plan')} {{", "  rankdir=TB;", '  node [fontname="Helvetica"];']
    names: list[str] = []
    for step in plan.steps:
        label = f"{step.index}. {step.label()}"
        children = (motions or {}).get(step.index, ())
        if children:
            lines.append(f"  subgraph {_quote('cluster_' + step.name)} {{")
            lines.append(f"    label={_quote(label)}; style=rounded;")
            prev = None
            for n, m in enumerate(children, 1):
                node = f"{step.name}.{n:02d}"
                lines.append(f"    {_quote(node)} [shape=box, label={_quote(str(m))}];")
                if prev is not None:
                    lines.append(f"    {_quote(prev)} -> {_quote(node)};")
                prev = node
            lines.append("  }")
            names.append(f"{step.name}.01|{step.name}.{len(children):02d}")
        else:
            shape = "ellipse, style=filled, fillcolor=lightyellow" if step.is_human else "box"
            lines.append(f"  {_quote(step.name)} [shape={shape}, label={_quote(label)}];")
            names.append(f"{step.name}|{step.name}")
    lines.append(f"  {_quote(DONE)} [shape=doublecircle];")
    names.append(f"{DONE}|{DONE}")
    for a, b in zip(names, names[1:], strict=False):
        lines.append(f"  {_quote(a.split('|')[1])} -> {_quote(b.split('|')[0])};")
    lines.append("}")
    return "\n".join(lines) + "\n"


def draw_png(plan: BakingPlan, path: str | Path) -> Path:
    """Draw the plan's steps as a column of states (robot in blue, human in yellow), ``done`` last."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = list(plan.steps)
    n = len(steps) + 1
    fig, ax = plt.subplots(figsize=(7, max(2.0, 0.55 * n + 0.8)))
    ax.set_xlim(0, 10)
    ax.set_ylim(-n, 1)
    ax.axis("off")
    ax.set_title(f"{plan.title} ({plan.profile.name} profile)", fontsize=11)
    labels = [(f"{s.index}. {s.label()}", s.is_human) for s in steps] + [(DONE, False)]
    for k, (label, human) in enumerate(labels):
        y = -k
        color = "#fff3b0" if human else ("#d8e8ff" if label != DONE else "#dddddd")
        ax.text(5, y, label, ha="center", va="center", fontsize=9,
                bbox={"boxstyle": "round,pad=0.35", "facecolor": color, "edgecolor": "#333333"})
        if k + 1 < len(labels):
            ax.annotate("", xy=(5, y - 0.72), xytext=(5, y - 0.28),
                        arrowprops={"arrowstyle": "->", "color": "#333333"})
    out = Path(path)
    fig.savefig(out, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return out
