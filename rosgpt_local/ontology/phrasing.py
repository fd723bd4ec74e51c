"""``phrasing``: how people say things, read by the training-data generator (training/data.py).

An action's ``phrasing`` (``ActionPhrasing``) says its verbs, templates and idioms; the top-level
one (``TopPhrasing``) the words around steps and the phenomena of real speech. Lists of strings
unless noted; "{q}" stands for a quantity, "{name}" for a place.

A ``say`` template's slots (``SLOT``): "{param}" says a value of any type, "{param:a|b}" one of those
values, "{param=a}" says nothing and sets ``a`` (the words imply it: "ascend" is up); "[...]" is
said or left out (then its slots stay null). The models check the shape; the rules that need the
action's parameters (a slot names one of them, its values are the parameter's) are checked by
``action_phrasing`` once the parameters are built, and each names the field it refuses.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import BeforeValidator, Field, model_validator

from ..params import Bool, Enum, Param, Place, Quantity
from ..units import DIMENSIONS
from .fields import Spec, Words, keys_as_text, problem, words_with

__all__ = ["SLOT", "OUTSIDE_SLOT", "ActionPhrasing", "TopPhrasing", "action_phrasing", "check_then", "check_outside"]

SLOT = re.compile(r"\{(\w+)(?::([\w|-]+)|=([\w-]+))?\}")
# A slot of a phrasing ``outside`` part that the generator fills: {n} or a dimension (check_outside).
OUTSIDE_SLOT = re.compile(r"\{(n|" + "|".join(DIMENSIONS) + r")\}")

# value -> words; which values and parameters a mapping may name is checked against the parameters
_Keyed = Annotated[dict[str, Words], BeforeValidator(keys_as_text)]
_ByValue = Annotated[dict[str, _Keyed], BeforeValidator(keys_as_text)]


class QuantityPhrasing(Spec):
    """How one quantity of the action is said."""

    typical: list[float]
    """``[lo, hi]``: the range the generator draws values from (0 < lo < hi)."""
    say: words_with("{q}") = ["{q}"]  # type: ignore[valid-type]
    """How the value is said around the number ("{q} forward")."""
    with_: dict[str, words_with("{q}")] = Field(default_factory=dict, alias="with")  # type: ignore[valid-type]
    """Per other parameter, how this value is said beside it ("at {q}")."""
    slot: words_with("{q}") | None = None  # type: ignore[valid-type]
    """How a ``say`` template's slot says the value, the template's own words around it: "a period
    of {q}" after a template's "for". The robot's own data only: a neighbour's clause borrowed as an
    outside part is said as before, so adding forms leaves the other robots' recorded data as it
    was (tests/training/test_data.py). Drawn from a stream of its own: the generator's other words
    stay, though the rewrites of phenomena, whose draws follow the text, then differ."""

    @model_validator(mode="after")
    def _range(self) -> QuantityPhrasing:
        t = self.typical
        if len(t) != 2 or not 0 < t[0] < t[1]:
            raise problem("typical", f"expected [lo, hi] with 0 < lo < hi, got {t!r}")
        return self


class Idiom(Spec):
    """A fixed way to say a step ("do a U-turn"): its words and the values they set."""

    say: Words
    set: dict[str, Any]
    """The parameters the words set, and their values."""
    then: dict[str, _ByValue] | None = None
    """Words the *next* step may use ("turn around and go the other way"), per action and bool."""


class ActionPhrasing(Spec):
    """An action's ``phrasing``."""

    verbs: Words | None = None
    words: _ByValue | None = None
    """Per bool parameter {"true": [...], "false": [...]}, per enum {value: [...]}."""
    value_verbs: _ByValue | None = None
    """Per bool parameter, verbs that say its value ("reverse" is not forward)."""
    quantity: dict[str, QuantityPhrasing] | None = None
    manner: Words | None = None
    idioms: list[Idiom] | None = None
    say: Words | None = None
    say_own: Words | None = None
    """Templates read after ``say`` for this robot's own data, which the other robots' data never
    borrows as a clause outside their ontology (training/phenomena.py, ``other_robot``): a template
    added after a neighbour's model was trained on this file leaves that model's recorded data
    regenerable (tests/training/test_data.py)."""
    place: words_with("{name}") | None = None  # type: ignore[valid-type]
    no_article: Words | None = None
    nouns: words_with("{q}") | None = None  # type: ignore[valid-type]


