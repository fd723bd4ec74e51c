"""The dev set's integrity and the scoring rules the benchmark report depends on."""

from __future__ import annotations

import json
import sys

import pytest

from tests.conftest import REPO, need_eval_data

sys.path.insert(0, str(REPO / "benchmarks"))
import devset  # noqa: E402
from devset import G, M, R  # noqa: E402
from metrics import exact_match, field_scores, parse_gpt_line, summarise  # noqa: E402


@pytest.fixture(scope="module")
def jsonl_rows():
    return [json.loads(line) for line in devset.DEV_PATH.read_text(encoding="utf-8").splitlines()]


def test_dev_set_size_sources_and_whole_groups(jsonl_rows):
    assert len(jsonl_rows) >= 200
    by = {}
    for r in jsonl_rows:
        by.setdefault(r["source"], []).append(r)
    assert len(by["rosgpt_eval"]) >= 100
    groups = {}
    for r in by["rosgpt_eval"]:
        groups.setdefault(r["group"], set()).add(r["line"])
        assert "text" not in r and len(r["text_sha256"]) == 64  # the unlicensed text is not copied
    # whole 5-line groups (one line of group 7 is a paper command and is kept as the paper's)
    assert all(len(lines) >= 4 for lines in groups.values())
    assert sum(len(v) == 5 for v in groups.values()) >= 20
    assert len(by["paper"]) == 15 and sum("line" in r for r in by["paper"]) == 2   # 2 quotes are evaluation lines
    assert all("text" not in r for r in jsonl_rows if "line" in r)
    paper = {r["text"] for r in by["paper"] if "text" in r}
    for quoted in ("Move 1 meter forward for two seconds.", "Go to the kitchen and stop.",
                   "move backward for 2 meter then rotate 20 second unlike the earth around the sun."):
        assert quoted in paper
    assert {"units", "words", "multi_step", "out_of_ontology", "nothing"} <= {t for r in jsonl_rows for t in r["tags"]}


def test_every_gold_is_wire_valid_and_no_example_is_scored(jsonl_rows):
    for r in jsonl_rows:
        r.setdefault("text", f"line {r.get('line')}")  # texts of evaluation rows are not needed here
    assert devset.check(jsonl_rows) == []
    from rosgpt_local import load_ontology

    office, meters = (e.text for e in load_ontology().examples[:2])   # the ontology's own examples
    assert (office, meters) == ("Drive over to the office", "Roll forward 2.5 meters")
    for text in (office, f"go home and then {office.upper()}!", "Turn left, roll forward two point five meters"):
        bad = dict(jsonl_rows[0], text=text)   # the example whole, as one clause, with number words
        assert any("few-shot example" in p for p in devset.check([bad])), text
    near = dict(jsonl_rows[0], text="Roll forward 2.5 meters quickly")   # a clause that is not an example
    assert devset.check([near]) == []
    broken = dict(jsonl_rows[0], gold=[{"action": "move", "params": {"distance": "far"}}])
    assert any("not valid wire format" in p for p in devset.check([broken]))


def test_jsonl_is_generated_from_the_labels_and_hashes_match():
    need_eval_data()
    assert devset.main(["--check"]) == 0
    rows = devset.load_dev()
    assert rows.missing == 0 and all(r["text"] for r in rows)


def test_load_dev_refuses_a_changed_evaluation_line(tmp_path, jsonl_rows):
    lines = ["x"] * 1000
    with pytest.raises(ValueError, match="does not match its hash"):
        devset.load_dev(eval_lines=lines)
    f = tmp_path / "dev.jsonl"
    f.write_text("\n".join(json.dumps(r) for r in jsonl_rows if "line" not in r) + "\n")
    assert len(devset.load_dev(f, eval_lines=lines)) == len(jsonl_rows) - sum("line" in r for r in jsonl_rows)


def test_label_helpers_follow_the_rules():
    assert M(2.4, t=2)["params"]["linear_speed"] == 1.2          # speed = distance / time
    assert M(None, t=3)["params"] == {"is_forward": True, "distance": None, "duration": 3,
                                      "linear_speed": 0.5, "unit": "meter"}
    assert R()["params"]["angle"] == 90 and R()["params"]["is_clockwise"] is False
    assert R(90, t=3)["params"]["angular_velocity"] == 30


@pytest.fixture(scope="module")
def default_world():
    from rosgpt_local import load_world

    return load_world()


def test_exact_match_tolerances(default_world):
    row = {"gold": [R(90, True), M(3)]}
    assert exact_match([R(90.5, True), M(3.02)], row)               # within 1 %
    assert not exact_match([R(95, True), M(3)], row)
    assert not exact_match([M(3), R(90, True)], row)                # order matters
    assert not exact_match([R(90, True)], row)                      # a dropped step
    extra = M(3)
    extra["params"]["duration"] = 4
    assert not exact_match([R(90, True), extra], row)               # a stated value the gold lacks
    no_unit = M(3)
    del no_unit["params"]["unit"]
    assert exact_match([R(90, True), no_unit], row)                 # unit is not compared
    assert exact_match([G("Living Room")], {"gold": [G("living room")]})
    assert exact_match([G("home")], {"gold": [G("docking station")]}, default_world)
    assert exact_match([M(1)], {"gold": [R(180), M(1)], "also_accept": [[M(1)]]})
    assert exact_match([M(1, v=1)], {"gold": [M(1)]}, skip={"linear_speed"})
    assert not exact_match(None, {"gold": []}) and exact_match([], {"gold": []})


def test_field_scores_count_only_aligned_actions():
    f = field_scores([R(90, True), M(5)], [R(90, False), M(5), G("kitchen")])
    assert f["rotate.action"] == [1, 1] and f["rotate.is_clockwise"] == [0, 1]
    assert f["move.distance"] == [1, 1] and f["go_to_goal.action"] == [0, 1]
    assert "go_to_goal.location" not in f


def test_parse_gpt_line_formats():
    text, cmds, err = parse_gpt_line('Turn, then go.,[\'{"action": "rotate", "params": {}}\', \'{}\']')
    assert text == "Turn, then go." and cmds == [{"action": "rotate", "params": {}}] and err is None
    text, cmds, err = parse_gpt_line("Stop.;['{}']")
    assert text == "Stop." and cmds == [] and err is None
    assert parse_gpt_line("Go.,['not json']")[1] is None
    assert "no [...]" in parse_gpt_line("Go. nothing")[2]


def test_summarise_rates_and_latency():
    recs = [{"parsed": True, "valid": True, "invented": False, "executable": True, "exact": True,
             "latency_ms": 100.0, "tokens": 10, "status": "valid"},
            {"parsed": False, "valid": False, "invented": False, "executable": False, "exact": False,
             "latency_ms": 300.0, "tokens": 30, "status": "invalid_json"}]
    s = summarise(recs)
    assert s["schema_valid_rate"] == 0.5 and s["exact_accuracy"] == 0.5 and s["latency_ms_p50"] == 200.0
    assert s["tokens_per_s"] == 100.0 and s["statuses"] == {"invalid_json": 1, "valid": 1}
