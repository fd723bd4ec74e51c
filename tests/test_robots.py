"""ROSGPT's other two robots as ontology files: the UAV and the robotic arm (issue 15, in part).

Each compiles, its checked-in schemas are fresh, its examples convert to ROSGPT's own wire forms
(typed values, coordinate tuples, centimeters), the executor checks its commands from the file
alone, and the tiny model's constrained output is always one of its commands.
"""

from __future__ import annotations

import json

import pydantic
import pytest

from rosgpt_local import compile_ontology, load_ontology
from rosgpt_local.compiler import stale_schemas
from rosgpt_local.convert import to_wire
from rosgpt_local.errors import CommandRejected, OntologyError
from rosgpt_local.ontology import GRAMMARS_DIR, ontology_path
from rosgpt_local.sim.executor import validate_command
from rosgpt_local.world import load_world

SHIPPED = sorted(f.stem for f in GRAMMARS_DIR.glob("*.yaml"))
WORLD = load_world()


def test_three_robots_ship():
    assert SHIPPED == ["ground_robot", "robotic_arm", "uav"]


@pytest.mark.parametrize("name", SHIPPED)
def test_each_ontology_compiles_and_its_schemas_are_fresh(name):
    compile_ontology(load_ontology(name))
    assert stale_schemas(ontology_path(name)) == []


def _wire(name, steps):
    return to_wire(load_ontology(name), steps)[0]


def test_uav_wire_forms_are_rosgpts():
    (hover,) = _wire("uav", [{"action": "hover", "duration": "2 minutes", "altitude": "500 feet"}])
    assert hover == {"action": "hover", "params": {"duration": {"type": "float", "value": 120},
                                                   "altitude": {"type": "float", "value": 152.4},
                                                   "unit_duration": "seconds", "unit_altitude": "meters"}}
    (fly,) = _wire("uav", [{"action": "fly", "speed": "36 km/h", "altitude": None, "direction": "climb",
                            "duration": None}])
    assert fly["params"]["speed"] == 10 and fly["params"]["direction"] == {"type": "str", "value": "up"}
    assert "altitude" not in fly["params"] and "duration" not in fly["params"]   # optional: left out
    (nav,) = _wire("uav", [{"action": "navigate_to_point", "coordinates": "(40.712800, -74.0060, 120)"}])
    assert nav["params"]["coordinates"] == {"type": "tuple", "value": "(40.7128, -74.006, 120)"}
    (land,) = _wire("uav", [{"action": "land", "location": None}])
    assert land == {"action": "land", "params": {}}


def _fly(**said):
    step = {"action": "fly", "speed": None, "altitude": None, "direction": None, "distance": None, "duration": None}
    (fly,) = _wire("uav", [{**step, **said}])
    return fly["params"]


def test_a_uav_distance_is_flown_as_a_duration_at_the_speed_and_never_sent():
    """ROSGPT's fly has no distance: the model copies it (decode-only) and the rate rule divides."""
    fly = _fly(direction="forward", distance="1 mile", speed="40 mph")
    assert fly["duration"] == 90 and fly["speed"] == 17.8816 and "distance" not in fly
    assert _fly(distance="500 meters")["duration"] == 100  # no speed said: the default 5 m/s
    both = _fly(distance="500 m", duration="100 s")  # a distance and a time: the speed follows
    assert both["speed"] == 5 and both["duration"] == 100
    assert _fly(distance="3 km", speed="80 km/h", duration="1 minute")["duration"] == 60  # the time said wins
    assert "duration" not in _fly(speed="10 m/s")  # no distance: nothing derived
    with pytest.raises(CommandRejected, match="unknown param"):  # and the wire never takes one
        validate_command(1, {"action": "fly", "params": {"distance": 100}}, WORLD, load_ontology("uav"))
    schema = json.dumps(compile_ontology(load_ontology("uav")).wire_schema())
    assert '"distance"' not in schema


@pytest.mark.parametrize("change,msg", [
    (lambda fly: fly.pop("rate"), "'distance' is decode-only .* but no rate uses it"),
    (lambda fly: fly["rate"].update(target="distance", numerator="duration"), "rate.target: 'distance' is decode-only"),
    (lambda fly: fly["params"][3].update(default=1), "decode-only .* without a default"),
    (lambda fly: fly["rate"].update(denominator="direction"), "'direction' is not a quantity"),
])
def test_a_decode_only_parameter_must_reach_the_wire_through_a_rate(tmp_path, change, msg):
    import yaml

    d = yaml.safe_load((GRAMMARS_DIR / "uav.yaml").read_text())
    fly = next(a for a in d["actions"] if a["name"] == "fly")
    assert fly["params"][3]["name"] == "distance"
    change(fly)
    f = tmp_path / "uav_bad.yaml"
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(OntologyError, match=msg):
        load_ontology(f)


