"""The ``bakebot`` command. Each subcommand is a thin wrapper over one library function.

Errors the library raises on purpose (:class:`BakebotError`) become one line on stderr
and exit status 2; nothing else in the package prints or exits.
"""

from __future__ import annotations

import sys

import typer

from bakebot.errors import BakebotError

app = typer.Typer(
    name="bakebot",
    help="Read a recipe, infer its kitchen actions, plan them as baking primitives and cook them.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    # plain help, as a command-line user expects it: no boxes, and no type shown for a flag
    rich_markup_mode=None,
)


def _register() -> None:
    # Imported here so that each module adds its commands to ``app``.
    import importlib

    for name in ("corpus", "read", "language", "evaluate", "run", "trace", "plan", "experiments"):
        importlib.import_module(f"bakebot.cli.{name}").register(app)


_register()


def main(argv: list[str] | None = None) -> None:
    """Entry point of the console script."""
    try:
        app(args=argv, standalone_mode=True)
    except BakebotError as e:
        print(f"bakebot: {e}", file=sys.stderr)
        raise SystemExit(2) from None
    except KeyboardInterrupt:
        print("bakebot: interrupted", file=sys.stderr)
        raise SystemExit(130) from None
