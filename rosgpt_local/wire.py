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

**Two forms of a command** (``WIRE_FORMS``; ``--wire`` on ``translate``, ``run``, ``serve`` and the
ROS translator). ``full`` (the default) is the ontology's wire schema: every parameter, ``null``
where the text gave none, so "reverse for 3 seconds" is ``distance: null, duration: 3``.
``rosgpt`` is what ROSGPT's own parsers read: they take each parameter with ``.get(name,
default)`` and do arithmetic on it, so a ``null`` is a TypeError in their worker thread and the
robot never moves. There a time-based step is written with the amount it comes to (the action's
``rate``: distance = speed x duration), and no parameter is ``null``:

    >>> from rosgpt_local import load_ontology
    >>> rosgpt_form(load_ontology(), [{"action": "move", "params": {"is_forward": False,
    ...     "distance": None, "duration": 3, "linear_speed": 0.5, "unit": "meter"}}])
    [{'action': 'move', 'params': {'is_forward': False, 'distance': 1.5, 'linear_speed': 0.5, 'unit': 'meter'}}]
"""

from __future__ import annotations

import json

from .ontology import Ontology
from .params import round_number
from .plans import SEQUENCE

__all__ = [
    "SEQUENCE",
    "WIRE_FORMS",
    "rosgpt_object",
    "rosgpt_json",
    "rosgpt_form",
    "in_form",
    "envelope",
    "describe",
    "not_done",
    "NOTHING",
]

WIRE_FORMS = ("full", "rosgpt")  # the ontology's wire schema; what ROSGPT's own parsers read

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


def rosgpt_form(onto: Ontology, commands: list) -> list:
    """``commands`` as ROSGPT's parsers read them: a step given by time gets the amount it comes
    to (``rate``: numerator = target x denominator, the time then dropped), and no ``null``."""
    out = []
    for cmd in commands:
        try:
            rate, params = onto.action(cmd["action"]).rate, dict(cmd["params"])
        except (KeyError, TypeError, ValueError):
            out.append(cmd)  # not one of this ontology's commands: as it is
            continue
        if rate:
            t, n, d = rate["target"], rate["numerator"], rate["denominator"]
            if params.get(n) is None and params.get(t) is not None and params.get(d) is not None:
                params[n] = round_number(params[t] * params[d])
                params.pop(d)  # "1.5 m at 0.5 m/s" is the same step, and what such a parser can do
        out.append({"action": cmd["action"], "params": {k: v for k, v in params.items() if v is not None}})
    return out


def in_form(onto: Ontology, commands: list | None, form: str = "full") -> list | None:
    """``commands`` in the wire form ``form`` (``WIRE_FORMS``); None stays None."""
    if form not in WIRE_FORMS:
        raise ValueError(f"unknown wire form {form!r}; allowed: {', '.join(WIRE_FORMS)}")
    return commands if commands is None or form == "full" else rosgpt_form(onto, commands)
