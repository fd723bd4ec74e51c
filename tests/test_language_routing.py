"""A model whose registry entry names a ``language_model`` (Translator.reader): a text that
langid.detect finds in a language only that model reads is translated by it, English and the
model's own languages stay where they are, and a wrong name fails at load.

On the tiny model, both entries on the same weights, in free mode (no grammar to compile for each
language set: ~50 s on the tiny model's new folder), so that the routing, not the answers, is what
is tested; the shipped pair's answers are in tests/test_slow_languages.py."""

from __future__ import annotations

import pytest

from rosgpt_local import ModelError, Translator

TUNED = "translator: {{prompt: short, few_shot: false, segment: false, ground: false{extra}}}\n"


@pytest.fixture
def registry(tmp_path, monkeypatch, tiny_model_dir):
    """``add(name, **translator)``: a registry entry on the tiny model in a models folder of its own."""
    monkeypatch.setenv("ROSGPT_LOCAL_MODELS", str(tmp_path))

    def add(name: str, **translator) -> None:
        extra = "".join(f", {k}: {v}" for k, v in translator.items())
        entry = f"name: {name}\nsource: {{path: {tiny_model_dir}}}\n" + TUNED.format(extra=extra)
        (tmp_path / f"{name}.yaml").write_text(entry, encoding="utf-8")

    return add


def test_a_text_in_a_language_the_model_does_not_read_goes_to_its_language_model(registry):
    registry("tiny-english", language_model="tiny-languages")
    registry("tiny-languages", languages="[en, es, fr, de]")
    t = Translator(model="tiny-english", mode="free")
    assert t.languages == ["en", "es", "fr", "de"]  # what /healthz and the page are told
    english = t.translate("go to the kitchen and turn left")
    assert (english.language, english.model) == ("en", None)
    assert t._reader is None  # nothing loaded for a language nobody used yet
    for text, lang in (("Ve a la cocina y gira a la izquierda", "es"), ("Fahr ins Büro, bitte", "de"),
                       ("Va au bureau, puis tourne à droite", "fr")):
        r = t.translate(text)
        assert (r.language, r.model) == (lang, "tiny-languages"), text
        assert r.text == text and r.mode == "free"
        assert (r.reply()["language"], r.reply()["model"]) == (lang, "tiny-languages")  # what /api/translate says
    reader = t._reader
    assert reader.backend.spec.name == "tiny-languages" and reader.languages == ["en", "es", "fr", "de"]
    assert reader.backend.shares  # on the first model's weights, not a copy of its own
    assert t.translate("Ve al salón").model == "tiny-languages" and t._reader is reader  # built once


def test_a_model_with_no_language_model_looks_for_no_language(tiny_translator):
    r = tiny_translator.translate("Ve a la cocina")
    assert (r.language, r.model) == (None, None)
    assert tiny_translator.languages == ["en"]


def test_a_language_model_that_is_not_in_the_registry_is_refused_at_load(registry):
    registry("tiny-english", language_model="tiny-nowhere")
    with pytest.raises(ModelError, match="language_model 'tiny-nowhere' is no registry model"):
        Translator(model="tiny-english")
