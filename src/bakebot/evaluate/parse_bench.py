"""Timing of the language model: parse time per recipe, training time, and growth.

Each time is the best of ``repeat`` wall-clock runs (``time.perf_counter``), as ``timeit``
advises: on a shared virtual machine the slower runs measure the neighbours, not the code.
Per-recipe times are then summarised by their median and spread over the dev recipes.
They are figures for this machine, printed by ``bakebot bench``, never asserted by tests.

:func:`cold_start` times whole fresh processes instead (``bakebot parse`` of a recipe beside
``python -c pass``, the interpreter's own start), each run's wall time from start to exit
(and its CPU time); there the median counts, since every process pays the imports afresh.
"""

from __future__ import annotations

import resource
import statistics
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from bakebot.corpus import CorpusRecipe, load_corpus
from bakebot.errors import BakebotError
from bakebot.language.model import Grounder

FOODS = (
    "flour sugar butter eggs milk salt baking-soda baking-powder vanilla cocoa oats raisins walnuts pecans honey "
    "cinnamon nutmeg ginger cloves yogurt cream-cheese brown-sugar oil water lemon-juice orange-zest chocolate-chips "
    "coconut almonds cornstarch molasses buttermilk sour-cream dates cranberries apples bananas pumpkin zucchini "
    "carrots cherries"
).split()


def _time(fn: Any, repeat: int) -> list[float]:
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        out.append((time.perf_counter() - t) * 1000)
    return out


def _run(command: list[str]) -> tuple[float, float]:
    """Wall and CPU milliseconds (user and system) of one fresh process ``command``, which must succeed."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    done = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, text=True, timeout=300)
    ms = (time.perf_counter() - t) * 1000
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no message"])[-1]
        raise BakebotError(f"cold start: {' '.join(command)} exited with status {done.returncode}: {last}")
    cpu = (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime) * 1000
    return ms, cpu


def cold_start(recipe: Path, runs: int = 5, model: Path | None = None) -> dict[str, Any]:
    """Median wall time of ``runs`` fresh ``bakebot parse RECIPE`` processes and of ``runs`` of
    ``python -c pass``, taken in turn so that both meet the same load on the machine."""
    if runs < 1:
        raise BakebotError(f"cold start: runs must be at least 1; got {runs}")
    parse = [sys.executable, "-m", "bakebot", "parse", str(recipe)] + (["--model", str(model)] if model else [])
    python = [sys.executable, "-c", "pass"]
    python_runs = []
    parse_runs = []
    for _ in range(runs):
        python_runs.append(_run(python))
        parse_runs.append(_run(parse))
    parse_ms, parse_cpu = zip(*parse_runs, strict=True)
    python_ms, python_cpu = zip(*python_runs, strict=True)
    return {
        "recipe": recipe.name,
        "runs": runs,
        "bakebot_parse_ms": round(statistics.median(parse_ms), 1),
        "python_pass_ms": round(statistics.median(python_ms), 1),
        # CPU time, which a busy machine inflates less than wall time
        "bakebot_parse_cpu_ms": round(statistics.median(parse_cpu), 1),
        "python_pass_cpu_ms": round(statistics.median(python_cpu), 1),
        "bakebot_parse_runs_ms": [round(ms, 1) for ms in parse_ms],
        "python_pass_runs_ms": [round(ms, 1) for ms in python_ms],
    }


def _parse(model: Grounder, sentences: Sequence[str], ingredients: Sequence[tuple[str, str]]) -> None:
    model.predict(list(sentences), list(ingredients), model.space_)


def synthetic(n_ingredients: int) -> tuple[list[str], list[tuple[str, str]]]:
    """A generated recipe with ``n_ingredients`` lines and a fixed set of sentences."""
    ings = [(f, f"1 cup {f.replace('-', ' ')}") for f in (FOODS * (n_ingredients // len(FOODS) + 1))[:n_ingredients]]
    ings = [(f"{i}-{n}" if n else i, t) for n, (i, t) in enumerate(ings)]
    sentences = [
        "Preheat the oven to 350 degrees F and grease a 9x13 inch pan.",
        "In a large bowl, cream the butter and sugar until smooth.",
        "Beat in the eggs one at a time, then stir in the vanilla.",
        "Combine the flour, baking soda and salt; gradually stir into the creamed mixture.",
        "Fold in the remaining ingredients.",
        "Spread the batter evenly in the prepared pan.",
        "Bake for 25 to 30 minutes, until a toothpick comes out clean.",
        "Let cool in the pan for 10 minutes before cutting into squares.",
    ]
    return sentences, ings


def bench(
    recipes: Sequence[CorpusRecipe],
    model: Grounder,
    repeat: int = 3,
    train_dirs: Sequence[Path] | None = None,
) -> dict[str, Any]:
    per_recipe = []
    for r in recipes:
        ings = [(i.id, i.text) for i in r.ingredients]
        sents = [s.text for s in r.sentences]
        per_recipe.append(min(_time(lambda s=sents, i=ings: _parse(model, s, i), repeat)))
    q = statistics.quantiles(per_recipe, n=10) if len(per_recipe) >= 2 else per_recipe * 9
    out: dict[str, Any] = {
        "parse_ms_per_recipe": {
            "recipes": len(per_recipe),
            "median": round(statistics.median(per_recipe), 1),
            "p10": round(q[0], 1),
            "p90": round(q[-1], 1),
            "max": round(max(per_recipe), 1),
        }
    }
    # Growth with sentences: one recipe's sentences repeated 1, 2, 4 and 8 times.
    base = max(recipes, key=lambda r: len(r.sentences))
    ings = [(i.id, i.text) for i in base.ingredients]
    growth_s = {}
    for k in (1, 2, 4, 8):
        sents = [s.text for s in base.sentences] * k
        ms = min(_time(lambda s=sents: _parse(model, s, ings), repeat))
        growth_s[str(len(sents))] = {"ms": round(ms, 1), "ms_per_sentence": round(ms / len(sents), 2)}
    out["parse_ms_by_sentences"] = growth_s
    growth_i = {}
    for n in (5, 10, 20, 40):
        sents, gi = synthetic(n)
        ms = min(_time(lambda s=sents, g=gi: _parse(model, s, g), repeat))
        growth_i[str(n)] = {"ms": round(ms, 1)}
    out["parse_ms_by_ingredients"] = growth_i
    if train_dirs:
        train = [r for r in load_corpus(train_dirs, check=True).recipes if r.labelled]
        t = time.perf_counter()
        Grounder(**model.config()).fit(train)
        out["training_seconds"] = {"recipes": len(train), "seconds": round(time.perf_counter() - t, 1)}
    return out
