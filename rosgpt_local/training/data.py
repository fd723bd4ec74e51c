"""Training data generated from an ontology and its world: (text, decode-format steps) pairs.

Nothing here is hand-written per robot. The actions, parameters, ranges and words come from the
ontology; the places and aliases from the world file; the units and number words from
``units.py``; how people say things from the ontology's ``phrasing`` sections. A new robot's
ontology brings its own phrasing and this code does not change.

    >>> from rosgpt_local import load_ontology
    >>> from rosgpt_local.training.data import generate
    >>> s = generate(load_ontology(), 3, seed=7)
    >>> s[0].text, s[0].steps                               # doctest: +SKIP
    ('Turn right by 45 degrees, then head to the office',
     ({'action': 'rotate', 'direction': 'clockwise', 'angle': '45 degrees', ...}, ...))

What the model learns to write (the targets):
- quantities as "DIGITS UNIT", the unit as the text wrote it and the number in digits
  ("forty-five degrees" -> "45 degrees", "half a meter" -> "0.5 meter"); ``convert.py`` does the
  unit arithmetic, as before;
- booleans and places as their canonical word: the first of the grammar's words for the value
  ("left" -> "counterclockwise"), the place's own name ("home" -> "docking station"); one target
  per meaning is easier to learn than copying, and the grammar still holds it to the ontology;
- ``null`` for anything unsaid (the ontology's defaults apply in ``convert.py``); ``[]`` when
  nothing asked for is an action; parts outside the ontology leave no step.

Every sample is validated against the compiled decode schema and converted to the wire format
before it is kept; the same seed gives the same samples.
"""

from __future__ import annotations

import dataclasses
import math
import random
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..compiler import compile_ontology
from ..convert import to_wire
from ..errors import OntologyError
from ..ontology import OUTSIDE_SLOT, SLOT, Action, Ontology, Param
from ..units import DIMENSIONS, LARGE_UNITS, Language, language

__all__ = [
    "ONES",
    "Sample",
    "Generator",
    "from_recipe",
    "generate",
    "int_words",
    "normalise",
    "number_words",
    "format_number",
]


@dataclass(frozen=True)
class Sample:
    text: str
    steps: tuple[dict, ...]  # decode format, keys in ontology order


def normalise(text: str) -> str:
    """Case, punctuation and whitespace folded: when two generated texts are the same one (the
    leakage check folds number words too: ``heldout.leak_key``)."""
    return " ".join(re.sub(r"[^\w\s]", " ", text.lower()).split())


# -- numbers ---------------------------------------------------------------------------------
ONES = (
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
    "fifteen sixteen seventeen eighteen nineteen"
).split()
_TENS = "_ _ twenty thirty forty fifty sixty seventy eighty ninety".split()


def int_words(n: int, rnd: random.Random) -> str:
    """``n`` (0 <= n < 10**6) in English words, choosing between the usual variants ("forty-five" /
    "forty five", "a hundred" / "one hundred and ...") with ``rnd``."""
    if n < 20:
        return ONES[n]
    if n < 100:
        t, o = divmod(n, 10)
        return _TENS[t] + (rnd.choice(["-", " "]) + ONES[o] if o else "")
    if n < 1000:
        h, r = divmod(n, 100)
        head = rnd.choice(["a hundred", "one hundred"]) if h == 1 else f"{ONES[h]} hundred"
        return head + (rnd.choice([" and ", " "]) + int_words(r, rnd) if r else "")
    th, r = divmod(n, 1000)
    return f"{int_words(th, rnd)} thousand" + (" " + int_words(r, rnd) if r else "")


def number_words(value: float, rnd: random.Random) -> tuple[str, bool] | None:
    """One way to say ``value`` in words, and whether the unit after it is singular;
    None when it has no usual spoken form (2.37)."""
    if value == int(value) and 0 < value < 10000:
        n = int(value)
        if n == 1:
            return rnd.choice(["one", "a"]), True
        return int_words(n, rnd), False
    whole, frac = int(value), round(value - int(value), 4)
    if frac == 0.5:
        if whole == 0:
            return rnd.choice(["half a", "a half"]), True
        return f"{int_words(whole, rnd)} and a half", False
    if frac == 0.25 and whole == 0:
        return "a quarter", True
    if value < 100 and round(value * 10) == value * 10:  # "two point four"
        return f"{int_words(whole, rnd)} point {ONES[int(round(frac * 10))]}", False
    return None


def format_number(value: float) -> str:
    """Digits as the grammar takes them: no exponent, no trailing zeros ("2.5", "120")."""
    s = f"{value:.5f}".rstrip("0").rstrip(".")
    return s


def _nice(lo: float, hi: float, rnd: random.Random) -> float:
    """A number a person would say between ``lo`` and ``hi``: round when large, a decimal or a
    quarter when small (2 meters, 150 cm, 45 degrees, 1500 ms, 0.3 m/s)."""
    v = math.exp(rnd.uniform(math.log(lo), math.log(hi)))
    if v >= 20:
        step = (
            rnd.choice([100, 500, 1000])
            if v >= 1000
            else rnd.choice([10, 25, 50, 100])
            if v >= 100
            else rnd.choice([5, 5, 10, 1])
        )
        return float(max(step, round(v / step) * step))
    if v >= 2:
        return float(round(v)) if rnd.random() < 0.75 else round(v * 2) / 2 if rnd.random() < 0.5 else round(v, 1)
    return rnd.choice([round(v, 1), round(v, 1), round(v * 4) / 4, round(v, 2)]) or 0.5


