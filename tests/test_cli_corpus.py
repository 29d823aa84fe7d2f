"""``bakebot corpus check|stats`` and ``bakebot trace``, on the fixtures and on the shared corpora."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bakebot.cli import app, main

FIXTURES = Path(__file__).parent / "fixtures" / "corpus"

runner = CliRunner()


def invoke(*args: str) -> tuple[int, list[str]]:
    result = runner.invoke(app, list(args), catch_exceptions=False)
    return result.exit_code, result.stdout.splitlines()


def test_check_prints_one_line_per_invalid_file_and_the_summary() -> None:
    code, lines = invoke("corpus", "check", str(FIXTURES))
    assert code == 1
    f = str(FIXTURES)
    broken = ": sentence 2 'Then the broken step.': "
    assert lines == [
        f"{f}/bad-bake-before-preheat.json{broken}bake(20) is not allowed: the oven was never preheated",
        f"{f}/bad-bake-word.json{broken}malformed action 'bake(ten)': expected bake(M) with whole minutes, or bake()",
        f"{f}/bad-empty-pour.json{broken}malformed action 'pour()': expected pour(ID) with an ingredient id such as "
        "pour(brown-sugar): an id is lower-case words joined by hyphens",
        f"{f}/bad-json.json: bad JSON at line 5 column 1: Expecting property name enclosed in double quotes",
        f"{f}/bad-unknown-action.json{broken}malformed action 'fry(10)': unknown action 'fry'; expected one of "
        "pour(), mix(), scrape(), preheat(), bake(), grease(), wait(), human()",
        f"{f}/bad-unknown-ingredient.json{broken}pour(pepper) is not allowed: 'pepper' is not an ingredient of "
        "this recipe",
        "2 valid, 6 invalid",
    ]


def test_check_of_valid_files_exits_0() -> None:
    code, lines = invoke(
        "corpus", "check", str(FIXTURES / "shortbread.json"), str(FIXTURES / "legacy-2012-cookies.json")
    )
    assert (code, lines) == (0, ["2 valid, 0 invalid"])


def test_one_bad_file_never_stops_the_others(tmp_path: Path) -> None:
    shutil.copy(FIXTURES / "shortbread.json", tmp_path / "a-good.json")
    (tmp_path / "b-deep.json").write_text("[" * 100_000, encoding="utf-8")
    (tmp_path / "c-binary.json").write_bytes(b"\xff\xfe")
    (tmp_path / "d-list.json").write_text("[]", encoding="utf-8")
    shutil.copy(FIXTURES / "shortbread.json", tmp_path / "e-good.json")
    code, lines = invoke("corpus", "check", str(tmp_path))
    assert code == 1
    assert lines[-1] == "2 valid, 3 invalid"
    assert [line.split(":")[0] for line in lines[:-1]] == [
        str(tmp_path / n) for n in ("b-deep.json", "c-binary.json", "d-list.json")
    ]


def test_check_of_a_missing_path_is_one_line_and_status_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "missing"
    with pytest.raises(SystemExit) as exit_info:
        main(["corpus", "check", str(missing)])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err == f"bakebot: {missing}: no such file or folder\n"


def test_stats_on_the_fixtures_skips_unreadable_files() -> None:
    result = runner.invoke(app, ["corpus", "stats", str(FIXTURES)], catch_exceptions=False)
    assert result.exit_code == 0
    assert "recipes      4 (4 labelled)" in result.stdout
    assert result.stderr.count("skipped: ") == 4 and "bad-json.json" in result.stderr


def test_stats_json() -> None:
    code, lines = invoke("corpus", "stats", "--json", str(FIXTURES / "shortbread.json"))
    data = json.loads("\n".join(lines))
    assert code == 0
    assert (data["recipes"], data["sentences"], data["unsupported"], data["unreadable"]) == (1, 7, 1, [])


def test_trace_runs() -> None:
    code, lines = invoke("trace")
    assert code == 0
    assert lines[0].startswith("Afghan Biscuits: ")
    assert "preheat(350) bake(15)" in "\n".join(lines)


# The shared corpora (skipped with a reason when absent)


@pytest.mark.slow
def test_every_file_of_the_bakebot_corpus_is_valid(corpus_root: Path) -> None:
    files = sorted((corpus_root / "bakebot").rglob("*.json"))
    code, lines = invoke("corpus", "check", str(corpus_root / "bakebot"))
    assert (code, lines) == (0, [f"{len(files)} valid, 0 invalid"])
    assert len(files) >= 144


@pytest.mark.slow
def test_the_2012_corpus_has_exactly_its_one_known_defect(corpus_root: Path) -> None:
    folder = corpus_root / "bakebot-2012"
    code, lines = invoke("corpus", "check", str(folder))
    assert code == 1
    assert lines == [
        f"{folder / 'quick-and-easy-meatloaf.json'}: sentence 6 'Top with ketchup, salt, and pepper.': "
        "pour(pepper) is not allowed: 'pepper' is not an ingredient of this recipe",
        "59 valid, 1 invalid",
    ]


@pytest.mark.slow
def test_the_2012_corpus_counts_match_the_paper(corpus_root: Path) -> None:
    code, lines = invoke("corpus", "stats", str(corpus_root / "bakebot-2012"))
    assert code == 0
    assert lines[:4] == [
        "recipes      60 (60 labelled)",
        "sentences    422 (0 with no action)",
        "unsupported  101 (sentences the human partner does)",
        "coverage     76.1%",
    ]
