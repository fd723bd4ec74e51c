"""The ground robot's phenomena dev set (benchmarks/phenomena.py): valid golds, every phenomenon
covered, no text that is a blind, dev, evaluation or example text, and kept out of training."""

from __future__ import annotations

import sys
from collections import Counter

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))
import devset  # noqa: E402
import phenomena  # noqa: E402

PHENOMENA = ("repetition", "correction", "return", "leave", "long_sequence", "mixed", "speech", "ordering")


def test_the_set_is_valid_and_covers_every_phenomenon():
    rows = phenomena.load_rows()
    assert len(rows) >= 40 and len({r["id"] for r in rows}) == len(rows)
    assert devset.check(rows, "ground_robot") == []  # wire-valid golds, no few-shot example scored
    tags = Counter(t for r in rows for t in r["tags"])
    assert all(tags[p] >= 3 for p in PHENOMENA), tags
    assert all(len(r["gold"]) >= 4 for r in rows if "long_sequence" in r["tags"])
    assert all(r["gold"] == [] for r in rows if "nothing" in r["tags"])


def test_no_text_is_another_sets_and_training_keeps_them_out():
    from rosgpt_local import load_ontology
    from rosgpt_local.training.heldout import heldout_texts, leak_key

    mine = {r["text"] for r in phenomena.load_rows()}
    held = heldout_texts(require_eval=False)
    assert mine <= set(held)  # generate() never writes one of them
    others = {leak_key(t) for t in held if t not in mine}
    others |= {leak_key(e.text) for e in load_ontology("ground_robot").examples}
    assert sorted(t for t in mine if leak_key(t) in others) == []


def test_by_tag_counts_exact_rows_per_phenomenon():
    recs = [{"tags": ["repetition", "words"], "exact": True}, {"tags": ["repetition"], "exact": False}]
    assert phenomena.by_tag(recs) == {"repetition": [1, 2], "words": [1, 1]}
