"""``bakebot run`` and ``bakebot trials`` end to end, on the real plan package."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from bakebot.cli import app
from bakebot.data import demo_recipe

AFGHAN = str(demo_recipe(ext="json"))
runner = CliRunner()


def run(*args: str) -> tuple[int, str]:
    result = runner.invoke(app, list(args))
    return result.exit_code, result.output


def test_run_afghan_without_faults_finishes(tmp_path: Path) -> None:
    code, out = run("run", AFGHAN, "--partner", "auto", "--faults", "none", "--gold", "--out", str(tmp_path))
    assert code == 0, out
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["outcome"] == "done" and report["final_world"]["baked_minutes"] == 15
    assert {"plan", "steps", "faults", "human_requests", "final_world"} <= set(report)
    assert all({"start", "end", "outcome", "tries", "retries"} <= set(s) for s in report["steps"])
    assert (tmp_path / "timeline.png").stat().st_size > 1000
    assert (tmp_path / "checkpoint.json").is_file()
    assert "butter" in out and "done" in out


def test_run_json_and_seeded_determinism(tmp_path: Path) -> None:
    reports = []
    for name in ("a", "b"):
        code, _ = run("run", AFGHAN, "--partner", "auto", "--faults", "paper", "--seed", "5", "--gold",
                      "--json", "--out", str(tmp_path / name))
        assert code in (0, 1)
        reports.append(json.loads((tmp_path / name / "report.json").read_text()))
    assert reports[0] == reports[1]
    log_a = json.loads((tmp_path / "a" / "checkpoint.json").read_text())["log"]
    log_b = json.loads((tmp_path / "b" / "checkpoint.json").read_text())["log"]
    assert log_a == log_b


@pytest.mark.parametrize(
    "args",
    [("run", "no-such-recipe.json", "--partner", "auto"), ("run", AFGHAN, "--faults", "often"),
     ("run", AFGHAN, "--recovery", "pray"), ("run", "--resume", "no-such-run-dir")],
)
def test_bad_input_exits_2(args: tuple[str, ...]) -> None:
    code, _ = run(*args)
    assert code == 2


def test_trials_json_has_the_figures() -> None:
    code, out = run("trials", AFGHAN, "-n", "4", "--faults", "paper", "--recovery", "full", "--json",
                    "--processes", "2")
    assert code == 0, out
    d = json.loads(out)
    assert {"runs", "finished", "mean_minutes", "std_minutes", "minutes_by_primitive", "faults"} <= set(d)
    assert d["runs"] == 4 and 0 <= d["finished"] <= 4


def test_sigterm_leaves_a_resumable_run(tmp_path: Path) -> None:
    cut, whole = tmp_path / "cut", tmp_path / "whole"
    base = [sys.executable, "-c", "import sys; from bakebot.cli import main; main(sys.argv[1:])"]
    args = [AFGHAN, "--partner", "auto", "--faults", "paper", "--recovery", "full", "--seed", "2", "--gold"]
    env = dict(os.environ, COLUMNS="100")
    proc = subprocess.Popen([*base, "run", *args, "--out", str(cut), "--pace", "0.02"], env=env,
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while not (cut / "checkpoint.json").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(0.3)
    # while it runs, the folder is its own: a second run there is refused, naming the folder and the process
    code, out = run("run", AFGHAN, "--partner", "auto", "--gold", "--out", str(cut))
    assert code == 2 and str(cut) in out and f"process {proc.pid}" in out, out
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=30)
    assert proc.returncode == 143, err
    assert "terminated" in err and "--resume" in err
    assert not (cut / "report.json").exists()
    position = json.loads((cut / "checkpoint.json").read_text())["position"]
    assert position >= 1
    resumed = subprocess.run([*base, "run", "--resume", str(cut)], env=env, capture_output=True, text=True,
                             stdin=subprocess.DEVNULL, timeout=60)
    assert resumed.returncode in (0, 1), resumed.stderr
    done = subprocess.run([*base, "run", *args, "--out", str(whole)], env=env, capture_output=True, text=True,
                          stdin=subprocess.DEVNULL, timeout=60)
    assert done.returncode == resumed.returncode
    a = json.loads((cut / "report.json").read_text())
    b = json.loads((whole / "report.json").read_text())
    assert a["final_world"] == b["final_world"] and a["steps"] == b["steps"]


def test_a_held_run_folder_is_refused_and_a_finished_one_needs_force(tmp_path: Path) -> None:
    from bakebot.execute.run import RunOptions, start
    from bakebot.pipeline import action_plan

    folder = tmp_path / "run"
    with start(action_plan(AFGHAN, gold=True), RunOptions(), folder):
        code, out = run("run", AFGHAN, "--partner", "auto", "--gold", "--out", str(folder))
        assert code == 2 and "another bakebot run" in out and f"process {os.getpid()}" in out, out
        code, out = run("run", "--resume", str(folder))
        assert code == 2 and "another bakebot run" in out, out
    code, out = run("run", AFGHAN, "--partner", "auto", "--gold", "--out", str(folder))
    assert code == 0, out
    first = (folder / "report.json").read_text()
    code, out = run("run", AFGHAN, "--partner", "auto", "--gold", "--seed", "1", "--out", str(folder))
    assert code == 2 and "--force" in out and "--resume" in out, out
    assert (folder / "report.json").read_text() == first  # the finished run is left alone
    code, out = run("run", AFGHAN, "--partner", "auto", "--gold", "--seed", "1", "--force", "--out", str(folder))
    assert code == 0, out
    assert json.loads((folder / "report.json").read_text())["seed"] == 1


def test_trials_infers_the_actions_of_a_text_recipe() -> None:
    code, out = run("trials", str(demo_recipe(ext="txt")), "-n", "2", "--faults", "paper", "--recovery", "paper",
                    "--json", "--processes", "1")
    assert code == 0, out
    d = json.loads(out)
    assert d["runs"] == 2 and set(d["stop_reasons"]) <= {"serious-fault", "out-of-tries", "partner-refused"}
    code, out = run("trials", str(demo_recipe(ext="txt")), "-n", "1", "--gold")
    assert code == 2 and "no gold actions" in out


def test_dev_recipes_finish_with_the_scripted_partner(corpus_root: Path, tmp_path: Path) -> None:
    dev = sorted((corpus_root / "bakebot" / "dev").glob("*.json"))
    if not dev:
        pytest.skip(f"no dev recipes under {corpus_root / 'bakebot' / 'dev'}")
    for path in dev[:: max(1, len(dev) // 4)][:4]:
        code, out = run("run", str(path), "--partner", "auto", "--faults", "none", "--gold",
                        "--out", str(tmp_path / path.stem))
        assert code == 0, f"{path.name}: {out[-2000:]}"


def test_dev_recipes_finish_from_the_models_actions(corpus_root: Path, tmp_path: Path) -> None:
    """The main job as a user runs it: actions inferred by the shipped model, not the labels."""
    dev = sorted((corpus_root / "bakebot" / "dev").glob("*.json"))
    if not dev:
        pytest.skip(f"no dev recipes under {corpus_root / 'bakebot' / 'dev'}")
    for path in dev[1 :: max(1, len(dev) // 5)][:5]:
        code, out = run("run", str(path), "--partner", "auto", "--faults", "none", "--json",
                        "--out", str(tmp_path / path.stem))
        assert code == 0, f"{path.name}: {out[-2000:]}"
        assert (tmp_path / path.stem / "report.json").is_file()


def test_the_bundled_text_recipe_cooks_from_the_models_actions(tmp_path: Path) -> None:
    code, out = run("run", str(demo_recipe(ext="txt")), "--partner", "auto", "--out", str(tmp_path))
    assert code == 0, out[-2000:]
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["outcome"] == "done"
    assert [s["kind"] for s in report["steps"]] == [
        "pour", "mix", "pour", "mix", "pour", "pour", "pour", "mix", "scrape", "preheat", "bake"
    ]
