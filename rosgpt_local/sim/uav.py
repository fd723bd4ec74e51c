"""A drone in pymunk, seen from above, with its altitude as a state of its own: ROSGPT's UAV.

    report = execute_uav_plan([{"action": "fly", "params": {...}}, ...], load_world("uav_field"))

Frame: x east, y north, in metres from the world's ``geo_origin`` (latitude, longitude), which is
how "(lat, lon[, alt])" coordinates become a point: the equirectangular approximation, under
0.1 % off within the few kilometres of a field. The world's bounds are the geofence, its
obstacles are no-fly zones (at every altitude), its places are landing zones.

The body (pymunk, a 0.4 m circle) moves horizontally with an acceleration-limited velocity and
collides with the no-fly zones; altitude is integrated beside it, limited in climb and descent
rate and vertical acceleration; yaw is limited in rate. Rates above the limits are clamped, with
a warning. Per step, closed loop on the simulated state:

    navigate_to_point  straight to the point at cruise speed, climbing to its altitude on the way
    fly                compass directions in the world frame, forward/backward/left/right in the
                       drone's, up/down vertical; for the duration, or until the altitude is reached
    hover              to the altitude when given, then hold for the duration
    rotate             yaw by the angle at the angular velocity
    land               to the location when given, then down to the ground

Before anything moves, every command is checked: the ontology's rules (executor.validate_command),
then the drone's: a point or altitude above the ceiling or outside the geofence, or a ``fly``
with neither duration nor altitude, is ``rejected`` naming the step and field. In flight,
touching a no-fly zone, reaching the geofence, the ceiling or the ground is ``blocked``, and the
rest of the plan is skipped, as on the ground robot.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from itertools import pairwise

import pymunk

from .. import cancel
from ..errors import Blocked, CommandRejected, StepTimeout
from ..ontology import Ontology, load_ontology
from ..world import World
from ..geometry import wrap_angle
from .executor import PLAN_BUDGET_S, validate_command
from .report import ExecutionReport, StepResult
from .steps import check_plan, clamp, run_steps

__all__ = ["UavSpec", "SimUav", "execute_uav_plan", "to_local", "CRUISE_SPEED", "TAKEOFF_ALTITUDE"]

CRUISE_SPEED = 8.0  # m/s, navigate_to_point and land's transit
TAKEOFF_ALTITUDE = 5.0  # m: a horizontal command given on the ground climbs here first
_EARTH = 6_371_000.0  # m, mean radius
_SAMPLE_EVERY = 5  # physics steps per trajectory sample
_DRONE, _ZONE = 3, 4  # pymunk collision types


@dataclass(frozen=True)
class UavSpec:
    """A small quadcopter's limits (a DJI-class camera drone, rounded)."""

    radius: float = 0.4  # m
    mass: float = 1.5  # kg
    max_speed: float = 15.0  # m/s horizontal
    max_climb: float = 4.0  # m/s up
    max_descent: float = 3.0  # m/s down
    max_yaw_rate_deg: float = 90.0  # deg/s
    max_accel: float = 4.0  # m/s^2 horizontal
    max_vaccel: float = 2.0  # m/s^2 vertical
    ceiling: float = 300.0  # m above the take-off point
    dt: float = 0.02  # s, fixed physics step (50 Hz)


def to_local(world: World, lat: float, lon: float) -> tuple[float, float]:
    """(x east, y north) in metres from the world's geo origin."""
    lat0, lon0 = world.geo_origin or (0.0, 0.0)
    x = math.radians(lon - lon0) * math.cos(math.radians(lat0)) * _EARTH
    return x, math.radians(lat - lat0) * _EARTH


