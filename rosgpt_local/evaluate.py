"""``rosgpt-local eval``: a robot's own labelled commands, scored as REPORT.md's dev sets are
(``scoring.py``: the same rules), so a user can measure a model on the wording of their users.

A labelled file is JSON lines, one command per line, its answer in either form:

    {"text": "vacuum the kitchen", "steps": [{"action": "clean", "room": "kitchen"}]}
    {"text": "go to your dock", "gold": [{"action": "dock", "params": {}}]}
    {"text": "what time is it?", "steps": []}

``steps`` is the decoding form, the way the ontology's examples are written (converted by the
ontology's own rules, defaults filled in); ``gold`` is the wire form a translation returns.
``also_accept`` (wire form) lists further right answers; ``id`` names a row in the report. A line
that is not one of these is refused with its number, before any model loads.
"""

from __future__ import annotations

import json
import statistics
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from .compiler import compile_ontology
from .convert import to_wire
from .errors import InputError, RosgptLocalError
from .ontology import Ontology
from .scoring import exact_match, field_scores

__all__ = ["load_labelled", "evaluate", "Score"]


def load_labelled(path: Path, onto: Ontology) -> list[dict]:
    """The rows of a labelled file, each ``{"line", "id", "text", "gold", "also_accept"}`` with its
    answer in the wire form; InputError naming the line for anything else."""
    compiled = compile_ontology(onto)
    try:
        raw = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"cannot read the labelled file {str(path)!r} ({e})") from None
    rows = []
    for n, line in enumerate(raw.splitlines(), 1):
        if not line.strip():
            continue
        where = f"{path}:{n}"
        try:
            d = json.loads(line)
        except json.JSONDecodeError as e:
            raise InputError(f"{where}: not JSON ({e.msg})") from None
        if not isinstance(d, dict) or not isinstance(d.get("text"), str) or not d["text"].strip():
            raise InputError(f'{where}: expected an object with a "text" string')
        if ("steps" in d) == ("gold" in d):
            raise InputError(f'{where}: give the answer as "steps" (decoding form) or "gold" (wire form), one of them')
        try:
            if "steps" in d:
                compiled.validate_decoded(d["steps"])
                gold = to_wire(onto, d["steps"])[0]
            else:
                compiled.validate_wire(d["gold"])
                gold = d["gold"]
            also = d.get("also_accept", [])
            for a in also:
                compiled.validate_wire(a)
        except (ValidationError, TypeError, ValueError, RosgptLocalError) as e:
            first = str(e).splitlines()[:3]
            raise InputError(f"{where}: the answer is not one {onto.name!r} can give: {' '.join(first)}") from None
        rows.append({"line": n, "id": d.get("id", f"line {n}"), "text": d["text"], "gold": gold, "also_accept": also})
    if not rows:
        raise InputError(f"{path}: no labelled commands in it")
    return rows


@dataclass
class Score:
    """What ``evaluate`` measured: one record per row and the summary ``to_dict`` prints."""

    records: list[dict]
    fields: dict[str, list[int]]

    def to_dict(self) -> dict[str, Any]:
        n = len(self.records)
        lat = sorted(r["latency_ms"] for r in self.records)
        return {
            "n": n,
            "exact": sum(r["exact"] for r in self.records),
            "exact_rate": round(sum(r["exact"] for r in self.records) / n, 4),
            "valid_rate": round(sum(r["valid"] for r in self.records) / n, 4),
            "latency_ms_p50": round(statistics.median(lat), 1),
            "field_accuracy": {k: round(c / t, 4) for k, (c, t) in sorted(self.fields.items()) if t},
        }


def evaluate(translator, rows: list[dict], progress=None) -> Score:
    """Translate every row and score it against its answer; ``progress(i, n)`` after each."""
    world = translator.ontology.world
    records: list[dict] = []
    fields: dict[str, list[int]] = {}
    for i, row in enumerate(rows, 1):
        r = translator.translate(row["text"])
        got = r.commands
        exact = r.valid and exact_match(got, row, world)
        for k, (c, t) in field_scores(got or [], row["gold"], world).items():
            f = fields.setdefault(k, [0, 0])
            f[0], f[1] = f[0] + c, f[1] + t
        records.append(
            {
                "line": row["line"],
                "id": row["id"],
                "text": row["text"],
                "exact": bool(exact),
                "valid": r.valid,
                "status": r.status,
                "commands": got,
                "gold": row["gold"],
                "latency_ms": round(r.latency_ms, 1),
            }
        )
        if progress:
            progress(i, len(rows))
    return Score(records, fields)
