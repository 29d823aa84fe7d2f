"""Random generators as JSON, for checkpoints."""

from __future__ import annotations

import random
from collections.abc import Sequence
from typing import Any


def rng_state(rng: random.Random) -> list[Any]:
    """The state of ``rng`` as a JSON-ready list."""
    version, internal, gauss = rng.getstate()
    return [version, list(internal), gauss]


def set_rng_state(rng: random.Random, state: Sequence[Any]) -> None:
    """Put ``rng`` back into a state from :func:`rng_state`."""
    rng.setstate((state[0], tuple(state[1]), state[2]))