class SimUav:
    """The drone: velocity commands in (vx, vy world frame m/s, vz m/s, yaw rate rad/s), state out."""

    def __init__(self, world: World, spec: UavSpec | None = None):
        self.world, self.spec = world, spec or UavSpec()
        s = self.spec
        self.space = pymunk.Space()
        for _name, pts in world.obstacles:
            zone = pymunk.Poly(self.space.static_body, pts)
            zone.collision_type = _ZONE
            self.space.add(zone)
        self.body = pymunk.Body(s.mass, pymunk.moment_for_circle(s.mass, 0, s.radius))
        start = world.start_place
        self.body.position = (start.x, start.y)
        self.body.angle = start.yaw or 0.0
        shape = pymunk.Circle(self.body, s.radius)
        shape.collision_type = _DRONE
        self.space.add(self.body, shape)
        self.touching: str | None = None
        self.space.on_collision(_DRONE, _ZONE, begin=self._touch, pre_solve=self._touch)
        self.alt = 0.0  # m above the take-off point
        self.vz = 0.0
        self.vel = (0.0, 0.0)
        self.time = 0.0

    def _touch(self, arbiter, space, data):
        self.touching = "a no-fly zone"

    @property
    def pose(self) -> tuple[float, float, float]:
        p = self.body.position
        return (float(p.x), float(p.y), float(self.body.angle))

    def step(self, vx: float, vy: float, vz: float, wz: float) -> None:
        s = self.spec
        dv = s.max_accel * s.dt
        ex, ey = vx - self.vel[0], vy - self.vel[1]
        n = math.hypot(ex, ey)
        k = min(1.0, dv / n) if n > 0 else 0.0
        self.vel = (self.vel[0] + k * ex, self.vel[1] + k * ey)
        dz = s.max_vaccel * s.dt
        self.vz += max(-dz, min(dz, vz - self.vz))
        self.body.velocity = self.vel
        self.body.angular_velocity = wz
        self.touching = None
        self.space.step(s.dt)
        self.alt += self.vz * s.dt
        self.time += s.dt
        if self.touching:
            self.vel = tuple(self.body.velocity)


class _UavRun:
    """One plan's run: the drone, its trajectory (t, x, y, yaw, step, altitude) and the watch."""

    def __init__(self, world: World, spec: UavSpec, budget_s: float):
        self.world, self.spec = world, spec
        self.uav = SimUav(world, spec)
        self.trajectory: list[tuple] = []
        self.twists: list[tuple] = []
        self.step_index = 0
        self.budget_end = budget_s
        self._n = 0
        self.sample()

    def sample(self) -> None:
        x, y, yaw = self.uav.pose
        self.trajectory.append((self.uav.time, x, y, yaw, self.step_index, self.uav.alt))
        self.twists.append((self.uav.time, math.hypot(*self.uav.vel), self.uav.body.angular_velocity))

    def tick(self, vx: float, vy: float, vz: float, wz: float = 0.0) -> None:
        self.uav.step(vx, vy, vz, wz)
        self._n += 1
        if self._n % _SAMPLE_EVERY == 0:
            self.sample()
        self._check()

    def _check(self) -> None:
        cancel.check()
        u, s = self.uav, self.spec
        x, y, _ = u.pose
        if u.touching:
            raise Blocked(f"entered {u.touching} at ({x:.1f}, {y:.1f})")
        x0, y0, x1, y1 = self.world.bounds
        if not (x0 < x < x1 and y0 < y < y1):
            raise Blocked(f"reached the geofence at ({x:.1f}, {y:.1f})")
        if u.alt > s.ceiling + 0.5:
            raise Blocked(f"reached the ceiling of {s.ceiling:g} m")
        if u.alt < 0.0:
            u.alt, u.vz = 0.0, 0.0
            raise Blocked(f"reached the ground at ({x:.1f}, {y:.1f})")
        if u.time > self.budget_end:
            raise StepTimeout("the plan's budget of simulated time is spent")

    def hold(self) -> None:
        """Zero velocity until the drone is still (bounded): the end of every step."""
        for _ in range(int(5.0 / self.spec.dt)):
            u = self.uav
            if math.hypot(*u.vel) < 1e-3 and abs(u.vz) < 1e-3:
                break
            u.step(0.0, 0.0, 0.0, 0.0)
            u.alt = max(0.0, u.alt)  # braking a descent may not take it below the ground
        self.uav.vel, self.uav.vz = (0.0, 0.0), 0.0

    # -- motion primitives ----------------------------------------------------------------
    def _vz_to(self, target: float, rate: float | None = None) -> float:
        s, dz = self.spec, target - self.uav.alt
        top = s.max_climb if dz > 0 else s.max_descent
        top = min(top, rate) if rate else top
        return math.copysign(min(top, max(0.05, math.sqrt(2 * s.max_vaccel * 0.8 * abs(dz)))), dz)

    def climb_to(self, target: float, rate: float | None = None) -> None:
        while abs(target - self.uav.alt) > 0.02:
            self.tick(0.0, 0.0, self._vz_to(target, rate))

    def go_to(self, x: float, y: float, speed: float, alt: float | None = None) -> None:
        s = self.spec
        while True:
            px, py, _ = self.uav.pose
            d = math.hypot(x - px, y - py)
            dz = 0.0 if alt is None else alt - self.uav.alt
            if d < 0.05 and abs(dz) < 0.02:
                return
            v = min(speed, max(0.05, math.sqrt(2 * s.max_accel * 0.8 * d))) if d >= 0.05 else 0.0
            vz = self._vz_to(alt) if alt is not None and abs(dz) >= 0.02 else 0.0
            self.tick(v * (x - px) / max(d, 1e-9), v * (y - py) / max(d, 1e-9), vz)

    def for_time(self, t: float, vel, vz_of, wz: float = 0.0) -> None:
        end = self.uav.time + t
        while self.uav.time < end - 1e-9:
            vx, vy = vel()
            self.tick(vx, vy, vz_of(), wz)


