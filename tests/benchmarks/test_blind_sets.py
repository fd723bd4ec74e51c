"""The blind sets (benchmarks/data/BLIND.md): frozen by hash, valid golds, every class covered, no
text that is a dev-set, evaluation or few-shot text, and kept out of the training data."""

from __future__ import annotations

import json
import sys
from collections import Counter

import pytest

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))
import devset  # noqa: E402

DATA = REPO / "benchmarks" / "data"
SIZE = {"ground_robot": 80, "uav": 50, "robotic_arm": 50}  # the minimum rows per robot
# every class of the issue, per robot (BLIND.md): at least this many rows each
CLASSES = ("plain", "repetition", "long_sequence", "correction", "mixed", "nothing", "ordering", "speech")
OWN = {"ground_robot": ("return",), "uav": ("distance", "return"), "robotic_arm": ("position", "retract")}


def _rows(robot: str) -> list[dict]:
    return [json.loads(x) for x in (DATA / f"{robot}_blind.jsonl").read_text(encoding="utf-8").splitlines()]


def test_the_blind_sets_are_the_frozen_ones():
    """Any edit to a blind set shows here: they were frozen before the generator changed
    (blind_sets.frozen checks each file against blind.sha256, and raises naming the one that changed)."""
    import blind_sets

    assert sorted(blind_sets.frozen()) == sorted(f"{r}_blind.jsonl" for r in SIZE)


@pytest.mark.parametrize("robot", sorted(SIZE))
def test_each_blind_set_is_big_enough_valid_and_covers_every_class(robot):
    rows = _rows(robot)
    assert len(rows) >= SIZE[robot]
    assert len({r["id"] for r in rows}) == len(rows) and {r["source"] for r in rows} == {"blind"}
    assert devset.check(rows, robot) == []  # wire-valid golds, no few-shot example scored
    tags = Counter(t for r in rows for t in r["tags"])
    for c in CLASSES + OWN[robot]:
        assert tags[c] >= 3, (c, tags[c])
    assert all(r["gold"] == [] for r in rows if "nothing" in r["tags"])
    assert all(len(r["gold"]) >= 4 for r in rows if "long_sequence" in r["tags"])


def test_no_blind_text_is_a_dev_evaluation_or_example_text():
    """Compared by ``leak_key`` (case, punctuation, number words folded), against every dev-set
    text, every ROSGPT evaluation command where the data is here, and the few-shot examples."""
    from rosgpt_local import load_ontology
    from rosgpt_local.training.heldout import heldout_texts, leak_key

    blind = {r["text"] for robot in SIZE for r in _rows(robot)}
    others = {leak_key(t) for t in heldout_texts(require_eval=False) if t not in blind}
    others |= {leak_key(e.text) for robot in SIZE for e in load_ontology(robot).examples}
    assert len(others) > 500  # the dev sets at least
    assert sorted(t for t in blind if leak_key(t) in others) == []


def test_the_training_data_keeps_the_blind_texts_out():
    from rosgpt_local.training.heldout import heldout_texts

    held = set(heldout_texts(require_eval=False))
    assert all(r["text"] in held for robot in SIZE for r in _rows(robot))


def test_the_scoring_script_runs_once_and_only_on_the_frozen_sets(tmp_path, monkeypatch, capsys):
    """blind_sets.py reads the misses a single time: it needs --final, refuses once its results
    exist, and refuses sets that differ from the frozen ones (checked before any model loads)."""
    import shutil

    import blind_sets as bs

    assert bs.main([]) == 2 and "--final" in capsys.readouterr().err
    done = tmp_path / "blind_sets.json"
    done.write_text("{}")
    monkeypatch.setattr(bs, "OUT", done)
    assert bs.main(["--final"]) == 2 and "scored already" in capsys.readouterr().err
    assert bs.frozen_at() == "d83b9e4" and set(bs.frozen()) == {f"{r}_blind.jsonl" for r in SIZE}
    copy = tmp_path / "data"
    shutil.copytree(DATA, copy)
    with (copy / "uav_blind.jsonl").open("a", encoding="utf-8") as f:
        f.write("\n")
    monkeypatch.setattr(bs, "DATA", copy)
    with pytest.raises(ValueError, match="uav_blind.jsonl is not the frozen blind set"):
        bs.frozen()
