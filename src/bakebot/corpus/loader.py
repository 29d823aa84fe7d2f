"""Corpus files (ANNOTATION.md format, and the 2012 corpus of the paper).

:func:`load_recipe` reads one file into a :class:`CorpusRecipe` and checks its shape and
action syntax; :func:`validate` simulates its gold actions from the initial kitchen.
Both raise :class:`CorpusError` naming the file, the sentence and the broken rule.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bakebot.errors import ActionSyntaxError, CorpusError, PreconditionError
from bakebot.kitchen import EXTENDED, LEGACY_2012, PAPER_2012, Action, ActionSpace, Kind, KitchenState, apply
from bakebot.kitchen.actions import LEGACY_KINDS, parse_action

BAKEBOT = "bakebot"
BAKEBOT_2012 = "bakebot-2012"

#: kinds the paper scored as "do nothing" in the 2012 corpus
UNSCORED_2012 = LEGACY_KINDS | {Kind.GREASE}


@dataclass(frozen=True, slots=True)
class Ingredient:
    """One line of the ingredient list and the id of its bowl."""

    id: str
    text: str


@dataclass(frozen=True, slots=True)
class Sentence:
    """One instruction sentence and, when labelled, its gold actions."""

    text: str
    actions: tuple[Action, ...] | None = None


@dataclass(frozen=True, slots=True)
class CorpusRecipe:
    """A recipe of a corpus. ``language`` says which action language labels it."""

    id: str
    title: str
    ingredients: tuple[Ingredient, ...]
    instructions: tuple[str, ...]
    sentences: tuple[Sentence, ...]
    language: str = BAKEBOT
    category: str = ""
    path: str = ""
    source: dict[str, Any] = field(default_factory=dict, compare=False, hash=False)

    @property
    def ingredient_ids(self) -> tuple[str, ...]:
        return tuple(i.id for i in self.ingredients)

    @property
    def labelled(self) -> bool:
        return bool(self.sentences) and all(s.actions is not None for s in self.sentences)

    @property
    def annotation_space(self) -> ActionSpace:
        """The space the file's own labels live in."""
        return LEGACY_2012 if self.language == BAKEBOT_2012 else EXTENDED

    @property
    def space(self) -> ActionSpace:
        """The space a model predicts in for this corpus."""
        return PAPER_2012 if self.language == BAKEBOT_2012 else EXTENDED

    def initial_state(self) -> KitchenState:
        return KitchenState.initial(self.ingredient_ids)

    def gold(self, index: int) -> tuple[Action, ...]:
        """The gold actions of sentence ``index`` as scored (2012: without the skipped kinds)."""
        acts = self.sentences[index].actions or ()
        if self.language == BAKEBOT_2012:
            return tuple(a for a in acts if a.kind not in UNSCORED_2012)
        return acts

    def gold_sequence(self) -> list[tuple[Action, ...]]:
        return [self.gold(i) for i in range(len(self.sentences))]

    def gold_states(self) -> list[KitchenState]:
        """The state before each sentence, and after the last, following the scored gold."""
        return [state for state, _ in self.start_states(strict=True)]

    def start_states(self, strict: bool = True) -> list[tuple[KitchenState, bool]]:
        """The state before each sentence, and after the last, with whether that sentence's gold applies.

        ``strict`` raises :class:`PreconditionError` at the first broken rule. Otherwise a
        defective label (the 2012 corpus pours an ingredient it does not list) makes only its
        sentence unreachable: the actions that apply still do, and the recipe goes on.
        """
        state = self.initial_state()
        out = []
        for acts in self.gold_sequence():
            ok, nxt = True, state
            for a in acts:
                try:
                    nxt = apply(nxt, a, self.space)
                except PreconditionError:
                    if strict:
                        raise
                    ok = False
            out.append((state, ok))
            state = nxt
        out.append((state, True))
        return out

    @property
    def text(self) -> str:
        """The instructions as one text (the 2012 corpus: its sentences joined)."""
        if self.instructions:
            return "\n".join(self.instructions)
        return " ".join(s.text for s in self.sentences)


def load_recipe(path: str | Path) -> CorpusRecipe:
    """Read one corpus file; raises :class:`CorpusError` for bad JSON, shape or syntax."""
    p = Path(path)
    name = str(p)
    try:
        raw = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise CorpusError(name, f"cannot read the file: {e}") from None
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as e:
        raise CorpusError(name, f"bad JSON at line {e.lineno} column {e.colno}: {e.msg}") from None
    except RecursionError:
        raise CorpusError(name, "bad JSON: nested too deeply to read") from None
    return recipe_from_dict(data, name)


def recipe_from_dict(data: Any, name: str = "<data>") -> CorpusRecipe:
    if not isinstance(data, dict):
        raise CorpusError(name, f"expected a JSON object, got {type(data).__name__}")
    language = BAKEBOT_2012 if "published_text" in data else BAKEBOT
    rid = data.get("id") or Path(name).stem
    title = data.get("title")
    if not isinstance(title, str) or not title.strip():
        raise CorpusError(name, "expected a non-empty string 'title'")
    ingredients = _ingredients(data.get("ingredients"), name)
    instructions = data.get("instructions", [])
    if not isinstance(instructions, list) or not all(isinstance(s, str) for s in instructions):
        raise CorpusError(name, "expected 'instructions' to be a list of strings")
    sentences = _sentences(data.get("sentences", []), name, language)
    if not sentences and not instructions:
        raise CorpusError(name, "expected 'instructions' or 'sentences'; the recipe has neither")
    source = data.get("source") if isinstance(data.get("source"), dict) else {}
    return CorpusRecipe(
        id=str(rid),
        title=title.strip(),
        ingredients=ingredients,
        instructions=tuple(instructions),
        sentences=sentences,
        language=language,
        category=str(data.get("category", "")),
        path=name,
        source=source or {},
    )


