"""A planar robotic arm in pymunk, seen from the side: ROSGPT's robotic arm, executed.

    report = execute_arm_plan([{"action": "move_joint", "params": {...}}, ...], load_world("arm_cell"))

Frame: x forward, y up, metres; the shoulder sits on the base at the world's start place. Three
links - upper arm, a telescoping forearm, the hand with its gripper - are pymunk bodies under
gravity, joined by pivot joints; each joint has a motor (a torque limit: ``ArmSpec``) and a
rotary limit joint (its range). The controller sets motor rates on the simulated state, closed
loop, ramping down near the target. Two joints turn about the arm's own axis and are states
beside the physics: the base (yaw, about the vertical) and the gripper (roll). The object is a
pymunk box on the table at the world's ``object`` place; gripping it joins it to the hand with a
joint whose strength is what the grip force holds (friction ``GRIP_FRICTION`` x 2 fingers), so an
object too heavy for the force slips. Per step:

    move_joint       one joint by the angle, at the speed: up/counterclockwise is positive
                     (the side view's counterclockwise), down/clockwise negative
    extend_arm       the forearm out by the length, at the speed
    grip_object      close the fingers for the duration; the object is held if it is between them
    release_grip     open the fingers; the object falls
    set_orientation  the wrist turns the hand to point forward (horizontal), up (upright), down
                     (downward), or horizontal and rolled over (inverted)

Every command is checked first (sim/steps.py): the ontology's rules, then the arm's (the base
and the gripper turn clockwise or counterclockwise only). A move past a joint's range, an
extension past the forearm's travel, an orientation the wrist cannot reach is ``blocked`` before
the joint moves; a link touching the table, a joint that makes no progress (its torque is not
enough) or an object that slips out of the grip is ``blocked`` where it happens.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import pymunk

from .. import cancel
from ..errors import Blocked, CommandRejected, StepTimeout
from ..ontology import Ontology, load_ontology
from ..world import World
from .executor import PLAN_BUDGET_S, validate_command
from .report import ExecutionReport, StepResult
from .steps import check_plan, clamp, run_steps

__all__ = ["ArmSpec", "SimArm", "execute_arm_plan", "GRIP_FRICTION", "JOINTS"]

GRIP_FRICTION = 0.6  # finger pad friction coefficient
JOINTS = ("base", "shoulder", "elbow", "wrist", "gripper")
_SAMPLE_EVERY = 5
_ARM, _TABLE, _OBJECT = 5, 6, 7
_G = 9.81


@dataclass(frozen=True)
class ArmSpec:
    """A desktop arm's geometry and limits (degrees, metres, newton-metres)."""

    upper: float = 0.35  # m, shoulder to elbow
    forearm: float = 0.30  # m, elbow to wrist, retracted
    travel: float = 0.20  # m, the forearm's telescoping range
    hand: float = 0.10  # m, wrist to fingertips
    masses: tuple[float, float, float] = (1.2, 0.8, 0.4)  # kg: upper arm, forearm, hand
    limits: tuple[tuple[float, float], ...] = ((-180, 180), (0, 180), (-160, 160), (-120, 120), (-180, 180))
    torque: tuple[float, float, float] = (40.0, 25.0, 8.0)  # N m: shoulder, elbow, wrist motors
    max_speed: float = 90.0  # deg/s, every joint
    max_accel: float = 180.0  # deg/s^2
    max_extend_speed: float = 10.0  # cm/s
    max_force: float = 50.0  # N, the gripper
    start: tuple[float, float, float] = (90.0, -90.0, -90.0)  # shoulder, elbow, wrist (relative, deg)
    object_mass: float = 0.5  # kg
    object_size: float = 0.04  # m, a cube
    dt: float = 0.005  # s (200 Hz: stiff joints want a short step)


def _limit(spec: ArmSpec, joint: str) -> tuple[float, float]:
    return spec.limits[JOINTS.index(joint)]


