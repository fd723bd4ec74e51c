"""Labelled dev sets for ROSGPT's other two robots: the UAV and the robotic arm.

    python benchmarks/robot_devsets.py          # regenerate benchmarks/data/{uav,robotic_arm}_dev.jsonl
    python benchmarks/robot_devsets.py --check  # fail if a JSONL is stale or a gold list is invalid

The same rules as the ground set (``devset.py``): labels are code, one line per command; rows of
ROSGPT's evaluation files (``uav_commands.txt``, ``robotic_arm_commands.txt``) are stored by file,
line number and SHA-256, never by text (the data has no licence), and read back by
``devset.load_dev``; ``own`` rows are ours and carry their text. Golds are in the wire format, with
the ontology's defaults where the text says nothing, and are validated against the compiled schema.

Which evaluation lines. The files are runs of 2-5 rephrasings of one command; every run here is
whole. UAV: lines 1-50, the first ten runs in file order (climb, a forward flight over a distance,
hover, yaw, land, descend), then the runs of the second half that the first lacks: two- and three-step
commands (231, 236, 256, 306, 309, 887, 921, 936, 937), speeds without a distance (241, 384),
backward flight (381), a hover after a stop (421), a half-hour (706), a long yaw (709), and parts
outside the ontology (251, 261, 314, 344, 389, 424, 886). The file has no coordinates: ``own`` rows
give them. Arm: lines 1-75, the first fifteen runs (grip, joints, extend, and Cartesian moves,
lifts and retractions that the ontology has no action for), then runs chosen for kilograms and
pounds of force (91, 224, 416, 616, 969), each joint (96, 106, 149, 189, 216, 284, 356, 649), speeds
(219, 221, 966, 986), hold times (111, 341, 359), two-step commands (146, 186, 576), the gripper
opened or shut (206, 281) and moves outside the ontology (209, 344, 419, 579, 619, 989).

Labelling rules (besides the ground set's rules 5-8 on order and parts outside the ontology):

UAV
1. Wire units: m/s, meters, seconds, degrees, degrees/s (feet, miles, km, mph, km/h, minutes converted).
2. "ascend / climb / rise / go up to A" is ``fly`` up with altitude A; "descend / lower to A" is ``fly``
   down. A speed the text does not give is the ontology default, 5 m/s (yaw 30 deg/s).
3. ``fly`` has no distance (ROSGPT's structure has none): "fly forward D at V" is ``fly`` forward at V
   for D / V seconds; a distance without a speed uses the default speed (D / 5 m/s).
4. "hover / hold / remain in place for T" is ``hover`` for T (no duration: the default 10 s). After a
   climb, "stay at that height" also accepts the hover with that altitude.
5. ``rotate``: "left" is counterclockwise; no direction is clockwise (the ontology default);
   no angle is 90 degrees. A barrel roll is not a yaw: outside the ontology.
6. Landing at a named landing zone or area is ``land`` with no location (where the drone is).
7. Circles, figure-eights, zigzags, rolls, loops, photographs, videos, payloads: outside, dropped.

Arm
1. Wire units: degrees, degrees/s, centimeters, cm/s, newtons, seconds. "N kilograms (of force /
   of pressure)" is N kilograms-force (9.80665 N), "N pounds" is pounds-force (4.448 N).
2. "grip / grasp / hold / lift / squeeze the object with F" is ``grip_object`` with force F; "shut /
   close the gripper" is ``grip_object`` with the defaults (5 N, 2 s); "open the gripper / let go"
   is ``release_grip``. A grip "for T" or "then release it after T" has duration T.
3. "rotate joint J clockwise / to the right by A" is ``move_joint`` J, clockwise, A (left:
   counterclockwise); no speed is the default 10 deg/s, no direction clockwise. "within T seconds"
   gives speed A / T.
4. "extend / stretch / lengthen the arm by L" is ``extend_arm`` L; "hold / keep it for T" adds nothing.
5. Outside the ontology, dropped: positions X/Y/Z, lifting to a height, retracting or withdrawing
   (``extend_arm`` only extends), returning to a start or standby position, dancing, swimming.
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))
import devset  # noqa: E402  (the ground set's storage, loading and check rules)

__all__ = ["ROBOTS", "dev_path", "rows", "load_robot_dev", "main"]

FT, MI, MPH, KMH, KGF, LBF = 0.3048, 1609.344, 0.44704, 1 / 3.6, 9.80665, 4.4482216152605


def _t(v):
    return {"type": "float", "value": v}


def _s(v):
    return {"type": "str", "value": v}


# -- UAV ---------------------------------------------------------------------------------------
def F(direction, v=None, alt=None, t=None, d=None):
    """A wire ``fly``; ``d``: a distance in meters, flown for d / speed seconds (rule 3)."""
    v = 5 if v is None else round(v, 4)
    if d is not None:
        t = round(d / v, 4)
    p = {"speed": v}
    if alt is not None:
        p["altitude"] = round(alt, 4)
    p["direction"] = _s(direction)
    if t is not None:
        p["duration"] = t
    p.update(unit_speed="m/s", unit_altitude="meters", unit_duration="seconds")
    return {"action": "fly", "params": p}


def H(t=None, alt=None):
    p = {"duration": _t(10 if t is None else t)}
    if alt is not None:
        p["altitude"] = _t(round(alt, 4))
    p.update(unit_duration="seconds", unit_altitude="meters")
    return {"action": "hover", "params": p}


def Y(a=None, cw=True, w=None):
    """A wire UAV ``rotate`` (yaw)."""
    return {"action": "rotate", "params": {"angular_velocity": 30 if w is None else w,
                                           "angle": 90 if a is None else a, "is_clockwise": cw,
                                           "unit": "degrees"}}


def NAV(coords: str):
    return {"action": "navigate_to_point", "params": {"coordinates": {"type": "tuple", "value": coords}}}


def LAND(at: str | None = None):
    return {"action": "land", "params": {} if at is None else {"location": {"type": "tuple", "value": at}}}


def _alt_hover(climb, hover):
    """Rule 4: "climb to A and stay there for T" also accepts the hover at A."""
    alt = climb["params"]["altitude"]
    return [[climb, H(hover["params"]["duration"]["value"], alt)]]


UAV_LINES: dict[tuple[int, int], tuple] = {  # (first, last) line -> gold, tags[, also_accept]
    (1, 5): ([F("up", alt=500 * FT)], ["altitude", "units"]),
    (6, 10): ([F("forward", 40 * MPH, d=MI)], ["distance", "units"]),
    (11, 15): ([H(600)], ["units"]),
    (16, 20): ([Y(180, True, 20)], ["speed"]),
    (21, 25): ([LAND()], []),
    (26, 30): ([F("down", alt=200)], ["altitude"]),
    (31, 35): ([F("forward", 80 * KMH, d=3000)], ["distance", "units"]),
    (36, 40): ([H(900)], ["units"]),
    (41, 45): ([Y(45, False, 10)], ["speed"]),
    (46, 50): ([LAND()], []),
    (231, 235): ([Y(45, False), F("forward", d=500)], ["multi_step", "distance"]),
    (236, 240): ([F("up", alt=1000 * FT), H(600)], ["multi_step", "altitude"], "alt_hover"),
    (241, 245): ([F("up", 10, alt=200)], ["altitude", "speed"]),
    (251, 255): ([H()], ["out_of_ontology"]),
    (256, 260): ([F("down", alt=50), F("forward", 80 * KMH, t=1200)], ["multi_step", "units"]),
    (261, 265): ([], ["out_of_ontology", "nothing"]),
    (306, 308): ([F("forward", d=500), Y(90, True)], ["multi_step", "distance"]),
    (309, 313): ([F("up", alt=1000), H(300)], ["multi_step", "altitude"], "alt_hover"),
    (314, 315): ([], ["out_of_ontology", "nothing"]),
    (341, 343): ([F("up", 5)], ["speed"]),
    (344, 345): ([], ["out_of_ontology", "nothing"]),
    (381, 383): ([F("backward", 40 * KMH, d=1000)], ["distance", "units"]),
    (384, 388): ([F("down", 10)], ["speed"]),
    (389, 390): ([], ["out_of_ontology", "nothing"]),
    (421, 423): ([H(120)], ["units"]),
    (424, 425): ([LAND()], ["out_of_ontology"]),
    (706, 708): ([H(1800)], ["units"]),
    (709, 710): ([Y(540, True, 60)], ["speed"]),
    (886, 886): ([], ["out_of_ontology", "nothing"]),
    (887, 890): ([F("up", alt=1000 * FT), H(1200)], ["multi_step", "altitude"], "alt_hover"),
    (921, 921): ([H(900), F("forward", d=2000)], ["multi_step", "distance"]),
    (922, 925): ([Y(90, True, 20)], ["speed"]),
    (936, 936): ([F("down", alt=100), H(600)], ["multi_step", "altitude"], "alt_hover"),
    (937, 940): ([F("forward", 60 * KMH, d=3000), LAND()], ["multi_step", "distance"]),
}

UAV_OWN = [
    ("Fly to the point (37.7749, -122.4194, 50)", [NAV("(37.7749, -122.4194, 50)")], ["coordinates"]),
    ("Navigate to latitude 48.8584, longitude 2.2945", [NAV("(48.8584, 2.2945)")], ["coordinates"]),
    ("Land at (51.5007, -0.1246)", [LAND("(51.5007, -0.1246)")], ["coordinates"]),
    ("Go to 40.6892, -74.0445 at 30 meters, then land", [NAV("(40.6892, -74.0445, 30)"), LAND()],
     ["coordinates", "multi_step"]),
    ("Descend to 10 meters and land at (25.2048, 55.2708)", [F("down", alt=10), LAND("(25.2048, 55.2708)")],
     ["coordinates", "multi_step"]),
    ("Take off and climb to 20 meters", [F("up", alt=20)], ["altitude"]),
    ("Fly north at 10 m/s for 30 seconds", [F("north", 10, t=30)], ["direction"]),
    ("Head west for two minutes", [F("west", t=120)], ["direction", "words"]),
    ("Fly east at 36 km/h for 1 minute at an altitude of 80 meters", [F("east", 10, 80, 60)],
     ["direction", "units"]),
    ("Move to the left for 5 seconds", [F("left", t=5)], ["direction"]),
    ("Fly backward at 2 m/s for 10 seconds", [F("backward", 2, t=10)], ["direction"]),
    ("Descend at 1 meter per second for 8 seconds", [F("down", 1, t=8)], ["speed"]),
    ("Ascend for 10 seconds", [F("up", t=10)], []),
    ("Fly up to 300 feet at 5 mph", [F("up", 5 * MPH, 300 * FT)], ["altitude", "units"]),
    ("Hover at 50 meters for 20 seconds", [H(20, 50)], ["altitude"]),
    ("Hold your position for 45 seconds", [H(45)], []),
    ("Yaw left 90 degrees", [Y(90, False)], []),
    ("Turn right", [Y(90, True)], []),
    ("Rotate counterclockwise 720 degrees at 60 degrees per second", [Y(720, False, 60)], ["speed"]),
    ("Spin clockwise 1.5 radians", [Y(85.9437, True)], ["units"]),
    ("Climb to 120 m, hover for 30 s, then land", [F("up", alt=120), H(30), LAND()], ["multi_step"]),
    ("Fly south for 20 seconds, then turn around and fly north for 20 seconds",
     [F("south", t=20), Y(180, True), F("north", t=20)], ["multi_step", "direction"]),
    ("Take a picture of the field", [], ["out_of_ontology", "nothing"]),
    ("How much fuel is left?", [], ["nothing"]),
    ("Drop the package and land", [LAND()], ["out_of_ontology"]),
]


# -- robotic arm -------------------------------------------------------------------------------
def J(joint, a=None, direction=None, w=None):
    """A wire ``move_joint``; defaults 10 degrees, clockwise, 10 deg/s."""
    return {"action": "move_joint", "params": {
        "joint_name": _s(joint), "angle": _t(10 if a is None else round(a, 4)),
        "direction": _s(direction or "clockwise"), "speed": _t(10 if w is None else round(w, 4)),
        "unit": "degrees", "unit_speed": "degrees/s"}}


def E(cm=None, v=None):
    """A wire ``extend_arm`` in centimeters; defaults 5 cm at 1 cm/s."""
    return {"action": "extend_arm", "params": {
        "extension_length": _t(5 if cm is None else round(cm, 4)), "speed": _t(1 if v is None else v),
        "unit_length": "centimeters", "unit_speed": "cm/s"}}


def GR(newtons=None, t=None):
    """A wire ``grip_object``; defaults 5 N for 2 s."""
    return {"action": "grip_object", "params": {
        "force": _t(5 if newtons is None else round(newtons, 4)), "duration": _t(2 if t is None else t),
        "unit_force": "newtons", "unit_duration": "seconds"}}


REL = {"action": "release_grip", "params": {}}


def O(orientation):  # noqa: E743 - one letter per action, as in the ground set
    return {"action": "set_orientation", "params": {"orientation": _s(orientation)}}


CW, CCW = "clockwise", "counterclockwise"
ARM_LINES: dict[tuple[int, int], tuple] = {
    (1, 5): ([GR(10)], ["force"]),
    (6, 10): ([J("shoulder", 90, CCW)], []),
    (11, 15): ([], ["out_of_ontology", "nothing"]),
    (16, 20): ([E(20)], []),
    (21, 25): ([GR(15 * KGF)], ["force", "units"]),
    (26, 30): ([J("elbow", 60, CW)], []),
    (31, 35): ([], ["out_of_ontology", "nothing"]),
    (36, 40): ([], ["out_of_ontology", "nothing"]),
    (41, 45): ([J("wrist", 30, CCW)], []),
    (46, 50): ([], ["out_of_ontology", "nothing"]),
    (51, 55): ([GR(20)], ["force"]),
    (56, 60): ([J("shoulder", 45, CW)], []),
    (61, 65): ([], ["out_of_ontology", "nothing"]),
    (66, 70): ([E(30)], []),
    (71, 75): ([], ["out_of_ontology", "nothing"]),
    (91, 95): ([GR(25 * KGF)], ["force", "units"]),
    (96, 100): ([J("wrist", 90, CW)], ["out_of_ontology"]),
    (106, 110): ([J("base", 90, CCW)], []),
    (111, 115): ([E(30)], ["hold"]),
    (146, 148): ([E(20)], ["out_of_ontology", "multi_step"]),
    (149, 150): ([J("base", 180, CW)], ["hold"]),
    (186, 188): ([GR(6 * KGF, 2), REL], ["multi_step", "force", "units"]),
    (189, 190): ([J("base", 270, CCW)], ["hold"]),
    (206, 208): ([REL], ["gripper"]),
    (209, 210): ([], ["out_of_ontology", "nothing"]),
    (216, 218): ([J("elbow", 90, CCW)], []),
    (219, 223): ([E(20, 10)], ["speed"]),
    (224, 225): ([GR(3 * KGF)], ["force", "units"]),
    (281, 283): ([GR()], ["gripper"]),
    (284, 285): ([J("wrist", 90, CW)], []),
    (341, 343): ([GR(10, 120)], ["force", "units"]),
    (344, 345): ([], ["out_of_ontology", "nothing"]),
    (356, 358): ([J("gripper", 360, CW)], []),
    (359, 360): ([E(30)], ["hold"]),
    (416, 418): ([GR(10 * KGF, 10)], ["force", "units"]),
    (419, 420): ([], ["out_of_ontology", "nothing"]),
    (576, 578): ([GR(15), J("wrist", 60, CW)], ["multi_step", "force"]),
    (579, 580): ([], ["out_of_ontology", "nothing"]),
    (616, 618): ([GR(10 * LBF)], ["force", "units"]),
    (619, 620): ([], ["out_of_ontology", "nothing"]),
    (646, 648): ([E(25.4)], ["units"]),
    (649, 650): ([J("wrist", 30, CCW)], []),
    (966, 968): ([J("wrist", 45, CCW, 90)], ["speed"]),
    (969, 970): ([GR(8 * KGF, 10)], ["force", "units"]),
    (986, 988): ([J("shoulder", 270, CW, 90)], ["speed"]),
    (989, 990): ([], ["out_of_ontology", "nothing"]),
}

ARM_OWN = [
    ("Set the gripper orientation to horizontal", [O("horizontal")], ["orientation"]),
    ("Turn the tool upside down", [O("inverted")], ["orientation"]),
    ("Point the end effector straight down, then grip with 12 newtons", [O("downward"), GR(12)],
     ["orientation", "multi_step"]),
    ("Move the wrist up 10 degrees, then set the orientation to upright", [J("wrist", 10, "up"), O("upright")],
     ["orientation", "multi_step"]),
    ("Release the object", [REL], ["gripper"]),
    ("Let go of the part and raise the elbow by 30 degrees", [REL, J("elbow", 30, "up")], ["multi_step"]),
    ("Lower the shoulder 15 degrees at 5 degrees per second", [J("shoulder", 15, "down", 5)], ["speed"]),
    ("Rotate the base 0.5 radians clockwise", [J("base", 28.6479, CW)], ["units"]),
    ("Rotate the elbow by 20 degrees", [J("elbow", 20)], []),
    ("Turn the wrist a quarter turn to the left", [J("wrist", 90, CCW)], ["units"]),
    ("Spin the gripper counterclockwise 180 degrees at 45 degrees per second", [J("gripper", 180, CCW, 45)],
     ["speed"]),
    ("Twist the base joint 30 degrees anticlockwise and then release the grip", [J("base", 30, CCW), REL],
     ["multi_step"]),
    ("Rotate the waist 45 degrees to the right, extend 10 cm, then close the gripper with 20 N",
     [J("base", 45, CW), E(10), GR(20)], ["multi_step", "force"]),
    ("Extend the arm by 4 inches at 1 inch per second", [E(10.16, 2.54)], ["units", "speed"]),
    ("Extend the arm 0.1 meters", [E(10)], ["units"]),
    ("Grip the object with 2 pounds of force for 3 seconds", [GR(2 * LBF, 3)], ["force", "units"]),
    ("Grab it with five newtons for half a minute", [GR(5, 30)], ["force", "words"]),
    ("Open the gripper, extend the arm 15 centimeters and grip the cube with 8 newtons",
     [REL, E(15), GR(8)], ["multi_step", "force"]),
    ("Wave at the camera", [], ["out_of_ontology", "nothing"]),
    ("What are you holding?", [], ["nothing"]),
]

ROBOTS = {  # robot -> (evaluation file, labelled lines, own rows)
    "uav": ("uav_commands.txt", UAV_LINES, UAV_OWN),
    "robotic_arm": ("robotic_arm_commands.txt", ARM_LINES, ARM_OWN),
}


def dev_path(robot: str) -> Path:
    return HERE / "data" / f"{robot}_dev.jsonl"


def rows(robot: str, eval_lines: list[str]) -> list[dict]:
    """Every dev row of ``robot`` with its text filled in (from the evaluation file's lines)."""
    file, labelled, own = ROBOTS[robot]
    out = []
    for (first, last), (gold, tags, *also) in labelled.items():
        for line in range(first, last + 1):
            row = {"id": f"eval-{line:04d}", "source": "rosgpt_eval", "file": file, "line": line,
                   "text": eval_lines[line - 1].strip(), "gold": gold, "tags": tags}
            if also:  # "alt_hover": rule 4's other reading
                row["also_accept"] = _alt_hover(*gold)
            out.append(row)
    for i, (text, gold, tags) in enumerate(own, 1):
        out.append({"id": f"own-{i:03d}", "source": "own", "text": text, "gold": gold, "tags": tags})
    return out


def load_robot_dev(robot: str) -> list[dict]:
    """The dev rows of ``robot`` with texts; ``.missing`` counts rows left out without the evaluation data."""
    return devset.load_dev(dev_path(robot))


def main(argv: list[str]) -> int:
    bad = 0
    for robot, (file, _, _) in ROBOTS.items():
        f = devset.eval_dir() / file
        if not f.exists():
            raise SystemExit(f"{f} not found: set ROSGPT_EVAL_DIR to the ROSGPT evaluation folder")
        all_rows = rows(robot, f.read_text(encoding="utf-8").splitlines())
        problems = devset.check(all_rows, robot)
        if problems:
            print("\n".join(problems), file=sys.stderr)
            bad += 1
            continue
        text, path = devset.to_jsonl(all_rows), dev_path(robot)
        if "--check" in argv:
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                print(f"{path} is stale: run python benchmarks/robot_devsets.py", file=sys.stderr)
                bad += 1
            else:
                print(f"{path.relative_to(ROOT)}: {len(all_rows)} rows, up to date")
            continue
        path.write_text(text, encoding="utf-8")
        n_eval = sum(r["source"] == "rosgpt_eval" for r in all_rows)
        print(f"wrote {path.relative_to(ROOT)}: {len(all_rows)} rows ({n_eval} evaluation lines, "
              f"{len(all_rows) - n_eval} own)")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
