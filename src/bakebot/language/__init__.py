"""Grounding sentences in kitchen actions: the learned reward model and beam search (paper 4.2)."""

from __future__ import annotations

from pathlib import Path

from bakebot.language.model import Grounder, data_hash, feature_set_version
from bakebot.language.search import Candidate, RecipePath

DEFAULT_MODEL = "model.json"


def default_model_path() -> Path:
    from bakebot.data import data_path

    return data_path(DEFAULT_MODEL)


def load_model(path: str | Path | None = None) -> Grounder:
    """The model at ``path``, or the one the package ships."""
    return Grounder.load(path if path is not None else default_model_path())


__all__ = [
    "Candidate",
    "Grounder",
    "RecipePath",
    "data_hash",
    "default_model_path",
    "feature_set_version",
    "load_model",
]
