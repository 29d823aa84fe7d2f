"""`bakebot --help` as a user meets it: every command listed whole, no type shown for a flag, options explained."""

from __future__ import annotations

from typing import Any

import pytest
import typer
from typer.testing import CliRunner

from bakebot.cli import app

runner = CliRunner()


def _commands(group: Any, path: tuple[str, ...] = ()) -> list[tuple[tuple[str, ...], Any]]:
    """Every command under ``group`` (typer's own click objects), with its path of names."""
    out = [(path, group)]
    if hasattr(group, "list_commands"):  # (bakebot's own group loads a command when asked for it)
        ctx = group.make_context(group.name, ["--help"], resilient_parsing=True)
        for name in group.list_commands(ctx):
            out += _commands(group.get_command(ctx, name), (*path, name))
    return out


COMMANDS = _commands(typer.main.get_command(app))


@pytest.mark.parametrize(("path", "command"), COMMANDS, ids=[" ".join(p) or "bakebot" for p, _ in COMMANDS])
def test_help_shows_no_type_for_a_flag_and_explains_every_option(path: tuple[str, ...], command: Any) -> None:
    result = runner.invoke(app, [*path, "--help"])
    assert result.exit_code == 0, result.output
    assert "<bool>" not in result.output
    if "Commands:" in result.output:  # each subcommand's summary whole, not cut off with "..."
        assert "..." not in result.output.split("Commands:")[1]
    for param in command.params:
        if param.param_type_name == "option":
            assert (param.help or "").strip(), f"bakebot {' '.join(path)}: {param.opts} has no help line"


def test_the_kitchen_trace_is_not_called_demo() -> None:
    names = {" ".join(p) for p, _ in COMMANDS}
    assert "trace" in names and "demo" not in names
