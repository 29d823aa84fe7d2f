"""Checkpoints: the whole state of a run, written atomically after every baking primitive.

A checkpoint holds what is needed to go on as if nothing had stopped: the robot's world
and random generators, the injector's generator, the position in the plan, the log and
the records so far. It is JSON, written to a temporary file beside the target and moved
into place with :func:`os.replace`, so a reader sees the old file or the new one, never
half of one.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from bakebot.errors import BakebotError
from bakebot.files import write_text_atomic

CHECKPOINT = "checkpoint.json"
VERSION = 1


def write_json_atomic(path: str | Path, data: Any) -> None:
    """Write ``data`` as JSON to ``path`` atomically."""
    write_text_atomic(path, json.dumps(data, indent=1, sort_keys=True))


def save(run_dir: str | Path, data: dict[str, Any]) -> Path:
    path = Path(run_dir) / CHECKPOINT
    write_json_atomic(path, {"version": VERSION, **data})
    return path


def load(run_dir: str | Path) -> dict[str, Any]:
    """The checkpoint of ``run_dir``; raises :class:`BakebotError` naming the problem."""
    path = Path(run_dir) / CHECKPOINT
    if not path.is_file():
        raise BakebotError(f"{run_dir}: no {CHECKPOINT}; expected the folder of an interrupted run")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise BakebotError(f"{path}: cannot read the checkpoint: {e}") from None
    if data.get("version") != VERSION:
        raise BakebotError(f"{path}: checkpoint version {data.get('version')!r}; expected {VERSION}")
    return dict(data)
