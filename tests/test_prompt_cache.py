"""The prompt (built from the ontology alone), the disk cache, and the grammar index cache."""

from __future__ import annotations

import json
import pickle

import pytest

from rosgpt_local import cache, load_ontology
from rosgpt_local.prompt import build_messages, render_steps, short_system_prompt, system_prompt


@pytest.fixture(scope="module")
def onto():
    return load_ontology()


def test_the_system_prompt_names_every_action_key_and_place(onto):
    text = system_prompt(onto)
    for a in onto.actions:
        assert f'"{a.name}"' in text
        for p in a.params:
            assert (f'"{p.key}"' in text) == (p.type != "const"), p.name   # consts are the code's
    for place in onto.world.all_place_words():
        assert place in text
    import dataclasses

    told = dataclasses.replace(onto, instructions=("Never leave the house.",))
    assert system_prompt(told).endswith("\nNever leave the house.") and "Never leave" not in text


def test_few_shot_turns_are_the_ontologys_examples_in_the_grammars_own_form(onto):
    msgs = build_messages(onto, "turn left", few_shot=True)
    assert msgs[0]["role"] == "system" and msgs[-1] == {"role": "user", "content": "turn left"}
    pairs = msgs[1:-1]
    assert len(pairs) == 2 * len(onto.examples)
    for ex, (u, a) in zip(onto.examples, zip(pairs[::2], pairs[1::2], strict=True), strict=True):
        assert u == {"role": "user", "content": ex.text}
        assert a["role"] == "assistant" and json.loads(a["content"]) == list(ex.steps)
        assert a["content"] == render_steps(ex.steps) and " " not in a["content"].replace(ex.text, "").split('"')[0]


def test_the_short_prompt_is_one_line_and_has_no_examples(onto):
    msgs = build_messages(onto, "go home", few_shot=False, style="short")
    assert [m["role"] for m in msgs] == ["system", "user"]
    assert msgs[0]["content"] == short_system_prompt(onto) and "\n" not in msgs[0]["content"]
    with pytest.raises(ValueError, match="unknown prompt style"):
        build_messages(onto, "go home", style="long")


def test_cache_dir_follows_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("ROSGPT_LOCAL_CACHE", str(tmp_path / "c"))
    d = cache.cache_dir("index")
    assert d == tmp_path / "c" / "index" and d.is_dir()
    for off in ("off", "0", "no", "false", "OFF"):
        monkeypatch.setenv("ROSGPT_LOCAL_CACHE", off)
        assert cache.cache_dir("index") is None
    blocker = tmp_path / "file"
    blocker.write_text("x")
    monkeypatch.setenv("ROSGPT_LOCAL_CACHE", str(blocker))   # unwritable: run uncached, do not fail
    assert cache.cache_dir("index") is None


def test_prune_keeps_the_most_recently_used_entries_and_drops_stale_leftovers(tmp_path):
    import os
    import time

    d = tmp_path / "models"
    d.mkdir()
    now = time.time()
    for i in range(5):  # entry i last used i hours ago
        (d / f"m{i}").mkdir()
        (d / f"m{i}" / "model.safetensors").write_bytes(b"x")
        os.utime(d / f"m{i}", (now - 3600 * i, now - 3600 * i))
    (d / "old-file").write_text("x")
    os.utime(d / "old-file", (now - 9 * 3600, now - 9 * 3600))
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    (d / "link").symlink_to(outside)
    os.utime(d / "link", (now - 10 * 3600, now - 10 * 3600), follow_symlinks=False)
    os.utime(outside, (now - 10 * 3600, now - 10 * 3600))
    for name, age in ((".tmp-crashed", 25 * 3600), (".tmp-writing", 60)):
        (d / name).mkdir()
        os.utime(d / name, (now - age, now - age))
    cache.touch(d / "m4")  # used just now: the most recent
    removed = cache.prune(d, keep=3, protect=d / "m3")
    left = sorted(p.name for p in d.iterdir())
    assert left == [".tmp-writing", "m0", "m1", "m3", "m4"], left  # m3 protected, m4 touched
    assert sorted(p.name for p in removed) == [".tmp-crashed", "link", "m2", "old-file"]
    assert outside.is_dir()  # a link is unlinked, never followed
    assert cache.prune(tmp_path / "no-such-folder", keep=1) == []
    cache.touch(tmp_path / "gone")  # a use of what is not there is no error


