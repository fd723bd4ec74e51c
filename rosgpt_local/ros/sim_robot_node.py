"""Our pymunk robot as a ROS base: subscribes ``cmd_vel``, publishes ``odom`` and a TF-free ``pose``.

Behaves as a real differential-drive base would, so the whole ROS pipeline runs without hardware:
physics at a fixed 100 Hz paced to the wall clock, the same acceleration limits as the simulator,
a command timeout (no twist for ``_cmd_timeout`` seconds, default 0.5, means stop, as real bases
do), ``odom`` (nav_msgs/Odometry) starting at (0, 0, 0) where the robot is switched on, and ``pose``
(geometry_msgs/Pose2D) in the world file's map coordinates, the ground truth for tests and viewers.
"""

from __future__ import annotations

import math
import threading
import time

from ..sim.robot import RobotSpec, SimRobot
from ..world import load_world
from ..geometry import Odom
from .adapter import RosAdapter

__all__ = ["SimRobotNode"]


class SimRobotNode:
    """Our pymunk robot as a ROS base: cmd_vel in, odometry out."""

    def __init__(self, ad: RosAdapter):
        self.ad = ad
        self.world = load_world(ad.param("world", None) or None)
        place = self.world.resolve(ad.param("start_place", self.world.start))
        self.spec = RobotSpec()
        self.robot = SimRobot(self.world, self.spec, (place.x, place.y, place.yaw or 0.0))
        self.start = self.robot.pose
        self.cmd_timeout = float(ad.param("cmd_timeout", 0.5))
        self.odom_every = max(1, round(1.0 / self.spec.dt / float(ad.param("odom_rate", 50.0))))
        self._cmd = (0.0, 0.0)
        self._cmd_at = -math.inf
        self._lock = threading.Lock()
        self._odom = ad.publisher(ad.param("odom_topic", "odom"), "odom")
        self._pose = ad.publisher(ad.param("pose_topic", "pose"), "pose2d")
        ad.subscribe(ad.param("cmd_vel_topic", "cmd_vel"), "twist", self.on_twist)
        ad.log(f"simulated base in {self.world.name} at {place.name} ({place.x}, {place.y})")

    def on_twist(self, twist) -> None:
        with self._lock:
            self._cmd, self._cmd_at = (float(twist[0]), float(twist[1])), time.monotonic()

    def _odom_now(self) -> Odom:
        x0, y0, a0 = self.start
        x, y, a = self.robot.pose
        c, s = math.cos(-a0), math.sin(-a0)
        dx, dy = x - x0, y - y0
        yaw = (a - a0 + math.pi) % (2 * math.pi) - math.pi
        return Odom(c * dx - s * dy, s * dx + c * dy, yaw, self.robot.v, self.robot.w, self.ad.now())

    def run(self) -> None:
        dt = self.spec.dt
        next_t = time.monotonic()
        n = 0
        while self.ad.ok():
            with self._lock:
                v, w = self._cmd if time.monotonic() - self._cmd_at <= self.cmd_timeout else (0.0, 0.0)
            self.robot.step(v, w)
            n += 1
            if n % self.odom_every == 0:
                self._odom(self._odom_now())
                x, y, a = self.robot.pose
                self._pose((x, y, (a + math.pi) % (2 * math.pi) - math.pi))
            next_t += dt
            delay = next_t - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            elif delay < -0.5:  # fell far behind (machine busy): do not try to catch up in a burst
                next_t = time.monotonic()