class TopPhrasing(Spec):
    """The top-level ``phrasing``: words around the steps, and how people really talk
    (training/phenomena.py): "{n} times" after the steps it repeats; "again" phrases repeat once;
    a correction is said between a step and the one that replaces it; return_home goes to the
    world's start place; leave says "{place}" is not a goal, as a "nothing" text may ("do not go to
    {place}": any place of the world, so that no place is learnt as a reason for an empty answer); fillers and misheard
    "word|as written" pairs for speech-style text."""

    prefix: Words | None = None
    suffix: Words | None = None
    joiners: Words | None = None
    first: Words | None = None
    last: Words | None = None
    arrived: Words | None = None
    after: Words | None = None
    outside: Words | None = None
    outside_share: float | None = None
    """The share of samples that are outside parts only (default 0.04), from 0 to 0.5."""
    absent_places: Words | None = None
    nothing: Words | None = None
    ending: Words | None = None
    repeat: Words | None = None
    again: Words | None = None
    correction: Words | None = None
    return_home: Words | None = None
    leave: Words | None = None
    fillers: Words | None = None
    misheard: Words | None = None

    @model_validator(mode="after")
    def _marks(self) -> TopPhrasing:
        share = self.outside_share
        if share is not None and not 0 <= share <= 0.5:
            raise problem("outside_share", f"expected a share from 0 to 0.5, got {share}")
        for key, mark in (("repeat", "{n}"), ("leave", "{place}")):
            for i, s in enumerate(getattr(self, key) or []):
                if mark not in s:
                    raise problem(f"{key}[{i}]", f"{s!r} has no {mark}")
        for i, s in enumerate(self.nothing or []):
            if set(re.findall(r"\{[^}]*\}", s)) - {"{place}"}:
                raise problem(f"nothing[{i}]", f"{s!r}: the only slot a 'nothing' text may have is {{place}}")
        for i, s in enumerate(self.misheard or []):
            if s.count("|") != 1 or not all(s.split("|")):
                raise problem(f"misheard[{i}]", f"{s!r} is not 'word|as written'")
        return self

    def as_dict(self, order: list) -> dict:
        """Its keys in the file's order (``order``), ``outside_share`` last, as the generator reads them."""
        out: dict[str, Any] = {k: getattr(self, k) for k in order if k != "outside_share"}
        if self.outside_share is not None:
            out["outside_share"] = float(self.outside_share)
        return out


def _bool_lists(where: str, v: dict, ps: tuple[Param, ...], owner: str = "this action") -> dict:
    out = {}
    for name, vals in v.items():
        if name not in {p.name for p in ps if isinstance(p, Bool)}:
            raise problem(f"{where}.{name}", f"not a bool parameter of {owner}")
        if not {k.lower() for k in vals} <= {"true", "false"}:
            raise problem(f"{where}.{name}", 'expected keys "true" and/or "false"')
        out[name] = {k.lower() == "true": list(ws) for k, ws in vals.items()}
    return out


def _value_lists(where: str, v: dict, ps: tuple[Param, ...]) -> dict:
    """``words``: per bool parameter {"true": [...], "false": [...]}, per enum {value: [...]}."""
    by_name = {p.name: p for p in ps}
    bools = {k: w for k, w in v.items() if isinstance(by_name.get(k), Bool)}
    out = _bool_lists(where, bools, ps) if bools else {}
    for name, vals in v.items():
        p = by_name.get(name)
        if name in bools:
            continue
        if not isinstance(p, Enum):
            raise problem(f"{where}.{name}", "not a bool or enum parameter of this action")
        if not set(vals) <= set(p.values):
            raise problem(f"{where}.{name}", f"expected a mapping from values {list(p.values)} to words")
        out[name] = {k: list(ws) for k, ws in vals.items()}
    return out


def _say_paths(spec: ActionPhrasing) -> list[tuple[str, str]]:
    """(field path, template) for ``say`` then ``say_own``, so an error names the entry's own list."""
    return [(f"phrasing.{k}[{i}]", t) for k in ("say", "say_own") for i, t in enumerate(getattr(spec, k) or [])]


def _check_slots(where: str, tpl: str, by_name: dict) -> None:
    """Every slot of a ``say`` template names a parameter; its values are the parameter's."""
    if tpl.count("[") != tpl.count("]") or re.search(r"\[[^\]]*\[", tpl):
        raise problem(where, f"unbalanced or nested [...] in {tpl!r}")
    for m in re.finditer(r"\{[^}]*\}", tpl):
        slot = SLOT.fullmatch(m.group(0))
        p = by_name.get(slot.group(1)) if slot else None
        if slot is None or p is None or not p.said:
            known = sorted(n for n, q in by_name.items() if q.said)
            raise problem(where, f"slot {m.group(0)} names no parameter; known: {known}")
        values = (slot.group(2) or slot.group(3) or "").split("|")
        allowed = p.slot_values
        if values != [""] and not set(values) <= set(allowed):
            raise problem(where, f"slot {m.group(0)}: {p.name} takes {list(allowed) or 'no listed values'}")


def _quantities(spec: ActionPhrasing, by_name: dict) -> dict:
    quantity = {}
    for name, q in (spec.quantity or {}).items():
        w = f"phrasing.quantity.{name}"
        if not isinstance(by_name.get(name), Quantity):
            raise problem(w, "not a quantity parameter of this action")
        for other in q.with_:
            if other not in by_name:
                raise problem(f"{w}.with.{other}", "not a parameter of this action")
        quantity[name] = {"typical": tuple(map(float, q.typical)), "say": list(q.say), "with": dict(q.with_)}
        if q.slot:
            quantity[name]["slot"] = list(q.slot)
    return quantity


