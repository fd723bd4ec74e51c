"""The value kinds the ROS adapter speaks (adapter.py's table) and the nav_msgs/Odometry fields
they fill, shared by the ROS 1 and ROS 2 implementations and their message conversion; no ROS
import here, so the adapter and its implementations import this, not each other."""

from __future__ import annotations

from ..geometry import Odom, quaternion_from_yaw, yaw_from_quaternion

__all__ = ["CONTROL_KINDS", "KINDS", "fill_odometry", "odom_from_msg"]

KINDS = ("string", "twist", "odom", "pose2d", "turtle")
CONTROL_KINDS = ("twist", "odom", "pose2d", "turtle")  # subscribed keep-newest-only, no Nagle delay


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
