import json

import pytest

from rosgpt_local import WorldError, load_world
from rosgpt_local.world import DEFAULT_WORLD_PATH


def test_default_house_places_and_aliases():
    w = load_world()
    assert set(w.place_names) == {"kitchen", "living room", "bedroom", "bathroom", "dining room", "office", "docking station"}
    for alias in ("home", "dock", "charging station", "Home", "CHARGING_STATION"):
        assert w.resolve(alias).name == "docking station"
    assert w.start_place.name == "docking station"


def test_unknown_place_lists_known_places():
    with pytest.raises(WorldError, match="unknown place 'garage'.*known places: docking station, living room"):
        load_world().resolve("garage")


@pytest.mark.parametrize("mutate,match", [
    (lambda d: d.pop("walls"), "missing required key 'walls'"),
    (lambda d: d["walls"].append([0, 0, 1]), r"walls\[14\]: expected \[x1, y1, x2, y2\]"),
    (lambda d: d["places"][1].update(x="near"), r"places\[1\].x: expected a finite number, got 'near'"),
    (lambda d: d["places"][2].update(aliases=["home"]), "name or alias 'home' is used twice"),
    (lambda d: d["places"][3].update(x=50), "outside bounds"),
    (lambda d: d.update(start="garage"), "start: unknown place 'garage'"),
])
def test_bad_world_file_gets_a_clear_error(tmp_path, mutate, match):
    d = json.loads(DEFAULT_WORLD_PATH.read_text())
    mutate(d)
    p = tmp_path / "w.json"
    p.write_text(json.dumps(d))
    with pytest.raises(WorldError, match=match):
        load_world(p)


def test_world_file_not_json(tmp_path):
    p = tmp_path / "w.json"
    p.write_bytes(b"\xff\xfe{")
    with pytest.raises(WorldError, match="not valid UTF-8 JSON"):
        load_world(p)
