"""The ``bakebot`` command. Each subcommand is a thin wrapper over one library function.

Errors the library raises on purpose (:class:`BakebotError`) become one line on stderr
and exit status 2; nothing else in the package prints or exits.
"""

from __future__ import annotations

import importlib
import sys
from typing import TYPE_CHECKING

import typer
from typer.core import TyperGroup

from bakebot.errors import BakebotError

if TYPE_CHECKING:
    from typer._click import Command, Context  # the click that typer carries

#: each command's module in bakebot/cli, in the order ``bakebot --help`` lists them. A module
#: is imported when one of its commands runs (or help lists it), so that ``bakebot parse``
#: does not pay for the imports of ``bakebot run`` or ``bakebot train``.
COMMANDS = {
    "read": "read",
    "train": "language", "calibrate": "language", "parse": "language", "explain": "language", "bench": "language",
    "train-words": "words",
    "run": "run", "trials": "run",
    "trace": "trace",
    "plan": "plan",
    "experiments": "experiments",
    "corpus": "corpus",
    "evaluate": "evaluate",
}  # fmt: skip


def new_app(cls: type[TyperGroup] | None = None) -> typer.Typer:
    """A ``bakebot`` app with no commands, as the command line shows it."""
    return typer.Typer(
        name="bakebot",
        help="Read a recipe, infer its kitchen actions, plan them as baking primitives and cook them.",
        no_args_is_help=True,
        add_completion=False,
        pretty_exceptions_enable=False,
        # plain help, as a command-line user expects it: no boxes, and no type shown for a flag
        rich_markup_mode=None,
        cls=cls,
    )


def module_commands(module: str) -> dict[str, Command]:
    """The commands ``bakebot.cli.<module>`` registers, as click commands."""
    sub = new_app()
    importlib.import_module(f"bakebot.cli.{module}").register(sub)
    return dict(typer.main.get_group(sub).commands)


class LazyGroup(TyperGroup):
    """The ``bakebot`` group: a command's module is imported the first time it is asked for."""

    def list_commands(self, ctx: Context) -> list[str]:
        return [*COMMANDS, *(n for n in self.commands if n not in COMMANDS)]

    def get_command(self, ctx: Context, cmd_name: str) -> Command | None:
        if cmd_name not in self.commands:
            # an unknown name loads them all, for the error's "Did you mean ...?"
            for module in [COMMANDS[cmd_name]] if cmd_name in COMMANDS else dict.fromkeys(COMMANDS.values()):
                self.commands.update(module_commands(module))
        return super().get_command(ctx, cmd_name)


app = new_app(LazyGroup)


@app.callback()
def _bakebot() -> None:
    # (a group's callback: the commands are added only when asked for, so typer must be told it is a group)
    pass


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
