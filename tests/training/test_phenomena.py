"""The rewrites that teach how people really talk (training/phenomena.py): each keeps the text and
its steps true to each other, every rewritten sample is valid, and data without them is unchanged."""

from __future__ import annotations

import dataclasses

import re
from pathlib import Path

import pytest

from rosgpt_local import load_ontology
from rosgpt_local.compiler import compile_ontology
from rosgpt_local.errors import OntologyError
from rosgpt_local.training.data import generate, normalise
from rosgpt_local.training.phenomena import Phenomena

ROBOTS = ("ground_robot", "uav", "robotic_arm")


@pytest.fixture(scope="module", params=ROBOTS)
def ph(request):
    return Phenomena(load_ontology(request.param), seed=11)


def _unit(steps):
    """The shortest run of steps whose repetition is ``steps``."""
    for k in range(1, len(steps) + 1):
        if len(steps) % k == 0 and steps == steps[:k] * (len(steps) // k):
            return steps[:k]
    return steps


def test_a_repetition_says_its_steps_once_and_gets_them_n_times(ph):
    for _ in range(60):
        s = ph.repeat()
        unit = _unit(s.steps)
        assert len(unit) in (1, 2) and 2 <= len(s.steps) // len(unit) <= 4, s
        assert len(s.steps) <= ph.onto.max_steps
        said = s.text.lower()
        assert "times" in said or "twice" in said or any(a.strip(" ,.").lower() in said for a in ph.ph["again"]), s


def test_a_correction_leaves_only_the_step_that_replaced_the_first(ph):
    fixes = [c.strip().lower() for c in ph.ph["correction"]]
    for _ in range(60):
        s = ph.correct()
        assert len(s.steps) == 1
        assert any(f in s.text.lower() for f in fixes), s


def test_a_plain_pair_of_one_action_keeps_both_steps_in_order(ph):
    """The contrast to a correction: the same two clauses with an ordinary joiner, no correction
    words, and both steps, first the first."""
    fixes = [c.strip(" ,").lower() for c in ph.ph["correction"]]
    for _ in range(60):
        s = ph.pair()
        assert len(s.steps) == 2 and s.steps[0]["action"] == s.steps[1]["action"], s
        assert not any(f in s.text.lower() for f in fixes), s


def test_going_back_to_the_start_is_the_worlds_start_place():
    onto = load_ontology("ground_robot")
    p = Phenomena(onto, seed=3)
    start = onto.world.start_place.name
    for _ in range(40):
        s = p.return_home(p.gen.sample())
        assert s.steps[-1]["action"] == "go_to_goal" and s.steps[-1]["place"] == start, s


def test_a_place_left_is_no_goal():
    onto = load_ontology("ground_robot")
    p = Phenomena(onto, seed=4)
    n = 0
    while n < 30:
        base = p.gen.sample()
        if len(base.steps) != 1:
            continue
        s = p.leave(base)
        n += 1
        assert s.steps == base.steps
        left = re.search(r"(?:leave|out of|exit) the ([\w ]+?)(?: and|,|$)", s.text)
        assert left, s
        goal = base.steps[0].get("place")
        assert goal is None or onto.world.resolve(left.group(1)).name != goal, s


def test_another_robots_clause_adds_no_step_and_shares_no_action(ph):
    mine = {a.name for a in ph.onto.actions}
    assert ph.others() and all(a.name not in mine for g in ph.others() for a in g.actions)
    for _ in range(30):
        base = ph.gen.sample()
        assert ph.other_robot(base).steps == base.steps


def test_speech_style_has_no_capitals_or_punctuation_and_says_most_numbers(ph):
    digits = words = 0
    for _ in range(80):
        base = ph.gen.sample()
        s = ph.speech(base)
        assert s.steps == base.steps
        assert s.text == s.text.lower() and not re.search(r"[.,;:!?()\"]", s.text), s
        digits += len(re.findall(r"\d+", s.text))
        words += len(re.findall(r"\d+", base.text))
    assert digits < 0.5 * words  # most numbers said as words


def test_generated_data_with_phenomena_is_valid_distinct_deterministic_and_has_every_kind(ph):
    onto = ph.onto
    a = generate(onto, 300, seed=2, phenomena=0.6)
    assert a == generate(onto, 300, seed=2, phenomena=0.6)
    assert len({normalise(s.text) for s in a}) == 300
    compiled = compile_ontology(onto)
    for s in a:
        compiled.validate_decoded(list(s.steps))
    assert a != generate(onto, 300, seed=2)  # ... and they change the data
    texts = " ".join(s.text.lower() for s in a)
    for marker in ("times", *(c.strip(" ,").lower() for c in onto.phrasing["correction"][:1])):
        assert marker in texts
    assert any(s.text == s.text.lower() and not re.search(r"[.,!?]", s.text) for s in a)  # speech style


def test_no_phenomena_draws_nothing_from_them(monkeypatch):
    """Data made with phenomena=0 (every shipped recipe) never builds a rewriter."""
    import rosgpt_local.training.phenomena as mod

    monkeypatch.setattr(mod.Phenomena, "__init__", lambda *a, **k: pytest.fail("built"))
    assert len(generate(load_ontology(), 50, seed=1)) == 50


@pytest.mark.parametrize("key, value, message", [
    ("misheard", ["to two"], "is not 'word|as written'"),
    ("repeat", ["again and again"], "has no {n}"),
    ("leave", ["leave now and "], "has no {place}"),
])
def test_phrasing_for_phenomena_is_checked_with_its_field_path(tmp_path, key, value, message):
    def edit(d):
        d["phrasing"][key] = value

    with pytest.raises(OntologyError, match=re.escape(f"phrasing.{key}[0]") + ".*" + re.escape(message)):
        load_ontology(_variant(tmp_path, "ground_robot", edit))


def _variant(tmp_path, robot, edit):
    """A copy of a packaged ontology file, changed by ``edit`` (its world path kept valid)."""
    import yaml

    src = Path(load_ontology(robot).source)
    d = yaml.safe_load(src.read_text(encoding="utf-8"))
    edit(d)
    d["world"] = str((src.parent / d["world"]).resolve()) if d["world"] not in ("default",) else "default"
    out = tmp_path / "robot.yaml"
    out.write_text(yaml.safe_dump(d), encoding="utf-8")
    return out


def test_cli_train_refuses_a_share_outside_0_to_1(capsys):
    from rosgpt_local.cli import main

    assert main(["train", "--out", "/tmp/x", "--phenomena", "1.5"]) == 2
    assert "--phenomena" in capsys.readouterr().err


def _speech_like(s) -> bool:
    return s.text == s.text.lower() and not re.search(r"[.,!?]", s.text)


def test_a_speech_share_writes_plain_samples_speech_style_and_none_leaves_the_data_as_it_was():
    onto = load_ontology("uav")
    before = generate(onto, 200, seed=4, phenomena=0.4)
    assert generate(onto, 200, seed=4, phenomena=0.4, speech=0.0) == before  # every shipped recipe
    more = generate(onto, 200, seed=4, phenomena=0.4, speech=0.5)
    compiled = compile_ontology(onto)
    for s in more:
        compiled.validate_decoded(list(s.steps))
    plain_speech = sum(_speech_like(s) and bool(s.steps) for s in more)
    assert plain_speech > 1.5 * sum(_speech_like(s) and bool(s.steps) for s in before) + 20
    # alone, without phenomena, and in another language: its number words
    es = generate(onto, 150, seed=5, langs={"es": 0.95}, speech=0.6)
    assert sum(_speech_like(s) for s in es) > 0.4 * len(es)
    assert re.search(r"\b(dos|tres|cinco|diez|veinte|treinta)\b", " ".join(s.text for s in es if _speech_like(s)))
    with pytest.raises(ValueError, match="speech is a share"):
        generate(onto, 5, speech=1.5)


def test_cli_train_refuses_a_speech_share_outside_0_to_1(capsys):
    from rosgpt_local.cli import main

    assert main(["train", "--out", "/tmp/x", "--speech", "-0.1"]) == 2
    assert "--speech" in capsys.readouterr().err


def test_cli_train_refuses_an_unknown_mix(capsys):
    from rosgpt_local.cli import main

    assert main(["train", "--out", "/tmp/x", "--phenomena", "0.2", "--phenomena-mix", "9"]) == 2
    assert "--phenomena-mix" in capsys.readouterr().err


def test_a_mix_draws_only_its_own_kinds_and_new_recipes_use_the_newest():
    """Mix 1 (what the UAV and arm models were trained on) has no ``pair``; the newest has, and
    is what a new Recipe and ``generate`` use; a mix that does not exist is refused."""
    from rosgpt_local.training.phenomena import MIX, MIXES
    from rosgpt_local.training.train import Recipe

    onto = load_ontology()
    seen = {m: set() for m in MIXES}
    for m in MIXES:
        p = Phenomena(onto, seed=4, mix=m)
        for name in MIXES[m]:
            monkey = getattr(p, name)
            setattr(p, name, lambda *a, _n=name, _f=monkey, _m=m: (seen[_m].add(_n), _f(*a))[1])
        for _ in range(400):
            p.apply(p.gen.sample())
    assert seen[1] == set(MIXES[1]) and "pair" not in seen[1]
    assert "pair" in seen[MIX]
    assert Recipe().phenomena_mix == MIX
    assert generate(onto, 60, seed=3, phenomena=0.5) == generate(onto, 60, seed=3, phenomena=0.5, mix=MIX)
    assert generate(onto, 60, seed=3, phenomena=0.5) != generate(onto, 60, seed=3, phenomena=0.5, mix=1)
    with pytest.raises(ValueError, match="mix"):
        Phenomena(onto, mix=max(MIXES) + 1)


def test_say_own_templates_are_the_robots_own_not_its_neighbours():
    """The arm's ``say_own`` templates are drawn for the arm's data but never for another robot's
    outside clauses (so a neighbour's recorded training data still regenerates)."""
    arm = load_ontology("robotic_arm")
    full = {a.name: a.phrasing["say"] for a in arm.actions if "say" in a.phrasing}
    shared = {a.name: a.phrasing["say_shared"] for a in arm.actions if "say" in a.phrasing}
    assert len(full["grip_object"]) > shared["grip_object"]  # "raise it using {force}" is the arm's own
    drawn = {normalise(s.text) for s in generate(arm, 400, seed=3)}
    assert any("elongate the arm" in t or "protract the arm" in t for t in drawn)
    seen = 0
    for robot in ("uav", "ground_robot"):
        for g in Phenomena(load_ontology(robot), seed=0).others():
            for x in g.actions if g.onto.name == "robotic_arm" else []:
                assert x.phrasing["say"] == full[x.name][: shared[x.name]], (robot, x.name)
                seen += x.name == "grip_object"
    assert seen == 2  # both neighbours borrow the arm's grip, neither its own templates


def test_slot_forms_are_the_robots_own_and_move_no_other_draw_of_the_generator():
    """A quantity's ``slot`` forms ("for a period of 5 seconds") are said in the arm's own grips,
    never in a neighbour's borrowed grip; and the generator's other words are what they were
    without the forms (their own stream), so a form added changes those words alone."""
    arm = load_ontology("robotic_arm")
    grip = arm.action("grip_object")
    forms = grip.phrasing["quantity"]["duration"]["slot"]
    assert "a period of {q}" in forms
    said = [normalise(s.text) for s in generate(arm, 300, seed=3)]
    assert any(re.search(r"for a (period|duration|total) of", t) for t in said)
    for g in Phenomena(load_ontology("uav"), seed=0).others():
        for x in g.actions:
            assert all("slot" not in q for q in x.phrasing.get("quantity", {}).values()), x.name
    bare = dataclasses.replace(grip, phrasing={**grip.phrasing, "quantity": {
        **grip.phrasing["quantity"], "duration": {"typical": (1.0, 30.0), "say": ["{q}"], "with": {}}}})
    plain = dataclasses.replace(arm, actions=tuple(bare if a is grip else a for a in arm.actions))
    drop = re.compile(r"\ba (period|duration|total) of |\ba full ")
    without = [normalise(s.text) for s in generate(plain, 300, seed=3)]
    assert without != said and [drop.sub("", t) for t in said] == without


def _release_phrasing(d):
    return next(a for a in d["actions"] if a["name"] == "release_grip")["phrasing"]


@pytest.mark.parametrize("edit, message", [
    (lambda ph: ph.update(say_own=ph.pop("say")), "phrasing.say_own"),  # say_own without say
    (lambda ph: ph.update(say_own=["let go at {speed}"]), "phrasing.say_own[0]"),  # a slot it lacks
])
def test_say_own_is_checked_with_its_field_path(tmp_path, edit, message):
    bad = _variant(tmp_path, "robotic_arm", lambda d: edit(_release_phrasing(d)))
    with pytest.raises(OntologyError, match=re.escape(message)):
        load_ontology(bad)
