"""The planner (A* on the inflated grid) and the pymunk robot, each on its own."""

import math

import pytest

from rosgpt_local import load_world
from rosgpt_local.errors import NoPathError
from rosgpt_local.sim.planner import GridPlanner, segment_distance
from rosgpt_local.sim.robot import RobotSpec, SimRobot

WORLD = load_world()
RADIUS = RobotSpec().radius


def _clearance(x, y):
    w = WORLD.walls
    import numpy as np

    a = np.array(w, dtype=float)
    return float((segment_distance(x, y, a[:, 0], a[:, 1], a[:, 2], a[:, 3]) - WORLD.wall_thickness / 2).min())


@pytest.mark.parametrize("goal", ["kitchen", "office", "bedroom", "bathroom"])
def test_a_path_joins_start_and_goal_and_every_leg_keeps_off_the_walls(goal):
    planner = GridPlanner(WORLD, RADIUS)
    start, place = WORLD.resolve("docking station"), WORLD.resolve(goal)
    path = planner.plan((start.x, start.y), (place.x, place.y))
    assert path[0] == (start.x, start.y) and path[-1] == (place.x, place.y)
    for (x0, y0), (x1, y1) in zip(path, path[1:], strict=False):
        n = max(2, int(math.hypot(x1 - x0, y1 - y0) / 0.02))
        for k in range(n + 1):   # sample each leg every 2 cm: the robot's body never meets a wall
            x, y = x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n
            assert _clearance(x, y) > RADIUS, (goal, x, y)


def test_a_goal_inside_an_obstacle_has_no_path():
    planner = GridPlanner(WORLD, RADIUS)
    name, poly = WORLD.obstacles[1]
    assert name == "bed"
    xs, ys = [p[0] for p in poly], [p[1] for p in poly]
    inside = ((min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2 + 0.25)   # over a metre from free floor
    with pytest.raises(NoPathError, match="inside or against a wall"):
        planner.plan((1.0, 1.0), inside)


def test_the_path_is_short():
    """No detours: within 40 % of the straight line for a goal in the next room."""
    planner = GridPlanner(WORLD, RADIUS)
    a, b = WORLD.resolve("living room"), WORLD.resolve("dining room")
    path = planner.plan((a.x, a.y), (b.x, b.y))
    length = sum(math.hypot(q[0] - p[0], q[1] - p[1]) for p, q in zip(path, path[1:], strict=False))
    assert length < 1.4 * math.hypot(b.x - a.x, b.y - a.y)


def test_the_robot_accelerates_within_its_limit_and_drives_straight():
    spec = RobotSpec()
    r = SimRobot(WORLD, spec, (3.0, 2.0, 0.0))
    speeds = []
    for _ in range(100):   # 1 s at full command
        r.step(spec.max_linear, 0.0)
        speeds.append(r.v)
    accel = [(b - a) / spec.dt for a, b in zip(speeds, speeds[1:], strict=False)]
    assert max(accel) <= spec.max_accel + 1e-6
    x, y, yaw = r.pose
    assert x > 3.3 and abs(y - 2.0) < 1e-3 and abs(yaw) < 1e-3 and r.time == pytest.approx(1.0)


def test_the_robot_turns_counterclockwise_for_a_positive_yaw_rate():
    spec = RobotSpec()
    r = SimRobot(WORLD, spec, (3.0, 2.0, 0.0))
    for _ in range(300):
        r.step(0.0, spec.max_angular)
    assert 0 < r.pose[2] < math.radians(spec.max_angular_deg * 3) + 1e-6
    assert r.pose[:2] == pytest.approx((3.0, 2.0), abs=1e-3)


def test_the_robot_stops_at_a_wall_and_says_so():
    r = SimRobot(WORLD, RobotSpec(), (11.5, 4.0, 0.0))   # facing the right outer wall, 0.5 m away
    touched = False
    for _ in range(300):
        r.step(1.0, 0.0)
        touched |= r.touching
    assert touched and r.contacts >= 1
    assert r.pose[0] < 12.0 - RobotSpec().radius + 0.02   # not through the wall


def test_a_stopped_robot_reports_stopped():
    r = SimRobot(WORLD, RobotSpec(), (3.0, 2.0, 0.0))
    assert r.stopped
    r.step(1.0, 0.0)
    assert not r.stopped
