"""A run as an MCAP file that Foxglove opens: the house, the robot's pose and twists, the plan,
and what happened to each step, in simulated time.

    write_mcap("run.mcap", world, report, commands)

Channels (JSON messages; schemas as JSON Schema, named as Foxglove's own types where one fits,
so its panels know them):

    /scene        foxglove.SceneUpdate     walls and obstacles as lines, places as labelled spheres (t = 0)
    /tf           foxglove.FrameTransform  map -> base_link at every pose sample (the 3D panel follows)
    /pose         foxglove.PoseInFrame     the robot in the map frame, 20 Hz
    /cmd_vel      rosgpt_local.Twist       the commanded twist (m/s, rad/s; REP 103), 20 Hz
    /commands     rosgpt_local.Commands    the plan, once, at t = 0 (and the text it came from)
    /step_status  rosgpt_local.StepStatus  each step's result, when it ended
    /log          foxglove.Log             the same, as a line a person reads

Times are the simulator's (or the ROS executor's) seconds from the start of the plan, as
nanoseconds since the epoch, so Foxglove's timeline starts at 1970-01-01 00:00:00. The file is
written in one go at the end of the run: a run is seconds to minutes, and a half-written file
would be no use.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from typing import IO

from ..extras import require
from ..geometry import quaternion_from_yaw
from ..world import World
from .report import ExecutionReport

__all__ = ["write_mcap", "run_messages", "schema_of", "TOPICS"]

_TIME = {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}}
_VEC = {"type": "object", "properties": {k: {"type": "number"} for k in "xyz"}}
_QUAT = {"type": "object", "properties": {k: {"type": "number"} for k in "xyzw"}}
_POSE = {"type": "object", "properties": {"position": _VEC, "orientation": _QUAT}}

SCHEMAS: dict[str, dict] = {
    "foxglove.PoseInFrame": {"timestamp": _TIME, "frame_id": {"type": "string"}, "pose": _POSE},
    "foxglove.FrameTransform": {
        "timestamp": _TIME,
        "parent_frame_id": {"type": "string"},
        "child_frame_id": {"type": "string"},
        "translation": _VEC,
        "rotation": _QUAT,
    },
    "foxglove.SceneUpdate": {
        "deletions": {"type": "array"},
        "entities": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "timestamp": _TIME,
                    "frame_id": {"type": "string"},
                    "id": {"type": "string"},
                    "lines": {"type": "array"},
                    "spheres": {"type": "array"},
                    "texts": {"type": "array"},
                },
            },
        },
    },
    "foxglove.Log": {
        "timestamp": _TIME,
        "level": {"type": "integer"},
        "message": {"type": "string"},
        "name": {"type": "string"},
        "file": {"type": "string"},
        "line": {"type": "integer"},
    },
    "rosgpt_local.Twist": {"linear": _VEC, "angular": _VEC},
    "rosgpt_local.Commands": {"text": {"type": ["string", "null"]}, "commands": {"type": "array"}},
    "rosgpt_local.StepStatus": {
        "index": {"type": "integer"},
        "action": {"type": "string"},
        "status": {"type": "string"},
        "message": {"type": "string"},
        "end_pose": {"type": ["object", "null"]},
        "sim_time": {"type": "number"},
    },
}
TOPICS = {
    "/scene": "foxglove.SceneUpdate",
    "/tf": "foxglove.FrameTransform",
    "/pose": "foxglove.PoseInFrame",
    "/cmd_vel": "rosgpt_local.Twist",
    "/commands": "rosgpt_local.Commands",
    "/step_status": "rosgpt_local.StepStatus",
    "/log": "foxglove.Log",
}
_LOG_INFO, _LOG_WARNING = 2, 3  # foxglove.Log levels


def _stamp(t: float) -> dict:
    ns = _ns(t)
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def _ns(t: float) -> int:
    return max(0, int(round(t * 1e9)))


def _quat(yaw: float) -> dict:
    return dict(zip("xyzw", quaternion_from_yaw(yaw), strict=True))


def _point(x: float, y: float, z: float = 0.0) -> dict:
    return {"x": x, "y": y, "z": z}


_ORIGIN = {"position": _point(0.0, 0.0), "orientation": _quat(0.0)}


def _scene(world: World, origin: float = 0.0) -> dict:
    grey, brown, blue = (
        {"r": 0.3, "g": 0.3, "b": 0.3, "a": 1},
        {"r": 0.6, "g": 0.4, "b": 0.2, "a": 1},
        {"r": 0.1, "g": 0.4, "b": 0.9, "a": 0.8},
    )
    walls = [
        {
            "type": 2,
            "pose": _ORIGIN,
            "thickness": world.wall_thickness,
            "scale_invariant": False,
            "points": [p for x1, y1, x2, y2 in world.walls for p in (_point(x1, y1), _point(x2, y2))],
            "color": grey,
            "colors": [],
            "indices": [],
        }
    ]  # 2 = LINE_LIST: one segment per wall
    obstacles = [
        {
            "type": 1,
            "pose": _ORIGIN,
            "thickness": 0.05,
            "scale_invariant": False,
            "points": [_point(x, y) for x, y in poly],
            "color": brown,
            "colors": [],
            "indices": [],
        }
        for _, poly in world.obstacles
    ]  # 1 = LINE_LOOP
    spheres = [
        {
            "pose": {"position": _point(p.x, p.y), "orientation": _quat(0.0)},
            "size": _point(0.25, 0.25, 0.25),
            "color": blue,
        }
        for p in world.places
    ]
    texts = [
        {
            "pose": {"position": _point(p.x, p.y, 0.4), "orientation": _quat(0.0)},
            "billboard": True,
            "font_size": 14.0,
            "scale_invariant": True,
            "color": {"r": 1, "g": 1, "b": 1, "a": 1},
            "text": p.name,
        }
        for p in world.places
    ]
    entity = {
        "timestamp": _stamp(origin),
        "frame_id": "map",
        "id": f"world {world.name}",
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": False,
        "metadata": [],
        "arrows": [],
        "cubes": [],
        "spheres": spheres,
        "cylinders": [],
        "lines": walls + obstacles,
        "triangles": [],
        "texts": texts,
        "models": [],
    }
    return {"deletions": [], "entities": [entity]}


Message = tuple[str, float, dict]  # (topic, time in seconds from the run's origin, message)


def run_messages(
    world: World, report: ExecutionReport, commands: list | None = None, text: str | None = None, origin: float = 0.0
) -> Iterator[Message]:
    """Every message of the run, topic by topic: what the recording holds and the live view plays
    (sim/live.py). Times are seconds since the epoch, ``origin`` plus the simulated time: 0 for a
    file (Foxglove's timeline then starts at 1970), the wall clock at the start for a live view."""
    t0 = report.trajectory[0][0] if report.trajectory else 0.0
    yield "/scene", origin, _scene(world, origin)
    plan = commands if commands is not None else [s.command for s in report.steps]
    yield "/commands", origin, {"text": text, "commands": plan}
    yield from _trajectory(report, origin - t0)
    for t, v, om in report.twists:
        yield "/cmd_vel", origin + t - t0, {"linear": _point(v, 0.0), "angular": _point(0.0, 0.0, om)}
    yield from _steps(report, origin)


def write_mcap(
    out: str | IO[bytes], world: World, report: ExecutionReport, commands: list | None = None, text: str | None = None
) -> None:
    """Write the run to ``out`` (a path or a binary file, which is closed). Needs the ``mcap`` extra."""
    Writer = require("mcap.writer", "--mcap").Writer
    f = open(out, "wb") if isinstance(out, str) else out
    try:
        w = Writer(f)
        w.start(profile="", library="rosgpt_local")
        put = _channels(w)
        for topic, t, msg in run_messages(world, report, commands, text):
            put(topic, t, msg)
        w.finish()
    finally:
        f.close()


def schema_of(topic: str) -> dict:
    """The JSON Schema of ``topic``'s messages (``TOPICS``), as both sinks register it."""
    name = TOPICS[topic]
    return {"title": name, "type": "object", "properties": SCHEMAS[name]}


def _channels(w) -> Callable[[str, float, dict], None]:
    """Register every topic's schema and channel on writer ``w``; return the function that adds a
    message to a topic, numbering each topic's messages in order."""
    ids = {}
    for topic, name in TOPICS.items():
        sid = w.register_schema(name, "jsonschema", json.dumps(schema_of(topic)).encode())
        ids[topic] = w.register_channel(topic, "json", sid)
    seq = {t: 0 for t in TOPICS}

    def put(topic: str, t: float, msg: dict) -> None:
        w.add_message(
            ids[topic],
            log_time=_ns(t),
            publish_time=_ns(t),
            sequence=seq[topic],
            data=json.dumps(msg, allow_nan=False).encode(),
        )
        seq[topic] += 1

    return put


def _trajectory(report: ExecutionReport, shift: float) -> Iterator[Message]:
    """Each pose sample as a map -> base_link transform and a pose, at its time plus ``shift``."""
    for t, x, y, yaw, _step, *alt in report.trajectory:  # a drone's samples carry its altitude
        z, at = (alt[0] if alt else 0.0), t + shift
        yield (
            "/tf",
            at,
            {
                "timestamp": _stamp(at),
                "parent_frame_id": "map",
                "child_frame_id": "base_link",
                "translation": _point(x, y, z),
                "rotation": _quat(yaw),
            },
        )
        yield (
            "/pose",
            at,
            {
                "timestamp": _stamp(at),
                "frame_id": "map",
                "pose": {"position": _point(x, y, z), "orientation": _quat(yaw)},
            },
        )


def _steps(report: ExecutionReport, origin: float) -> Iterator[Message]:
    """Each step's result, as a status message and a log line, at the simulated time it ended."""
    end = origin
    for s in report.steps:
        end += s.sim_time
        d = s.to_dict()
        status = {"index": s.index, "action": s.action, "status": s.status, "message": s.message}
        yield "/step_status", end, {**status, "end_pose": d["end_pose"], "sim_time": d["sim_time"]}
        line = f"step {s.index} ({s.action}): {s.status}" + (f": {s.message}" if s.message else "")
        yield (
            "/log",
            end,
            {
                "timestamp": _stamp(end),
                "level": _LOG_INFO if s.status == "done" else _LOG_WARNING,
                "message": line,
                "name": "rosgpt_local.executor",
                "file": "",
                "line": 0,
            },
        )
