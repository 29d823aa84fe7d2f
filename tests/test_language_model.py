"""The Grounder estimator: validation, deterministic fits, prediction, model files, both feature sets."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bakebot.corpus import CorpusRecipe, load_corpus
from bakebot.errors import BakebotError, ModelError
from bakebot.evaluate.grounding import differences, end_state, evaluate
from bakebot.evaluate.protocol import folds
from bakebot.kitchen import EXTENDED, PAPER_2012, Kind, KitchenState, bake, human, mix, pour, preheat, run, scrape
from bakebot.language import Grounder, data_hash, feature_set_version, load_model
from bakebot.language.features import FEATURE_GROUPS, FEATURE_SETS, FullFeatures, in_groups
from bakebot.language.model import lenient_states, recipe_words

FIXTURES = Path(__file__).parent / "fixtures" / "language"


def _recipes(folder: str) -> list[CorpusRecipe]:
    res = load_corpus([FIXTURES / folder], check=True)
    assert not res.errors, res.errors
    return res.recipes


@pytest.fixture(scope="module")
def recipes() -> list[CorpusRecipe]:
    return _recipes("bakebot")


@pytest.fixture(scope="module")
def legacy() -> list[CorpusRecipe]:
    return _recipes("bakebot-2012")


@pytest.fixture(scope="module")
def fitted(recipes: list[CorpusRecipe]) -> Grounder:
    return Grounder(feature_set="full", random_state=0).fit(recipes)


@pytest.fixture(scope="module")
def fitted_paper(recipes: list[CorpusRecipe]) -> Grounder:
    return Grounder(feature_set="paper", random_state=0).fit(recipes)


def _ings(r: CorpusRecipe) -> list[tuple[str, str]]:
    return [(i.id, i.text) for i in r.ingredients]


def gold_hits(model: Grounder, recipes: list[CorpusRecipe]) -> tuple[int, int]:
    hits = total = 0
    for r in recipes:
        for i, (state, _ok) in enumerate(lenient_states(r)):
            best = model.predict_sentence(r.sentences[i].text, _ings(r), state, r.space)[0]
            hits += best.actions == r.gold(i)
            total += 1
    return hits, total


# -- the constructor ----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "value"),
    [
        ("feature_set", "fancy"),
        ("beam_width", 0),
        ("depth", 0),
        ("max_depth", 0),
        ("recipe_beam", 0),
        ("rounds", 0),
        ("negatives", 0),
        ("l2", -0.1),
        ("margin", 0.0),
        ("margin", float("nan")),
    ],
)
def test_constructor_errors_name_the_parameter(name: str, value: object) -> None:
    with pytest.raises(ModelError, match=name):
        Grounder(**{name: value})  # type: ignore[arg-type]


def test_the_defaults_are_valid_and_config_round_trips() -> None:
    g = Grounder()
    assert Grounder(**g.config()).config() == g.config()


def test_predicting_before_fit_raises_model_error() -> None:
    with pytest.raises(ModelError, match="not trained"):
        Grounder().predict(["Mix."], [("butter", "1 cup butter")])


def test_fit_without_labelled_sentences_raises_model_error(recipes: list[CorpusRecipe]) -> None:
    with pytest.raises(ModelError):
        Grounder().fit([])


def test_fit_refuses_two_action_spaces_at_once(recipes: list[CorpusRecipe], legacy: list[CorpusRecipe]) -> None:
    with pytest.raises(ModelError, match="action spaces"):
        Grounder().fit([*recipes, *legacy])


# -- fitting ------------------------------------------------------------------------------


def test_fit_is_deterministic(recipes: list[CorpusRecipe]) -> None:
    one = Grounder(feature_set="full", random_state=3, rounds=1).fit(recipes[:3])
    two = Grounder(feature_set="full", random_state=3, rounds=1).fit(recipes[:3])
    assert one.weights_
    assert one.weights_ == two.weights_
    assert one.training_ == two.training_


def test_fit_returns_the_estimator_and_records_training(fitted: Grounder, recipes: list[CorpusRecipe]) -> None:
    assert fitted.weights_
    n = sum(len(r.sentences) for r in recipes)
    assert fitted.training_["sentences"] == n
    assert fitted.training_["rounds"]


def test_fitted_model_reproduces_most_of_its_training_gold(fitted: Grounder, recipes: list[CorpusRecipe]) -> None:
    hits, total = gold_hits(fitted, recipes)
    assert hits >= 0.8 * total, f"{hits}/{total}"


def test_paper_features_train_and_predict(fitted_paper: Grounder, recipes: list[CorpusRecipe]) -> None:
    assert fitted_paper.feature_set == "paper"
    assert fitted_paper.weights_
    hits, total = gold_hits(fitted_paper, recipes)
    assert hits >= 0.3 * total, f"{hits}/{total}"
    r = recipes[0]
    path = fitted_paper.predict([s.text for s in r.sentences], _ings(r))
    run(r.initial_state(), [a for acts in path.steps for a in acts], fitted_paper.space_)


def test_full_features_beat_or_match_paper_features_on_training_data(
    fitted: Grounder, fitted_paper: Grounder, recipes: list[CorpusRecipe]
) -> None:
    assert gold_hits(fitted, recipes)[0] >= gold_hits(fitted_paper, recipes)[0]


def test_predict_gives_one_step_per_sentence_and_valid_actions(fitted: Grounder, recipes: list[CorpusRecipe]) -> None:
    for r in recipes:
        texts = [s.text for s in r.sentences]
        path = fitted.predict(texts, _ings(r))
        assert len(path.steps) == len(texts) == len(path.probs)
        assert run(r.initial_state(), [a for acts in path.steps for a in acts], r.space) == path.state


def test_training_on_the_2012_format_predicts_in_the_paper_2012_space(legacy: list[CorpusRecipe]) -> None:
    assert {r.language for r in legacy} == {"bakebot-2012"}
    model = Grounder(random_state=0).fit(legacy)
    assert model.space_ is PAPER_2012
    for r in legacy:
        path = model.predict([s.text for s in r.sentences], _ings(r))
        flat = [a for acts in path.steps for a in acts]
        assert {a.kind for a in flat} <= set(PAPER_2012.kinds)
        run(r.initial_state(), flat, PAPER_2012)
    hits, total = gold_hits(model, legacy)
    assert hits >= total // 2, f"{hits}/{total}"


# -- model files --------------------------------------------------------------------------


def test_save_load_round_trip_predicts_the_same(fitted: Grounder, recipes: list[CorpusRecipe], tmp_path: Path) -> None:
    path = tmp_path / "model.json"
    fitted.save(path, data_hash(recipes))
    loaded = Grounder.load(path)
    assert loaded.config() == fitted.config()
    assert loaded.space_ == fitted.space_
    for r in recipes:
        texts = [s.text for s in r.sentences]
        assert loaded.predict(texts, _ings(r)).steps == fitted.predict(texts, _ings(r)).steps
        state = r.initial_state()
        # the file keeps weights to 6 decimals: the best candidate and its probability survive
        a = fitted.predict_sentence(texts[1], _ings(r), state)[0]
        b = loaded.predict_sentence(texts[1], _ings(r), state)[0]
        assert a.actions == b.actions
        assert a.p == pytest.approx(b.p, abs=1e-4)


def test_the_model_file_holds_config_space_and_hashes(
    fitted: Grounder, recipes: list[CorpusRecipe], tmp_path: Path
) -> None:
    path = tmp_path / "model.json"
    fitted.save(path, data_hash(recipes))
    data = json.loads(path.read_text(encoding="utf-8"))
    assert data["config"] == fitted.config()
    assert data["space"] == fitted.space_.name == "extended"
    assert data["data_hash"] == data_hash(recipes)
    assert data["feature_set_version"] == feature_set_version("full") == FullFeatures.version
    assert "code_hash" not in data
    assert data["weights"]
    loaded = Grounder.load(path)
    assert loaded.training_["data_hash"] == data_hash(recipes)
    assert loaded.training_["feature_set_version"] == FullFeatures.version


def test_data_hash_follows_the_labels_not_the_file_order(recipes: list[CorpusRecipe]) -> None:
    assert data_hash(recipes) == data_hash(list(reversed(recipes)))
    assert data_hash(recipes) != data_hash(recipes[1:])
    r = recipes[0]
    relabelled = CorpusRecipe(r.id, r.title, r.ingredients, r.instructions, r.sentences[:-1], r.language)
    assert data_hash([relabelled, *recipes[1:]]) != data_hash(recipes)


def test_each_feature_set_has_a_version_of_its_meaning() -> None:
    assert set(FEATURE_SETS) == {"paper", "full", "words"}
    for name, fs in FEATURE_SETS.items():
        assert fs.name == name
        assert feature_set_version(name) == fs.version >= 1
    with pytest.raises(ModelError, match="feature_set must be one of paper, full, words; got 'spam'"):
        feature_set_version("spam")


def test_learned_attributes_are_not_constructor_arguments(fitted: Grounder) -> None:
    with pytest.raises(TypeError):
        Grounder(weights_={"pour|bias": 1.0})  # type: ignore[call-arg]
    assert not Grounder().weights_ and not Grounder().training_
    assert fitted.weights_ and fitted.training_["sentences"] > 0


def test_loading_a_missing_model_file_names_the_path(tmp_path: Path) -> None:
    path = tmp_path / "nowhere" / "model.json"
    with pytest.raises(ModelError, match="nowhere") as e:
        Grounder.load(path)
    assert str(path) in str(e.value)


GOOD: dict[str, object] = {"format": 1, "config": {}, "space": "extended", "weights": {"x": 1.0}}


@pytest.mark.parametrize(
    ("name", "content"),
    [
        ("not-json", "{ nope"),
        ("a-list", "[1, 2]"),
        ("wrong-format", json.dumps({**GOOD, "format": 99})),
        ("no-weights", json.dumps({k: v for k, v in GOOD.items() if k != "weights"})),
        ("unknown-option", json.dumps({**GOOD, "config": {"colour": "red"}})),
        ("unknown-space", json.dumps({**GOOD, "space": "moon"})),
        ("config-a-list", json.dumps({**GOOD, "config": [1]})),
    ],
)
def test_loading_a_bad_model_file_raises_model_error_with_the_path(tmp_path: Path, name: str, content: str) -> None:
    path = tmp_path / f"{name}.json"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(ModelError) as e:
        Grounder.load(path)
    assert str(path) in str(e.value)


def test_loading_binary_junk_raises_model_error(tmp_path: Path) -> None:
    path = tmp_path / "junk.json"
    path.write_bytes(b"\xff\xfe\x00\x81")
    with pytest.raises(ModelError, match="junk.json"):
        Grounder.load(path)


def test_a_good_minimal_model_file_loads(tmp_path: Path) -> None:
    path = tmp_path / "tiny.json"
    path.write_text(json.dumps(GOOD), encoding="utf-8")
    model = Grounder.load(path)
    assert model.weights_ == {"x": 1.0}


@pytest.mark.parametrize(
    ("name", "content"),
    [
        pytest.param("no-config", {k: v for k, v in GOOD.items() if k != "config"}),
        pytest.param("bad-option-value", {**GOOD, "config": {"beam_width": 0}}),
        pytest.param("weights-a-list", {**GOOD, "weights": [1, 2]}),
        pytest.param("weight-not-a-number", {**GOOD, "weights": {"x": "heavy"}}),
    ],
)
def test_loading_a_malformed_model_file_raises_model_error_with_the_path(
    tmp_path: Path, name: str, content: dict[str, object]
) -> None:
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(content), encoding="utf-8")
    with pytest.raises(ModelError) as e:
        Grounder.load(path)
    assert str(path) in str(e.value)


# -- odd input: returns or raises BakebotError ---------------------------------------------


def _returns_or_raises_bakebot_error(call: object) -> object:
    try:
        return call()  # type: ignore[operator]
    except BakebotError:
        return None


def test_a_recipe_whose_ingredients_the_text_never_names(fitted: Grounder) -> None:
    ings = [("saffron", "1 pinch saffron"), ("quinces", "3 quinces")]
    texts = ["Preheat the oven to 350 degrees.", "Mix everything well.", "Bake 20 minutes.", "Sing to it."]
    path = _returns_or_raises_bakebot_error(lambda: fitted.predict(texts, ings))
    if path is not None:
        assert len(path.steps) == len(texts)  # type: ignore[attr-defined]


def test_a_sentence_of_two_thousand_words(fitted: Grounder) -> None:
    words = ("stir the butter and sugar then bake at 350 for 10 minutes and wait " * 150).split()[:2000]
    ings = [("butter", "1 cup butter"), ("sugar", "1 cup sugar")]
    path = _returns_or_raises_bakebot_error(lambda: fitted.predict([" ".join(words)], ings))
    if path is not None:
        assert len(path.steps) == 1  # type: ignore[attr-defined]


def test_an_ingredient_list_of_a_hundred_lines(fitted: Grounder) -> None:
    ings = [(f"thing-{n}", f"1 cup thing number {n}") for n in range(100)]
    texts = ["Combine all the ingredients in a bowl.", "Bake at 350 for 10 minutes."]
    path = _returns_or_raises_bakebot_error(lambda: fitted.predict(texts, ings))
    if path is not None:
        assert len(path.steps) == 2  # type: ignore[attr-defined]


def test_an_empty_sentence_list(fitted: Grounder) -> None:
    path = _returns_or_raises_bakebot_error(lambda: fitted.predict([], [("butter", "1 cup butter")]))
    if path is not None:
        assert path.steps == ()  # type: ignore[attr-defined]


def test_empty_and_punctuation_only_sentences(fitted: Grounder) -> None:
    path = _returns_or_raises_bakebot_error(lambda: fitted.predict(["", "...", "!!"], [("butter", "1 cup butter")]))
    if path is not None:
        assert len(path.steps) == 3  # type: ignore[attr-defined]
        assert not any(a.kind is Kind.POUR for acts in path.steps for a in acts)  # type: ignore[attr-defined]


def test_folds_test_every_recipe_once_and_never_train_on_it() -> None:
    ids = [f"r{i}" for i in range(11)]
    parts = folds(ids, 4, seed=3)
    assert len(parts) == 4
    tested = [r for _, te in parts for r in te]
    assert sorted(tested) == sorted(ids)
    for tr, te in parts:
        assert not set(tr) & set(te)
        assert sorted(tr + te) == sorted(ids)
    assert folds(ids, 4, seed=3) == parts
    assert folds(ids, 4, seed=4) != parts
    with pytest.raises(ModelError, match="at least 2 folds"):
        folds(ids, 1, seed=0)


def test_differences_name_what_a_wrong_sentence_got_wrong() -> None:
    assert differences([pour("a"), mix()], [pour("a")]) == ["mix() missed"]
    assert differences([scrape()], [scrape(), human()]) == ["human() added"]
    assert differences([pour("a"), human()], [mix()]) == ["pour() missed", "mix() added", "human() missed"]
    assert differences([pour("a")], [pour("b")]) == ["pour: ingredients"]
    assert differences([preheat(350), bake(20)], [preheat(350), bake(25)]) == ["numbers"]
    assert differences([pour("a"), pour("b")], [pour("b"), pour("a")]) == ["order"]


def test_end_state_compares_what_the_papers_evaluator_compared() -> None:
    s0 = KitchenState.initial(["a", "b", "c"])
    one = run(s0, [pour("a"), pour("b"), mix()], EXTENDED)
    # the order of the pours and a missed mix are forgiven
    assert end_state(one) == end_state(run(s0, [pour("b"), pour("a")], EXTENDED))
    # what is in the bowl, the pan and the oven is not
    assert end_state(one) != end_state(run(s0, [pour("a")], EXTENDED))
    assert end_state(run(s0, [pour("a"), scrape()], EXTENDED)) != end_state(run(s0, [pour("a")], EXTENDED))
    # any preheated oven is an oven on, whatever its temperature
    assert end_state(run(s0, [preheat(350)], EXTENDED)) == end_state(run(s0, [preheat()], EXTENDED))
    assert end_state(run(s0, [preheat(350)], EXTENDED)) != end_state(s0)


def test_evaluate_counts_sentences_and_recipes_right_by_end_state(
    fitted: Grounder, recipes: list[CorpusRecipe]
) -> None:
    sc = evaluate(fitted, recipes[:6], splitter=None)
    d = sc.as_dict(wrong=False)
    # an exact sentence or recipe leaves the gold state, so end state counts at least as many
    assert sc.sentence_correct <= sc.sentence_correct_end_state <= sc.sentences
    assert sc.recipe_correct_gold_sentences <= sc.recipe_correct_end_state <= sc.recipes
    assert d["sentence_accuracy_end_state"] == round(sc.sentence_correct_end_state / sc.sentences, 4)
    assert d["recipe_accuracy_end_state"] == round(sc.recipe_correct_end_state / sc.recipes, 4)


def test_evaluate_tells_a_search_error_from_a_model_error() -> None:
    from bakebot.corpus import recipe_from_dict

    r = recipe_from_dict({"id": "one", "title": "One", "ingredients": [{"id": "flour", "text": "1 cup flour"}],
                          "sentences": [{"text": "Add the flour.", "actions": ["pour(flour)"]}]})
    # weights under which the gold scores best (0.5 + 3), but a greedy search one step deep
    # keeps only the best first step, human() (1.0), and stops it at 1 - 3
    model = Grounder(beam_width=1, depth=1, max_depth=1)
    model.weights_ = {"human|bias": 1.0, "pour|bias": 0.5, "stop|prev=pour": 3.0, "stop|prev=human": -3.0}
    model.space_ = r.space
    start = KitchenState.initial(["flour"])
    sf = model.sentence_features("Add the flour.", recipe_words(_ings(r)))
    assert model.score(sf, start, [pour("flour")]) == 3.5
    sc = evaluate(model, [r], splitter=None)
    assert (sc.sentence_correct, sc.search_errors) == (0, 1)
    assert sc.wrong[0].search_error and sc.as_dict()["search_errors"] == 1
    # a wider beam reaches the gold
    model.beam_width = 5
    sc = evaluate(model, [r], splitter=None)
    assert (sc.sentence_correct, sc.search_errors) == (1, 0)
    # weights that prefer another sequence to the gold: the model's error, not the search's
    model.weights_["stop|prev=pour"] = -3.0
    sc = evaluate(model, [r], splitter=None)
    assert (sc.sentence_correct, sc.search_errors) == (0, 0) and not sc.wrong[0].search_error
    # a sequence the kitchen does not allow has no score
    with pytest.raises(BakebotError):
        model.score(sf, start, [mix()])


def test_bench_reports_parse_times_and_their_growth(fitted: Grounder, recipes: list[CorpusRecipe]) -> None:
    from bakebot.evaluate.parse_bench import bench

    out = bench(recipes[:3], fitted, repeat=2)
    per = out["parse_ms_per_recipe"]
    assert per["recipes"] == 3
    assert per["p10"] <= per["median"] <= per["p90"] and 0 < per["median"] <= per["max"]
    base = max(len(r.sentences) for r in recipes[:3])
    assert list(out["parse_ms_by_sentences"]) == [str(base * k) for k in (1, 2, 4, 8)]
    assert list(out["parse_ms_by_ingredients"]) == ["5", "10", "20", "40"]
    assert all(v["ms"] > 0 for v in out["parse_ms_by_ingredients"].values())
    assert "training_seconds" not in out  # only when asked for, with the training folders


def test_the_paper_protocol_searches_the_paper_features_as_the_papers_code(monkeypatch: pytest.MonkeyPatch) -> None:
    from types import SimpleNamespace

    from bakebot.evaluate import protocol

    jobs: list[protocol.Job] = []

    def fake_run_jobs(todo: list[protocol.Job], *args: object) -> dict[str, dict[str, float]]:
        jobs.extend(todo)
        return {j.key(): {m: 0.5 for m in protocol.METRICS} for j in todo}

    monkeypatch.setattr(protocol, "run_jobs", fake_run_jobs)
    recipes = [SimpleNamespace(id=f"r{n:02d}") for n in range(20)]
    out = protocol.paper_protocol(recipes, n_splits=2)  # type: ignore[arg-type]
    assert {dict(j.config)["beam_width"] for j in jobs if j.feature_set == "paper"} == {10}
    assert all(j.config == () for j in jobs if j.feature_set == "full")
    assert len(jobs) == 4
    assert out["paper"]["recipe_accuracy_end_state"] == {"mean": 0.5, "std": 0.0}
    assert "config" not in out and "search_errors" not in out["paper"]  # the jobs' results hold none
    # settings go to the full models only; the paper baseline runs as before
    jobs.clear()
    out = protocol.paper_protocol(recipes, n_splits=2, config={"ablate": ("numbers",), "l2": 2.0})  # type: ignore[arg-type]
    assert {j.config for j in jobs if j.feature_set == "full"} == {(("ablate", ("numbers",)), ("l2", 2.0))}
    assert {dict(j.config)["beam_width"] for j in jobs if j.feature_set == "paper"} == {10}
    assert out["config"] == {"ablate": ("numbers",), "l2": 2.0}
    jobs.clear()
    with pytest.raises(ModelError, match="unknown feature group"):
        protocol.paper_protocol(recipes, n_splits=2, config={"ablate": ("spam",)})  # type: ignore[arg-type]
    assert not jobs  # refused before any model is trained
    # where the jobs' results hold them, the wrong sentences and search errors are summed over the splits
    monkeypatch.setattr(protocol, "run_jobs", lambda todo, *args: {
        j.key(): {m: 0.5 for m in protocol.METRICS} | {"wrong": [{}] * (3 + j.split), "search_errors": j.split}
        for j in todo})
    out = protocol.paper_protocol(recipes, n_splits=2)  # type: ignore[arg-type]
    assert (out["full"]["sentences_wrong"], out["full"]["search_errors"]) == (3 + 4, 0 + 1)
    assert protocol.search_errors_text(out).startswith("paper 1 of 7 wrong sentences, full 1 of 7 wrong sentences")


def test_data_curve_grows_nested_training_sets_against_one_test_set(monkeypatch: pytest.MonkeyPatch) -> None:
    import math
    from types import SimpleNamespace

    from bakebot.evaluate import protocol

    assert protocol.doubling_sizes(114) == [5, 10, 20, 40, 80, 114]
    assert protocol.doubling_sizes(40) == [5, 10, 20, 40]
    assert protocol.doubling_sizes(3) == [3]
    jobs: list[protocol.Job] = []

    def fake_run_jobs(todo: list[protocol.Job], *args: object) -> dict[str, dict[str, float]]:
        jobs.extend(todo)  # a score linear in log2 of the training size: 10 points a doubling
        return {j.key(): {m: 0.1 * math.log2(j.size) for m in protocol.METRICS}
                | {"sentences": 7, "sentences_right": j.size} for j in todo}

    monkeypatch.setattr(protocol, "run_jobs", fake_run_jobs)
    train = [SimpleNamespace(id=f"r{n:02d}") for n in range(24)]
    test = [SimpleNamespace(id=f"t{n}") for n in range(3)]
    out = protocol.data_curve(train, test, n_orders=3, seed=1)  # type: ignore[arg-type]
    assert out["sizes"] == [5, 10, 20, 24] and (out["train_recipes"], out["test_recipes"]) == (24, 3)
    # one model per order and size, but all 24 recipes are one training set: trained once
    assert len(jobs) == 3 * 3 + 1 and len({j.key() for j in jobs}) == len(jobs)
    assert all(j.test == ("t0", "t1", "t2") and j.feature_set == "full" for j in jobs)
    for o in range(3):  # each order grows: every smaller training set lies inside the larger ones
        sets = [set(j.train) for j in sorted(jobs, key=lambda j: j.size) if j.split == o]
        assert all(a < b for a, b in zip(sets, sets[1:], strict=False))
    assert len({j.train for j in jobs if j.size == 5}) == 3  # the orders differ
    assert out["full"]["10"]["sentence_accuracy"] == {"mean": round(0.1 * math.log2(10), 4), "std": 0.0}
    assert out["full"]["24"]["sentences_right"] == [24, 24, 24] and out["sentences"] == 7
    assert out["sentence_accuracy_per_doubling"] == pytest.approx(0.1, abs=1e-3)
    jobs.clear()
    assert protocol.data_curve(train, test, n_orders=3, seed=1) == out  # type: ignore[arg-type]
    assert protocol.data_curve(train, test, sizes=[5], n_orders=1)["sentence_accuracy_per_doubling"] is None  # type: ignore[arg-type]
    for bad, message in (
        ({"test": [*test, train[0]]}, "1 recipe.s. in both the training and the test set, e.g. r00"),
        ({"test": []}, "need training and test recipes; got 24 and 0"),
        ({"sizes": [0, 30]}, r"training sizes must lie in 1..24 .the training recipes.; got \[0, 30\]"),
        ({"n_orders": 0}, "at least one order"),
    ):
        with pytest.raises(ModelError, match=message):
            protocol.data_curve(**({"train": train, "test": test} | bad))  # type: ignore[arg-type]


# -- ablation -----------------------------------------------------------------------------


def test_an_ablated_group_gets_no_weight_and_the_rest_still_train(recipes: list[CorpusRecipe]) -> None:
    full = Grounder(random_state=0, rounds=1).fit(recipes[:3])
    ablated = Grounder(random_state=0, rounds=1, ablate=("span", "bigrams")).fit(recipes[:3])
    assert any(in_groups(f, ("span",)) for f in full.weights_)
    assert any(in_groups(f, ("bigrams",)) for f in full.weights_)
    assert ablated.weights_
    assert not any(in_groups(f, ("span", "bigrams")) for f in ablated.weights_)
    # what is left is trained as before: the other groups keep weights
    assert any(in_groups(f, ("mentions",)) for f in ablated.weights_)


def test_the_feature_groups_cover_the_shipped_model_but_the_biases() -> None:
    weights = load_model().weights_
    for group in FEATURE_GROUPS:
        if group == "wordclasses":  # only the ``words`` feature set reads the learned word classes
            assert not any(in_groups(f, (group,)) for f in weights)
            continue
        assert any(in_groups(f, (group,)) for f in weights), group
    rest = {f for f in weights if not in_groups(f, tuple(FEATURE_GROUPS))}
    assert rest and all(f.endswith(("|bias", "|first=True", "|first=False")) for f in rest), sorted(rest)


def test_ablate_is_checked_and_round_trips_through_the_model_file(
    recipes: list[CorpusRecipe], tmp_path: Path
) -> None:
    with pytest.raises(ModelError, match="unknown feature group 'spam'.*the groups are words"):
        Grounder(ablate=("spam",))
    with pytest.raises(ModelError, match="list of feature groups"):
        Grounder(ablate="span")  # type: ignore[arg-type]
    g = Grounder(ablate=("span", "bigrams", "span"))
    assert g.ablate == ("bigrams", "span")
    model = Grounder(random_state=0, rounds=1, ablate=("span",)).fit(recipes[:2])
    model.save(tmp_path / "m.json")
    assert json.loads((tmp_path / "m.json").read_text())["config"]["ablate"] == ["span"]
    assert Grounder.load(tmp_path / "m.json").ablate == ("span",)
