"""ROSGPT's consumer protocols, reproduced by us (not ROSGPT's code: it has no licence).

What each of ROSGPT's nodes does with a reply, step by step, so that a test can feed it ours:

- the HTTP client (rosgpt_client.py): POST form field ``text_command``; ``json.loads`` the body;
  print ``text``; ``json.loads(body["json"])``;
- the turtlesim parser (rosgptparser_turtlesim.py), on each /voice_cmd String:
  ``cmd = json.loads(msg.data)``, ``cmd = json.loads(cmd["json"])``, then ``cmd["action"]``:
  go_to_goal reads ``cmd["params"]["location"]["value"]``; move and rotate read their params
  with ``.get`` and ROSGPT's defaults; any other action (its "sequence" included) does nothing;
- the TurtleBot3 Nav2 parser (rosgptparser_tb3_nav.py): searches ``msg.data.lower()`` for each
  place id of its table, in table order, and sends a goal to the first one found;
- a sequence consumer, as ROSGPT's prompt teaches the form: ``{"action": "sequence",
  "params": [step, ...]}`` is its steps in order.

Unlike ROSGPT's nodes, which print and swallow every exception, these let it propagate: a reply
that would have hit their ``except`` fails the test.
"""

from __future__ import annotations

import json

TB3_PLACES = ("kitchen", "living_room", "bedroom")   # the ids of ROSGPT's TurtleBot3 table, in its order


def client(body: bytes) -> tuple[str, dict]:
    reply = json.loads(body.decode("utf-8"))
    return reply["text"], json.loads(reply["json"])


def turtlesim(data: str) -> list[tuple]:
    """The calls ROSGPT's turtlesim parser would make for one /voice_cmd message."""
    cmd = json.loads(data)
    cmd = json.loads(cmd["json"])
    action, calls = cmd["action"], []
    if action == "go_to_goal":
        calls.append(("go_to_goal", cmd["params"]["location"]["value"]))
    elif action == "move":
        p = cmd["params"]
        calls.append(("move", _num(p.get("linear_speed", 0.2)), _num(p.get("distance", 1.0)), p.get("is_forward", True)))
    elif action == "rotate":
        p = cmd["params"]
        calls.append(("rotate", _num(p.get("angular_velocity", 1.0)), _num(p.get("angle", 90.0)),
                      p.get("is_clockwise", True)))
    return calls


def _num(v):
    """The parser computes with each value it reads (distance / speed, the angle in radians): a
    null there is the TypeError its worker thread died of."""
    return v * 1.0


def tb3_goal(data: str, places=TB3_PLACES) -> str | None:
    """The place ROSGPT's TurtleBot3 parser would send Nav2 to, or None."""
    text = data.lower()
    return next((p for p in places if p in text), None)


def steps(cmd: dict) -> list[dict]:
    """A sequence consumer: the one object as the list of steps it stands for."""
    if cmd["action"] == "sequence":
        assert all(isinstance(s, dict) and "action" in s and "params" in s for s in cmd["params"])
        return list(cmd["params"])
    assert "params" in cmd, cmd
    return [cmd]
