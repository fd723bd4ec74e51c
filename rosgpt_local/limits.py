"""How large an input file may be: the ontology, world and plan files, every field in them, and the
world itself. One place for the limits, read by the loaders that raise their own error.

Why limits at all: each of these once went through unchecked and cost far more than it was worth.
A 1 MB ontology ``description`` went into every prompt and asked for 62 GB of attention; world
bounds of 300 m built a 2.6 GB occupancy grid for one 9 m move (1e9 m: MemoryError); ``actions``
nested 10^5 deep overflowed the parser's stack; a YAML alias bomb expanded to millions of values.
The shipped files are far inside them (16 KB, 606 values, 10 levels, 104 characters at most).

    >>> check_tree({"name": "x" * 5000}, "o.yaml", ValueError)
    Traceback (most recent call last):
    ...
    ValueError: o.yaml: name: a text of 5000 characters, over the 2000 a field may have
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["DEPTH", "FILE_BYTES", "GRID_CELLS", "STRING_CHARS", "VALUES", "WORLD_SIDE_M", "check_tree", "read_text"]

#: Bytes an input file may have, by kind (a plan may be a long batch's JSONL output).
FILE_BYTES = {"ontology": 1 << 20, "world": 1 << 20, "plan": 16 << 20}
STRING_CHARS = 2000  # one text field (a description, a phrase, a place name)
DEPTH = 32  # levels of nesting
VALUES = 100_000  # values in one file, aliases expanded (a YAML bomb is refused, not expanded)
WORLD_SIDE_M = 100_000.0  # a world's bounds: 100 km across at most (the drone's field is 2 km)
GRID_CELLS = 1_000_000  # the ground planner's occupancy grid: coarser cells in a larger world


def read_text(path: Path, kind: str, error: type[Exception]) -> str:
    """``path``'s text, refused with ``error`` (one line) if it is larger than a ``kind`` file may
    be. FileNotFoundError, OSError and UnicodeDecodeError pass to the caller as they are."""
    size, most = path.stat().st_size, FILE_BYTES[kind]
    if size > most:
        article = "an" if kind[0] in "aeiou" else "a"
        raise error(f"{path}: {size:,} bytes, over the {most:,} {article} {kind} file may have")
    return path.read_text(encoding="utf-8")


def check_tree(data: object, src: str, error: type[Exception]) -> None:
    """Refuse (``error``, naming the field) a parsed file nested deeper than ``DEPTH``, holding
    more than ``VALUES`` values or a text longer than ``STRING_CHARS``. Iterative: a deep tree
    cannot overflow this check's own stack, and it stops at the first ``VALUES`` values."""
    stack: list[tuple[object, int, str]] = [(data, 1, "")]
    seen = 0
    while stack:
        node, depth, where = stack.pop()
        seen += 1
        at = where or "top level"
        if seen > VALUES:
            raise error(f"{src}: more than {VALUES:,} values (aliases expanded); a file this size is refused")
        if depth > DEPTH:
            raise error(f"{src}: {at}: nested more than {DEPTH} levels deep")
        if isinstance(node, str) and len(node) > STRING_CHARS:
            raise error(f"{src}: {at}: a text of {len(node)} characters, over the {STRING_CHARS} a field may have")
        if isinstance(node, dict):
            for k, v in node.items():
                name = str(k)[:40]
                stack.append((k, depth + 1, f"{where}.{name}".lstrip(".") + " (key)"))
                stack.append((v, depth + 1, f"{where}.{name}".lstrip(".")))
        elif isinstance(node, list):
            stack.extend((v, depth + 1, f"{where}[{i}]") for i, v in enumerate(node))