class SimArm:
    """The arm's bodies, joints and motors; joint angles in degrees, relative to the link before."""

    def __init__(self, world: World, spec: ArmSpec | None = None):
        self.world, self.spec = world, spec or ArmSpec()
        s = self.spec
        self.space = pymunk.Space()
        self.space.gravity = (0, -_G)
        self.space.iterations = 30
        x0, y0, x1, _ = world.bounds
        floor = pymunk.Segment(self.space.static_body, (x0, 0.0), (x1, 0.0), 0.005)
        floor.collision_type, floor.friction = _TABLE, 0.8
        self.space.add(floor)
        for _name, pts in world.obstacles:
            block = pymunk.Poly(self.space.static_body, pts)
            block.collision_type, block.friction = _TABLE, 0.8
            self.space.add(block)
        base = world.start_place
        self.shoulder_at = (base.x, base.y)
        self.yaw = 0.0  # base, deg
        self.roll = 0.0  # gripper, deg
        self.extension = 0.0  # m
        no_self = pymunk.ShapeFilter(group=1)
        lengths = (s.upper, s.forearm, s.hand)
        self.links: list[pymunk.Body] = []
        self._shapes: list[pymunk.Segment] = []
        for length, mass in zip(lengths, s.masses, strict=True):
            body = pymunk.Body(mass, pymunk.moment_for_segment(mass, (0, 0), (length, 0), 0.02))
            shape = pymunk.Segment(body, (0, 0), (length, 0), 0.015)
            shape.filter, shape.collision_type = no_self, _ARM
            self.space.add(body, shape)
            self.links.append(body)
            self._shapes.append(shape)
        self._place(s.start)
        parents = [self.space.static_body, self.links[0], self.links[1]]
        anchors = [self.shoulder_at, (s.upper, 0), (s.forearm, 0)]
        self.pivots, self.motors = [], []
        for i, (a, anchor) in enumerate(zip(parents, anchors, strict=True)):
            b = self.links[i]
            pivot = pymunk.PivotJoint(a, b, anchor, (0, 0))
            lo, hi = _limit(s, JOINTS[i + 1])
            rot = pymunk.RotaryLimitJoint(a, b, math.radians(lo), math.radians(hi))
            motor = pymunk.SimpleMotor(a, b, 0.0)
            motor.max_force = s.torque[i]
            self.space.add(pivot, rot, motor)
            self.pivots.append(pivot)
            self.motors.append(motor)
        self.object = self._add_object()
        self.hold = [s.start[0], s.start[1], s.start[2]]  # where each motor keeps its joint
        self.grip: pymunk.PivotJoint | None = None
        self.grip_force = 0.0
        self.touching: str | None = None
        self.space.on_collision(_ARM, _TABLE, begin=self._touch, pre_solve=self._touch)
        self.time = 0.0

    def _touch(self, arbiter, space, data):
        self.touching = "the table"

    def _add_object(self) -> pymunk.Body:
        s = self.spec
        place = self.world.resolve("object")
        body = pymunk.Body(s.object_mass, pymunk.moment_for_box(s.object_mass, (s.object_size, s.object_size)))
        body.position = (place.x, place.y)
        shape = pymunk.Poly.create_box(body, (s.object_size, s.object_size))
        shape.collision_type, shape.friction = _OBJECT, 0.8
        shape.filter = pymunk.ShapeFilter(group=1)  # the fingers close around it, not into it
        self.space.add(body, shape)
        return body

    def _place(self, rel: tuple[float, float, float]) -> None:
        """Put the links at relative joint angles ``rel`` (deg), with no motion."""
        s = self.spec
        x, y = self.shoulder_at
        absolute = 0.0
        for body, angle, length in zip(self.links, rel, (s.upper, s.forearm + self.extension, s.hand), strict=True):
            absolute += math.radians(angle)
            body.position, body.angle = (x, y), absolute
            body.velocity, body.angular_velocity = (0, 0), 0.0
            x, y = x + length * math.cos(absolute), y + length * math.sin(absolute)

    # -- state --------------------------------------------------------------------------------
    def joint(self, name: str) -> float:
        """A joint's angle in degrees (relative to the link before; base and gripper: their state)."""
        if name == "base":
            return self.yaw
        if name == "gripper":
            return self.roll
        i = JOINTS.index(name) - 1
        before = self.links[i - 1].angle if i > 0 else 0.0
        return math.degrees(self.links[i].angle - before)

    def points(self) -> list[tuple[float, float]]:
        """Shoulder, elbow, wrist, fingertips."""
        s = self.spec
        pts = [self.shoulder_at]
        for body, length in zip(self.links, (s.upper, s.forearm + self.extension, s.hand), strict=True):
            tip = body.local_to_world((length, 0))
            pts.append((float(tip.x), float(tip.y)))
        return pts

    @property
    def hand_angle(self) -> float:
        return math.degrees(self.links[2].angle)

    @property
    def pose(self) -> tuple[float, float, float]:
        x, y = self.points()[-1]
        return (float(x), float(y), math.radians(self.hand_angle))

    def step(self, moving: int | None = None, rate: float = 0.0) -> None:
        """One physics step: motor ``moving`` (0 shoulder, 1 elbow, 2 wrist) at ``rate`` deg/s
        relative; the others hold their joints where they were left (a stiff P loop on the rate)."""
        for i, motor in enumerate(self.motors):
            if i == moving:
                w = rate
            else:
                w = max(-30.0, min(30.0, 20.0 * (self.hold[i] - self.joint(JOINTS[i + 1]))))
            motor.rate = -math.radians(w)  # chipmunk drives b.w - a.w toward -rate
        self.touching = None
        self.space.step(self.spec.dt)
        self.time += self.spec.dt

    def set_extension(self, e: float) -> None:
        """Slide the forearm's inner part out to ``e`` metres: the hand (and a held object) moves
        with the wrist along the forearm, as a telescope's lead screw moves it."""
        s = self.spec
        d = e - self.extension
        fore = self.links[1]
        shift = (d * math.cos(fore.angle), d * math.sin(fore.angle))
        moved = [self.links[2]] + ([self.object] if self.grip is not None else [])
        for body in moved:
            body.position = (body.position.x + shift[0], body.position.y + shift[1])
        self.extension = e
        self.pivots[2].anchor_a = (s.forearm + e, 0)
        self._shapes[1].unsafe_set_endpoints((0, 0), (s.forearm + e, 0))

    def gripped(self) -> bool:
        return self.grip is not None


