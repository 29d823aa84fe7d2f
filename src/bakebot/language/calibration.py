"""Calibrated confidence: what the p of a sentence's chosen actions means.

The search gives each candidate sequence of a sentence the softmax of the model's scores
over the candidates it found (:func:`~bakebot.language.search.search_sentence`). Those
probabilities come from a model trained to rank, not to be right as often as it says, so
the p of the chosen sequence is mapped by a :class:`Calibration` fitted afterwards.

The calibrated p is the chosen sequence's probability among the candidates, and what it
is calibrated against is whether that sequence is the gold one (exact match, from the
sentence's gold start state, as the sentence accuracy counts it): of the sentences given
p = 0.8, about 80% should be right.

The map is temperature scaling: one scalar ``T`` divides the scores before the softmax
over the candidates, ``p_i = exp(s_i / T) / sum_j exp(s_j / T)``. It keeps the order of
the candidates (the chosen sequence stays the chosen one) and maps every candidate's
probability, not only the best one's, so the next best readings get calibrated
probabilities too. ``T`` is fitted by :func:`fit_temperature`: maximum likelihood of the
chosen sequences being right or wrong (a Bernoulli likelihood of the chosen p; the gold
need not be among the candidates, so the softmax likelihood of the gold is not
available for every sentence). ``T > 1`` softens an over-confident model, ``T < 1``
sharpens an under-confident one; ``T = 1`` is the identity, which a model file without a
calibration means.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from bakebot.errors import ModelError
from bakebot.language.search import Candidate

if TYPE_CHECKING:
    import numpy as np

METHODS = ("identity", "temperature")
#: the range of temperatures :func:`fit_temperature` searches (log-uniformly)
T_RANGE = (0.02, 50.0)


@dataclass(frozen=True)
class Calibration:
    """A map of the candidates' scores to calibrated probabilities (see the module's doc).

    ``fitted_on`` says on what data it was fitted ("4-fold cross-validation over <data
    hash>"); ``sentences`` how many out-of-fold sentences, ``ece_before`` and
    ``ece_after`` their expected calibration error with ``T = 1`` and with the fitted ``T``.
    """

    method: str = "identity"
    T: float = 1.0
    fitted_on: str | None = None
    sentences: int | None = None
    ece_before: float | None = None
    ece_after: float | None = None

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ModelError(f"unknown calibration method {self.method!r}; expected one of {', '.join(METHODS)}")
        if not (isinstance(self.T, int | float) and math.isfinite(self.T) and self.T > 0):
            raise ModelError(f"calibration T must be a finite number > 0; got {self.T!r}")
        if self.method == "identity" and self.T != 1.0:
            raise ModelError(f"an identity calibration has T = 1; got {self.T}")

    @property
    def identity(self) -> bool:
        return self.method == "identity" or self.T == 1.0

    def probabilities(self, scores: Sequence[float]) -> list[float]:
        """The calibrated softmax of the candidates' ``scores``."""
        if not scores:
            return []
        top = max(scores)
        weights = [math.exp((s - top) / self.T) for s in scores]
        z = sum(weights)
        return [w / z for w in weights]

    def apply(self, candidates: Sequence[Candidate]) -> list[Candidate]:
        """``candidates`` (one sentence's, as the search returns them) with calibrated ``p``."""
        if self.identity:
            return list(candidates)
        ps = self.probabilities([c.score for c in candidates])
        return [replace(c, p=p) for c, p in zip(candidates, ps, strict=True)]

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"method": self.method, "T": round(self.T, 6), "fitted_on": self.fitted_on}
        for k in ("sentences", "ece_before", "ece_after"):
            if getattr(self, k) is not None:
                out[k] = getattr(self, k)
        return out

    @classmethod
    def from_dict(cls, data: Any, where: str = "model file") -> Calibration:
        """A calibration read from a model file (``None``: the identity); ``where`` names the file in errors."""
        if data is None:
            return IDENTITY
        if not isinstance(data, dict):
            raise ModelError(f"{where}: 'calibration' must be an object with 'method' and 'T'; got {data!r}")
        unknown = sorted(set(data) - {"method", "T", "fitted_on", "sentences", "ece_before", "ece_after"})
        if unknown:
            raise ModelError(f"{where}: unknown calibration field(s) {', '.join(unknown)}")
        try:
            return cls(
                method=str(data.get("method", "temperature")),
                T=float(data.get("T", 1.0)),
                fitted_on=None if data.get("fitted_on") is None else str(data["fitted_on"]),
                sentences=None if data.get("sentences") is None else int(data["sentences"]),
                ece_before=None if data.get("ece_before") is None else float(data["ece_before"]),
                ece_after=None if data.get("ece_after") is None else float(data["ece_after"]),
            )
        except (TypeError, ValueError) as e:
            raise ModelError(f"{where}: bad calibration: {e}") from None
        except ModelError as e:
            raise ModelError(f"{where}: bad calibration: {e}") from None


