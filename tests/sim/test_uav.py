"""The simulated drone (sim/uav.py): each primitive within tolerances, its limits, bad plans."""

import json
import math
import subprocess
import sys

import pytest

from rosgpt_local import load_ontology
from rosgpt_local.sim.simulate import simulate
from rosgpt_local.sim.uav import UavSpec, to_local

UAV = load_ontology("uav")
FIELD = UAV.world


def fly(*commands):
    return simulate(list(commands), UAV)


def c(action, **params):
    return {"action": action, "params": params}


def fly_params(direction, speed=5, altitude=None, duration=None):
    return dict(speed=speed, altitude=altitude, direction={"type": "str", "value": direction}, duration=duration,
                unit_speed="m/s", unit_altitude="meters", unit_duration="seconds")


def point(x, y, alt=None):
    """The '(lat, lon[, alt])' text of the local point (x east, y north)."""
    lat0, lon0 = FIELD.geo_origin
    lat = lat0 + math.degrees(y / 6_371_000.0)
    lon = lon0 + math.degrees(x / (6_371_000.0 * math.cos(math.radians(lat0))))
    return f"({lat:.7f}, {lon:.7f}" + (f", {alt:g})" if alt is not None else ")")


def test_the_field_is_the_ontologys_world_with_a_geo_frame():
    assert UAV.simulator == "uav" and FIELD.name == "uav_field"
    x, y = to_local(FIELD, FIELD.geo_origin[0] + 0.001, FIELD.geo_origin[1])
    assert abs(x) < 1e-9 and y == pytest.approx(111.19, abs=0.01)  # 0.001 deg of latitude
    x, _ = to_local(FIELD, FIELD.geo_origin[0], FIELD.geo_origin[1] + 0.001)
    assert x == pytest.approx(111.19 * math.cos(math.radians(FIELD.geo_origin[0])), abs=0.01)


def test_climbing_to_an_altitude():
    r = fly(c("fly", **fly_params("up", altitude=50)))
    s = r.steps[0]
    assert r.ok, r.summary()
    assert s.end_altitude == pytest.approx(50, abs=0.05)
    assert math.dist(s.end_pose[:2], s.start_pose[:2]) < 0.05
    assert s.sim_time >= 50 / UavSpec().max_climb  # the climb rate holds
    assert max(p[5] for p in r.trajectory) <= 50.1  # no overshoot


def test_flying_north_for_a_duration_from_the_ground_takes_off_first():
    r = fly(c("fly", **fly_params("north", speed=5, duration=10)))
    s = r.steps[0]
    assert r.ok and any("took off" in w for w in s.warnings)
    dx, dy = s.end_pose[0] - s.start_pose[0], s.end_pose[1] - s.start_pose[1]
    assert dy == pytest.approx(50, abs=1.0) and abs(dx) < 0.05  # 5 m/s for 10 s, ramps included
    assert s.end_altitude == pytest.approx(5, abs=0.05)


def test_body_directions_follow_the_heading_and_rotation_is_exact():
    r = fly(c("fly", **fly_params("up", altitude=10)),
            c("rotate", angular_velocity=30, angle=90, is_clockwise=True, unit="degrees"),
            c("fly", **fly_params("forward", speed=4, duration=5)))
    assert r.ok, r.summary()
    assert r.steps[1].rotation_deg == pytest.approx(-90, abs=0.5)
    assert r.steps[1].sim_time >= 3.0  # 90 degrees at 30 deg/s
    s = r.steps[2]  # it faced north, turned right: forward is east
    assert s.end_pose[0] - s.start_pose[0] == pytest.approx(20, abs=1.0)
    assert abs(s.end_pose[1] - s.start_pose[1]) < 0.1


def test_hover_holds_its_place_at_the_altitude():
    r = fly(c("hover", duration={"type": "float", "value": 10}, altitude={"type": "float", "value": 20},
              unit_duration="seconds", unit_altitude="meters"))
    s = r.steps[0]
    assert r.ok
    assert s.end_altitude == pytest.approx(20, abs=0.05) and s.sim_time >= 10
    assert math.dist(s.end_pose[:2], s.start_pose[:2]) < 0.01