def test_saving_a_model_copy_prunes_the_models_cache(tiny_model_dir, tmp_path):
    import os

    from transformers import AutoModelForCausalLM, AutoTokenizer

    from rosgpt_local.backends.transformers_backend import MODEL_COPIES, _save_atomically

    d = tmp_path / "models"
    d.mkdir()
    for i in range(MODEL_COPIES + 2):
        (d / f"old{i}").mkdir()
        os.utime(d / f"old{i}", (1e9 + i, 1e9 + i))
    tok, model = AutoTokenizer.from_pretrained(tiny_model_dir), AutoModelForCausalLM.from_pretrained(tiny_model_dir)
    _save_atomically(d / "new", tok, model)
    assert (d / "new" / "model.safetensors").exists()
    left = {p.name for p in d.iterdir()}
    assert len(left) == MODEL_COPIES and "new" in left and "old0" not in left and "old1" not in left


def test_a_cache_file_is_written_whole_or_not_at_all(tmp_path):
    assert cache.write_atomically(tmp_path / "a.bin", b"data")
    assert cache.read_checked(tmp_path / "a.bin") == b"data" and [p.name for p in tmp_path.iterdir()] == ["a.bin"]
    assert not cache.write_atomically(tmp_path / "missing-folder" / "b.bin", b"x")  # cannot be written: no error
    assert not (tmp_path / "missing-folder").exists()