class _ArmRun:
    """One plan's run: the arm, the tip's trajectory (t, x, y, hand angle, step), link poses."""

    def __init__(self, world: World, spec: ArmSpec, budget_s: float):
        self.world, self.spec = world, spec
        self.arm = SimArm(world, spec)
        self.trajectory: list[tuple] = []
        self.poses: list[tuple] = []
        self.step_index = 0
        self.budget_end = budget_s
        self._n = 0
        self.sample()
        self.pose_snapshot()

    def sample(self) -> None:
        x, y, a = self.arm.pose
        self.trajectory.append((self.arm.time, x, y, a, self.step_index))

    def pose_snapshot(self) -> None:
        obj = self.arm.object.position
        self.poses.append((self.step_index, self.arm.points(), (float(obj.x), float(obj.y)), self.arm.gripped()))

    def tick(self, moving: int | None = None, rate: float = 0.0) -> None:
        self.arm.step(moving, rate)
        self._n += 1
        if self._n % _SAMPLE_EVERY == 0:
            self.sample()
        cancel.check()
        a = self.arm
        if a.touching:
            x, y = a.points()[-1]
            raise Blocked(f"a link touched {a.touching} (fingertips at ({x:.3f}, {y:.3f}))")
        if a.grip is not None:
            tip = a.links[2].local_to_world((self.spec.hand, 0))
            if math.dist(tip, a.object.position) > 0.03:
                a.space.remove(a.grip)
                a.grip = None
                raise Blocked(
                    f"the object slipped out of the grip: {a.grip_force:g} N holds "
                    f"{2 * GRIP_FRICTION * a.grip_force:.1f} N, it weighs {self.spec.object_mass * _G:.1f} N"
                )
        if a.time > self.budget_end:
            raise StepTimeout("the plan's budget of simulated time is spent")

    def settle(self, seconds: float = 0.3) -> None:
        for _ in range(int(seconds / self.spec.dt)):
            self.tick()

    def turn(self, joint: str, delta: float, speed: float) -> None:
        """Turn ``joint`` by ``delta`` degrees at up to ``speed`` deg/s, closed loop."""
        s, a = self.spec, self.arm
        lo, hi = _limit(s, joint)
        now = a.joint(joint)
        target = now + delta
        if not lo - 1e-6 <= target <= hi + 1e-6:
            raise Blocked(f"the {joint} would pass its range [{lo:g}, {hi:g}] degrees (at {now:.1f}, asked {delta:+g})")
        if joint in ("base", "gripper"):  # states beside the physics: rate-limited, exact
            t = abs(delta) / speed
            steps = max(1, int(t / s.dt))
            for k in range(1, steps + 1):
                value = now + delta * k / steps
                if joint == "base":
                    a.yaw = value
                else:
                    a.roll = value
                self.tick()
            return
        i = JOINTS.index(joint) - 1
        deadline = a.time + abs(delta) / speed * 1.5 + 3.0
        window, window_angle = a.time, now
        while True:
            rem = target - a.joint(joint)
            if abs(rem) <= 0.1:
                a.hold[i] = target
                return
            w = math.copysign(min(speed, max(2.0, math.sqrt(2 * s.max_accel * 0.8 * abs(rem)))), rem)
            self.tick(i, w)
            if a.time - window >= 1.0:
                if abs(a.joint(joint) - window_angle) < 0.2:
                    a.hold[i] = a.joint(joint)
                    raise Blocked(
                        f"the {joint} makes no progress at {a.joint(joint):.1f} degrees: "
                        f"its motor's {s.torque[i]:g} N m cannot move the load"
                    )
                window, window_angle = a.time, a.joint(joint)
            if a.time > deadline:
                a.hold[i] = a.joint(joint)
                raise StepTimeout(f"the {joint} did not reach {target:.1f} degrees in time")


