"""ROSGPT's messages, written exactly as ROSGPT's own server wrote them.

ROSGPT's consumers (its HTTP client, its turtlesim and TurtleBot3 parser nodes) read a reply as
an envelope ``{"text": reply, "json": "<JSON text of ONE object>"}``: ``json.loads(msg)``, then
``json.loads(cmd["json"])``, then ``cmd["action"]`` and ``cmd["params"]``. The object is the
command itself for one step, and ROSGPT's sequence form for several:

    >>> rosgpt_object([{"action": "move", "params": {"distance": 1}}])
    {'action': 'move', 'params': {'distance': 1}}
    >>> rosgpt_object([])
    {'action': 'sequence', 'params': []}

Zero steps (a text with no action this robot can do, or a failed translation) is the empty
sequence: every such parser reads it without an error and nothing moves. ``text`` is written
from the returned commands only (``describe``), so a consumer that searches the whole message
for a place name, as ROSGPT's TurtleBot3 parser does, never finds a step we did not return.

The reverse direction (any of these forms back to a command list) is ``plans.as_plan``.
"""

from __future__ import annotations

import json

from .ontology import Ontology
from .plans import SEQUENCE

__all__ = ["SEQUENCE", "rosgpt_object", "rosgpt_json", "envelope", "describe", "not_done", "NOTHING"]

NOTHING = "Nothing to do: no command in the text is an action this robot can perform."


def rosgpt_object(commands: list | None) -> dict:
    """One object for ROSGPT's ``json`` field: the command, or a sequence of them."""
    commands = commands or []
    if len(commands) == 1:
        return commands[0]
    return {"action": SEQUENCE, "params": list(commands)}


def rosgpt_json(commands: list | None) -> str:
    """ROSGPT's ``json`` field: the JSON text of ``rosgpt_object`` (strict JSON)."""
    return json.dumps(rosgpt_object(commands), allow_nan=False)


def envelope(onto: Ontology, commands: list | None, error: str | None = None, dropped=()) -> dict:
    """What ROSGPT's server answered and published: {"text", "json"}. A failed translation
    (``commands`` None) says why in ``text`` and carries the empty sequence; the parts of the
    text that became no step (``Translation.dropped``) follow the commands (``not_done``)."""
    if commands is None:
        text = f"No command: {error or 'the translation failed'}"
    else:
        text = describe(onto, commands)
        if dropped:
            text += "\n" + not_done(onto, dropped)
    return {"text": text, "json": rosgpt_json(commands)}


def not_done(onto: Ontology, dropped) -> str:
    """One line per part of the text that became no step, for a person:

    Not done: vacuum under the bed (no such action)

    A part that names one of the world's places is written by its reason alone ("Not done: a
    part taken back by a correction"): ROSGPT's TurtleBot3 parser searches the whole text for a
    place name, and must never find one that is not a returned step."""
    world, lines = onto.world, []
    words = [w.lower() for w in world.all_place_words()]
    for d in dropped:
        part, reason = d["text"], d["reason"]
        low = f" {part.lower()} "
        if any(f" {w} " in low for w in words):
            lines.append(f"Not done: a part ({reason})")
        else:
            lines.append(f"Not done: {part} ({reason})")
    return "\n".join(lines)


def describe(onto: Ontology, commands: list) -> str:
    """A reply a person can read, one numbered line per command, from the commands alone:

    1. move forward: distance 2 m, speed 0.5 m/s
    2. rotate counterclockwise: angle 90 deg, speed 30 deg/s
    3. go to goal: place kitchen
    """
    if not commands:
        return NOTHING
    return "\n".join(f"{i}. {_step(onto, c)}" for i, c in enumerate(commands, 1))


def _step(onto: Ontology, cmd: dict) -> str:
    try:
        action = onto.action(cmd["action"])
        params = cmd["params"]
    except (KeyError, TypeError):
        return json.dumps(cmd, allow_nan=False)  # not one of this ontology's commands: shown as it is
    head, rest = [action.name.replace("_", " ")], []
    for p in action.wire_params:
        v = params.get(p.name)
        if v is None:
            continue
        word, said = p.describe(v, p.key.replace("_", " "), onto.world)
        head += [word] if word else []
        rest += [said] if said else []
    return " ".join(head) + (": " + ", ".join(rest) if rest else "")
