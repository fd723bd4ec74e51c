import math

import pytest

from rosgpt_local import load_world
from rosgpt_local.sim.executor import execute_plan
from rosgpt_local.sim.robot import RobotSpec

WORLD = load_world()
FREE = (3.0, 2.0, 0.0)  # middle of the living room, facing +x, 2 m of free space ahead and behind


def move(d=None, fwd=True, v=0.5, t=None):
    p = {"linear_speed": v, "distance": d, "is_forward": fwd, "unit": "meter"}
    if t is not None:
        p["duration"] = t
    return {"action": "move", "params": p}


def rotate(a=None, cw=False, w=30, t=None):
    p = {"angular_velocity": w, "angle": a, "is_clockwise": cw, "unit": "degrees"}
    if t is not None:
        p["duration"] = t
    return {"action": "rotate", "params": p}


def goal(place):
    return {"action": "go_to_goal", "params": {"location": {"type": "str", "value": place}}}


def test_move_1m_within_2cm():
    r = execute_plan([move(1.0)], WORLD, start_pose=FREE)
    assert r.ok
    assert abs(r.final_pose[0] - 4.0) < 0.02 and abs(r.final_pose[1] - 2.0) < 0.02


def test_backward_2_5m():
    r = execute_plan([move(2.5, fwd=False)], WORLD, start_pose=(4.0, 2.0, 0.0))
    assert r.ok and abs(r.final_pose[0] - 1.5) < 0.02


@pytest.mark.parametrize("angle,cw,expected", [(90, True, -90), (90, False, 90), (450, False, 450), (720, True, -720)])
def test_rotate_within_1_degree(angle, cw, expected):
    r = execute_plan([rotate(angle, cw)], WORLD, start_pose=FREE)
    assert r.ok
    assert abs(math.degrees(r.final_pose[2]) - expected) < 1.0
    assert abs(r.steps[0].rotation_deg - expected) < 1.0


def test_duration_moves_and_turns():
    r = execute_plan([move(None, v=0.4, t=2.0), rotate(None, w=20, t=3.0)], WORLD, start_pose=FREE)
    assert r.ok
    # 2 s at 0.4 m/s, plus the acceleration ramps: 0.8 m minus a few cm
    assert 0.7 < r.steps[0].distance < 0.85
    assert 55 < r.steps[1].rotation_deg < 62


@pytest.mark.parametrize("place", ["kitchen", "living room", "bedroom", "bathroom", "dining room", "office", "docking station"])
def test_go_to_every_place_from_the_dock_without_contact(place):
    r = execute_plan([goal(place)], WORLD)
    p = WORLD.resolve(place)
    assert r.ok, r.summary()
    assert math.hypot(r.final_pose[0] - p.x, r.final_pose[1] - p.y) < 0.05
    assert r.contacts == 0 and r.min_clearance > 0.02


def test_tour_between_places_without_contact():
    places = ["kitchen", "office", "bathroom", "bedroom", "dining room", "living room", "home"]
    r = execute_plan([goal(p) for p in places], WORLD)
    assert r.ok and r.contacts == 0 and r.min_clearance > 0.02


def test_move_into_wall_is_blocked_and_skips_the_rest():
    r = execute_plan([rotate(180, True), move(5.0), move(1.0), rotate(90)], WORLD)
    assert [s.status for s in r.steps] == ["done", "blocked", "skipped", "skipped"]
    assert "contact with a wall" in r.steps[1].message
    assert "step 2 was blocked" in r.steps[2].message
    assert r.final_pose[0] > 0.05 + 0.2 - 0.01  # stopped at the wall, not through it
    assert not r.ok


def test_unknown_place_lists_known_places_and_nothing_moves():
    r = execute_plan([move(1.0), goal("garage")], WORLD)
    assert [s.status for s in r.steps] == ["skipped", "rejected"]
    assert "unknown place 'garage'" in r.steps[1].message and "kitchen" in r.steps[1].message
    assert r.final_pose == r.start_pose