def test_navigate_to_a_point_and_land_at_a_location():
    r = fly(c("navigate_to_point", coordinates={"type": "tuple", "value": point(200, -100, 30)}),
            c("land", location={"type": "tuple", "value": point(-50, 80)}))
    assert r.ok, r.summary()
    nav, land = r.steps
    assert math.dist(nav.end_pose[:2], (200, -100)) < 0.1 and nav.end_altitude == pytest.approx(30, abs=0.05)
    assert math.dist(land.end_pose[:2], (-50, 80)) < 0.1 and land.end_altitude == 0.0
    assert nav.sim_time >= math.hypot(200, 100) / 8.0  # the cruise speed holds


def test_speeds_above_the_limits_are_clamped_with_a_warning():
    r = fly(c("fly", **fly_params("east", speed=30, duration=4)))
    s = r.steps[0]
    assert r.ok and any("above the drone's limit 15 m/s" in w for w in s.warnings)
    assert max(v for _, v, _ in r.twists) <= 15.0 + 1e-6


@pytest.mark.parametrize("cmd, message", [
    (c("fly", **fly_params("up", altitude=500)), "command 2 (fly): altitude 500 m is above the drone's ceiling"),
    (c("navigate_to_point", coordinates={"type": "tuple", "value": "(40.7128, -74.006)"}),
     "command 2 (navigate_to_point): coordinates (40.7128, -74.006) is"),
    (c("fly", **fly_params("north")), "command 2 (fly): give duration or altitude"),
    (c("land", location={"type": "tuple", "value": "(95, 10)"}), "is not a latitude and longitude"),
    (c("fly", **{**fly_params("sideways", duration=3)}), "direction 'sideways' is not allowed"),
    (c("teleport"), "unknown action 'teleport'"),
])
def test_bad_commands_are_rejected_by_step_and_field_and_nothing_moves(cmd, message):
    r = fly(c("hover", duration=5, altitude=None), cmd)
    assert r.steps[0].status == "skipped" and r.steps[1].status == "rejected"
    assert message in r.steps[1].message
    assert r.trajectory[-1][1:3] == r.trajectory[0][1:3] and r.sim_time == 0


@pytest.mark.parametrize("cmd, message", [
    (c("fly", **fly_params("east", speed=10, duration=60)), "entered a no-fly zone"),  # the hospital is at x 250
    (c("fly", **fly_params("west", speed=15, duration=120)), "reached the geofence"),
    (c("fly", **fly_params("down", speed=3, duration=20)), "reached the ground"),
])
def test_no_fly_zones_the_geofence_and_the_ground_block_the_step(cmd, message):
    start = c("navigate_to_point", coordinates={"type": "tuple", "value": point(0, 320, 20)})
    r = fly(start, cmd, c("hover", duration=5, altitude=None))
    assert r.steps[0].status == "done"
    assert r.steps[1].status == "blocked" and message in r.steps[1].message, r.summary()
    assert r.steps[2].status == "skipped"
    assert all(p[5] >= 0 for p in r.trajectory)


def test_execute_on_the_command_line_with_the_uav_picture(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([c("fly", **fly_params("up", altitude=30)),
                                c("fly", **fly_params("north", speed=8, duration=20)),
                                c("land")]))
    out = subprocess.run([sys.executable, "-m", "rosgpt_local", "execute", str(plan), "--robot", "uav", "--json",
                          "--png", str(tmp_path / "uav.png")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    rep = json.loads(out.stdout)
    assert rep["ok"] and rep["world"] == "uav_field"
    assert rep["steps"][2]["end_altitude"] == 0 and len(rep["trajectory"][0]) == 6
    assert (tmp_path / "uav.png").stat().st_size > 20_000
