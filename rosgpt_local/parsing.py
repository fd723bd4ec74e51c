"""Lenient parsing of a free (unconstrained) reply and its classification.

A free reply is whatever the model wrote. We find the first JSON value in it, accept a list of
steps, a single step, or {"commands": [...]}, then check it against the same compiled grammar
the constrained mode enforces. Classes, worst first:

    invalid_json      no JSON value could be parsed out of the reply
    invented_action   a step names an action the ontology does not have ("take_picture")
    schema_violation  JSON with known actions, but a field is missing, extra or out of range
    valid             everything checks
"""

from __future__ import annotations

import json
from dataclasses import dataclass

from pydantic import ValidationError

__all__ = ["ParsedReply", "parse_reply", "STATUSES"]

STATUSES = ("valid", "schema_violation", "invented_action", "invalid_json")


@dataclass
class ParsedReply:
    status: str
    steps: list | None
    error: str | None
    format: str | None = None  # "decode" or "wire": which of the two schemas it matched


def _first_json(text: str):
    dec = json.JSONDecoder()
    for i, ch in enumerate(text):
        if ch in "[{":
            try:
                return dec.raw_decode(text, i)[0]
            except json.JSONDecodeError:
                continue
    raise ValueError("no JSON list or object found in the reply")


def parse_reply(raw: str, compiled) -> ParsedReply:
    """Read a model reply against the compiled ontology: its status, steps and error."""
    try:
        value = _first_json(raw)
    except ValueError as e:
        return ParsedReply("invalid_json", None, f"{e}: {raw[:120]!r}")
    if isinstance(value, dict):
        value = value["commands"] if isinstance(value.get("commands"), list) else [value]
    known = set(compiled.ontology.action_names)
    invented = [s.get("action") for s in value if isinstance(s, dict) and s.get("action") not in known]
    if invented:
        return ParsedReply(
            "invented_action", value, f"action(s) {invented} not in the ontology; allowed: {sorted(known)}"
        )
    try:
        compiled.validate_decoded(value)
        return ParsedReply("valid", value, None, "decode")
    except ValidationError as e:
        first = e
    try:  # the model may answer in ROSGPT's wire format directly
        compiled.validate_wire(value)
        return ParsedReply("valid", value, None, "wire")
    except ValidationError:
        pass
    return ParsedReply("schema_violation", value, _explain(value, compiled) or str(first).splitlines()[0])


def _explain(steps, compiled) -> str | None:
    """The first bad field, named by step and action (union errors name every branch)."""
    if not isinstance(steps, list):
        return f"expected a list of steps, got {type(steps).__name__}"
    if len(steps) > compiled.ontology.max_steps:
        return f"{len(steps)} steps; at most {compiled.ontology.max_steps} allowed"
    for i, step in enumerate(steps, 1):
        if not isinstance(step, dict):
            return f"step {i}: expected an object, got {step!r}"
        model = compiled.decode_models[step["action"]]
        try:
            model.model_validate(step)
        except ValidationError as e:
            err = e.errors()[0]
            loc = ".".join(str(x) for x in err["loc"])
            return f"step {i} ({step['action']}): {loc}: {err['msg']} (got {err.get('input')!r})"
    return None
