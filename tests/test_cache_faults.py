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
    """A cache built by two runs (the first writes the merged copy, the second the calibration),
    and the first run's answers. The dequantised base is the real cache's, linked (it is never
    damaged here, and dequantising costs ~18 s); built here where the real cache has none."""
    from rosgpt_local import cache as disk_cache
    from rosgpt_local.backends.transformers_backend import _gguf_cache_dir
    from rosgpt_local.registry import resolve_model

    cache = tmp_path_factory.mktemp("cache")
    base = _gguf_cache_dir(resolve_model(None))
    if base is not None and (base / "config.json").exists() and disk_cache.check(base) is None:
        (cache / "models").mkdir()
        (cache / "models" / base.name).symlink_to(base)
    answers, warned = run(cache)
    assert warned == [] and all(answers), (answers, warned)
    assert run(cache) == (answers, [])
    models, index, calibration = entries(cache)
    assert len(models) == 2 and len(index) == 1 and len(calibration) == 1, (models, index, calibration)
    return cache, answers


def test_damaged_entries_are_rebuilt_with_one_warning_each(whole):
    """Each kind of damage is caught by the manifest or the header (the unit tests in
    test_prompt_cache.py take them one by one); here they are made at once on the real entries,
    and the next runs must answer as the whole cache did."""
    cache, answers = whole
    (_, merged), (index,), _ = entries(cache)
    weights = merged / "model.safetensors"
    flip(weights, weights.stat().st_size // 2)             # garbled inside the data area: same size
    tokenizer = merged / "tokenizer.json"
    tokenizer.write_text(tokenizer.read_text(encoding="utf-8")[:-10], encoding="utf-8")     # truncated
    for name in ("config.json", "chat_template.jinja"):   # edited: a space more
        (merged / name).write_text((merged / name).read_text(encoding="utf-8") + " ", encoding="utf-8")
    flip(index, 40)                                       # garbled header (a digit of its sha256)
    got, warned = run(cache)
    assert got == answers and len(warned) == 2, (got, warned)
    # the first damaged file in the manifest's (sorted) order is named
    assert any(f"the cache entry {merged} is damaged (chat_template.jinja has " in w
               and w.endswith("rebuilding it") for w in warned), warned
    assert any(f"the cache file {index} is not whole (its sha256 does not match): rebuilding it" in w for w in warned)
    assert run(cache) == (answers, [])                    # whole again: no warning, nothing rebuilt

    *_, (*_, calibration) = entries(cache)                # the calibration of the rebuilt copy
    flip(calibration, calibration.stat().st_size - 20)    # garbled, though torch might still load it
    got, warned = run(cache)
    assert got == answers and len(warned) == 1 and f"the cache file {calibration} is not whole" in warned[0]


def test_a_read_only_cache_fails_no_command(whole, read_only):
    cache, answers = whole
    *_, calibrations = entries(cache)
    for c in calibrations:
        c.unlink()                                        # to be measured, and not writable
    with read_only(cache):
        got, warned = run(cache)
    assert got == answers
    assert len(warned) == 1 and "cannot write the cache at" in warned[0] and "going on uncached" in warned[0], warned


def test_a_full_cache_fails_no_load(tiny_model_dir, small_disk, caplog):
    """A model copy that does not fit (a real 1 MB tmpfs): one warning, no exception, nothing left
    behind. (benchmarks/faults.py runs the default model on a full cache end to end.)"""
    from transformers import AutoModelForCausalLM, AutoTokenizer

    from rosgpt_local.backends.transformers_backend import _save_atomically

    d = small_disk("1m")
    tok, model = AutoTokenizer.from_pretrained(tiny_model_dir), AutoModelForCausalLM.from_pretrained(tiny_model_dir)
    with caplog.at_level("WARNING", logger="rosgpt_local.cache"):
        _save_atomically(d / "entry", tok, model)
    assert [r.getMessage() for r in caplog.records if "cannot write the cache at" in r.getMessage()], caplog.text
    assert list(d.iterdir()) == []


def test_a_tuned_model_that_answers_nothing_to_its_own_examples_fails_the_load():
    """Damage no file check sees (issue 31): the real tuned model with its last norm garbled in
    memory, as a flipped exponent bit does, answered ``[]`` to every command with ``valid: true``.
    The ontology's examples catch it at the first empty answer: ModelError, on every try (nothing
    is served unchecked); the undamaged model passes with one short translation."""
    import torch

    from rosgpt_local import ModelError, Translator
    from rosgpt_local.backends import load_backend
    from rosgpt_local.registry import resolve_model

    backend = load_backend(resolve_model(None), "loop")
    whole = Translator(backend=backend)
    assert whole.translate("go to the kitchen").commands[0]["action"] == "go_to_goal"
    assert whole.translate("good morning").commands == []       # checked here, and passed
    with torch.no_grad():
        backend.model.model.norm.weight.zero_()
    damaged = Translator(backend=backend)
    for _ in range(2):
        with pytest.raises(ModelError, match=r"answered \[\] to every one, so its weights are damaged"):
            damaged.translate("go to the kitchen")
