"""On-disk cache for the slow start-up steps: GGUF dequantisation and grammar compilation above
all, and the smaller ones beside them (the int8 calibration, every token's text).

Measured on the 2-core machine: loading the GGUF through transformers takes ~18 s (dequantising
every tensor) and compiling the grammar's Index ~6 s; reading the cached fp32 safetensors and the
pickled Index takes a fraction of that. Location: $ROSGPT_LOCAL_CACHE, else ~/.cache/rosgpt_local;
set ROSGPT_LOCAL_CACHE=off to disable. Keys hash everything the cached value depends on, so a
stale entry is never used: it is simply not found.

Found, though, is not the same as removed: a model copy's key holds its source file's path, so
every new checkout or virtual environment adds another ~540 MB copy (a machine that ran CI from
fresh clones held 15 GB). ``prune`` keeps a folder's ``keep`` most recently used entries
(``touch`` marks a use) and removes the rest, and temporary entries that a crashed write left.

Damage is found, never used. A file entry (``write_atomically``) starts with a header holding its
payload's sha256, which ``read_checked`` verifies on every read (the entries are small: an Index,
a calibration). A folder entry (a model copy, ~540 MB) is sealed after it is written (``seal``): a
manifest of its files' sizes, mtimes and sha256. ``check`` compares the sizes on every use and
hashes a file again only where its mtime changed, so a whole entry costs its ~2 s hash once after
the write, and a truncated, garbled or edited file is caught before anything reads it. A damaged
entry is reported with one warning line and rebuilt; ``replace_dir`` puts the new folder where
the old one was. A cache that cannot be written (read-only, full) never fails a caller: the work
goes on uncached, with one warning per folder.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import shutil
import time
from pathlib import Path

__all__ = [
    "cache_dir",
    "check",
    "key",
    "prune",
    "read_checked",
    "replace_dir",
    "seal",
    "touch",
    "usable",
    "warn_once",
    "write_atomically",
]

log = logging.getLogger("rosgpt_local.cache")
MANIFEST = ".manifest.json"  # a folder entry's files: size, mtime_ns, sha256
HEADER = b"rosgpt-local-cache 1 sha256 "  # a file entry: HEADER + 64 hex digits + newline + payload
_warned: set[str] = set()  # one warning per damaged entry or unwritable folder and process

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


def warn_once(what: str, message: str) -> None:
    """Log ``message`` (one line) the first time ``what`` goes wrong in this process."""
    if what not in _warned:
        _warned.add(what)
        log.warning("rosgpt-local: %s", message)


def _unlink(path: Path) -> None:
    try:
        path.unlink(missing_ok=True)
    except OSError:
        pass  # read-only: nothing was written there either


def write_atomically(path: Path, data: bytes) -> bool:
    """Write a cache file (``HEADER`` with the payload's sha256, then ``data``) so that a
    concurrent reader sees it whole or not at all (a temporary file, then a rename). A failure
    (disk full, read-only) leaves no file, warns once and returns False; it raises nothing."""
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    digest = hashlib.sha256(data).hexdigest().encode()
    try:
        with open(tmp, "wb") as f:
            f.write(HEADER + digest + b"\n")
            f.write(data)
        tmp.replace(path)
        return True
    except OSError as e:
        _unlink(tmp)
        warn_once(str(path.parent), f"cannot write the cache at {path.parent} ({e.strerror or e}): going on uncached")
        return False


def read_checked(path: Path) -> bytes | None:
    """The payload of a file ``write_atomically`` wrote, or None: absent, unreadable, or not
    whole (truncated, garbled, or written by an older version); a damaged file is removed, with
    one warning, so that it is rebuilt."""
    try:
        raw = path.read_bytes()
    except OSError:
        return None
    head = len(HEADER) + 65
    digest, data = raw[len(HEADER) : head - 1], raw[head:]
    if raw.startswith(HEADER) and raw[head - 1 : head] == b"\n" and hashlib.sha256(data).hexdigest().encode() == digest:
        return data
    why = "its sha256 does not match" if raw.startswith(HEADER) else "no header: damaged, or an older version's"
    warn_once(str(path), f"the cache file {path} is not whole ({why}): rebuilding it")
    _unlink(path)
    return None


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(1 << 22):
            h.update(chunk)
    return h.hexdigest()


def seal(entry: Path) -> None:
    """Write ``entry``'s manifest: each file's size, mtime and sha256 (after the entry is written)."""
    files = {}
    for p in sorted(entry.iterdir()):
        if p.is_file() and p.name != MANIFEST:
            st = p.stat()
            files[p.name] = {"size": st.st_size, "mtime_ns": st.st_mtime_ns, "sha256": _sha256(p)}
    _write_manifest(entry, files)


def _write_manifest(entry: Path, files: dict) -> None:
    (entry / MANIFEST).write_text(json.dumps({"version": 1, "files": files}, indent=1), encoding="utf-8")


def check(entry: Path) -> str | None:
    """None where the folder entry is whole; else what is wrong with it (no manifest, a file
    missing, of another size, or changed since it was sealed). Sizes are compared on every call;
    a file whose mtime moved is hashed again, and its new mtime recorded where its hash holds."""
    try:
        files = json.loads((entry / MANIFEST).read_text(encoding="utf-8"))["files"]
        assert isinstance(files, dict) and files
    except (OSError, ValueError, KeyError, TypeError, AssertionError):
        return "it has no manifest of its files"
    moved = False
    for name, want in files.items():
        p = entry / name
        try:
            st = p.stat()
        except OSError:
            return f"{name} is missing"
        if st.st_size != want["size"]:
            return f"{name} has {st.st_size} bytes, not {want['size']}"
        if st.st_mtime_ns != want["mtime_ns"]:
            if _sha256(p) != want["sha256"]:
                return f"{name} changed after it was written (its sha256 does not match)"
            want["mtime_ns"], moved = st.st_mtime_ns, True
    if moved:  # the same bytes, touched: hash them once, not on every use
        try:
            _write_manifest(entry, files)
        except OSError:
            pass
    return None


def usable(entry: Path) -> bool:
    """Whether the folder entry can be used as it is; a damaged one is reported (once) and is to be
    rebuilt by the caller (``replace_dir`` puts the new one in its place)."""
    why = check(entry)
    if why is not None:
        warn_once(str(entry), f"the cache entry {entry} is damaged ({why}): rebuilding it")
    return why is None


def replace_dir(tmp: Path, target: Path) -> None:
    """Move the finished folder ``tmp`` to ``target``, in place of a damaged one if it is there (a
    rename cannot replace a folder that holds files, so the old one is renamed aside first)."""
    if target.exists() or target.is_symlink():
        old = target.with_name(f".old-{target.name}-{os.getpid()}")
        os.replace(target, old)
        try:
            os.replace(tmp, target)
        finally:
            if old.is_symlink() or not old.is_dir():
                _unlink(old)
            else:
                shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(tmp, target)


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
