"""``rosgpt-local new-robot NAME``: a commented ontology and world to start a robot from.

The files describe a small vacuum robot (go to a room, clean it in a mode, drive a distance, dock)
so that every kind of parameter a new robot usually needs is there to copy: a place, an enum, a
quantity, a bool, and an action with none. They compile as written (a test holds them to it), so
the path docs/new-robot.md walks (edit, compile, train, eval, use) starts from a working robot.
"""

from __future__ import annotations

import re
from pathlib import Path

from .errors import InputError

__all__ = ["new_robot"]

ONTOLOGY = """\
# The {name} robot's ontology: what it can do, and how people say it. rosgpt-local turns a text into
# a list of these actions and nothing else (docs/ontology.md has every key). After an edit:
#   rosgpt-local compile {name}.yaml          # checks the file, writes the two JSON schemas
#   rosgpt-local translate --ontology {name}.yaml "clean the kitchen"
name: {name}
description: a small vacuum robot that cleans the rooms of a flat
world: {name}_world.json    # its places (rooms), relative to this file
simulator: none             # no simulator runs its commands: translate, serve and eval do
max_steps: 6                # the most steps one text may become

actions:
  - name: go_to
    description: drive to a room and stop there
    params:
      - name: room
        type: place             # one of the world's places (or an alias of one)
        description: the room to go to
    phrasing:                   # how people say it: the training-data generator uses these
      say: ["go to {{room}}", "drive to {{room}}", "head to {{room}}", "move to {{room}}"]
      place: ["the {{name}}", "{{name}}"]

  - name: clean
    description: vacuum a room, in a cleaning mode
    params:
      - name: room
        type: place
        description: the room to clean
      - name: mode
        type: enum
        values: [normal, deep, quick]
        words:                  # more words for a value: "a thorough clean" is deep
          deep: [thorough, intensive]
          quick: [fast, light]
        default: normal
        description: how thoroughly to clean
    phrasing:
      say: ["clean {{room}}", "vacuum {{room}}", "do a {{mode}} clean of {{room}}",
            "give {{room}} a {{mode}} clean", "vacuum {{room}}[ in {{mode}} mode]"]
      place: ["the {{name}}", "{{name}}"]

  - name: move
    description: drive straight forward or backward by a distance
    params:
      - name: forward
        type: bool
        default: true
        words:
          "true": [forward, ahead]
          "false": [backward, back]
        description: true drives forward, false backward
      - name: distance
        type: quantity
        dimension: length       # meters on the wire; "2 feet", "fifty centimeters" are converted
        minimum: 0
        maximum: 10
        default: 0.5
        description: distance in meters
    phrasing:
      verbs: [move, drive, roll]
      quantity:
        distance:
          typical: [0.2, 3]     # in meters: the values the generator says
          say: ["{{q}}", "for {{q}}", "by {{q}}"]

  - name: dock
    description: go back to the charging dock
    params: []
    phrasing:
      say: [dock, go back to your dock, return to the charger, go and charge, recharge]

# Sentence-level phrasing: politeness around a command, the words that join steps, and texts
# that are no command at all (the model answers [] to them).
phrasing:
  prefix: ["please ", "can you ", "robot, "]
  joiners: [", then ", " and then ", " and ", ". "]
  outside: [make me a coffee, water the plants, open the window]   # no action covers these: dropped
  nothing: [good morning, "what time is it?", thank you]

# Few-shot examples in the decoding form (what the model writes); checked against the grammar.
examples:
  - text: "vacuum the kitchen"
    steps:
      - {{action: clean, room: kitchen, mode: null}}
  - text: "go to the bedroom"
    steps:
      - {{action: go_to, room: bedroom}}
  - text: "drive back 1 meter"
    steps:
      - {{action: move, forward: back, distance: "1 meter"}}
  - text: "go and charge"
    steps:
      - {{action: dock}}
  - text: "what time is it?"
    steps: []
"""

WORLD = """\
{{
  "name": "{name}_world",
  "description": "A 10 m x 6 m flat: living room, kitchen, bedroom and bathroom. Coordinates in meters.",
  "units": "meter",
  "bounds": [0.0, 0.0, 10.0, 6.0],
  "walls": [[0.0, 0.0, 10.0, 0.0], [10.0, 0.0, 10.0, 6.0], [10.0, 6.0, 0.0, 6.0], [0.0, 6.0, 0.0, 0.0]],
  "obstacles": [],
  "places": [
    {{"name": "dock", "x": 0.5, "y": 0.5, "aliases": ["charger", "charging dock"]}},
    {{"name": "living room", "x": 3.0, "y": 2.0, "aliases": ["lounge"]}},
    {{"name": "kitchen", "x": 8.0, "y": 1.5, "aliases": []}},
    {{"name": "bedroom", "x": 2.5, "y": 4.5, "aliases": []}},
    {{"name": "bathroom", "x": 7.5, "y": 4.5, "aliases": ["toilet"]}}
  ],
  "start": "dock"
}}
"""


def new_robot(name: str, folder: Path) -> list[Path]:
    """Write ``NAME.yaml`` and ``NAME_world.json`` into ``folder``; InputError for a name that is no
    identifier or a file that is already there (nothing is overwritten)."""
    if not re.fullmatch(r"[a-z][a-z0-9_]*", name):
        raise InputError(f"robot name {name!r}: lower-case letters, digits and '_', starting with a letter")
    folder = Path(folder)
    files = {
        folder / f"{name}.yaml": ONTOLOGY.format(name=name),
        folder / f"{name}_world.json": WORLD.format(name=name),
    }
    there = [str(p) for p in files if p.exists()]
    if there:
        raise InputError(f"{', '.join(there)} already exist(s); nothing was written")
    folder.mkdir(parents=True, exist_ok=True)
    for path, text in files.items():
        path.write_text(text, encoding="utf-8")
    return list(files)
