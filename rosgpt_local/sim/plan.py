"""Plan files: a JSON array of ROSGPT commands, or the JSONL that ``translate --batch`` writes."""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import PlanError

__all__ = ["load_plan"]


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
        data = json.loads(stripped)
    except json.JSONDecodeError:
        data = None
    if isinstance(data, list):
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
            rec = json.loads(line)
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
    return commands
