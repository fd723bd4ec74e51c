"""Pictures of a run: the world, labelled places, the trajectory coloured by step (headless).
A flying robot's run (trajectory samples with an altitude, sim/uav.py) gets its altitude profile
beside the map."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: no display on servers and CI
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from ..world import World  # noqa: E402
from .report import ExecutionReport  # noqa: E402

__all__ = ["render_png", "render_gif", "draw", "draw_altitude", "draw_arm"]


def _draw_world(ax, world: World):
    for x1, y1, x2, y2 in world.walls:
        ax.plot([x1, x2], [y1, y2], color="black", lw=3, solid_capstyle="butt")
    for name, poly in world.obstacles:
        ax.add_patch(Polygon(poly, closed=True, color="0.75"))
        cx = sum(p[0] for p in poly) / len(poly)
        cy = sum(p[1] for p in poly) / len(poly)
        ax.text(cx, cy, name, fontsize=6, ha="center", va="center", color="0.3")
    for p in world.places:
        ax.plot(p.x, p.y, marker="*", color="tab:purple", ms=9, zorder=3)
        ax.annotate(p.name, (p.x, p.y), xytext=(4, 4), textcoords="offset points", fontsize=8, color="tab:purple")
    x0, y0, x1, y1 = world.bounds
    ax.set_xlim(x0 - 0.3, x1 + 0.3)
    ax.set_ylim(y0 - 0.3, y1 + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def draw(ax, world: World, report: ExecutionReport, upto: int | None = None, radius: float = 0.2):
    """Draw the world and the trajectory (up to sample ``upto``) on matplotlib axes ``ax``."""
    _draw_world(ax, world)
    traj = report.trajectory[: upto if upto is not None else len(report.trajectory)]
    cmap = plt.get_cmap("tab10")
    for s in report.steps:
        pts = [p for p in traj if p[4] == s.index]
        if pts:
            ax.plot(
                [p[1] for p in pts],
                [p[2] for p in pts],
                color=cmap((s.index - 1) % 10),
                lw=2,
                label=f"{s.index}. {s.action} ({s.status})",
            )
            ax.annotate(
                str(s.index),
                (pts[0][1], pts[0][2]),
                fontsize=9,
                weight="bold",
                color=cmap((s.index - 1) % 10),
                xytext=(-10, -12),
                textcoords="offset points",
            )
    if traj:
        t, x, y, yaw = traj[-1][:4]
        ax.add_patch(Circle((x, y), radius, fill=False, color="tab:blue", lw=1.5))
        ax.arrow(x, y, radius * math.cos(yaw), radius * math.sin(yaw), head_width=0.4 * radius, color="tab:blue")
        sx, sy = report.start_pose[:2]
        ax.plot(sx, sy, marker="o", color="tab:blue", ms=5)
    if any(s.start_pose for s in report.steps):
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=7, frameon=False)
    bad = [s for s in report.steps if s.status != "done"]
    title = f"{world.name}: " + ("all steps done" if report.ok else f"{len(bad)} step(s) not done")
    ax.set_title(title, color="black" if report.ok else "tab:red", fontsize=10)


def _flies(report: ExecutionReport) -> bool:
    return bool(report.trajectory) and len(report.trajectory[0]) > 5


def draw_altitude(ax, report: ExecutionReport) -> None:
    """Altitude against time, coloured by step as on the map."""
    cmap = plt.get_cmap("tab10")
    for s in report.steps:
        pts = [p for p in report.trajectory if p[4] == s.index]
        if pts:
            ax.plot([p[0] for p in pts], [p[5] for p in pts], color=cmap((s.index - 1) % 10), lw=2)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("altitude (m)")
    ax.set_title("altitude profile", fontsize=10)
    ax.grid(alpha=0.3)


def draw_arm(ax, world: World, report: ExecutionReport) -> None:
    """An arm's run from the side: the floor and obstacles, the arm's pose after each step (the
    last one bold), the object, and the fingertips' path coloured by step."""
    x0, _, x1, y1 = world.bounds
    ax.axhline(0.0, color="0.4", lw=2)
    for name, poly in world.obstacles:
        ax.add_patch(Polygon(poly, closed=True, color="0.8"))
        ax.text(
            sum(p[0] for p in poly) / len(poly),
            sum(p[1] for p in poly) / len(poly),
            name,
            fontsize=7,
            ha="center",
            va="center",
            color="0.3",
        )
    cmap = plt.get_cmap("tab10")
    for s in report.steps:
        pts = [p for p in report.trajectory if p[4] == s.index]
        if pts:
            ax.plot(
                [p[1] for p in pts],
                [p[2] for p in pts],
                color=cmap((s.index - 1) % 10),
                lw=1.5,
                ls="--",
                label=f"{s.index}. {s.action} ({s.status})",
            )
    for k, (step, points, obj, held) in enumerate(report.poses):
        last = k == len(report.poses) - 1
        color = "tab:blue" if step == 0 else cmap((step - 1) % 10)
        ax.plot(
            [p[0] for p in points],
            [p[1] for p in points],
            "-o",
            color=color,
            lw=4 if last else 1.5,
            ms=5 if last else 3,
            alpha=1.0 if last else 0.35,
            zorder=4 if last else 2,
        )
        if last:
            size = 0.04
            ax.add_patch(
                Polygon(
                    [
                        (obj[0] - size / 2, obj[1] - size / 2),
                        (obj[0] + size / 2, obj[1] - size / 2),
                        (obj[0] + size / 2, obj[1] + size / 2),
                        (obj[0] - size / 2, obj[1] + size / 2),
                    ],
                    closed=True,
                    color="tab:orange" if held else "tab:brown",
                    zorder=5,
                )
            )
    ax.set_xlim(x0, x1)
    ax.set_ylim(-0.05, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x forward (m)")
    ax.set_ylabel("y up (m)")
    if report.steps:
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=7, frameon=False)
    bad = [s for s in report.steps if s.status != "done"]
    ax.set_title(
        f"{world.name}: " + ("all steps done" if report.ok else f"{len(bad)} step(s) not done"),
        color="black" if report.ok else "tab:red",
        fontsize=10,
    )


def render_png(world: World, report: ExecutionReport, path: str | Path, radius: float | None = None) -> Path:
    """Draw the world and the run's trajectory, coloured by step, into a PNG at ``path``
    (``radius``: the robot's drawn size; default 0.2 m, or 1/80 of the world for a drone)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if report.poses:
        fig, ax = plt.subplots(figsize=(9, 7), dpi=110)
        draw_arm(ax, world, report)
    elif _flies(report):
        fig, (ax, alt) = plt.subplots(1, 2, figsize=(13, 6.5), dpi=110, gridspec_kw={"width_ratios": [3, 2]})
        draw(ax, world, report, radius=radius or (world.bounds[2] - world.bounds[0]) / 80)
        draw_altitude(alt, report)
    else:
        fig, ax = plt.subplots(figsize=(9, 7), dpi=110)
        draw(ax, world, report, radius=radius or 0.2)
    fig.tight_layout()
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)
    return path


def render_gif(world: World, report: ExecutionReport, path: str | Path, frames: int = 40, radius: float = 0.2) -> Path:
    """An animated GIF of the run (``frames`` snapshots, Pillow writer)."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 5.5), dpi=80)
    n = max(1, len(report.trajectory))

    def frame(k):
        ax.clear()
        draw(ax, world, report, upto=max(1, int(n * (k + 1) / frames)), radius=radius)

    FuncAnimation(fig, frame, frames=frames).save(path, writer=PillowWriter(fps=8))
    plt.close(fig)
    return path