@pytest.mark.parametrize("cmd,msg", [
    ({"action": "take_picture", "params": {}}, "command 1: unknown action 'take_picture'; allowed: move, rotate, go_to_goal"),
    ({"action": "move", "params": {"distance": 1, "unit": "meter"}}, "command 1 (move): missing param 'is_forward'"),
    ({"action": "move", "params": {"distance": -1, "is_forward": True}}, "distance must be a non-negative number, got -1"),
    ({"action": "move", "params": {"distance": 1, "is_forward": "yes"}}, "is_forward must be true or false"),
    ({"action": "move", "params": {"distance": 1, "is_forward": True, "unit": "feet"}}, "unit 'feet' is not allowed"),
    ({"action": "rotate", "params": {"is_clockwise": True}}, "give angle or duration"),
    ({"action": "rotate", "params": {"angle": 9, "is_clockwise": True, "colour": 1}}, "unknown param(s) ['colour']"),
    ("move", "expected an object"),
])
def test_malformed_commands_rejected_before_motion(cmd, msg):
    r = execute_plan([cmd], WORLD)
    assert r.steps[0].status == "rejected" and msg in r.steps[0].message


def test_speeds_above_limits_are_clamped_and_reported():
    r = execute_plan([move(1.0, v=5.56), rotate(90, w=90)], WORLD, start_pose=FREE)
    assert r.ok
    assert any("linear_speed 5.56 m/s is above the robot's limit 1 m/s; clamped" in w for w in r.warnings)
    assert any("angular_velocity 90 deg/s is above the robot's limit 30 deg/s" in w for w in r.warnings)
    assert r.steps[1].sim_time >= 3.0  # 90 degrees at 30 deg/s


def test_null_speed_uses_default_with_warning():
    r = execute_plan([{"action": "move", "params": {"linear_speed": None, "distance": 0.5, "is_forward": True}}],
                     WORLD, start_pose=FREE)
    assert r.ok and "using 0.5 m/s" in r.warnings[0]


def test_deterministic():
    plan = [goal("kitchen"), rotate(45, True), move(0.5), goal("office")]
    a, b = execute_plan(plan, WORLD), execute_plan(plan, WORLD)
    assert a.trajectory == b.trajectory and a.final_pose == b.final_pose


def test_timeout_is_reported():
    slow = RobotSpec(max_accel=0.02)  # accelerates so slowly that 1 m cannot finish in its 8 s timeout
    r = execute_plan([move(1.0), move(1.0)], WORLD, spec=slow, start_pose=FREE)
    assert [s.status for s in r.steps] == ["timeout", "skipped"]
    assert "within its 8 s timeout" in r.steps[0].message  # the step's own timeout, not the progress window


# -- the executor's rules are the ontology's (no table of its own) ----------------------------

def _lamp_bot(tmp_path):
    import yaml

    from rosgpt_local import load_ontology

    d = {"name": "lamp_bot", "description": "a lamp robot",
         "actions": [{"name": "dim", "description": "dim the light",
                      "params": [{"name": "seconds", "type": "quantity", "dimension": "time", "default": 1.0,
                                  "maximum": 60},
                                 {"name": "on", "type": "bool", "default": True,
                                  "words": {"true": ["on"], "false": ["off"]}}]}]}
    (tmp_path / "lamp_bot.yaml").write_text(yaml.safe_dump(d))
    return load_ontology(tmp_path / "lamp_bot.yaml")