def _is_plural(form: str) -> bool:
    w = form.split()[0]
    return w.endswith("s") and len(w) > 3 or w == "feet"


def _is_abbrev(form: str) -> bool:
    return "/" in form or len(form.split()[0]) <= 3 and " " not in form


# -- the generator ------------------------------------------------------------------------------
class Generator:
    """Draws samples for one ontology; ``Generator(onto, seed).sample()`` is one (text, steps).
    ``slot_forms=False`` says no quantity's ``slot`` forms: the data of a recipe from before they
    existed (``from_recipe``)."""

    def __init__(self, onto: Ontology, seed: int = 0, slot_forms: bool = True, lang: str = "en"):
        self.onto, self.rnd, self.slot_forms, self.lang = onto, random.Random(seed), slot_forms, lang
        # a stream of its own for the slot forms (QuantityPhrasing.slot): adding forms to an
        # ontology changes those words, not the generator's other draws
        self._slot_rnd = random.Random(f"slot forms {seed}")
        self.compiled = compile_ontology(onto)
        self.ph = onto.phrasing
        self.world = onto.world
        self.actions = [a for a in onto.actions if a.phrasing]
        self.speech: Language | None = None  # another language's words (units.language), or English
        if lang != "en":
            self._in_language(lang)
        # an idiom's ``then`` words for the step after it ("turn around and go the other way")
        self._then: dict = {}
        self._said_then: dict = {}
        if not self.actions:
            raise OntologyError(
                f"{onto.source}: no action has a phrasing section; the generator needs at least one (docs/ontology.md)"
            )
        for a in self.actions:
            if "verbs" not in a.phrasing and "say" not in a.phrasing and "idioms" not in a.phrasing:
                raise OntologyError(f"{onto.source}: action {a.name}: phrasing needs verbs, say or idioms")
            missing = [n for n in a.one_of if n not in a.phrasing.get("quantity", {})] if "verbs" in a.phrasing else []
            if missing:
                raise OntologyError(f"{onto.source}: action {a.name}: phrasing.quantity lacks {missing} (one_of)")

    def _in_language(self, lang: str) -> None:
        """Say this ontology in ``lang``: its phrasing file (ontology/languages.py) instead of the
        English phrasing, and that language's numbers, units and place names (units.language,
        the world's ``names``). The steps, and so the model's targets, are the same canonical
        ones; English samples never come here, so their draws are as they always were."""
        from ..ontology.languages import language_phrasing

        said = language_phrasing(self.onto, lang)
        self.speech, self.ph = language(lang), said["phrasing"]
        self.actions = [
            dataclasses.replace(a, phrasing=said["actions"][a.name]) for a in self.actions if a.name in said["actions"]
        ]

    def _place_words(self) -> list[str]:
        """The place words a text in this language says: the world's names in it (with their
        articles, "la cocina"), English ones for a place it names none of."""
        if self.lang == "en":
            return self.world.all_place_words(("en",))  # English words, whatever the model reads
        out: list[str] = []
        for pl in self.world.places:
            names = pl.names_in((self.lang,)) or [pl.name, *pl.aliases]
            # A name another one ends with is that one without its article ("cocina" of "la
            # cocina"): people mostly say the article ("ve a la cocina", "fahr zur Küche"), as
            # English data says "the kitchen" 3 times in 4; drawn as often as the full names, the
            # bare form made half the language data "va dans cuisine", "zu Küche".
            for name in names:
                out += [name] if _is_bare(name, names) else [name] * 4
        return out

    # ---- values ----
    def quantity(self, p: Param, typical: tuple[float, float], modifier: bool = False) -> tuple[str, str]:
        """(as said in the text, as the model writes it) for one quantity parameter;
        ``modifier``: said before a noun, unit singular, maybe hyphenated ("a 90-degree turn")."""
        if self.speech is not None:
            return self._quantity_in(self.speech, p, typical)
        rnd = self.rnd
        units = DIMENSIONS[p.dimension]["units"]
        own = p.unit_factor  # base units per wire unit: the typical range is in the wire unit
        lo, hi = typical[0] * own, typical[1] * own
        groups: dict[float, list[str]] = {}
        for form, f in units.items():
            if form in LARGE_UNITS and hi < f:
                continue  # nobody says a few metres in miles
            groups.setdefault(f, []).append(form)
        factors = list(groups)
        first = own if p.unit else factors[0]
        f, v, digits = self._draw(p, (lo, hi), own, factors, first, modifier)
        words = number_words(v, rnd) if rnd.random() < 0.3 and v < 1000 else None
        forms = groups[f]
        if words:
            said, singular = words
            forms = [u for u in forms if not _is_abbrev(u)] or forms
        else:
            said, singular = digits, v == 1
        if modifier:
            said = digits if rnd.random() < 0.8 else said
            singular = True
        fitting = [u for u in forms if _is_abbrev(u) or _is_plural(u) != singular] or forms
        unit = rnd.choice(fitting if rnd.random() < 0.92 else forms)  # people say "10 meter" too
        if modifier:
            return f"{said}{rnd.choice(['-', ' '])}{unit}", f"{digits} {unit}"
        return f"{said} {unit}", f"{digits} {unit}"

    def _draw(
        self,
        p: Param,
        lo_hi: tuple[float, float],
        own: float,
        factors: list[float],
        first: float,
        modifier: bool = False,
    ) -> tuple[float, float, str]:
        """A value to say and its unit (by its factor): in the parameter's range, in round numbers or
        halves and quarters in other units than the first ("3 feet", "half a turn"), and with no more
        digits than the grammar copies; (factor, value in that unit, its digits)."""
        rnd, (lo, hi) = self.rnd, lo_hi
        for _ in range(50):
            f = first if modifier or rnd.random() < 0.45 else rnd.choice(factors)
            v = _nice(lo / f, hi / f, rnd)
            wire, digits = v * f / own, format_number(v)
            ok_range = (p.minimum is None or wire >= p.minimum) and (p.maximum is None or wire <= p.maximum)
            said_ok = f == first or v in (0.25, 0.5, 0.75) or (v >= 1 and v * 2 == int(v * 2))
            if v > 0 and ok_range and said_ok and re.fullmatch(r"[0-9]{1,4}([.][0-9]{1,5})?", digits):
                break
        return f, v, digits

    def _quantity_in(self, lang: Language, p: Param, typical: tuple[float, float]) -> tuple[str, str]:
        """``quantity`` in another language: its unit words (and the symbols every language writes:
        "m", "km/h"), its number words, "y medio" after the unit, a decimal comma now and then
        ("0,5 metros", kept as said: the grammar copies it). Digits otherwise, as the model writes."""
        rnd = self.rnd
        own = p.unit_factor
        lo, hi = typical[0] * own, typical[1] * own
        symbols = {u: f for u, f in DIMENSIONS[p.dimension]["units"].items() if _is_abbrev(u) and u not in LARGE_UNITS}
        groups: dict[float, list[str]] = {}
        for form, f in {**lang.units[p.dimension], **symbols}.items():
            if f <= hi:  # nobody says a few metres in kilometres or miles
                groups.setdefault(f, []).append(form)
        factors = list(groups) or [own]
        first = own if own in groups else factors[0]
        f, v, digits = self._draw(p, (lo, hi), own, factors, first)
        forms = [u for u in groups.get(f, ()) if u not in lang.reader_only] or [next(iter(lang.units[p.dimension]), "")]
        half = ""
        words = lang.said(v) if rnd.random() < 0.3 else []
        if not words and v % 1 == 0.5 and v > 1 and lang.and_a_half and lang.said(v - 0.5) and rnd.random() < 0.3:
            words, half = lang.said(v - 0.5), " " + rnd.choice(lang.and_a_half)  # "tres metros y medio"
        if words:
            said = rnd.choice(words)
            forms = [u for u in forms if not _is_abbrev(u)] or forms
        else:
            said = digits.replace(".", ",") if lang.decimal_comma and "." in digits and rnd.random() < 0.6 else digits
            digits = said if "," in said else digits  # a decimal comma is copied as it is written
        fitting = forms
        if lang.plural_ending:
            plural = (v - 0.5 if half else v) != 1 and not (words and v < 1)  # "un metro y medio"
            end, known = lang.plural_ending, set(lang.units[p.dimension]) - lang.reader_only
            many = {_plural_of(u, end) for u in known}  # the number is on the first word
            singular = {u for u in forms if _plural_of(u, end) in known}  # "metro (por segundo)", "Sekunde"
            plurals = {u for u in forms if u in many}  # "metros (por segundo)", "Sekunden"
            wrong = singular if plural else plurals  # the others ("Meter", "pas") are both
            fitting = [u for u in forms if u not in wrong] or forms
        unit = rnd.choice(fitting)
        return f"{said} {unit}{half}", f"{digits} {unit}"

    def _canonical(self, p: Param, value: bool) -> str:
        return p.words[value][0]

    def _say_bool(self, a: Action, p: Param, value: bool) -> str:
        extra = a.phrasing.get("words", {}).get(p.name, {}).get(value, [])
        if self.speech is not None:  # the parameter's own words are English
            return self.rnd.choice(extra or list(p.words[value]))
        return self.rnd.choice(list(p.words[value]) + extra)

    # ---- one action ----
    def step_clause(self, a: Action) -> tuple[str, dict]:
        """One clause that asks for one step of ``a``, and that step."""
        step: dict = {"action": a.name}
        for p in a.params:
            if p.said:
                step[p.key] = None
        ph, rnd = a.phrasing, self.rnd
        idioms = ph.get("idioms", [])
        if idioms and rnd.random() < (0.15 if "say" not in ph else 0.1):
            idiom = rnd.choice(idioms)
            text = self._idiom(a, idiom, step)
            if "verbs" in ph:  # a movement idiom may still say a speed
                text = self._maybe_speed(a, step, [text], exclude=set(idiom["set"]))
            return text, step
        if "say" in ph:
            return self._template_clause(a, step)
        if "verbs" not in ph:
            return self._idiom(a, rnd.choice(idioms), step), step
        if ph.get("nouns") and a.one_of and rnd.random() < 0.12:
            return self._noun_clause(a, step)
        return self._verb_clause(a, step)

    def _idiom(self, a: Action, idiom: dict, step: dict) -> str:
        """A fixed phrase and its values; "{n}" is a count ("spin in a circle three times")."""
        rnd = self.rnd
        text = rnd.choice(idiom["say"])
        n = rnd.randint(2, 5)
        said = str(n) if rnd.random() < 0.3 else self._count(n)
        if n == 2 and "{n} times" in text and rnd.random() < 0.5:
            text, said = text.replace("{n} times", "twice"), ""
        for name, v in idiom["set"].items():
            step[a.param(name).key] = str(v).replace("{n}", str(n))
        self._said_then = idiom.get("then", {})
        return self._fill(a, text.replace("{n}", said), step)

    def _noun_clause(self, a: Action, step: dict) -> tuple[str, dict]:
        """ "make a 90-degree turn to the left": the quantity as a modifier, unit singular."""
        rnd = self.rnd
        p = a.param(a.one_of[0])
        said, target = self.quantity(p, a.phrasing["quantity"][p.name]["typical"], modifier=True)
        step[p.key] = target
        text = rnd.choice(a.phrasing["nouns"]).replace("{q}", said)
        parts = [text]
        for b in (q for q in a.params if q.type == "bool"):
            if rnd.random() < 0.7:
                value = rnd.random() < 0.5
                parts.append(self._say_bool(a, b, value))
                step[b.key] = self._canonical(b, value)
        return self._maybe_speed(a, step, parts, exclude=set(a.one_of)), step

    def _template_clause(self, a: Action, step: dict) -> tuple[str, dict]:
        return self._fill(a, self.rnd.choice(a.phrasing["say"]), step), step

    def _fill(self, a: Action, text: str, step: dict) -> str:
        """A ``say`` template with its slots said and their values in ``step`` (ontology.SLOT):
        "[...]" kept or dropped, "{p}" any value, "{p:a|b}" one of those, "{p=a}" a silent value."""
        rnd = self.rnd
        text = re.sub(r"\[([^\]]*)\]", lambda m: m.group(1) if rnd.random() < 0.5 else "", text)

        def say(m: re.Match) -> str:
            p = a.param(m.group(1))
            if m.group(3):  # {p=value}: implied by the words
                step[p.key] = p.slot_word(m.group(3))
                return ""
            allowed = m.group(2).split("|") if m.group(2) else None
            said = getattr(self, f"_slot_{p.type}")(a, p, allowed, step)  # one sayer per type, below
            # a template's own article before a place ("vacuum the {room}") takes the place of the
            # place form's ("the toilet"): never "vacuum the the toilet". Places only: a quantity
            # after "a" ("a a hundred") is in the shipped models' data, which must regenerate.
            if p in a.place_params and _ARTICLE_END.search(m.string, 0, m.start()) and _ARTICLE_START.match(said):
                said = _ARTICLE_START.sub("", said, count=1)
            return said

        text = SLOT.sub(say, text)
        return " ".join(text.split()).replace(" ,", ",")

    def _slot_place(self, a: Action, p: Param, allowed, step: dict) -> str:
        word = self.rnd.choice(self._place_words())
        bare = word in a.phrasing.get("no_article", [])
        form = "{name}" if bare else self.rnd.choice(a.phrasing.get("place", [self._the + "{name}"]))
        step[p.key] = self.world.resolve(word).name
        return form.replace("{name}", word)

    def _slot_quantity(self, a: Action, p: Param, allowed, step: dict) -> str:
        q = a.phrasing["quantity"][p.name]
        said, step[p.key] = self.quantity(p, q["typical"])
        if q.get("slot") and self.slot_forms:  # a neighbour's clause has none (phenomena._shared)
            said = self._slot_rnd.choice(q["slot"]).replace("{q}", said)
        return said

    def _slot_bool(self, a: Action, p: Param, allowed, step: dict) -> str:
        value = self.rnd.choice([v == "true" for v in allowed] if allowed else [True, False])
        step[p.key] = self._canonical(p, value)
        return self._say_bool(a, p, value)

    def _slot_enum(self, a: Action, p: Param, allowed, step: dict) -> str:
        value = self.rnd.choice(allowed or list(p.values))
        step[p.key] = value
        extra = a.phrasing.get("words", {}).get(p.name, {}).get(value, [])
        if self.speech is not None:  # the value and the parameter's own words are English
            return self.rnd.choice(extra or [value])
        return self.rnd.choice([value, value, *p.words.get(value, ()), *extra])

    def _slot_tuple(self, a: Action, p: Param, allowed, step: dict) -> str:
        said, step[p.key] = self._coordinates(p)
        return said

    def _coordinates(self, p: Param) -> tuple[str, str]:
        """A tuple as a text says it and as the model writes it: "(40.7128, -74.006, 120)"."""
        rnd = self.rnd
        n = rnd.choice(p.size)
        lat = round(rnd.uniform(-60, 60), rnd.choice([2, 3, 4, 4, 5]))
        lon = round(rnd.uniform(-150, 150), rnd.choice([2, 3, 4, 4, 5]))
        nums = [lat, lon] + ([float(rnd.choice([10, 20, 30, 50, 60, 80, 100, 120, 150, 200, 300]))] if n == 3 else [])
        digits = [format_number(x) for x in nums]
        target = f"({', '.join(digits)})"
        r = rnd.random()
        if self.speech is not None:  # "latitude ..., longitude ..., at 80 meters" is English: the tuple
            r *= 0.55
        if r < 0.55:
            said = target if rnd.random() < 0.8 else target.replace(", ", ",")
        elif r < 0.8:
            said = f"latitude {digits[0]}, longitude {digits[1]}"
            if n == 3:
                said += rnd.choice(
                    [
                        f", altitude {digits[2]}",
                        f" at an altitude of {digits[2]} meters",
                        f", altitude {digits[2]} meters",
                    ]
                )
        else:
            said = ", ".join(digits[:2]) + (f" at {digits[2]} meters" if n == 3 else "")
        return said, target

    def _verb_clause(self, a: Action, step: dict) -> tuple[str, dict]:
        ph, rnd = a.phrasing, self.rnd
        verb = None
        bools = [p for p in a.params if p.type == "bool"]
        parts: list[str] = []
        for p in bools:
            vv = ph.get("value_verbs", {}).get(p.name)
            if vv and verb is None and rnd.random() < 0.25:
                value = rnd.choice(sorted(vv))
                verb, step[p.key] = rnd.choice(vv[value]), self._canonical(p, value)
        verb = verb or rnd.choice(ph["verbs"])
        context = self._then.get(a.name, {})
        for p in bools:
            if step[p.key] is None and p.name in context and rnd.random() < 0.7:
                value = rnd.choice(sorted(context[p.name]))  # "... and move the other way"
                parts.append(rnd.choice(context[p.name][value]))
                step[p.key] = self._canonical(p, value)
            if step[p.key] is None and rnd.random() < 0.75:
                value = rnd.random() < 0.5
                parts.append(self._say_bool(a, p, value))
                step[p.key] = self._canonical(p, value)
        # which of the one_of quantities the text states: the first alone most often
        stated: list[str] = []
        if a.one_of:
            first, *rest = a.one_of
            r = rnd.random()
            if r < 0.5:
                stated = [first]
            elif r < 0.7 and rest:
                stated = [rnd.choice(rest)]
            elif r < 0.8:
                stated = list(a.one_of)
        quantities = ph.get("quantity", {})
        for name in stated:
            parts.append(self._say_quantity(a, name, step, stated))
        if not stated and not parts and verb in ph["verbs"] and bools and rnd.random() < 0.7:
            p = bools[0]  # a bare verb ("head") says little: mostly add a direction
            value = rnd.random() < 0.5
            parts.append(self._say_bool(a, p, value))
            step[p.key] = self._canonical(p, value)
        if rnd.random() < 0.35:
            rnd.shuffle(parts)
        return self._maybe_speed(a, step, [verb] + parts, exclude=set(a.one_of), quantities=quantities), step

    def _say_quantity(self, a: Action, name: str, step: dict, stated: list[str]) -> str:
        q = a.phrasing["quantity"][name]
        p = a.param(name)
        said, target = self.quantity(p, q["typical"])
        step[p.key] = target
        withs = [w for other, ws in q["with"].items() if other in stated for w in ws]
        return self.rnd.choice(withs or q["say"]).replace("{q}", said)

    def _maybe_speed(self, a: Action, step: dict, parts: list[str], exclude: set, quantities=None) -> str:
        """Optionally state the other quantities (a speed), or a speed word that is no number."""
        quantities = quantities if quantities is not None else a.phrasing.get("quantity", {})
        rnd = self.rnd
        for name in quantities:
            if name in exclude or step[a.param(name).key] is not None:
                continue
            if rnd.random() < 0.28:
                phrase = self._say_quantity(a, name, step, [])
                if rnd.random() < 0.15:
                    parts.insert(1 if len(parts) > 1 else len(parts), phrase)
                else:
                    parts.append(phrase)
            elif a.phrasing.get("manner") and rnd.random() < 0.12:
                parts.append(rnd.choice(a.phrasing["manner"]))
        text = " ".join(parts).replace(" ,", ",")
        return text[2:] if text.startswith(", ") else text

    def _elide(self, a: Action, text: str) -> str:
        """The same action again without its verb: "... then backward 1 meter", "... then the office"."""
        for verb in sorted(a.phrasing.get("verbs", []), key=len, reverse=True):
            if text.startswith(verb + " "):
                return text[len(verb) + 1 :]
        places = bool(a.place_params)
        for tpl in a.phrasing.get("say", []) if places else []:  # "... then the office"
            head = tpl.split("{", 1)[0]
            if head and text.startswith(head) and len(text) > len(head):
                return self.rnd.choice(["", "to "] if self.lang == "en" else [""]) + text[len(head) :]
        return text

    # ---- sentences ----
    def outside_clause(self) -> str:
        rnd = self.rnd
        absent = rnd.choice(self.ph.get("absent_places", ["garage"]))
        placed = [a for a in self.actions if "say" in a.phrasing and self.ph.get("absent_places")]
        if placed and rnd.random() < 0.25:  # any way of saying "go to" a place the world lacks
            a = rnd.choice(placed)
            text = rnd.choice(a.phrasing["say"])
            for p in a.place_params:
                text = text.replace("{" + p.name + "}", self._the + absent)
            if "{" not in text:
                return text
        text = rnd.choice(self.ph["outside"]).replace("{absent}", absent)
        return OUTSIDE_SLOT.sub(self._outside_value, text) if "{" in text else text

    def _outside_value(self, m: re.Match) -> str:
        """A slot of an outside part filled anew each time, so that the words, not one memorised
        number, say it is outside: ``{n}`` a coordinate or count, ``{length}`` (any dimension) a
        quantity said as this ontology's first parameter of that dimension is ("retract {length}")."""
        if m.group(1) == "n":
            return str(self.rnd.randint(-20, 120) if self.rnd.random() < 0.2 else self.rnd.randint(0, 100))
        a, p = next((a, p) for a in self.actions for p in a.params if p.dimension == m.group(1))
        lo, hi = a.phrasing.get("quantity", {}).get(p.name, {}).get("typical", (1, 10))
        return self.quantity(p, (lo, hi))[0]

    def sample(self) -> Sample:
        rnd, ph = self.rnd, self.ph
        r = rnd.random()
        if r < 0.07 and ph.get("nothing"):
            text = rnd.choice(ph["nothing"])
            if "{place}" in text:  # "no vayas a {place}": any place, so that none is learnt as a reason for []
                text = text.replace("{place}", self._place_named())
            return Sample(self.decorate(text), ())
        share = ph.get("outside_share")  # of samples that are outside parts only; 4 % unless the ontology says
        if r < (0.11 if share is None else 0.07 + share) and ph.get("outside"):
            n_out = rnd.choice([1, 1, 2])
            return Sample(self.decorate(self._join([(self.outside_clause(), None) for _ in range(n_out)])), ())
        n = rnd.choices([1, 2, 3, 4, 5], weights=[34, 30, 20, 10, 6])[0]
        actions = self.actions
        weights = [1.0 if "say" not in a.phrasing else 0.75 for a in actions]
        clauses: list[tuple[str, dict | None]] = []
        self._said_then = {}
        i = 0
        while i < n:
            i += 1
            self._then, self._said_then = self._said_then, {}
            likely = [x for x in actions if x.name in self._then]
            a = rnd.choice(likely) if likely and rnd.random() < 0.6 else rnd.choices(actions, weights)[0]
            text, step = self.step_clause(a)
            if clauses and clauses[-1][1] == step and "say" in a.phrasing:
                continue  # "go to the kitchen, then go to the kitchen": collapsed anyway
            prev = clauses[-1][1] if clauses else None
            if prev and prev["action"] == a.name and rnd.random() < (0.4 if "say" in a.phrasing else 0.2):
                text = self._elide(a, text)  # "go to the kitchen and then the bedroom"
            clauses.append((text, step))
            if i == n and self._said_then and n < self.onto.max_steps and rnd.random() < 0.6:
                n += 1  # an idiom whose next step has its own words: show them more often
        if ph.get("outside") and rnd.random() < 0.2:
            at = rnd.randrange(len(clauses) + 1)
            text = self.outside_clause()
            before = clauses[at - 1][1] if at else None  # a step: nothing outside was inserted yet
            if (
                before is not None
                and self.lang == "en"
                and "{absent}" in " ".join(ph["outside"])
                and rnd.random() < 0.3
                and self.onto.action(before["action"]).place_params
            ):
                text = rnd.choice(["to the ", "the "]) + rnd.choice(ph.get("absent_places", ["garage"]))
            clauses.insert(at, (text, None))  # "go to the office and then to the garden"
        if clauses and clauses[-1][1] and ph.get("ending") and rnd.random() < 0.15:
            end = rnd.choice(ph["ending"])
            if rnd.random() < 0.3 and self.lang == "en":  # "... three times before coming to a halt"
                words = end.split(" ", 1)
                last_text, last_step = clauses[-1]
                clauses[-1] = (f"{last_text} before {' '.join([_gerund(words[0])] + words[1:])}", last_step)
            else:
                clauses.append((end, None))  # "... and stop": no step
        if len(clauses) == 2 and all(c[1] for c in clauses) and rnd.random() < 0.25 and ph.get("after"):
            text = self._ordered(clauses)
        else:
            text = self._join(clauses)
        steps = tuple(c[1] for c in clauses if c[1] is not None)
        return Sample(self.decorate(text), steps)

    def _ordered(self, clauses) -> str:
        """ "after you A, B" / "B before ..." : two steps whose order the words give."""
        (a, _), (b, _) = clauses
        tpl = self.rnd.choice(self.ph["after"])
        words = a.split(" ", 1)
        return tpl.format(a=a, b=b, a_ing=" ".join([_gerund(words[0])] + words[1:]))

    def _join(self, clauses) -> str:
        rnd, ph = self.rnd, self.ph
        out = clauses[0][0]
        joiners = ph.get("joiners", [", then ", " and "])
        if len(clauses) > 1 and ph.get("first") and rnd.random() < 0.12:
            out = rnd.choice(ph["first"]) + out
        same = rnd.choice(joiners) if rnd.random() < 0.5 else None
        for i, (text, _) in enumerate(clauses[1:], 1):
            prev = clauses[i - 1][1]
            place = next((v for k, v in (prev or {}).items() if k != "action" and v in self.world.place_names), None)
            if place and ph.get("arrived") and rnd.random() < 0.25:
                joiner = rnd.choice(ph["arrived"]).replace("{place}", self._place_said(place))
            elif i == len(clauses) - 1 and i > 1 and ph.get("last") and rnd.random() < 0.25:
                joiner = rnd.choice(ph["last"])
            else:
                joiner = same or rnd.choice(joiners)
            if joiner.rstrip().endswith("."):
                text = text[:1].upper() + text[1:]
            out += joiner + text
        return out

    def decorate(self, text: str) -> str:
        """``text`` with the ontology's politeness around it now and then, a capital, an ending."""
        rnd, ph = self.rnd, self.ph
        question = False
        if ph.get("prefix") and rnd.random() < 0.25:
            pre = rnd.choice(ph["prefix"])
            question = self.lang == "en" and pre.strip().split()[0].lower() in {"can", "could", "would"}
            text = pre + text
        if ph.get("suffix") and rnd.random() < 0.12:
            text += rnd.choice(ph["suffix"])
        if rnd.random() < 0.6:
            text = text[:1].upper() + text[1:]
        if not text.rstrip().endswith(("?", ".", "!")):
            end = rnd.random()
            text += "?" if question and end < 0.6 else "." if end < 0.4 else "!" if end < 0.45 else ""
        # "ve a el baño" -> "ve al baño", where "a" is a word: not "orienta el efector"
        for joined, together in self.speech.contractions if self.speech is not None else ():
            text = re.sub(rf"(?<!\w){re.escape(joined)}", together, text)
        return text

    @property
    def _the(self) -> str:
        """The article before a place the world lacks ("the garage"); another language's absent
        places carry their own ("le garage", "die Garage")."""
        return "the " if self.lang == "en" else ""

    def _place_named(self) -> str:
        """Any place of the world as a sentence names it, with its article: "la cocina", "the office"."""
        pl = self.rnd.choice(self.world.places)
        names = pl.names_in((self.lang,)) or [pl.name]
        full = [n for n in names if not _is_bare(n, names)]
        return self.rnd.choice(full) if self.lang != "en" else "the " + self.rnd.choice([pl.name, *pl.aliases])

    def _place_said(self, name: str) -> str:
        """A place of the world as a sentence names it: "the kitchen", "la cocina"."""
        if self.lang == "en":
            return "the " + name
        return next(iter(self.world.resolve(name).names_in((self.lang,))), name)

    def _count(self, n: int) -> str:
        """A small count in words: "three", "tres", "drei"."""
        if self.speech is None:
            return ONES[n]
        return (self.speech.said(n) or [str(n)])[0]


