"""Quantities as people write them ("2 feet", "ten seconds", "20 km per hour") -> SI numbers.

Why this exists: small models copy text well and compute badly. The decoding grammar lets the
model *copy* a number and a unit word from the sentence; this module, deterministic and tested,
does the arithmetic. Each *dimension* (length, angle, time, speed, angular_speed, force) has a base unit
(the one ROSGPT's wire format uses), the symbol that replies write it with, and a table of surface
forms with their factor to it.

Ontologies refer to dimensions by name, so a new robot's ontology needs no code change as long
as it uses these dimensions.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "DIMENSIONS",
    "NUMBER_WORDS",
    "LARGE_UNITS",
    "quantity_regex",
    "parse_quantity",
    "parse_number",
    "spoken_to_digits",
    "plain_numbers",
    "LANGUAGES",
    "Language",
    "language",
    "language_path",
]

# surface form -> factor to the dimension's base unit. Longest forms first in the regex so
# "meters per second" never stops at "meters".
DIMENSIONS: dict[str, dict] = {
    "length": {
        "base": "meter",
        "symbol": "m",
        "units": {
            "meters": 1.0,
            "meter": 1.0,
            "metres": 1.0,
            "metre": 1.0,
            "m": 1.0,
            "centimeters": 0.01,
            "centimeter": 0.01,
            "cm": 0.01,
            "millimeters": 0.001,
            "millimeter": 0.001,
            "mm": 0.001,
            "kilometers": 1000.0,
            "kilometer": 1000.0,
            "km": 1000.0,
            "feet": 0.3048,
            "foot": 0.3048,
            "ft": 0.3048,
            "inches": 0.0254,
            "inch": 0.0254,
            "in": 0.0254,
            "yards": 0.9144,
            "yard": 0.9144,
            "miles": 1609.344,  # a drone's "fly 1 mile at 40 mph"
            "mile": 1609.344,
            "steps": 0.5,
            "step": 0.5,  # documented convention: one robot step = 0.5 m
        },
    },
    "angle": {
        "base": "degree",
        "symbol": "deg",
        "units": {
            "degrees": 1.0,
            "degree": 1.0,
            "deg": 1.0,
            "radians": 180.0 / math.pi,
            "radian": 180.0 / math.pi,
            "rad": 180.0 / math.pi,
            "turns": 360.0,
            "turn": 360.0,
            "revolutions": 360.0,
            "revolution": 360.0,
            "circles": 360.0,
            "circle": 360.0,
            "rotations": 360.0,
            "rotation": 360.0,
        },
    },
    "time": {
        "base": "second",
        "symbol": "s",
        "units": {
            "seconds": 1.0,
            "second": 1.0,
            "secs": 1.0,
            "sec": 1.0,
            "s": 1.0,
            "minutes": 60.0,
            "minute": 60.0,
            "mins": 60.0,
            "min": 60.0,
            "milliseconds": 0.001,
            "ms": 0.001,
        },
    },
    "speed": {
        "base": "meter/second",
        "symbol": "m/s",
        "units": {
            "meters per second": 1.0,
            "meter per second": 1.0,
            "m/s": 1.0,
            "mps": 1.0,
            "centimeters per second": 0.01,
            "cm/s": 0.01,
            "kilometers per hour": 1 / 3.6,
            "km per hour": 1 / 3.6,
            "km/h": 1 / 3.6,
            "kmh": 1 / 3.6,
            "miles per hour": 0.44704,
            "mph": 0.44704,
            "feet per second": 0.3048,
            "ft/s": 0.3048,
        },
    },
    "angular_speed": {
        "base": "degree/second",
        "symbol": "deg/s",
        "units": {
            "degrees per second": 1.0,
            "degree per second": 1.0,
            "deg/s": 1.0,
            "radians per second": 180.0 / math.pi,
            "radian per second": 180.0 / math.pi,
            "rad/s": 180.0 / math.pi,
            "rpm": 6.0,
            "revolutions per minute": 6.0,
        },
    },
    # A gripper's force (ROSGPT's robotic arm: grip_object(force) in newtons). Only this new
    # dimension was added: a unit added to an existing one would change the ground robot's
    # generated training data, which the shipped adapter's recorded hash pins.
    "force": {
        "base": "newton",
        "symbol": "N",
        "units": {
            "newtons": 1.0,
            "newton": 1.0,
            "n": 1.0,
            "kilonewtons": 1000.0,
            "kilonewton": 1000.0,
            "kn": 1000.0,
            "kilograms-force": 9.80665,
            "kilogram-force": 9.80665,
            "kilograms of force": 9.80665,
            "kgf": 9.80665,
            "kilograms": 9.80665,  # "a force of 15 kilograms": ROSGPT's arm commands mean kilograms-force
            "kilogram": 9.80665,
            "kg": 9.80665,
            "pounds-force": 4.4482216152605,
            "pound-force": 4.4482216152605,
            "pounds of force": 4.4482216152605,
            "lbf": 4.4482216152605,
            "pounds": 4.4482216152605,  # "10 pounds of pressure": pounds-force, as with kilograms
            "pound": 4.4482216152605,
            "lbs": 4.4482216152605,
        },
    },
}

# Numbers as words that commands actually use; "a"/"an" mean one ("a meter", "an hour").
# Units too large for most ranges: the training-data generator offers them only to a parameter
# whose typical range reaches one of them (a drone's distance, not a robot's 12 m), so adding one
# leaves the data of every other parameter as it was.
LARGE_UNITS = frozenset({"miles", "mile"})

NUMBER_WORDS: dict[str, float] = {
    "zero": 0,
    "a": 1,
    "an": 1,
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "eleven": 11,
    "twelve": 12,
    "thirteen": 13,
    "fourteen": 14,
    "fifteen": 15,
    "sixteen": 16,
    "seventeen": 17,
    "eighteen": 18,
    "nineteen": 19,
    "twenty": 20,
    "thirty": 30,
    "forty": 40,
    "fifty": 50,
    "sixty": 60,
    "seventy": 70,
    "eighty": 80,
    "ninety": 90,
    "hundred": 100,
    "a hundred": 100,
    "half a": 0.5,
    "half": 0.5,
    "a half": 0.5,
    "a quarter": 0.25,
    "quarter": 0.25,
    "a quarter of a": 0.25,
    "one and a half": 1.5,
    "two and a half": 2.5,
}

# Digits: at most 4 before and 5 after the point; the converter clamps to the ontology range.
# "[.]" and unescaped spaces, not "\." and "\ ": the same regex, but one that every JSON-schema
# converter reads (llama-cpp-python's GBNF converter copies "\." into a grammar llama.cpp rejects).
_DIGITS = r"[0-9]{1,4}([.][0-9]{1,5})?"


def _literal(word: str) -> str:
    return re.escape(word).replace("\\ ", " ").replace("\\.", "[.]")


def _alternation(words) -> str:
    return "|".join(_literal(w) for w in sorted(words, key=len, reverse=True))


def quantity_regex(dimension: str, langs: tuple[str, ...] = ("en",)) -> str:
    """Regex (no anchors) for ``NUMBER UNIT`` of one dimension, e.g. ``2.5 feet``; with ``langs``,
    the number words and units of those languages too (``language``), a decimal comma where one
    writes it, and "and a half" after the unit where one says it ("tres metros y medio")."""
    return _regex(dimension, tuple(langs))


@functools.cache
def _regex(dimension: str, langs: tuple[str, ...]) -> str:
    if langs == ("en",):  # English alone: the shipped grammars' pattern, as it always was
        return rf"({_DIGITS}|{_alternation(NUMBER_WORDS)}) ?({_alternation(DIMENSIONS[dimension]['units'])})"
    ls = [language(x) for x in langs]
    # sorted, not sets: _alternation orders by length only, so a set's order (which the hash seed
    # picks, per process) reached the grammar's text, and the Index cache, keyed by that text, never
    # found a multilingual grammar again: each new process compiled it anew (~1.5-2 min here)
    numbers = sorted({w for x in ls for w in x.numbers})
    units = sorted({u for x in ls for u in x.units[dimension]})
    half = sorted({h for x in ls for h in x.and_a_half})
    digits = _DIGITS.replace("[.]", "[.,]") if any(x.decimal_comma for x in ls) else _DIGITS
    after = f"( (?:{_alternation(half)}))?" if half else ""  # group 4: "y medio"
    return rf"({digits}|{_alternation(numbers)}) ?({_alternation(units)}){after}"


def parse_number(text: str, langs: tuple[str, ...] = ("en",)) -> float:
    """``"2.5"`` -> 2.5, ``"two"`` -> 2.0, ``"half a"`` -> 0.5; with ``langs``, their words and
    decimal commas too (``"tres"``, ``"0,5"``). Raises ValueError otherwise."""
    t = text.strip().lower()
    for x in (language(n) for n in langs):
        if t in x.numbers:
            return float(x.numbers[t])
    if any(language(n).decimal_comma for n in langs):
        t = t.replace(",", ".")
    return float(t)  # ValueError names the text


def parse_quantity(text: str, dimension: str, langs: tuple[str, ...] = ("en",)) -> float:
    """Parse ``"NUMBER UNIT"`` into the dimension's base unit. Raises ValueError naming the text.

    >>> parse_quantity("tres metros y medio", "length", ("en", "es"))
    3.5
    """
    if dimension not in DIMENSIONS:
        raise ValueError(f"unknown dimension {dimension!r}; known: {sorted(DIMENSIONS)}")
    ls = [language(x) for x in langs]
    m = re.fullmatch(quantity_regex(dimension, langs), text.strip(), re.IGNORECASE)
    if not m:
        allowed = ", ".join(sorted({u for x in ls for u in x.units[dimension]}))
        raise ValueError(f"{text!r} is not a quantity of {dimension} (number then one of: {allowed})")
    said = m.group(3).lower()
    factor = next(f for x in ls for u, f in x.units[dimension].items() if u.lower() == said)
    half = 0.5 if m.re.groups >= 4 and m.group(4) else 0.0
    return (parse_number(m.group(1), langs) + half) * factor


@dataclass(frozen=True)
class Language:
    """How one language says quantities: its number words (lowercase -> value), its unit words per
    dimension as it writes them ("Meter": matched without regard to case) -> factor to the base
    unit, whether it writes a decimal comma, and the
    words that add a half after the unit. English is built in (``NUMBER_WORDS``, ``DIMENSIONS``);
    the others are data, ``languages/<name>.yaml``, so a new language needs no code."""

    name: str
    numbers: dict[str, float]
    units: dict[str, dict[str, float]]
    decimal_comma: bool = False
    and_a_half: tuple[str, ...] = ()
    plural_ending: str | None = None
    """How a plural unit word ends ("s": "metros", "n": "Sekunden"), for the generator's
    agreement: a word is singular where the word with this ending is a unit word too, plural
    where the word without it is; any other ("Meter", "Grad", "pas") is both. None: no check."""
    contractions: tuple[tuple[str, str], ...] = ()
    """Words the generator writes together once a place's article meets a preposition: ("a el ",
    "al "), ("à le ", "au "), ("in das ", "ins ")."""
    reader_only: frozenset[str] = frozenset()
    """Unit words the reader understands but the generator does not write, the cases a number
    does not take: German "Metern" ("in 5 Metern Entfernung"), "Meters"."""
    unit_words: tuple[tuple[str, str], ...] = ()
    """Each unit word as this language writes it and the English unit it means, in the file's
    order: ("metros", "meters"), ("grados", "degrees"); for saying a unit symbol in words."""

    def said(self, value: float) -> list[str]:
        """The words this language says ``value`` with ("tres", "zweieinhalb"); [] for none."""
        return [w for w, v in self.numbers.items() if v == value]


_LANG_DIR = Path(__file__).resolve().parent / "languages"
LANGUAGES: tuple[str, ...] = ("en", *sorted(p.stem for p in _LANG_DIR.glob("*.yaml")))


def language_path(name: str) -> Path:
    """Where language ``name``'s file is (``languages/<name>.yaml``; English has none)."""
    return _LANG_DIR / f"{name}.yaml"