def test_a_new_robots_ontology_reaches_the_executor_with_no_code_change(tmp_path):
    from rosgpt_local.errors import CommandRejected
    from rosgpt_local.sim.executor import validate_command

    lamp = _lamp_bot(tmp_path)
    ok = validate_command(1, {"action": "dim", "params": {"seconds": 30, "on": False}}, WORLD, lamp)
    assert ok["seconds"] == 30 and ok["on"] is False
    for cmd, msg in [({"action": "dim", "params": {"seconds": 90, "on": True}}, "above the ontology's maximum 60"),
                     ({"action": "dim", "params": {"seconds": 9}}, "missing param 'on'"),
                     ({"action": "move", "params": {"is_forward": True, "distance": 1}}, "allowed: dim")]:
        with pytest.raises(CommandRejected, match=msg):
            validate_command(1, cmd, WORLD, lamp)
    # valid in its ontology, but the ground robot's simulator has no such motion: said, nothing moves
    r = execute_plan([{"action": "dim", "params": {"seconds": 3, "on": True}}], WORLD, ontology=lamp)
    assert r.steps[0].status == "rejected" and "cannot run 'dim'" in r.steps[0].message


def _wire_variants(onto):
    """Valid commands of every action (the ontology's examples, in ROSGPT's wire form), and for
    each a set of broken ones: a param missing, an unknown one, a value out of range, a wrong const."""
    from rosgpt_local.convert import to_wire

    good = []
    for ex in onto.examples:
        cmds, _ = to_wire(onto, list(ex.steps))
        good += cmds
    assert {c["action"] for c in good} == set(onto.action_names)
    bad = []
    for c in good:
        act = onto.action(c["action"])
        for p in act.params:
            if p.name in c["params"]:
                q = {**c["params"]}
                del q[p.name]
                bad.append({"action": c["action"], "params": q})
            if p.type == "quantity" and p.maximum is not None:
                over = p.maximum * 2 + 1
                typed = {"type": "float", "value": over} if p.wire == "typed" else over
                bad.append({"action": c["action"], "params": {**c["params"], p.name: typed}})
            if p.type == "enum":
                bad.append({"action": c["action"], "params": {**c["params"], p.name: "sideways"}})
            if p.type == "const":
                bad.append({"action": c["action"], "params": {**c["params"], p.name: "furlong"}})
        bad.append({"action": c["action"], "params": {**c["params"], "colour": "red"}})
    return good, bad


@pytest.mark.parametrize("robot", ["ground_robot", "uav", "robotic_arm"])
def test_strict_executor_and_wire_schema_agree_on_every_action(robot):
    """Every command of the shipped ontology that the wire schema accepts, the strict executor
    accepts, and every one the wire schema refuses, it refuses (the lenient one may accept a
    missing speed or unit: tested below)."""
    import pydantic

    from rosgpt_local import compile_ontology, load_ontology
    from rosgpt_local.errors import CommandRejected
    from rosgpt_local.sim.executor import validate_command

    onto = load_ontology(robot)
    wire = compile_ontology(onto).wire_models
    good, bad = _wire_variants(onto)
    for c in good + bad:
        try:
            wire[c["action"]].model_validate(c)
            schema_ok = True
        except pydantic.ValidationError:
            schema_ok = False
        try:
            validate_command(1, c, WORLD, onto, strict=True)
            executor_ok = True
        except CommandRejected:
            executor_ok = False
        assert schema_ok == executor_ok, c
    assert len(bad) > 10


def test_lenient_accepts_what_gpt_writes_and_strict_does_not():
    from rosgpt_local.errors import CommandRejected
    from rosgpt_local.sim.executor import validate_command

    gpt = {"action": "move", "params": {"linear_speed": None, "distance": 1, "is_forward": True}}
    p = validate_command(1, gpt, WORLD)
    assert p["linear_speed"] == 0.5 and p["_defaulted"] == ("linear_speed",)
    with pytest.raises(CommandRejected):
        validate_command(1, gpt, WORLD, strict=True)
    bare = {"action": "go_to_goal", "params": {"location": "kitchen"}}
    assert validate_command(1, bare, WORLD)["place"].name == "kitchen"
    with pytest.raises(CommandRejected, match="location must be"):
        validate_command(1, bare, WORLD, strict=True)
