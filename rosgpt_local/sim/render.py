"""Pictures of a run: the house, labelled places, the trajectory coloured by step (headless)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: no display on servers and CI
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from ..world import World  # noqa: E402
from .report import ExecutionReport  # noqa: E402

__all__ = ["render_png", "render_gif", "draw"]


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
        t, x, y, yaw, _ = traj[-1]
        ax.add_patch(Circle((x, y), radius, fill=False, color="tab:blue", lw=1.5))
        ax.arrow(x, y, radius * math.cos(yaw), radius * math.sin(yaw), head_width=0.08, color="tab:blue")
        sx, sy = report.start_pose[:2]
        ax.plot(sx, sy, marker="o", color="tab:blue", ms=5)
    if any(s.start_pose for s in report.steps):
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=7, frameon=False)
    bad = [s for s in report.steps if s.status != "done"]
    title = f"{world.name}: " + ("all steps done" if report.ok else f"{len(bad)} step(s) not done")
    ax.set_title(title, color="black" if report.ok else "tab:red", fontsize=10)


def render_png(world: World, report: ExecutionReport, path: str | Path, radius: float = 0.2) -> Path:
    """Draw the world and the run's trajectory, coloured by step, into a PNG at ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(9, 7), dpi=110)
    draw(ax, world, report, radius=radius)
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
