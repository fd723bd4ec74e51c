"""The training-data generator: valid samples, full coverage of the ontology, determinism, no leakage."""

import re

import pytest

from rosgpt_local import OntologyError, load_ontology
from rosgpt_local.convert import to_wire
from rosgpt_local.training.data import Generator, format_number, from_recipe, generate, normalise, number_words
from rosgpt_local.training.heldout import heldout_texts, leak_key
from rosgpt_local.units import DIMENSIONS, LARGE_UNITS, parse_number


@pytest.fixture(scope="module")
def onto():
    return load_ontology()


@pytest.fixture(scope="module")
def heldout():
    return heldout_texts()   # CI has ../shared: this fails, not skips, where the evaluation data is missing


@pytest.fixture(scope="module")
def shipped(heldout):
    """Exactly the data set the shipped ground model was trained on (its registry recipe)."""
    from rosgpt_local.registry import DEFAULT_MODEL, _registry

    return from_recipe(_registry()[DEFAULT_MODEL]["recipe"]["settings"], heldout)


def test_every_sample_validates_and_converts(onto, shipped):
    from rosgpt_local.compiler import compile_ontology

    c = compile_ontology(onto)
    for s in shipped:
        c.validate_decoded(list(s.steps))
        c.validate_wire(to_wire(onto, list(s.steps))[0])


def test_coverage_of_actions_words_units_places_and_phrasing(onto, shipped):
    steps = [st for s in shipped for st in s.steps]
    texts = " || ".join(s.text.lower() for s in shipped)
    assert {st["action"] for st in steps} == set(onto.action_names)
    for a in onto.actions:
        mine = [st for st in steps if st["action"] == a.name]
        for p in a.params:
            if p.type == "bool":   # each value, and each word people use for it, appears
                assert {st[p.key] for st in mine} >= {p.words[True][0], p.words[False][0], None}
                for value, ws in p.words.items():
                    extra = a.phrasing.get("words", {}).get(p.name, {}).get(value, [])
                    for w in list(ws) + extra:
                        assert re.search(rf"\b{re.escape(w.lower())}\b", texts), (a.name, p.name, w)
            if p.type == "quantity":  # stated and unstated; every unit of its dimension
                said = [st[p.key] for st in mine if st[p.key] is not None]
                assert said and any(st[p.key] is None for st in mine)
                units = {q.split(" ", 1)[1] for q in said}
                want = set(DIMENSIONS[p.dimension]["units"]) - LARGE_UNITS  # miles: only for ranges that reach one
                assert units >= want, want - units
            if p.type == "place":
                assert {st[p.key] for st in mine} == set(onto.world.place_names)
                for w in onto.world.all_place_words():
                    assert w.lower() in texts, w
        if a.one_of:  # distance alone, duration alone, both, neither
            combos = {tuple(st[a.param(n).key] is not None for n in a.one_of) for st in mine}
            assert len(combos) == 2 ** len(a.one_of)
        for idiom in a.phrasing.get("idioms", []):
            pats = [re.escape(w.lower()).replace(r"\{n\}", r"\w+") for w in idiom["say"]]
            assert any(re.search(p, texts) for p in pats), idiom
    assert sum(1 for s in shipped if not s.steps) > 100                     # [] texts
    assert {len(s.steps) for s in shipped} >= {0, 1, 2, 3, 4, 5}
    for j in onto.phrasing["joiners"]:
        assert j.lower() in texts, j
    numbers_in_words = [s for s in shipped if re.search(r"\b(two|three|forty|half a|one hundred)\b", s.text.lower())]
    assert len(numbers_in_words) > 200
    outside = [o for o in onto.phrasing["outside"] if "{" not in o]
    assert sum(o in texts for o in outside) > len(outside) * 0.8


def test_targets_write_digits_and_canonical_words(onto, shipped):
    for s in shipped[:500]:
        for st in s.steps:
            for k, v in st.items():
                if isinstance(v, str) and k not in ("action", "place", "direction"):
                    assert re.fullmatch(r"[0-9]+([.][0-9]+)? \S.*", v), v
            if st.get("place"):
                assert st["place"] in onto.world.place_names