IDENTITY = Calibration()


def chosen_p(gaps: Sequence[float], T: float) -> float:
    """The chosen candidate's probability at temperature ``T``, from ``gaps``: how far each
    other candidate scores below it (``>= 0``)."""
    return 1.0 / (1.0 + sum(math.exp(-g / T) for g in gaps))


def _padded(gaps: Sequence[Sequence[float]]) -> np.ndarray:
    """The gaps as one matrix, a row per sentence, padded with +inf (a candidate of p = 0)."""
    import numpy as np  # numpy and scipy are imported when fitting, not when a model is loaded

    width = max((len(g) for g in gaps), default=0)
    out = np.full((len(gaps), max(width, 1)), np.inf)
    for i, g in enumerate(gaps):
        out[i, : len(g)] = g
    return out


def _chosen_logp(gaps: np.ndarray, T: float) -> tuple[np.ndarray, np.ndarray]:
    """log p and log (1 - p) of each sentence's chosen candidate at temperature ``T`` (rows of
    :func:`_padded`); a sentence with no other candidate has p = 1 at any temperature."""
    import numpy as np

    with np.errstate(divide="ignore"):
        others = np.logaddexp.reduce(-gaps / T, axis=1)  # log sum_j exp(-gap_j / T)
    logp = -np.logaddexp(0.0, others)
    return logp, others + logp


def nll(gaps: Sequence[Sequence[float]], right: Sequence[bool], T: float) -> float:
    """The negative log-likelihood of the chosen candidates being ``right`` (Bernoulli with
    their p at temperature ``T``), per sentence; a wrong sentence whose chosen candidate is
    the only one (p = 1 at any T) adds a fixed, large penalty, not infinity."""
    import numpy as np

    return _nll(_padded(gaps), np.asarray(right, dtype=bool), T)


def _nll(gaps: np.ndarray, right: np.ndarray, T: float) -> float:
    import numpy as np

    logp, log1mp = _chosen_logp(gaps, T)
    return float(-np.where(right, logp, np.maximum(log1mp, -50.0)).mean())


def fit_temperature(gaps: Sequence[Sequence[float]], right: Sequence[bool]) -> float:
    """The temperature that maximises the likelihood of ``right`` (whether each sentence's
    chosen candidate was the gold one) given ``gaps`` (how far each other candidate of the
    sentence scores below the chosen one): a one-dimensional search over log T in
    :data:`T_RANGE`. Deterministic."""
    if len(gaps) != len(right):
        raise ModelError(f"need one list of gaps per sentence; got {len(gaps)} for {len(right)} sentences")
    if not gaps:
        raise ModelError("no sentences to fit the calibration on")
    if any(g < 0 for gs in gaps for g in gs):
        raise ModelError("gaps must be >= 0: how far each candidate scores below the chosen one")
    import numpy as np
    import scipy.optimize

    g, y = _padded(gaps), np.asarray(right, dtype=bool)
    # a grid over log T first (the likelihood need not be unimodal), then the best cell refined
    grid = np.linspace(math.log(T_RANGE[0]), math.log(T_RANGE[1]), 121)
    losses = [_nll(g, y, math.exp(lt)) for lt in grid]
    k = int(np.argmin(losses))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    res = scipy.optimize.minimize_scalar(lambda lt: _nll(g, y, math.exp(lt)), bounds=(lo, hi), method="bounded",
                                         options={"xatol": 1e-6})
    best = float(res.x) if res.fun <= losses[k] else float(grid[k])
    return math.exp(best)


__all__ = ["IDENTITY", "METHODS", "Calibration", "chosen_p", "fit_temperature", "nll"]