def test_arm_wire_forms_are_rosgpts():
    ext, grip = _wire("robotic_arm", [{"action": "extend_arm", "length": "0.2 meters", "speed": "1 cm/s"},
                                      {"action": "grip_object", "force": "1 kgf", "duration": None}])
    assert ext["params"]["extension_length"] == {"type": "float", "value": 20}   # centimeters on the wire
    assert ext["params"]["speed"] == {"type": "float", "value": 1} and ext["params"]["unit_length"] == "centimeters"
    assert grip["params"]["force"] == {"type": "float", "value": 9.8066} and grip["params"]["duration"]["value"] == 2
    (joint,) = _wire("robotic_arm", [{"action": "move_joint", "joint_name": "waist", "angle": "45 degrees",
                                      "direction": "right", "speed": None}])
    assert joint["params"]["joint_name"] == {"type": "str", "value": "base"}           # a synonym -> its value
    assert joint["params"]["direction"] == {"type": "str", "value": "clockwise"}
    assert _wire("robotic_arm", [{"action": "release_grip"}]) == [{"action": "release_grip", "params": {}}]


def test_the_decode_grammar_refuses_what_is_not_a_command():
    c = compile_ontology(load_ontology("uav"))
    for bad in ([{"action": "navigate_to_point", "coordinates": "(1, 2, 3, 4)"}],
                [{"action": "navigate_to_point", "coordinates": "somewhere"}],
                [{"action": "fly", "speed": None, "altitude": None, "direction": "sideways", "duration": None}],
                [{"action": "takeoff"}]):
        with pytest.raises(pydantic.ValidationError):
            c.validate_decoded(bad)


@pytest.mark.parametrize("name,cmd,msg", [
    ("uav", {"action": "fly", "params": {"direction": {"type": "str", "value": "sideways"}}}, "not allowed; allowed: north"),
    ("uav", {"action": "hover", "params": {"duration": {"type": "int", "value": 3}}}, "must be {'type': 'float'"),
    ("uav", {"action": "navigate_to_point", "params": {"coordinates": {"type": "tuple", "value": "(1)"}}},
     "must be 2 or 3 numbers"),
    ("uav", {"action": "hover", "params": {"duration": {"type": "float", "value": 99999}}}, "above the ontology's maximum"),
    ("robotic_arm", {"action": "move_joint", "params": {"angle": 10}}, "missing param 'joint_name'"),
    ("robotic_arm", {"action": "grip_object", "params": {"force": -1}}, "must be a non-negative number"),
])
def test_the_executor_checks_other_robots_commands_from_their_file(name, cmd, msg):
    with pytest.raises(CommandRejected, match=msg):
        validate_command(1, cmd, WORLD, load_ontology(name))


def test_lenient_takes_rosgpts_typed_and_bare_values_strict_only_the_schema():
    arm = load_ontology("robotic_arm")
    gpt = {"action": "move_joint", "params": {"joint_name": {"type": "str", "value": "elbow"},
                                              "angle": {"type": "float", "value": 45.0},
                                              "direction": {"type": "str", "value": "clockwise"},
                                              "speed": {"type": "float", "value": 0.5},
                                              "unit": "degrees", "unit_speed": "degrees/s"}}
    assert validate_command(1, gpt, WORLD, arm, strict=True)["angle"] == 45.0
    bare = {"action": "move_joint", "params": {"joint_name": "elbow", "angle": 45}}
    p = validate_command(1, bare, WORLD, arm)
    assert p["joint_name"] == "elbow" and p["direction"] == "clockwise" and p["speed"] == 10   # defaults
    with pytest.raises(CommandRejected):
        validate_command(1, bare, WORLD, arm, strict=True)


def test_each_robot_gets_the_model_trained_for_it_and_a_new_one_the_base_model():
    from rosgpt_local.registry import BASE_MODEL, DEFAULT_MODEL, default_model, resolve_model, trained_for

    assert default_model("ground_robot") == DEFAULT_MODEL
    for robot, name in (("uav", "smollm2-135m-rosgpt-uav"), ("robotic_arm", "smollm2-135m-rosgpt-arm")):
        assert default_model(robot) == name and trained_for(name) == robot
        spec = resolve_model(name)
        assert spec.adapter and spec.translator == {"prompt": "short", "few_shot": False, "segment": False,
                                                    "ground": False, "language_model": f"{name}-es-fr-de"}
    assert default_model("survey_drone") == BASE_MODEL   # nothing was trained for it


@pytest.mark.parametrize("name", ["uav", "robotic_arm"])
def test_constrained_output_is_always_one_of_the_robots_commands(tiny_model_dir, name):
    from rosgpt_local import Translator

    tr = Translator(name, str(tiny_model_dir))
    onto = tr.ontology
    for text in ["fly north for 5 seconds", "open the gripper", "go to (1, 2)", "dance", "turn the wrist left"]:
        r = tr.translate(text)
        assert r.valid, (text, r.error)
        tr.compiled.validate_wire(r.commands)
        assert {c["action"] for c in r.commands} <= set(onto.action_names)


