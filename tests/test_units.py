import math

import pytest

from rosgpt_local.units import parse_quantity


@pytest.mark.parametrize("text,dim,expected", [
    ("2 meters", "length", 2.0), ("50 cm", "length", 0.5), ("3 feet", "length", 0.9144),
    ("two seconds", "time", 2.0), ("half a meter", "length", 0.5), ("1.5 minutes", "time", 90.0),
    ("20 km per hour", "speed", 20 / 3.6), ("20 km/h", "speed", 20 / 3.6), ("0.5 m/s", "speed", 0.5),
    ("a quarter turn", "angle", 90.0), ("3.14159 radians", "angle", 180.0 * 3.14159 / math.pi),
    ("10 degrees per second", "angular_speed", 10.0), ("ninety degrees", "angle", 90.0),
    ("10 newtons", "force", 10.0), ("10 N", "force", 10.0), ("2 kgf", "force", 2 * 9.80665),
    ("1.5 kilograms-force", "force", 1.5 * 9.80665), ("3 lbf", "force", 3 * 4.4482216152605),
    ("ten newtons", "force", 10.0),
])
def test_parse_quantity(text, dim, expected):
    assert parse_quantity(text, dim) == pytest.approx(expected)


def test_parse_quantity_rejects_wrong_dimension_and_names_the_text():
    with pytest.raises(ValueError, match="'2 seconds' is not a quantity of length"):
        parse_quantity("2 seconds", "length")


@pytest.mark.parametrize("text, want", [
    ("turn right by forty five degrees", "turn right by 45 degrees"),
    ("rotate forty-five degrees", "rotate 45 degrees"),
    ("one hundred and twenty cm", "120 cm"),
    ("two point four meters", "2.4 meters"),
    ("three hundred seventy-three degrees", "373 degrees"),
    ("move two meters", "move two meters"),                  # single words: the grammar reads them
    ("one and a half meters", "one and a half meters"),
])
def test_spoken_numbers_become_digits(text, want):
    from rosgpt_local.units import spoken_to_digits

    assert spoken_to_digits(text) == want


def test_grounding_sees_compound_number_words():
    from rosgpt_local.clauses import text_quantities

    assert text_quantities("Turn right by forty five degrees") == {("angle", 45.0)}


def test_a_force_is_stated_in_a_text_and_does_not_take_other_quantities():
    from rosgpt_local.clauses import text_quantities

    assert text_quantities("grip with 10 newtons for 2 seconds") == {("force", 10.0), ("time", 2.0)}
    assert ("force", 10.0) not in text_quantities("move 10 meters north")


@pytest.mark.parametrize("text,want", [
    ("move 1e3 meters", "move 1000 meters"),
    ("move 2.5e2 cm", "move 250 cm"),
    ("wait 1.5e-3 s", "wait 0.0015 s"),
    ("fly to (40.7, -74.0, 120)", "fly to (40.7, -74.0, 120)"),      # coordinates keep their sign
    ("position the tool at X:60, Y:-10, Z:25", "position the tool at X:60, Y:-10, Z:25"),
    ("go 3-4 meters", "go 3-4 meters"),
])
def test_numbers_in_exponent_form_are_written_out(text, want):
    from rosgpt_local.units import plain_numbers

    assert plain_numbers(text) == want


@pytest.mark.parametrize("text,msg", [
    ("fly forward 1e308 meters", "cannot be a command value"),
    ("move 1e-9 m", "cannot be a command value"),
    ("move -3 meters", "'-3 meters' is a negative amount"),
    ("move minus three meters", "'minus three meters' is a negative amount"),
    ("rotate -90 degrees", "'-90 degrees' is a negative amount"),
    ("stop at minus extra m, then move -3 meters", "'-3 meters' is a negative amount"),  # not only the first
])
def test_a_number_that_would_be_read_wrong_is_refused(text, msg):
    """Before, "1e3 meters" became 1 m, "1e308" 1.308 m and "-3 meters" forward 3 m, silently."""
    from rosgpt_local.errors import InputError
    from rosgpt_local.translator import check_text

    with pytest.raises(InputError, match=msg):
        check_text(text)