@functools.cache
def language(name: str) -> Language:
    """The language ``name`` ("en", "es", ...: ``LANGUAGES``); ValueError for one without a file,
    or a file that maps a unit to no English unit of its dimension (its factor comes from there)."""
    if name == "en":
        return Language("en", dict(NUMBER_WORDS), {d: dict(v["units"]) for d, v in DIMENSIONS.items()})
    path = language_path(name)
    if not path.is_file():
        raise ValueError(f"no language {name!r}; known: {', '.join(LANGUAGES)} (rosgpt_local/languages/)")
    import yaml

    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(raw, dict) or not isinstance(raw.get("units", {}), dict):
        raise ValueError(f"{path.name}: a language file is a mapping with numbers, units (docs/ontology.md)")
    units: dict[str, dict[str, float]] = {}
    unit_words: list[tuple[str, str]] = []
    for dim, forms in raw.get("units", {}).items():
        if dim not in DIMENSIONS:
            raise ValueError(f"{path.name}: unknown dimension {dim!r}; known: {sorted(DIMENSIONS)}")
        for said, en in forms.items():
            if en not in DIMENSIONS[dim]["units"]:
                known = sorted(DIMENSIONS[dim]["units"])
                raise ValueError(f"{path.name}: {said!r} means {en!r}, not a unit of {dim} ({known})")
            units.setdefault(dim, {})[str(said)] = DIMENSIONS[dim]["units"][en]
            unit_words.append((str(said), en))
    numbers = {str(w).lower(): float(v) for w, v in {**raw.get("numbers", {}), **raw.get("fractions", {})}.items()}
    return Language(
        name,
        numbers,
        {d: units.get(d, {}) for d in DIMENSIONS},
        bool(raw.get("decimal_comma")),
        tuple(raw.get("and_a_half") or ()),
        raw.get("plural_ending"),
        tuple((str(a), str(b)) for a, b in (raw.get("contractions") or {}).items()),
        frozenset(_reader_only(path.name, raw, unit_words)),
        tuple(unit_words),
    )