_ARTICLE_END = re.compile(r"\b(?:the|a|an) $", re.IGNORECASE)
_ARTICLE_START = re.compile(r"(?:the|a|an) (?=\S)", re.IGNORECASE)


def _is_bare(name: str, names: Sequence[str]) -> bool:
    """``name`` is another of ``names`` without its article: "cocina" of "la cocina"."""
    return any(other.endswith(" " + name) for other in names)


def _plural_of(unit: str, end: str) -> str:
    """``unit`` with ``end`` on its first word: "metro por segundo" -> "metros por segundo"."""
    head, space, tail = unit.partition(" ")
    return head + end + space + tail


def _gerund(verb: str) -> str:
    v = verb.lower()
    if v.endswith("ie"):
        return v[:-2] + "ying"
    if v.endswith("e") and not v.endswith("ee"):
        return v[:-1] + "ing"
    if re.fullmatch(r"[^aeiou]*[aeiou][bdgmnprt]", v) and len(v) <= 4:
        return v + v[-1] + "ing"
    return v + "ing"


def check_share(name: str, value: float) -> float:
    """``value`` if it is a share of the samples (0 to 1); ValueError naming ``name`` otherwise. The
    one rule for a recipe's shares (``--phenomena``, ``--speech``): the CLI and ``generate`` ask it."""
    if not 0 <= value <= 1:
        raise ValueError(f"{name} is a share of the samples, from 0 to 1; got {value}")
    return value


