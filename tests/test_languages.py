"""Quantities in Spanish, French and German (rosgpt_local/languages/*.yaml, read by units.py):
what the issue's users say parses to the same SI numbers, English stays exactly as it was, and a
fourth language is a file, not code."""

from __future__ import annotations

import os
import re

import pytest

from rosgpt_local import units
from rosgpt_local.units import DIMENSIONS, LANGUAGES, language, parse_quantity, quantity_regex

ALL = ("en", "es", "fr", "de")


def test_the_three_languages_are_shipped_and_each_says_every_number_to_a_hundred():
    assert set(ALL) <= set(LANGUAGES)
    for name in ALL[1:]:
        lang = language(name)
        assert set(range(101)) <= {int(v) for v in lang.numbers.values() if v == int(v)}, name
        assert all(lang.units[d] for d in DIMENSIONS), name  # a word for every dimension


@pytest.mark.parametrize(
    ("text", "dimension", "value"),
    [
        ("tres metros y medio", "length", 3.5),  # the examples first
        ("trois mètres", "length", 3.0),
        ("zweieinhalb Meter", "length", 2.5),
        ("0,5 metros", "length", 0.5),
        ("90 grados", "angle", 90.0),
        ("45 degrés", "angle", 45.0),
        ("dreißig Grad", "angle", 30.0),
        ("2 metros por segundo", "speed", 2.0),
        ("deux mètres par seconde", "speed", 2.0),
        ("1,5 Meter pro Sekunde", "speed", 1.5),
        ("trois mètres et demi", "length", 3.5),
        ("un demi-mètre", "length", 0.5),
        ("einen halben Meter", "length", 0.5),
        ("treinta y cinco grados", "angle", 35.0),
        ("quatre-vingt-dix degrés", "angle", 90.0),
        ("fünfundzwanzig Sekunden", "time", 25.0),
        ("dos minutos y medio", "time", 150.0),
        ("54 km/h", "speed", 15.0),
        ("36 Stundenkilometer", "speed", 10.0),
        ("20 grados por segundo", "angular_speed", 20.0),
        ("3 kilos de fuerza", "force", 29.41995),
        ("25 Zentimeter", "length", 0.25),
    ],
)
def test_quantities_said_in_each_language(text, dimension, value):
    assert parse_quantity(text, dimension, ALL) == pytest.approx(value)
    assert re.fullmatch(quantity_regex(dimension, ALL), text, re.IGNORECASE)  # the grammar lets it be copied


def test_english_alone_is_the_pattern_the_shipped_grammars_were_built_with():
    """The default (English) pattern has no word of another language and no decimal comma, so
    every compiled ontology, and every model's constrained output, is as before."""
    for d in DIMENSIONS:
        assert quantity_regex(d) == quantity_regex(d, ("en",))
        assert "metros" not in quantity_regex(d) and "[.,]" not in quantity_regex(d)
    with pytest.raises(ValueError, match="not a quantity of length"):
        parse_quantity("0,5 metros", "length")
    assert parse_quantity("2.5 Feet", "length") == pytest.approx(0.762)


def test_a_fourth_language_is_a_file(tmp_path, monkeypatch):
    (tmp_path / "it.yaml").write_text(
        "name: it\ndecimal_comma: true\nand_a_half: [e mezzo]\nnumbers: {tre: 3, due: 2}\n"
        "units: {length: {metri: meters, metro: meter}, angle: {gradi: degrees}}\n",
        encoding="utf-8",
    )
    monkeypatch.setattr(units, "_LANG_DIR", tmp_path)
    language.cache_clear(), units._regex.cache_clear()
    try:
        assert parse_quantity("tre metri e mezzo", "length", ("it",)) == 3.5
        assert parse_quantity("2,25 metri", "length", ("en", "it")) == 2.25
        assert parse_quantity("due gradi", "angle", ("it",)) == 2.0
        with pytest.raises(ValueError, match="not a quantity of time"):
            parse_quantity("tre secondi", "time", ("it",))  # it says no unit of time
    finally:
        language.cache_clear(), units._regex.cache_clear()