def _reader_only(file: str, raw: dict, unit_words: list[tuple[str, str]]) -> list[str]:
    """A language file's ``reader_only`` words, each one of its unit words (ValueError if not)."""
    words = [str(w) for w in raw.get("reader_only") or ()]
    known = {said for said, _ in unit_words}
    for w in words:
        if w not in known:
            raise ValueError(f"{file}: reader_only {w!r} is none of its unit words")
    return words


_SMALL = {
    w: int(v)
    for w, v in NUMBER_WORDS.items()
    if " " not in w and v == int(v) and 0 <= v < 100 and w not in ("a", "an", "hundred")
}
_RUN = re.compile(
    r"\b(?:%s)(?:(?:[\s-]+|\s+and\s+)(?:%s|hundred|thousand|point))*\b(?:\s+point(?:\s+(?:%s))+)?"  # noqa: UP031 - braces in a regex
    % ("|".join(_SMALL), "|".join(_SMALL), "|".join(w for w, v in _SMALL.items() if v < 10)),
    re.IGNORECASE,
)


def _run_value(run: str) -> float | None:
    words = [w for w in re.split(r"[\s-]+", run.lower()) if w and w != "and"]
    if "point" in words:
        i = words.index("point")
        whole, frac = words[:i], words[i + 1 :]
        if not frac or any(_SMALL.get(w, 10) > 9 for w in frac):
            return None
        head = _run_value(" ".join(whole)) if whole else 0
        return None if head is None else float(f"{int(head)}.{''.join(str(_SMALL[w]) for w in frac)}")
    total, cur = 0, 0
    for w in words:
        if w == "hundred":
            cur = (cur or 1) * 100
        elif w == "thousand":
            total, cur = total + (cur or 1) * 1000, 0
        elif w in _SMALL:
            cur += _SMALL[w]
        else:
            return None
    return float(total + cur)


