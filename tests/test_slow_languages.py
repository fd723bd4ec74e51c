"""The shipped robot models and their ``language_model`` (``translator:`` in models/*.yaml):
commands in Spanish, French and German are translated by the model trained on them, on the robot
model's weights, and English stays with the robot's own model. Commands written for this test (the
ground robot's first three are rows of its language dev sets too, the others are in no dev set);
the accuracy over the language dev sets is measured by benchmarks/languages.py (REPORT.md)."""

from __future__ import annotations

import pytest

from rosgpt_local.ontology import packaged_robots


def _s(value: str) -> dict:
    return {"type": "str", "value": value}


def _f(value: float) -> dict:
    return {"type": "float", "value": value}


GO = {"action": "go_to_goal", "params": {"location": _s("kitchen")}}
OFFICE = {"action": "go_to_goal", "params": {"location": _s("office")}}
LEFT = {"action": "rotate", "params": {"is_clockwise": False, "angle": 90, "angular_velocity": 30, "unit": "degrees"}}
GROUND = [
    ("Ve a la cocina.", "es", [GO]),
    ("Va dans la cuisine.", "fr", [GO]),  # ml4, the candidate before the data named any place, answered []
    ("Fahr in die Küche.", "de", [GO]),  # the same
    ("Ve a la oficina y luego gira a la izquierda", "es", [OFFICE, LEFT]),
    ("Va au bureau puis tourne à gauche", "fr", [OFFICE, LEFT]),
    ("Fahr ins Büro und dreh dich dann nach links", "de", [OFFICE, LEFT]),
]

_UNITS = {"unit_speed": "m/s", "unit_altitude": "meters", "unit_duration": "seconds"}


def _climb(meters: float) -> dict:
    return {"action": "fly", "params": {"speed": 5, "altitude": meters, "direction": _s("up"), **_UNITS}}


LAND = {"action": "land", "params": {}}
UAV = [
    ("Sube hasta 35 metros, por favor.", "es", [_climb(35)]),
    ("Atterris maintenant.", "fr", [LAND]),
    ("Schwebe zwanzig Sekunden lang.", "de",
     [{"action": "hover", "params": {"duration": _f(20), "unit_duration": "seconds", "unit_altitude": "meters"}}]),
    ("Gira 120 grados en sentido horario.", "es",
     [{"action": "rotate", "params": {"angular_velocity": 30, "angle": 120, "is_clockwise": True, "unit": "degrees"}}]),
    ("Monte à 70 mètres puis atterris.", "fr", [_climb(70), LAND]),
    ("Steig auf 55 Meter und lande dann.", "de", [_climb(55), LAND]),
]


def _joint(name: str, degrees: float, direction: str) -> dict:
    return {"action": "move_joint", "params": {"joint_name": _s(name), "angle": _f(degrees), "direction": _s(direction),
                                               "speed": _f(10), "unit": "degrees", "unit_speed": "degrees/s"}}


RELEASE = {"action": "release_grip", "params": {}}
ARM = [
    ("Abre la pinza ahora.", "es", [RELEASE]),
    ("Tourne la base de 35 degrés dans le sens des aiguilles d'une montre.", "fr", [_joint("base", 35, "clockwise")]),
    ("Greif das Werkstück.", "de", [{"action": "grip_object", "params": {
        "force": _f(5), "duration": _f(2), "unit_force": "newtons", "unit_duration": "seconds"}}]),
    ("Orienta la pinza hacia abajo.", "es", [{"action": "set_orientation", "params": {"orientation": _s("downward")}}]),
    ("Étends le bras de 12 centimètres puis ouvre la pince.", "fr", [{"action": "extend_arm", "params": {
        "extension_length": _f(12), "speed": _f(1), "unit_length": "centimeters", "unit_speed": "cm/s"}}, RELEASE]),
    ("Heb den Ellbogen um 25 Grad an und lass dann los.", "de", [_joint("elbow", 25, "up"), RELEASE]),
]
# The shipped models' misses among these (benchmarks/languages.py measures the rest), kept so that
# the day one is right its test says so (strict xfail); measured on the AMD EPYC, 2 threads.
MISSES = {
    # German number words are the UAV's weakest class (REPORT.md, by tag: words)
    "Schwebe zwanzig Sekunden lang.": "the UAV's language model copies '60 Sekunden' for 'zwanzig Sekunden'",
}
COMMANDS = {"ground_robot": GROUND, "uav": UAV, "robotic_arm": ARM}
CASES = [
    pytest.param(robot, *c, id=f"{robot}: {c[0]}",
                 marks=[pytest.mark.xfail(strict=True, reason=MISSES[c[0]])] if c[0] in MISSES else [])
    for robot, cases in COMMANDS.items() for c in cases
]


@pytest.fixture(scope="module")
def model(real_translator, robot_translators):
    """``model(robot)``: the robot's shipped model, loaded once for the session."""
    return lambda robot: real_translator if robot == "ground_robot" else robot_translators(robot)


@pytest.mark.slow
@pytest.mark.parametrize(("robot", "text", "lang", "want"), CASES)
def test_a_command_in_another_language_is_translated_by_the_language_model(model, robot, text, lang, want):
    tr = model(robot)
    tr.compiled.validate_wire(want)  # the expectation is this robot's wire format
    r = tr.translate(text)
    assert (r.language, r.model) == (lang, tr._reader_name)
    assert r.commands == want, r.raw


@pytest.mark.slow
@pytest.mark.parametrize("robot", sorted(COMMANDS))
def test_every_robot_reads_four_languages_and_english_stays_with_its_own_model(model, robot):
    tr = model(robot)
    assert sorted(COMMANDS) == packaged_robots() and tr._reader_name  # every robot the package ships
    english = {"ground_robot": ("go to the kitchen", GROUND[0][2]), "uav": ("land now", [LAND]),
               "robotic_arm": ("open the gripper", [RELEASE])}[robot]
    r = tr.translate(english[0])
    assert (r.language, r.model, r.commands) == ("en", None, english[1])
    tr.translate(COMMANDS[robot][0][0])
    # on the robot model's weights (the difference of the two adapters, no second copy) wherever they
    # can be shared: a model loaded through transformers (a new checkout's first load, before its
    # lean copy exists) cannot be, and the reader then loads its own copy (Translator.reader)
    assert bool(tr._reader.backend.shares) == tr.backend.fp32.lean
    assert tr.languages == ["en", "de", "es", "fr"]
