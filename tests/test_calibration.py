"""Calibrated confidence: the ECE and its bins, the temperature fit, the model file's
calibration, the reliability diagram, and ``bakebot calibrate``."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from bakebot.cli import app
from bakebot.corpus import CorpusRecipe, load_corpus
from bakebot.errors import ModelError
from bakebot.evaluate.calibration import fit_predictions, fold_config, plot_reliability, reliability
from bakebot.evaluate.grounding import evaluate
from bakebot.language import Grounder, data_hash
from bakebot.language.calibration import IDENTITY, Calibration, chosen_p, fit_temperature, nll
from bakebot.language.model import recipe_words, write_calibration

FIXTURES = Path(__file__).parent / "fixtures" / "language" / "bakebot"
GOOD: dict[str, object] = {"format": 1, "config": {}, "space": "extended", "weights": {"x": 1.0}}
runner = CliRunner()


@pytest.fixture(scope="module")
def recipes() -> list[CorpusRecipe]:
    res = load_corpus([FIXTURES], check=True)
    assert not res.errors
    return res.recipes


@pytest.fixture(scope="module")
def fitted(recipes: list[CorpusRecipe]) -> Grounder:
    return Grounder(random_state=0).fit(recipes)


# -- the ECE and the bins -----------------------------------------------------------------


def test_ece_mce_and_brier_of_a_hand_made_set() -> None:
    p = [0.05, 0.15, 0.15, 0.95, 0.95, 0.95, 0.95]
    right = [False, True, False, True, True, True, False]
    rel = reliability(p, right)
    # bins [0, .1): conf .05, acc 0; [.1, .2): conf .15, acc .5; [.9, 1]: conf .95, acc .75
    assert rel.ece == pytest.approx((1 * 0.05 + 2 * 0.35 + 4 * 0.20) / 7)
    assert rel.mce == pytest.approx(0.35)
    assert rel.brier == pytest.approx((0.05**2 + 0.85**2 + 0.15**2 + 3 * 0.05**2 + 0.95**2) / 7)
    assert rel.sentences == 7 and rel.accuracy == pytest.approx(4 / 7)


def test_the_bins_are_ten_of_equal_width_and_count_every_sentence() -> None:
    p = [0.0, 0.1, 0.0999, 0.5, 0.99, 1.0]
    rel = reliability(p, [True] * len(p))
    assert [(b.lo, b.hi) for b in rel.bins] == [(pytest.approx(i / 10), pytest.approx((i + 1) / 10))
                                                for i in range(10)]
    assert [b.count for b in rel.bins] == [2, 1, 0, 0, 0, 1, 0, 0, 0, 2]  # [lo, hi), and 1.0 in the last bin
    assert rel.bins[9].confidence == pytest.approx(0.995)
    assert rel.bins[2].count == 0 and rel.bins[2].accuracy == 0.0
    d = rel.as_dict()
    assert len(d["bins"]) == 10 and sum(b["count"] for b in d["bins"]) == len(p)


def test_a_perfectly_calibrated_set_has_no_error() -> None:
    p = [0.25] * 4 + [0.75] * 4
    right = [True, False, False, False, True, True, True, False]
    assert reliability(p, right).ece == pytest.approx(0.0)


def test_reliability_refuses_bad_input() -> None:
    with pytest.raises(ModelError, match="one p per sentence"):
        reliability([0.5], [True, False])
    with pytest.raises(ModelError, match=r"\[0, 1\]"):
        reliability([1.5], [True])


def test_the_reliability_diagram_is_written_as_a_png(tmp_path: Path) -> None:
    rel = reliability([0.05, 0.5, 0.5, 0.9, 0.95], [False, True, False, True, True])
    path = tmp_path / "deep" / "reliability.png"
    plot_reliability(rel, path, "test")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in path.parent.iterdir()] == ["reliability.png"]  # no temporary file left


# -- the temperature fit ------------------------------------------------------------------


def _synthetic(true_T: float, n: int = 4000, seed: int = 0) -> tuple[list[list[float]], list[bool]]:
    """Sentences of two candidates whose model p is 1 / (1 + exp(-gap)), right as often as
    1 / (1 + exp(-gap / true_T)) says: over-confident for ``true_T`` > 1, under- for < 1."""
    rng = np.random.default_rng(seed)
    gaps = rng.uniform(0.0, 6.0, n)
    right = rng.random(n) < 1.0 / (1.0 + np.exp(-gaps / true_T))
    return [[float(g)] for g in gaps], [bool(r) for r in right]


@pytest.mark.parametrize("true_T", [2.5, 0.5])
def test_the_fit_recovers_the_temperature_of_over_and_under_confident_data(true_T: float) -> None:
    gaps, right = _synthetic(true_T)
    T = fit_temperature(gaps, right)
    assert (T > 1) == (true_T > 1)
    assert abs(T - true_T) < 0.2 * true_T
    assert nll(gaps, right, T) < nll(gaps, right, 1.0)
    before = reliability([chosen_p(g, 1.0) for g in gaps], right).ece
    after = reliability([chosen_p(g, T) for g in gaps], right).ece
    assert after < before and after < 0.03


def test_the_fit_is_deterministic_and_refuses_bad_input() -> None:
    gaps, right = _synthetic(2.0, n=500)
    assert fit_temperature(gaps, right) == fit_temperature(gaps, right)
    with pytest.raises(ModelError, match="no sentences"):
        fit_temperature([], [])
    with pytest.raises(ModelError, match=">= 0"):
        fit_temperature([[-1.0]], [True])
    with pytest.raises(ModelError, match="one list of gaps per sentence"):
        fit_temperature([[1.0]], [True, False])


def test_a_sentence_with_one_candidate_has_p_1_and_a_finite_likelihood() -> None:
    assert chosen_p([], 3.0) == 1.0
    assert math.isfinite(nll([[], [1.0]], [False, True], 1.0))


def test_fit_predictions_reports_the_folds_before_and_after() -> None:
    gaps, right = _synthetic(2.0, n=2000)
    folds = [[{"gaps": g, "right": r} for g, r in zip(gaps[i::4], right[i::4], strict=True)] for i in range(4)]
    f = fit_predictions(folds, "4-fold cross-validation over abc")
    assert f.calibration.method == "temperature" and f.calibration.T > 1
    assert f.calibration.fitted_on == "4-fold cross-validation over abc"
    assert f.calibration.sentences == 2000 and len(f.per_fold) == 4
    assert f.after.ece < f.before.ece
    assert f.calibration.ece_before == pytest.approx(f.before.ece, abs=1e-4)


# -- the calibration in the model ---------------------------------------------------------


def test_temperature_keeps_the_order_and_softens_or_sharpens(fitted: Grounder, recipes: list[CorpusRecipe]) -> None:
    r = recipes[0]
    words = recipe_words((i.id, i.text) for i in r.ingredients)
    sf = fitted.sentence_features(r.sentences[0].text, words)
    raw = fitted.search(sf, r.initial_state(), r.space)
    assert len(raw) > 1
    # the p of the search follows from the score gaps at T = 1
    assert raw[0].p == pytest.approx(chosen_p([raw[0].score - c.score for c in raw[1:]], 1.0))
    for T in (3.0, 0.3):
        cal = Calibration("temperature", T).apply(raw)
        assert [c.actions for c in cal] == [c.actions for c in raw]
        assert sum(c.p for c in cal) == pytest.approx(1.0)
        assert (cal[0].p < raw[0].p) == (T > 1)


def test_a_calibrated_model_predicts_the_same_with_calibrated_p(
    fitted: Grounder, recipes: list[CorpusRecipe], tmp_path: Path
) -> None:
    path = tmp_path / "model.json"
    fitted.save(path, data_hash(recipes))
    cal = Calibration("temperature", 2.0, "4-fold cross-validation over x", 10, 0.2, 0.05)
    write_calibration(path, cal)
    loaded = Grounder.load(path)
    assert loaded.calibration_ == cal
    plain = Grounder.load(path)
    plain.calibration_ = IDENTITY
    for r in recipes:
        texts, ings = [s.text for s in r.sentences], [(i.id, i.text) for i in r.ingredients]
        a, b = loaded.predict(texts, ings), plain.predict(texts, ings)
        assert a.steps == b.steps and a.logp == b.logp
        assert all(pa <= pb + 1e-12 for pa, pb in zip(a.probs, b.probs, strict=True))  # T > 1 softens
    assert evaluate(loaded, recipes).sentence_correct == evaluate(plain, recipes).sentence_correct


def test_save_load_round_trip_keeps_the_calibration(fitted: Grounder, tmp_path: Path) -> None:
    path = tmp_path / "model.json"
    fitted.calibration_ = Calibration("temperature", 1.75, "4-fold cross-validation over y")
    try:
        fitted.save(path)
        assert json.loads(path.read_text())["calibration"] == {"method": "temperature", "T": 1.75,
                                                               "fitted_on": "4-fold cross-validation over y"}
        assert Grounder.load(path).calibration_ == fitted.calibration_
    finally:
        fitted.calibration_ = IDENTITY
    fitted.save(path)
    assert "calibration" not in json.loads(path.read_text())
    assert Grounder.load(path).calibration_ == IDENTITY


def test_refitting_resets_the_calibration(recipes: list[CorpusRecipe]) -> None:
    model = Grounder(random_state=0, rounds=1)
    model.calibration_ = Calibration("temperature", 2.0)
    assert model.fit(recipes[:2]).calibration_ == IDENTITY


def test_an_old_model_file_without_calibration_loads_as_identity(tmp_path: Path) -> None:
    path = tmp_path / "old.json"
    path.write_text(json.dumps(GOOD), encoding="utf-8")
    model = Grounder.load(path)
    assert model.calibration_ == IDENTITY and model.calibration_.identity
    assert model.calibration_.probabilities([1.0, 0.0]) == pytest.approx([1 / (1 + math.exp(-1)),
                                                                          1 / (1 + math.exp(1))])


@pytest.mark.parametrize(
    "bad",
    [
        {"method": "temperature", "T": 0},
        {"method": "temperature", "T": "hot"},
        {"method": "isotonic", "T": 1.0},
        {"method": "temperature", "T": 2.0, "colour": "red"},
        [1, 2],
    ],
)
def test_a_bad_calibration_in_a_model_file_names_the_file(tmp_path: Path, bad: Any) -> None:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({**GOOD, "calibration": bad}), encoding="utf-8")
    with pytest.raises(ModelError, match="bad.json"):
        Grounder.load(path)


def test_write_calibration_changes_only_the_calibration_field(tmp_path: Path) -> None:
    src = Path(__file__).parents[1] / "src" / "bakebot" / "data" / "model.json"
    path = tmp_path / "model.json"
    before = json.loads(src.read_text(encoding="utf-8"))
    write_calibration(src, Calibration("temperature", 1.5, "z"), path)
    after = json.loads(path.read_text(encoding="utf-8"))
    assert after["calibration"]["T"] == 1.5
    assert {k: v for k, v in after.items() if k != "calibration"} == {k: v for k, v in before.items()
                                                                       if k != "calibration"}
    write_calibration(path, IDENTITY)
    assert "calibration" not in json.loads(path.read_text(encoding="utf-8"))


def test_the_fold_models_are_trained_with_the_models_settings() -> None:
    assert fold_config(Grounder()) == {}
    assert fold_config(Grounder(l2=0.5, ablate=("span",), random_state=3)) == {"l2": 0.5, "ablate": ("span",)}


# -- the commands -------------------------------------------------------------------------


def test_calibrate_writes_the_fitted_calibration_into_the_model_file(
    fitted: Grounder, recipes: list[CorpusRecipe], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import bakebot.evaluate.protocol as protocol

    gaps, right = _synthetic(2.0, n=400)
    seen: dict[str, Any] = {}

    def fake(recs: list[CorpusRecipe], k: int, seed: int, **kw: Any) -> list[list[dict[str, Any]]]:
        seen.update(k=k, seed=seed, n=len(recs))
        return [[{"gaps": g, "right": r} for g, r in zip(gaps[i::k], right[i::k], strict=True)] for i in range(k)]

    monkeypatch.setattr(protocol, "out_of_fold", fake)
    path, out = tmp_path / "model.json", tmp_path / "calibrated.json"
    fitted.save(path, data_hash(recipes))
    res = runner.invoke(app, ["calibrate", str(path), "--corpus", str(FIXTURES), "-o", str(out), "--folds", "3",
                              "--out", str(tmp_path / "cv"), "--json"], catch_exceptions=False)
    assert res.exit_code == 0, res.stdout
    assert seen == {"k": 3, "seed": 0, "n": len(recipes)}
    d = json.loads(res.stdout)
    cal = Grounder.load(out).calibration_
    assert abs(cal.T - d["calibration"]["T"]) < 1e-6 and cal.T > 1
    assert cal.fitted_on == f"3-fold cross-validation over {data_hash(recipes)}"
    assert len(d["before"]["bins"]) == 10 and len(d["folds"]) == 3
    assert "calibration" not in json.loads(path.read_text())  # -o leaves MODEL as it was


def test_evaluate_model_reports_the_ece_and_writes_the_diagram(fitted: Grounder, tmp_path: Path) -> None:
    path = tmp_path / "model.json"
    fitted.save(path)
    out = tmp_path / "eval"
    res = runner.invoke(app, ["evaluate", "model", "--corpus", str(FIXTURES), "--model", str(path), "--out", str(out),
                              "--json"], catch_exceptions=False)
    assert res.exit_code == 0
    c = json.loads(res.stdout)["calibration"]
    assert {"ece", "mce", "brier", "bins"} <= set(c) and c["model"] is None
    assert sum(b["count"] for b in c["bins"]) == c["sentences"] > 0
    assert (out / "reliability.png").read_bytes()[:4] == b"\x89PNG"
    res = runner.invoke(app, ["evaluate", "model", "--corpus", str(FIXTURES), "--model", str(path), "--out", str(out)],
                        catch_exceptions=False)
    assert "ECE" in res.stdout and "reliability.png" in res.stdout
