"""ROS 1 (rospy) implementation of the adapter. Parameters are private (``~name``), so they are set
with ``_name:=value`` on the command line; topics are relative names, so ``cmd_vel:=/x`` remaps."""

from __future__ import annotations

import rospy

from .kinds import CONTROL_KINDS
from .messages import from_msg, msg_class, to_msg

__all__ = ["Ros1Adapter"]


def _stamp(seconds: float | None):
    return rospy.Time.from_sec(seconds) if seconds else rospy.Time.now()


def _seconds(stamp) -> float:
    return stamp.to_sec()


class Ros1Adapter:
    version = 1

    def __init__(self, node_name: str, argv: list[str] | None = None):
        rospy.init_node(node_name, argv=argv, anonymous=False, disable_signals=False)

    def param(self, name: str, default):
        return rospy.get_param("~" + name, default)

    def publisher(self, topic: str, kind: str, latch: bool = False):
        pub = rospy.Publisher(topic, msg_class(kind), queue_size=10, latch=latch, tcp_nodelay=True)
        return lambda value: pub.publish(to_msg(kind, value, _stamp))

    def subscribe(self, topic: str, kind: str, callback) -> None:
        # Control streams (odometry, twists, poses): only the newest message matters and it must not
        # wait for Nagle's algorithm; a queue of stale odometry made the executor overshoot by 5 cm.
        control = kind in CONTROL_KINDS
        rospy.Subscriber(
            topic,
            msg_class(kind),
            lambda m: callback(from_msg(kind, m, _seconds, rospy.get_time)),
            queue_size=1 if control else 10,
            tcp_nodelay=True,
        )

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
