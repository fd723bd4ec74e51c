"""ROS 2 (rclpy) implementation of the adapter, as thin as the ROS 1 one. Parameters are declared
on first use (``--ros-args -p name:=value``); topics are relative, so ``-r cmd_vel:=/x`` remaps.
Not exercised here (ROS 2 is not installable on this machine); the ROS tests skip it with that reason."""

from __future__ import annotations

import threading
import time

import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile
from rclpy.time import Time

from .kinds import CONTROL_KINDS
from .messages import from_msg, msg_class, to_msg

__all__ = ["Ros2Adapter"]


class Ros2Adapter:
    version = 2

    def __init__(self, node_name: str, argv: list[str] | None = None):
        rclpy.init(args=argv)
        self.node = rclpy.create_node(node_name)
        self._hooks: list = []
        self._spinner = threading.Thread(target=rclpy.spin, args=(self.node,), daemon=True)
        self._spinner.start()  # callbacks run here while the node's own loop sleeps

    def param(self, name: str, default):
        if not self.node.has_parameter(name):
            self.node.declare_parameter(name, default)
        return self.node.get_parameter(name).value

    def _stamp(self, seconds: float | None):
        if seconds:
            return Time(seconds=seconds).to_msg()
        return self.node.get_clock().now().to_msg()

    @staticmethod
    def _seconds(stamp) -> float:
        return stamp.sec + stamp.nanosec * 1e-9

    def publisher(self, topic: str, kind: str, latch: bool = False):
        qos = QoSProfile(depth=10, durability=DurabilityPolicy.TRANSIENT_LOCAL) if latch else 10
        pub = self.node.create_publisher(msg_class(kind), topic, qos)
        return lambda value: pub.publish(to_msg(kind, value, self._stamp))

    def subscribe(self, topic: str, kind: str, callback) -> None:
        depth = 1 if kind in CONTROL_KINDS else 10  # control streams: only the newest message matters
        self.node.create_subscription(
            msg_class(kind), topic, lambda m: callback(from_msg(kind, m, self._seconds, self.now)), depth
        )

    def now(self) -> float:
        return self.node.get_clock().now().nanoseconds * 1e-9

    def ok(self) -> bool:
        return rclpy.ok()

    def sleep(self, seconds: float) -> None:
        time.sleep(seconds)

    def spin(self) -> None:
        try:
            while rclpy.ok():
                time.sleep(0.1)
        except KeyboardInterrupt:
            pass
        finally:
            self.shutdown()

    def on_shutdown(self, fn) -> None:
        self._hooks.append(fn)

    def log(self, msg: str) -> None:
        self.node.get_logger().info(msg)

    def shutdown(self) -> None:
        for fn in self._hooks:
            fn()
        self._hooks.clear()
        if rclpy.ok():
            rclpy.shutdown()