def test_shipped_adapter_was_trained_on_exactly_this_data(shipped):
    """The registry entry records the sha256 of its training set: the repository regenerates it."""
    import hashlib

    from rosgpt_local.registry import DEFAULT_MODEL, _registry
    from rosgpt_local.training.train import data_jsonl

    want = _registry()[DEFAULT_MODEL]["recipe"]["data_sha256"]
    assert hashlib.sha256(data_jsonl(shipped).encode("utf-8")).hexdigest() == want


def changed_data_files(rec: dict) -> list[str]:
    """The files of a recipe's ``data_files`` whose sha256 is not the recorded one now."""
    from rosgpt_local.training.data import data_files

    now = data_files(rec["settings"])
    return sorted(f for f in set(now) | set(rec["data_files"]) if now.get(f) != rec["data_files"].get(f))


def _shipped_runs() -> list[tuple[str, dict]]:
    """(model, run recipe) for every training run of a shipped model: a soup has several."""
    from rosgpt_local.registry import _registry, recipe_parts

    tuned = {n: d["recipe"] for n, d in _registry().items() if d.get("recipe")}
    assert {"smollm2-135m-rosgpt", "smollm2-135m-rosgpt-uav", "smollm2-135m-rosgpt-arm"} <= set(tuned)
    return [(f"{n} (run {i})", r) for n, rec in tuned.items() for i, r in enumerate(recipe_parts(rec), 1)]


def test_a_recipe_names_the_file_its_data_was_drawn_from_that_changed():
    """Every shipped run records its data's files, and a change to one (here a neighbour's
    ontology, which the arm's outside clauses borrow from) is named. A diagnostic, not a pin: a
    file may change (a comment) while the data still regenerates, which the next test checks."""
    from rosgpt_local.training.data import data_files

    runs = _shipped_runs()
    assert all("data_files" in r for _, r in runs), [n for n, r in runs if "data_files" not in r]
    arm = next(r for n, r in runs if n.startswith("smollm2-135m-rosgpt-arm "))
    assert {"uav.yaml", "ground_robot.yaml", "arm_cell.json"} <= set(arm["data_files"])
    now = {**arm, "data_files": data_files(arm["settings"])}
    assert changed_data_files(now) == []
    stale = {**now, "data_files": {**now["data_files"], "uav.yaml": "0" * 64}}
    assert changed_data_files(stale) == ["uav.yaml"]


def test_every_shipped_adapter_regenerates_from_its_recipe(heldout):
    """Each robot's model too (each run of a soup): its ontology file, sample count and seed give
    exactly its data."""
    import hashlib

    from rosgpt_local.training.train import data_jsonl

    for name, rec in _shipped_runs():
        st = rec["settings"]
        data = from_recipe(st, heldout)
        changed = changed_data_files(rec)
        assert hashlib.sha256(data_jsonl(data).encode("utf-8")).hexdigest() == rec["data_sha256"], (
            f"{name}: its recorded data no longer regenerates; files changed since: {changed or 'none (code)'}"
        )
        assert (f"--ontology {st['ontology']} " in rec["command"]) == bool(st["ontology"]), name


def test_same_seed_same_data_other_seed_other_data(onto):
    a, b, c = generate(onto, 300, 5), generate(onto, 300, 5), generate(onto, 300, 6)
    assert a == b and a != c
    assert len({normalise(s.text) for s in a}) == 300   # distinct


def test_no_heldout_text_in_training_data(shipped, heldout):
    assert len(heldout) > 3000      # the dev set's own rows and ~3000 evaluation commands
    banned = {leak_key(t) for t in heldout}
    leaked = [s.text for s in shipped if leak_key(s.text) in banned]
    assert not leaked, leaked[:5]


