"""``bakebot train``, ``parse``, ``explain`` and the ``evaluate`` subcommands on the bundled recipe and the fixture
corpora."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bakebot.cli import app, main
from bakebot.corpus import load_recipe
from bakebot.language import Grounder

ROOT = Path(__file__).parents[1]
BUNDLED = ROOT / "src" / "bakebot" / "data" / "recipes" / "afghan-biscuits.txt"
FIXTURES = Path(__file__).parent / "fixtures" / "language"
CORPUS = FIXTURES / "bakebot"
SPLIT_FILE = CORPUS / "fork-cookies.json"  # its sentences split at a semicolon

runner = CliRunner()


def invoke(*args: str) -> tuple[int, str]:
    result = runner.invoke(app, [str(a) for a in args], catch_exceptions=False)
    return result.exit_code, result.stdout


def fails(capsys: pytest.CaptureFixture[str], *args: str) -> str:
    """Run the console entry point; expect exit 2 and return its one-line message."""
    with pytest.raises(SystemExit) as e:
        main([str(a) for a in args])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert err.startswith("bakebot: ")
    return err


@pytest.fixture(scope="module")
def trained(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("model") / "model.json"
    code, text = invoke("train", "--corpus", str(CORPUS), "-o", str(out))
    assert code == 0, text
    assert "wrote" in text and str(out) in text
    return out


def test_parse_the_bundled_recipe_as_json() -> None:
    code, text = invoke("parse", str(BUNDLED), "--json")
    assert code == 0
    out = json.loads(text)
    assert {"ingredients", "sentences", "actions"} <= set(out)
    assert out["ingredients"] and all({"id", "text"} <= set(i) for i in out["ingredients"])
    assert out["sentences"] and all({"text", "actions", "p"} <= set(s) for s in out["sentences"])
    assert all(0.0 <= s["p"] <= 1.0 for s in out["sentences"])
    flat = [a for s in out["sentences"] for a in s["actions"]]
    assert out["actions"] == flat
    ids = {i["id"] for i in out["ingredients"]}
    poured = [a[len("pour(") : -1] for a in flat if a.startswith("pour(")]
    assert set(poured) <= ids
    assert len(poured) == len(set(poured))


def test_parse_the_bundled_recipe_as_text() -> None:
    code, text = invoke("parse", str(BUNDLED))
    assert code == 0
    assert text.splitlines()[0] == "Afghan Biscuits"
    assert "p=" in text


def test_parse_of_a_corpus_file_keeps_its_sentence_boundaries() -> None:
    code, text = invoke("parse", str(SPLIT_FILE), "--json")
    assert code == 0
    out = json.loads(text)
    assert [s["text"] for s in out["sentences"]] == [s.text for s in load_recipe(SPLIT_FILE).sentences]
    assert [i["id"] for i in out["ingredients"]] == list(load_recipe(SPLIT_FILE).ingredient_ids)


def test_train_writes_a_model_that_parse_uses(trained: Path) -> None:
    model = Grounder.load(trained)
    assert model.weights_
    code, text = invoke("parse", str(BUNDLED), "--model", str(trained), "--json")
    assert code == 0
    out = json.loads(text)
    assert len(out["sentences"]) == 6


def test_train_with_paper_features(tmp_path: Path) -> None:
    out = tmp_path / "paper.json"
    code, text = invoke("train", "--corpus", str(FIXTURES / "bakebot-2012"), "--features", "paper", "-o", str(out))
    assert code == 0, text
    data = json.loads(out.read_text(encoding="utf-8"))
    assert data["config"]["feature_set"] == "paper"
    assert data["space"] == "paper-2012"


def test_train_takes_both_regularisation_strengths(tmp_path: Path) -> None:
    out = tmp_path / "reg.json"
    code, text = invoke("train", "--corpus", str(CORPUS), "--l2", "0.5", "--lexical-l2", "2", "-o", str(out))
    assert code == 0, text
    config = json.loads(out.read_text(encoding="utf-8"))["config"]
    assert (config["l2"], config["lexical_l2"]) == (0.5, 2.0)


@pytest.fixture
def evaluated(monkeypatch: pytest.MonkeyPatch) -> list[Grounder]:
    """The models `bakebot evaluate model` scores, as it scores them."""
    from bakebot.evaluate import grounding as ev

    seen: list[Grounder] = []
    real = ev.evaluate

    def spy(model: Grounder, *args: object, **kwargs: object) -> object:
        seen.append(model)
        return real(model, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(ev, "evaluate", spy)
    return seen


def test_evaluate_beam_overrides_the_models_beam_width(trained: Path, evaluated: list[Grounder]) -> None:
    assert invoke("evaluate", "model", "--corpus", str(CORPUS), "--model", str(trained), "--beam", "3")[0] == 0
    assert invoke("evaluate", "model", "--corpus", str(CORPUS), "--model", str(trained))[0] == 0
    widths = [m.beam_width for m in evaluated]
    assert widths == [3, Grounder.load(trained).beam_width]
    assert runner.invoke(app, ["evaluate", "model", "--corpus", str(CORPUS), "--beam", "0"]).exit_code == 2


def test_evaluate_margin_overrides_the_models_margin(trained: Path, evaluated: list[Grounder]) -> None:
    assert invoke("evaluate", "model", "--corpus", str(CORPUS), "--model", str(trained), "--margin", "2.5")[0] == 0
    margins = [m.margin for m in evaluated]
    assert margins == [2.5]


def test_evaluate_refuses_a_margin_that_is_not_positive(capsys: pytest.CaptureFixture[str]) -> None:
    for bad in ("0", "-1", "nan"):
        assert "--margin must be > 0" in fails(capsys, "evaluate", "model", "--corpus", CORPUS, "--margin", bad)


def test_evaluate_prints_the_scores_as_json(trained: Path) -> None:
    code, text = invoke("evaluate", "model", "--corpus", str(CORPUS), "--model", str(trained), "--json")
    assert code == 0
    out = json.loads(text)
    for key in ("sentence_accuracy", "recipe_accuracy", "recipe_accuracy_gold_sentences", "coverage"):
        assert 0.0 <= out[key] <= 1.0, key
    assert out["recipes"] == 6
    assert out["sentences"] == sum(len(load_recipe(p).sentences) for p in CORPUS.glob("*.json"))
    assert out["sentence_accuracy"] >= 0.5  # it was trained on these very recipes
    assert out["sentences_wrong"] == len(out["wrong"])
    # every wrong sentence counts under at least one difference
    assert sum(out["errors"].values()) >= out["sentences_wrong"]
    # and is a search error (the gold scores higher than the prediction) or the model's
    assert out["search_errors"] == sum(w["search_error"] for w in out["wrong"]) <= out["sentences_wrong"]


def test_evaluate_as_text(trained: Path) -> None:
    code, text = invoke("evaluate", "model", "--corpus", str(CORPUS), "--model", str(trained))
    assert code == 0
    assert "sentence accuracy" in text


def test_evaluate_segmentation_prints_f1() -> None:
    code, text = invoke("evaluate", "segmentation", "--corpus", str(CORPUS))
    assert code == 0
    assert "F1" in text


def test_an_unreadable_recipe_file_exits_2_with_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    junk = tmp_path / "junk.txt"
    junk.write_bytes(b"\xff\xfe\x00\x01\x02")
    assert str(junk) in fails(capsys, "parse", str(junk))


def test_a_missing_recipe_file_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "missing.txt"
    assert str(missing) in fails(capsys, "parse", str(missing))


def test_a_missing_model_file_exits_2_naming_it(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "no" / "model.json"
    assert str(missing) in fails(capsys, "parse", str(BUNDLED), "--model", str(missing))
    assert str(missing) in fails(capsys, "evaluate", "model", "--corpus", str(CORPUS), "--model", str(missing))


def test_a_broken_model_file_exits_2_naming_it(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    broken = tmp_path / "broken.json"
    broken.write_text("{ not json", encoding="utf-8")
    assert str(broken) in fails(capsys, "parse", str(BUNDLED), "--model", str(broken))


def test_train_on_a_folder_without_labelled_recipes_exits_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert str(tmp_path) in fails(capsys, "train", "--corpus", str(tmp_path), "-o", str(tmp_path / "m.json"))
    assert not (tmp_path / "m.json").exists()


@pytest.mark.slow
def test_evaluate_the_shipped_model_on_the_dev_corpus(corpus_root: Path) -> None:
    dev = corpus_root / "bakebot" / "dev"
    if not dev.is_dir():
        pytest.skip(f"no dev corpus at {dev}")
    code, text = invoke("evaluate", "model", "--corpus", str(dev), "--json")
    assert code == 0
    out = json.loads(text)
    assert 0.0 <= out["sentence_accuracy"] <= 1.0
    assert out["recipes"] > 0


def test_evaluate_folds_cross_validates_over_the_corpus(tmp_path: Path) -> None:
    code, out = invoke("evaluate", "folds", "--folds", "2", "--corpus", CORPUS, "--out", tmp_path, "--json")
    assert code == 0
    res = json.loads(out)
    assert (res["folds"], res["recipes"]) == (2, len(list(CORPUS.glob("*.json"))))
    full = res["full"]
    assert full["sentences"] == sum(len(load_recipe(p).sentences) for p in CORPUS.glob("*.json"))
    assert 0 <= full["sentences_right"] <= full["sentences"]
    assert 0.0 <= full["sentence_accuracy"]["mean"] <= 1.0
    # every sentence is tested once: the wrong ones of all folds, listed as `evaluate` lists them
    wrong = full["wrong"]
    assert wrong and len(wrong) == full["sentences"] - full["sentences_right"]
    assert wrong == sorted(wrong, key=lambda w: (w["recipe"], w["index"]))
    for w in wrong:
        recipe = load_recipe(CORPUS / f"{w['recipe']}.json")
        assert recipe.sentences[w["index"] - 1].text == w["text"] and w["gold"] != w["predicted"]
    assert sum(full["errors"].values()) >= len(wrong)  # each wrong sentence got at least one thing wrong
    assert full["search_errors"] == sum(w["search_error"] for w in wrong)
    assert 0.0 <= full["calibration"]["ece"] <= full["calibration"]["mce"] <= 1.0
    # a second run is read back from the cache, identical
    assert invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--json") == (code, out)
    # the text output lists the wrong sentences and what they got wrong only when asked
    code, text = invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path)
    assert "wrong sentences (" not in text and "\n   gold " not in text
    code, text = invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--show", "1")
    assert f"{wrong[0]['recipe']} #{wrong[0]['index']}: {wrong[0]['text']}" in text
    assert f"wrong sentences ({len(wrong)}) by what they got wrong: " in text
    assert f"search errors: {full['search_errors']} of the {len(wrong)} " in text
    assert "more wrong sentences" in text if len(wrong) > 1 else True


@pytest.mark.slow  # over 20 s on this machine
def test_evaluate_learning_curve_with_a_test_set(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    test = tmp_path / "test"
    test.mkdir()
    for name in ("oat-drops", "fruit-bowl"):  # the same recipes, as test recipes of other names
        d = json.loads((CORPUS / f"{name}.json").read_text())
        d["id"] = f"held-out-{name}"
        (test / f"held-out-{name}.json").write_text(json.dumps(d))
    args = ("evaluate", "learning-curve", "--corpus", CORPUS, "--test", test, "--splits", "2", "--out", tmp_path)
    code, out = invoke(*args, "--json")
    assert code == 0
    res = json.loads(out)
    n = len(list(CORPUS.glob("*.json")))
    assert res["sizes"] == [5, n] and res["orders"] == 2 and res["test_recipes"] == 2
    assert res["sentences"] == sum(len(load_recipe(p).sentences) for p in test.glob("*.json"))
    for size in res["sizes"]:
        f = res["full"][str(size)]
        assert 0.0 <= f["sentence_accuracy"]["mean"] <= 1.0
        assert all(0 <= r <= res["sentences"] for r in f["sentences_right"])
    assert res["full"][str(n)]["sentence_accuracy"]["std"] == 0.0  # every recipe: one model, whatever the order
    assert json.loads((tmp_path / "data_curve.json").read_text()) == res
    assert invoke(*args, "--json") == (code, out)  # read back from the cache, identical
    code, text = invoke(*args)
    assert "test recipes (" in text and f"{n:>18}" in text and "wrote" in text


@pytest.mark.slow  # over 20 s on this machine
def test_evaluate_folds_trains_with_the_given_regularisation(tmp_path: Path) -> None:
    folds = ("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path)
    code, out = invoke(*folds, "--lexical-l2", "0", "--json")
    assert code == 0
    assert json.loads(out)["config"] == {"lexical_l2": 0.0}
    code, text = invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--l2", "1")
    assert code == 0
    assert "seed 0, full features, l2 1.0" in text
    code, out = invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--margin", "3", "--json")
    assert json.loads(out)["config"] == {"margin": 3.0}
    # each setting is its own cached job, never read back for another
    assert len(list((tmp_path / "cache").glob("*.json"))) == 6


@pytest.mark.slow  # over 20 s on this machine
def test_ablate_leaves_feature_groups_out_of_train_and_folds(tmp_path: Path) -> None:
    out = tmp_path / "ablated.json"
    code, text = invoke("train", "--corpus", CORPUS, "--ablate", "span,bigrams", "--ablate", "words", "-o", out)
    assert code == 0, text
    data = json.loads(out.read_text(encoding="utf-8"))
    assert data["config"]["ablate"] == ["bigrams", "span", "words"]
    assert not any("|w=" in f or "|bi=" in f or "|span=" in f for f in data["weights"])
    code, text = invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--ablate", "span")
    assert code == 0
    assert "seed 0, full features, ablate span" in text
    code, text = invoke("evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--ablate", "span",
                        "--json")
    assert json.loads(text)["config"] == {"ablate": ["span"]}


def test_ablate_refuses_unknown_groups_and_needs_folds(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    err = fails(capsys, "train", "--corpus", CORPUS, "--ablate", "spam", "-o", tmp_path / "m.json")
    assert "unknown feature group 'spam'" in err and "words, bigrams" in err
    assert not (tmp_path / "m.json").exists()


def test_the_paper_protocol_takes_settings_for_its_full_models(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    legacy = json.loads((Path(__file__).parent / "fixtures" / "corpus" / "legacy-2012-cookies.json").read_text())
    corpus = tmp_path / "bakebot-2012"
    corpus.mkdir()
    for n in range(16):  # a 45/15 split needs more than 15 recipes
        (corpus / f"legacy-{n:02d}.json").write_text(json.dumps(legacy | {"id": f"legacy-{n:02d}"}))
    out = tmp_path / "out"
    args = ("evaluate", "paper", "--splits", "1", "--corpus", corpus, "--out", out)
    code, text = invoke(*args, "--ablate", "numbers")
    assert code == 0, text
    assert "1 random 45/15 splits, seed 0, full features, ablate numbers:" in text
    code, text = invoke(*args, "--ablate", "numbers", "--json")
    data = json.loads(text)
    assert data["config"] == {"ablate": ["numbers"]} and set(data) == {"paper", "full", "config"}
    # the wrong sentences of the splits, and how many the search (not the model) got wrong
    for fs in ("paper", "full"):
        assert 0 <= data[fs]["search_errors"] <= data[fs]["sentences_wrong"]
    errors = ", ".join(f"{fs} {data[fs]['search_errors']} of {data[fs]['sentences_wrong']} wrong sentences"
                       for fs in ("paper", "full"))
    code, text = invoke(*args, "--ablate", "numbers")
    assert f"search errors, all 1 splits: {errors} (a search error: " in text
    assert len(list((out / "cache").glob("*.json"))) == 2  # the second run read both jobs back
    code, text = invoke(*args, "--json")
    assert set(json.loads(text)) == {"paper", "full"}  # the shape when no setting is given
    # the paper baseline is the same job with or without the settings; the full model is not
    assert len(list((out / "cache").glob("*.json"))) == 3
    assert "unknown feature group 'spam'" in fails(capsys, *args, "--ablate", "spam")


@pytest.mark.parametrize(("experiment", "option"), [
    ("model", ("--l2", "1")), ("model", ("--ablate", "span")), ("model", ("--folds", "2")),
    ("segmentation", ("--model", "m.json")), ("segmentation", ("--show", "1")),
    ("learning-curve", ("--ablate", "numbers")), ("learning-curve", ("--margin", "3")),
    ("paper", ("--test", "dev")), ("paper", ("--beam", "3")), ("folds", ("--model", "m.json")),
    ("ids", ("--model", "m.json")), ("ids", ("--seed", "1")),
])
def test_each_experiment_takes_only_its_own_options(experiment: str, option: tuple[str, str]) -> None:
    result = runner.invoke(app, ["evaluate", experiment, "--corpus", str(CORPUS), *option])
    assert result.exit_code == 2
    assert "No such option" in result.output and option[0] in result.output


def test_evaluate_lists_its_experiments() -> None:
    result = runner.invoke(app, ["evaluate", "--help"])
    assert result.exit_code == 0
    for experiment in ("model", "folds", "paper", "learning-curve", "segmentation", "ids"):
        assert f" {experiment} " in result.output


def test_evaluate_refuses_regularisation_out_of_range(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    for experiment in ("folds", "paper"):
        assert "--margin must be > 0" in fails(capsys, "evaluate", experiment, "--corpus", CORPUS, "--margin", "0")
    err = fails(capsys, "evaluate", "folds", "-k", "2", "--corpus", CORPUS, "--out", tmp_path, "--lexical-l2", "-1")
    assert "lexical_l2 must be >= 0" in err


def test_evaluate_with_one_fold_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert "at least 2 folds" in fails(capsys, "evaluate", "folds", "-k", "1", "--corpus", CORPUS, "--out", tmp_path)


@pytest.fixture(scope="module")
def weak(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A model trained on one fixture recipe: it gets some of the others' sentences wrong."""
    folder = tmp_path_factory.mktemp("one")
    (folder / "fork-cookies.json").write_bytes((CORPUS / "fork-cookies.json").read_bytes())
    out = folder.parent / "weak.json"
    assert invoke("train", "--corpus", folder, "-o", out)[0] == 0
    return out


