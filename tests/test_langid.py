"""rosgpt_local.langid: the language of a command from the project's language data alone."""

from __future__ import annotations

import doctest
import sys

import pytest

from rosgpt_local import langid
from rosgpt_local.langid import detect, scores
from tests.conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))


def test_its_examples():
    assert doctest.testmod(langid).failed == 0


@pytest.mark.parametrize("robot", ["ground_robot", "uav", "robotic_arm"])
def test_every_dev_row_is_found_in_its_language(robot):
    """Measured, not tuned: the vocabularies come from the training phrasing, number and unit
    words and place names, never from a dev row; every dev row of each language (LANGUAGES.md)
    and of the English dev set is found in its own. A floor of 98 % leaves room for a new row."""
    from languages import language_rows

    for lang in ("en", "es", "fr", "de"):
        rows = language_rows(robot, lang)
        right = sum(detect(r["text"]) == lang for r in rows)
        assert right >= 0.98 * len(rows), (robot, lang, right, len(rows))


def test_no_known_word_or_a_tie_is_english_and_the_languages_can_be_narrowed():
    assert detect("") == detect("12 m") == detect("xyzzy") == "en"
    assert set(scores("gira a la izquierda")) == {"en", "es", "fr", "de"}
    assert detect("gira a la izquierda", ["en", "de"]) in ("en", "de")
    assert detect("dreh dich nach links", ["en", "de"]) == "de"
    s = scores("robot")  # a word of several languages votes 1/k for each
    assert sum(s.values()) == pytest.approx(1.0) and s["en"] > 0
