"""The executor node: ROSGPT's parser done with the simulator's closed-loop logic, on real topics.

Subscribes ``/voice_cmd`` (std_msgs/String: ROSGPT's {"text", "json"} envelope, its sequence
form, one command or a command list) and drives ``cmd_vel`` from
odometry (``odom``, nav_msgs/Odometry; or turtlesim/Pose with ``_pose_type:=turtle``). The control
code is the simulator's own (sim/executor.py: validation, move/rotate profiles, go_to_goal along
our A* path, watchdogs, timeouts): this module only supplies a "run" whose ``tick(v, w)`` publishes
a twist and waits one control period, and whose pose comes from odometry. Same limits, timeouts and
stop-on-error behaviour: a zero twist is sent after every step, on any error and on shutdown.

Odometry starts at (0, 0, 0) where the robot was switched on, as on a real base; the node places
that origin at ``_initial_place`` (default: the world's start place, the docking station) or at
``_initial_pose:="x,y,yaw_deg"``, so go_to_goal can use the world file's map coordinates.
Each plan's report (the simulator's ExecutionReport as JSON) is published on ``rosgpt_status``;
with ``_mcap_dir:=DIR`` each plan is also recorded as ``DIR/plan-NNNN.mcap`` (sim/mcap_record.py:
the same channels as ``run --mcap``, in the node's ROS time from the plan's start).
"""

from __future__ import annotations

import json
import math
import os
import queue
import threading
import time

from ..errors import Blocked, PlanError
from ..sim.executor import RunBase, execute_on
from ..plans import as_plan
from ..sim.report import ExecutionReport
from ..sim.robot import RobotSpec
from ..world import World, load_world
from ..geometry import Odom
from .adapter import RosAdapter

__all__ = ["ExecutorNode", "RosBase", "RosRun", "parse_voice_cmd"]

ODOM_STALE_S = 0.5  # no odometry for this long during a step: stop (the base may be gone)


def parse_voice_cmd(data: str) -> list:
    """The /voice_cmd payload -> the command list: ROSGPT's {"text", "json"} envelope (what its
    server and our translator node publish), its sequence form, one command or a bare list
    (plans.as_plan). Raises ValueError naming what was wrong."""
    try:
        v = json.loads(data)
    except json.JSONDecodeError as e:
        raise ValueError(f"/voice_cmd is not JSON: {e}: {data[:120]!r}") from None
    except RecursionError:
        raise ValueError("/voice_cmd is JSON nested too deeply to be a plan") from None
    try:
        return as_plan(v, "/voice_cmd")
    except PlanError as e:
        raise ValueError(str(e)) from None


def _compose(origin, local):
    ox, oy, oyaw = origin
    x, y, yaw = local
    c, s = math.cos(oyaw), math.sin(oyaw)
    return (ox + c * x - s * y, oy + s * x + c * y, oyaw + yaw)


class RosBase:
    """The robot as the control code sees it (``run.robot``), from odometry."""

    def __init__(self, ad: RosAdapter, origin: tuple[float, float, float]):
        self.ad, self.origin = ad, origin
        self.odom: Odom | None = None
        self.odom_at = 0.0  # monotonic time of the last odometry message
        self.touching = False  # no bumper: the no-progress watchdog stands in
        self.contacts = 0
        self._unwrap = 0.0  # odometry yaw is wrapped; the control code wants it continuous
        self._last_yaw: float | None = None

    def on_odom(self, o: Odom) -> None:
        if self._last_yaw is not None:
            d = (o.yaw - self._last_yaw + math.pi) % (2 * math.pi) - math.pi
            self._unwrap += d
        else:
            self._unwrap = o.yaw
        self._last_yaw = o.yaw
        self.odom, self.odom_at = o, time.monotonic()

    @property
    def pose(self) -> tuple[float, float, float]:
        o = self.odom
        if o is None:
            return self.origin
        return _compose(self.origin, (o.x, o.y, self._unwrap))

    @property
    def time(self) -> float:
        return self.ad.now()

    @property
    def stopped(self) -> bool:
        o = self.odom
        return o is None or (abs(o.v) < 1e-3 and abs(o.w) < 1e-3)


class RosRun(RunBase):
    """What sim.executor.execute_on drives: tick(v, w) = publish a twist, wait one period."""

    def __init__(
        self,
        ad: RosAdapter,
        world: World,
        spec: RobotSpec,
        base: RosBase,
        send_twist,
        rate_hz: float,
        stop_event: threading.Event,
    ):
        self.ad, self.send_twist, self.period, self.stop_event = ad, send_twist, 1.0 / rate_hz, stop_event
        self.first_motion_at: float | None = None  # monotonic time of the first non-zero twist
        self._n = 0
        super().__init__(world, spec, base)

    def tick(self, v: float, w: float) -> None:
        if self.stop_event.is_set() or not self.ad.ok():
            raise Blocked("stopped: the node is shutting down")
        if time.monotonic() - self.robot.odom_at > ODOM_STALE_S:
            raise Blocked(f"no odometry for more than {ODOM_STALE_S} s; stopping")
        self.send_twist((v, w))
        self.twist = (v, w)
        if self.first_motion_at is None and (v or w):
            self.first_motion_at = time.monotonic()
        self.ad.sleep(self.period)
        self._n += 1
        if self._n % 2 == 0:
            self.sample()

    def settle(self) -> None:
        t_end = time.monotonic() + 2.0
        while time.monotonic() < t_end:
            self.send_twist((0.0, 0.0))
            if self.robot.stopped or self.stop_event.is_set() or not self.ad.ok():
                break
            self.ad.sleep(self.period)


