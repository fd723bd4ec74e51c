"""Decoded steps (what the model wrote) -> ROSGPT wire commands, deterministically.

All arithmetic lives here: unit conversion ("20 km per hour" -> 5.556 m/s), words to booleans
("left" -> is_clockwise false), aliases to canonical places ("home" -> docking station),
defaults from the ontology, speed from distance/duration, and clamping to the ontology's ranges
(with a warning that keeps the original value, so nothing is lost silently).
"""

from __future__ import annotations

from typing import Any

from .compiler import compile_ontology
from .ontology import WIRE_TYPE, Action, Ontology
from .units import parse_quantity

__all__ = ["to_wire"]


def _round(x: float) -> float | int:
    r = round(x, 4)
    return int(r) if r == int(r) else r


def _tuple_text(text: str) -> str:
    """``"(40.71280, -74.0060,100)"`` -> ``"(40.7128, -74.006, 100)"``: ROSGPT's tuple string."""
    nums = [float(x) for x in text.strip("() ").split(",")]
    return "(" + ", ".join(str(_round(x)) for x in nums) + ")"  # digits only, as the wire pattern wants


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
        vals: dict[str, Any] = {}
        for p in action.params:
            if p.type == "const":
                vals[p.name] = p.value
            elif p.type == "bool":
                word = step.get(p.key)
                vals[p.name] = p.default if word is None else word in p.words[True]
            elif p.type == "place":
                world = onto.world
                vals[p.name] = {"type": "str", "value": world.wire_value(world.resolve(step[p.key]))}
            elif p.type == "enum":
                word = step.get(p.key)
                vals[p.name] = p.default if word is None else p.enum_word(word)
            elif p.type == "tuple":
                text = step.get(p.key)
                vals[p.name] = None if text is None else _tuple_text(text)
            else:
                text = step.get(p.key)
                vals[p.name] = None if text is None else parse_quantity(text, p.dimension) / p.unit_factor
        if action.rate:
            _apply_rate(action, vals)
        for p in action.params:
            if p.type != "quantity" or vals[p.name] is not None or p.default is None:
                continue
            if p.name in action.one_of and any(vals[o] is not None for o in action.one_of):
                continue
            vals[p.name] = p.default
        params: dict[str, object] = {}
        for p in action.wire_params:
            v = vals[p.name]
            if p.type == "quantity" and v is not None:
                lo, hi = p.minimum, p.maximum
                clamped = min(max(v, lo if lo is not None else v), hi if hi is not None else v)
                if clamped != v:
                    warnings.append(
                        f"step {i + 1} ({action.name}): {p.name} {_round(v)} is outside the ontology range "
                        f"[{lo}, {hi}]; clamped to {_round(clamped)}"
                    )
                v = _round(clamped)
            if v is None and p.optional:
                continue
            if p.wire == "typed" and v is not None:
                v = {"type": WIRE_TYPE[p.type], "value": v}
            params[p.name] = v
        out.append({"action": action.name, "params": params})
    compile_ontology(onto).validate_wire(out)  # the guarantee: what we emit is the wire schema
    return out, warnings