@pytest.mark.parametrize("which", ["trained", "weak"])
def test_explain_sets_the_chosen_actions_against_the_gold_or_the_runner_up(
    which: str, request: pytest.FixtureRequest
) -> None:
    from bakebot.language.model import lenient_states

    model = request.getfixturevalue(which)
    grounder = Grounder.load(model)
    seen = set()
    for path in sorted(CORPUS.glob("*.json")):
        recipe = load_recipe(path)
        ings = [(i.id, i.text) for i in recipe.ingredients]
        for n, (start, ok) in enumerate(lenient_states(recipe), 1):
            code, text = invoke("explain", path, "--sentence", n, "--model", model, "--json")
            assert code == 0, text
            e = json.loads(text)
            # the chosen actions are those `evaluate` predicts, from the gold start state
            best = grounder.predict_sentence(recipe.sentences[n - 1].text, ings, start, recipe.space)[0]
            assert e["chosen"]["actions"] == [str(a) for a in best.actions] and e["chosen"]["rank"] == 1
            gold = [str(a) for a in recipe.gold(n - 1)]
            if ok and gold != e["chosen"]["actions"]:
                assert e["other_is"] == "gold" and e["other"]["actions"] == gold
            elif e["other"] is not None:
                assert e["other_is"] == "runner-up" and e["other"]["rank"] == 2
            seen.add(e["other_is"])
            if e["other"] is None:
                continue
            # the features' effects add up to the difference of the two scores
            assert len(e["features"]) == e["features_total"]
            gap = e["chosen"]["score"] - e["other"]["score"]
            assert sum(f["effect"] for f in e["features"]) == pytest.approx(gap, abs=1e-4)
            assert all(f["effect"] == pytest.approx(f["weight"] * (f["chosen"] - f["other"]), abs=1e-5)
                       for f in e["features"])
            assert gap >= -1e-6 or e["search_error"]
    # the model trained on these recipes gets all their sentences right; the weak one does not
    assert seen == ({"runner-up"} if which == "trained" else {"gold", "runner-up"})


