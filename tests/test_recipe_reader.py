"""The reader: sources chosen by content, corpus files, bad input, and ``bakebot read``."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from bakebot.cli import main
from bakebot.corpus import corpus_files
from bakebot.errors import RecipeReadError
from bakebot.recipe import MAX_PAGE_BYTES, read_recipe

FIXTURES = Path(__file__).parent / "fixtures" / "recipes"


def test_source_is_chosen_by_content(tmp_path: Path) -> None:
    as_html = tmp_path / "biscuits.html"
    shutil.copy(FIXTURES / "butter-biscuits.txt", as_html)
    assert read_recipe(as_html).source == "text"
    as_txt = tmp_path / "bars.txt"
    shutil.copy(FIXTURES / "lemon-bars.html", as_txt)
    assert read_recipe(as_txt).source == "html"
    as_md = tmp_path / "tiny.md"
    shutil.copy(FIXTURES / "tiny-corpus.json", as_md)
    assert read_recipe(as_md).source == "corpus"


def test_labelled_corpus_file_keeps_its_ids_and_sentences() -> None:
    r = read_recipe(FIXTURES / "tiny-corpus.json")
    assert r.ingredient_ids == ("butter", "sugar", "flour")
    assert r.gold_sentences is not None and r.sentences == r.gold_sentences
    assert r.sentences[2] == "Stir in the flour."
    assert r.corpus is not None and r.corpus.labelled
    assert r.ingredients[0].preparation == "softened"


@pytest.mark.parametrize(
    ("content", "problem"),
    [
        (b"", "empty"),
        (b"  \n\n ", "empty"),
        (bytes(range(256)) * 8, "binary"),
        (b"\x89PNG\r\n\x1a\n" + b"\x00" * 64, "binary"),
        (b"Cake\n2 eggs\n1 cup sugar\n", "no instructions"),
        (b"{not json", "bad JSON"),
        (b'{"title": "x", "ingredients": []}', "not a valid corpus file"),
        (b"<html><body><p>hello</p></body></html>", "no schema.org Recipe data"),
    ],
)
def test_bad_input_is_one_clear_error(tmp_path: Path, content: bytes, problem: str) -> None:
    f = tmp_path / "bad.txt"
    f.write_bytes(content)
    with pytest.raises(RecipeReadError, match=problem) as err:
        read_recipe(f)
    assert str(err.value).startswith(f"cannot read recipe {f}: ")


def test_large_file_is_refused(tmp_path: Path) -> None:
    f = tmp_path / "big.txt"
    f.write_bytes(b"Cake\n1 egg\nBeat the egg.\n" * (5 * 1024 * 1024 // 25))
    assert f.stat().st_size > MAX_PAGE_BYTES
    with pytest.raises(RecipeReadError, match="larger than"):
        read_recipe(f)


def test_missing_file_and_folder(tmp_path: Path) -> None:
    with pytest.raises(RecipeReadError):
        read_recipe(tmp_path / "nope.txt")
    with pytest.raises(RecipeReadError, match="folder"):
        read_recipe(tmp_path)


def test_corpus_files_of_every_kind(corpus_root: Path) -> None:
    for folder in ("bakebot/dev", "bakebot-2012", "unlabeled"):
        files = list(corpus_files([corpus_root / folder]))[:10]
        assert files
        for f in files:
            r = read_recipe(f)
            assert r.source == "corpus" and r.title and r.steps and r.ingredients
            assert len(set(r.ingredient_ids)) == len(r.ingredient_ids)
            if folder == "unlabeled":
                assert r.gold_sentences is None and r.sentences
            else:
                assert r.gold_sentences and r.corpus is not None
                assert r.ingredient_ids == r.corpus.ingredient_ids


def test_cli_read_prints_the_recipe(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as code:
        main(["read", str(FIXTURES / "oat-squares.txt")])
    assert code.value.code in (0, None)
    out = capsys.readouterr().out
    assert "Honey Oat Squares" in out and "brown-sugar" in out and "  1. Preheat the oven to 350 F." in out


def test_cli_read_json(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["read", "--json", str(FIXTURES / "lemon-bars.html")])
    data = json.loads(capsys.readouterr().out)
    assert data["title"] == "Lemon & Butter Bars"
    assert {"id", "text", "name", "quantity", "unit", "preparation"} <= set(data["ingredients"][0])
    assert data["ingredients"][0]["unit"] == "cup" and data["sentences"]


def test_cli_read_error_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    f = tmp_path / "empty.txt"
    f.write_text("")
    with pytest.raises(SystemExit) as code:
        main(["read", str(f)])
    assert code.value.code == 2
    err = capsys.readouterr().err
    assert err.strip() == f"bakebot: cannot read recipe {f}: the file is empty"


def test_cli_evaluate_ids(corpus_root: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["evaluate", "ids", "--corpus", str(corpus_root / "bakebot" / "dev"), "--show", "0"])
    out = capsys.readouterr().out
    assert "lines match the corpus" in out and "%" in out


def test_huge_ingredient_list_is_refused_quickly() -> None:
    from bakebot.recipe import read_text

    text = "T\nIngredients\n" + "2 cups flour\n" * 5000 + "Instructions\nMix well.\n"
    with pytest.raises(RecipeReadError, match="more than 500 ingredient lines"):
        read_text(text)
