"""Deterministic help around the model: split a sentence into clauses, find its quantities.

Why: measured on the paper's commands, SmolLM2-135M handles one action per request well but
drops later steps of multi-step sentences, and it fills optional fields with numbers that the
sentence never said ("duration": "4 seconds"). Both fixes are plain code, switchable, and measured
in benchmarks/ (``segment`` and ``ground`` options of the Translator).
"""

from __future__ import annotations

import re

from .units import DIMENSIONS, parse_quantity, quantity_regex, spoken_to_digits

__all__ = ["split_clauses", "text_quantities", "is_grounded"]

# Clause boundaries: sentence ends, commas/semicolons, "then", "and", "after that".
# A decimal point ("2.4 meters") is not a boundary: the dot must be followed by space or end.
_SPLIT = re.compile(
    r"\s*(?:[;,!?]|\.(?=\s|$)|\b(?:and then|and|then|after that|afterwards|next|finally)\b)\s*",
    re.IGNORECASE,
)


def split_clauses(text: str) -> list[str]:
    """``"Turn right and move 3 m."`` -> ``["Turn right", "move 3 m"]`` (empty parts dropped)."""
    parts = [p.strip() for p in _SPLIT.split(text)]
    return [p for p in parts if p and re.search(r"\w", p)]


def text_quantities(text: str) -> set[tuple[str, float]]:
    """Every (dimension, value in base unit) the text states. Longest match wins, so
    "10 degrees per second" is an angular speed, not also an angle of 10 degrees."""
    low = spoken_to_digits(text.lower())
    found = []
    for dim in DIMENSIONS:
        for m in re.finditer(rf"(?<![\w.]){quantity_regex(dim)}(?![\w/])", low):
            found.append((m.start(), m.end(), dim, m.group(0)))
    found.sort(key=lambda f: (-(f[1] - f[0]), f[0]))
    taken: list[tuple[int, int]] = []
    out = set()
    for s, e, dim, q in found:
        if any(s < te and ts < e for ts, te in taken):
            continue
        taken.append((s, e))
        out.add((dim, round(parse_quantity(q, dim), 6)))
    return out


def is_grounded(quantity: str, dimension: str, stated: set[tuple[str, float]]) -> bool:
    """Did the sentence state this quantity (same dimension and value, in any unit)?"""
    try:
        return (dimension, round(parse_quantity(quantity, dimension), 6)) in stated
    except ValueError:
        return False
