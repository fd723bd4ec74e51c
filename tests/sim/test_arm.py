"""The simulated robotic arm (sim/arm.py): each primitive within tolerances, its limits, bad plans."""

import json
import math
import subprocess
import sys

import pytest

from rosgpt_local import load_ontology
from rosgpt_local.sim.arm import ArmSpec
from rosgpt_local.sim.simulate import simulate

ARM = load_ontology("robotic_arm")
CELL = ARM.world


def typed(v, t="float"):
    return {"type": t, "value": v}


def joint(name, angle, direction, speed=30):
    return {"action": "move_joint", "params": {"joint_name": typed(name, "str"), "angle": typed(angle),
                                               "direction": typed(direction, "str"), "speed": typed(speed),
                                               "unit": "degrees", "unit_speed": "degrees/s"}}


def extend(cm, speed=5):
    return {"action": "extend_arm", "params": {"extension_length": typed(cm), "speed": typed(speed),
                                               "unit_length": "centimeters", "unit_speed": "cm/s"}}


def grip(force, duration=1):
    return {"action": "grip_object", "params": {"force": typed(force), "duration": typed(duration),
                                                "unit_force": "newtons", "unit_duration": "seconds"}}


RELEASE = {"action": "release_grip", "params": {}}


def orient(o):
    return {"action": "set_orientation", "params": {"orientation": typed(o, "str")}}


def run(*commands):
    return simulate(list(commands), ARM)


# The shoulder down 45 degrees and the wrist up 45 put the fingertips, pointing down, on the cube.
REACH = (joint("shoulder", 45, "down"), joint("wrist", 45, "up"))


def test_the_cell_is_the_ontologys_world():
    assert ARM.simulator == "robotic_arm" and CELL.name == "arm_cell"
    assert CELL.resolve("object").x == pytest.approx(0.46)


@pytest.mark.parametrize("name, direction, sign", [("shoulder", "down", -1), ("elbow", "up", 1),
                                                   ("wrist", "counterclockwise", 1), ("base", "clockwise", -1),
                                                   ("gripper", "counterclockwise", 1)])
def test_each_joint_turns_by_the_angle_in_its_direction(name, direction, sign):
    r = run(joint(name, 30, direction, speed=20))
    s = r.steps[0]
    assert r.ok, r.summary()
    start = dict(zip(("base", "shoulder", "elbow", "wrist", "gripper"), (0, 90, -90, -90, 0), strict=True))
    assert s.joints[name] == pytest.approx(start[name] + sign * 30, abs=0.3)
    for other, angle in start.items():
        if other != name:
            assert s.joints[other] == pytest.approx(angle, abs=0.5), other  # the others hold
    assert s.sim_time >= 30 / 20 - 1e-6  # the speed holds


def test_the_forearm_extends_by_the_length():
    r = run(extend(12, speed=4))
    s = r.steps[0]
    assert r.ok
    assert s.joints["extension_cm"] == pytest.approx(12, abs=0.01)
    assert s.end_pose[0] - s.start_pose[0] == pytest.approx(0.12, abs=0.005)  # the forearm points forward
    assert s.sim_time >= 12 / 4 - 1e-6


@pytest.mark.parametrize("orientation, angle", [("horizontal", 0), ("upright", 90), ("downward", -90)])
def test_set_orientation_points_the_hand(orientation, angle):
    r = run(orient(orientation))
    assert r.ok, r.summary()
    assert math.degrees(r.steps[0].end_pose[2]) == pytest.approx(angle, abs=0.5)


def test_inverted_rolls_the_hand_over():
    r = run(orient("inverted"))
    assert r.ok and r.steps[0].joints["gripper"] == pytest.approx(180, abs=0.01)


def test_grip_lift_and_release_the_object():
    r = run(*REACH, grip(10), joint("shoulder", 30, "up"), RELEASE)
    assert r.ok, r.summary()
    held, lifted, released = r.poses[3], r.poses[4], r.poses[5]
    assert held[3] and lifted[3] and not released[3]
    assert lifted[2][1] > held[2][1] + 0.1  # the cube went up with the hand
    assert released[2][1] == pytest.approx(0.02, abs=0.01)  # and fell back to the table
    assert not r.steps[2].warnings


def test_gripping_away_from_the_object_closes_on_nothing():
    r = run(joint("shoulder", 45, "down"), grip(10))
    assert r.ok and "closed on nothing" in r.steps[1].warnings[0]
    assert r.steps[1].holding is False


def test_a_grip_too_weak_for_the_object_lets_it_slip():
    weight = ArmSpec().object_mass * 9.81
    r = run(*REACH, grip(2), joint("shoulder", 30, "up"), orient("horizontal"))
    assert r.steps[2].status == "done"
    assert r.steps[3].status == "blocked" and "slipped out of the grip" in r.steps[3].message
    assert f"it weighs {weight:.1f} N" in r.steps[3].message
    assert r.steps[4].status == "skipped"


@pytest.mark.parametrize("cmd, message", [
    (joint("shoulder", 100, "up"), "the shoulder would pass its range [0, 180] degrees (at 90.0, asked +100)"),
    (extend(25), "the forearm would pass its travel of 20 cm"),
    (joint("shoulder", 80, "down", speed=60), "a link touched the table"),
])
def test_limits_block_the_step_and_the_rest_is_skipped(cmd, message):
    r = run(cmd, RELEASE)
    assert r.steps[0].status == "blocked" and message in r.steps[0].message, r.summary()
    assert r.steps[1].status == "skipped"


def test_joints_outside_their_range_do_not_move():
    r = run(joint("shoulder", 100, "up"))
    assert r.steps[0].joints["shoulder"] == pytest.approx(90, abs=0.2)


@pytest.mark.parametrize("cmd, message", [
    (joint("base", 20, "up"), "command 2 (move_joint): direction 'up': the base turns clockwise or counterclockwise"),
    (joint("knee", 20, "up"), "joint_name 'knee' is not allowed"),
    (extend(500), "extension_length 500 is above the ontology's maximum 100"),
    ({"action": "wave", "params": {}}, "unknown action 'wave'"),
])
def test_bad_commands_are_rejected_by_step_and_field_and_nothing_moves(cmd, message):
    r = run(RELEASE, cmd)
    assert r.steps[0].status == "skipped" and r.steps[1].status == "rejected"
    assert message in r.steps[1].message
    assert r.sim_time == 0


def test_execute_on_the_command_line_with_the_arm_picture(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([*REACH, grip(10), joint("shoulder", 30, "up")]))
    out = subprocess.run([sys.executable, "-m", "rosgpt_local", "execute", str(plan), "--robot", "robotic_arm",
                          "--json", "--png", str(tmp_path / "arm.png")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    rep = json.loads(out.stdout)
    assert rep["ok"] and rep["world"] == "arm_cell" and rep["steps"][2]["holding"] is True
    assert len(rep["poses"]) == 5 and len(rep["poses"][0]["points"]) == 4
    assert (tmp_path / "arm.png").stat().st_size > 20_000
