"""One entry point for every simulated robot: the ontology file names its simulator.

    report = simulate(commands, load_ontology("uav"))   # the drone, in the ontology's world

``simulator:`` in an ontology file (ontology.SIMULATORS) picks what executes its commands: the
differential-drive ground robot (executor.py, the default), the drone (uav.py) or the arm
(arm.py). The CLI, the server and the benchmarks call this, so a new robot is a new file and,
for a new kind of body, a new simulator here; nothing else changes.
"""

from __future__ import annotations

from ..ontology import Ontology, default_ontology
from ..world import World
from .report import ExecutionReport, StepResult

__all__ = ["simulate"]


def simulate(
    commands, ontology: Ontology | None = None, world: World | None = None, strict: bool = False
) -> ExecutionReport:
    """Execute ``commands`` on the simulator ``ontology`` names, in ``world`` (default: the
    ontology's own)."""
    onto = ontology or default_ontology()
    world = world or onto.world
    if onto.simulator == "uav":
        from .uav import execute_uav_plan

        return execute_uav_plan(commands, world, ontology=onto)
    if onto.simulator == "robotic_arm":
        from .arm import execute_arm_plan

        return execute_arm_plan(commands, world, ontology=onto)
    if onto.simulator == "none":
        steps = [
            StepResult(
                i,
                c.get("action", "?") if isinstance(c, dict) else "?",
                "rejected",
                f"command {i}: ontology {onto.name!r} has no simulator (simulator: none)",
            )
            for i, c in enumerate(commands if isinstance(commands, list) else [commands], 1)
        ]
        return ExecutionReport(steps, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), [], world.name)
    from .executor import execute_plan

    return execute_plan(commands, world, ontology=onto, strict=strict)
