"""Capability profiles: which baking primitives the robot does itself.

A profile is a JSON file, ``{"name": ..., "description": ..., "primitives": [...]}``;
the shipped ones live in ``bakebot/data/profiles/capabilities/`` (``paper``,
``extended``). Every kitchen action whose primitive the profile lacks, and every
``human()``, becomes an ask-human state.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from bakebot.errors import ConfigError
from bakebot.plan.primitives import ROBOT_KINDS

_DIR = "profiles/capabilities"


@dataclass(frozen=True, slots=True)
class Profile:
    name: str
    primitives: frozenset[str]
    description: str = ""

    def supports(self, kind: str) -> bool:
        return kind in self.primitives


def known_profiles() -> tuple[str, ...]:
    """The names of the shipped profiles."""
    folder = resources.files("bakebot.data").joinpath(_DIR)
    return tuple(sorted(p.name[: -len(".json")] for p in folder.iterdir() if p.name.endswith(".json")))


def load_profile(name_or_path: str | Path | Profile) -> Profile:
    """A shipped profile by name, or a profile file by path.

    Raises :class:`ConfigError` listing the known profiles when the name is unknown, or
    naming the file and the field when a file is malformed.
    """
    if isinstance(name_or_path, Profile):
        return name_or_path
    text_name = str(name_or_path)
    path = Path(text_name)
    if path.suffix == ".json" or path.exists():
        if not path.is_file():
            raise ConfigError(f"capability profile file {path} does not exist")
        return _parse(path.read_text(encoding="utf-8"), str(path))
    if text_name not in known_profiles():
        raise ConfigError(
            f"unknown capability profile {text_name!r}; known profiles: {', '.join(known_profiles())}"
            " (or give the path of a .json profile file)"
        )
    res = resources.files("bakebot.data").joinpath(f"{_DIR}/{text_name}.json")
    return _parse(res.read_text(encoding="utf-8"), f"profile {text_name}")


def _parse(text: str, where: str) -> Profile:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(f"{where}: not valid JSON: {e}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{where}: expected a JSON object with name and primitives")
    name = data.get("name")
    prims = data.get("primitives")
    if not isinstance(name, str) or not name:
        raise ConfigError(f"{where}: 'name' must be a non-empty string, got {name!r}")
    if not isinstance(prims, list) or not all(isinstance(p, str) for p in prims):
        raise ConfigError(f"{where}: 'primitives' must be a list of names, got {prims!r}")
    unknown = [p for p in prims if p not in ROBOT_KINDS]
    if unknown:
        raise ConfigError(
            f"{where}: unknown primitives {', '.join(unknown)}; expected some of {', '.join(ROBOT_KINDS)}"
        )
    return Profile(name, frozenset(prims), str(data.get("description", "")))
