"""The corpus loader on small hand-written files (tests/fixtures/corpus)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from bakebot.corpus import (
    BAKEBOT,
    BAKEBOT_2012,
    corpus_files,
    load_corpus,
    load_recipe,
    recipe_from_dict,
    validate,
)
from bakebot.errors import CorpusError
from bakebot.kitchen import EXTENDED, LEGACY_2012, PAPER_2012, Action, Kind, bake, mix, pour, preheat, scrape

FIXTURES = Path(__file__).parent / "fixtures" / "corpus"
VALID = ["legacy-2012-cookies.json", "shortbread.json"]
INVALID = [
    "bad-bake-before-preheat.json",
    "bad-bake-word.json",
    "bad-empty-pour.json",
    "bad-json.json",
    "bad-unknown-action.json",
    "bad-unknown-ingredient.json",
]


def minimal(**changes: Any) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "id": "tiny",
        "title": "Tiny",
        "ingredients": [{"id": "flour", "text": "1 cup flour"}],
        "sentences": [{"text": "Add the flour.", "actions": ["pour(flour)"]}],
    }
    doc.update(changes)
    return doc


def test_a_valid_recipe_loads_and_validates() -> None:
    r = load_recipe(FIXTURES / "shortbread.json")
    validate(r)
    assert r.id == "shortbread" and r.title == "Tiny Shortbread" and r.category == "cookies"
    assert r.language == BAKEBOT and r.labelled
    assert r.ingredient_ids == ("butter", "brown-sugar", "flour")
    assert r.path == str(FIXTURES / "shortbread.json")
    assert len(r.sentences) == 7 and r.sentences[-1].actions == ()
    assert r.sentences[1].actions == (pour("butter"), pour("brown-sugar"), mix())
    assert r.annotation_space is EXTENDED and r.space is EXTENDED
    states = r.gold_states()
    assert len(states) == 8 and states[0] == r.initial_state()
    end = states[-1]
    assert end.baked and end.greased and end.oven_temp == 325 and end.elapsed == 35 and end.asked == 1
    assert end.pan == ("butter", "brown-sugar", "flour") and end.unused == ()
    assert r.text.startswith("Preheat the oven to 325 F")


def test_a_2012_recipe_loads_in_its_own_language() -> None:
    r = load_recipe(FIXTURES / "legacy-2012-cookies.json")
    validate(r)
    assert r.language == BAKEBOT_2012
    assert r.annotation_space is LEGACY_2012 and r.space is PAPER_2012
    assert r.sentences[2].actions == (Action(Kind.MELT),)
    assert r.sentences[6].actions == (Action(Kind.BAKE, 37.5),)
    # scored as the paper did: noop, grease, frost, melt and line dropped
    assert r.gold_sequence() == [
        (preheat(350),),
        (),
        (),
        (pour("butter"), pour("sugar"), mix()),
        (scrape(),),
        (),
        (Action(Kind.BAKE, 37.5),),
        (),
        (),
    ]
    assert r.gold_states()[-1].elapsed == 37.5
    assert r.text.startswith("Preheat oven to 350. Line a tray.")


@pytest.mark.parametrize(
    ("name", "sentence", "problem"),
    [
        ("bad-json.json", None, "bad JSON at line 5 column 1"),
        ("bad-unknown-action.json", 2, "malformed action 'fry(10)': unknown action 'fry'"),
        ("bad-unknown-ingredient.json", 2, "pour(pepper) is not allowed: 'pepper' is not an ingredient of this recipe"),
        ("bad-bake-before-preheat.json", 2, "bake(20) is not allowed: the oven was never preheated"),
        ("bad-empty-pour.json", 2, "malformed action 'pour()': expected pour(ID)"),
        ("bad-bake-word.json", 2, "malformed action 'bake(ten)': expected bake(M) with whole minutes"),
    ],
)
def test_a_bad_file_is_reported_naming_the_file_the_sentence_and_the_problem(
    name: str, sentence: int | None, problem: str
) -> None:
    path = FIXTURES / name
    with pytest.raises(CorpusError) as info:
        validate(load_recipe(path))
    err = info.value
    assert err.path == str(path) and err.sentence == sentence
    assert problem in err.problem
    assert str(err).startswith(str(path) + ": ")
    if sentence is not None:
        assert f": sentence {sentence} 'Then the broken step.': " in str(err)


def test_load_corpus_reports_bad_files_and_goes_on() -> None:
    result = load_corpus([FIXTURES])
    assert [Path(r.path).name for r in result.recipes] == VALID
    assert [Path(e.path).name for e in result.errors] == INVALID


def test_load_corpus_without_check_keeps_files_that_break_a_rule() -> None:
    result = load_corpus([FIXTURES], check=False)
    names = sorted(Path(r.path).name for r in result.recipes)
    assert names == sorted([*VALID, "bad-bake-before-preheat.json", "bad-unknown-ingredient.json"])


def test_load_corpus_labelled_only(tmp_path: Path) -> None:
    (tmp_path / "unlabelled.json").write_text(
        json.dumps(minimal(sentences=[], instructions=["Add the flour."])), encoding="utf-8"
    )
    (tmp_path / "labelled.json").write_text(json.dumps(minimal()), encoding="utf-8")
    assert len(load_corpus([tmp_path]).recipes) == 2
    only = load_corpus([tmp_path], labelled_only=True)
    assert [r.id for r in only.recipes] == ["tiny"] and only.recipes[0].labelled


def test_corpus_files_are_sorted_json_files_and_a_missing_path_is_an_error(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    for name in ("b.json", "a.json", "sub/c.json", "notes.md"):
        (tmp_path / name).write_text("{}", encoding="utf-8")
    assert [p.relative_to(tmp_path).as_posix() for p in corpus_files([tmp_path])] == ["a.json", "b.json", "sub/c.json"]
    assert list(corpus_files([tmp_path / "notes.md"])) == [tmp_path / "notes.md"]
    with pytest.raises(CorpusError, match="no such file or folder"):
        list(corpus_files([tmp_path / "missing"]))


def test_json_nested_too_deeply_is_a_corpus_error(tmp_path: Path) -> None:
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000, encoding="utf-8")
    with pytest.raises(CorpusError, match="nested too deeply"):
        load_recipe(path)


def test_a_file_that_is_not_utf8_is_a_corpus_error(tmp_path: Path) -> None:
    path = tmp_path / "binary.json"
    path.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(CorpusError, match="cannot read the file"):
        load_recipe(path)


@pytest.mark.parametrize(
    ("doc", "problem"),
    [
        (["not", "an", "object"], "expected a JSON object, got list"),
        (minimal(title=""), "non-empty string 'title'"),
        (minimal(ingredients=[]), "'ingredients' to be a non-empty list"),
        (minimal(ingredients=[{"id": "flour"}]), "ingredient 1: expected"),
        (minimal(ingredients=[{"id": "Brown Sugar", "text": "x"}]), "ingredient 1: id 'Brown Sugar' is not lower-case"),
        (
            minimal(ingredients=[{"id": "flour", "text": "a"}, {"id": "flour", "text": "b"}]),
            "ingredient 2: id 'flour' is used twice",
        ),
        (minimal(instructions="Add the flour."), "'instructions' to be a list of strings"),
        (minimal(sentences="Add the flour."), "'sentences' to be a list"),
        (minimal(sentences=["Add the flour."]), "expected {'text'"),
        (minimal(sentences=[{"text": "Add.", "actions": "pour(flour)"}]), "'actions' to be a list of strings"),
        (minimal(sentences=[{"text": "Add.", "actions": [5]}]), "malformed action '5'"),
        (minimal(sentences=[]), "the recipe has neither"),
    ],
)
def test_shape_errors_name_the_problem(doc: Any, problem: str) -> None:
    with pytest.raises(CorpusError) as info:
        recipe_from_dict(doc, "tiny.json")
    assert info.value.path == "tiny.json"
    assert problem in str(info.value)


def test_plain_ingredient_lines_get_unique_provisional_ids() -> None:
    r = recipe_from_dict(
        minimal(ingredients=["1 cup white sugar", "2 tbsp white sugar"], sentences=[]) | {"instructions": ["Mix."]}
    )
    assert r.ingredient_ids == ("white-sugar", "white-sugar-2")
    assert not r.labelled


def test_the_id_defaults_to_the_file_name() -> None:
    doc = minimal()
    del doc["id"]
    assert recipe_from_dict(doc, "dir/my-recipe.json").id == "my-recipe"


def test_a_sentence_without_actions_is_unlabelled() -> None:
    r = recipe_from_dict(minimal(sentences=[{"text": "Add the flour."}]))
    assert r.sentences[0].actions is None and not r.labelled
    validate(r)  # nothing to simulate


def test_the_2012_language_is_refused_in_a_new_corpus_file() -> None:
    doc = minimal(sentences=[{"text": "Serve.", "actions": ["noop()"]}])
    with pytest.raises(CorpusError, match="unknown action 'noop'"):
        recipe_from_dict(doc)
    r = recipe_from_dict(doc | {"published_text": "Serve."})
    assert r.language == BAKEBOT_2012 and r.gold(0) == ()


def test_validate_stops_at_the_first_broken_rule() -> None:
    doc = minimal(
        sentences=[
            {"text": "Add the flour.", "actions": ["pour(flour)", "scrape()"]},
            {"text": "Bake it.", "actions": ["bake(10)"]},
            {"text": "Add the flour again.", "actions": ["pour(flour)"]},
        ]
    )
    with pytest.raises(CorpusError) as info:
        validate(recipe_from_dict(doc, "tiny.json"))
    assert info.value.sentence == 2 and info.value.text == "Bake it."
    assert bake(10) == recipe_from_dict(doc).sentences[1].actions[0]  # type: ignore[index]


def test_ingredients_given_as_one_text_of_lines_are_read_as_lines() -> None:
    doc = minimal(ingredients="1 cup white sugar\n\n  2 tbsp butter \n", sentences=[]) | {"instructions": ["Mix."]}
    r = recipe_from_dict(doc)
    assert [i.text for i in r.ingredients] == ["1 cup white sugar", "2 tbsp butter"]
    assert len(set(r.ingredient_ids)) == 2
    with pytest.raises(CorpusError, match="'ingredients' to be a non-empty list"):
        recipe_from_dict(minimal(ingredients=" \n "))


def test_a_sentence_note_is_accepted_and_a_recipe_may_be_all_human() -> None:
    doc = minimal(
        sentences=[
            {"text": "Heat the oil in a skillet.", "actions": ["human()"], "note": "the stove is not the oven"},
            {"text": "Fry the onions.", "actions": ["human()"]},
        ]
    )
    r = recipe_from_dict(doc, "tiny.json")
    validate(r)
    assert r.labelled and [s.actions for s in r.sentences] == [(Action(Kind.HUMAN),), (Action(Kind.HUMAN),)]
    assert r.gold_states()[-1].asked == 2
