"""The shipped default model and its ``language_model`` (models/smollm2-135m-rosgpt.yaml): commands
in Spanish, French and German are translated by the model trained on them, on the default's
weights, and English stays with the default. Commands written for this test, in no dev set; the
accuracy over the language dev sets is measured by benchmarks/languages.py (REPORT.md)."""

from __future__ import annotations

import pytest

GO = {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}
OFFICE = {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "office"}}}
LEFT = {"action": "rotate", "params": {"is_clockwise": False, "angle": 90, "angular_velocity": 30, "unit": "degrees"}}

COMMANDS = [
    ("Ve a la cocina.", "es", [GO]),
    ("Va dans la cuisine.", "fr", [GO]),  # ml4, the candidate before the data named any place, answered []
    ("Fahr in die Küche.", "de", [GO]),  # the same
    ("Ve a la oficina y luego gira a la izquierda", "es", [OFFICE, LEFT]),
    ("Va au bureau puis tourne à gauche", "fr", [OFFICE, LEFT]),
    ("Fahr ins Büro und dreh dich dann nach links", "de", [OFFICE, LEFT]),
]


@pytest.fixture(scope="module")
def real():
    from rosgpt_local import Translator

    return Translator()


@pytest.mark.slow
@pytest.mark.parametrize(("text", "lang", "want"), COMMANDS, ids=[c[0] for c in COMMANDS])
def test_a_command_in_another_language_is_translated_by_the_language_model(real, text, lang, want):
    r = real.translate(text)
    assert (r.language, r.model) == (lang, real._reader_name)
    assert r.commands == want, r.raw


@pytest.mark.slow
def test_english_stays_with_the_default_model_and_the_reader_shares_its_weights(real):
    r = real.translate("go to the kitchen")
    assert (r.language, r.model, r.commands) == ("en", None, [GO])
    real.translate("Ve a la cocina")
    assert real._reader.backend.shares  # the difference of the two adapters, no second copy
    assert real.languages == ["en", "de", "es", "fr"]
