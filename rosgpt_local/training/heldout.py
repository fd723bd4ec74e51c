"""The texts a model is measured on, which training data must never contain.

Two sources: the labelled dev set (``benchmarks/data/*.jsonl``: its own and paper rows carry
their text; its evaluation rows point into the evaluation files) and every line of ROSGPT's
evaluation command files (``ROSGPT_EVAL_DIR``, default ``../shared/data/rosgpt_eval`` beside the
repository: the data has no licence, so it is read there and never copied).
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

from ..errors import InputError
from ..units import NUMBER_WORDS, spoken_to_digits

__all__ = ["clause_keys", "eval_dir", "eval_row_text", "heldout_texts", "leak_key", "REPO_ROOT", "EVAL_COMMAND_FILES"]

REPO_ROOT = Path(__file__).resolve().parents[2]
EVAL_COMMAND_FILES = ("ground_robot_commands.txt", "uav_commands.txt", "robotic_arm_commands.txt")
DEV_EVAL_FILE = EVAL_COMMAND_FILES[0]  # the ground dev set's file; other rows name theirs ("file")


def leak_key(text: str) -> str:
    """The form two texts are compared in when one must not leak into the other: case,
    punctuation and whitespace folded, number words as digits ("Move forward three and a half
    meters." and "move forward 3.5 meters" are one text). The training data, the few-shot examples
    and the dev set's clauses are all checked with this one rule.

        >>> leak_key("Move  forward three and a half meters, then turn LEFT!")
        'move forward 3.5 meters then turn left'
        >>> leak_key("half a meter") == leak_key("0.5 meter")
        True
    """
    t = re.sub(r"[^\w\s.]|[.](?!\d)", " ", spoken_to_digits(text.lower()))
    t = _AND_A_HALF.sub(_plus_half, " ".join(t.split()))  # "three and a half", "3 and a half"
    t = f" {t} "
    for phrase in _PHRASES:  # "half a", "a hundred", "a quarter of a", ...
        t = t.replace(f" {phrase} ", f" {_fmt(NUMBER_WORDS[phrase])} ")
    return " ".join(_digits(w) for w in t.split())


_PHRASES = sorted((w for w in NUMBER_WORDS if " " in w), key=len, reverse=True)
_AND_A_HALF = re.compile(r"\b(\w+) and a half\b")


def _plus_half(m: re.Match) -> str:
    w = m.group(1)
    v = NUMBER_WORDS.get(w) if w not in ("a", "an") else None
    if v is None and re.fullmatch(r"\d+", w):
        v = float(w)
    return m.group(0) if v is None else _fmt(v + 0.5)


def _fmt(v: float) -> str:
    return str(int(v)) if v == int(v) else str(v)


def _digits(word: str) -> str:
    v = NUMBER_WORDS.get(word)
    return word if v is None or word in ("a", "an") else _fmt(v)


def eval_dir() -> Path:
    """Where ROSGPT's evaluation data lives (one rule: the benchmarks use it too)."""
    return Path(os.environ.get("ROSGPT_EVAL_DIR", REPO_ROOT.parent / "shared" / "data" / "rosgpt_eval"))


def heldout_texts(root: Path = REPO_ROOT, require_eval: bool = True) -> list[str]:
    """Every dev-set text and every evaluation command. Without the evaluation folder this
    raises InputError (training would not know what to keep out), unless ``require_eval`` is off."""
    texts: list[str] = []
    d = eval_dir()
    lines = {
        name: (d / name).read_text(encoding="utf-8").splitlines() for name in EVAL_COMMAND_FILES if (d / name).is_file()
    }
    if not lines and require_eval:
        raise InputError(
            f"no ROSGPT evaluation commands in {d}: training must know them to keep them out "
            "of its data; set ROSGPT_EVAL_DIR to the evaluation folder"
        )
    for f in sorted((root / "benchmarks" / "data").glob("*.jsonl")):
        for line in f.read_text(encoding="utf-8").splitlines():
            if line.strip():
                row = json.loads(line)
                file_lines = lines.get(row.get("file", DEV_EVAL_FILE))  # each robot's own file
                if row.get("text"):
                    texts.append(row["text"])
                elif "line" in row and file_lines is not None:
                    texts.append(eval_row_text(file_lines, row["line"], row.get("after")))
    for file_lines in lines.values():
        texts += [ln.strip() for ln in file_lines if ln.strip()]
    return texts


def clause_keys(text: str) -> set[str]:
    """``leak_key`` of the text and of each clause as the translator splits it ("Turn right, then
    go home" -> the whole, "turn right", "go home"); clauses of one word ("please") are left out."""
    from ..clauses import split_clauses

    parts = [leak_key(text)] + [leak_key(c) for c in split_clauses(text)]
    return {p for p in parts if p and (p == parts[0] or " " in p)}


def eval_row_text(eval_lines: list[str], line: int, after: str | None = None) -> str:
    """The text of a dev row stored by reference: line ``line`` (1-based) of the evaluation file,
    or that line without its final period followed by ``after`` (a paper quote that begins with an
    evaluation command). ``benchmarks/devset.py`` stores and reads rows by this one rule."""
    base = eval_lines[line - 1].strip()
    return base if after is None else base.rstrip(".") + after
