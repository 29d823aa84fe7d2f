"""The run as a Gantt chart: one bar per baking primitive over simulated time, failures marked."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from bakebot.execute.report import DONE, HUMAN, StepRecord

_COLOURS = {DONE: "#4c8c4a", HUMAN: "#d9a441"}


def draw_timeline(steps: Sequence[StepRecord], path: str | Path, title: str = "") -> Path:
    """Write the chart of ``steps`` to ``path`` (PNG) and return the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 0.35 * max(4, len(steps)) + 1.2))
    labels = []
    for row, s in enumerate(steps):
        colour = _COLOURS.get(s.outcome, "#b03a2e")
        ax.barh(row, max(s.end - s.start, 0.2), left=s.start, color=colour, edgecolor="black", linewidth=0.4)
        for failure in s.failures:
            marker = "x" if failure.get("status") == "fault" else "|"
            ax.plot(failure["clock"], row, marker=marker, color="black", markersize=8)
        labels.append(f"{s.index}. {s.action}")
    from matplotlib.patches import Patch

    ax.legend(
        handles=[Patch(color=_COLOURS[DONE], label="robot"), Patch(color=_COLOURS[HUMAN], label="partner"),
                 Patch(color="#b03a2e", label="stopped")],
        loc="lower right", fontsize=8,
    )
    ax.set_yticks(range(len(steps)), labels)
    ax.invert_yaxis()
    ax.set_xlabel("simulated minutes")
    ax.set_title(title or "baking primitives over time (| failure, x fault)")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
