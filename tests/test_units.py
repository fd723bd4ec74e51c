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
    ("move minus one hundred and twenty meters", "'minus one hundred and twenty meters' is a negative amount"),
    # the grammar copies 4 digits: 12345678901234567890 m was read as 1234.5679 m, then clamped
    ("move forward 12345678901234567890 meters", "'12345678901234567890' cannot be a command value"),
    ("wait 86400 seconds", "'86400' cannot be a command value"),
    ("stop at minus extra m, then move -3 meters", "'-3 meters' is a negative amount"),  # not only the first
])
def test_a_number_that_would_be_read_wrong_is_refused(text, msg):
    """Before, "1e3 meters" became 1 m, "1e308" 1.308 m and "-3 meters" forward 3 m, silently."""
    from rosgpt_local.errors import InputError
    from rosgpt_local.translator import check_text

    with pytest.raises(InputError, match=msg):
        check_text(text)


# -- property tests over number formats (issue 31 item 4): every way of writing a value the
# grammar can carry reads as that value; every negative amount is refused, never read as positive
from decimal import Decimal  # noqa: E402

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

# values the grammar's digits can carry: at most 4 digits before the point and 5 after
_values = st.decimals(min_value=Decimal("0.001"), max_value=Decimal("9999.9"), places=3, allow_nan=False)
_UNITS = [("meters", "length", 1.0), ("cm", "length", 0.01), ("degrees", "angle", 1.0), ("seconds", "time", 1.0)]


def _scientific(v: Decimal) -> str:
    """``v`` as a person may type it in exponent form: "2.5e2", "1E3", "1.5e-3"."""
    digits = format(v.normalize(), "e")  # "2.5e+2"
    mantissa, exp = digits.split("e")
    return f"{mantissa}e{int(exp)}"


_ONES = "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen " \
        "seventeen eighteen nineteen".split()
_TENS = "_ _ twenty thirty forty fifty sixty seventy eighty ninety".split()


def _words(n: int) -> str:
    """0..999 in English words ("one hundred and twenty-three"), written independently of units.py."""
    if n < 20:
        return _ONES[n]
    if n < 100:
        return _TENS[n // 10] + ("" if n % 10 == 0 else "-" + _ONES[n % 10])
    rest = n % 100
    return _ONES[n // 100] + " hundred" + ("" if rest == 0 else " and " + _words(rest))


@settings(max_examples=150, deadline=None)
@given(v=_values, unit=st.sampled_from(_UNITS), form=st.sampled_from(["plain", "scientific", "upper"]))
def test_any_written_form_of_a_value_reads_as_that_value(v, unit, form):
    from rosgpt_local.units import plain_numbers

    word, dim, factor = unit
    said = {"plain": format(v.normalize(), "f"), "scientific": _scientific(v),
            "upper": _scientific(v).upper()}[form]
    text = plain_numbers(f"{said} {word}")
    assert parse_quantity(text, dim) == pytest.approx(float(v) * factor, rel=1e-9), (said, text)


@settings(max_examples=100, deadline=None)
@given(n=st.integers(21, 999), unit=st.sampled_from(_UNITS))
def test_spoken_compound_numbers_read_as_their_value(n, unit):
    from rosgpt_local.units import spoken_to_digits

    word, dim, factor = unit
    text = spoken_to_digits(f"{_words(n)} {word}")
    if n % 10 == 0 and n < 100:  # "forty" is one word: the grammar's number words read it as it is
        assert text == f"{_words(n)} {word}"
    else:
        assert parse_quantity(text, dim) == pytest.approx(n * factor), text


@settings(max_examples=100, deadline=None)
@given(v=_values, unit=st.sampled_from(_UNITS), form=st.sampled_from(["-{} ", "- {} ", "minus {} ", "negative {} "]),
       spoken=st.booleans())
def test_every_negative_amount_is_refused_not_read_as_positive(v, unit, form, spoken):
    from rosgpt_local.errors import InputError
    from rosgpt_local.translator import check_text

    number = _words(int(v) % 1000) if spoken and "-" not in form else format(v.normalize(), "f")
    text = "move forward " + form.format(number) + unit[0]
    with pytest.raises(InputError, match="is a negative amount"):
        check_text(text)


@pytest.mark.parametrize("text", ["fly to (40.7128, -74.0060, 100)", "go to room 12345", "move 9999 meters",
                                  "turn 3.14159265 radians", "position the tool at X:60, Y:-10, Z:25"])
def test_numbers_the_grammar_can_carry_or_that_have_no_unit_pass(text):
    from rosgpt_local.translator import check_text

    assert check_text(text) == text
