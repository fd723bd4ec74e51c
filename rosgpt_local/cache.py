"""On-disk cache for the two slow start-up steps: GGUF dequantisation and grammar compilation.

Measured on the 2-core machine: loading the GGUF through transformers takes ~18 s (dequantising
every tensor) and compiling the grammar's Index ~6 s; reading the cached fp32 safetensors and the
pickled Index takes a fraction of that. Location: $ROSGPT_LOCAL_CACHE, else ~/.cache/rosgpt_local;
set ROSGPT_LOCAL_CACHE=off to disable. Keys hash everything the cached value depends on, so a
stale entry is never used: it is simply not found.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

__all__ = ["cache_dir", "key"]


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
