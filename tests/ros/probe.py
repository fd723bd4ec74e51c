"""Runs on the ROS Python (.venv-ros): publishes one message and records what the graph does.

    probe.py text "Go to the kitchen" [--rest-port N]    # on /text_cmd (waits for the translator)
    probe.py voice '<json>'                              # straight on /voice_cmd
    probe.py voice '<json>' --kill-pid PID --kill-after S   # kill the base S s after it starts moving

Prints one JSON object: the /voice_cmd payload seen, the status report, timings (monotonic
seconds relative to the publish), the twists seen on cmd_vel and the last ground-truth pose.
"""

import argparse
import json
import os
import signal
import time
import urllib.request

import rospy
from geometry_msgs.msg import Pose2D, Twist
from std_msgs.msg import String

ap = argparse.ArgumentParser()
ap.add_argument("topic", choices=["text", "voice"])
ap.add_argument("payload")
ap.add_argument("--rest-port", type=int)
ap.add_argument("--timeout", type=float, default=240)
ap.add_argument("--kill-pid", type=int)
ap.add_argument("--kill-after", type=float, default=1.0)
a = ap.parse_args()

rospy.init_node("rosgpt_probe", anonymous=True)
out = {"voice": [], "status": [], "twists": [], "first_nonzero_twist_s": None, "pose": None}
t0 = None


def rel():
    return None if t0 is None else time.monotonic() - t0


def on_voice(m):
    out["voice"].append({"data": m.data, "t": rel()})


def on_twist(m):
    if t0 is None:
        return
    out["twists"].append([round(m.linear.x, 4), round(m.angular.z, 4)])
    if out["first_nonzero_twist_s"] is None and (m.linear.x or m.angular.z):
        out["first_nonzero_twist_s"] = rel()


def on_status(m):
    if t0 is not None:
        out["status"].append({"report": json.loads(m.data), "t": rel()})


rospy.Subscriber("/voice_cmd", String, on_voice)
# The executor publishes its twists and its one status report whatever listens: they are lost to
# a subscriber still connecting, so the probe waits for both connections before it publishes.
listening = [rospy.Subscriber("/cmd_vel", Twist, on_twist), rospy.Subscriber("/rosgpt_status", String, on_status)]
rospy.Subscriber("/pose", Pose2D, lambda m: out.__setitem__("pose", [m.x, m.y, m.theta]))

if a.rest_port:  # the translator's model is ready when its REST /healthz says so
    deadline = time.monotonic() + a.timeout
    while time.monotonic() < deadline:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{a.rest_port}/healthz", timeout=2) as r:
                if json.loads(r.read())["status"] == "ready":
                    break
        except Exception:  # noqa: BLE001 - 503 while loading, refused before it listens
            pass
        time.sleep(0.2)
topic = "/text_cmd" if a.topic == "text" else "/voice_cmd"
pub = rospy.Publisher(topic, String, queue_size=1)
deadline = time.monotonic() + 30
# /voice_cmd has our own subscriber besides the executor: a connection count of one may be ours, and
# a plan published before the executor's connection is lost (queue_size 1, not latched)
need = 2 if topic == "/voice_cmd" else 1
while (pub.get_num_connections() < need or any(sub.get_num_connections() == 0 for sub in listening)) \
        and time.monotonic() < deadline:
    time.sleep(0.05)
time.sleep(0.5)  # let the other subscribers of ours connect too
t0 = time.monotonic()
pub.publish(String(data=a.payload))
killed = False
deadline = t0 + a.timeout
while time.monotonic() < deadline and not out["status"]:
    moving_for = None if out["first_nonzero_twist_s"] is None else rel() - out["first_nonzero_twist_s"]
    if a.kill_pid and not killed and moving_for is not None and moving_for > a.kill_after:
        os.kill(a.kill_pid, signal.SIGKILL)
        killed = True
    time.sleep(0.05)
time.sleep(0.5)  # the trailing zero twists
print(json.dumps(out))
