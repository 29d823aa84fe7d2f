"""The model the package ships: it loads, and it is what ``make model`` would train now.

A model is versioned by what it means: its feature set's version (bumped by hand when a
feature's meaning changes), the hash of its training data and its config. When one of these
tests fails, one of the three changed since src/bakebot/data/model.json was built: run
``make model`` and commit the new file. A refactor changes none of them and needs no
retraining (tests/test_language_golden.py checks that the predictions did not change).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bakebot.corpus import load_corpus
from bakebot.language import Grounder, data_hash, default_model_path, feature_set_version, load_model

SHIPPED = Path(__file__).parents[1] / "src" / "bakebot" / "data" / "model.json"


def test_the_shipped_model_is_the_default_and_loads() -> None:
    assert default_model_path().resolve() == SHIPPED.resolve()
    model = load_model()
    assert isinstance(model, Grounder)
    assert model.weights_
    assert model.space_.name == "extended"


def test_the_shipped_model_file_holds_config_space_and_hashes() -> None:
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    assert {"config", "space", "data_hash", "feature_set_version", "weights"} <= set(data)
    assert Grounder(**data["config"]).config() == data["config"]


def test_the_shipped_model_has_the_current_feature_set_version() -> None:
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    name = data["config"]["feature_set"]
    assert data["feature_set_version"] == feature_set_version(name), (
        f"the meaning of the {name!r} features changed since the shipped model was trained: run `make model`"
    )
    assert load_model().training_["feature_set_version"] == feature_set_version(name)


def test_the_shipped_model_has_the_config_make_model_trains() -> None:
    # `make model`: bakebot train --features full --seed 0, every other setting its default
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    assert data["config"] == Grounder(feature_set="full", random_state=0).config(), (
        "the shipped model's config is not what `make model` trains now: run `make model`"
    )


def test_the_shipped_model_was_trained_on_this_corpus(corpus_root: Path) -> None:
    train = corpus_root / "bakebot" / "train"
    if not train.is_dir():
        pytest.skip(f"no training corpus at {train} (the shared corpus, ../shared/corpus, is absent)")
    res = load_corpus([train], check=True)
    recipes = [r for r in res.recipes if r.labelled]
    assert recipes
    data = json.loads(SHIPPED.read_text(encoding="utf-8"))
    assert data["data_hash"] == data_hash(recipes), (
        f"the labelled recipes of {train} changed since the shipped model was trained: run `make model`"
    )
