"""Plans: what every entry point (plan files, ``/voice_cmd``, the API) accepts as a command list.

A plan is a JSON array of ROSGPT commands, or any form a ROSGPT producer sends (``as_plan``):
ROSGPT's ``{"text", "json"}`` envelope (``json`` as JSON text or as a value), its
``{"action": "sequence", "params": [...]}``, one command object, or ``{"commands": [...]}``.
A plan *file* may also be the JSONL that ``translate --batch`` writes.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from . import limits
from .errors import PlanError

__all__ = ["SEQUENCE", "load_plan", "check_finite", "as_plan"]

SEQUENCE = "sequence"  # ROSGPT's action name for a list of steps (wire.py writes it, as_plan reads it)


def check_finite(commands) -> None:
    """Refuse a non-finite number (NaN, Infinity, or 1e999, which JSON parsers read as infinity)
    anywhere in a command list, naming where: the executor could not run it, and a report that
    echoed it could not be written as JSON. Iterative, so that no nesting depth can overflow it."""
    stack = [(commands, "")]
    while stack:
        value, where = stack.pop()
        if isinstance(value, float) and not math.isfinite(value):
            at = f" at {where.lstrip('.')}" if where else ""
            raise PlanError(f"the plan has a non-finite number ({value}){at}; JSON numbers must be finite")
        if isinstance(value, dict):
            stack.extend((v, f"{where}.{k}") for k, v in value.items())
        elif isinstance(value, list):
            stack.extend((v, f"{where}[{i}]") for i, v in enumerate(value))


def as_plan(value, where: str = "the plan") -> list:
    """Any ROSGPT form (see the module docstring) -> the command list; PlanError names what is
    wrong. The commands themselves are the executor's to check (it rejects unknown actions)."""
    if isinstance(value, dict) and "json" in value and "action" not in value:  # the envelope
        inner = value["json"]
        if isinstance(inner, str):
            if not inner.strip():
                raise PlanError(f"{where}: the envelope's 'json' is empty: no command in it")
            try:
                inner = json.loads(inner)
            except json.JSONDecodeError as e:
                raise PlanError(f"{where}: the envelope's 'json' is not JSON ({e.msg})") from None
            except RecursionError:
                raise PlanError(f"{where}: the envelope's 'json' is nested too deeply to be a plan") from None
        value = inner
    if isinstance(value, dict) and "commands" in value and "action" not in value:
        value = value["commands"]
    if isinstance(value, dict) and value.get("action") == SEQUENCE:
        steps = value.get("params")
        if not isinstance(steps, list):
            raise PlanError(f"{where}: a sequence's 'params' must be a list of commands, got {type(steps).__name__}")
        if any(isinstance(s, dict) and s.get("action") == SEQUENCE for s in steps):
            raise PlanError(f"{where}: a sequence inside a sequence; give one flat list of steps")
        value = steps
    elif isinstance(value, dict):
        value = [value]
    if not isinstance(value, list):
        raise PlanError(
            f"{where}: expected a command list, a command, ROSGPT's sequence or its "
            f'{{"text", "json"}} envelope, got {type(value).__name__}'
        )
    check_finite(value)
    return value


def _loads(text: str, path: Path, what: str = ""):
    try:
        return json.loads(text)
    except RecursionError:
        raise PlanError(f"plan file {str(path)!r}{what}: the JSON is nested too deeply to be a plan") from None
    except json.JSONDecodeError:
        raise
    except ValueError as e:  # Python's bound on an integer's digits (4300): no plan needs that
        raise PlanError(f"plan file {str(path)!r}{what}: a number too long to be a plan's ({e})") from None


def load_plan(path: str | Path) -> list:
    """Read a plan file (a command list, one command or ROSGPT's envelope); PlanError if it is not one."""
    path = Path(path)
    try:
        text = limits.read_text(path, "plan", PlanError)
    except FileNotFoundError:
        raise PlanError(f"plan file {str(path)!r} does not exist") from None
    except (OSError, UnicodeDecodeError) as e:
        raise PlanError(f"plan file {str(path)!r} cannot be read as UTF-8 text ({e})") from None
    stripped = text.strip()
    if not stripped:
        raise PlanError(f"plan file {str(path)!r} is empty; expected a JSON array of commands")
    try:
        data = _loads(stripped, path)
    except json.JSONDecodeError:
        data = None
    if isinstance(data, dict) and "commands" in data:
        data = None  # a one-line JSONL batch record: handled below
    elif data is not None:
        return as_plan(data, f"plan file {str(path)!r}")
    commands: list = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = _loads(line, path, f" line {n}")
        except json.JSONDecodeError as e:
            raise PlanError(
                f"plan file {str(path)!r} line {n}: not JSON ({e.msg}); expected a JSON array, "
                "or JSONL records with a 'commands' list"
            ) from None
        if not isinstance(rec, dict) or "commands" not in rec:
            raise PlanError(f"plan file {str(path)!r} line {n}: a JSONL record needs a 'commands' key")
        if rec["commands"] is None:
            raise PlanError(
                f"plan file {str(path)!r} line {n}: commands is null (translation failed: {rec.get('error')})"
            )
        if not isinstance(rec["commands"], list):
            raise PlanError(f"plan file {str(path)!r} line {n}: commands must be a list")
        commands.extend(rec["commands"])
    check_finite(commands)
    return commands
