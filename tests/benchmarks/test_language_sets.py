"""The dev sets in Spanish, French and German (benchmarks/data/LANGUAGES.md): frozen by hash before
any multilingual training, valid golds with canonical (English) values, every class covered, no
text that is another set's, and kept out of the training data."""

from __future__ import annotations

import hashlib
import json
import sys
from collections import Counter

import pytest

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))
import devset  # noqa: E402

DATA = REPO / "benchmarks" / "data"
LANGS = ("es", "fr", "de")
SIZE = {"ground_robot": 80, "uav": 30, "robotic_arm": 30}  # the minimum rows per language
CLASSES = ("plain", "multi_step", "repetition", "correction", "mixed", "nothing", "ordering")
SETS = [(robot, lang) for robot in SIZE for lang in LANGS]


def _rows(robot: str, lang: str) -> list[dict]:
    text = (DATA / f"{robot}_dev_{lang}.jsonl").read_text(encoding="utf-8")
    return [json.loads(x) for x in text.splitlines()]


def test_the_language_sets_are_the_frozen_ones():
    """They were written and frozen before the generator learnt any language but English: an
    edit shows here (languages.sha256, `sha256sum -c languages.sha256` in that folder)."""
    sums = dict(reversed(x.split()) for x in (DATA / "languages.sha256").read_text(encoding="utf-8").splitlines())
    assert sorted(sums) == sorted(f"{r}_dev_{lang}.jsonl" for r, lang in SETS)
    changed = [n for n, sha in sums.items() if hashlib.sha256((DATA / n).read_bytes()).hexdigest() != sha]
    assert changed == []


@pytest.mark.parametrize(("robot", "lang"), SETS)
def test_each_language_set_is_big_enough_valid_and_covers_every_class(robot, lang):
    rows = _rows(robot, lang)
    assert len(rows) >= SIZE[robot]
    assert len({r["id"] for r in rows}) == len(rows)
    assert {r["source"] for r in rows} == {f"dev-{lang}"} and {r["lang"] for r in rows} == {lang}
    assert devset.check(rows, robot) == []  # wire-valid golds, no few-shot example scored
    tags = Counter(t for r in rows for t in r["tags"])
    for c in CLASSES + (("place", "return") if robot == "ground_robot" else ()):
        assert tags[c] >= 2, (c, tags[c])
    assert all(r["gold"] == [] for r in rows if "nothing" in r["tags"])
    assert all(len(r["gold"]) >= 4 for r in rows if "long_sequence" in r["tags"])


def test_the_golds_keep_canonical_values():
    """The model writes the world's English place names and the ontology's enum values whatever
    the language (issue: "the wire format and every consumer are unchanged")."""
    from rosgpt_local import load_ontology

    places = set(load_ontology("ground_robot").world.place_names)
    said = {
        s["params"]["location"]["value"]
        for lang in LANGS
        for r in _rows("ground_robot", lang)
        for g in [r["gold"], *r.get("also_accept", [])]
        for s in g
        if s["action"] == "go_to_goal"
    }
    assert said and said <= places


def test_no_language_text_is_another_sets_text_and_training_keeps_them_out():
    from rosgpt_local.training.heldout import heldout_texts, leak_key

    mine = [r["text"] for robot, lang in SETS for r in _rows(robot, lang)]
    keys = Counter(leak_key(t) for t in mine)
    assert [k for k, n in keys.items() if n > 1] == []
    held = heldout_texts(require_eval=False)
    others = {leak_key(t) for t in held if t not in set(mine)}
    assert len(others) > 500 and sorted(set(keys) & others) == []
    assert set(mine) <= set(held)


def test_the_language_benchmark_reads_these_sets_and_refuses_an_unknown_one():
    import languages

    assert languages.language_rows("uav", "de") == _rows("uav", "de")
    with pytest.raises(SystemExit, match="no dev set uav_dev_it.jsonl"):
        languages.language_rows("uav", "it")
    with pytest.raises(SystemExit):
        languages.main(["--robots", "tractor"])
