"""The ROSParser: execute a ROSGPT command list on the simulated robot, closed loop, safely.

    report = execute_plan([{"action": "move", "params": {...}}, ...], world)

Order of business: every command is checked first (unknown action, missing/extra/ill-typed
field, unknown place); if any is bad, nothing moves: bad commands are ``rejected`` with a message
naming the command and field, the rest ``skipped``. Then each step runs under a timeout:

    move        closed loop on odometry until the distance is covered (or the duration elapsed);
                a decelerating speed profile lands within millimetres; heading is held straight
    rotate      closed loop on the unwrapped yaw (so 450 degrees is one and a quarter turns)
    go_to_goal  A* path on the inflated map (planner.py), followed turn-then-drive

A wall contact, or no progress for a second while commanded to move, stops the robot: the step
is ``blocked`` and the remaining steps are ``skipped`` (safety first). The work is bounded
whoever sends the plan: a distance, angle or duration above the ontology's maximum (1000 m,
3600 deg, 600 s) is ``rejected`` like any bad field, and a plan gets ``PLAN_BUDGET_S`` seconds of
simulated time in all (30 min): the step running when it is spent ends as ``timeout``. A server
job that nobody waits for any more stops at the next simulation step (cancel.py). Speeds above the robot's
limits are clamped, with a warning in the report. Everything runs on simulated time with a fixed
step, so the same plan always gives the same trajectory.
"""

from __future__ import annotations

import math
import time
from itertools import pairwise
from collections.abc import Callable
from typing import Any, Protocol

import numpy as np
from pydantic import ValidationError

from .. import cancel
from ..compiler import compile_ontology
from ..errors import Blocked, CommandRejected, NoPathError, StepTimeout
from ..ontology import Ontology, default_ontology
from ..world import World, load_world
from ..geometry import wrap_angle
from .planner import GridPlanner, segment_distance
from .report import ExecutionReport, StepResult
from .steps import check_plan, clamp, run_steps
from .robot import RobotSpec, SimRobot

__all__ = [
    "execute_plan",
    "execute_on",
    "validate_command",
    "Run",
    "RunBase",
    "SimRun",
    "Blocked",
    "StepTimeout",
    "GOAL_SPEED",
    "PLAN_BUDGET_S",
]

GOAL_SPEED = 0.5  # m/s cruise speed of go_to_goal
_SAMPLE_EVERY = 5  # physics steps per trajectory sample (20 Hz)
PLAN_BUDGET_S = 1800.0  # simulated seconds one plan may take, all its steps together


def _ontology(onto: Ontology | None) -> Ontology:
    return onto if onto is not None else default_ontology()


def validate_command(i: int, cmd, world: World, ontology: Ontology | None = None, strict: bool = False) -> dict:
    """Check one command against its action in the ontology; return normalised params (with
    ``place`` resolved in ``world`` and ``_defaulted``, the speeds filled in) or raise
    CommandRejected naming the command and field.

    The rules are the ontology's (names, types, ranges, one_of, consts), never a table here.
    Lenient (the default) accepts what ROSGPT's GPT outputs write and a robot can still run
    safely: a speed null or left out (the ontology's default, with a warning), ``unit`` left
    out, a place as a bare name or alias, a speed above the ontology's range (the robot's limit
    clamps it). ``strict``: the command must also be valid in the compiled wire schema.
    """
    onto = _ontology(ontology)
    action = _check_envelope(i, cmd, onto)
    act = onto.action(action)
    where = f"command {i} ({action})"
    params = cmd.get("params")
    _check_param_names(where, act, params, strict)
    out, defaulted = _check_values(where, act, params, world, strict)
    if act.one_of and all(params.get(k) is None for k in act.one_of):
        raise CommandRejected(f"{where}: give {' or '.join(act.one_of)}")
    if strict:
        try:  # the compiled wire model itself, so strict means exactly the published schema
            compile_ontology(onto).wire_models[action].model_validate(cmd)
        except ValidationError as e:
            err = e.errors()[0]
            loc = ".".join(str(x) for x in err["loc"])
            raise CommandRejected(f"{where}: {loc}: {err['msg']}") from None
    out["_defaulted"] = tuple(defaulted)
    return out


