"""Shared fixtures. Tests that need the corpora skip with a reason when they are absent."""

from __future__ import annotations

from pathlib import Path

import pytest

from bakebot.corpus import default_corpus


@pytest.fixture(scope="session")
def corpus_root() -> Path:
    root = default_corpus()
    if root is None:
        pytest.skip("the corpora are absent: set BAKEBOT_CORPUS or put them at ../shared/corpus")
    return root


@pytest.fixture(scope="session")
def shared_root(corpus_root: Path) -> Path:
    return corpus_root.parent


@pytest.fixture(scope="session")
def html_dir(shared_root: Path) -> Path:
    d = shared_root / "html"
    if not d.is_dir():
        pytest.skip(f"the saved recipe pages are absent: no folder {d}")
    return d
