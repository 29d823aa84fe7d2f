"""Word classes learned from recipe text: what carries the model past the words it was trained on.

A word the labelled sentences never have ("crimp", "massage", "dredge") still has a
*class*: word vectors are trained (gensim's skip-gram Word2Vec) on the instruction text of
unlabelled and labelled recipes, and the vectors are grouped by k-means into a few hundred
clusters. Words used alike ("crimp" beside "pinch" and "seal", "mayo" beside "mayonnaise")
fall in one cluster, whose id the features (:mod:`bakebot.language.features`) cross with
the action kinds; the model learns each cluster's weights from the words it has seen.

The classes ship as a small data file (``bakebot/data/word_classes.json``: stem -> cluster
id, with the settings that built it); the vectors do not. :func:`word_classes` reads it once,
the first time a sentence is analysed; gensim is needed only to build it
(:func:`build_word_classes`, ``bakebot train-words``), never to read a recipe. Building is
deterministic: the same texts and settings give the same file (one worker thread, a fixed
seed, a hash of words that does not change between processes).
"""

from __future__ import annotations

import functools
import json
import zlib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bakebot.errors import ModelError
from bakebot.files import write_text_atomic
from bakebot.language.text import tokenize

#: the shipped file's name in ``bakebot/data``
DATA_FILE = "word_classes.json"
#: the file format's version
FORMAT = 1
#: the class of a word the file does not know (too rare in the text the vectors were trained on)
UNKNOWN = "oov"


@dataclass(frozen=True)
class WordSettings:
    """How the vectors and the clusters are built."""

    dims: int = 50
    window: int = 5
    min_count: int = 2
    epochs: int = 20
    clusters: int = 150
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("dims", "window", "min_count", "epochs", "clusters"):
            if getattr(self, name) < 1:
                raise ModelError(f"word classes: {name} must be at least 1; got {getattr(self, name)}")


@dataclass(frozen=True)
class WordClasses:
    """Each known stem's cluster id, and how they were built."""

    classes: Mapping[str, int]
    settings: WordSettings = field(default_factory=WordSettings)
    texts: int = 0  # how many texts the vectors were trained on
    tokens: int = 0

    def to_dict(self) -> dict[str, Any]:
        s = self.settings
        return {
            "format": FORMAT,
            "settings": {"dims": s.dims, "window": s.window, "min_count": s.min_count, "epochs": s.epochs,
                         "clusters": s.clusters, "seed": s.seed, "model": "word2vec skip-gram, k-means"},
            "texts": self.texts,
            "tokens": self.tokens,
            "classes": dict(sorted(self.classes.items())),
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=0, sort_keys=False) + "\n"


def stem_sentences(texts: Iterable[str]) -> list[list[str]]:
    """The stems of the words of each text (numbers and signs left out), as the vectors see them."""
    out = []
    for t in texts:
        stems = [tok.stem for tok in tokenize(t) if tok.stem.isalpha()]
        if stems:
            out.append(stems)
    return out


def _stable_hash(word: str) -> int:
    """gensim seeds each word's first vector from a hash of the word: Python's ``hash`` of a
    string changes between processes, this one does not."""
    return zlib.crc32(word.encode("utf-8"))


def build_word_classes(texts: Sequence[str], settings: WordSettings | None = None) -> WordClasses:
    """Train skip-gram word vectors on ``texts`` and cluster them (k-means on the unit vectors,
    so by cosine). Raises :class:`ModelError` when the texts know too few words to cluster."""
    settings = settings or WordSettings()
    import numpy as np
    from gensim.models import Word2Vec  # only here: reading a recipe never imports gensim
    from scipy.cluster.vq import kmeans2

    sentences = stem_sentences(texts)
    vocab = {w for s in sentences for w in s}
    if len(vocab) < settings.clusters:
        raise ModelError(f"word classes: the texts have {len(vocab)} distinct words, fewer than the "
                         f"{settings.clusters} clusters asked for")
    model = Word2Vec(
        sentences, vector_size=settings.dims, window=settings.window, min_count=settings.min_count, sg=1,
        epochs=settings.epochs, seed=settings.seed, workers=1, hashfxn=_stable_hash,
    )
    words = sorted(model.wv.index_to_key)
    if len(words) < settings.clusters:
        raise ModelError(f"word classes: {len(words)} words occur at least {settings.min_count} times, fewer "
                         f"than the {settings.clusters} clusters asked for")
    vectors = np.array([model.wv[w] for w in words], dtype=np.float64)
    vectors /= np.maximum(np.linalg.norm(vectors, axis=1, keepdims=True), 1e-12)
    _, labels = kmeans2(vectors, settings.clusters, iter=30, minit="++", seed=settings.seed)
    # number the clusters by their first word in sorted order, so that an id names its words, not the run
    renumber: dict[int, int] = {}
    for lab in labels:
        renumber.setdefault(int(lab), len(renumber))
    classes = {w: renumber[int(lab)] for w, lab in zip(words, labels, strict=True)}
    return WordClasses(classes, settings, len(sentences), sum(len(s) for s in sentences))


def instruction_texts(dirs: Iterable[str | Path]) -> list[str]:
    """The instruction text of every recipe of the corpus folders ``dirs`` (labelled or not)."""
    from bakebot.corpus import load_corpus

    res = load_corpus(dirs, check=False)
    if res.errors:
        raise ModelError(f"word classes: cannot read {res.errors[0]}")
    return [t for r in res.recipes for t in (r.instructions or tuple(s.text for s in r.sentences))]


def train_word_classes(dirs: Sequence[str | Path], output: str | Path, settings: WordSettings | None = None
                       ) -> WordClasses:
    """Build the word classes of the recipes of ``dirs`` and write them to ``output``."""
    texts = instruction_texts(dirs)
    if not texts:
        raise ModelError(f"word classes: no instruction text in {', '.join(map(str, dirs))}")
    wc = build_word_classes(texts, settings)
    write_text_atomic(output, wc.to_json())
    return wc


def read_word_classes(path: str | Path) -> dict[str, str]:
    """The stem -> class name table of a word-classes file; raises :class:`ModelError` naming the
    file and what is wrong with it."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ModelError(f"{p}: cannot read the word classes: {e}; build them with `make word-classes`") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT or not isinstance(data.get("classes"), dict):
        raise ModelError(f"{p}: not a word-classes file of format {FORMAT} (a 'classes' table of stem -> id)")
    out = {}
    for w, c in data["classes"].items():
        if not isinstance(c, int) or isinstance(c, bool):
            raise ModelError(f"{p}: the class of {w!r} must be an integer; got {c!r}")
        out[w] = str(c)
    return out


@functools.cache
def word_classes() -> Mapping[str, str]:
    """The shipped word classes (stem -> class name), read the first time they are asked for."""
    from bakebot.data import data_path

    return read_word_classes(data_path(DATA_FILE))


def word_class(stem: str) -> str:
    """The class of ``stem``, or :data:`UNKNOWN`."""
    return word_classes().get(stem, UNKNOWN)


__all__ = [
    "DATA_FILE", "UNKNOWN", "WordClasses", "WordSettings", "build_word_classes", "instruction_texts",
    "read_word_classes", "stem_sentences", "train_word_classes", "word_class", "word_classes",
]
