"""ROS 1 (rospy) implementation of the adapter. Parameters are private (``~name``), so they are set
with ``_name:=value`` on the command line; topics are relative names, so ``cmd_vel:=/x`` remaps."""

from __future__ import annotations

import rospy
from geometry_msgs.msg import Pose2D, Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from .adapter import CONTROL_KINDS, Odom, fill_odometry, odom_from_msg

__all__ = ["Ros1Adapter"]


def _turtle_cls():
    from turtlesim.msg import Pose  # only where turtlesim is installed

    return Pose


def _to_msg(kind: str, value):
    if kind == "string":
        return String(data=value)
    if kind == "twist":
        m = Twist()
        m.linear.x, m.angular.z = float(value[0]), float(value[1])
        return m
    if kind == "pose2d":
        return Pose2D(x=value[0], y=value[1], theta=value[2])
    if kind == "odom":
        m = Odometry()
        m.header.stamp = rospy.Time.from_sec(value.stamp) if value.stamp else rospy.Time.now()
        fill_odometry(m, value)
        return m
    raise ValueError(f"cannot publish kind {kind!r}")


def _from_msg(kind: str, m):
    if kind == "string":
        return m.data
    if kind == "twist":
        return (m.linear.x, m.angular.z)
    if kind == "pose2d":
        return (m.x, m.y, m.theta)
    if kind == "odom":
        return odom_from_msg(m, m.header.stamp.to_sec())
    if kind == "turtle":
        return Odom(m.x, m.y, m.theta, m.linear_velocity, m.angular_velocity, rospy.get_time())
    raise ValueError(f"cannot subscribe to kind {kind!r}")


_CLASSES = {"string": lambda: String, "twist": lambda: Twist, "odom": lambda: Odometry,
            "pose2d": lambda: Pose2D, "turtle": _turtle_cls}


class Ros1Adapter:
    version = 1

    def __init__(self, node_name: str, argv: list[str] | None = None):
        rospy.init_node(node_name, argv=argv, anonymous=False, disable_signals=False)

    def param(self, name: str, default):
        return rospy.get_param("~" + name, default)

    def publisher(self, topic: str, kind: str, latch: bool = False):
        pub = rospy.Publisher(topic, _CLASSES[kind](), queue_size=10, latch=latch, tcp_nodelay=True)
        return lambda value: pub.publish(_to_msg(kind, value))

    def subscribe(self, topic: str, kind: str, callback) -> None:
        # Control streams (odometry, twists, poses): only the newest message matters and it must not
        # wait for Nagle's algorithm; a queue of stale odometry made the executor overshoot by 5 cm.
        control = kind in CONTROL_KINDS
        rospy.Subscriber(topic, _CLASSES[kind](), lambda m: callback(_from_msg(kind, m)),
                         queue_size=1 if control else 10, tcp_nodelay=True)

    def now(self) -> float:
        return rospy.get_time()

    def ok(self) -> bool:
        return not rospy.is_shutdown()

    def sleep(self, seconds: float) -> None:
        rospy.sleep(seconds)

    def spin(self) -> None:
        rospy.spin()

    def on_shutdown(self, fn) -> None:
        rospy.on_shutdown(fn)

    def log(self, msg: str) -> None:
        rospy.loginfo(msg)

    def shutdown(self) -> None:
        rospy.signal_shutdown("done")