@pytest.mark.parametrize("damage", ["truncated", "garbled header", "garbled data", "no header", "empty"])
def test_a_damaged_cache_file_is_never_read_and_is_removed(tmp_path, damage, caplog):
    path = tmp_path / "entry.bin"
    payload = bytes(range(256)) * 40
    cache.write_atomically(path, payload)
    raw = bytearray(path.read_bytes())
    if damage == "truncated":
        raw = raw[:-100]
    elif damage == "garbled header":
        raw[len(cache.HEADER) + 3] ^= 0x01        # a digit of the recorded sha256
    elif damage == "garbled data":
        raw[len(raw) // 2] ^= 0x40
    elif damage == "no header":
        raw = bytearray(payload)                   # what the previous version wrote
    else:
        raw = bytearray()
    path.write_bytes(bytes(raw))
    with caplog.at_level("WARNING", logger="rosgpt_local.cache"):
        assert cache.read_checked(path) is None
    assert not path.exists()                                   # so that it is written afresh
    assert [r.getMessage() for r in caplog.records if "not whole" in r.getMessage()] or damage == "empty", caplog.text
    assert cache.read_checked(tmp_path / "absent.bin") is None  # absent: None, no warning needed


def _entry(tmp_path):
    e = tmp_path / "entry"
    e.mkdir()
    (e / "model.safetensors").write_bytes(bytes(range(256)) * 64)
    (e / "tokenizer.json").write_text('{"a": 1}')
    cache.seal(e)
    return e


def test_a_sealed_folder_entry_is_checked_by_size_always_and_by_hash_when_touched(tmp_path):
    import os

    e = _entry(tmp_path)
    assert cache.check(e) is None and cache.usable(e)
    os.utime(e / "tokenizer.json", (1e9, 1e9))          # the same bytes, touched: hashed once, still whole
    assert cache.check(e) is None
    assert json.loads((e / cache.MANIFEST).read_text())["files"]["tokenizer.json"]["mtime_ns"] == 10**18
    data = bytearray((e / "model.safetensors").read_bytes())
    data[5000] ^= 0xFF                                  # garbled inside the data: same size, new mtime
    (e / "model.safetensors").write_bytes(bytes(data))
    assert "model.safetensors changed after it was written" in cache.check(e)
    (e / "model.safetensors").write_bytes(bytes(data[:-1]))
    assert "model.safetensors has 16383 bytes, not 16384" in cache.check(e)
    (e / "model.safetensors").unlink()
    assert cache.check(e) == "model.safetensors is missing"
    (e / cache.MANIFEST).write_text("{not json")
    assert cache.check(e) == "it has no manifest of its files"
    assert not cache.usable(e)


def test_replace_dir_puts_a_new_entry_in_place_of_an_old_one(tmp_path):
    old = _entry(tmp_path)
    new = tmp_path / ".tmp-new"
    new.mkdir()
    (new / "config.json").write_text("{}")
    cache.replace_dir(new, old)
    assert sorted(p.name for p in old.iterdir()) == ["config.json"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["entry"]    # nothing left aside
    again = tmp_path / ".tmp-again"
    again.mkdir()
    cache.replace_dir(again, tmp_path / "fresh")                       # no old one: a plain rename
    assert (tmp_path / "fresh").is_dir() and not again.exists()


def test_an_unwritable_cache_file_warns_once_and_fails_nothing(tmp_path, caplog, read_only):
    d = tmp_path / "ro"
    d.mkdir()
    with read_only(d), caplog.at_level("WARNING", logger="rosgpt_local.cache"):
        assert not cache.write_atomically(d / "a.bin", b"x")
        assert not cache.write_atomically(d / "b.bin", b"y")
    warned = [r.getMessage() for r in caplog.records]
    assert len(warned) == 1 and "cannot write the cache at" in warned[0] and "going on uncached" in warned[0], warned
    assert list(d.iterdir()) == []


def test_cache_keys_are_stable_and_distinguish_their_parts():
    assert cache.key("a", 1) == cache.key("a", 1)
    assert cache.key("a", 1) != cache.key("a1") != cache.key("a", "1", None)
    assert len(cache.key("x")) == 24 and cache.key("\ud800") == cache.key("\ud800")   # any str


def test_the_grammar_index_is_cached_on_disk_and_a_corrupt_entry_is_rebuilt(tmp_path, monkeypatch,
                                                                            smollm2_tokenizer):
    from rosgpt_local.backends import outlines_constraint as oc

    monkeypatch.setenv("ROSGPT_LOCAL_CACHE", str(tmp_path))
    monkeypatch.setattr(oc, "_MEMO", {})
    # a small schema: the caching is what is tested (the ontology's grammar took ~20 s a build here)
    schema = json.dumps({"type": "array", "items": {"enum": ["left", "right", "kitchen"]}, "maxItems": 3})
    first = oc.build_index(smollm2_tokenizer, schema)

    def same(a, b):
        return a.get_transitions() == b.get_transitions() and a.get_final_states() == b.get_final_states()

    files = list((tmp_path / "index").glob("*.pickle"))
    assert len(files) == 1
    monkeypatch.setattr(oc, "_MEMO", {})          # a new process: from the disk this time
    again = oc.build_index(smollm2_tokenizer, schema)
    assert same(again, first) and again is not first
    files[0].write_bytes(b"truncated")            # a corrupt entry: rebuilt, and rewritten
    monkeypatch.setattr(oc, "_MEMO", {})
    rebuilt = oc.build_index(smollm2_tokenizer, schema)
    assert same(rebuilt, first)
    assert pickle.loads(cache.read_checked(files[0])) is not None
    other = oc.build_index(smollm2_tokenizer, schema, whitespace_pattern=r"[ ]?")
    assert len(list((tmp_path / "index").glob("*.pickle"))) == 2 and not same(other, first)
