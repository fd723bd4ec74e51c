"""The labelled dev set: gold command lists for >= 200 ground-robot commands, and its loader.

    python benchmarks/devset.py          # regenerate benchmarks/data/ground_robot_dev.jsonl
    python benchmarks/devset.py --check  # fail if the JSONL is stale or a gold list is invalid

Labels are written here as code (M/R/G below) so a reviewer reads one line per command; the JSONL
is generated from them. Three sources:

- ``paper``: every command the ROSGPT paper quotes, with its text; where a quote is also a line of
  the evaluation file (or begins with one), the row stores that line by number and hash
  (:class:`EvalText`), as the ``rosgpt_eval`` rows do, so that no evaluation line is in the repository.
- ``rosgpt_eval``: whole 5-line groups (a base command and its 4 rephrasings) of
  ``ground_robot_commands.txt`` from the ROSGPT evaluation. That file has no licence, so its text is
  NOT copied here: a row stores the 1-based line number and the SHA-256 of the line, and
  :func:`load_dev` reads the text from the evaluation folder (``ROSGPT_EVAL_DIR``, default
  ``../shared/data/rosgpt_eval`` beside the repository) and refuses a line whose hash differs.
  The 26 groups: groups 1-12, the first twelve in file order (single moves and turns, durations,
  speeds, two-step sequences), and 14 groups chosen for what those lack: speed words (15), speed
  with duration (17, 47), backward distance (24), places (46, 51, 58), U-turn then a timed move (64),
  turn then reverse (87), a command with nothing to do (101), reversed step orders (187, 192),
  repeated full circles (195), and a part outside the ontology (200, a drone launch).
- ``own``: our cases for units, numbers in words, multi-step sequences, aliases, parts outside the
  ontology and text with nothing to do.

Labelling rules (docs/wire.md and benchmarks/REPORT.md repeat them):

1. Units are converted to the wire units: meters, degrees, m/s, degrees/s (cm, feet, inches,
   yards, km/h, mph, radians, "quarter turn" = 90, "half turn"/"U-turn"/"turn around" = 180,
   "full circle"/"revolution" = 360).
2. A speed the text does not give takes the ontology default: 0.5 m/s, 30 degrees/s. Speed words
   without a number ("full speed", "top speed") are not quantities: the default applies.
3. "turn left"/"turn right" without an angle is 90 degrees counterclockwise/clockwise. A turn with
   no direction is counterclockwise (the ontology default), a move with no direction is forward.
4. A time-only move/rotate keeps distance/angle null and carries ``duration``; distance and time
   without a speed give speed = distance / time; nothing at all gives 1 m or 90 degrees.
5. "home", "dock", "base", "charging station" mean the docking station. A place the house does
   not have ("garage") is outside the ontology.
6. Parts outside the ontology (photos, pizza, drones, curved or diagonal paths, places the house
   lacks) are dropped; the rest keeps its order. "stop"/"halt" adds nothing: every plan ends stopped.
7. The answer is ``[]`` when nothing in the text is a move, rotate or go_to_goal.
8. Steps come in the order they are to be done ("after turning right, go 3 m" = rotate, then move).
   Where the text is genuinely ambiguous, ``also_accept`` lists the other reading.

Split discipline: the few-shot examples live in grammars/ground_robot.yaml and are the only
"train" data; :func:`check` refuses a dev row whose text equals an example (case and punctuation
ignored), so nothing shown to the model is scored.
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
DEV_PATH = HERE / "data" / "ground_robot_dev.jsonl"
sys.path.insert(0, str(ROOT))
from rosgpt_local.training.heldout import DEV_EVAL_FILE as EVAL_FILE  # noqa: E402  (one rule: heldout.py)

__all__ = ["M", "R", "G", "rows", "load_dev", "eval_dir", "check", "DEV_PATH"]


def M(d=None, fwd=True, v=None, t=None):
    """A wire ``move``. ``v=None``: speed = d / t when both are given, else the 0.5 m/s default."""
    if v is None:
        v = round(d / t, 4) if d is not None and t else 0.5
    p = {"is_forward": fwd, "distance": d}
    if t is not None:
        p["duration"] = t
    p.update(linear_speed=v, unit="meter")
    return {"action": "move", "params": p}


def R(a=None, cw=False, w=None, t=None):
    """A wire ``rotate``; ``a=None`` without ``t`` is the 90-degree default turn."""
    if a is None and t is None:
        a = 90
    if w is None:
        w = round(a / t, 4) if a is not None and t else 30
    p = {"is_clockwise": cw, "angle": a}
    if t is not None:
        p["duration"] = t
    p.update(angular_velocity=w, unit="degrees")
    return {"action": "rotate", "params": p}


def G(place):
    return {"action": "go_to_goal", "params": {"location": {"type": "str", "value": place}}}


LEFT, RIGHT = R(90), R(90, True)
DOCK = G("docking station")
FT, IN, YD = 0.3048, 0.0254, 0.9144

class EvalText:
    """A text that is line ``line`` of the evaluation file, or that line without its final period
    followed by ``after`` (the paper quotes some evaluation commands, one with a speed added)."""

    def __init__(self, line: int, after: str | None = None):
        self.line, self.after = line, after

    def text(self, eval_lines: list[str]) -> str:
        from rosgpt_local.training.heldout import eval_row_text   # the one rule, shared with training

        return eval_row_text(eval_lines, self.line, self.after)


# -- the ROSGPT paper's commands --------------------------------------------------------------
PAPER = [
    ("Move 1 meter forward for two seconds.", [M(1, t=2)], ["duration"]),
    ("Rotate clockwise by 45 degrees.", [R(45, True)], []),
    (EvalText(31), [RIGHT, M(3)], ["multi_step"]),
    ("Go to the kitchen and stop.", [G("kitchen")], ["place"]),
    (EvalText(1, " at a speed of 0.5 meters per second."), [M(1, v=0.5)], ["speed"]),
    ("Rotate 60 degree in clockwise direction at 10 degrees per second and make pizza.",
     [R(60, True, 10)], ["out_of_ontology", "speed"]),
    ("Hey robot, I want you to go to the living room.", [G("living room")], ["place"]),
    ("move 10 meter away and take some picture then rotate", [M(10), R(90)], ["out_of_ontology", "multi_step"]),
    ("Move 2.4 meters for 2 seconds", [M(2.4, t=2)], ["duration"]),
    ("Move backward 15 meters at 20 km per hour", [M(15, False, 5.5556)], ["units"]),
    ("go to the bathroom", [G("bathroom")], ["place"]),
    ("Go straight for 3 meters, then turn right and move for 2 meters.", [M(3), RIGHT, M(2)], ["multi_step"]),
    ("go to the living room, rotate in place for 5 seconds, drink some water and go back home.",
     [G("living room"), R(t=5), DOCK], ["multi_step", "out_of_ontology", "alias"]),
    ("hello my robot, would you go to the bedroom, check if there is someone and get back to the kitchen. "
     "when you reach the kitchen, rotate for 2 seconds.", [G("bedroom"), G("kitchen"), R(t=2)],
     ["multi_step", "out_of_ontology"]),
    ("move backward for 2 meter then rotate 20 second unlike the earth around the sun.",
     [M(2, False), R(t=20, cw=True)], ["multi_step"]),  # "unlike the earth" = clockwise seen from above
]

# -- whole 5-line groups of the ROSGPT evaluation file: group number -> gold (or per-line golds) ----
# A list of 5 entries gives each rephrasing its own gold (None = the group's first gold).
GROUPS: dict[int, tuple] = {
    1: ([M(1)], []),
    2: ([R(90)], []),
    3: ([M(None, False, t=2)], ["duration"]),
    4: ([[LEFT, M(5)], [M(5), LEFT], [M(5), LEFT], None, None], ["multi_step"]),
    5: ([R(180, True)], []),
    6: ([M(None, v=0.5, t=10)], ["duration", "speed"]),
    7: ([RIGHT, M(3)], ["multi_step"]),
    8: ([M(None, False, 1, t=4)], ["duration", "speed"]),
    9: ([R(270)], []),
    10: ([M(2)], []),
    11: ([[R(45, True), M(1)], [M(1), R(45, True)], None, None, None], ["multi_step"]),
    12: ([LEFT, M(None, t=3)], ["multi_step", "duration"]),
    15: ([M(None, t=20)], ["duration", "speed_word"]),
    17: ([M(None, False, 0.75, t=8)], ["duration", "speed"]),
    24: ([M(2, False)], []),
    46: ([G("living room")], ["place"]),
    47: ([M(4, v=2)], ["speed"]),
    51: ([G("bedroom")], ["place"]),
    58: ([G("dining room")], ["place"]),
    64: ([R(180), M(None, t=10)], ["multi_step", "duration"]),
    87: ([RIGHT, M(1, False)], ["multi_step"]),
    101: ([], ["nothing"]),
    187: ([M(4), LEFT], ["multi_step"]),
    192: ([M(1, False), R(90, True)], ["multi_step"]),
    195: ([R(1080)], ["units"]),
    200: ([R(180)], ["out_of_ontology"]),
}
# Readings that are also right where the text is ambiguous: (group, line in group 1-5) -> golds.
GROUP_ALSO = {
    (3, 3): [[R(180), M(None, t=2)]],          # "Reverse your direction and travel for 2 seconds"
    (11, 2): [[R(45, True), M(1)]],            # "Move forward 1 m while rotating 45 degrees"
    (11, 5): [[M(1), R(45, True)]],            # "Combine a rotation ... with a forward movement"
    (64, 2): [[R(180), M(None, False, t=10)]],  # "opposite direction" read as backward
}

# -- our own cases ----------------------------------------------------------------------------------
OWN = [
    # units
    ("Move forward 50 centimeters", [M(0.5)], ["units"]),
    ("Go back 3 feet", [M(round(3 * FT, 4), False)], ["units"]),
    ("Drive forward 2 meters at 3.6 km/h", [M(2, v=1)], ["units", "speed"]),
    ("Rotate 3.14 radians clockwise", [R(179.9087, True)], ["units"]),
    ("Make a quarter turn to the left", [R(90)], ["units"]),
    ("Do a half turn clockwise", [R(180, True)], ["units"]),
    ("Move forward 12 inches", [M(round(12 * IN, 4))], ["units"]),
    ("Move forward 1.5 meters at 50 cm/s", [M(1.5, v=0.5)], ["units", "speed"]),
    ("Turn right 45 degrees at 0.5 radians per second", [R(45, True, 28.6479)], ["units", "speed"]),
    ("Back up 100 cm", [M(1, False)], ["units"]),
    ("Drive ahead for 1 minute", [M(None, t=60)], ["units", "duration"]),
    ("Move forward 10 feet at 2 mph", [M(3.048, v=0.8941)], ["units", "speed"]),
    ("Rotate clockwise for half a minute", [R(None, True, t=30)], ["units", "duration"]),
    ("Spin one full revolution to the right", [R(360, True)], ["units"]),
    ("Move forward 2 yards", [M(round(2 * YD, 4))], ["units"]),
    ("Rotate 1 radian counterclockwise", [R(57.2958)], ["units"]),
    ("Go forward 250 mm", [M(0.25)], ["units"]),
    ("Reverse 6 ft at 1 ft/s", [M(round(6 * FT, 4), False, FT)], ["units", "speed"]),
    # numbers in words
    ("Move forward three meters", [M(3)], ["words"]),
    ("Turn left twenty degrees", [R(20)], ["words"]),
    ("Go backward for five seconds", [M(None, False, t=5)], ["words", "duration"]),
    ("Rotate clockwise ninety degrees", [R(90, True)], ["words"]),
    ("Move forward two and a half meters", [M(2.5)], ["words"]),
    ("Drive forward ten meters at one meter per second", [M(10, v=1)], ["words", "speed"]),
    ("Back up half a meter", [M(0.5, False)], ["words"]),
    ("Spin right for ten seconds at twenty degrees per second", [R(None, True, 20, t=10)], ["words", "duration"]),
    ("move ahead six feet", [M(round(6 * FT, 4))], ["words", "units"]),
    ("Rotate counterclockwise for four seconds", [R(t=4)], ["words", "duration"]),
    ("Turn right by forty five degrees", [R(45, True)], ["words"]),
    ("Move forward a meter", [M(1)], ["words"]),
    # multi-step sequences
    ("Go to the kitchen, then go to the office.", [G("kitchen"), G("office")], ["multi_step", "place"]),
    ("Move forward 2 meters, turn left, move forward 1 meter.", [M(2), LEFT, M(1)], ["multi_step"]),
    ("Turn right, go forward 4 meters and then go to the bathroom", [RIGHT, M(4), G("bathroom")], ["multi_step"]),
    ("Go to the bedroom and then come back home", [G("bedroom"), DOCK], ["multi_step", "alias"]),
    ("Rotate 180 degrees, then move backward 1 meter", [R(180), M(1, False)], ["multi_step"]),
    ("Drive to the dining room, turn right 45 degrees and move forward 50 cm",
     [G("dining room"), R(45, True), M(0.5)], ["multi_step", "units"]),
    ("Move forward 1 meter, then backward 1 meter.", [M(1), M(1, False)], ["multi_step"]),
    ("Go to the living room. Then go to the kitchen. Then return to the dock.",
     [G("living room"), G("kitchen"), DOCK], ["multi_step", "alias"]),
    ("First turn left 30 degrees, then move forward 3 meters at 0.2 meters per second",
     [R(30), M(3, v=0.2)], ["multi_step", "speed"]),
    ("Go to the office, turn around, and go to the bathroom", [G("office"), R(180), G("bathroom")], ["multi_step"]),
    ("Move forward 2 m, turn right 90 degrees, move forward 2 m, turn right 90 degrees",
     [M(2), RIGHT, M(2), RIGHT], ["multi_step"]),
    ("Go to the kitchen and then the bedroom", [G("kitchen"), G("bedroom")], ["multi_step", "place"]),
    ("Please turn right by 30 degrees and then drive to the kitchen", [R(30, True), G("kitchen")], ["multi_step"]),
    ("Back up 1 meter, spin around once and head to the office", [M(1, False), R(360), G("office")], ["multi_step"]),
    # places and aliases
    ("Head to the charging station", [DOCK], ["alias"]),
    ("Go home", [DOCK], ["alias"]),
    ("Return to base", [DOCK], ["alias"]),
    ("Navigate to the bathroom please", [G("bathroom")], ["place"]),
    ("Could you drive over to the dining room?", [G("dining room")], ["place"]),
    ("Take me to the office", [G("office")], ["place"]),
    ("I need you in the kitchen", [G("kitchen")], ["place"]),
    ("Go to the garage", [], ["out_of_ontology", "place"]),
    ("Go to the living room and then to the garden", [G("living room")], ["out_of_ontology", "place"]),
    # parts outside the ontology
    ("Take a picture of the kitchen", [], ["out_of_ontology"]),
    ("Go to the kitchen and make coffee", [G("kitchen")], ["out_of_ontology"]),
    ("Move forward 2 meters and sing a song", [M(2)], ["out_of_ontology"]),
    ("Pick up the cup and turn right", [RIGHT], ["out_of_ontology"]),
    ("Beep twice, then rotate 45 degrees clockwise", [R(45, True)], ["out_of_ontology"]),
    ("Fly up 3 meters", [], ["out_of_ontology"]),
    ("Open the door and go to the bedroom", [G("bedroom")], ["out_of_ontology"]),
    ("Turn on the lights", [], ["out_of_ontology", "nothing"]),
    ("Turn off the TV", [], ["out_of_ontology", "nothing"]),
    ("Record a video while moving forward 1 meter", [M(1)], ["out_of_ontology"]),
    ("Jump three times", [], ["out_of_ontology", "nothing"]),
    ("Drive in a zigzag for 6 seconds", [], ["out_of_ontology"]),
    # nothing to do
    ("Hello robot!", [], ["nothing"]),
    ("What time is it?", [], ["nothing"]),
    ("Tell me a joke", [], ["nothing"]),
    ("Thank you, that's all.", [], ["nothing"]),
    ("How far is the kitchen?", [], ["nothing"]),
    ("Never mind.", [], ["nothing"]),
    ("I like robots.", [], ["nothing"]),
    ("Don't move", [], ["nothing"]),
    ("Stop right there", [], ["nothing"]),
    # other phrasings
    ("Reverse 2 meters", [M(2, False)], []),
    ("Rotate to the left", [R(90)], []),
    ("Turn clockwise 10 degrees at 5 degrees per second", [R(10, True, 5)], ["speed"]),
    ("Move forward for 4 seconds at 0.25 m/s", [M(None, v=0.25, t=4)], ["duration", "speed"]),
    ("Move 6 meters in 3 seconds", [M(6, t=3)], ["duration"]),
    ("Rotate 90 degrees in 3 seconds", [R(90, t=3)], ["duration"]),
    ("go forward", [M(1)], []),
    ("Turn 45 degrees", [R(45)], []),
    ("Move backwards at 0.3 meters per second for 2 meters", [M(2, False, 0.3)], ["speed"]),
    ("Rotate anticlockwise 360 degrees", [R(360)], []),
]


def _norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9.]+", text.lower()))


def eval_dir() -> Path:
    from rosgpt_local.training.heldout import eval_dir as _eval_dir  # the one rule for where it lives

    return _eval_dir()


def _sha(text: str) -> str:
    return hashlib.sha256(text.strip().encode()).hexdigest()


def rows(eval_lines: list[str]) -> list[dict]:
    """Every dev row, with ``text`` filled in (the caller provides the evaluation file's lines)."""
    out: list[dict] = []
    seen: set[str] = set()

    def add(row):
        key = _norm(row["text"])
        if key in seen:
            return  # a paper command that is also an evaluation line is kept once, as the paper's
        seen.add(key)
        out.append(row)

    for i, (text, gold, tags) in enumerate(PAPER, 1):
        row = {"id": f"paper-{i:02d}", "source": "paper", "text": text, "gold": gold, "tags": tags}
        if isinstance(text, EvalText):
            row.update(text=text.text(eval_lines), line=text.line)
            if text.after is not None:
                row["after"] = text.after
        add(row)
    for g, (gold, tags) in GROUPS.items():
        per_line = gold if len(gold) == 5 and all(x is None or isinstance(x, list) for x in gold) else [gold] * 5
        for k in range(5):
            line = (g - 1) * 5 + k + 1
            gl = per_line[k] if per_line[k] is not None else per_line[0]
            row = {"id": f"eval-{line:04d}", "source": "rosgpt_eval", "line": line, "group": g,
                   "text": eval_lines[line - 1].strip(), "gold": gl, "tags": tags}
            if (g, k + 1) in GROUP_ALSO:
                row["also_accept"] = GROUP_ALSO[(g, k + 1)]
            add(row)
    for i, (text, gold, tags) in enumerate(OWN, 1):
        add({"id": f"own-{i:03d}", "source": "own", "text": text, "gold": gold, "tags": tags})
    return out


def _read_eval_lines() -> list[str]:
    f = eval_dir() / EVAL_FILE
    if not f.exists():
        raise SystemExit(f"{f} not found: set ROSGPT_EVAL_DIR to the ROSGPT evaluation folder")
    return f.read_text(encoding="utf-8").splitlines()


def to_jsonl(all_rows: list[dict]) -> str:
    """The committed form: evaluation rows carry line + hash instead of the (unlicensed) text."""
    lines = []
    for r in all_rows:
        r = dict(r)
        if "line" in r:   # an evaluation row, or a paper quote that is an evaluation line
            r["text_sha256"] = _sha(r.pop("text"))
        lines.append(json.dumps(r, ensure_ascii=False))
    return "\n".join(lines) + "\n"


def load_dev(path: Path = DEV_PATH, eval_lines: list[str] | None = None) -> list[dict]:
    """The dev rows with every text filled in. Evaluation rows are read from the evaluation file
    and checked against their hash; without that file they are left out (``text`` None is never
    returned) and the caller is told how many through the ``missing`` attribute of the list."""
    out, missing = [], 0
    files: dict[str, list[str] | None] = {EVAL_FILE: eval_lines} if eval_lines is not None else {}
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        r = json.loads(line)
        if "line" in r:
            name = r.get("file", EVAL_FILE)  # the other robots' rows name their evaluation file
            if name not in files:
                f = eval_dir() / name
                files[name] = f.read_text(encoding="utf-8").splitlines() if f.exists() else None
            if files[name] is None:
                missing += 1
                continue
            text = EvalText(r["line"], r.get("after")).text(files[name])
            if _sha(text) != r["text_sha256"]:
                raise ValueError(f"{path}:{n}: line {r['line']} of {name} does not match its hash; "
                                 "is ROSGPT_EVAL_DIR the unchanged ROSGPT evaluation folder?")
            r["text"] = text
        out.append(r)
    result = _Rows(out)
    result.missing = missing
    return result


class _Rows(list):
    missing = 0


def check(all_rows: list[dict], robot: str | None = None) -> list[str]:
    """Problems with the dev set of ``robot`` (default: the ground robot): invalid gold lists; rows
    of which the text, or one clause as the translator splits it, is a few-shot example (compared by
    ``leak_key``: case, punctuation and number words folded, so "Roll forward two point five
    meters" is the example "Roll forward 2.5 meters")."""
    sys.path.insert(0, str(ROOT))
    from rosgpt_local import load_ontology
    from rosgpt_local.compiler import compile_ontology
    from rosgpt_local.training.heldout import clause_keys

    onto = load_ontology(robot)
    compiled = compile_ontology(onto)
    examples = {k: e.text for e in onto.examples for k in clause_keys(e.text)}
    problems = []
    for r in all_rows:
        for g in [r["gold"], *r.get("also_accept", [])]:
            try:
                compiled.validate_wire(g)
            except Exception as e:  # noqa: BLE001 - report every bad row, not the first
                problems.append(f"{r['id']}: gold is not valid wire format: {e}")
        for k in sorted(clause_keys(r["text"]) & set(examples)):
            problems.append(f"{r['id']}: {k!r} (of {r['text']!r}) is, or is a clause of, the few-shot example "
                            f"{examples[k]!r}; it must not be scored")
    return problems


def main(argv: list[str]) -> int:
    all_rows = rows(_read_eval_lines())
    problems = check(all_rows)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 1
    text = to_jsonl(all_rows)
    if "--check" in argv:
        if not DEV_PATH.exists() or DEV_PATH.read_text(encoding="utf-8") != text:
            print(f"{DEV_PATH} is stale: run python benchmarks/devset.py", file=sys.stderr)
            return 1
        print(f"{DEV_PATH.relative_to(ROOT)}: {len(all_rows)} rows, up to date")
        return 0
    DEV_PATH.parent.mkdir(parents=True, exist_ok=True)
    DEV_PATH.write_text(text, encoding="utf-8")
    by = {}
    for r in all_rows:
        by[r["source"]] = by.get(r["source"], 0) + 1
    print(f"wrote {DEV_PATH.relative_to(ROOT)}: {len(all_rows)} rows {by}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