def _check(i: int, cmd, world: World, onto: Ontology) -> dict:
    p = validate_command(i, cmd, world, onto)
    where = f"command {i} ({cmd['action']})"
    if cmd["action"] == "move_joint":
        if p["joint_name"] in ("base", "gripper") and p["direction"] in ("up", "down"):
            raise CommandRejected(
                f"{where}: direction {p['direction']!r}: the {p['joint_name']} turns clockwise or counterclockwise"
            )
    if cmd["action"] == "set_orientation" and p.get("orientation") is None:
        raise CommandRejected(f"{where}: give orientation")
    return p


def _do_move_joint(c: _ArmRun, p: dict, warnings: list[str], label: str) -> None:
    speed = clamp(float(p["speed"]), c.spec.max_speed, "speed", "deg/s", warnings, label, "arm")
    if speed <= 0:
        raise Blocked("speed is 0: the joint cannot move")
    sign = 1.0 if p["direction"] in ("up", "counterclockwise") else -1.0
    c.turn(p["joint_name"], sign * float(p["angle"]), speed)


def _do_extend(c: _ArmRun, p: dict, warnings: list[str], label: str) -> None:
    s, a = c.spec, c.arm
    length = float(p["extension_length"]) / 100.0  # the wire unit is centimeters
    speed = clamp(float(p["speed"]), s.max_extend_speed, "speed", "cm/s", warnings, label, "arm") / 100.0
    if speed <= 0:
        raise Blocked("speed is 0: the forearm cannot extend")
    target = a.extension + length
    if target > s.travel + 1e-9:
        raise Blocked(
            f"the forearm would pass its travel of {s.travel * 100:g} cm "
            f"(extended {a.extension * 100:.1f} cm, asked {length * 100:g} more)"
        )
    start = a.extension
    n = max(1, int(length / speed / s.dt))
    for k in range(1, n + 1):
        a.set_extension(start + length * k / n)
        c.tick()


def _between_fingers(c: _ArmRun) -> bool:
    a = c.arm
    tip = a.links[2].local_to_world((c.spec.hand, 0))
    return math.dist(tip, a.object.position) <= c.spec.object_size * 0.75 and abs(a.yaw) < 3.0


def _do_grip(c: _ArmRun, p: dict, warnings: list[str], label: str) -> None:
    s, a = c.spec, c.arm
    force = clamp(float(p["force"]), s.max_force, "force", "N", warnings, label, "arm")
    duration = float(p["duration"])
    for _ in range(max(1, int(duration / s.dt))):
        c.tick()
    if a.grip is not None:
        a.grip_force = force
        a.grip.max_force = 2 * GRIP_FRICTION * force
        warnings.append(f"{label}: already holding the object; grip force now {force:g} N")
    elif _between_fingers(c):
        tip = a.links[2].local_to_world((s.hand, 0))
        a.grip = pymunk.PivotJoint(a.links[2], a.object, (float(tip.x), float(tip.y)))
        a.grip.max_force = 2 * GRIP_FRICTION * force
        a.grip_force = force
        a.space.add(a.grip)
    else:
        warnings.append(f"{label}: closed on nothing: the object is not between the fingers")
    c.settle()