class ExecutorNode:
    """Runs the plans on /voice_cmd on a robot behind cmd_vel and odometry; reports on a status topic."""

    def __init__(self, ad: RosAdapter, world: World | None = None):
        self.ad = ad
        self.world = world or load_world(ad.param("world", None) or None)
        self.spec = RobotSpec(
            max_linear=float(ad.param("max_linear", RobotSpec.max_linear)),
            max_angular_deg=float(ad.param("max_angular_deg", RobotSpec.max_angular_deg)),
        )
        self.rate_hz = float(ad.param("rate", 50.0))
        self.mcap_dir = ad.param("mcap_dir", "") or None  # one MCAP recording per plan, when set
        self._plans_run = 0
        if self.mcap_dir:
            os.makedirs(self.mcap_dir, exist_ok=True)
        initial_pose = ad.param("initial_pose", "")
        if initial_pose:
            x, y, yaw = (float(v) for v in str(initial_pose).split(","))
            origin = (x, y, math.radians(yaw))
        else:
            p = self.world.resolve(ad.param("initial_place", self.world.start))
            origin = (p.x, p.y, p.yaw or 0.0)
        self.base = RosBase(ad, origin)
        self.stop_event = threading.Event()
        self._twist = ad.publisher(ad.param("cmd_vel_topic", "cmd_vel"), "twist")
        self._status = ad.publisher(ad.param("status_topic", "rosgpt_status"), "string", latch=True)
        pose_type = ad.param("pose_type", "odom")
        if pose_type not in ("odom", "turtle"):
            raise ValueError(f"_pose_type must be odom or turtle, got {pose_type!r}")
        ad.subscribe(ad.param("odom_topic", "odom" if pose_type == "odom" else "pose"), pose_type, self.base.on_odom)
        self._plans: queue.Queue = queue.Queue(maxsize=int(ad.param("max_queued_plans", 8)))
        ad.subscribe(ad.param("voice_topic", "/voice_cmd"), "string", self.on_voice_cmd)
        ad.on_shutdown(self.stop)
        self._thread = threading.Thread(target=self._work, name="rosgpt-executor", daemon=True)
        self._thread.start()
        ad.log(
            f"executor ready: {self.world.name}, origin {origin}, limits {self.spec.max_linear} m/s, "
            f"{self.spec.max_angular_deg} deg/s"
        )

    def on_voice_cmd(self, data: str) -> None:
        received = time.monotonic()
        try:
            commands = parse_voice_cmd(data)
        except ValueError as e:
            self._publish({"ok": False, "error": str(e), "steps": []})
            return
        try:
            self._plans.put_nowait((commands, received))
        except queue.Full:
            self._publish({"ok": False, "error": "plan queue full; plan dropped", "commands": commands, "steps": []})

    def _publish(self, report: dict) -> None:
        self._status(json.dumps(report, allow_nan=False))  # strict JSON for every consumer

    def _zero(self) -> None:
        for _ in range(3):  # a dropped message must not leave the robot driving
            self._twist((0.0, 0.0))

    def _work(self) -> None:
        while not self.stop_event.is_set():
            try:
                commands, received = self._plans.get(timeout=0.2)
            except queue.Empty:
                continue
            self.run_plan(commands, received)

    def run_plan(self, commands: list, received: float | None = None) -> dict:
        t0, ros_t0 = time.perf_counter(), self.ad.now()
        run = RosRun(self.ad, self.world, self.spec, self.base, self._twist, self.rate_hz, self.stop_event)
        report = None
        try:
            steps, start, final = execute_on(run, commands, self.world)
            report = ExecutionReport(
                steps,
                start,
                final,
                run.trajectory,
                self.world.name,
                self.ad.now() - ros_t0,
                time.perf_counter() - t0,
                0,
                run.min_clearance,
                run.twists,
            )
            rep = report.to_dict()
        except Exception as e:  # noqa: BLE001 - any failure stops the robot and is reported
            rep = {"ok": False, "error": f"{type(e).__name__}: {e}", "steps": []}
        finally:
            self._zero()
        if report is not None and self.mcap_dir:
            self._plans_run += 1
            path = f"{self.mcap_dir}/plan-{self._plans_run:04d}.mcap"
            try:
                from ..sim.mcap_record import write_mcap

                write_mcap(path, self.world, report, commands)
                rep["mcap"] = path
            except Exception as e:  # noqa: BLE001 - a recording that fails must not hide the report
                rep["mcap_error"] = f"{type(e).__name__}: {e}"
        rep["wall_time"] = round(time.perf_counter() - t0, 3)
        if received is not None and run.first_motion_at is not None:
            rep["first_motion_after_s"] = round(run.first_motion_at - received, 4)
        self._publish(rep)
        return rep

    def stop(self) -> None:
        self.stop_event.set()
        self._zero()
