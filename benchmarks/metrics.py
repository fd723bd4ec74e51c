"""Scoring: what the summary rows hold. How a predicted command list compares with the gold one
(the tolerances REPORT.md repeats) is ``rosgpt_local.scoring``'s, which ``rosgpt-local eval``
uses too; it is re-exported here for the benchmarks.
"""

from __future__ import annotations

import ast
import json
import math
import re
import statistics

from rosgpt_local.scoring import exact_match, field_scores, same_value  # the rules: one place, the package's

__all__ = ["same_value", "exact_match", "field_scores", "summarise", "parse_gpt_line", "percentile"]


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
