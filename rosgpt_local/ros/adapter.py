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
is tested once, against a real ROS 1 graph. The kinds and their message fields are in kinds.py,
``Odom`` and the quaternion helpers in ``rosgpt_local.geometry`` (the simulator uses them too).
"""

from __future__ import annotations

from typing import Any, Protocol
from collections.abc import Callable

__all__ = ["RosAdapter", "make_adapter"]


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
                raise InputError(f"ROS 1 (rospy) is not importable from this Python ({e}); see docs/ros.md") from e
        else:
            from .ros1 import Ros1Adapter

            return Ros1Adapter(node_name, argv)
    try:
        import rclpy  # noqa: F401
    except ImportError as e:
        raise InputError(
            f"neither rospy (ROS 1) nor rclpy (ROS 2) is importable from this Python ({e}); "
            "see docs/ros.md for the .venv-ros setup"
        ) from e
    from .ros2 import Ros2Adapter

    return Ros2Adapter(node_name, argv)
