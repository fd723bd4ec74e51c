"""The disk cache under faults, on the real default model (issue 31): a damaged entry of every kind
is found, reported with one warning line and rebuilt, and a read-only or full cache never fails a
command. Each run is a new process, as a user's next command is; every run must give the answers
of the first, whole-cache run (a damaged copy once gave ``[]`` to every command, ``valid: true``)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

TEXTS = ["turn left 90 degrees", "go to the kitchen", "move forward 2 meters"]
CODE = (
    "import json\n"
    "from rosgpt_local import Translator\n"
    "tr = Translator()\n"
    f"print(json.dumps([tr.translate(t).commands for t in {TEXTS!r}]))\n"
)


def run(cache):
    env = {**os.environ, "ROSGPT_LOCAL_CACHE": str(cache)}
    p = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    warnings = [ln for ln in p.stderr.splitlines() if ln.startswith("rosgpt-local: ")]
    return json.loads(p.stdout.splitlines()[-1]), warnings


def entries(cache):
    models = sorted((p for p in (cache / "models").iterdir() if not p.name.startswith(".")),
                    key=lambda p: p.stat().st_mtime)
    return models, sorted((cache / "index").glob("*.pickle")), sorted((cache / "calibration").glob("*.pt"),
                                                                     key=lambda p: p.stat().st_mtime)


def flip(path, at):
    data = bytearray(path.read_bytes())
    data[at] ^= 0x55
    path.write_bytes(bytes(data))


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    """A cache built by two runs (the first writes the model copies, the second the calibration),
    and the first run's answers."""
    cache = tmp_path_factory.mktemp("cache")
    answers, warned = run(cache)
    assert warned == [] and all(answers), (answers, warned)
    assert run(cache) == (answers, [])
    models, index, calibration = entries(cache)
    assert len(models) == 2 and len(index) == 1 and len(calibration) == 1, (models, index, calibration)
    return cache, answers


def test_damaged_entries_are_rebuilt_with_one_warning_each(whole):
    cache, answers = whole
    (_, merged), (index,), _ = entries(cache)
    weights = merged / "model.safetensors"
    flip(weights, weights.stat().st_size // 2)             # garbled inside the data area: same size
    flip(index, 40)                                       # garbled header (a digit of its sha256)
    got, warned = run(cache)
    assert got == answers and len(warned) == 2, (got, warned)
    assert any(f"the cache entry {merged} is damaged (model.safetensors changed after it was written" in w
               and w.endswith("rebuilding it") for w in warned), warned
    assert any(f"the cache file {index} is not whole (its sha256 does not match): rebuilding it" in w for w in warned)
    assert run(cache) == (answers, [])                    # whole again: no warning, nothing rebuilt

    *_, (*_, calibration) = entries(cache)                # the calibration of the rebuilt copy
    flip(calibration, calibration.stat().st_size - 20)    # garbled, though torch might still load it
    got, warned = run(cache)
    assert got == answers and len(warned) == 1 and f"the cache file {calibration} is not whole" in warned[0]

    tokenizer = merged / "tokenizer.json"
    tokenizer.write_text(tokenizer.read_text(encoding="utf-8")[:-10], encoding="utf-8")     # truncated
    got, warned = run(cache)
    assert got == answers and len(warned) == 1 and "(tokenizer.json has " in warned[0], warned
    for name in ("config.json", "chat_template.jinja"):   # edited: a space more
        (merged / name).write_text((merged / name).read_text(encoding="utf-8") + " ", encoding="utf-8")
    got, warned = run(cache)
    assert got == answers and len(warned) == 1 and "(chat_template.jinja has " in warned[0], warned
    assert run(cache) == (answers, [])


def test_a_read_only_cache_fails_no_command(whole, read_only):
    cache, answers = whole
    *_, calibrations = entries(cache)
    for c in calibrations:
        c.unlink()                                        # to be measured, and not writable
    with read_only(cache):
        got, warned = run(cache)
    assert got == answers
    assert len(warned) == 1 and "cannot write the cache at" in warned[0] and "going on uncached" in warned[0], warned


def test_a_full_cache_fails_no_command(whole, small_disk):
    _, answers = whole
    got, warned = run(small_disk("4m"))                  # no room for a model copy (~540 MB)
    assert got == answers
    assert warned and all("cannot write the cache at" in w for w in warned), warned
