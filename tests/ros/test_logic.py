"""The ROS bridge's logic that needs no ROS: payload parsing, odometry to map poses, adapter choice."""

from __future__ import annotations

import importlib.util
import json
import math
import subprocess
import sys

import pytest

from rosgpt_local.errors import InputError
from rosgpt_local.geometry import Odom, quaternion_from_yaw, yaw_from_quaternion
from rosgpt_local.ros.adapter import make_adapter
from rosgpt_local.ros.executor_node import RosBase, _compose, parse_voice_cmd

GO = {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}


def test_parse_voice_cmd_accepts_list_single_and_wrapped():
    assert parse_voice_cmd('[{"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}]') == [GO]
    assert parse_voice_cmd('{"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}}') == [GO]
    assert parse_voice_cmd('{"commands": []}') == []
    # ROSGPT's envelope (json as JSON text), with one command, its sequence form, or none
    env = {"text": "1. go to goal: place kitchen", "json": json.dumps(GO)}
    assert parse_voice_cmd(json.dumps(env)) == [GO]
    env["json"] = json.dumps({"action": "sequence", "params": [GO, GO]})
    assert parse_voice_cmd(json.dumps(env)) == [GO, GO]
    assert parse_voice_cmd(json.dumps({"text": "", "json": '{"action": "sequence", "params": []}'})) == []
    with pytest.raises(ValueError, match="/voice_cmd: the envelope's 'json' is empty"):
        parse_voice_cmd('{"text": "I cannot do that", "json": ""}')
    with pytest.raises(ValueError, match="not JSON"):
        parse_voice_cmd("go to the kitchen")
    with pytest.raises(ValueError, match="got str"):
        parse_voice_cmd('"move"')
    with pytest.raises(ValueError, match=r"non-finite number \(nan\) at \[0\]\.params\.angle"):
        parse_voice_cmd('{"action": "rotate", "params": {"angle": NaN}}')
    with pytest.raises(ValueError, match="nested too deeply"):
        parse_voice_cmd("[" * 100000 + "]" * 100000)


def test_quaternion_round_trip_and_compose():
    for yaw in (0.0, 1.0, -2.5, math.pi * 0.99):
        assert yaw_from_quaternion(*quaternion_from_yaw(yaw)) == pytest.approx(yaw)
    x, y, a = _compose((1.0, 1.0, math.pi / 2), (2.0, 0.0, 0.1))
    assert (x, y, a) == pytest.approx((1.0, 3.0, math.pi / 2 + 0.1))


class _Clock:
    version = 1

    def now(self):
        return 0.0


def test_odometry_becomes_a_continuous_map_pose():
    base = RosBase(_Clock(), (1.0, 1.0, 0.0))
    assert base.pose == (1.0, 1.0, 0.0) and base.stopped  # no odometry yet: the origin
    yaws = [3.0, 3.1, -3.1, -3.0]  # wraps past pi: the control code needs the unwrapped angle
    for yw in yaws:
        base.on_odom(Odom(0.5, 0.0, yw, 0.2, 0.1))
    assert base.pose[2] == pytest.approx(3.0 + 0.1 + (2 * math.pi - 6.2) + 0.1)
    assert base.pose[0] == pytest.approx(1.5) and not base.stopped


def test_adapter_choice_errors_name_the_problem():
    with pytest.raises(InputError, match="unknown ROS version 3"):
        make_adapter("x", 3)
    if importlib.util.find_spec("rclpy") is None:
        with pytest.raises(InputError, match="rclpy"):
            make_adapter("x", 2)


@pytest.mark.skipif(importlib.util.find_spec("rospy") is not None, reason="rospy is importable here")
def test_cli_without_ros_is_a_usage_error():
    r = subprocess.run([sys.executable, "-m", "rosgpt_local", "ros", "executor"], capture_output=True, text=True)
    assert r.returncode == 2 and "rospy" in r.stderr and "Traceback" not in r.stderr