def test_exclude_removes_what_would_be_generated(onto):
    first = generate(onto, 200, 11)
    # a number word standing alone: not in "twenty two", "point two", "hundred ten", "two point five"
    alone = r"(?<![\w-])(?<!ty )(?<!point )(?<!hundred )(two|three|four|five|ten)(?![\w-])(?! (point|hundred|and))"
    worded = [s for s in first if re.search(alone, s.text)]
    assert len(worded) > 5
    digits = [re.sub(alone, lambda m: str(_words_value(m.group(1))).rstrip("0").rstrip("."), s.text) for s in worded]
    again = generate(onto, 200, 11, exclude=[first[0].text.upper() + "  ", *digits])
    keys = {leak_key(s.text) for s in again}
    assert leak_key(first[0].text) not in keys
    assert not keys & {leak_key(s.text) for s in worded}, digits   # "move three meters" = "move 3 meters"


@pytest.mark.parametrize("value", [1, 2, 7, 13, 45, 90, 120, 270, 0.5, 2.5, 0.25, 1.5])
def test_number_words_say_the_number(value):
    import random

    rnd = random.Random(0)
    for _ in range(5):
        words, _singular = number_words(value, rnd)
        assert _words_value(words) == pytest.approx(value), words
    assert format_number(value) == (str(int(value)) if value == int(value) else str(value))


def _words_value(words: str) -> float:
    """An independent reading of the generator's number words (units.NUMBER_WORDS + composition)."""
    w = words.replace("-", " ").replace(" and a half", " +0.5").replace(" and ", " ")
    total, cur = 0.0, 0.0
    for tok in w.split():
        if tok == "+0.5":
            cur += 0.5
        elif tok == "hundred":
            cur = (cur or 1) * 100
        else:
            cur += parse_number(tok) if tok not in ("a", "quarter", "half") else {"a": 1, "quarter": 0.25, "half": 0.5}[tok]
    total += cur
    if words in ("half a", "a half"):
        return 0.5
    if words == "a quarter":
        return 0.25
    return total


def test_new_robot_brings_its_own_phrasing(tmp_path):
    import yaml

    d = {"name": "lamp_bot", "description": "a lamp robot",
         "actions": [{"name": "dim", "description": "dim the light",
                      "params": [{"name": "seconds", "type": "quantity", "dimension": "time", "default": 1.0},
                                 {"name": "on", "type": "bool", "default": True,
                                  "words": {"true": ["on"], "false": ["off"]}}],
                      "phrasing": {"verbs": ["dim", "lower"],
                                   "quantity": {"seconds": {"typical": [1, 60], "say": ["for {q}"]}}}}],
         "phrasing": {"nothing": ["hello lamp"]}}
    f = tmp_path / "lamp.yaml"
    f.write_text(yaml.safe_dump(d))
    samples = generate(load_ontology(f), 40, 0)
    assert all(st["action"] == "dim" for s in samples for st in s.steps)
    assert any(s.steps and s.steps[0]["seconds"] for s in samples)


@pytest.mark.parametrize("phrasing, match", [
    ({"verbs": "move"}, "expected a non-empty list of strings"),
    ({"colour": ["red"]}, "unknown key"),
    ({"quantity": {"distance": {"typical": [5, 1], "say": ["{q}"]}}}, "0 < lo < hi"),
    ({"quantity": {"distance": {"typical": [1, 5], "say": ["far"]}}}, "must contain {q}"),
    ({"quantity": {"is_forward": {"typical": [1, 5], "say": ["{q}"]}}}, "not a quantity parameter"),
    ({"idioms": [{"say": ["zoom"], "set": {"warp": 9}}]}, "not a parameter"),
    ({"say": ["go {speed}"]}, "slot {speed} names no parameter"),
    ({"say": ["go {is_forward:maybe}"]}, "takes \\['true', 'false'\\]"),
    ({"say": ["go [far"]}, "unbalanced or nested"),
    ({"say": ["go {distance}"]}, r"slot \{distance\} needs quantity.distance.typical"),
    ({"words": {"distance": {"true": ["far"]}}}, "not a bool or enum parameter"),
    ({"words": {"is_forward": {"true": ["ahead", ""]}}}, r"words\.is_forward\.true: expected a non-empty list of strings"),
])
def test_bad_phrasing_is_refused_with_its_place(tmp_path, phrasing, match):
    import yaml

    d = yaml.safe_load(open(load_ontology().source))
    d["actions"][0]["phrasing"] = phrasing
    d["world"] = "default"
    f = tmp_path / "o.yaml"
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(OntologyError, match=match) as e:
        load_ontology(f)
    assert "actions[0] (move).phrasing" in str(e.value)


