"""ROSGPT's message forms (wire.py out, plans.as_plan back in) and place ids (world.py)."""

from __future__ import annotations

import dataclasses
import json

import pytest

from rosgpt_local import load_ontology, load_world
from rosgpt_local.compiler import compile_ontology
from rosgpt_local.convert import to_wire
from rosgpt_local.errors import PlanError, WorldError
from rosgpt_local.sim.executor import execute_plan
from rosgpt_local.plans import as_plan
from rosgpt_local.wire import NOTHING, describe, envelope, rosgpt_object
from rosgpt_local.world import DEFAULT_WORLD_PATH

ONTO = load_ontology()
MOVE = {"action": "move", "params": {"is_forward": True, "distance": 2, "linear_speed": 0.5, "unit": "meter"}}
LEFT = {"action": "rotate", "params": {"is_clockwise": False, "angle": 90, "angular_velocity": 30, "unit": "degrees"}}
KITCHEN = {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}


def test_one_object_as_rosgpt_wrote_it():
    assert rosgpt_object([MOVE]) == MOVE
    assert rosgpt_object([MOVE, LEFT]) == {"action": "sequence", "params": [MOVE, LEFT]}
    assert rosgpt_object([]) == rosgpt_object(None) == {"action": "sequence", "params": []}


def test_text_is_written_from_the_commands_only():
    text = describe(ONTO, [MOVE, LEFT, KITCHEN])
    assert text.splitlines() == ["1. move forward: distance 2 m, speed 0.5 m/s",
                                 "2. rotate counterclockwise: angle 90 deg, speed 30 deg/s",
                                 "3. go to goal: place kitchen"]
    assert describe(ONTO, []) == NOTHING
    # a failed translation says why, and its json is the empty sequence: nothing can move
    env = envelope(ONTO, None, "the model wrote prose")
    assert env["text"] == "No command: the model wrote prose"
    assert json.loads(env["json"]) == {"action": "sequence", "params": []}
    # a command from elsewhere (not this ontology's) is shown as it is, not dropped
    assert describe(ONTO, [{"action": "fly"}]) == '1. {"action": "fly"}'


@pytest.mark.parametrize("commands", [[], [KITCHEN], [MOVE, LEFT, KITCHEN]])
def test_every_form_reads_back_to_the_same_list(commands):
    env = envelope(ONTO, commands)
    wire = json.dumps(env)
    assert as_plan(json.loads(wire)) == commands                      # the envelope, json as text
    assert as_plan({"text": "", "json": json.loads(env["json"])}) == commands   # json as a value
    assert as_plan(rosgpt_object(commands)) == commands              # the one object
    assert as_plan(commands) == commands and as_plan({"commands": commands}) == commands


@pytest.mark.parametrize("value,msg", [
    ({"text": "x", "json": ""}, "the envelope's 'json' is empty"),
    ({"text": "x", "json": "{not json"}, "the envelope's 'json' is not JSON"),
    ({"text": "x", "json": "[" * 100000 + "]" * 100000}, "nested too deeply"),
    ({"action": "sequence", "params": {"x": 1}}, "a sequence's 'params' must be a list of commands, got dict"),
    ({"action": "sequence", "params": [{"action": "sequence", "params": []}]}, "a sequence inside a sequence"),
    ({"text": "x", "json": '{"action": "move", "params": {"distance": NaN}}'}, r"non-finite number \(nan\)"),
    (5, "got int"),
    ({"text": "x", "json": "7"}, "got int"),
])
def test_bad_forms_are_refused_naming_what_is_wrong(value, msg):
    with pytest.raises(PlanError, match=msg):
        as_plan(value, "/voice_cmd")


def _world(tmp_path, **changes):
    data = json.loads(DEFAULT_WORLD_PATH.read_text())
    for k, v in changes.items():
        if k.startswith("place_"):
            data[k] = v
        else:
            data["places"][1][k] = v   # the living room
    p = tmp_path / "house.json"
    p.write_text(json.dumps(data))
    return load_world(p)


def test_place_ids_on_the_wire_without_changing_the_grammar(tmp_path):
    world = _world(tmp_path, place_values="id")
    onto = dataclasses.replace(ONTO, world=world)
    steps = [{"action": "go_to_goal", "place": "lounge"}, {"action": "go_to_goal", "place": "docking station"}]
    commands, _ = to_wire(onto, steps)
    assert [c["params"]["location"]["value"] for c in commands] == ["living_room", "docking_station"]
    # the grammar still offers the words people say; the wire schema holds the ids
    decode, wire = compile_ontology(onto).decode_schema_json(), json.dumps(compile_ontology(onto).wire_schema())
    assert "living room" in decode and "living_room" not in decode and "living_room" in wire
    # ROSGPT's TurtleBot3 parser matches place ids in the whole message
    assert "living_room" in json.dumps(envelope(onto, commands[:1])).lower()
    assert "1. go to goal: place living room" == describe(onto, commands[:1])
    report = execute_plan(commands[:1], world)
    assert report.ok, report.to_dict()
    # the default stays the name, as before
    assert to_wire(ONTO, steps[:1])[0][0]["params"]["location"]["value"] == "living room"


@pytest.mark.parametrize("changes,msg", [
    ({"place_values": "slug"}, "place_values: expected one of ['name', 'id'], got 'slug'"),
    ({"id": "living room"}, "places[1].id: expected letters, digits and underscores"),
    ({"id": "dock"}, "places[1].id 'dock' is another place's name, id or alias"),
])
def test_bad_place_ids_are_refused_by_name(tmp_path, changes, msg):
    with pytest.raises(WorldError, match=msg.replace("[", r"\[").replace("]", r"\]")):
        _world(tmp_path, **changes)


def test_an_explicit_id_is_used(tmp_path):
    world = _world(tmp_path, place_values="id", id="lounge_1")
    assert world.wire_value(world.resolve("living room")) == "lounge_1"
    assert world.resolve("lounge_1").name == "living room"


def test_the_rosgpt_form_writes_what_a_time_based_step_comes_to_and_no_null():
    from rosgpt_local import load_ontology
    from rosgpt_local.wire import in_form, rosgpt_form

    onto = load_ontology()
    rotate = {"action": "rotate", "params": {"is_clockwise": True, "angle": None, "duration": 2,
                                             "angular_velocity": 45, "unit": "degrees"}}
    move = {"action": "move", "params": {"is_forward": True, "distance": 2, "duration": None,
                                         "linear_speed": 0.5, "unit": "meter"}}
    kitchen = {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}
    got = rosgpt_form(onto, [rotate, move, kitchen])
    assert got == [{"action": "rotate", "params": {"is_clockwise": True, "angle": 90, "angular_velocity": 45,
                                                   "unit": "degrees"}},
                   {"action": "move", "params": {"is_forward": True, "distance": 2, "linear_speed": 0.5,
                                                 "unit": "meter"}},
                   kitchen]
    assert rotate["params"]["angle"] is None                      # the input is not changed
    assert in_form(onto, [move], "full") == [move] and in_form(onto, None, "rosgpt") is None
    with pytest.raises(ValueError, match="unknown wire form 'ros'"):
        in_form(onto, [move], "ros")


def test_the_rosgpt_form_leaves_a_foreign_command_as_it_is():
    from rosgpt_local import load_ontology
    from rosgpt_local.wire import rosgpt_form

    odd = [{"action": "dance", "params": {"style": None}}, {"no": "action"}]
    assert rosgpt_form(load_ontology(), odd) == odd