def _check_envelope(i: int, cmd, onto: Ontology) -> str:
    """The command's outer form: an object with only 'action' and 'params', and an action the
    ontology has; return the action's name."""
    where = f"command {i}"
    if not isinstance(cmd, dict):
        raise CommandRejected(f"{where}: expected an object with 'action' and 'params', got {type(cmd).__name__}")
    extra = set(cmd) - {"action", "params"}
    if extra:
        raise CommandRejected(f"{where}: unknown key(s) {sorted(extra)}; allowed: action, params")
    action = cmd.get("action")
    if action not in onto.action_names:
        raise CommandRejected(f"{where}: unknown action {action!r}; allowed: {', '.join(onto.action_names)}")
    return action


def _check_param_names(where: str, act, params, strict: bool) -> None:
    """'params' is an object with no param the action lacks and every one it requires."""
    if not isinstance(params, dict):
        raise CommandRejected(f"{where}: 'params' must be an object, got {params!r}")
    names = [p.name for p in act.wire_params]
    unknown = set(params) - set(names)
    if unknown:
        raise CommandRejected(f"{where}: unknown param(s) {sorted(unknown)}; allowed: {sorted(names)}")
    for p in act.wire_params:
        required = p.required(act, strict)
        if required and p.name not in params:
            raise CommandRejected(f"{where}: missing param {p.name!r}")


def _check_values(where: str, act, params: dict, world: World, strict: bool) -> tuple[dict, list[str]]:
    """Each param's value against its type; return the normalised params and the names of the
    speeds that took the ontology's default."""
    out = dict(params)
    defaulted = []
    for p in act.wire_params:
        v, typed = p.unwrap(where, params.get(p.name))
        if typed:
            out[p.name] = v
        out.update(p.check(where, v, p.name in params, act, world, strict))
        if p.defaulted(v, act):
            defaulted.append(p.name)
    return out, defaulted


class Run(Protocol):
    """What :func:`execute_on` drives: the simulated robot here (:class:`SimRun`), the ROS
    executor's cmd_vel/odometry loop there (ros/executor_node.py). :class:`RunBase` gives the
    bookkeeping; a run adds ``robot`` (``pose``, ``time``, ``touching``, ``stopped``, ``v``,
    ``w``), ``tick`` and ``settle``."""

    world: World
    spec: RobotSpec
    robot: Any
    trajectory: list[tuple]
    step_index: int
    budget_s: float
    budget_end: float

    @property
    def planner(self) -> GridPlanner: ...

    def tick(self, v: float, w: float) -> None:
        """Command the twist (v m/s, w rad/s) for one control period."""

    def settle(self) -> None:
        """Command zero until the robot stands still (bounded)."""

    def sample(self) -> None:
        """Record the pose and the commanded twist now."""


class RunBase:
    """The bookkeeping every run shares: trajectory and twist samples, clearance, the planner."""

    def __init__(self, world: World, spec: RobotSpec, robot):
        self.world, self.spec, self.robot = world, spec, robot
        self.trajectory: list[tuple] = []  # (t, x, y, yaw, step index)
        self.twists: list[tuple] = []  # (t, v, w): the commanded twist, sampled with the pose
        self.twist = (0.0, 0.0)
        self.step_index = 0
        self.budget_s, self.budget_end = math.inf, math.inf  # execute_on sets the plan's budget
        self.min_clearance = math.inf
        self._walls = np.array(world.walls, dtype=float)
        self._planner: GridPlanner | None = None
        self.sample()

    @property
    def planner(self) -> GridPlanner:
        if self._planner is None:
            self._planner = GridPlanner(self.world, self.spec.radius)
        return self._planner

    def sample(self) -> None:
        x, y, yaw = self.robot.pose
        self.trajectory.append((self.robot.time, x, y, yaw, self.step_index))
        self.twists.append((self.robot.time, *self.twist))
        if len(self._walls):
            w = self._walls
            d = segment_distance(x, y, w[:, 0], w[:, 1], w[:, 2], w[:, 3]) - self.world.wall_thickness / 2
            self.min_clearance = min(self.min_clearance, float(d.min()) - self.spec.radius)


class SimRun(RunBase):
    """The pymunk robot (robot.py), stepped in simulated time; sampled at 20 Hz."""

    def __init__(self, world: World, spec: RobotSpec, start_pose):
        self._n = 0
        super().__init__(world, spec, SimRobot(world, spec, start_pose))

    def tick(self, v: float, w: float) -> None:
        self.twist = (v, w)
        self.robot.step(v, w)
        self._n += 1
        if self._n % _SAMPLE_EVERY == 0:
            self.sample()

    def settle(self) -> None:
        for _ in range(int(2.0 / self.spec.dt)):
            if self.robot.stopped:
                break
            self.tick(0.0, 0.0)
        self.robot.v = self.robot.w = 0.0


