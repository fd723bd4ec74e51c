"""Input files that once cost minutes, gigabytes or a crash are refused with one clear line
(issue 31): sizes, nesting, alias bombs, huge integers, huge worlds; and an output that cannot be
written is said as such, not as an internal error."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import yaml

from rosgpt_local import OntologyError, PlanError, WorldError, load_ontology, limits
from rosgpt_local.plans import load_plan
from rosgpt_local.world import load_world
from rosgpt_local.ontology import ontology_path

GROUND = ontology_path("ground_robot")


def _ontology(tmp_path, change):
    data = yaml.safe_load(GROUND.read_text(encoding="utf-8"))
    data["world"] = "default_house"
    change(data)
    p = tmp_path / "o.yaml"
    p.write_text(yaml.safe_dump(data), encoding="utf-8")
    return p


def test_the_shipped_files_are_well_inside_the_limits():
    for name in ("ground_robot", "uav", "robotic_arm"):
        text = ontology_path(name).read_text(encoding="utf-8")
        assert len(text.encode()) < limits.FILE_BYTES["ontology"] / 20
        load_ontology(name)   # check_tree passes


def test_a_long_field_is_refused_naming_it(tmp_path):
    p = _ontology(tmp_path, lambda d: d.__setitem__("description", "x" * 1_000_000))
    with pytest.raises(OntologyError, match=r"o.yaml: description: a text of 1000000 characters, over the 2000"):
        load_ontology(p)
    p = _ontology(tmp_path, lambda d: d["actions"][0].__setitem__("description", "y" * 2001))
    with pytest.raises(OntologyError, match=r"actions\[0\]\.description: a text of 2001 characters"):
        load_ontology(p)


def test_an_oversized_file_is_refused_before_it_is_parsed(tmp_path):
    p = tmp_path / "big.yaml"
    p.write_bytes(b"#" * (limits.FILE_BYTES["ontology"] + 1))
    with pytest.raises(OntologyError, match=r"big.yaml: 1,048,577 bytes, over the 1,048,576 an ontology file may have"):
        load_ontology(p)
    w = tmp_path / "w.json"
    w.write_bytes(b" " * (limits.FILE_BYTES["world"] + 1))
    with pytest.raises(WorldError, match="a world file may have"):
        load_world(w)


def test_deep_nesting_is_refused_not_a_recursion_error(tmp_path):
    p = tmp_path / "deep.yaml"
    p.write_text("name: x\nactions: " + "[" * 100_000 + "]" * 100_000 + "\n", encoding="utf-8")
    with pytest.raises(OntologyError, match="nested too deeply to be an ontology"):
        load_ontology(p)
    p.write_text("name: x\nactions: " + "[" * 40 + "]" * 40 + "\n", encoding="utf-8")
    with pytest.raises(OntologyError, match=r"actions(\[0\])+: nested more than 32 levels deep"):
        load_ontology(p)
    w = tmp_path / "deep.json"
    w.write_text('{"name": ' + "[" * 100_000 + "]" * 100_000 + "}", encoding="utf-8")
    with pytest.raises(WorldError, match="nested too deeply to be a world"):
        load_world(w)


def test_an_alias_bomb_is_refused_in_one_line(tmp_path):
    lines = ["name: x", 'a0: &a0 ["lol"]']
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]
    lines += ["examples: [*a8]", "actions: []"]
    p = tmp_path / "bomb.yaml"
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(OntologyError) as e:
        load_ontology(p)
    assert "more than 100,000 values (aliases expanded)" in str(e.value) and "\n" not in str(e.value)


def test_a_5000_digit_integer_is_refused(tmp_path):
    huge = "9" * 5000
    plan = tmp_path / "plan.json"
    plan.write_text('[{"action": "move", "params": {"distance": ' + huge + "}}]", encoding="utf-8")
    with pytest.raises(PlanError, match="a number too long to be a plan's"):
        load_plan(plan)
    p = tmp_path / "o.yaml"
    p.write_text(f"name: x\nmax_steps: {huge}\nactions: []\n", encoding="utf-8")
    with pytest.raises(OntologyError, match="not valid YAML"):
        load_ontology(p)


def _world(tmp_path, bounds):
    with open(load_world().source, encoding="utf-8") as f:
        data = json.load(f)
    data["bounds"] = bounds
    p = tmp_path / "w.json"
    p.write_text(json.dumps(data), encoding="utf-8")
    return p


def test_a_world_too_large_is_refused_and_a_large_one_gets_a_coarser_grid(tmp_path):
    with pytest.raises(WorldError, match=r"bounds: 1e\+09 m across, over the 100000 m a world may be"):
        load_world(_world(tmp_path, [0, 0, 1e9, 10]))
    from rosgpt_local.sim.planner import GridPlanner

    big = load_world(_world(tmp_path, [-150, -150, 150, 150]))     # 300 m: 2.6 GB at 5 cm once
    g = GridPlanner(big, radius=0.2)
    assert g.nx * g.ny <= limits.GRID_CELLS * 1.01 and g.res == pytest.approx(0.3)
    home = GridPlanner(load_world(), radius=0.2)
    assert home.res == 0.05                                       # the house keeps its 5 cm cells


def _cli(*args, stdout=None):
    return subprocess.run([sys.executable, "-m", "rosgpt_local", *args], stdout=stdout,
                          stderr=subprocess.PIPE, text=True, timeout=300)


def test_an_output_that_cannot_be_written_is_an_error_of_its_own():
    with open("/dev/full", "w") as full:
        r = _cli("compile", "--check", "ground_robot", stdout=full)
    assert r.returncode == 2, r.stderr
    assert r.stderr.strip().splitlines()[-1] == "rosgpt-local: error: cannot write the output (No space left on device)"
