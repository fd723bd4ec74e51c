"""Decoded steps (what the model wrote) -> ROSGPT wire commands, deterministically.

All arithmetic lives here: unit conversion ("20 km per hour" -> 5.556 m/s), words to booleans
("left" -> is_clockwise false), aliases to canonical places ("home" -> docking station),
defaults from the ontology, speed from distance/duration, and clamping to the ontology's ranges
(with a warning that keeps the original value, so nothing is lost silently).
"""

from __future__ import annotations

from typing import Any

from .compiler import compile_ontology
from .ontology import Action, Ontology

__all__ = ["to_wire"]


def _apply_rate(action: Action, vals: dict[str, Any]) -> None:
    """``target = numerator / denominator`` when the text gave the numerator but not the target:
    "2 m in 4 s" is 0.5 m/s. A denominator the text did not give takes its default ("fly 1 km"
    at the default 5 m/s is 200 s), so a decode-only numerator (``wire: none``: the wire has no
    distance) always reaches the wire; when the target was given too, it sets the denominator
    instead ("fly 500 m for 100 s" is 5 m/s for 100 s)."""
    rate = action.rate or {}
    t, n, d = rate["target"], rate["numerator"], rate["denominator"]
    if vals[n] is None:
        return
    den = action.param(d)
    if vals[t] is None:
        by = vals[d] if vals[d] is not None else den.default
        if by:
            vals[t] = vals[n] / by
    elif vals[d] is None and action.param(n).wire == "none" and vals[t]:
        vals[d] = vals[n] / vals[t]


def to_wire(onto: Ontology, steps: list[dict]) -> tuple[list[dict], list[str]]:
    """Convert validated decoded steps to wire commands; returns (commands, warnings)."""
    warnings: list[str] = []
    out: list[dict] = []
    for i, step in enumerate(steps):
        action = onto.action(step["action"])
        vals: dict[str, Any] = {p.name: p.from_decoded(step.get(p.key), onto.world) for p in action.params}
        if action.rate:
            _apply_rate(action, vals)
        for p in action.params:  # a quantity left out takes its default (the others did, from_decoded)
            if vals[p.name] is not None or p.default is None:
                continue
            if p.name in action.one_of and any(vals[o] is not None for o in action.one_of):
                continue
            vals[p.name] = p.default
        params: dict[str, object] = {}
        for p in action.wire_params:
            v, clamped = p.clamp(vals[p.name])
            if clamped:
                warnings.append(f"step {i + 1} ({action.name}): {clamped}")
            if v is None and p.optional:
                continue
            params[p.name] = p.wire_value(v)
        out.append({"action": action.name, "params": params})
    compile_ontology(onto).validate_wire(out)  # the guarantee: what we emit is the wire schema
    return out, warnings
