"""A differential-drive robot in pymunk, driven by twist commands (ROS REP 103 conventions).

x forward, counter-clockwise positive yaw (so "clockwise" is a negative angular velocity).
The wheels are ideal but acceleration-limited: each physics step moves the body's velocity
toward the commanded twist by at most max_accel * dt, then pymunk integrates and resolves
contacts with the static walls. Odometry is the body's pose (a perfect encoder).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pymunk

from ..world import World

__all__ = ["RobotSpec", "SimRobot", "ROBOT", "WALL"]

ROBOT, WALL = 1, 2  # pymunk collision types


@dataclass(frozen=True)
class RobotSpec:
    """Physical parameters and documented velocity limits (ROSGPT's turtlesim parser capped
    1.0 m/s and 30 deg/s; commands above a limit are clamped and the report says so)."""

    radius: float = 0.2  # m, a TurtleBot-sized base
    mass: float = 8.0  # kg
    max_linear: float = 1.0  # m/s
    max_angular_deg: float = 30.0  # deg/s
    max_accel: float = 1.0  # m/s^2
    max_ang_accel_deg: float = 180.0  # deg/s^2
    dt: float = 0.01  # s, fixed physics step (100 Hz)

    @property
    def max_angular(self) -> float:
        return math.radians(self.max_angular_deg)

    @property
    def max_ang_accel(self) -> float:
        return math.radians(self.max_ang_accel_deg)


class SimRobot:
    """The differential-drive robot in pymunk: twists in, pose and contacts out, on a fixed step."""

    def __init__(self, world: World, spec: RobotSpec | None = None, pose: tuple[float, float, float] | None = None):
        self.world, self.spec = world, spec or RobotSpec()
        self.space = pymunk.Space()
        self.space.gravity = (0, 0)
        half = world.wall_thickness / 2
        for x1, y1, x2, y2 in world.walls:
            seg = pymunk.Segment(self.space.static_body, (x1, y1), (x2, y2), half)
            seg.collision_type = WALL
            seg.friction = 0.0
            self.space.add(seg)
        for _name, pts in world.obstacles:
            poly = pymunk.Poly(self.space.static_body, pts)
            poly.collision_type = WALL
            self.space.add(poly)
        s = self.spec
        self.body = pymunk.Body(s.mass, pymunk.moment_for_circle(s.mass, 0, s.radius))
        start = world.start_place
        x, y, yaw = pose if pose is not None else (start.x, start.y, start.yaw or 0.0)
        self.body.position = (x, y)
        self.body.angle = yaw
        self.shape = pymunk.Circle(self.body, s.radius)
        self.shape.collision_type = ROBOT
        self.shape.friction = 0.0
        self.space.add(self.body, self.shape)
        self.touching = False  # in contact with a wall during the last step
        self.contacts = 0  # contact begin events since creation
        self.space.on_collision(ROBOT, WALL, begin=self._on_begin, pre_solve=self._on_touch)
        self.v = 0.0  # current forward speed (m/s), after acceleration limits
        self.w = 0.0  # current yaw rate (rad/s)
        self.time = 0.0

    def _on_begin(self, arbiter, space, data):
        self.contacts += 1
        self.touching = True

    def _on_touch(self, arbiter, space, data):
        self.touching = True

    @property
    def pose(self) -> tuple[float, float, float]:
        p = self.body.position
        return (float(p.x), float(p.y), float(self.body.angle))

    def step(self, v_cmd: float, w_cmd: float) -> None:
        """One physics step toward twist (v_cmd m/s, w_cmd rad/s)."""
        s = self.spec
        dv, dw = s.max_accel * s.dt, s.max_ang_accel * s.dt
        self.v += max(-dv, min(dv, v_cmd - self.v))
        self.w += max(-dw, min(dw, w_cmd - self.w))
        yaw = self.body.angle
        # Non-holonomic: the wheels allow no sideways motion, so velocity is set along the heading.
        self.body.velocity = (self.v * math.cos(yaw), self.v * math.sin(yaw))
        self.body.angular_velocity = self.w
        self.touching = False
        self.space.step(s.dt)
        self.time += s.dt
        if self.touching:
            # A wall stopped us: the wheels slip, the measured speed is what the body really does.
            vel = self.body.velocity
            self.v = vel.x * math.cos(yaw) + vel.y * math.sin(yaw)

    @property
    def stopped(self) -> bool:
        return abs(self.v) < 1e-3 and abs(self.w) < 1e-3
