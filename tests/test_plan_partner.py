"""The human partner: terminal (with speech to a WAV file), scripted and automatic."""

from __future__ import annotations

import io
import shutil
import struct
import wave
from pathlib import Path

import pytest

from bakebot.errors import ConfigError
from bakebot.plan import AutoPartner, PartnerAnswer, ScriptedPartner, TerminalPartner
from bakebot.plan import partner as partner_module
from bakebot.plan.partner import parse_answer, speak


def test_answers_parse() -> None:
    assert parse_answer("done\n") is PartnerAnswer.DONE
    assert parse_answer("") is PartnerAnswer.DONE
    assert parse_answer(" R ") is PartnerAnswer.RETRY
    assert parse_answer("abort") is PartnerAnswer.ABORT
    assert parse_answer("maybe") is None


def test_terminal_partner_reads_scripted_input() -> None:
    out = io.StringIO()
    partner = TerminalPartner(input=io.StringIO("what?\nretry\ndone\n"), output=out, speech=False)
    assert partner.ask("Please chop the walnuts.") is PartnerAnswer.RETRY
    assert partner.ask("Please chop the walnuts.") is PartnerAnswer.DONE
    text = out.getvalue()
    assert "ROBOT: Please chop the walnuts." in text
    assert "please answer done, retry or abort (got 'what?')" in text


def test_terminal_partner_aborts_when_input_ends() -> None:
    partner = TerminalPartner(input=io.StringIO(""), output=io.StringIO(), speech=False)
    assert partner.ask("Frost the cake.") is PartnerAnswer.ABORT


def test_without_espeak_the_partner_says_so_once(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(partner_module.shutil, "which", lambda name: None)
    out = io.StringIO()
    partner = TerminalPartner(input=io.StringIO("done\ndone\n"), output=out)
    partner.ask("one")
    partner.ask("two")
    assert out.getvalue().count("espeak-ng is not installed") == 1
    assert partner.spoken == []


def test_scripted_and_auto_partners() -> None:
    scripted = ScriptedPartner(["retry", PartnerAnswer.DONE])
    assert scripted.ask("a") is PartnerAnswer.RETRY
    assert scripted.ask("b") is PartnerAnswer.DONE
    assert scripted.requests == ["a", "b"]
    with pytest.raises(ConfigError, match="no answer left"):
        scripted.ask("c")
    with pytest.raises(ConfigError, match="not one of done, retry, abort"):
        ScriptedPartner(["perhaps"])
    auto = AutoPartner()
    assert auto.ask("x") is PartnerAnswer.DONE and auto.requests == ["x"]


def _assert_wav(path: Path) -> None:
    head = path.read_bytes()[:12]
    assert head[:4] == b"RIFF" and head[8:12] == b"WAVE", f"{path} is not a RIFF/WAVE file"
    assert struct.unpack("<I", head[4:8])[0] > 36
    with wave.open(str(path)) as w:
        assert w.getnframes() > 0


@pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed")
def test_espeak_writes_a_wav_file(tmp_path: Path) -> None:
    wav = speak("Please chop the walnuts.", tmp_path / "request.wav")
    assert wav is not None
    _assert_wav(wav)


@pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="espeak-ng is not installed")
def test_terminal_partner_keeps_the_spoken_request(tmp_path: Path) -> None:
    partner = TerminalPartner(input=io.StringIO("done\n"), output=io.StringIO(), audio_dir=tmp_path)
    assert partner.ask("Please frost the cake.") is PartnerAnswer.DONE
    assert partner.spoken == [tmp_path / "request-001.wav"]
    _assert_wav(partner.spoken[0])
