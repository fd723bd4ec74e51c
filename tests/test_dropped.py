"""The parts of a text that became no step, and why (rosgpt_local/dropped.py), on the three real
ontologies, and how a person is told (wire.not_done, the CLI)."""

from __future__ import annotations

import pytest

from rosgpt_local import load_ontology
from rosgpt_local.dropped import REASONS, dropped_parts
from rosgpt_local.wire import envelope

GO = lambda place: {"action": "go_to_goal", "place": place}  # noqa: E731
MOVE2 = {"action": "move", "direction": "forward", "distance": "2 meters", "duration": None, "speed": None}
LEFT = {"action": "rotate", "direction": "left", "angle": None, "duration": None, "speed": None}


def parts(text, steps, robot="ground_robot"):
    return [(d.text, d.reason) for d in dropped_parts(load_ontology(robot), text, steps)]


@pytest.mark.parametrize("text,steps,want", [
    ("Go to the bedroom and vacuum under the bed", [GO("bedroom")], [("vacuum under the bed", "no such action")]),
    ("Move forward 2 meters, then go to the garage", [MOVE2], [("go to the garage", "no such place")]),
    ("go to the kitchen, no wait, the office", [GO("office")], [("go to the kitchen", "taken back by a correction")]),
    ("leave the kitchen and go to the office", [GO("office")], [("leave the kitchen", "a place to leave, not a goal")]),
    ("what time is it?", [], [("what time is it", "a question, not a command")]),
    ("go to the kitchen", [], [("go to the kitchen", "not recognised as a command")]),  # the model missed it
    ("turn left, no wait, turn left slowly", [LEFT], [("turn left", "taken back by a correction")]),
])
def test_each_reason(text, steps, want):
    assert parts(text, steps) == want


@pytest.mark.parametrize("text,steps", [
    ("Please turn left three times, thanks", [LEFT] * 3),                # repetition and politeness
    ("um okay so like go home please", [GO("docking station")]),         # fillers, an alias
    ("Move forward, covering a distance of 2 meters, then stop", [MOVE2]),  # one step in two clauses
    ("turn left, then do that again", [LEFT, LEFT]),
])
def test_what_asks_for_nothing_more_is_never_reported(text, steps):
    assert parts(text, steps) == []


def test_other_robots():
    hover = {"action": "hover", "duration": None, "altitude": None}
    assert parts("Hover and take aerial photographs", [hover], "uav") == [("take aerial photographs", "no such action")]
    fly = {"action": "fly", "speed": "40 mph", "altitude": None, "direction": "forward", "distance": "1 mile",
           "duration": None}
    assert parts("Fly forward 1 mile, keeping a speed of 40 mph", [fly], "uav") == []
    ext = {"action": "extend_arm", "length": "20 cm", "speed": None}
    assert parts("Extend the arm by 20 cm, then retract it by 5 cm", [ext], "robotic_arm") == [
        ("retract it by 5 cm", "no such action")]


def test_the_person_is_told_and_no_returned_text_names_a_place_it_did_not_go_to():
    onto = load_ontology()
    cmds = [{"action": "go_to_goal", "params": {"location": {"type": "str", "value": "office"}}}]
    said = envelope(onto, cmds, None, [{"text": "vacuum the floor", "reason": REASONS["action"]},
                                       {"text": "go to the kitchen", "reason": REASONS["corrected"]}])["text"]
    assert said.splitlines() == ["1. go to goal: place office", "Not done: vacuum the floor (no such action)",
                                 "Not done: a part (taken back by a correction)"]
    assert envelope(onto, cmds)["text"] == "1. go to goal: place office"  # nothing dropped: as before
