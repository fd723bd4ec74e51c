"""ROS message conversion, one place for both ROS versions (ros1.py and ros2.py use it).

The nodes speak in plain values (``kind``: Python value): ``string``: str, ``twist``: (v, w),
``pose2d``: (x, y, theta), ``odom``: adapter.Odom, ``turtle`` (subscribe only): turtlesim's Pose
as an Odom. The message classes are the same in ROS 1 and 2; only time stamps differ, so the
adapter passes its own ``stamp`` (to write) and ``seconds`` (to read a header stamp).

    >>> m = to_msg("twist", (0.5, 0.1), stamp=None)
    >>> from_msg("twist", m, seconds=None, now=None)
    (0.5, 0.1)
"""

from __future__ import annotations

from typing import Any
from collections.abc import Callable

from geometry_msgs.msg import Pose2D, Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from ..geometry import Odom
from .kinds import KINDS, fill_odometry, odom_from_msg

__all__ = ["PUBLISH_KINDS", "msg_class", "to_msg", "from_msg"]

PUBLISH_KINDS = tuple(k for k in KINDS if k != "turtle")  # turtlesim's pose is read, never sent


def msg_class(kind: str) -> type:
    """The message class of ``kind``; a kind neither version knows is a ValueError."""
    if kind == "turtle":
        from turtlesim.msg import Pose  # only where turtlesim is installed

        return Pose
    classes = {"string": String, "twist": Twist, "odom": Odometry, "pose2d": Pose2D}
    if kind not in classes:
        raise ValueError(f"unknown message kind {kind!r}; known: {', '.join(KINDS)}")
    return classes[kind]


def to_msg(kind: str, value, stamp: Callable[[float | None], Any] | None):
    """The message to publish for ``value``; ``stamp(seconds or None)`` makes an odometry
    header stamp in the adapter's time type (None: now)."""
    if kind == "string":
        return String(data=value)
    if kind == "twist":
        m = Twist()
        m.linear.x, m.angular.z = float(value[0]), float(value[1])
        return m
    if kind == "pose2d":
        return Pose2D(x=float(value[0]), y=float(value[1]), theta=float(value[2]))
    if kind == "odom":
        m = Odometry()
        assert stamp is not None, "odometry needs the adapter's stamp function"
        m.header.stamp = stamp(value.stamp or None)
        fill_odometry(m, value)
        return m
    raise ValueError(f"cannot publish message kind {kind!r}; known: {', '.join(PUBLISH_KINDS)}")


def from_msg(kind: str, m, seconds: Callable[[Any], float] | None, now: Callable[[], float] | None):
    """The plain value of a received message; ``seconds(header.stamp)`` reads an odometry stamp,
    ``now()`` stamps a turtlesim pose (it has no header)."""
    if kind == "string":
        return m.data
    if kind == "twist":
        return (m.linear.x, m.angular.z)
    if kind == "pose2d":
        return (m.x, m.y, m.theta)
    if kind == "odom":
        assert seconds is not None
        return odom_from_msg(m, seconds(m.header.stamp))
    if kind == "turtle":
        assert now is not None
        return Odom(m.x, m.y, m.theta, m.linear_velocity, m.angular_velocity, now())
    raise ValueError(f"cannot subscribe to message kind {kind!r}; known: {', '.join(KINDS)}")
