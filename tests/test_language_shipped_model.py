"""The model the package ships: it loads, and it was trained by this code on this corpus.

When one of these fails, the language code or the training corpus changed since
src/bakebot/data/model.json was built: run ``make model`` and commit the new file.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bakebot.corpus import load_corpus
from bakebot.language import Grounder, code_hash, data_hash, default_model_path, load_model

SHIPPED = Path(__file__).parents[1] / "src" / "bakebot" / "data" / "model.json"


def test_the_shipped_model_is_the_default_and_loads() -> None:
    assert default_model_path().resolve() == SHIPPED.resolve()
    model = load_model()
    assert isinstance(model, Grounder)
    assert model.weights_
    assert model.space_.name == "extended"


def test_the_shipped_model_file_holds_config_space_and_hashes() -> None:
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    assert {"config", "space", "data_hash", "code_hash", "weights"} <= set(data)
    assert Grounder(**data["config"]).config() == data["config"]


def test_the_shipped_model_was_trained_by_this_code() -> None:
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    assert data["code_hash"] == code_hash(), (
        "the language or kitchen code changed since the shipped model was trained: run `make model`"
    )


def test_the_shipped_model_was_trained_on_this_corpus(corpus_root: Path) -> None:
    train = corpus_root / "bakebot" / "train"
    if not train.is_dir():
        pytest.skip(f"no training corpus at {train}")
    res = load_corpus([train], check=True)
    recipes = [r for r in res.recipes if r.labelled]
    assert recipes
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    assert data["data_hash"] == data_hash(recipes), (
        f"the labelled recipes of {train} changed since the shipped model was trained: run `make model`"
    )