def test_the_enum_and_tuple_checks_of_an_ontology_file(tmp_path):
    import yaml

    d = yaml.safe_load((GRAMMARS_DIR / "uav.yaml").read_text())
    fly = next(a for a in d["actions"] if a["name"] == "fly")
    direction = next(p for p in fly["params"] if p["name"] == "direction")
    for change, msg in [({"words": {"up": ["down"]}}, "means both 'down' and 'up'|means both 'up' and 'down'"),
                        ({"default": "sideways"}, "'sideways' is not one of"),
                        ({"wire": "boxed"}, "'boxed' is not allowed; allowed: plain, typed")]:
        bad = json.loads(json.dumps(d))
        p = next(x for x in next(a for a in bad["actions"] if a["name"] == "fly")["params"] if x["name"] == "direction")
        p.update(change)
        f = tmp_path / "uav_bad.yaml"
        f.write_text(yaml.safe_dump(bad))
        with pytest.raises(OntologyError, match=msg):
            load_ontology(f)
    assert direction["default"] == "forward"


SURVEY_DRONE = """
name: survey_drone
description: a survey drone over an orchard
simulator: uav
world: orchard.json
actions:
  - name: fly
    description: fly in a compass direction or up and down
    params:
      - {name: speed, type: quantity, dimension: speed, minimum: 0, maximum: 10, default: 4}
      - {name: altitude, type: quantity, dimension: length, minimum: 0, maximum: 120, optional: true}
      - {name: direction, type: enum, values: [north, south, east, west, up, down], default: north}
      - {name: duration, type: quantity, dimension: time, minimum: 0, maximum: 600, optional: true}
  - name: hover
    description: stay in place
    params:
      - {name: duration, type: quantity, dimension: time, minimum: 0, maximum: 600, default: 5}
  - name: land
    description: land where the drone is
    params: []
examples:
  - text: "Go up to 30 meters"
    steps:
      - {action: fly, speed: null, altitude: "30 meters", direction: up, duration: null}
  - text: "Wait a bit, then land"
    steps:
      - {action: hover, duration: null}
      - {action: land}
"""

ORCHARD = {"name": "orchard", "geo_origin": [44.5, 11.3], "bounds": [-300, -300, 300, 300], "walls": [],
           "obstacles": [{"name": "barn", "polygon": [[40, -20], [80, -20], [80, 20], [40, 20]]}],
           "places": [{"name": "pad", "x": 0, "y": 0, "yaw": 0}], "start": "pad"}


def test_a_fourth_robot_from_its_files_alone(tmp_path, tiny_model_dir):
    """A new robot is an ontology file and a world file: it compiles, the model is constrained to its
    actions, and the simulator its file names flies its commands in its world, barn included."""
    from rosgpt_local import Translator
    from rosgpt_local.sim.simulate import simulate

    (tmp_path / "orchard.json").write_text(json.dumps(ORCHARD))
    (tmp_path / "survey_drone.yaml").write_text(SURVEY_DRONE)
    onto = load_ontology(tmp_path / "survey_drone.yaml")
    assert onto.simulator == "uav" and onto.world.name == "orchard"
    compiled = compile_ontology(onto)
    tr = Translator(onto, str(tiny_model_dir))
    for text in ["fly east for 5 seconds", "land", "wave"]:
        r = tr.translate(text)
        assert r.valid, (text, r.error)
        compiled.validate_wire(r.commands)
        assert {c["action"] for c in r.commands} <= {"fly", "hover", "land"}
    plan = [{"action": "fly", "params": {"speed": 4, "altitude": 15, "direction": "up", "duration": None}},
            {"action": "fly", "params": {"speed": 8, "altitude": None, "direction": "east", "duration": 20}},
            {"action": "land", "params": {}}]
    r = simulate(plan, onto)
    assert r.world == "orchard" and r.steps[0].status == "done"
    assert r.steps[1].status == "blocked" and "no-fly zone" in r.steps[1].message  # the barn at x 40
    assert r.steps[2].status == "skipped"
    plan[1]["params"]["direction"] = "north"
    r = simulate(plan, onto)
    assert r.ok, r.summary()
    assert r.steps[1].end_pose[1] == pytest.approx(8 * 20, abs=2) and r.steps[2].end_altitude == 0


def test_the_simulator_key_is_checked_and_none_runs_nothing(tmp_path):
    """An unknown simulator is an OntologyError naming the field and the choices; ``none`` rejects
    every step by name (a robot with a grammar and no simulation), and nothing moves."""
    from rosgpt_local.sim.simulate import simulate

    (tmp_path / "orchard.json").write_text(json.dumps(ORCHARD))
    bad = tmp_path / "bad.yaml"
    bad.write_text(SURVEY_DRONE.replace("simulator: uav", "simulator: teleporter"))
    with pytest.raises(OntologyError, match="simulator: 'teleporter' is not allowed; allowed: ground_robot, uav, "
                                            "robotic_arm, none"):
        load_ontology(bad)
    quiet = tmp_path / "quiet.yaml"
    quiet.write_text(SURVEY_DRONE.replace("simulator: uav", "simulator: none"))
    r = simulate([{"action": "land", "params": {}}], load_ontology(quiet))
    assert [s.status for s in r.steps] == ["rejected"] and "has no simulator" in r.steps[0].message
    assert not r.ok and r.trajectory == []
