"""A fresh ``bakebot`` process imports what its command needs, and no more: reading a recipe
does not load the optimiser that trains, the web-page scraper or the unit registry."""

from __future__ import annotations

import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest
import typer

import bakebot.cli
from bakebot.cli import COMMANDS, module_commands

ROOT = Path(__file__).parents[1]
DEMO = ROOT / "src" / "bakebot" / "data" / "recipes" / "afghan-biscuits.txt"
PAGE = ROOT / "tests" / "fixtures" / "recipes" / "lemon-bars.html"
HEAVY = ("scipy", "recipe_scrapers", "pint")


def _imported_after(code: str) -> list[str]:
    """Which of the heavy libraries a fresh interpreter has imported after running ``code``."""
    report = f"import sys; print(json.dumps(sorted(m for m in {HEAVY!r} if m in sys.modules)))"
    program = f"import json\n{code}\n{report}"
    out = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, check=True, timeout=120)
    return list(json.loads(out.stdout.strip().splitlines()[-1]))


def test_importing_the_cli_imports_none_of_the_heavy_libraries() -> None:
    assert _imported_after("import bakebot.cli") == []


def test_parsing_a_text_recipe_imports_no_optimiser_and_no_scraper() -> None:
    code = (f"from bakebot.cli import main\ntry:\n    main(['parse', {str(DEMO)!r}])\n"
            "except SystemExit as e:\n    assert not e.code, e.code")
    imported = _imported_after(code)
    assert "scipy" not in imported and "recipe_scrapers" not in imported
    assert imported == []  # the demo's units are kitchen measures: no unit registry either


def test_a_web_page_still_gets_its_scraper() -> None:
    code = f"from bakebot.recipe import read_recipe\nread_recipe({str(PAGE)!r})"
    assert "recipe_scrapers" in _imported_after(code)


def test_every_command_module_is_listed_with_exactly_its_commands() -> None:
    modules = {m.name for m in pkgutil.iter_modules(bakebot.cli.__path__)}
    assert set(COMMANDS.values()) == modules
    for module in modules:
        listed = sorted(name for name, m in COMMANDS.items() if m == module)
        assert sorted(module_commands(module)) == listed, module


def test_help_lists_every_command_and_a_typo_is_suggested_its_command() -> None:
    group = typer.main.get_command(bakebot.cli.app)
    ctx = group.make_context("bakebot", ["--help"], resilient_parsing=True)
    assert group.list_commands(ctx) == list(COMMANDS)
    out = subprocess.run([sys.executable, "-m", "bakebot", "pars"], capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and "Did you mean 'parse'?" in out.stderr


def test_python_dash_m_bakebot_runs_the_command() -> None:
    out = subprocess.run([sys.executable, "-m", "bakebot", "parse", str(DEMO), "--json"], capture_output=True,
                         text=True, check=True, timeout=120)
    assert json.loads(out.stdout)["title"] == "Afghan Biscuits"


def test_the_bench_times_fresh_parse_processes_beside_the_bare_interpreter() -> None:
    from bakebot.evaluate.parse_bench import cold_start

    out = cold_start(DEMO, runs=2)
    assert (out["recipe"], out["runs"]) == ("afghan-biscuits.txt", 2)
    assert len(out["bakebot_parse_runs_ms"]) == len(out["python_pass_runs_ms"]) == 2
    assert out["bakebot_parse_ms"] > 0 and out["python_pass_ms"] > 0 and out["bakebot_parse_cpu_ms"] > 0
    assert min(out["bakebot_parse_runs_ms"]) <= out["bakebot_parse_ms"] <= max(out["bakebot_parse_runs_ms"])


def test_a_cold_start_that_fails_says_which_command_and_why(tmp_path: Path) -> None:
    from bakebot.errors import BakebotError
    from bakebot.evaluate.parse_bench import cold_start

    with pytest.raises(BakebotError, match=r"bakebot parse .*missing\.txt exited with status 2: .*missing\.txt"):
        cold_start(tmp_path / "missing.txt", runs=1)
    with pytest.raises(BakebotError, match="at least 1"):
        cold_start(DEMO, runs=0)