_ID_RE = re.compile(r"^[a-z0-9]+(?:-[a-z0-9]+)*$")


def _ingredients(value: Any, name: str) -> tuple[Ingredient, ...]:
    if isinstance(value, str):
        # Some unlabelled files hold the ingredient list as one text of lines, as a page gave it.
        value = [line.strip() for line in value.splitlines() if line.strip()]
    if not isinstance(value, list) or not value:
        raise CorpusError(name, "expected 'ingredients' to be a non-empty list (or a text of lines)")
    out: list[Ingredient] = []
    seen: set[str] = set()
    for n, item in enumerate(value, 1):
        if isinstance(item, str):
            # Unlabelled files list plain lines; their ids come from the recipe reader.
            iid = provisional_id(item, seen)
            out.append(Ingredient(iid, item))
            seen.add(iid)
            continue
        if not isinstance(item, dict) or not isinstance(item.get("id"), str) or not isinstance(
            item.get("text"), str
        ):
            raise CorpusError(name, f"ingredient {n}: expected {{'id': ..., 'text': ...}}, got {item!r}")
        iid = item["id"]
        if not _ID_RE.match(iid):
            raise CorpusError(name, f"ingredient {n}: id {iid!r} is not lower-case words joined by hyphens")
        if iid in seen:
            raise CorpusError(name, f"ingredient {n}: id {iid!r} is used twice; ids must be unique")
        seen.add(iid)
        out.append(Ingredient(iid, item["text"]))
    return tuple(out)


def provisional_id(text: str, taken: set[str]) -> str:
    """A unique id from the words of a line (used only where a file gives none)."""
    words = re.findall(r"[a-z]+", text.lower())
    base = "-".join(words[-2:]) if words else "ingredient"
    iid, n = base, 2
    while iid in taken:
        iid, n = f"{base}-{n}", n + 1
    return iid


def _sentences(value: Any, name: str, language: str) -> tuple[Sentence, ...]:
    if not isinstance(value, list):
        raise CorpusError(name, "expected 'sentences' to be a list")
    out: list[Sentence] = []
    for n, item in enumerate(value, 1):
        if not isinstance(item, dict) or not isinstance(item.get("text"), str):
            raise CorpusError(name, f"expected {{'text': ..., 'actions': [...]}}, got {item!r}", n)
        text = item["text"]
        acts = item.get("actions")
        if acts is None:
            out.append(Sentence(text))
            continue
        if not isinstance(acts, list):
            raise CorpusError(name, "expected 'actions' to be a list of strings", n, text)
        try:
            parsed = tuple(parse_action(a, language) for a in acts)
        except ActionSyntaxError as e:
            raise CorpusError(name, str(e), n, text) from None
        out.append(Sentence(text, parsed))
    return tuple(out)


def validate(recipe: CorpusRecipe) -> None:
    """Simulate the gold actions from the initial state; raise at the first broken rule."""
    state = recipe.initial_state()
    space = recipe.annotation_space
    for n, sentence in enumerate(recipe.sentences, 1):
        for a in sentence.actions or ():
            try:
                state = apply(state, a, space)
            except PreconditionError as e:
                raise CorpusError(recipe.path, str(e), n, sentence.text) from None


def corpus_files(paths: Iterable[str | Path]) -> Iterator[Path]:
    """The ``*.json`` files of ``paths``; folders are searched recursively, in sorted order."""
    for path in paths:
        p = Path(path)
        if p.is_dir():
            yield from sorted(q for q in p.rglob("*.json") if q.is_file())
        elif p.exists():
            yield p
        else:
            raise CorpusError(str(p), "no such file or folder")


@dataclass
class LoadResult:
    recipes: list[CorpusRecipe]
    errors: list[CorpusError]


def load_corpus(paths: Iterable[str | Path], check: bool = True, labelled_only: bool = False) -> LoadResult:
    """Load every file; a bad file is reported in ``errors`` and never stops the others."""
    result = LoadResult([], [])
    for f in corpus_files(paths):
        try:
            r = load_recipe(f)
            if check:
                validate(r)
        except CorpusError as e:
            result.errors.append(e)
            continue
        if labelled_only and not r.labelled:
            continue
        result.recipes.append(r)
    return result


def default_corpus() -> Path | None:
    """``../shared/corpus`` beside the project (or ``$BAKEBOT_CORPUS``) when it exists."""
    import os

    env = os.environ.get("BAKEBOT_CORPUS")
    candidates = [Path(env)] if env else []
    here = Path(__file__).resolve()
    candidates += [parent.parent / "shared" / "corpus" for parent in here.parents]
    candidates.append(Path.cwd().parent / "shared" / "corpus")
    for c in candidates:
        if c.is_dir():
            return c
    return None