def spoken_to_digits(text: str) -> str:
    """Compound number words as digits: "forty-five degrees" -> "45 degrees", "one hundred and
    twenty" -> "120", "two point four" -> "2.4". Single words ("two") are left as they are: the
    grammar's NUMBER_WORDS read them already."""

    def sub(m):
        run = m.group(0)
        if not re.search(r"[\s-]", run.strip()):
            return run
        v = _run_value(run)
        return run if v is None else (str(int(v)) if v == int(v) else str(v))

    return _RUN.sub(sub, text)


_EXPONENT = re.compile(r"(?<![\w.])([0-9]+(?:[.][0-9]+)?)[eE]([+-]?[0-9]{1,4})(?![\w.])")
_ALL_UNITS = sorted({u for d in DIMENSIONS.values() for u in d["units"]}, key=len, reverse=True)
# A minus sign (or the word) right before a number with a unit: "-3 meters", "minus three meters",
# "minus one hundred and twenty meters" (a run of number words, as spoken_to_digits reads it).
_NEGATIVE = re.compile(
    rf"(?:(?<![\w.)])-\s?|\bminus\s+|\bnegative\s+)([0-9]+(?:[.][0-9]+)?|{_RUN.pattern}|[a-z]+(?:[ -][a-z]+)?)\s?"
    rf"(?<![a-z])({'|'.join(map(re.escape, _ALL_UNITS))})\b",
    re.IGNORECASE,
)


