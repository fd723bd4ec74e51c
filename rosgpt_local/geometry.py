"""Poses as both the simulator and the ROS bridge speak them, with no ROS import: the odometry
value a base reports and yaw <-> quaternion (REP 103: a rotation about z).

    >>> round(yaw_from_quaternion(*quaternion_from_yaw(1.25)), 12)
    1.25
    >>> round(wrap_angle(3 * math.pi / 2), 12) == round(-math.pi / 2, 12)
    True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["Odom", "quaternion_from_yaw", "wrap_angle", "yaw_from_quaternion"]


@dataclass(frozen=True)
class Odom:
    """Where a base is (x, y in meters, yaw in radians), how fast it goes (v m/s, w rad/s), when (s)."""

    x: float
    y: float
    yaw: float
    v: float = 0.0
    w: float = 0.0
    stamp: float = 0.0


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """The yaw (radians) of a quaternion, as REP 103 measures it."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw: float) -> tuple[float, float, float, float]:
    """The quaternion (x, y, z, w) of a rotation by ``yaw`` about z."""
    return (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0))


def wrap_angle(a: float) -> float:
    """``a`` (radians) brought into [-pi, pi): the shortest turn to the same heading."""
    return (a + math.pi) % (2 * math.pi) - math.pi
