"""The project's error hierarchy.

Every error the library raises derives from :class:`BakebotError`. Each message says
what was expected, what came instead and where (file, line, sentence). Nothing
below the CLI prints or exits: the CLI turns these into one-line messages.
"""

from __future__ import annotations


class BakebotError(Exception):
    """Base class of every error BakeBot raises on purpose."""


class ActionSyntaxError(BakebotError, ValueError):
    """An action written in the action language is malformed."""

    def __init__(self, text: str, reason: str) -> None:
        self.text = text
        self.reason = reason
        super().__init__(f"malformed action {text!r}: {reason}")


class PreconditionError(BakebotError, ValueError):
    """An action was applied in a state where it is not allowed."""

    def __init__(self, action: str, rule: str) -> None:
        self.action = action
        self.rule = rule
        super().__init__(f"{action} is not allowed: {rule}")


class CorpusError(BakebotError, ValueError):
    """A corpus file cannot be loaded or is invalid."""

    def __init__(self, path: str, problem: str, sentence: int | None = None, text: str | None = None) -> None:
        self.path = path
        self.problem = problem
        self.sentence = sentence
        self.text = text
        where = path
        if sentence is not None:
            where += f": sentence {sentence}"
            if text is not None:
                short = text if len(text) <= 60 else text[:57] + "..."
                where += f" {short!r}"
        super().__init__(f"{where}: {problem}")


class RecipeReadError(BakebotError, ValueError):
    """A recipe file cannot be read."""

    def __init__(self, path: str, problem: str) -> None:
        self.path = path
        self.problem = problem
        super().__init__(f"cannot read recipe {path}: {problem}")


class ModelError(BakebotError, ValueError):
    """A model file is missing, malformed or does not fit the data."""


class PlanError(BakebotError, ValueError):
    """A plan cannot be assembled, validated or solved."""


class ConfigError(BakebotError, ValueError):
    """A profile or option names something unknown."""