# A number with a unit whose whole part has more digits than the grammar's (``_DIGITS``): the
# model could copy only its first four ("12345678901234567890 meters" became 1234.5679 m, then
# clamped with a warning quoting that). More than five decimals are only rounded: 3.14159265 rad.
_TOO_BIG = re.compile(
    rf"(?<![\w.])([0-9]{{5,}}(?:[.][0-9]+)?)\s?(?<![a-z])(?:{'|'.join(map(re.escape, _ALL_UNITS))})\b",
    re.IGNORECASE,
)


def plain_numbers(text: str) -> str:
    """``text`` with numbers in exponent form written out ("1e3 meters" -> "1000 meters",
    "1.5e-3" -> "0.0015"), which the grammar's digits can copy; InputError for a number that
    cannot be a command's value, so that nothing is read wrong in silence: an exponent too large
    or too small for the grammar (at most 4 digits before the point and 5 after: "1e308"), a
    whole number of more than 4 digits with a unit ("12345 meters": the grammar cannot copy it), and a
    negative amount ("-3 meters", "minus three meters": the direction says which way).

        >>> plain_numbers("move 2.5e2 cm, then 1e3 meters")
        'move 250 cm, then 1000 meters'
    """
    from decimal import Decimal

    from .errors import InputError

    for neg in _NEGATIVE.finditer(text):  # every one: "minus x meters" must not hide a later "-3 m"
        said = neg.group(1)
        if not (said[0].isdigit() or spoken_to_digits(said) != said or said.lower() in NUMBER_WORDS):
            continue
        raise InputError(
            f"{neg.group(0).strip()!r} is a negative amount; say the direction instead "
            '("move backward 3 meters", "turn right 90 degrees")'
        )

    for big in _TOO_BIG.finditer(text):  # the grammar's 4 digits would read 12345678901234567890 m as 1234.5678 m
        raise InputError(
            f"the number {big.group(1)!r} cannot be a command value: at most 4 digits before the point and 5 after"
        )

    def plain(m: re.Match) -> str:
        v = Decimal(m.group(1)).scaleb(int(m.group(2)))
        s = format(v.normalize(), "f") if abs(v.adjusted()) < 12 else ""
        if not re.fullmatch(_DIGITS, s):
            raise InputError(
                f"the number {m.group(0)!r} cannot be a command value: at most 4 digits before the point and 5 after"
            )
        return s

    return _EXPONENT.sub(plain, text)
