import re
import shutil

import pytest
import yaml

from rosgpt_local import OntologyError, compile_ontology, load_ontology
from rosgpt_local.compiler import compile_file, stale_schemas
from rosgpt_local.convert import to_wire
from rosgpt_local.ontology import DEFAULT_ONTOLOGY_PATH
from conftest import REPO


def test_checked_in_schemas_are_fresh():
    assert stale_schemas(REPO / "grammars" / "ground_robot.yaml") == [], \
        "run: rosgpt-local compile grammars/ground_robot.yaml"


def test_stale_schema_is_detected(tmp_path):
    for f in ("ground_robot.yaml", "ground_robot.schema.json", "ground_robot.decode.schema.json"):
        shutil.copy(REPO / "grammars" / f, tmp_path / f)
    onto = tmp_path / "ground_robot.yaml"
    assert stale_schemas(onto) == []
    onto.write_text(onto.read_text().replace("maximum: 1000", "maximum: 999"))
    assert [p.name for p in stale_schemas(onto)] == ["ground_robot.schema.json"]
    compile_file(onto)
    assert stale_schemas(onto) == []


def test_places_come_from_the_world():
    c = compile_ontology(load_ontology())
    wire = c.wire_schema()
    text = str(wire)
    for place in ("kitchen", "living room", "bedroom", "bathroom", "dining room", "office", "docking station"):
        assert place in text
    dec = str(c.decode_schema())
    for alias in ("home", "dock", "charging station"):
        assert alias in dec


def _write(tmp_path, data):
    p = tmp_path / "robot.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


def _base():
    return yaml.safe_load(DEFAULT_ONTOLOGY_PATH.read_text())


@pytest.mark.parametrize("mutate,match", [
    (lambda d: d["actions"][0]["params"][1].update(type="float"), r"actions\[0\] \(move\)\.params\[1\] \(distance\)\.type: 'float' is not allowed; allowed: quantity, bool, const, place"),
    (lambda d: d["actions"][0]["params"][1].update(dimension="volume"), r"dimension: 'volume' is not allowed; allowed: length, angle"),
    (lambda d: d["actions"][0]["params"][1].update(default=5000), r"default: 5000.0 is outside \[0.0, 1000.0\]"),
    (lambda d: d["actions"][1].update(name="move"), r"duplicate action name\(s\) \['move'\]"),
    (lambda d: d.update(colour="red"), r"unknown key\(s\) \['colour'\]"),
    (lambda d: d["actions"][0]["params"][0]["words"].update({"true": ["back"]}), r"mean both true and false"),
    (lambda d: d["examples"][0]["steps"][0].update(place="garage"), r"examples\[0\].*does not match the decoding grammar"),
    (lambda d: d.update(world="nowhere.json"), r"world: .*nowhere.json: world file not found"),
    (lambda d: d["actions"][1]["phrasing"]["idioms"][0]["then"].update(fly={"up": {"true": ["x"]}}),
     r"actions\[1\] \(rotate\)\.phrasing\.idioms\[0\]\.then\.fly: no such action; known: \['go_to_goal', 'move', 'rotate'\]"),
    (lambda d: d["actions"][1]["phrasing"]["idioms"][0]["then"]["move"].update(linear_speed={"true": ["x"]}),
     r"then\.move\.linear_speed: not a bool parameter of action 'move'"),
    (lambda d: d["actions"][1]["phrasing"]["idioms"][0].update(next={}), r"idioms\[0\]: unknown key\(s\) \['next'\]; allowed: \['say', 'set', 'then'\]"),
])
def test_malformed_ontology_names_file_field_and_allowed(tmp_path, mutate, match):
    d = _base()
    mutate(d)
    p = _write(tmp_path, d)
    with pytest.raises(OntologyError, match=match) as e:
        compile_ontology(load_ontology(p))   # examples are checked when compiled, the rest at load
    assert str(p) in str(e.value)


@pytest.mark.parametrize("mutate,match", [
    # no coercion: a quoted number, a "yes" for a boolean are mistakes the file should hear about
    (lambda d: d["actions"][0]["params"][1].update(maximum="10"),
     r"params\[1\] \(distance\)\.maximum: expected a number, got '10'$"),
    (lambda d: d["actions"][0]["params"][1].update(optional="yes"), r"\.optional: expected true or false, got 'yes'$"),
    (lambda d: d.update(max_steps=True), r"max_steps: expected an integer, got True$"),
    # each type says its own keys, and a missing type lists the types
    (lambda d: d["actions"][0]["params"][1].update(colour=1),
     r"\(distance\): unknown key\(s\) \['colour'\] for type quantity; allowed: \['default', 'description'"),
    (lambda d: d["actions"][0]["params"][1].pop("type"),
     r"\(distance\)\.type: required; allowed: quantity, bool, const, place, enum, tuple$"),
    (lambda d: d["actions"][0]["params"].append("speed"), r"params\[5\]: expected a mapping, got 'speed'$"),
    (lambda d: d["examples"][0].update(note="x"), r"examples\[0\]: unknown key\(s\) \['note'\]; allowed: \['steps', 'text'\]$"),
    (lambda d: d["actions"][0].update(rate={"target": "duration"}), r"rate\.numerator: required\n.*rate\.denominator: required"),
])
def test_the_file_is_checked_by_its_schema_with_a_path_per_problem(tmp_path, mutate, match):
    """The ontology file's schema (ontology/spec.py, pydantic): strict types, keys per parameter
    type, and every problem on its own line with the field's path, as the file writes it."""
    d = _base()
    mutate(d)
    with pytest.raises(OntologyError) as e:
        load_ontology(_write(tmp_path, d))
    assert re.search(match, str(e.value), re.M), str(e.value)


