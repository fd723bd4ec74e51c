"""ROS 2 (rclpy) implementation of the adapter, as thin as the ROS 1 one. Parameters are declared
on first use (``--ros-args -p name:=value``); topics are relative, so ``-r cmd_vel:=/x`` remaps.
Not exercised here (ROS 2 is not installable on this machine); the ROS tests skip it with that reason."""

from __future__ import annotations

import threading
import time

import rclpy
from geometry_msgs.msg import Pose2D, Twist
from nav_msgs.msg import Odometry
from rclpy.qos import DurabilityPolicy, QoSProfile
from std_msgs.msg import String

from .adapter import CONTROL_KINDS, Odom, fill_odometry, odom_from_msg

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

    def _cls(self, kind):
        if kind == "turtle":
            from turtlesim.msg import Pose

            return Pose
        return {"string": String, "twist": Twist, "odom": Odometry, "pose2d": Pose2D}[kind]

    def publisher(self, topic: str, kind: str, latch: bool = False):
        qos = QoSProfile(depth=10, durability=DurabilityPolicy.TRANSIENT_LOCAL) if latch else 10
        pub = self.node.create_publisher(self._cls(kind), topic, qos)

        def publish(value):
            if kind == "string":
                m = String(data=value)
            elif kind == "twist":
                m = Twist()
                m.linear.x, m.angular.z = float(value[0]), float(value[1])
            elif kind == "pose2d":
                m = Pose2D(x=float(value[0]), y=float(value[1]), theta=float(value[2]))
            else:
                m = Odometry()
                m.header.stamp = self.node.get_clock().now().to_msg()
                fill_odometry(m, value)
            pub.publish(m)

        return publish

    def subscribe(self, topic: str, kind: str, callback) -> None:
        def conv(m):
            if kind == "string":
                return m.data
            if kind == "twist":
                return (m.linear.x, m.angular.z)
            if kind == "pose2d":
                return (m.x, m.y, m.theta)
            if kind == "turtle":
                return Odom(m.x, m.y, m.theta, m.linear_velocity, m.angular_velocity, self.now())
            return odom_from_msg(m, m.header.stamp.sec + m.header.stamp.nanosec * 1e-9)

        depth = 1 if kind in CONTROL_KINDS else 10  # control streams: only the newest message matters
        self.node.create_subscription(self._cls(kind), topic, lambda m: callback(conv(m)), depth)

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
