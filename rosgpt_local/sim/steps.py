"""The order of business every simulated robot shares: check the whole plan, then run it.

    steps, checked = check_plan(commands, check)   # check(i, cmd) -> params, or CommandRejected
    run_steps(steps, checked, run_one)             # run_one(step, params) sets step.status

Every command is checked before anything moves; if one is bad, it is ``rejected`` with the
message naming the command and field, and the others are ``skipped``. Then the steps run in
order; after a step that is not ``done`` (blocked, timeout), the rest are ``skipped``: safety
first. executor.py (the ground robot), uav.py and arm.py all go through here.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from ..errors import CommandRejected
from ..plans import check_finite
from .report import StepResult

__all__ = ["check_plan", "run_steps", "clamp"]


def check_plan(commands, check: Callable[[int, Any], dict]) -> tuple[list[StepResult], list[dict | None]]:
    """One StepResult per command ("pending", or "rejected" with ``check``'s message), and the
    checked params (None where rejected). With any rejection, the pending ones are skipped.
    ``commands`` may be one command; a non-finite number anywhere is a PlanError (plans.py)."""
    if not isinstance(commands, list):
        commands = [commands]
    check_finite(commands)  # every entry point (CLI, server, ROS) and every robot passes here
    steps: list[StepResult] = []
    checked: list[dict | None] = []
    for i, cmd in enumerate(commands, 1):
        given = cmd.get("action") if isinstance(cmd, dict) else None
        action = given if isinstance(given, str) else "?"
        try:
            checked.append(check(i, cmd))
            steps.append(StepResult(i, action, "pending", command=cmd))
        except CommandRejected as e:
            checked.append(None)
            steps.append(StepResult(i, action, "rejected", str(e), command=cmd if isinstance(cmd, dict) else None))
    if any(s.status == "rejected" for s in steps):
        for s in steps:
            if s.status == "pending":
                s.status, s.message = "skipped", "not run: the plan has rejected commands, so nothing moved"
    return steps, checked


def run_steps(steps: list[StepResult], checked: list[dict | None], run_one: Callable[[StepResult, dict], None]) -> None:
    """Run the pending steps in order with ``run_one``, which sets each one's status; after one
    that is not done, the rest are skipped. Nothing runs if a step was rejected."""
    if any(s.status == "rejected" for s in steps):
        return
    stop = None
    for s, params in zip(steps, checked, strict=True):
        if stop:
            s.status, s.message = "skipped", f"not run: {stop}"
            continue
        assert params is not None, "check_plan: no command was rejected"
        run_one(s, params)
        if s.status != "done":
            stop = f"step {s.index} was {s.status} (safety first: the rest of the plan is not executed)"


def clamp(value, limit: float, name: str, unit: str, warnings: list[str], label: str, who: str = "robot") -> float:
    """``value`` capped at ``limit``; a capped value gets a warning naming the step and field."""
    if value > limit:
        warnings.append(f"{label}: {name} {value:g} {unit} is above the {who}'s limit {limit:g} {unit}; clamped")
        return limit
    return value