def test_ontology_without_phrasing_cannot_generate(tmp_path):
    import yaml

    d = {"name": "x", "actions": [{"name": "beep", "params": []}]}
    f = tmp_path / "x.yaml"
    f.write_text(yaml.safe_dump(d))
    with pytest.raises(OntologyError, match="no action has a phrasing section"):
        Generator(load_ontology(f))


def test_heldout_needs_the_evaluation_folder(monkeypatch, tmp_path):
    from rosgpt_local import InputError

    monkeypatch.setenv("ROSGPT_EVAL_DIR", str(tmp_path))
    with pytest.raises(InputError, match="set ROSGPT_EVAL_DIR"):
        heldout_texts()
    assert heldout_texts(require_eval=False)   # the dev set's own rows are still there


# -- robots with enum and tuple parameters (ROSGPT's UAV and arm) -------------------------------
@pytest.fixture(scope="module", params=["uav", "robotic_arm"])
def robot(request, heldout):
    o = load_ontology(request.param)
    return o, generate(o, 1500, 0, heldout)


def test_every_action_and_enum_value_of_the_other_robots_is_taught(robot):
    onto, samples = robot
    steps = [st for s in samples for st in s.steps]
    assert {st["action"] for st in steps} == set(onto.action_names)
    for a in onto.actions:
        for p in a.params:
            if p.type == "enum":  # every value, as its canonical word
                seen = {st[p.key] for st in steps if st["action"] == a.name}
                assert set(p.values) <= seen, (a.name, p.name, set(p.values) - seen)
            if p.type != "const":  # said; left null (its default) only where it may be
                vals = [st[p.key] for st in steps if st["action"] == a.name]
                may_skip = p.optional or p.default is not None or p.wire == "none"  # a distance or a time
                assert any(v is not None for v in vals), (a.name, p.name)
                assert any(v is None for v in vals) == may_skip, (a.name, p.name)
    assert sum(not s.steps for s in samples) > 50   # outside-only and nothing texts: []


def test_silent_slots_set_what_the_words_imply():
    o = load_ontology("uav")
    ups = [s.steps[0] for s in generate(o, 1500, 1) if len(s.steps) == 1 and s.steps[0]["action"] == "fly"
           and re.search(r"\b(ascend|climb)\b", s.text.lower())]
    assert len(ups) > 10 and all(st["direction"] == "up" for st in ups)


def test_coordinates_are_copied_as_the_text_gives_them():
    o = load_ontology("uav")
    samples = generate(o, 800, 2)
    seen = {2: 0, 3: 0}
    for s in samples:
        for st in s.steps:
            value = st.get("coordinates") or st.get("location")
            if value:
                nums = value.strip("()").split(", ")
                seen[len(nums)] += 1
                for n in nums:  # the number the text says, in the tuple the model writes
                    assert re.search(rf"(?<![\d.]){re.escape(n)}(?![\d])", s.text), (s.text, value)
    assert seen[2] > 20 and seen[3] > 20
    for st in (st for s in samples for st in s.steps):  # and ROSGPT's wire form comes out
        if st["action"] == "navigate_to_point":
            wire = to_wire(o, [st])[0][0]["params"]["coordinates"]
            assert wire["type"] == "tuple" and wire["value"].startswith("(")


def test_wire_unit_is_the_typical_range_and_the_unit_said_most():
    """The arm extends in centimeters: its typical range and its most common unit are cm."""
    o = load_ontology("robotic_arm")
    lengths = [st["length"] for s in generate(o, 800, 3) for st in s.steps
               if st["action"] == "extend_arm" and st["length"]]
    cm = [v for v in lengths if v.split()[1].startswith("centimeter") or v.endswith(" cm")]
    assert len(cm) > 0.4 * len(lengths)
    wire = [to_wire(o, [{"action": "extend_arm", "length": v, "speed": None}])[0][0]
            ["params"]["extension_length"]["value"] for v in lengths]
    assert max(wire) <= 100 and min(wire) > 0
