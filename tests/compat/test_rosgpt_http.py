"""ROSGPT's own consumers' protocols against our live server on the real default model: one step,
a sequence and zero steps, through POST /rosgpt, and the envelope our ROS node publishes (the
same dict), through ROSGPT's turtlesim and TurtleBot3 parsers. The ROS graph half is in
tests/ros/test_ros1_integration.py."""

from __future__ import annotations

import json

import pytest
import requests

from tests.compat import rosgpt_protocol as rosgpt
from tests.conftest import REPO
from tests.server.live import LiveServer

pytestmark = pytest.mark.slow

KITCHEN = {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}


@pytest.fixture
def server(real_server):
    return real_server


def ask(server, text: str) -> tuple[bytes, dict]:
    r = requests.post(server.url + "/rosgpt", data={"text_command": text})   # the client's request shape
    assert r.status_code == 200, r.text
    return r.content, r.json()


def voice_msg(reply: dict) -> str:
    """What ROSGPT's server published on /voice_cmd for this reply (and our node does)."""
    return json.dumps({"text": reply["text"], "json": reply["json"]})


def test_one_step_is_the_command_itself(server):
    body, reply = ask(server, "Go to the kitchen")
    text, cmd = rosgpt.client(body)
    assert cmd == KITCHEN and reply["commands"] == [KITCHEN]
    assert text == "1. go to goal: place kitchen"
    assert rosgpt.turtlesim(voice_msg(reply)) == [("go_to_goal", "kitchen")]
    assert rosgpt.tb3_goal(voice_msg(reply)) == "kitchen"


def test_several_steps_are_rosgpt_sequence(server):
    body, reply = ask(server, "Turn left and move 5 meters")
    text, cmd = rosgpt.client(body)
    assert cmd["action"] == "sequence" and rosgpt.steps(cmd) == reply["commands"]
    assert [s["action"] for s in rosgpt.steps(cmd)] == ["rotate", "move"]
    assert rosgpt.steps(cmd)[1]["params"]["distance"] == 5
    assert len(text.splitlines()) == 2
    # ROSGPT's turtlesim parser knows no "sequence": it reads it without an error and does nothing
    assert rosgpt.turtlesim(voice_msg(reply)) == []
    # no place in the reply, so its TurtleBot3 parser sends no goal (the old raw text could name one)
    assert rosgpt.tb3_goal(voice_msg(reply)) is None


def test_a_part_the_robot_cannot_do_is_said_not_done(server):
    body, reply = ask(server, "Go to the kitchen and take a photo")
    text, cmd = rosgpt.client(body)
    assert cmd == KITCHEN and reply["dropped"] == [{"text": "take a photo", "reason": "no such action"}]
    assert text == "1. go to goal: place kitchen\nNot done: take a photo (no such action)"
    assert rosgpt.tb3_goal(voice_msg(reply)) == "kitchen"
    r = requests.post(server.url + "/api/translate", json={"text": "Go to the kitchen and take a photo"})
    assert r.json()["dropped"] == reply["dropped"]


@pytest.mark.parametrize("text", ["make me a pizza", "sing a song"])
def test_zero_steps_is_the_empty_sequence_and_moves_nothing(server, text):
    body, reply = ask(server, text)
    said, cmd = rosgpt.client(body)
    assert reply["valid"] and reply["commands"] == []
    assert cmd == {"action": "sequence", "params": []} and rosgpt.steps(cmd) == []
    assert rosgpt.turtlesim(voice_msg(reply)) == [] and rosgpt.tb3_goal(voice_msg(reply)) is None
    assert said.startswith("Nothing to do")


def test_place_ids_for_the_turtlebot3_parser(tmp_path):
    """A world that says place_values "id" puts ROSGPT's ids (living_room) on the wire; the model
    and its grammar are unchanged."""
    from rosgpt_local.server import ServerConfig, create_app
    from rosgpt_local.world import DEFAULT_WORLD_PATH

    world = json.loads(DEFAULT_WORLD_PATH.read_text())
    world["place_values"] = "id"
    (tmp_path / "house.json").write_text(json.dumps(world))
    onto = (REPO / "grammars" / "ground_robot.yaml").read_text().replace("world: default", "world: house.json", 1)
    (tmp_path / "robot.yaml").write_text(onto)
    s = LiveServer(create_app(ServerConfig(ontology=str(tmp_path / "robot.yaml"), threads=2))).start()
    try:
        body, reply = ask(s, "go to the living room")
    finally:
        s.stop()
    _, cmd = rosgpt.client(body)
    assert cmd == {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "living_room"}}}
    assert rosgpt.tb3_goal(voice_msg(reply)) == "living_room"
    assert rosgpt.turtlesim(voice_msg(reply)) == [("go_to_goal", "living_room")]


@pytest.mark.parametrize("text,want", [
    ("reverse for 3 seconds", ("move", 1.5, False)),          # 0.5 m/s (the default) for 3 s
    ("turn right for 2 seconds", ("rotate", 60, True)),        # 30 deg/s (the default) for 2 s
])
def test_time_based_steps_move_rosgpts_turtlesim_parser_with_wire_rosgpt(text, want):
    """A time-based step is sent as distance/angle null + duration, which ROSGPT's turtlesim parser
    cannot compute with (a TypeError in its thread: the turtle never moves); ``wire="rosgpt"``
    writes the amount it comes to."""
    from rosgpt_local.server import ServerConfig, create_app

    s = LiveServer(create_app(ServerConfig(threads=2, wire="rosgpt"))).start()
    try:
        body, reply = ask(s, text)
    finally:
        s.stop()
    [(action, speed, amount, flag)] = rosgpt.turtlesim(voice_msg(reply))
    assert (action, round(amount, 4), flag) == want and speed > 0
    assert "null" not in reply["json"]


def test_the_full_wire_form_is_what_rosgpts_turtlesim_parser_cannot_read(server):
    body, reply = ask(server, "reverse for 3 seconds")
    assert json.loads(reply["json"])["params"]["distance"] is None
    with pytest.raises(TypeError):
        rosgpt.turtlesim(voice_msg(reply))
