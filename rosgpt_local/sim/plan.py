"""Plan files: a JSON array of ROSGPT commands, or the JSONL that ``translate --batch`` writes."""

from __future__ import annotations

import json
import math
from pathlib import Path

from ..errors import PlanError

__all__ = ["load_plan", "check_finite"]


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


def _loads(text: str, path: Path, what: str = ""):
    try:
        return json.loads(text)
    except RecursionError:
        raise PlanError(f"plan file {str(path)!r}{what}: the JSON is nested too deeply to be a plan") from None


def load_plan(path: str | Path) -> list:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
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
    if isinstance(data, list):
        check_finite(data)
        return data
    if isinstance(data, dict) and "commands" in data:
        data = None  # a one-line JSONL batch record: handled below
    elif data is not None:
        raise PlanError(f"plan file {str(path)!r}: expected a JSON array of commands, got {type(data).__name__}")
    commands: list = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            rec = _loads(line, path, f" line {n}")
        except json.JSONDecodeError as e:
            raise PlanError(f"plan file {str(path)!r} line {n}: not JSON ({e.msg}); expected a JSON array, "
                            "or JSONL records with a 'commands' list") from None
        if not isinstance(rec, dict) or "commands" not in rec:
            raise PlanError(f"plan file {str(path)!r} line {n}: a JSONL record needs a 'commands' key")
        if rec["commands"] is None:
            raise PlanError(f"plan file {str(path)!r} line {n}: commands is null (translation failed: {rec.get('error')})")
        if not isinstance(rec["commands"], list):
            raise PlanError(f"plan file {str(path)!r} line {n}: commands must be a list")
        commands.extend(rec["commands"])
    check_finite(commands)
    return commands
