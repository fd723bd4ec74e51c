"""The dev sets as a speech recogniser would write them, scored beside the clean ones.

    python benchmarks/speech_style.py [--every 1] [--threads 2]

A voice interface gets text without capitals or punctuation, with numbers and units as words
("move forward 2.5 m at 0.5 m/s." -> "move forward two point five meters at zero point five meters
per second"). ``speech_style`` makes that copy of a row by code, so no evaluation text is stored in
another form. Every dev row of the three robots runs clean and speech-style on the robot's default
model and engine, interleaved (row i of each robot, clean then speech, then row i + 1), and is scored
as the dev sets are (``metrics.py``). Writes results/speech_style.json.

    >>> speech_style("Rotate 45° at 0.5 rad/s, then go 1 m.")
    'rotate forty five degrees at zero point five radians per second then go one meter'
    >>> speech_style("Climb to 1,500 ft and fly to (47.4, -8.25).")
    'climb to one thousand five hundred feet and fly to forty seven point four comma minus eight point two five'
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

OUT = HERE / "results" / "speech_style.json"
ROBOTS = ("ground_robot", "uav", "robotic_arm")

# Unit symbols after a number, as said (singular, plural). Compound ones first.
UNITS = {
    "km/h": ("kilometer per hour", "kilometers per hour"), "kph": ("kilometer per hour", "kilometers per hour"),
    "m/s": ("meter per second", "meters per second"), "cm/s": ("centimeter per second", "centimeters per second"),
    "mm/s": ("millimeter per second", "millimeters per second"), "ft/s": ("foot per second", "feet per second"),
    "°/s": ("degree per second", "degrees per second"), "deg/s": ("degree per second", "degrees per second"),
    "rad/s": ("radian per second", "radians per second"), "mph": ("mile per hour", "miles per hour"),
    "km": ("kilometer", "kilometers"), "cm": ("centimeter", "centimeters"), "mm": ("millimeter", "millimeters"),
    "m": ("meter", "meters"), "ft": ("foot", "feet"), "mi": ("mile", "miles"), "sec": ("second", "seconds"),
    "secs": ("second", "seconds"), "s": ("second", "seconds"), "min": ("minute", "minutes"),
    "mins": ("minute", "minutes"), "h": ("hour", "hours"), "hr": ("hour", "hours"), "°": ("degree", "degrees"),
    "deg": ("degree", "degrees"), "rad": ("radian", "radians"), "N": ("newton", "newtons"),
    "kg": ("kilogram", "kilograms"), "lb": ("pound", "pounds"), "lbs": ("pound", "pounds"),
    "kgf": ("kilogram of force", "kilograms of force"), "lbf": ("pound of force", "pounds of force"),
}
_ONES = "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen " \
        "sixteen seventeen eighteen nineteen".split()
_TENS = "_ _ twenty thirty forty fifty sixty seventy eighty ninety".split()
_NUMBER = r"-?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?|-?\.\d+"
_UNIT = "|".join(re.escape(u) for u in sorted(UNITS, key=len, reverse=True))
_QUANTITY = re.compile(rf"(?<![\w.])({_NUMBER})(?:\s?({_UNIT})(?![\w/]))?")


def _int_words(n: int) -> str:
    if n < 20:
        return _ONES[n]
    if n < 100:
        return _TENS[n // 10] + ("" if n % 10 == 0 else " " + _ONES[n % 10])
    for size, word in ((10**9, "billion"), (10**6, "million"), (1000, "thousand"), (100, "hundred")):
        if n >= size:
            rest = n % size
            return f"{_int_words(n // size)} {word}" + ("" if rest == 0 else " " + _int_words(rest))
    raise AssertionError(n)


def number_words(number: str) -> str:
    """'2.5' -> 'two point five', '-0.25' -> 'minus zero point two five', '1,500' -> 'one
    thousand five hundred', '.5' -> 'point five' (each decimal digit said alone)."""
    sign, number = ("minus ", number[1:]) if number.startswith("-") else ("", number)
    whole, _, frac = number.replace(",", "").partition(".")
    said = _int_words(int(whole)) if whole else ""
    if frac:
        said = (said + " point " if said else "point ") + " ".join(_ONES[int(d)] for d in frac)
    return sign + said


def speech_style(text: str) -> str:
    """``text`` as a speech recogniser writes it: numbers and unit symbols as words, lowercase,
    no punctuation (a comma between two numbers is said "comma", "=" is "equals")."""

    def quantity(m: re.Match) -> str:
        said = number_words(m.group(1))
        if m.group(2):
            one, many = UNITS[m.group(2)]
            said += " " + (one if float(m.group(1).replace(",", "")) == 1 else many)
        return f" {said} "

    t = re.sub(r"(?<=\d),\s+(?=-?\.?\d)", " \x00 ", text)  # "47.4, 8.2": said; "1,500": a number
    t = _QUANTITY.sub(quantity, t.replace("=", " equals "))
    t = re.sub(r"[^\w\s'\x00]|(?<!\w)'|'(?!\w)", " ", t.lower()).replace("\x00", "comma")
    return " ".join(t.replace("_", " ").split())


