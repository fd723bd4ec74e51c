"""The execution report: what happened to every step, in data and in words."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

__all__ = ["StepResult", "ExecutionReport", "STEP_STATUSES"]

STEP_STATUSES = ("done", "blocked", "timeout", "rejected", "skipped", "failed")


def _yaw_deg(yaw: float) -> float:
    """Heading in degrees, wrapped to (-180, 180]: the body's angle accumulates whole turns."""
    d = math.degrees(yaw) % 360.0
    return d - 360.0 if d > 180.0 else d


def _pose(p):
    return {"x": round(p[0], 4), "y": round(p[1], 4), "yaw_deg": round(_yaw_deg(p[2]), 2)}


@dataclass
class StepResult:
    index: int  # 1-based position in the plan
    action: str
    status: str  # one of STEP_STATUSES
    message: str = ""
    start_pose: tuple | None = None
    end_pose: tuple | None = None
    distance: float = 0.0  # metres travelled (path length)
    rotation_deg: float = 0.0  # net signed yaw change, CCW positive
    sim_time: float = 0.0
    warnings: list[str] = field(default_factory=list)
    command: dict | None = None
    start_altitude: float | None = None  # m, a robot that flies (sim/uav.py); None otherwise
    end_altitude: float | None = None
    joints: dict | None = None  # an arm's joint angles (deg) and extension after the step (sim/arm.py)
    holding: bool | None = None  # an arm's gripper holds the object after the step

    def to_dict(self):
        d = asdict(self)
        for k in ("joints", "holding"):
            if d[k] is None:
                del d[k]
        for k in ("start_altitude", "end_altitude"):
            if d[k] is None:
                del d[k]  # a ground robot's report is as it was
            else:
                d[k] = round(d[k], 3)
        d["start_pose"] = _pose(self.start_pose) if self.start_pose else None
        d["end_pose"] = _pose(self.end_pose) if self.end_pose else None
        d["distance"] = round(self.distance, 4)
        d["rotation_deg"] = round(self.rotation_deg, 3)
        d["sim_time"] = round(self.sim_time, 3)
        return d


@dataclass
class ExecutionReport:
    steps: list[StepResult]
    start_pose: tuple
    final_pose: tuple
    trajectory: list[tuple]  # (t, x, y, yaw, step_index[, altitude]) sampled at 20 Hz (drone: 10 Hz)
    world: str
    sim_time: float = 0.0
    wall_time: float = 0.0
    contacts: int = 0
    min_clearance: float = math.inf  # closest approach of the robot's edge to a wall (m)
    twists: list[tuple] = field(default_factory=list)  # (t, v, w) commanded, sampled with the trajectory
    poses: list[tuple] = field(default_factory=list)  # an arm's (step, link points, object, held) per step

    @property
    def ok(self) -> bool:
        return all(s.status == "done" for s in self.steps)

    @property
    def warnings(self) -> list[str]:
        return [w for s in self.steps for w in s.warnings]

    @property
    def speedup(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else math.inf

    def to_dict(self) -> dict:
        return {
            "ok": self.ok,
            "world": self.world,
            "steps": [s.to_dict() for s in self.steps],
            "start_pose": _pose(self.start_pose),
            "final_pose": _pose(self.final_pose),
            "warnings": self.warnings,
            "sim_time": round(self.sim_time, 3),
            "wall_time": round(self.wall_time, 4),
            "contacts": self.contacts,
            "min_clearance": None if math.isinf(self.min_clearance) else round(self.min_clearance, 4),
            **(
                {
                    "poses": [
                        {
                            "step": st,
                            "points": [[round(v, 4) for v in q] for q in pts],
                            "object": [round(v, 4) for v in obj],
                            "holding": held,
                        }
                        for st, pts, obj, held in self.poses
                    ]
                }
                if self.poses
                else {}
            ),
            "trajectory": [
                [round(v, 4) for v in p[:4]] + [p[4]] + [round(v, 4) for v in p[5:]] for p in self.trajectory
            ],
        }

    def summary(self) -> str:
        lines = [f"world {self.world}: {len(self.steps)} step(s), " + ("all done" if self.ok else "NOT all done")]
        for s in self.steps:
            pose = (
                f" -> ({s.end_pose[0]:.2f}, {s.end_pose[1]:.2f}, {_yaw_deg(s.end_pose[2]):.0f}°)" if s.end_pose else ""
            )
            if s.end_pose and s.end_altitude is not None:
                pose += f" at {s.end_altitude:.1f} m"
            moved = (
                f", {s.distance:.2f} m, {s.rotation_deg:+.1f}°, {s.sim_time:.1f} s"
                if s.status not in ("rejected", "skipped")
                else ""
            )
            lines.append(
                f"  {s.index}. {s.action:<10} {s.status:<8}{moved}{pose}" + (f"  {s.message}" if s.message else "")
            )
            for w in s.warnings:
                lines.append(f"       warning: {w}")
        x, y, yaw = self.final_pose
        lines.append(
            f"final pose: x={x:.3f} m, y={y:.3f} m, yaw={_yaw_deg(yaw):.1f}°; "
            f"sim {self.sim_time:.1f} s in {self.wall_time:.2f} s wall ({self.speedup:.0f}x real time)"
        )
        return "\n".join(lines)