class _Watch:
    """Contact and progress watchdog for one step."""

    def __init__(self, run: Run, timeout: float):
        self.run, self.timeout = run, timeout
        self.budget_end = run.budget_end  # the plan's budget (execute_on sets it)
        self.deadline = min(run.robot.time + timeout, self.budget_end)
        self.window_start = run.robot.time
        self.window_pose = run.robot.pose

    def check(self, commanded: bool) -> None:
        cancel.check()
        r = self.run.robot
        if r.touching:
            x, y, _ = r.pose
            raise Blocked(f"contact with a wall at ({x:.2f}, {y:.2f})")
        if r.time > self.deadline:
            if self.deadline == self.budget_end:
                raise StepTimeout(f"the plan's budget of {self.run.budget_s:g} s is spent")
            raise StepTimeout(f"step did not finish within its {self.timeout:.0f} s timeout")
        if not commanded:
            self.window_start, self.window_pose = r.time, r.pose
        elif r.time - self.window_start >= 1.0:
            x0, y0, a0 = self.window_pose
            x, y, a = r.pose
            if math.hypot(x - x0, y - y0) < 0.005 and abs(wrap_angle(a - a0)) < math.radians(0.5):
                raise Blocked(f"no progress for 1 s at ({x:.2f}, {y:.2f})")
            self.window_start, self.window_pose = r.time, r.pose


def _for_duration(run: Run, t: float | None, twist: Callable[[], tuple[float, float]]) -> None:
    """Command ``twist()`` (asked again every tick) for ``t`` simulated seconds, watched."""
    assert t is not None, "validate_command: one of the amount and the duration is given"
    watch = _Watch(run, t + 5.0)
    end = run.robot.time + t
    while run.robot.time < end - 1e-9:
        run.tick(*twist())
        watch.check(True)


def _do_move(run: Run, p: dict, warnings: list[str], label: str) -> None:
    s = run.spec
    v = p.get("linear_speed")
    if "linear_speed" in p["_defaulted"]:
        warnings.append(f"{label}: linear_speed not given; using {v:g} m/s")
    v = clamp(v, s.max_linear, "linear_speed", "m/s", warnings, label)
    if v <= 0:
        raise Blocked("linear_speed is 0: the robot cannot move")
    sign = 1.0 if p["is_forward"] else -1.0
    x0, y0, yaw0 = run.robot.pose
    d, t = p.get("distance"), p.get("duration")
    if d is not None:
        watch = _Watch(run, d / v * 1.5 + 5.0)
        while True:
            x, y, yaw = run.robot.pose
            rem = d - sign * ((x - x0) * math.cos(yaw0) + (y - y0) * math.sin(yaw0))
            if rem <= 0.002:
                break
            vc = max(0.03, min(v, math.sqrt(2 * s.max_accel * 0.9 * rem)))
            run.tick(sign * vc, max(-s.max_angular, min(s.max_angular, 2.0 * wrap_angle(yaw0 - yaw))))
            watch.check(True)
    else:  # for a duration, holding the heading
        _for_duration(
            run,
            t,
            lambda: (sign * v, max(-s.max_angular, min(s.max_angular, 2.0 * wrap_angle(yaw0 - run.robot.pose[2])))),
        )


def _do_rotate(run: Run, p: dict, warnings: list[str], label: str) -> None:
    s = run.spec
    w = p.get("angular_velocity")
    if "angular_velocity" in p["_defaulted"]:
        warnings.append(f"{label}: angular_velocity not given; using {w:g} deg/s")
    w = math.radians(clamp(w, s.max_angular_deg, "angular_velocity", "deg/s", warnings, label))
    if w <= 0:
        raise Blocked("angular_velocity is 0: the robot cannot turn")
    sign = -1.0 if p["is_clockwise"] else 1.0  # REP 103: clockwise is negative yaw
    angle, t = p.get("angle"), p.get("duration")
    prev = run.robot.pose[2]
    turned = 0.0
    if angle is not None:
        target = math.radians(angle)
        watch = _Watch(run, target / w * 1.5 + 5.0)
        while True:
            yaw = run.robot.pose[2]
            turned += sign * wrap_angle(yaw - prev)
            prev = yaw
            rem = target - turned
            if rem <= math.radians(0.1):
                break
            wc = max(math.radians(2.0), min(w, math.sqrt(2 * s.max_ang_accel * 0.9 * rem)))
            run.tick(0.0, sign * wc)
            watch.check(True)
    else:
        _for_duration(run, t, lambda: (0.0, sign * w))


