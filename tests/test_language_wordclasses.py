"""Word classes learned from recipe text, and the features that read them."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from bakebot.cli import main
from bakebot.data import data_path
from bakebot.errors import ModelError
from bakebot.language.text import stem
from bakebot.language.wordclasses import (
    DATA_FILE,
    UNKNOWN,
    WordSettings,
    build_word_classes,
    read_word_classes,
    stem_sentences,
    word_class,
    word_classes,
)

ROOT = Path(__file__).parents[1]
DEMO = ROOT / "src" / "bakebot" / "data" / "recipes" / "afghan-biscuits.txt"

#: a tiny text: verbs and foods used alike, each often enough to get a class
TEXT = [
    "Stir the flour into the butter. Whisk the sugar into the eggs. Beat the milk into the flour.",
    "Chop the onions and dice the carrots. Slice the onions, mince the garlic and dice the celery.",
    "Bake the cake for 30 minutes. Bake the bread until golden. Cool the cake on a rack.",
    "Stir the sugar into the milk. Whisk the eggs into the butter. Chop the garlic and slice the carrots.",
    "Mince the celery. Beat the butter and the sugar. Cool the bread on a rack, then slice the bread.",
] * 3
SMALL = WordSettings(dims=8, window=3, min_count=2, epochs=5, clusters=4, seed=3)


def test_the_same_text_and_seed_give_the_same_classes() -> None:
    a, b = build_word_classes(TEXT, SMALL), build_word_classes(TEXT, SMALL)
    assert a.to_json() == b.to_json()
    assert set(a.classes.values()) == set(range(4))  # numbered from 0, every cluster used
    assert stem("whisk") in a.classes and stem("the") in a.classes
    assert a.texts == len(TEXT) and a.tokens == sum(len(s) for s in stem_sentences(TEXT))
    data = json.loads(a.to_json())
    assert data["settings"]["clusters"] == 4 and data["settings"]["seed"] == 3


def test_a_word_seen_once_gets_no_class() -> None:
    wc = build_word_classes([*TEXT, "Crimp the edges."], SMALL)
    assert stem("crimp") not in wc.classes


def test_too_few_words_for_the_clusters_is_a_clear_error() -> None:
    with pytest.raises(ModelError, match="fewer than the 500 clusters"):
        build_word_classes(TEXT, WordSettings(dims=8, min_count=2, epochs=1, clusters=500))
    with pytest.raises(ModelError, match="clusters must be at least 1"):
        WordSettings(clusters=0)


def test_a_broken_word_classes_file_is_named(tmp_path: Path) -> None:
    bad = tmp_path / "wc.json"
    bad.write_text('{"format": 1, "classes": {"stir": "x"}}', encoding="utf-8")
    with pytest.raises(ModelError, match=r"wc\.json: the class of 'stir' must be an integer"):
        read_word_classes(bad)
    bad.write_text("[]", encoding="utf-8")
    with pytest.raises(ModelError, match="not a word-classes file"):
        read_word_classes(bad)
    with pytest.raises(ModelError, match="make word-classes"):
        read_word_classes(tmp_path / "absent.json")


def test_the_command_writes_the_file_and_writes_it_the_same_again(tmp_path: Path) -> None:
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    for n in range(3):
        recipe = {"id": f"r{n}", "title": "T", "ingredients": ["1 cup flour"], "instructions": TEXT[n::3]}
        (corpus / f"r{n}.json").write_text(json.dumps(recipe), encoding="utf-8")
    outs = []
    for name in ("a.json", "b.json"):
        out = tmp_path / name
        with pytest.raises(SystemExit) as e:
            main(["train-words", "--corpus", str(corpus), "-o", str(out), "--dims", "8", "--clusters", "4",
                  "--epochs", "5", "--seed", "1"])
        assert not e.value.code
        outs.append(out.read_text(encoding="utf-8"))
    assert outs[0] == outs[1]
    assert len(read_word_classes(tmp_path / "a.json")) > 4


def test_the_shipped_classes_are_small_and_know_the_kitchen_verbs() -> None:
    path = data_path(DATA_FILE)
    assert path.stat().st_size < 300_000
    wc = word_classes()
    assert all(stem(w) in wc for w in ("stir", "whisk", "bake", "boil", "chop", "crimp"))
    assert word_class("zzzunheardof") == UNKNOWN


def test_reading_a_recipe_never_imports_gensim() -> None:
    code = (f"from bakebot.cli import main\ntry:\n    main(['parse', {str(DEMO)!r}])\nexcept SystemExit as e:\n"
            "    assert not e.code, e.code\nimport sys\nprint('gensim' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120)
    assert out.stdout.strip().splitlines()[-1] == "False"
