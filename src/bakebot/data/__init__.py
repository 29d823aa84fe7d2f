"""Files the package ships: demo recipes, the default model, profiles, the PDDL domain."""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def data_path(*parts: str) -> Path:
    """The path of a shipped data file."""
    return Path(str(resources.files("bakebot.data").joinpath(*parts)))


def demo_recipe(name: str = "afghan-biscuits", ext: str = "txt") -> Path:
    return data_path("recipes", f"{name}.{ext}")