def _do_goal(run: Run, p: dict, warnings: list[str], label: str) -> None:
    s = run.spec
    place = p["place"]
    x, y, _ = run.robot.pose
    try:
        path = run.planner.plan((x, y), (place.x, place.y))
    except NoPathError as e:
        raise Blocked(f"no path to {place.name}: {e}") from None
    length = sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(path))
    watch = _Watch(run, length / GOAL_SPEED * 2.0 + len(path) * math.pi / s.max_angular + 10.0)
    k_turn = 2.5
    for i, (wx, wy) in enumerate(path[1:], 1):
        last = i == len(path) - 1
        while True:
            x, y, yaw = run.robot.pose
            dist = math.hypot(wx - x, wy - y)
            err = wrap_angle(math.atan2(wy - y, wx - x) - yaw)
            if (not last and dist < 0.15) or (last and (dist < 0.03 or (dist < 0.15 and abs(err) > math.pi / 2))):
                break
            w = max(-s.max_angular, min(s.max_angular, k_turn * err))
            if abs(err) > math.radians(25):
                v = 0.0  # turn in place first: a differential drive cannot side-step
            else:
                v = GOAL_SPEED * math.cos(err)
                if last:
                    v = min(v, max(0.03, math.sqrt(2 * s.max_accel * 0.9 * dist)))
            run.tick(v, w)
            watch.check(True)


_HANDLERS = {"move": _do_move, "rotate": _do_rotate, "go_to_goal": _do_goal}


def execute_plan(
    commands,
    world: World | None = None,
    spec: RobotSpec | None = None,
    start_pose: tuple[float, float, float] | None = None,
    budget_s: float = PLAN_BUDGET_S,
    ontology: Ontology | None = None,
    strict: bool = False,
) -> ExecutionReport:
    """Run ``commands`` (a list of ROSGPT commands) and report what happened to each; the
    commands are checked against ``ontology`` (default ground_robot), leniently unless
    ``strict`` (:func:`validate_command`)."""
    world = world or load_world()
    spec = spec or RobotSpec()
    t_wall = time.perf_counter()
    run = SimRun(world, spec, start_pose)
    steps, start, final = execute_on(run, commands, world, budget_s, ontology, strict)
    return ExecutionReport(
        steps,
        start,
        final,
        run.trajectory,
        world.name,
        run.robot.time,
        time.perf_counter() - t_wall,
        run.robot.contacts,
        run.min_clearance,
        run.twists,
    )


def execute_on(
    run: Run,
    commands,
    world: World,
    budget_s: float = PLAN_BUDGET_S,
    ontology: Ontology | None = None,
    strict: bool = False,
) -> tuple[list[StepResult], tuple, tuple]:
    """Validate, then run each command on ``run`` (a :class:`Run`: the simulated robot, or the
    ROS executor's). Returns (steps, start pose, final pose)."""
    start = run.robot.pose
    run.budget_s, run.budget_end = budget_s, run.robot.time + budget_s

    def check(i: int, cmd) -> dict:
        params = validate_command(i, cmd, world, ontology, strict)
        if cmd["action"] not in _HANDLERS:  # valid in its ontology, but this robot has no such motion
            raise CommandRejected(
                f"command {i} ({cmd['action']}): the simulated ground robot cannot run "
                f"{cmd['action']!r}; it runs {', '.join(_HANDLERS)}"
            )
        return params

    def run_one(s: StepResult, normalised: dict) -> None:
        run.step_index = s.index
        s.start_pose = run.robot.pose
        t0, traj0 = run.robot.time, len(run.trajectory)
        yaw_prev, turned = s.start_pose[2], 0.0
        label = f"step {s.index} ({s.action})"
        try:
            _HANDLERS[s.action](run, normalised, s.warnings, label)
            run.settle()
            s.status = "done"
        except Blocked as e:
            run.settle()
            s.status, s.message = "blocked", str(e)
        except StepTimeout as e:
            run.settle()
            s.status, s.message = "timeout", str(e)
        run.sample()
        s.end_pose = run.robot.pose
        s.sim_time = run.robot.time - t0
        seg = run.trajectory[traj0 - 1 if traj0 else 0 :]
        s.distance = sum(math.hypot(b[1] - a[1], b[2] - a[2]) for a, b in pairwise(seg))
        for pt in seg[1:]:
            turned += wrap_angle(pt[3] - yaw_prev)
            yaw_prev = pt[3]
        s.rotation_deg = math.degrees(turned)

    steps, checked = check_plan(commands, check)
    run_steps(steps, checked, run_one)
    return steps, start, run.robot.pose
