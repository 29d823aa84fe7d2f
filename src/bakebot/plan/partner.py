"""The human partner: the robot asks, the person answers DONE, RETRY or ABORT.

:class:`TerminalPartner` writes the request to a text stream, speaks it with
``espeak-ng`` into a WAV file (played with ``aplay`` or ``paplay`` when one exists) and
reads the answer from an input stream; :class:`ScriptedPartner` answers from a list;
:class:`AutoPartner` always confirms.

Before cooking, the robot may also ask how to read a sentence (a question with numbered
choices, :mod:`bakebot.language.confirm`): every partner's :meth:`answer` gives the line
the person answered, or None when no answer can come. The partner only puts the question
and reads the line; what the line means, and asking again, are the asker's.
"""

from __future__ import annotations

import enum
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Protocol, TextIO

from bakebot.errors import ConfigError


class PartnerAnswer(enum.Enum):
    DONE = "done"
    RETRY = "retry"
    ABORT = "abort"


class Partner(Protocol):
    def ask(self, request: str) -> PartnerAnswer:
        """Ask the person to do ``request``; block until they answer."""
        ...


def spoken_question(question: str, choices: Sequence[str]) -> str:
    """A question and its numbered choices as one text to speak."""
    return " ".join([question, *(f"{n}: {c}." for n, c in enumerate(choices, 1))])


_WORDS = {
    "": PartnerAnswer.DONE,
    "d": PartnerAnswer.DONE,
    "done": PartnerAnswer.DONE,
    "y": PartnerAnswer.DONE,
    "yes": PartnerAnswer.DONE,
    "r": PartnerAnswer.RETRY,
    "retry": PartnerAnswer.RETRY,
    "a": PartnerAnswer.ABORT,
    "abort": PartnerAnswer.ABORT,
    "q": PartnerAnswer.ABORT,
}


def parse_answer(text: str) -> PartnerAnswer | None:
    """``done``/``d``/empty, ``retry``/``r``, ``abort``/``a``; None for anything else."""
    return _WORDS.get(text.strip().lower())


def speak(text: str, wav: Path, espeak: str | None = None) -> Path | None:
    """Synthesise ``text`` into ``wav`` with espeak-ng; None when espeak-ng is absent.

    Always writes a file (``espeak-ng -w FILE TEXT``): there may be no sound card.
    """
    exe = espeak or shutil.which("espeak-ng")
    if exe is None:
        return None
    subprocess.run([exe, "-w", str(wav), text], check=True, capture_output=True, timeout=60)
    return wav


def play(wav: Path) -> bool:
    """Play ``wav`` with aplay or paplay when one is installed; False when none is."""
    for player in ("aplay", "paplay"):
        exe = shutil.which(player)
        if exe is not None:
            result = subprocess.run([exe, str(wav)], capture_output=True, timeout=120)
            return result.returncode == 0
    return False


class TerminalPartner:
    """Prints the request, speaks it, and reads done / retry / abort from ``input``.

    ``speech`` False turns speaking off; ``audio_dir`` keeps the WAV files (a temporary
    folder otherwise). When espeak-ng is absent the partner says so once, in one line.
    """

    def __init__(
        self,
        input: TextIO | None = None,
        output: TextIO | None = None,
        speech: bool = True,
        audio_dir: Path | None = None,
        espeak: str | None = None,
    ) -> None:
        self.input = input if input is not None else sys.stdin
        self.output = output if output is not None else sys.stdout
        self.speech = speech
        self.audio_dir = audio_dir
        self.espeak = espeak
        self.spoken: list[Path] = []
        self._noticed = False
        self._count = 0

    def _say(self, request: str) -> None:
        if not self.speech:
            return
        exe = self.espeak or shutil.which("espeak-ng")
        if exe is None:
            if not self._noticed:
                print("(espeak-ng is not installed: the request is shown as text only)", file=self.output)
                self._noticed = True
            return
        folder = self.audio_dir or Path(tempfile.mkdtemp(prefix="bakebot-speech-"))
        folder.mkdir(parents=True, exist_ok=True)
        self._count += 1
        wav = speak(request, folder / f"request-{self._count:03d}.wav", exe)
        if wav is not None:
            self.spoken.append(wav)
            play(wav)

    def answer(self, question: str, choices: Sequence[str], retry: str | None = None) -> str | None:
        """Print (and speak) the question with its numbered choices; the line typed, None at
        the end of the input. Asked again (``retry``), it says why before the question."""
        if retry is not None:
            print(f"  {retry}", file=self.output)
        print(f"ROBOT: {question}", file=self.output)
        for n, c in enumerate(choices, 1):
            print(f"  {n}. {c}", file=self.output)
        self._say(spoken_question(question, choices) if retry is None else f"{retry}. {question}")
        print(f"  [1-{len(choices)}] > ", end="", file=self.output, flush=True)
        line = self.input.readline()
        if line == "":
            print("", file=self.output)
            return None
        return line.rstrip("\n")

    def ask(self, request: str) -> PartnerAnswer:
        print(f"ROBOT: {request}", file=self.output)
        self._say(request)
        while True:
            print("  [done / retry / abort] > ", end="", file=self.output, flush=True)
            line = self.input.readline()
            if line == "":
                print("", file=self.output)
                return PartnerAnswer.ABORT  # the input ended: nobody is there to help
            answer = parse_answer(line)
            if answer is not None:
                return answer
            print(f"  please answer done, retry or abort (got {line.strip()!r})", file=self.output)


class ScriptedPartner:
    """Answers from a list, in order; records the requests it was given.

    ``replies`` are the lines it answers questions with, in order (None: no answer); when
    they run out it gives no answer. The questions are recorded in ``questions``.
    """

    def __init__(self, answers: Iterable[PartnerAnswer | str] = (), replies: Iterable[str | None] = ()) -> None:
        self.answers: list[PartnerAnswer] = [self._coerce(a) for a in answers]
        self.requests: list[str] = []
        self.replies: list[str | None] = list(replies)
        self.questions: list[str] = []

    def answer(self, question: str, choices: Sequence[str], retry: str | None = None) -> str | None:
        self.questions.append(question)
        return self.replies.pop(0) if self.replies else None

    @staticmethod
    def _coerce(answer: PartnerAnswer | str) -> PartnerAnswer:
        if isinstance(answer, PartnerAnswer):
            return answer
        parsed = parse_answer(answer)
        if parsed is None or answer.strip() == "":
            raise ConfigError(f"scripted answer {answer!r} is not one of done, retry, abort")
        return parsed

    def ask(self, request: str) -> PartnerAnswer:
        self.requests.append(request)
        if not self.answers:
            raise ConfigError(f"the scripted partner has no answer left for: {request}")
        return self.answers.pop(0)


class AutoPartner:
    """Always answers DONE, and yes to every question (the reading the robot would cook); records
    the requests and the questions."""

    def __init__(self) -> None:
        self.requests: list[str] = []
        self.questions: list[str] = []

    def answer(self, question: str, choices: Sequence[str], retry: str | None = None) -> str | None:
        self.questions.append(question)
        return "1"

    def ask(self, request: str) -> PartnerAnswer:
        self.requests.append(request)
        return PartnerAnswer.DONE
