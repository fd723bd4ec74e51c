"""Training data in Spanish, French and German (training/data.py with ``lang``, ``generate(...,
langs=...)``): the same canonical steps, said with each language's phrasing file, numbers, units
and place names, held to the grammar of a model that reads all four; English drawn as before."""

from __future__ import annotations

import re

import pytest

from rosgpt_local import load_ontology
from rosgpt_local.training.data import Generator, generate
from rosgpt_local.units import parse_quantity

ALL = ("en", "es", "fr", "de")
ROBOTS = ("ground_robot", "uav", "robotic_arm")


@pytest.mark.parametrize("lang", ALL[1:])
def test_a_quantity_said_in_a_language_means_what_the_model_is_taught_to_write(lang):
    onto = load_ontology("ground_robot").with_languages(ALL)
    gen = Generator(onto, 3, lang=lang)
    move = onto.action("move")
    english_units = {"meters", "meter", "seconds", "feet", "inches", "yards", "steps"}  # "metres" is French too
    said_units = set()
    for name in ("distance", "duration", "linear_speed"):
        p = move.param(name)
        for _ in range(60):
            said, target = gen.quantity(p, gen.actions[0].phrasing["quantity"][name]["typical"])
            assert parse_quantity(said, p.dimension, ALL) == pytest.approx(parse_quantity(target, p.dimension, ALL))
            said_units.add(said.split(" ", 1)[-1])
    assert not said_units & english_units, said_units  # its own words, or symbols every language writes


@pytest.mark.parametrize("lang", ALL[1:])
def test_a_place_is_said_by_its_name_in_the_language_and_written_canonical(lang):
    onto = load_ontology("ground_robot").with_languages(ALL)
    gen = Generator(onto, 5, lang=lang)
    goto = next(a for a in gen.actions if a.name == "go_to_goal")
    seen = 0
    for _ in range(40):
        text, step = gen.step_clause(goto)
        place = onto.world.resolve(step["place"])
        names = place.names_in((lang,))
        assert step["place"] in onto.world.place_names
        seen += any(re.search(rf"(?i)\b{re.escape(n)}\b", text) for n in names)
    assert seen >= 30  # the rest are idioms ("ve a casa") and bare home words


@pytest.mark.parametrize("robot", ROBOTS)
def test_a_dataset_in_four_languages_is_valid_and_in_the_shares_asked_for(robot):
    onto = load_ontology(robot)
    shares = {"es": 0.2, "fr": 0.2, "de": 0.2}
    got = generate(onto, 400, 2, phenomena=0.4, mix=3, langs=shares)  # validated against the grammar inside
    english = generate(onto, 400, 2, phenomena=0.4, mix=3)
    # a text in another language shares no whole sentence with the English data of the same seed
    assert len({s.text for s in got} & {s.text for s in english}) < 0.6 * len(got)
    joined = " ".join(s.text for s in got)
    for wrong in ("a el ", "à le ", "in das ", "zu die "):  # the languages' contractions were made
        assert not re.search(rf"(?<!\w){wrong}", joined), wrong
    if robot == "robotic_arm":  # and only where they are words: "orienta el efector" stays
        assert re.search(r"\borienta el\b", joined, re.IGNORECASE)
    many = onto.with_languages(ALL)
    for s in got[:50]:
        for st in s.steps:  # canonical values only: English place names, enum values
            for k, v in st.items():
                if k == "place":
                    assert v in many.world.place_names


@pytest.mark.parametrize(
    ("langs", "match"),
    [
        ({"es": 0.5, "fr": 0.5}, "leave some English"),
        ({"es": 0.0}, "> 0"),
        ({"it": 0.2}, "'it' is not one of de, es, fr"),
    ],
)
def test_language_shares_generate_cannot_draw_are_refused(langs, match):
    with pytest.raises(ValueError, match=match):
        generate(load_ontology("uav"), 10, langs=langs)


@pytest.mark.parametrize("lang", ALL[1:])
def test_number_and_unit_agree_and_places_mostly_carry_their_article(lang):
    """A quantity's unit word agrees with its number where the language has a singular and a
    plural of it ("1 metro", "5 Sekunden", never "5 Sekunde"), the reader's other cases are never
    written ("10 Metern"), and a place is said with its article 4 times in 5 ("la cocina", not
    "va dans cuisine", though people do drop it now and then)."""
    from rosgpt_local.units import language

    spec = language(lang)
    onto = load_ontology("ground_robot").with_languages(ALL)
    gen = Generator(onto, 11, lang=lang)
    move, rotate = onto.action("move"), onto.action("rotate")
    known = set(spec.units["time"]) | set(spec.units["length"])
    checked = 0
    for a, name in ((move, "duration"), (move, "distance"), (rotate, "duration")):
        act = next(x for x in gen.actions if x.name == a.name)
        for _ in range(150):
            said, _ = gen.quantity(a.param(name), act.phrasing["quantity"][name]["typical"])
            number, unit = said.split(" ", 1)
            assert unit not in spec.reader_only, said
            if re.fullmatch(r"\d+", number) and unit in known:
                end = spec.plural_ending
                if int(number) == 1:
                    assert not (unit.endswith(end) and unit[: -len(end)] in known), said
                else:
                    assert unit + end not in known or unit + end in spec.reader_only, said
                checked += 1
    assert checked > 50
    said = [
        gen._slot_place(
            next(x for x in gen.actions if x.name == "go_to_goal"), onto.action("go_to_goal").params[0], None, {}
        )
        for _ in range(400)
    ]
    bare = [w for w in said if any(other.endswith(" " + w) for p in onto.world.places for other in p.names_in((lang,)))]
    assert 0.05 < len(bare) / len(said) < 0.35, (len(bare), bare[:5])


@pytest.mark.parametrize("lang", ALL[1:])
def test_a_place_named_in_a_text_that_asks_nothing_is_any_place_of_the_world(lang):
    """ "fahr bitte nicht in die Küche" was the only negation: with the kitchen in several texts
    that ask nothing and in few plain go-to ones, a model learnt "Fahr in die Küche" -> []. A
    "{place}" of a 'nothing' text is now any place, with its article, and never left unfilled."""
    onto = load_ontology("ground_robot").with_languages(ALL)
    gen = Generator(onto, 4, lang=lang)
    templates = [t for t in gen.ph["nothing"] if "{place}" in t]
    assert len(templates) >= 3
    heads = [t.split("{place}")[0].lower() for t in templates]
    named: set[str] = set()
    for _ in range(3000):
        s = gen.sample()
        assert "{" not in s.text, s.text
        low = s.text.lower()
        if s.steps == () and any(h and h in low for h in heads):
            named |= {p.name for p in onto.world.places for n in p.names_in((lang,)) if n.lower() in low}
    assert len(named) >= 5, named


def test_a_recipe_in_other_languages_records_their_files():
    """Data drawn in French that no longer regenerates names the French file that changed."""
    from rosgpt_local.training.data import data_files

    files = data_files({"ontology": None, "languages": {"fr": 0.5}})
    assert {"ground_robot.yaml", "default_house.json", "ground_robot.fr.yaml", "fr.yaml"} == set(files)
    assert "ground_robot.fr.yaml" not in data_files({"ontology": None})
