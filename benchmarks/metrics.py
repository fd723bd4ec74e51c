"""Scoring: how a predicted command list compares with the gold one, and what the summary rows hold.

Tolerances (REPORT.md repeats them): numbers match within 1 % or 0.01 absolute, whichever is
larger; coordinate tuples "(lat, lon, alt)" match when their numbers are equal ("30" = "30.0"); place names match case-insensitively after alias resolution ("Living Room", "home");
``unit`` is not compared (it is a constant of the action, and a missing unit does not change what
the robot does); a parameter the gold list does not have must be absent or null in the prediction.
"""

from __future__ import annotations

import ast
import json
import math
import re
import statistics

__all__ = ["same_value", "exact_match", "field_scores", "summarise", "parse_gpt_line", "percentile"]


_TUPLE = re.compile(r"\(\s*(-?\d+(?:\.\d+)?(?:\s*,\s*-?\d+(?:\.\d+)?)*)\s*\)")


def same_value(pred, gold) -> bool:
    if isinstance(gold, bool) or isinstance(pred, bool):
        return pred is gold
    if isinstance(gold, (int, float)) and isinstance(pred, (int, float)):
        return math.isfinite(pred) and abs(pred - gold) <= max(0.01, 0.01 * abs(gold))
    if isinstance(gold, dict) and isinstance(pred, dict):  # a location {"type", "value"}
        return (gold.keys() == pred.keys()
                and all(same_value(pred[k], gold[k]) for k in gold))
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
        if not aligned:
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


def percentile(values, q: float):
    if not values:
        return None
    v = sorted(values)
    k = (len(v) - 1) * q
    lo, hi = math.floor(k), math.ceil(k)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def summarise(records: list[dict]) -> dict:
    """One configuration's row: rates over records with keys parsed, valid, invented, exact,
    exact_any (exact ignoring validity), executable, latency_ms, tokens, fields, clauses and
    clauses_valid (replies per clause, and how many were valid; see run_benchmarks.py)."""
    n = len(records)
    if n == 0:
        return {"n": 0}
    rate = lambda k: round(sum(bool(r.get(k)) for r in records) / n, 4)  # noqa: E731
    lat = [r["latency_ms"] for r in records if r.get("latency_ms") is not None]
    tok = [r["tokens"] for r in records if r.get("tokens") is not None]
    fields: dict[str, list[int]] = {}
    for r in records:
        for k, (c, t) in (r.get("fields") or {}).items():
            f = fields.setdefault(k, [0, 0])
            f[0] += c
            f[1] += t
    scored = [r for r in records if "exact" in r]
    out = {
        "n": n,
        "json_parse_rate": rate("parsed"),
        "schema_valid_rate": rate("valid"),
        "invented_action_rate": rate("invented"),
        "executable_rate": rate("executable"),
        "exact_accuracy": round(sum(r["exact"] for r in scored) / len(scored), 4) if scored else None,
        "exact_lenient_accuracy": (round(sum(r.get("exact_lenient", r["exact"]) for r in scored) / len(scored), 4)
                                   if scored else None),
        "exact_any_accuracy": (round(sum(r.get("exact_any", r["exact"]) for r in scored) / len(scored), 4)
                               if scored else None),
        "clause_valid_rate": (round(sum(r["clauses_valid"] for r in records if "clauses" in r)
                                    / max(1, sum(r["clauses"] for r in records if "clauses" in r)), 4)
                              if any("clauses" in r for r in records) else None),
        "field_accuracy": {k: round(c / t, 4) for k, (c, t) in sorted(fields.items()) if t},
        "statuses": {s: sum(r.get("status") == s for r in records) for s in sorted({r.get("status") for r in records})},
    }
    if lat:
        total_s = sum(lat) / 1000
        out.update(latency_ms_p50=round(statistics.median(lat), 1), latency_ms_p95=round(percentile(lat, 0.95), 1),
                   latency_ms_mean=round(statistics.fmean(lat), 1))
        if tok:
            out.update(tokens_mean=round(statistics.fmean(tok), 1), tokens_per_s=round(sum(tok) / total_s, 1))
    return out


_GPT_SPLIT = re.compile(r"[,;](?=\[)")


def parse_gpt_line(line: str) -> tuple[str, list | None, str | None]:
    """``command,['{json}', ...]`` (GPT-4 file; GPT-3.5 uses ``;``) -> (command, [commands] or None, error).

    Every element is one JSON command as the model wrote it; an element that is not JSON makes
    the whole reply unparseable (ROSGPT's parser would have failed on it too)."""
    for m in reversed(list(_GPT_SPLIT.finditer(line))):
        text, tail = line[: m.start()], line[m.start() + 1:].strip()
        try:
            items = ast.literal_eval(tail)
        except (ValueError, SyntaxError):
            continue
        if not isinstance(items, list):
            continue
        cmds = []
        for it in items:
            try:
                c = json.loads(it) if isinstance(it, str) else it
            except json.JSONDecodeError as e:
                return text.strip(), None, f"element is not JSON: {e}"
            if c == {}:  # GPT's way of saying "nothing to do"
                continue
            cmds.extend(c if isinstance(c, list) else [c])
        return text.strip(), cmds, None
    return line.strip(), None, "no [...] list of replies on the line"