def test_every_problem_is_listed_not_only_the_first(tmp_path):
    d = _base()
    d["actions"][0]["params"][1].update(maximum="10")
    d["actions"][1]["name"] = "turn left"
    d["simulator"] = "teleporter"
    p = _write(tmp_path, d)
    with pytest.raises(OntologyError) as e:
        load_ontology(p)
    lines = str(e.value).splitlines()
    assert lines[0] == f"{p}: 3 problems:"
    assert lines[1:] == ["  simulator: 'teleporter' is not allowed; allowed: ground_robot, uav, robotic_arm, none",
                         "  actions[0] (move).params[1] (distance).maximum: expected a number, got '10'",
                         "  actions[1] (turn left).name: expected an identifier (letters, digits, _), got 'turn left'"]


def test_the_schema_builds_the_same_records_the_package_reads():
    """A parameter's mapping, read by the model its type names, builds the params class that
    knows its rules (``PARAM_CLASSES``), with the defaults the file leaves out."""
    from rosgpt_local.ontology.spec import OntologySpec
    from rosgpt_local.params import PARAM_CLASSES

    spec = OntologySpec.model_validate(_base())
    for a_spec, action in zip(spec.actions, load_ontology().actions, strict=True):
        assert a_spec.action == action and a_spec.action.phrasing == action.phrasing
        assert [type(p) for p in action.params] == [PARAM_CLASSES[p.type] for p in a_spec.params]
    tup = OntologySpec.model_validate({"name": "x", "actions": [{"name": "a", "params": [
        {"name": "at", "type": "tuple"}]}]}).actions[0].action.param("at")
    assert (tup.size, tup.wire, tup.optional) == ((2, 3), "typed", False)


def test_new_robot_needs_no_code_change(tmp_path):
    d = {
        "name": "lamp_bot", "description": "a lamp robot",
        "actions": [{"name": "dim", "description": "dim the light",
                     "params": [{"name": "seconds", "type": "quantity", "dimension": "time", "default": 1.0},
                                {"name": "on", "type": "bool", "default": True, "words": {"true": ["on"], "false": ["off"]}}]}],
        "examples": [{"text": "lights off for two minutes", "steps": [{"action": "dim", "seconds": "two minutes", "on": "off"}]}],
    }
    onto = load_ontology(_write(tmp_path, d))
    cmds, _ = to_wire(onto, list(onto.examples[0].steps))
    assert cmds == [{"action": "dim", "params": {"seconds": 120, "on": False}}]


def test_conversion_defaults_units_aliases_and_rate():
    onto = load_ontology()
    steps = [
        {"action": "move", "direction": "back", "distance": "2.4 meters", "duration": "2 seconds", "speed": None},
        {"action": "rotate", "direction": "left", "angle": None, "duration": None, "speed": None},
        {"action": "move", "direction": "forward", "distance": "15 meters", "duration": None, "speed": "20 km per hour"},
        {"action": "go_to_goal", "place": "charging station"},
    ]
    cmds, warnings = to_wire(onto, steps)
    assert cmds[0] == {"action": "move", "params": {"is_forward": False, "distance": 2.4, "duration": 2,
                                                      "linear_speed": 1.2, "unit": "meter"}}
    assert cmds[1] == {"action": "rotate", "params": {"is_clockwise": False, "angle": 90, "angular_velocity": 30, "unit": "degrees"}}
    assert cmds[2]["params"]["linear_speed"] == pytest.approx(5.5556)
    assert cmds[3] == {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "docking station"}}}
    assert warnings == []


def test_out_of_range_values_are_clamped_with_a_warning():
    onto = load_ontology()
    cmds, warnings = to_wire(onto, [{"action": "move", "direction": None, "distance": "9 km", "duration": None, "speed": None}])
    assert cmds[0]["params"]["distance"] == 1000
    assert "distance 9000 is outside the ontology range [0.0, 1000.0]; clamped to 1000" in warnings[0]


def test_an_ontology_in_another_world_without_a_copied_file(tmp_path):
    """`--world` / `--place-ids` (serve, translate, run, the ROS translator): the ontology's own
    file is not copied; the grammar follows the world, and its examples must name its places."""
    import json

    from rosgpt_local import OntologyError, load_ontology
    from rosgpt_local.compiler import compile_ontology
    from rosgpt_local.world import DEFAULT_WORLD_PATH

    onto = load_ontology()
    ids = onto.with_world(None, place_ids=True)
    assert ids.world.place_values == "id" and onto.world.place_values == "name"   # a copy
    assert "living_room" in json.dumps(compile_ontology(ids).wire_schema())
    assert "living_room" not in json.dumps(compile_ontology(onto).wire_schema())
    assert onto.with_world(None) is onto
    house = json.loads(DEFAULT_WORLD_PATH.read_text())
    house["places"].append({"name": "garage", "x": 2.0, "y": 1.5})
    (tmp_path / "bigger.json").write_text(json.dumps(house))
    bigger = onto.with_world(tmp_path / "bigger.json")
    assert "garage" in bigger.world.place_names and "garage" in json.dumps(compile_ontology(bigger).wire_schema())
    with pytest.raises(OntologyError, match=r"names the place 'office', which the world 'uav_field' .* does not have"):
        onto.with_world("uav_field")


def test_the_translator_and_service_take_the_world(tiny_translator):
    from rosgpt_local import Translator

    tr = Translator(backend=tiny_translator.backend, place_ids=True)
    r = tr.translate("go to the living room")
    assert r.valid and all(c["params"]["location"]["value"] in {p.id for p in tr.ontology.world.places}
                           for c in r.commands if c["action"] == "go_to_goal")