def check_language_shares(langs: dict[str, float] | None) -> dict[str, float]:
    """``langs`` (the share of samples in each other language) if it is one ``generate`` can draw:
    languages the project reads (``units.LANGUAGES``) other than English, each share above 0 and
    all of them below 1, so some English is left; ValueError naming what is wrong. The one rule
    for a recipe's languages: the CLI's ``--languages`` and ``generate`` both ask it."""
    from ..units import LANGUAGES

    langs = dict(langs or {})
    others = [x for x in LANGUAGES if x != "en"]
    for lang in langs:
        if lang not in others:
            raise ValueError(f"{lang!r} is not one of {', '.join(others)}")
    if langs and (min(langs.values()) <= 0 or sum(langs.values()) >= 1):
        raise ValueError(f"shares must be > 0 and leave some English (sum < 1), got {langs}")
    return langs


def generate(
    onto: Ontology,
    n: int,
    seed: int = 0,
    exclude=(),
    phenomena: float = 0.0,
    mix: int | None = None,
    slot_forms: bool = True,
    langs: dict[str, float] | None = None,
    speech: float = 0.0,
) -> list[Sample]:
    """``n`` distinct samples, each valid in the decode grammar and convertible to the wire
    format; a text equal to one in ``exclude`` (held-out data) after ``heldout.leak_key`` (case,
    punctuation, number words folded) is never produced. ``phenomena``: the share of samples
    rewritten as people really talk (``phenomena.py``: repetition, corrections, speech style ...);
    0 draws nothing more, so the data is what it was before they existed; ``mix``: which rewrites
    (``phenomena.MIXES``; default the newest); ``slot_forms``: as ``Generator``'s. ``langs``: the
    share of samples said in each other language (``{"es": 0.2, "fr": 0.2}``; the rest English),
    each with its own generator and rewrites, all held to the grammar of a model that reads them
    all (``Ontology.with_languages``); none: English alone, drawn as it always was. ``speech``: the
    share of the samples no phenomenon rewrote that are written speech-style all the same, those
    with steps too (``Phenomena.speech``); 0: only empty ones, at ``phenomena * SPEECH``, as before."""
    from .heldout import leak_key

    langs = check_language_shares(langs)
    if langs:
        onto = onto.with_languages(("en", *langs))
    gens = {"en": Generator(onto, seed, slot_forms)}
    gens |= {lang: Generator(onto, seed + 1000 * i, slot_forms, lang) for i, lang in enumerate(langs, 1)}
    rewrites: dict = {}
    check_share("speech", speech)
    if phenomena or speech:
        from .phenomena import MIX, SPEECH, Phenomena

        m = MIX if mix is None else mix
        rewrites = {lang: Phenomena(onto, seed + 1000 * i, m, slot_forms, lang) for i, lang in enumerate(gens)}
    pick = random.Random(f"languages {seed}") if langs else None
    gen, rewrite = gens["en"], rewrites.get("en")
    banned = {leak_key(t) for t in exclude}
    seen: set[str] = set()
    out: list[Sample] = []
    attempts = 0
    while len(out) < n:
        attempts += 1
        if attempts > 20 * n + 1000:
            raise RuntimeError(f"could only generate {len(out)} distinct samples of {n}; the phrasing is too small")
        if pick is not None:  # which language this sample is in
            r, lang = pick.random(), "en"
            for other, share in langs.items():
                r -= share
                if r < 0:
                    lang = other
                    break
            gen, rewrite = gens[lang], rewrites.get(lang)
        s = gen.sample()
        if rewrite is not None:
            # Only samples with steps are rewritten, and speech style alone for the others: a
            # rewrite that replaced an empty sample ("good morning", an outside request) cut the
            # share of `[]` answers by a third and halved them on the arm's dev set (measured).
            if s.steps and rewrite.rnd.random() < phenomena:
                s = rewrite.apply(s)
            elif speech:  # drawn only when asked for: data without it is what it was
                # With speech style from the phenomena alone (0.4 * SPEECH, 14 % of the samples with
                # steps), the speech-style copies of the language dev sets scored 6-27 points under
                # their clean rows (REPORT.md, "Commands in Spanish, French and German")
                if rewrite.rnd.random() < speech:
                    s = rewrite.speech(s)
            elif not s.steps and rewrite.rnd.random() < phenomena * SPEECH:
                s = rewrite.speech(s)
        key = normalise(s.text)
        if not key or key in seen or len(s.steps) > onto.max_steps or leak_key(s.text) in banned:
            continue
        gen.compiled.validate_decoded(list(s.steps))  # the grammar the model will be held to
        to_wire(onto, list(s.steps))  # and what the robot then receives
        seen.add(key)
        out.append(s)
    return out


