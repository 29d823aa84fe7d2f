"""The run as a Gantt chart: one bar per baking primitive over simulated time, failures marked.

:class:`Timeline` is an observer: attach it to an executor (seeded with the log of a
resumed run) and :meth:`Timeline.draw` the chart at the end; :func:`draw_timeline` draws
it from the step records of a report. The legend sits below the axes, so it covers no
bar, and explains the bar colours and the failure markers.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path

from bakebot.execute.events import Event, EventKind, Observer
from bakebot.execute.report import StepOutcome, StepRecord

TIMELINE = "timeline.png"


class Timeline(Observer):
    """Collects the events of a run and draws them."""

    def __init__(self, events: Iterable[Event] = ()) -> None:
        self.events: list[Event] = list(events)

    def notify(self, event: Event) -> None:
        self.events.append(event)

    def records(self) -> list[StepRecord]:
        """One record per baking primitive seen, rebuilt from the events."""
        out: dict[int, StepRecord] = {}
        for e in self.events:
            if e.step is None:
                continue
            if e.kind is EventKind.STEP_START:
                out[e.step] = StepRecord(e.step, str(e.data.get("kind", "")), str(e.data.get("action", "")),
                                         str(e.data.get("sentence", "")), e.clock)
            elif e.step in out and e.kind is EventKind.MOTION and e.data.get("status") != "success":
                out[e.step].failures.append({"status": e.data.get("status"), "clock": e.clock})
            elif e.step in out and e.kind is EventKind.STEP_END:
                out[e.step].end = e.clock
                out[e.step].outcome = StepOutcome(e.data["outcome"])
        return [out[k] for k in sorted(out)]

    def draw(self, path: str | Path, title: str = "") -> Path:
        return draw_timeline(self.records(), path, title)


_COLOURS = {StepOutcome.DONE: "#4c8c4a", StepOutcome.HUMAN: "#d9a441", StepOutcome.STOPPED: "#b03a2e"}
#: failure marker per status of a motion primitive that did not succeed
_MARKERS = {"fault": ("x", "fault (serious)"), "failure": ("|", "failure (minor, replanned)")}


def draw_timeline(steps: Sequence[StepRecord], path: str | Path, title: str = "") -> Path:
    """Write the chart of ``steps`` to ``path`` (PNG) and return the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    fig, ax = plt.subplots(figsize=(9, 0.35 * max(4, len(steps)) + 1.8))
    labels = []
    for row, s in enumerate(steps):
        colour = _COLOURS.get(s.outcome or StepOutcome.STOPPED, _COLOURS[StepOutcome.STOPPED])
        ax.barh(row, max(s.end - s.start, 0.2), left=s.start, color=colour, edgecolor="black", linewidth=0.4)
        for failure in s.failures:
            marker = _MARKERS["fault" if failure.get("status") == "fault" else "failure"][0]
            ax.plot(failure["clock"], row, marker=marker, color="black", markersize=8)
        labels.append(f"{s.index}. {s.action}")
    handles = [
        Patch(color=_COLOURS[StepOutcome.DONE], label="robot"),
        Patch(color=_COLOURS[StepOutcome.HUMAN], label="partner"),
        Patch(color=_COLOURS[StepOutcome.STOPPED], label="stopped"),
    ] + [
        Line2D([], [], linestyle="none", marker=marker, color="black", markersize=8, label=label)
        for marker, label in _MARKERS.values()
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=len(handles), fontsize=8,
              frameon=False)
    ax.set_yticks(range(len(steps)), labels)
    ax.invert_yaxis()
    ax.set_xlabel("simulated minutes")
    ax.set_title(title or "baking primitives over time")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return path