def _idioms(spec: ActionPhrasing, by_name: dict) -> list[dict]:
    idioms = []
    for i, idiom in enumerate(spec.idioms or []):
        w = f"phrasing.idioms[{i}]"
        for name in idiom.set:
            if name not in by_name:
                raise problem(f"{w}.set.{name}", "not a parameter of this action")
        parsed: dict[str, Any] = {"say": list(idiom.say), "set": dict(idiom.set)}
        for j, tpl in enumerate(parsed["say"]):  # "{n}" is the idiom's count; other slots as in say
            _check_slots(f"{w}.say[{j}]", tpl.replace("{n}", ""), by_name)
        if idiom.then is not None:
            parsed["then"] = dict(idiom.then)  # checked against the other actions in check_then
        idioms.append(parsed)
    return idioms


def action_phrasing(spec: ActionPhrasing | None, ps: tuple[Param, ...]) -> dict:
    """The action's phrasing as the generator reads it, checked against its parameters ``ps``."""
    if spec is None:
        return {}
    by_name = {p.name: p for p in ps}
    out: dict[str, Any] = {}
    for k in ("verbs", "manner", "place", "no_article", "nouns"):
        if getattr(spec, k) is not None:
            out[k] = list(getattr(spec, k))
    places = [p.name for p in ps if isinstance(p, Place)]
    if spec.say_own is not None and spec.say is None:
        raise problem("phrasing.say_own", "comes after say: give say first")
    if spec.say is not None:
        mark = "{" + places[0] + "}" if places and all(not p.said or isinstance(p, Place) for p in ps) else None
        said = [*spec.say, *(spec.say_own or [])]
        missing = [s for s in said if mark and mark not in s]  # a place action's templates name it
        if missing:
            raise problem("phrasing.say", f"every entry must contain {mark}; these do not: {missing}")
        out["say"] = said
        out["say_shared"] = len(spec.say)  # the templates other robots' data may borrow: say[:n]
        for w, tpl in _say_paths(spec):
            _check_slots(w, tpl, by_name)
    if spec.value_verbs is not None:
        out["value_verbs"] = _bool_lists("phrasing.value_verbs", spec.value_verbs, ps)
    if spec.words is not None:
        out["words"] = _value_lists("phrasing.words", spec.words, ps)
    quantity = _quantities(spec, by_name)
    if quantity:
        out["quantity"] = quantity
    idioms = _idioms(spec, by_name)
    if idioms:
        out["idioms"] = idioms
    says = _say_paths(spec)
    says += [(f"phrasing.idioms[{i}].say[{j}]", t) for i, d in enumerate(idioms) for j, t in enumerate(d["say"])]
    for w, tpl in says:  # a said quantity needs the range to say it in
        for m in SLOT.finditer(tpl.replace("{n}", "")):
            if isinstance(by_name[m.group(1)], Quantity) and not m.group(3) and m.group(1) not in quantity:
                raise problem(w, f"slot {m.group(0)} needs quantity.{m.group(1)}.typical")
    return out


def check_then(actions: list) -> None:
    """An idiom's ``then`` names another action and its bool words: checked once all actions are
    built (``actions``: the ontology's, in order), and turned into the generator's form."""
    by_name = {a.name: a for a in actions}
    for i, a in enumerate(actions):
        for j, idiom in enumerate(a.phrasing.get("idioms", [])):
            for other, words in idiom.get("then", {}).items():
                w = f"actions[{i}] ({a.name}).phrasing.idioms[{j}].then.{other}"
                if other not in by_name:
                    raise problem(w, f"no such action; known: {sorted(by_name)}")
                idiom["then"][other] = _bool_lists(w, words, by_name[other].params, f"action {other!r}")


def check_outside(outside: list[str], actions: list) -> None:
    """The slots of an outside part: ``{absent}`` (a place the world lacks), ``{n}`` (a number) or
    a dimension this ontology has a phrased quantity of ("retract {length}"), said as that quantity
    is. Endings take none: measured on the arm, endings with drawn times ("stay like this for
    {time}") taught the model to drop a grip's own "for 10 seconds" (force rows 37 -> 30 of 43)."""
    have = {p.dimension for a in actions if a.phrasing for p in a.params if isinstance(p, Quantity)}
    for i, s in enumerate(outside):
        bad = set(re.findall(r"\{([^}]*)\}", s)) - {"absent", "n", *have}
        if bad:
            allowed = ", ".join(["absent", "n", *sorted(have)])
            raise problem(f"phrasing.outside[{i}]", f"{s!r}: unknown slot(s) {sorted(bad)}; allowed: {allowed}")
