"""bakebot evaluate questions: recipe accuracy end to end against questions asked of a gold partner."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bakebot.cli import app
from bakebot.corpus import CorpusRecipe, load_corpus
from bakebot.errors import ConfigError
from bakebot.evaluate.grounding import evaluate, own_sentences
from bakebot.evaluate.questions import gold_of_sentences, question_curve
from bakebot.language import load_model
from bakebot.recipe import split_sentences


@pytest.fixture(scope="module")
def dev(corpus_root: Path) -> list[CorpusRecipe]:
    return [r for r in load_corpus([corpus_root / "bakebot" / "dev"], check=True).recipes if r.labelled][:6]


def test_the_gold_of_the_systems_sentences(dev: list[CorpusRecipe]) -> None:
    r = dev[0]
    texts = [s.text for s in r.sentences]
    gold = [r.gold(i) for i in range(len(texts))]
    assert gold_of_sentences(r, texts) == gold
    merged = [texts[0] + " " + texts[1], *texts[2:]]
    assert gold_of_sentences(r, merged) == [gold[0] + gold[1], *gold[2:]]
    half = len(texts[0]) // 2
    cut = [texts[0][:half], texts[0][half:], *texts[1:]]
    assert gold_of_sentences(r, cut) == [None, None, *gold[1:]]
    assert gold_of_sentences(r, ["something else entirely"]) == [None]


def test_asking_a_gold_partner_never_loses_and_zero_questions_is_the_plain_score(dev: list[CorpusRecipe]) -> None:
    model = load_model()
    curve = question_curve(model, dev, split_sentences, budgets=(0, 1, 3), seed=7)
    d = curve.as_dict()
    plain = evaluate(model, dev, splitter=split_sentences).recipe_correct
    assert d["least-sure"]["0"]["recipes_exact"] == d["random"]["0"]["recipes_exact"] == plain
    assert d["least-sure"]["0"]["questions"] == 0
    n_sentences = [len(own_sentences(r, split_sentences)) for r in dev]
    for n in (1, 3):
        for policy in ("least-sure", "random"):
            p = d[policy][str(n)]
            assert p["questions"] == sum(min(n, k) for k in n_sentences)
            # a gold answer fixes a wrong reading and confirms a right one: never fewer exact recipes
            assert p["recipes_exact"] >= plain
            assert p["gold_offered"] <= p["questions"]
    assert question_curve(model, dev, split_sentences, budgets=(0, 1, 3), seed=7).as_dict() == d  # seeded
    with pytest.raises(ConfigError):
        question_curve(model, dev, split_sentences, budgets=(-1,))


def test_the_command_writes_the_table_the_json_and_the_png(dev: list[CorpusRecipe], tmp_path: Path) -> None:
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    for r in dev[:3]:
        shutil.copy(r.path, corpus / Path(r.path).name)
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["evaluate", "questions", "--corpus", str(corpus), "--questions", "0",
                                      "--questions", "2", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert "least sure: exact" in result.output and "random: exact" in result.output
    d = json.loads((out / "questions.json").read_text())
    assert d["budgets"] == [0, 2] and d["recipes"] == 3
    assert (out / "questions.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    result = CliRunner().invoke(app, ["evaluate", "questions", "--corpus", str(corpus), "--questions", "1",
                                      "--json", "--out", str(out)])
    assert json.loads(result.output)["least-sure"]["1"]["questions_per_recipe"] == 1.0
