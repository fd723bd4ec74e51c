"""The speech-style copy of a dev row (benchmarks/speech_style.py): what a recogniser writes, and
numbers the package's own reader reads back."""

from __future__ import annotations

import doctest
import json
import re
import sys

import pytest

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))
import speech_style as sp  # noqa: E402


def test_its_examples():
    assert doctest.testmod(sp).failed == 0


@pytest.mark.parametrize("text, said", [
    ("Reverse 6 ft at 1 ft/s.", "reverse six feet at one foot per second"),
    ("Grip with 10N for 2s", "grip with ten newtons for two seconds"),
    ("Move the end effector to x=30, y=10", "move the end effector to x equals thirty y equals ten"),
    ("I'd like you in the kitchen, please!", "i'd like you in the kitchen please"),
    ("Go 1 m, then 2 m.", "go one meter then two meters"),
    ("Fly to (40.7128, -74.006, 30)", "fly to forty point seven one two eight comma minus seventy four point zero "
                                      "zero six comma thirty"),
])
def test_numbers_units_case_and_punctuation_as_said(text, said):
    assert sp.speech_style(text) == said


def test_every_own_dev_row_comes_out_without_digits_capitals_or_punctuation_and_reads_back():
    """On every dev row that carries its text: nothing a recogniser would not write, and each
    number said is one that units.spoken_to_digits (the translator's reader) gives back."""
    from rosgpt_local.units import spoken_to_digits

    texts = [json.loads(x).get("text") for f in sorted((REPO / "benchmarks" / "data").glob("*_dev.jsonl"))
             for x in f.read_text(encoding="utf-8").splitlines()]
    texts = [t for t in texts if t]
    assert len(texts) > 100
    for t in texts:
        s = sp.speech_style(t)
        assert not re.search(r"[0-9A-Z.,;:!?()/°=]", s), (t, s)
        said = [float(n) for n in re.findall(r"\d+(?:\.\d+)?", spoken_to_digits(s))]
        # the compound numbers come back as digits; single words ("two") the grammar reads itself
        written = [float(n.replace(",", "")) for n in re.findall(r"\d[\d,]*(?:\.\d+)?", t)]
        written += [float(n) for n in re.findall(r"\d+(?:\.\d+)?", spoken_to_digits(t))]  # said so already
        assert set(said) <= set(written), (t, s, said)


@pytest.mark.parametrize("lang", ["es", "fr", "de"])
def test_every_language_dev_row_comes_out_as_said_in_its_language(lang):
    """speech_style_in on every dev row of a language (LANGUAGES.md): lowercase, no punctuation
    but a decimal comma between digits, and every whole number up to 100 said with a word of that
    language (units.language) that means it; what stays digits is what a recogniser writes so."""
    from rosgpt_local.units import language

    spec = language(lang)
    texts = [json.loads(x)["text"] for f in sorted((REPO / "benchmarks" / "data").glob(f"*_dev_{lang}.jsonl"))
             for x in f.read_text(encoding="utf-8").splitlines() if x.strip()]
    assert len(texts) >= 200
    worded = 0
    for t in texts:
        s = sp.speech_style_in(t, lang)
        assert s == s.lower() and not re.search(r"[;:!?¡¿()/°=\"«»]|[.,](?!\d)|(?<!\d)[.,]", s), (t, s)
        left = [float(n.replace(",", ".")) for n in re.findall(r"\d+(?:,\d+)?", s)]
        assert all(v != int(v) or v > 100 for v in left), (t, s)
        for n in re.findall(r"(?<![\d,.])\d+(?![\d,.])", t):
            if int(n) <= 100:
                worded += 1
                said = [w for w, v in spec.numbers.items() if v == int(n)]
                assert any(re.search(rf"(?<!\w){re.escape(w)}(?!\w)", s) for w in said), (t, s, n)
    assert worded > 50
    assert sp.speech_style_in("Tourne de 45° à gauche, puis avance de 2 m.", "fr") == (
        "tourne de quarante-cinq degrés à gauche puis avance de deux mètres"
    )
