"""The UAV's and the arm's labelled dev sets: size, storage by reference, valid golds, fresh JSONL."""

from __future__ import annotations

import json
import sys

import pytest

from tests.conftest import REPO, need_eval_data

sys.path.insert(0, str(REPO / "benchmarks"))
import devset  # noqa: E402
import robot_devsets as rd  # noqa: E402
from metrics import exact_match, same_value  # noqa: E402


@pytest.fixture(scope="module", params=sorted(rd.ROBOTS))
def robot(request):
    name = request.param
    return name, [json.loads(x) for x in rd.dev_path(name).read_text(encoding="utf-8").splitlines()]


def test_each_robot_has_at_least_100_rows_stored_by_reference(robot):
    name, rows = robot
    assert len(rows) >= 100
    ev = [r for r in rows if r["source"] == "rosgpt_eval"]
    assert len(ev) >= 100 and sum(r["source"] == "own" for r in rows) >= 20
    file = rd.ROBOTS[name][0]
    for r in ev:   # the unlicensed text is not copied: file, line and hash only
        assert "text" not in r and r["file"] == file and len(r["text_sha256"]) == 64
    assert len({r["id"] for r in rows}) == len(rows)
    tags = {t for r in rows for t in r["tags"]}
    assert {"multi_step", "units", "out_of_ontology", "nothing"} <= tags
    actions = {c["action"] for r in rows for c in r["gold"]}
    from rosgpt_local import load_ontology

    assert actions == set(load_ontology(name).action_names)   # every action is scored somewhere


def test_golds_are_wire_valid_and_no_example_is_scored(robot):
    name, rows = robot
    for r in rows:
        r.setdefault("text", f"line {r.get('line')}")
    assert devset.check(rows, name) == []
    from rosgpt_local import load_ontology

    example = load_ontology(name).examples[0].text
    assert any("few-shot example" in p for p in devset.check([dict(rows[0], text=example)], name))
    broken = dict(rows[0], gold=[{"action": rows[0]["gold"][0]["action"] if rows[0]["gold"] else "land",
                                  "params": {"nonsense": 1}}])
    assert any("not valid wire format" in p for p in devset.check([broken], name))


def test_jsonl_is_generated_from_the_labels_and_texts_load_by_hash():
    need_eval_data()
    assert rd.main(["--check"]) == 0
    for name in rd.ROBOTS:
        rows = rd.load_robot_dev(name)
        assert rows.missing == 0 and all(r["text"] for r in rows)


def test_a_row_read_from_the_wrong_file_is_refused(tmp_path):
    """A UAV row's line number read from the ground robot's file fails its hash."""
    need_eval_data()
    row = json.loads(rd.dev_path("uav").read_text(encoding="utf-8").splitlines()[0])
    f = tmp_path / "dev.jsonl"
    f.write_text(json.dumps(dict(row, file="ground_robot_commands.txt")) + "\n")
    with pytest.raises(ValueError, match="ground_robot_commands.txt does not match its hash"):
        devset.load_dev(f)


def test_label_helpers_follow_the_rules():
    fly = rd.F("forward", 40 * rd.MPH, d=rd.MI)["params"]   # a distance is flown for d / v seconds
    assert fly["duration"] == pytest.approx(90, abs=0.01) and fly["direction"] == {"type": "str", "value": "forward"}
    assert rd.F("forward", d=500)["params"]["duration"] == 100   # the default 5 m/s
    assert rd.H()["params"]["duration"] == {"type": "float", "value": 10}
    assert rd.GR(15 * rd.KGF)["params"]["force"]["value"] == pytest.approx(147.1, abs=0.01)
    assert rd.J("wrist", 30)["params"]["direction"]["value"] == "clockwise"   # the ontology default


def test_coordinates_compare_by_their_numbers():
    assert same_value("(40.6892, -74.0445, 30)", "(40.6892, -74.0445, 30.0)")
    assert not same_value("(40.6892, -74.0445)", "(40.6892, -74.0445, 30)")
    assert not same_value("(40.6893, -74.0445)", "(40.6892, -74.0445)")   # a copied digit is exact
    assert not same_value("(1.2.3, 4)", "(1.2, 4)")   # not numbers: compared as text, no crash
    row = {"gold": [rd.NAV("(1.5, 2, 30)")]}
    assert exact_match([rd.NAV("(1.5, 2.0, 30)")], row)
    assert not exact_match([rd.NAV("(1.5, 2.1, 30)")], row)


def test_rosgpts_own_scores_are_read_from_its_summary_file():
    """REPORT.md quotes ROSGPT's mean scores for the UAV and the arm from the evaluation data's
    summary file, not from numbers typed into the benchmark."""
    need_eval_data()
    import robots_accuracy

    scores = robots_accuracy.rosgpt_scores((devset.eval_dir() / robots_accuracy.SUMMARY_FILE).read_text())
    assert set(scores) == {"uav", "robotic_arm"}
    for robot, s in scores.items():
        assert set(s) == {f"{m}, rated by {r}" for m in ("GPT-4", "GPT-3.5") for r in ("GPT-4", "people")}, robot
        assert all(0 <= v <= 5 for v in s.values()), s
    assert scores["uav"]["GPT-4, rated by people"] != scores["robotic_arm"]["GPT-4, rated by people"]
