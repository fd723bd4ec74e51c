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
    (lambda d: d["places"][3]["names"].update(es=["cocina", "comedor"]), r"places\[3\].names.es: 'comedor' names another place"),
    (lambda d: d["places"][3]["names"].update(it=["cucina"]), r"places\[3\].names: 'it' is not a language"),
    (lambda d: d["places"][3]["names"].update(es=[]), r"places\[3\].names.es: expected a non-empty list"),
    (lambda d: d["places"][3].update(names=["cocina"]), r"places\[3\].names: expected \{language: \[words\]\}"),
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


def test_places_in_other_languages_resolve_but_only_named_languages_reach_the_grammar():
    """The world says what Spanish, French and German call each place; any of those words resolves
    to the canonical English name (the model may copy it), and the grammar's word list stays
    English unless languages are asked for, so the shipped grammars are as they were built."""
    w = load_world()
    for word in ("cocina", "cuisine", "Küche", "salle de bain", "Badezimmer", "despacho", "casa", "Zuhause"):
        assert w.resolve(word).name in w.place_names
    assert w.resolve("Küche").name == "kitchen" and w.resolve("casa").name == "docking station"
    english = w.all_place_words()
    assert english == w.place_names + list(w.aliases) and "cocina" not in english
    spanish = w.all_place_words(("en", "es"))
    assert spanish[: len(english)] == english and "cocina" in spanish and "Küche" not in spanish
    assert len(set(w.all_place_words(("en", "es", "fr", "de")))) == len(w.all_place_words(("en", "es", "fr", "de")))
    assert w.to_dict()["places"][3]["names"]["de"] == ["die Küche", "Küche"]  # with its article first
