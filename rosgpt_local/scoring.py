"""Scoring rules: how a predicted command list compares with a labelled one. The benchmarks
(``benchmarks/metrics.py``) and ``rosgpt-local eval`` both score with these, so a user's own
labelled commands are measured exactly as REPORT.md's dev sets are.

Tolerances: numbers match within 1 % or 0.01 absolute, whichever is larger; coordinate tuples
"(lat, lon, alt)" match when their numbers are equal ("30" = "30.0"); place names match
case-insensitively after alias resolution through the world ("Living Room", "home"); ``unit`` is
not compared (a constant of the action: a missing unit does not change what the robot does); a
parameter the gold list does not have must be absent or null in the prediction.

    >>> gold = {"gold": [{"action": "move", "params": {"distance": 2.0, "is_forward": True}}]}
    >>> exact_match([{"action": "move", "params": {"distance": 2.01, "is_forward": True}}], gold)
    True
"""

from __future__ import annotations

import json
import math
import re

__all__ = ["same_value", "exact_match", "field_scores"]


_TUPLE = re.compile(r"\(\s*(-?\d+(?:\.\d+)?(?:\s*,\s*-?\d+(?:\.\d+)?)*)\s*\)")


def same_value(pred, gold) -> bool:
    """One predicted parameter value against the labelled one, with the module's tolerances."""
    if isinstance(gold, bool) or isinstance(pred, bool):
        return pred is gold
    if isinstance(gold, (int, float)) and isinstance(pred, (int, float)):
        return math.isfinite(pred) and abs(pred - gold) <= max(0.01, 0.01 * abs(gold))
    if isinstance(gold, dict) and isinstance(pred, dict):  # a location {"type", "value"}
        return gold.keys() == pred.keys() and all(same_value(pred[k], gold[k]) for k in gold)
    if isinstance(gold, str) and isinstance(pred, str):
        g, p = _TUPLE.fullmatch(gold.strip()), _TUPLE.fullmatch(pred.strip())
        if g and p:  # coordinates "(40.7, -74.0, 30)": copied, so the same numbers ("30" = "30.0")
            gn, pn = (list(map(float, m.group(1).split(","))) for m in (g, p))
            return gn == pn
        return pred.strip().lower() == gold.strip().lower()
    return pred == gold


def _canon(cmds, world=None):
    """Alias-resolve place names so "home" and "docking station" compare equal."""
    out = []
    for c in cmds:
        if not isinstance(c, dict):
            out.append(c)
            continue
        c = json.loads(json.dumps(c))
        loc = (c.get("params") or {}).get("location") if isinstance(c.get("params"), dict) else None
        if world is not None and isinstance(loc, dict) and isinstance(loc.get("value"), str):
            try:
                loc["value"] = world.resolve(loc["value"]).name
            except Exception:  # noqa: BLE001 - an unknown place stays as written and fails to match
                pass
        out.append(c)
    return out


def _cmd_match(p, g, skip=frozenset()) -> bool:
    if not isinstance(p, dict) or p.get("action") != g["action"] or not isinstance(p.get("params"), dict):
        return False
    pp, gp = p["params"], g["params"]
    for k, v in gp.items():
        if k == "unit" or k in skip:
            continue
        got = pp.get(k)
        if (got is not None) if v is None else not same_value(got, v):
            return False
    return all(pp[k] is None for k in pp if k not in gp and k != "unit" and k not in skip)


def exact_match(pred, row, world=None, skip=frozenset()) -> bool:
    """Same actions in the same order with matching parameters (gold or any ``also_accept``).
    ``skip``: parameter names not compared (the lenient score passes the speed fields when the
    text states no speed, so a model is not marked wrong for picking its own default)."""
    if not isinstance(pred, list):
        return False
    pred = _canon(pred, world)
    for gold in [row["gold"], *row.get("also_accept", [])]:
        if len(pred) == len(gold) and all(_cmd_match(p, g, skip) for p, g in zip(pred, gold, strict=True)):
            return True
    return False


def field_scores(pred, gold, world=None) -> dict[str, list[int]]:
    """Per ``action.param``: [correct, total] over gold commands whose position in the prediction
    holds the same action (so field accuracy is measured where the action itself was right)."""
    out: dict[str, list[int]] = {}
    if not isinstance(pred, list):
        pred = []
    pred = _canon(pred, world)
    for i, g in enumerate(gold):
        p = pred[i] if i < len(pred) else None
        aligned = isinstance(p, dict) and p.get("action") == g["action"] and isinstance(p.get("params"), dict)
        key = f"{g['action']}.action"
        out.setdefault(key, [0, 0])
        out[key][1] += 1
        out[key][0] += int(aligned)
        if not aligned or not isinstance(p, dict):  # (the second for mypy: aligned implies it)
            continue
        for k, v in g["params"].items():
            if k == "unit":
                continue
            key = f"{g['action']}.{k}"
            out.setdefault(key, [0, 0])
            out[key][1] += 1
            pv = p["params"].get(k)
            out[key][0] += int(pv is None if v is None else same_value(pv, v))
    return out
