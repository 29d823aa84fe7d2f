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


def read_versioned(path: Path, version: int, what: str, missing: str) -> dict[str, Any]:
    """The JSON object of a run folder's file ``path`` (``what`` it holds), which must say ``version``;
    raises :class:`BakebotError` naming the file and the problem (``missing`` when there is no file)."""
    if not path.is_file():
        raise BakebotError(f"{path.parent}: no {path.name}; {missing}")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise BakebotError(f"{path}: cannot read the {what}: {e}") from None
    if not isinstance(data, dict) or data.get("version") != version:
        found = data.get("version") if isinstance(data, dict) else type(data).__name__
        raise BakebotError(f"{path}: {what} version {found!r}; expected {version}")
    return data


def load(run_dir: str | Path) -> dict[str, Any]:
    """The checkpoint of ``run_dir``; raises :class:`BakebotError` naming the problem."""
    missing = "expected the folder of an interrupted run"
    return read_versioned(Path(run_dir) / CHECKPOINT, VERSION, "checkpoint", missing)
