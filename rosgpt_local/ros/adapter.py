"""The one small interface between our logic and a ROS client library.

Everything ROS-specific (rospy or rclpy, message classes, parameters, spinning) sits behind
``RosAdapter``; the nodes (translator, executor, simulated robot) only see plain Python values:

    kind      Python value                         message
    string    str                                  std_msgs/String
    twist     (v m/s, w rad/s)                     geometry_msgs/Twist (linear.x, angular.z)
    odom      Odom(x, y, yaw, v, w, stamp)         nav_msgs/Odometry
    pose2d    (x, y, theta)                        geometry_msgs/Pose2D
    turtle    Odom(...)                            turtlesim/Pose (where turtlesim is installed)

So the ROS 1 and ROS 2 implementations (ros1.py, ros2.py) are a page each, and the nodes' logic
is tested once, against a real ROS 1 graph.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol
from collections.abc import Callable

__all__ = [
    "Odom",
    "RosAdapter",
    "make_adapter",
    "yaw_from_quaternion",
    "quaternion_from_yaw",
    "fill_odometry",
    "odom_from_msg",
    "KINDS",
]

KINDS = ("string", "twist", "odom", "pose2d", "turtle")
CONTROL_KINDS = ("twist", "odom", "pose2d", "turtle")  # subscribed keep-newest-only, no Nagle delay


@dataclass(frozen=True)
class Odom:
    x: float
    y: float
    yaw: float
    v: float = 0.0
    w: float = 0.0
    stamp: float = 0.0


class RosAdapter(Protocol):
    version: int  # 1 or 2

    def param(self, name: str, default): ...
    def publisher(self, topic: str, kind: str, latch: bool = False) -> Callable[[object], None]: ...
    def subscribe(self, topic: str, kind: str, callback: Callable[[Any], None]) -> None: ...
    def now(self) -> float: ...
    def ok(self) -> bool: ...
    def sleep(self, seconds: float) -> None: ...
    def spin(self) -> None: ...
    def on_shutdown(self, fn: Callable[[], None]) -> None: ...
    def log(self, msg: str) -> None: ...
    def shutdown(self) -> None: ...


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """The yaw (radians) of a quaternion, as REP 103 measures it."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw: float) -> tuple[float, float, float, float]:
    """The quaternion (x, y, z, w) of a rotation by ``yaw`` about z."""
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def fill_odometry(m, value: Odom) -> None:
    """Write ``value`` into a nav_msgs/Odometry (ROS 1 and ROS 2 messages have the same fields);
    the caller sets the header stamp, which differs between the two."""
    m.header.frame_id, m.child_frame_id = "odom", "base_link"
    m.pose.pose.position.x, m.pose.pose.position.y = value.x, value.y
    o = m.pose.pose.orientation
    o.x, o.y, o.z, o.w = quaternion_from_yaw(value.yaw)
    m.twist.twist.linear.x, m.twist.twist.angular.z = value.v, value.w


def odom_from_msg(m, stamp: float) -> Odom:
    """An Odom from a nav_msgs/Odometry message stamped ``stamp`` seconds."""
    p, o = m.pose.pose.position, m.pose.pose.orientation
    return Odom(
        p.x, p.y, yaw_from_quaternion(o.x, o.y, o.z, o.w), m.twist.twist.linear.x, m.twist.twist.angular.z, stamp
    )


def make_adapter(node_name: str, version: int | None = None, argv: list[str] | None = None) -> RosAdapter:
    """A started node on ROS 1 (rospy) or ROS 2 (rclpy): ``version`` None picks what is importable."""
    from ..errors import InputError

    if version not in (None, 1, 2):
        raise InputError(f"unknown ROS version {version!r}; allowed: 1, 2")
    if version in (None, 1):
        try:
            import rospy  # noqa: F401
        except ImportError as e:
            if version == 1:
                raise InputError(f"ROS 1 (rospy) is not importable from this Python ({e}); see README 'ROS'") from e
        else:
            from .ros1 import Ros1Adapter

            return Ros1Adapter(node_name, argv)
    try:
        import rclpy  # noqa: F401
    except ImportError as e:
        raise InputError(
            f"neither rospy (ROS 1) nor rclpy (ROS 2) is importable from this Python ({e}); "
            "see README 'ROS' for the .venv-ros setup"
        ) from e
    from .ros2 import Ros2Adapter

    return Ros2Adapter(node_name, argv)