def data_files(settings: dict) -> dict[str, str]:
    """The sha256 of each file a recipe's data is drawn from, by file name: its ontology and its
    world, and, with phenomena (whose outside clauses borrow the other packaged robots' actions,
    ``phenomena.Phenomena.others``), every packaged ontology and world; with ``languages``, each
    of those robots' phrasing file in each language and the language's own file (numbers, units).
    A model's recipe records them, so that data that no longer regenerates names the file that
    changed (a neighbour's shared template, tests/training/test_data.py), not only its own hash."""
    import hashlib

    from ..ontology import load_ontology, ontology_path, packaged_robots
    from ..ontology.languages import phrasing_path
    from ..units import language_path

    robots = [settings.get("ontology")]
    if settings.get("phenomena"):
        robots += [r for r in packaged_robots() if ontology_path(r) != ontology_path(robots[0])]
    out = {}
    for r in robots:
        onto = load_ontology(r)
        files = [Path(onto.source), Path(onto.world.source)]
        for lang in settings.get("languages") or {}:
            files += [f for f in (phrasing_path(onto, lang), language_path(lang)) if f.is_file()]
        for f in files:
            out[f.name] = hashlib.sha256(f.read_bytes()).hexdigest()
    return dict(sorted(out.items()))


def from_recipe(settings: dict, exclude=()) -> list[Sample]:
    """The training set a registry entry's ``recipe.settings`` describe (ontology, samples, seed,
    phenomena and their mix): what every check of a shipped model's data regenerates (its sha256,
    leakage, near-duplicates), so that none of them forgets a setting. A recipe from before mixes
    existed used mix 1; one from before slot forms existed said none (``slot_forms``)."""
    from ..ontology import load_ontology

    onto = load_ontology(settings.get("ontology"))
    ph, mix = settings.get("phenomena", 0.0), settings.get("phenomena_mix", 1)
    slots = settings.get("slot_forms", False)
    langs = settings.get("languages")  # a recipe from before languages existed: English alone
    speech = settings.get("speech", 0.0)  # one from before the setting: none beyond the phenomena's
    return generate(onto, settings["samples"], settings.get("seed", 0), exclude, ph, mix, slots, langs, speech)
