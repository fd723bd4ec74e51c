"""On-disk cache for the two slow start-up steps: GGUF dequantisation and grammar compilation.

Measured on the 2-core machine: loading the GGUF through transformers takes ~18 s (dequantising
every tensor) and compiling the grammar's Index ~6 s; reading the cached fp32 safetensors and the
pickled Index takes a fraction of that. Location: $ROSGPT_LOCAL_CACHE, else ~/.cache/rosgpt_local;
set ROSGPT_LOCAL_CACHE=off to disable. Keys hash everything the cached value depends on, so a
stale entry is never used: it is simply not found.

Found, though, is not the same as removed: a model copy's key holds its source file's path, so
every new checkout or virtual environment adds another ~540 MB copy (a machine that ran CI from
fresh clones held 15 GB). ``prune`` keeps a folder's ``keep`` most recently used entries
(``touch`` marks a use) and removes the rest, and temporary entries that a crashed write left.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import time
from pathlib import Path

__all__ = ["cache_dir", "key", "prune", "touch", "write_atomically"]

STALE_TMP_S = 24 * 3600  # a temporary entry older than this is a crashed write's leftover


def cache_dir(kind: str) -> Path | None:
    """The cache folder for ``kind`` (created), or None: caching off (ROSGPT_LOCAL_CACHE) or unwritable."""
    root = os.environ.get("ROSGPT_LOCAL_CACHE", "")
    if root.lower() in ("off", "0", "no", "false"):
        return None
    base = Path(root).expanduser() if root else Path.home() / ".cache" / "rosgpt_local"
    d = base / kind
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None  # read-only home: run uncached rather than fail
    return d


def key(*parts: object) -> str:
    """A stable hex key for ``parts`` (sha256 of their text): a cache entry's name."""
    h = hashlib.sha256()
    for p in parts:
        h.update(str(p).encode("utf-8", "surrogatepass"))
        h.update(b"\0")
    return h.hexdigest()[:24]


def write_atomically(path: Path, data: bytes) -> None:
    """Write a cache file so that a concurrent reader sees it whole or not at all (a temporary
    file, then a rename); a failure (disk full, read-only) leaves no file and raises nothing."""
    tmp = path.with_suffix(f".tmp{os.getpid()}")
    try:
        tmp.write_bytes(data)
        tmp.replace(path)
    except OSError:
        tmp.unlink(missing_ok=True)


def touch(entry: Path) -> None:
    """Mark a cache entry as just used (its mtime), for ``prune``'s least-recently-used order."""
    try:
        os.utime(entry)
    except OSError:
        pass  # read-only or gone: the order is a hint, never a failure


def prune(d: Path, keep: int, protect: Path | None = None) -> list[Path]:
    """Remove all but the ``keep`` most recently used entries of the cache folder ``d``, never
    ``protect``, and temporary entries (names starting with ".") older than a day. A symbolic
    link is unlinked, never followed. Returns what was removed; an entry that cannot be removed
    (in use elsewhere, read-only) is left, since caching never fails a caller."""

    def used(p: Path) -> float:
        try:
            return p.stat().st_mtime
        except OSError:
            return 0.0

    removed: list[Path] = []
    now = time.time()
    try:
        entries = list(d.iterdir())
    except OSError:
        return removed
    tmp = [p for p in entries if p.name.startswith(".") and now - used(p) > STALE_TMP_S]
    live = sorted((p for p in entries if not p.name.startswith(".")), key=used, reverse=True)
    for p in tmp + [p for p in live[keep:] if protect is None or p != protect]:
        try:
            if p.is_symlink() or not p.is_dir():
                p.unlink()
            else:
                shutil.rmtree(p)
            removed.append(p)
        except OSError:
            pass
    return removed