# In another language, a number as its digits with a decimal comma or point, and a unit symbol.
_LANG_QUANTITY = re.compile(rf"(?<![\w.,])(\d+(?:[.,]\d+)?)(?:\s?({_UNIT})(?![\w/]))?")


def speech_style_in(text: str, lang: str) -> str:
    """``text``, in language ``lang`` ("es", ...: a ``units.LANGUAGES`` file), as a speech
    recogniser writes it: lowercase, no punctuation, whole numbers up to 100 as that language's
    words and unit symbols as its unit words, from its language file ("gira 90° a 1 m/s" ->
    "gira noventa grados a un metro por segundo"); other numbers stay digits with the language's
    decimal mark ("2,5"), as recognisers write them. English is ``speech_style``.

        >>> speech_style_in("¡Avanza 2 m y gira 90°!", "es")
        'avanza dos metros y gira noventa grados'
        >>> speech_style_in("Fahr 0,5 m vorwärts, dann 1 m zurück.", "de")
        'fahr 0,5 meter vorwärts dann ein meter zurück'
    """
    if lang == "en":
        return speech_style(text)
    from rosgpt_local.units import language

    spec = language(lang)
    words = {}  # each whole number its shortest word: "un", not "uno", before a unit
    for w, v in spec.numbers.items():
        if v == int(v) and 0 <= v <= 100 and (v not in words or len(w) < len(words[v])):
            words[v] = w
    mark = "\x01" if spec.decimal_comma else "."  # a decimal comma survives the punctuation

    def unit_word(symbol: str, value: float) -> str:
        one, many = UNITS[symbol]
        for english in (one, many) if value == 1 else (many, one):
            for said, en in spec.unit_words:
                if en == english:
                    return said
        return one if value == 1 else many  # a unit the language file has no word for: English

    def quantity(m: re.Match) -> str:
        value = float(m.group(1).replace(",", "."))
        said = words.get(value) if value == int(value) else None
        said = said or m.group(1).replace(",", ".").replace(".", mark)
        return f" {said} {unit_word(m.group(2), value)} " if m.group(2) else f" {said} "

    t = _LANG_QUANTITY.sub(quantity, text.replace("=", " = "))
    t = re.sub(r"[^\w\s'\x01.-]|(?<!\w)['-]|['-](?!\w)|\.(?!\d)", " ", t.lower()).replace("\x01", ",")
    return " ".join(t.replace("_", " ").split())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="score every k-th dev row (default all)")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args(argv)
    import torch

    torch.set_num_threads(a.threads)
    from devset import load_dev
    from metrics import summarise
    from robot_devsets import load_robot_dev
    from run_benchmarks import Executability, machine, run_config

    from rosgpt_local import Translator

    rows = {"ground_robot": load_dev(), **{r: load_robot_dev(r) for r in ROBOTS[1:]}}
    trs = {r: Translator(r, threads=a.threads) for r in ROBOTS}
    for tr in trs.values():
        tr.translate("stop")  # the prompt prefix cache, off the clock
    execs = {r: Executability(tr.ontology.world, tr.ontology) for r, tr in trs.items()}
    recs: dict = {r: {"clean": [], "speech": []} for r in ROBOTS}
    res: dict = {"machine": machine(), "every": a.every, "models": {r: tr.backend.spec.name for r, tr in trs.items()},
                 "engine": {r: getattr(tr.backend, "engine", "loop") for r, tr in trs.items()}}
    t0 = time.perf_counter()
    n = max(len(v) for v in rows.values())
    for i in range(0, n, a.every):
        for r, tr in trs.items():
            if i < len(rows[r]):
                row = rows[r][i]
                for style, text in (("clean", row["text"]), ("speech", speech_style(row["text"]))):
                    rec = run_config(tr, "constrained", dict(row, text=text), tr.ontology.world, execs[r])
                    rec["tags"] = row.get("tags", [])
                    recs[r][style].append(rec)
    res["robots"] = {r: {s: {"summary": summarise(v), "records": v} for s, v in by.items()} for r, by in recs.items()}
    res["seconds"] = round(time.perf_counter() - t0, 1)
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    for r, by in res["robots"].items():
        c, s = by["clean"]["summary"], by["speech"]["summary"]
        print(f"{r:12s} clean exact {c['exact_accuracy']:.3f}  speech-style exact {s['exact_accuracy']:.3f}  "
              f"(valid {s['schema_valid_rate']:.3f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