def test_a_bad_language_file_or_name_is_refused_by_name(tmp_path, monkeypatch):
    (tmp_path / "xx.yaml").write_text("units: {length: {metri: meterz}}\n", encoding="utf-8")
    monkeypatch.setattr(units, "_LANG_DIR", tmp_path)
    language.cache_clear(), units._regex.cache_clear()
    try:
        with pytest.raises(ValueError, match=r"xx.yaml: 'metri' means 'meterz', not a unit of length"):
            language("xx")
        with pytest.raises(ValueError, match="no language 'zz'"):
            language("zz")
        (tmp_path / "yy.yaml").write_text("units: {length: {metri: meters}}\nreader_only: [metro]\n", encoding="utf-8")
        with pytest.raises(ValueError, match=r"yy.yaml: reader_only 'metro' is none of its unit words"):
            language("yy")
    finally:
        language.cache_clear(), units._regex.cache_clear()


def test_an_ontology_for_a_model_that_reads_four_languages():
    """``with_languages``: the grammar lets the model copy Spanish, French and German quantities
    and place words, the converter reads them, and the wire is ROSGPT's as ever; the ontology
    itself (what the shipped English models decode) is untouched."""
    from pydantic import ValidationError

    from rosgpt_local import OntologyError, load_ontology
    from rosgpt_local.compiler import compile_ontology
    from rosgpt_local.convert import to_wire

    onto = load_ontology("ground_robot")
    many = onto.with_languages(["en", "es", "fr", "de"])
    assert many.world.langs == ALL and onto.world.langs == ("en",)
    steps = [
        {
            "action": "move",
            "direction": "forward",
            "distance": "tres metros y medio",
            "duration": None,
            "speed": "0,5 metros por segundo",
        },
        {"action": "rotate", "direction": "left", "angle": "quatre-vingt-dix degrés", "duration": None, "speed": None},
        {"action": "go_to_goal", "place": "Küche"},
    ]
    compile_ontology(many).validate_decoded(steps)
    wire, _ = to_wire(many, steps)
    assert wire[0]["params"]["distance"] == 3.5 and wire[0]["params"]["linear_speed"] == 0.5
    assert wire[1]["params"]["angle"] == 90 and wire[2]["params"]["location"] == {"type": "str", "value": "kitchen"}
    english = compile_ontology(onto)
    assert "metros" not in english.decode_schema_json() and "cocina" not in english.decode_schema_json()
    with pytest.raises(ValidationError):
        english.validate_decoded(steps)
    assert onto.with_languages(["en"]) is onto
    for bad in (["es"], ["en", "it"]):
        with pytest.raises(OntologyError, match="English among them"):
            onto.with_languages(bad)


def test_a_multilingual_grammar_is_the_same_text_in_every_process():
    """The decode grammar's text keys the compiled Index in the disk cache (outlines_constraint):
    where a set's order (the hash seed's, per process) reached it, no process found the Index of a
    multilingual grammar that another had compiled, and each compiled it anew (~1.5-2 min here)."""
    import subprocess
    import sys

    code = (
        "import hashlib\n"
        "from rosgpt_local.compiler import compile_ontology\n"
        "from rosgpt_local.ontology import load_ontology, packaged_robots\n"
        "for r in packaged_robots():\n"
        "    s = compile_ontology(load_ontology(r).with_languages(['en', 'es', 'fr', 'de'])).decode_schema_json()\n"
        "    print(r, hashlib.sha256(s.encode()).hexdigest())\n"
    )
    out = set()
    for seed in ("1", "2", "3"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
        assert p.returncode == 0, p.stderr[-2000:]
        out.add(p.stdout)
    assert len(out) == 1, out
