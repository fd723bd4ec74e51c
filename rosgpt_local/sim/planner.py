"""Collision-free paths: A* on an occupancy grid inflated by the robot's radius.

Cells closer to a wall than ``radius + margin`` are blocked; cells in the next half metre cost
extra, so paths keep to the middle of doorways instead of grazing frames. The grid path is then
shortened by line-of-sight checks against a slightly larger inflation, which leaves a safety
band for the path follower's tracking error.
"""

from __future__ import annotations

import heapq
import math
from itertools import pairwise

import numpy as np
from matplotlib.path import Path as MplPath

from ..errors import NoPathError
from ..limits import GRID_CELLS
from ..world import World

__all__ = ["GridPlanner", "NoPathError", "segment_distance"]


def segment_distance(px, py, x1, y1, x2, y2):
    """Distance from the points (px, py) to the segments (x1, y1)-(x2, y2), elementwise (numpy)."""
    dx, dy = x2 - x1, y2 - y1
    L2 = dx * dx + dy * dy
    t = np.clip(((px - x1) * dx + (py - y1) * dy) / np.maximum(L2, 1e-12), 0, 1)
    return np.hypot(px - (x1 + t * dx), py - (y1 + t * dy))


class GridPlanner:
    """A* on an occupancy grid of the world, walls inflated by the robot's radius."""

    def __init__(self, world: World, radius: float, resolution: float = 0.05, margin: float = 0.08):
        x0, y0, x1, y1 = world.bounds
        # At most GRID_CELLS cells (~10 float arrays of them: ~80 MB): a large world gets coarser
        # cells rather than gigabytes (300 m at 5 cm was 2.6 GB for one 9 m move).
        resolution = max(resolution, math.sqrt((x1 - x0) * (y1 - y0) / GRID_CELLS))
        self.world, self.res = world, resolution
        self.x0, self.y0 = x0, y0
        self.nx, self.ny = int(math.ceil((x1 - x0) / resolution)), int(math.ceil((y1 - y0) / resolution))
        xs = x0 + (np.arange(self.nx) + 0.5) * resolution
        ys = y0 + (np.arange(self.ny) + 0.5) * resolution
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        half = world.wall_thickness / 2
        dist = np.full(X.shape, np.inf)
        for w in world.walls:
            dist = np.minimum(dist, segment_distance(X, Y, *w) - half)
        pts = np.stack([X.ravel(), Y.ravel()], axis=1)
        for _name, poly in world.obstacles:
            for a, b in pairwise(poly + poly[:1]):
                dist = np.minimum(dist, segment_distance(X, Y, a[0], a[1], b[0], b[1]))
            inside = MplPath(poly).contains_points(pts).reshape(X.shape)
            dist[inside] = 0.0
        self.clearance = dist  # metres from the cell centre to the nearest wall
        self.blocked = dist < radius + margin
        self.los_blocked = dist < radius + margin + 0.05
        # Extra cost near walls: 0 beyond 0.5 m of clearance above the blocked band.
        self.penalty = np.clip((radius + margin + 0.5 - dist) / 0.5, 0, 1) * 2.0

    def cell(self, x: float, y: float) -> tuple[int, int]:
        return (
            min(self.nx - 1, max(0, int((x - self.x0) / self.res))),
            min(self.ny - 1, max(0, int((y - self.y0) / self.res))),
        )

    def centre(self, c: tuple[int, int]) -> tuple[float, float]:
        return (self.x0 + (c[0] + 0.5) * self.res, self.y0 + (c[1] + 0.5) * self.res)

    def _nearest_free(self, c):
        if not self.blocked[c]:
            return c
        free = np.argwhere(~self.blocked)
        d = np.hypot(free[:, 0] - c[0], free[:, 1] - c[1])
        i = int(np.argmin(d))
        if d[i] * self.res > 0.5:
            raise NoPathError(f"({self.centre(c)[0]:.2f}, {self.centre(c)[1]:.2f}) is inside or against a wall")
        return (int(free[i, 0]), int(free[i, 1]))

    def plan(self, start: tuple[float, float], goal: tuple[float, float]) -> list[tuple[float, float]]:
        """Waypoints from start to goal (both included), or NoPathError."""
        s, g = self._nearest_free(self.cell(*start)), self._nearest_free(self.cell(*goal))
        moves = [
            (1, 0, 1.0),
            (-1, 0, 1.0),
            (0, 1, 1.0),
            (0, -1, 1.0),
            (1, 1, math.sqrt(2)),
            (1, -1, math.sqrt(2)),
            (-1, 1, math.sqrt(2)),
            (-1, -1, math.sqrt(2)),
        ]
        blocked, penalty = self.blocked, self.penalty
        gx, gy = g
        open_heap = [(0.0, 0.0, s)]
        came: dict = {s: None}
        cost = {s: 0.0}
        while open_heap:
            _, c_cost, c = heapq.heappop(open_heap)
            if c == g:
                break
            if c_cost > cost[c]:
                continue
            cx, cy = c
            for dx, dy, step in moves:
                n = (cx + dx, cy + dy)
                if not (0 <= n[0] < self.nx and 0 <= n[1] < self.ny) or blocked[n]:
                    continue
                nc = c_cost + step * (1.0 + penalty[n])
                if nc < cost.get(n, math.inf):
                    cost[n] = nc
                    came[n] = c
                    heapq.heappush(open_heap, (nc + math.hypot(n[0] - gx, n[1] - gy), nc, n))
        else:
            raise NoPathError(f"no collision-free path from {start} to {goal}")
        cells = [g]
        while came[cells[-1]] is not None:
            cells.append(came[cells[-1]])
        cells.reverse()
        pts = self._shorten(cells)
        return [(start[0], start[1])] + [self.centre(c) for c in pts[1:-1]] + [(goal[0], goal[1])]

    def _line_free(self, a, b) -> bool:
        n = int(max(abs(b[0] - a[0]), abs(b[1] - a[1]))) * 2 + 1
        for t in np.linspace(0, 1, n + 1):
            c = (int(round(a[0] + (b[0] - a[0]) * t)), int(round(a[1] + (b[1] - a[1]) * t)))
            if self.los_blocked[c]:
                return False
        return True

    def _shorten(self, cells):
        out = [cells[0]]
        i = 0
        while i < len(cells) - 1:
            j = len(cells) - 1
            while j > i + 1 and not self._line_free(cells[i], cells[j]):
                j -= 1
            out.append(cells[j])
            i = j
        return out