def _do_release(c: _ArmRun, p: dict, warnings: list[str], label: str) -> None:
    a = c.arm
    if a.grip is None:
        warnings.append(f"{label}: nothing to release")
    else:
        a.space.remove(a.grip)
        a.grip = None
    c.settle(1.0)  # the object falls


_ORIENT = {"horizontal": 0.0, "upright": 90.0, "downward": -90.0, "inverted": 0.0}


def _do_orient(c: _ArmRun, p: dict, warnings: list[str], label: str) -> None:
    a, s = c.arm, c.spec
    o = p["orientation"]
    want = _ORIENT[o]
    lo, hi = _limit(s, "wrist")
    base = (want - a.hand_angle + 180.0) % 360.0 - 180.0
    turns = [d for d in (base, base + 360.0, base - 360.0) if lo <= a.joint("wrist") + d <= hi]
    if not turns:
        raise Blocked(
            f"the wrist cannot point the hand {o} from this pose: it would need "
            f"{a.joint('wrist') + base:.0f} degrees, its range is [{lo:g}, {hi:g}]"
        )
    delta = min(turns, key=abs)
    c.turn("wrist", delta, s.max_speed / 2)
    roll = 180.0 if o == "inverted" else 0.0
    if abs(roll - a.roll) > 1e-9:
        c.turn("gripper", roll - a.roll, s.max_speed / 2)


_HANDLERS = {
    "move_joint": _do_move_joint,
    "extend_arm": _do_extend,
    "grip_object": _do_grip,
    "release_grip": _do_release,
    "set_orientation": _do_orient,
}


def execute_arm_plan(
    commands,
    world: World,
    spec: ArmSpec | None = None,
    budget_s: float = PLAN_BUDGET_S,
    ontology: Ontology | None = None,
) -> ExecutionReport:
    """Check every command (nothing moves if one is bad), then run them one by one."""
    spec = spec or ArmSpec()
    onto = ontology or load_ontology("robotic_arm")
    t_wall = time.perf_counter()
    c = _ArmRun(world, spec, budget_s)

    def check(i: int, cmd) -> dict:
        params = _check(i, cmd, world, onto)
        if cmd["action"] not in _HANDLERS:
            raise CommandRejected(f"command {i} ({cmd['action']}): the simulated arm cannot run it")
        return params

    def run_one(s: StepResult, params: dict) -> None:
        c.step_index = s.index
        s.start_pose = c.arm.pose
        t0, n0 = c.arm.time, len(c.trajectory)
        a0 = c.arm.hand_angle
        try:
            _HANDLERS[s.action](c, params, s.warnings, f"step {s.index} ({s.action})")
            s.status = "done"
        except (Blocked, StepTimeout) as e:
            s.status, s.message = ("blocked" if isinstance(e, Blocked) else "timeout"), str(e)
        c.sample()
        c.pose_snapshot()
        s.end_pose = c.arm.pose
        s.sim_time = c.arm.time - t0
        seg = c.trajectory[max(0, n0 - 1) :]
        s.distance = sum(math.dist(p[1:3], q[1:3]) for p, q in zip(seg, seg[1:], strict=False))
        s.rotation_deg = c.arm.hand_angle - a0
        s.joints = {j: round(c.arm.joint(j), 2) for j in JOINTS} | {"extension_cm": round(c.arm.extension * 100, 2)}
        s.holding = c.arm.gripped()

    start = c.arm.pose
    steps, checked = check_plan(commands, check)
    run_steps(steps, checked, run_one)
    return ExecutionReport(
        steps,
        start,
        c.arm.pose,
        c.trajectory,
        world.name,
        c.arm.time,
        time.perf_counter() - t_wall,
        0,
        math.inf,
        [],
        poses=c.poses,
    )