def test_explain_as_text_and_on_a_recipe_without_gold(trained: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = CORPUS / "fork-cookies.json"
    code, text = invoke("explain", path, "-s", "2", "--model", trained, "--top", "3")
    assert code == 0
    lines = text.splitlines()
    assert lines[0].startswith(f"{path} #2: ") and lines[1].startswith("chosen ")
    assert sum(", chosen " in line for line in lines) == 3 and "in all:" in lines[-1]
    # a plain recipe: its later sentences from the state the model's own actions leave
    code, text = invoke("explain", BUNDLED, "-s", "3", "--model", trained, "--json")
    assert code == 0
    e = json.loads(text)
    assert e["other_is"] == "runner-up" and not e["search_error"]
    assert e["text"] == load_recipe_text_sentence(BUNDLED, 3)
    msg = fails(capsys, "explain", path, "-s", "99", "--model", trained)
    assert str(path) in msg and "no sentence 99" in msg


def load_recipe_text_sentence(path: Path, n: int) -> str:
    from bakebot.recipe import read_recipe

    return read_recipe(path).sentences[n - 1]


def test_explains_summary_is_one_line_of_the_command_list() -> None:
    result = CliRunner().invoke(app, ["--help"], env={"COLUMNS": "80"})
    lines = result.output.splitlines()
    row = next(n for n, line in enumerate(lines) if line.startswith("  explain "))
    assert "Why the model chose a sentence's actions, feature by feature." in lines[row]
    assert not lines[row + 1].startswith("    "), "the next row is another command's"