def _num(v):
    return None if v is None else float(v)


def _point(where: str, text: str, world: World, spec: UavSpec, field: str):
    """'(lat, lon[, alt])' as local (x, y, alt or None); CommandRejected if unreachable."""
    vals = [float(v) for v in text.strip("() ").split(",")]
    lat, lon = vals[0], vals[1]
    if not (-90 <= lat <= 90 and -180 <= lon <= 180):
        raise CommandRejected(f"{where}: {field} ({lat:g}, {lon:g}) is not a latitude and longitude")
    x, y = to_local(world, lat, lon)
    x0, y0, x1, y1 = world.bounds
    if not (x0 < x < x1 and y0 < y < y1):
        raise CommandRejected(
            f"{where}: {field} ({lat:g}, {lon:g}) is {math.hypot(x, y) / 1000:.1f} km from the field's origin, "
            f"outside the geofence ({x1 - x0:g} x {y1 - y0:g} m)"
        )
    alt = vals[2] if len(vals) > 2 else None
    _altitude(where, alt, spec, field + " altitude")
    return x, y, alt


def _altitude(where: str, alt, spec: UavSpec, field: str = "altitude") -> None:
    if alt is not None and alt > spec.ceiling:
        raise CommandRejected(f"{where}: {field} {alt:g} m is above the drone's ceiling of {spec.ceiling:g} m")


def _check(i: int, cmd, world: World, onto: Ontology, spec: UavSpec) -> dict:
    """The ontology's checks, then the drone's; the params as the handlers use them."""
    p = validate_command(i, cmd, world, onto)
    where = f"command {i} ({cmd['action']})"
    a = cmd["action"]
    if a == "navigate_to_point":
        p["_point"] = _point(where, p["coordinates"], world, spec, "coordinates")
    elif a == "land" and p.get("location") is not None:
        p["_point"] = _point(where, p["location"], world, spec, "location")
    if a in ("fly", "hover"):
        _altitude(where, _num(p.get("altitude")), spec)
    if a == "fly" and p.get("duration") is None and p.get("altitude") is None:
        raise CommandRejected(f"{where}: give duration or altitude: otherwise the drone would fly on forever")
    if a == "rotate" and p.get("angle") is None:
        raise CommandRejected(f"{where}: give angle")
    return p


_COMPASS = {"north": math.pi / 2, "south": -math.pi / 2, "east": 0.0, "west": math.pi}
_BODY = {"forward": 0.0, "backward": math.pi, "left": math.pi / 2, "right": -math.pi / 2}


def _airborne(f: _UavRun, warnings: list[str], label: str) -> None:
    if f.uav.alt < 0.5:
        warnings.append(f"{label}: on the ground; took off to {TAKEOFF_ALTITUDE:g} m first")
        f.climb_to(TAKEOFF_ALTITUDE)


def _do_fly(f: _UavRun, p: dict, warnings: list[str], label: str) -> None:
    s = f.spec
    d, alt, t = p["direction"], _num(p.get("altitude")), _num(p.get("duration"))
    speed = float(p["speed"])
    if d in ("up", "down"):
        top = s.max_climb if d == "up" else s.max_descent
        given = "speed" not in p["_defaulted"]
        rate = clamp(speed, top, "vertical speed", "m/s", warnings, label, "drone") if given else top
        if alt is not None and (alt < f.uav.alt) == (d == "up") and abs(alt - f.uav.alt) > 0.02:
            warnings.append(
                f"{label}: altitude {alt:g} m is {'below' if d == 'up' else 'above'} the drone "
                f"({f.uav.alt:.1f} m); flying {'down' if d == 'up' else 'up'} to it"
            )
        if alt is not None and t is None:
            f.climb_to(alt, rate)
        else:
            assert t is not None
            sign = 1.0 if d == "up" else -1.0
            target = alt
            f.for_time(t, lambda: (0.0, 0.0), lambda: f._vz_to(target, rate) if target is not None else sign * rate)
        return
    speed = clamp(speed, s.max_speed, "speed", "m/s", warnings, label, "drone")
    _airborne(f, warnings, label)
    if d in _COMPASS:
        heading = _COMPASS[d]
    else:
        heading = f.uav.pose[2] + _BODY[d]
    vel = (speed * math.cos(heading), speed * math.sin(heading))
    vz = (lambda: f._vz_to(alt) if abs(alt - f.uav.alt) > 0.02 else 0.0) if alt is not None else (lambda: 0.0)
    if t is None:  # to the altitude, flying on meanwhile
        assert alt is not None
        while abs(alt - f.uav.alt) > 0.02:
            f.tick(vel[0], vel[1], vz())
    else:
        f.for_time(t, lambda: vel, vz)


