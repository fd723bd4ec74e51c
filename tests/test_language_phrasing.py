"""Phrasing in other languages (ontology/languages.py): a file per language beside the ontology,
checked as the English phrasing is, against the ontology's own actions and parameters."""

from __future__ import annotations

import shutil

import pytest

from rosgpt_local import OntologyError, load_ontology
from rosgpt_local.ontology import GRAMMARS_DIR
from rosgpt_local.ontology.languages import language_phrasing, phrasing_languages

SPANISH = """language: es
actions:
  move:
    verbs: [avanza, muévete]
    words:
      is_forward: {"true": [hacia adelante], "false": [hacia atrás]}
    quantity:
      distance: {say: ["{q}", "unos {q}"]}
  rotate:
    idioms:
      - say: [da media vuelta]
        set: {angle: "180 degrees"}
        then: {move: {is_forward: {"true": [en sentido contrario]}}}
  go_to_goal:
    say: ["ve a {location}", "dirígete a {location}"]
phrasing:
  joiners: [", luego ", " y "]
  repeat: ["{n} veces"]
  outside: [pasa la aspiradora, "friega los platos durante {time}"]
"""


@pytest.fixture
def robot(tmp_path):
    """A copy of the ground robot's ontology with a phrasing/ folder beside it."""
    shutil.copy(GRAMMARS_DIR / "ground_robot.yaml", tmp_path / "ground_robot.yaml")
    (tmp_path / "phrasing").mkdir()
    return tmp_path


def _load(robot, text: str, lang: str = "es"):
    (robot / "phrasing" / f"ground_robot.{lang}.yaml").write_text(text, encoding="utf-8")
    return language_phrasing(load_ontology(robot / "ground_robot.yaml"), lang)


def test_a_language_file_is_read_as_the_english_phrasing_is(robot):
    got = _load(robot, SPANISH)
    assert phrasing_languages(load_ontology(robot / "ground_robot.yaml")) == ["es"]
    move = got["actions"]["move"]
    english = load_ontology(robot / "ground_robot.yaml").action("move").phrasing["quantity"]["distance"]
    assert move["quantity"]["distance"]["typical"] == english["typical"]  # the numbers do not depend on it
    assert move["quantity"]["distance"]["say"] == ["{q}", "unos {q}"]
    assert got["actions"]["go_to_goal"]["say"] == ["ve a {location}", "dirígete a {location}"]
    assert got["phrasing"]["repeat"] == ["{n} veces"] and got["language"] == "es"
    then = got["actions"]["rotate"]["idioms"][0]["then"]["move"]
    assert then == {"is_forward": {True: ["en sentido contrario"]}}  # bool keys, as the English ones


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda t: t.replace("language: es", "language: fr"), "language: 'fr', but the file name says 'es'"),
        (lambda t: t.replace("  go_to_goal:", "  vacuum:"), "actions.vacuum: ground_robot has no such action"),
        (lambda t: t.replace("ve a {location}", "ve a {place}"), "actions.go_to_goal.phrasing.say: every entry must"),
        (
            lambda t: t.replace(
                "    verbs: [avanza", '    say: ["avanza {distance} {is_forward:up}"]\n    verbs: [avanza'
            ),
            r"actions.move.phrasing.say\[0\]",
        ),
        (lambda t: t.replace("{n} veces", "veces"), r"repeat\[0\].*has no \{n\}"),
        (lambda t: t + '  nothing: [hola, "no entres en {place}", "no entres en {n}"]\n', r"nothing\[2\].*only slot"),
        (lambda t: t.replace("durante {time}", "durante {weight}"), r"phrasing.outside\[1\].*unknown slot"),
        (lambda t: t.replace("then: {move:", "then: {dock:"), r"idioms\[0\].then.dock: no such action"),
        (lambda t: t.replace("joiners:", "joinerz:"), "joinerz"),
        (lambda t: t + "  outside: [\n", "not valid YAML"),
    ],
)
def test_a_bad_language_file_is_refused_naming_the_file_and_field(robot, edit, match):
    with pytest.raises(OntologyError, match=match) as e:
        _load(robot, edit(SPANISH))
    assert "ground_robot.es.yaml" in str(e.value)


def test_a_language_without_a_file_or_without_data_is_refused(robot):
    onto = load_ontology(robot / "ground_robot.yaml")
    with pytest.raises(OntologyError, match="no fr phrasing for ground_robot"):
        language_phrasing(onto, "fr")
    with pytest.raises(OntologyError, match="'it': not a language with phrasing files"):
        language_phrasing(onto, "it")


@pytest.mark.parametrize("robot", ["ground_robot", "uav", "robotic_arm"])
@pytest.mark.parametrize("lang", ["es", "fr", "de"])
def test_the_packaged_phrasing_of_every_robot_in_every_language_loads_and_says_every_action(robot, lang):
    onto = load_ontology(robot)
    got = language_phrasing(onto, lang)
    assert sorted(got["actions"]) == sorted(a.name for a in onto.actions if a.phrasing)
    assert set(onto.phrasing) - {"outside_share"} <= set(got["phrasing"])  # every sentence-level key too