def _do_hover(f: _UavRun, p: dict, warnings: list[str], label: str) -> None:
    alt = _num(p.get("altitude"))
    if alt is not None:
        f.climb_to(alt)
    elif f.uav.alt < 0.5:
        warnings.append(f"{label}: on the ground, so it waits there")
    f.for_time(float(p["duration"]), lambda: (0.0, 0.0), lambda: 0.0)


def _do_rotate(f: _UavRun, p: dict, warnings: list[str], label: str) -> None:
    s = f.spec
    w = clamp(float(p["angular_velocity"]), s.max_yaw_rate_deg, "angular_velocity", "deg/s", warnings, label, "drone")
    if w <= 0:
        raise Blocked("angular_velocity is 0: the drone cannot turn")
    sign = -1.0 if p["is_clockwise"] else 1.0
    target, turned, prev = math.radians(float(p["angle"])), 0.0, f.uav.pose[2]
    while True:
        yaw = f.uav.pose[2]
        turned += sign * wrap_angle(yaw - prev)
        prev = yaw
        rem = target - turned
        if rem <= math.radians(0.1):
            f.uav.body.angular_velocity = 0.0
            return
        wc = min(math.radians(w), max(math.radians(1.0), 3.0 * rem))
        f.tick(0.0, 0.0, 0.0, sign * wc)


def _do_navigate(f: _UavRun, p: dict, warnings: list[str], label: str) -> None:
    x, y, alt = p["_point"]
    _airborne(f, warnings, label)
    f.go_to(x, y, CRUISE_SPEED, alt)


def _do_land(f: _UavRun, p: dict, warnings: list[str], label: str) -> None:
    if p.get("_point") is not None:
        x, y, _ = p["_point"]
        _airborne(f, warnings, label)
        f.go_to(x, y, CRUISE_SPEED)
    f.climb_to(0.0)
    f.uav.alt = 0.0


_HANDLERS = {
    "navigate_to_point": _do_navigate,
    "fly": _do_fly,
    "hover": _do_hover,
    "rotate": _do_rotate,
    "land": _do_land,
}


def execute_uav_plan(
    commands,
    world: World,
    spec: UavSpec | None = None,
    budget_s: float = PLAN_BUDGET_S,
    ontology: Ontology | None = None,
) -> ExecutionReport:
    """Check every command (nothing moves if one is bad), then fly them one by one."""
    spec = spec or UavSpec()
    onto = ontology or load_ontology("uav")
    t_wall = time.perf_counter()
    f = _UavRun(world, spec, budget_s)

    def check(i: int, cmd) -> dict:
        params = _check(i, cmd, world, onto, spec)
        if cmd["action"] not in _HANDLERS:
            raise CommandRejected(f"command {i} ({cmd['action']}): the simulated drone cannot run it")
        return params

    def run_one(s: StepResult, params: dict) -> None:
        f.step_index = s.index
        s.start_pose, s.start_altitude = f.uav.pose, f.uav.alt
        t0, n0 = f.uav.time, len(f.trajectory)
        try:
            _HANDLERS[s.action](f, params, s.warnings, f"step {s.index} ({s.action})")
            s.status = "done"
        except (Blocked, StepTimeout) as e:
            s.status, s.message = ("blocked" if isinstance(e, Blocked) else "timeout"), str(e)
        f.hold()
        f.sample()
        s.end_pose, s.end_altitude = f.uav.pose, f.uav.alt
        s.sim_time = f.uav.time - t0
        seg = f.trajectory[max(0, n0 - 1) :]
        s.distance = sum(math.dist(a[1:3], b[1:3]) for a, b in pairwise(seg))
        s.rotation_deg = math.degrees(sum(wrap_angle(b[3] - a[3]) for a, b in pairwise(seg)))

    start = f.uav.pose
    steps, checked = check_plan(commands, check)
    run_steps(steps, checked, run_one)
    return ExecutionReport(
        steps,
        start,
        f.uav.pose,
        f.trajectory,
        world.name,
        f.uav.time,
        time.perf_counter() - t_wall,
        0,
        math.inf,
        f.twists,
    )
