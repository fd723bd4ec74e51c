"""Ontology files: a robot's actions and their parameters, as YAML or JSON data.

An ontology is everything the translator knows about a robot. Loading validates it fully, so a
typo fails here with the file, the field and the allowed values, not later as a strange grammar.

Parameter types:
    quantity  a number with a unit; ``dimension`` (see units.DIMENSIONS) says how the model may
              write it ("2 feet") and converts it to the dimension's base unit for the wire format
    bool      ``words`` maps "true"/"false" to the words the model copies ("left", "right")
    const     a fixed wire value (ROSGPT's ``"unit": "meter"``); the model never writes it
    place     a named place of the robot's world; aliases are accepted and canonicalised
    enum      one of ``values`` (a joint name, a direction); ``words`` adds synonyms per value
    tuple     numbers in parentheses, ``size`` of them ("(40.71, -74.0, 100)"): coordinates

A quantity's ``unit`` (one of its dimension's units) is the unit of its wire value and range,
when that is not the base unit (ROSGPT's arm extends in centimeters).
``wire: typed`` (quantity, enum, tuple) writes the value as ROSGPT's UAV and arm structures do,
``{"type": "float" | "str" | "tuple", "value": ...}``; ``wire: plain`` (the default for quantity
and enum) writes the bare value, as the ground robot's structure does. ``wire: none`` (quantity
only) is decode-only: the model copies it from the text ("fly 1 mile at 40 mph"), the action's
``rate`` turns it into a wire value (duration = distance / speed) and the wire never carries it,
so ROSGPT's structure stays as it is.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, NoReturn

import yaml

from . import limits
from .errors import OntologyError, WorldError
from .package_data import data_path, load_yaml
from .params import PARAM_CLASSES, WIRE_TYPE, Param, Place
from .units import DIMENSIONS
from .world import World, load_world, world_path

__all__ = [
    "Param",
    "Action",
    "Example",
    "Ontology",
    "load_ontology",
    "DEFAULT_ONTOLOGY_PATH",
    "GRAMMARS_DIR",
    "ontology_path",
    "default_ontology",
    "packaged_robots",
    "SIMULATORS",
]

GRAMMARS_DIR = data_path("grammars")  # packaged ontologies (package_data.py)
DEFAULT_ONTOLOGY_PATH = GRAMMARS_DIR / "ground_robot.yaml"

PARAM_TYPES = tuple(PARAM_CLASSES)  # quantity, bool, const, place, enum, tuple (params.py)
WIRE_FORMS = ("plain", "typed", "none")
_PARAM_KEYS = {
    "quantity": {
        "name",
        "type",
        "dimension",
        "minimum",
        "maximum",
        "default",
        "optional",
        "description",
        "extract_as",
        "wire",
        "unit",
    },
    "enum": {"name", "type", "values", "words", "default", "optional", "description", "extract_as", "wire"},
    "tuple": {"name", "type", "size", "optional", "description", "extract_as", "wire"},
    "bool": {"name", "type", "default", "words", "description", "extract_as"},
    "const": {"name", "type", "value", "description"},
    "place": {"name", "type", "description", "extract_as"},
}
_ACTION_KEYS = {"name", "description", "params", "one_of", "rate", "phrasing"}
_TOP_KEYS = {
    "name",
    "description",
    "world",
    "simulator",
    "max_steps",
    "actions",
    "examples",
    "instructions",
    "phrasing",
}
SIMULATORS = ("ground_robot", "uav", "robotic_arm", "none")  # sim/simulate.py runs each
# ``phrasing``: how people say things, read by the training-data generator (training/data.py).
# Lists of strings unless noted; "{q}" stands for a quantity, "{param}" for a place.
# A ``say`` template's slots (SLOT): "{param}" says a value of any type, "{param:a|b}" one of those
# values, "{param=a}" says nothing and sets ``a`` (the words imply it: "ascend" is up); "[...]" is
# said or left out (then its slots stay null).
SLOT = re.compile(r"\{(\w+)(?::([\w|-]+)|=([\w-]+))?\}")
# A slot of a phrasing ``outside`` part that the generator fills: {n} or a dimension (_check_outside).
OUTSIDE_SLOT = re.compile(r"\{(n|" + "|".join(DIMENSIONS) + r")\}")
_ACTION_PHRASING = {
    "verbs",
    "words",
    "value_verbs",
    "quantity",
    "manner",
    "idioms",
    "say",
    "place",
    "no_article",
    "nouns",
}
_TOP_PHRASING = {
    "prefix",
    "suffix",
    "joiners",
    "first",
    "last",
    "arrived",
    "after",
    "outside",
    "outside_share",  # a number: the share of samples that are outside parts only (default 0.04)
    "absent_places",
    "nothing",
    "ending",
    # how people really talk (training/phenomena.py): "{n} times" after the steps it repeats;
    # "again" phrases repeat once; a correction is said between a step and the one that replaces
    # it; return_home goes to the world's start place; leave says "{place}" is not a goal;
    # fillers and misheard "word|as written" pairs for speech-style text
    "repeat",
    "again",
    "correction",
    "return_home",
    "leave",
    "fillers",
    "misheard",
}


@dataclass(frozen=True)
class Action:
    name: str
    description: str
    params: tuple[Param, ...]
    one_of: tuple[str, ...] = ()
    rate: dict[str, str] | None = None
    phrasing: dict = field(default_factory=dict, compare=False)

    def param(self, name: str) -> Param:
        return next(p for p in self.params if p.name == name)

    @property
    def place_params(self) -> tuple[Param, ...]:
        """Its parameters that name a place of the world (a go-to action's goal)."""
        return tuple(p for p in self.params if isinstance(p, Place))

    @property
    def wire_params(self) -> tuple[Param, ...]:
        """The parameters a wire command carries: all but the decode-only ones (``wire: none``)."""
        return tuple(p for p in self.params if p.wire != "none")


@dataclass(frozen=True)
class Example:
    text: str
    steps: tuple[dict, ...]


@dataclass(frozen=True)
class Ontology:
    name: str
    description: str
    actions: tuple[Action, ...]
    world: World
    max_steps: int
    examples: tuple[Example, ...]
    instructions: tuple[str, ...]
    source: str
    phrasing: dict = field(default_factory=dict, compare=False)
    simulator: str = "ground_robot"  # SIMULATORS: which simulated robot executes its commands

    @property
    def action_names(self) -> list[str]:
        return [a.name for a in self.actions]

    def action(self, name: str) -> Action:
        for a in self.actions:
            if a.name == name:
                return a
        raise KeyError(name)

    def with_world(self, world: World | str | Path | None = None, place_ids: bool = False) -> Ontology:
        """This ontology in another world (a world file or packaged name; None: its own), and with
        place ids on the wire where ``place_ids`` (``living_room``, as ROSGPT's TurtleBot3 parser
        reads them): no copied ontology file needed. Its examples must still name places of that
        world (``compile_ontology`` checks them)."""
        import dataclasses

        w = self.world if world is None else world if isinstance(world, World) else load_world(world)
        if place_ids:
            w = dataclasses.replace(w, place_values="id")
        if w is self.world:
            return self
        for i, ex in enumerate(self.examples):  # the examples teach the prompt: their places must exist
            for step in ex.steps:
                params = self.action(step["action"]).place_params if step.get("action") in self.action_names else ()
                for p in params:
                    try:
                        if step.get(p.key) is not None:
                            w.resolve(step[p.key])
                    except WorldError:
                        raise OntologyError(
                            f"{self.source}: examples[{i}] ({ex.text!r}) names the place {step[p.key]!r}, which "
                            f"the world {w.name!r} ({w.source}) does not have; its places: {', '.join(w.place_names)}"
                        ) from None
        return dataclasses.replace(self, world=w)


def _fail(src: str, where: str, msg: str) -> NoReturn:
    raise OntologyError(f"{src}: {where}: {msg}")


def _number(src, where, v, allow_none=True):
    if v is None and allow_none:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        _fail(src, where, f"expected a number, got {v!r}")
    return float(v)


def _parse_param(src: str, where: str, d: Any) -> Param:
    if not isinstance(d, dict):
        _fail(src, where, f"expected a mapping with name and type, got {d!r}")
    name, typ = d.get("name"), d.get("type")
    if not isinstance(name, str) or not name.isidentifier():
        _fail(src, f"{where}.name", f"expected an identifier, got {name!r}")
    where = f"{where} ({name})"
    if typ not in PARAM_TYPES:
        _fail(src, f"{where}.type", f"{typ!r} is not allowed; allowed: {', '.join(PARAM_TYPES)}")
    unknown = set(d) - _PARAM_KEYS[typ]
    if unknown:
        _fail(src, where, f"unknown key(s) {sorted(unknown)} for type {typ}; allowed: {sorted(_PARAM_KEYS[typ])}")
    extract_as = d.get("extract_as")
    if extract_as is not None and (not isinstance(extract_as, str) or not extract_as.isidentifier()):
        _fail(src, f"{where}.extract_as", f"expected an identifier, got {extract_as!r}")
    kw: dict[str, Any] = dict(name=name, description=str(d.get("description", "")), extract_as=extract_as)
    kw.update(_TYPE_FIELDS[typ](src, where, d))
    if typ in WIRE_TYPE:
        kw.update(_wire_fields(src, where, d, typ))
    return PARAM_CLASSES[typ](**kw)


def _quantity_fields(src: str, where: str, d: dict) -> dict[str, Any]:
    dim = d.get("dimension")
    if dim not in DIMENSIONS:
        _fail(src, f"{where}.dimension", f"{dim!r} is not allowed; allowed: {', '.join(DIMENSIONS)}")
    lo, hi = _number(src, f"{where}.minimum", d.get("minimum")), _number(src, f"{where}.maximum", d.get("maximum"))
    if lo is not None and hi is not None and lo > hi:
        _fail(src, where, f"minimum {lo} exceeds maximum {hi}")
    default = _number(src, f"{where}.default", d.get("default"))
    if default is not None and ((lo is not None and default < lo) or (hi is not None and default > hi)):
        _fail(src, f"{where}.default", f"{default} is outside [{lo}, {hi}]")
    optional = d.get("optional", False)
    if not isinstance(optional, bool):
        _fail(src, f"{where}.optional", f"expected true or false, got {optional!r}")
    unit = d.get("unit", "")
    if unit and unit not in DIMENSIONS[dim]["units"]:
        _fail(src, f"{where}.unit", f"{unit!r} is not a unit of {dim}; allowed: {', '.join(DIMENSIONS[dim]['units'])}")
    return dict(dimension=dim, minimum=lo, maximum=hi, default=default, optional=optional, unit=unit)


def _bool_fields(src: str, where: str, d: dict) -> dict[str, Any]:
    default = d.get("default")
    if not isinstance(default, bool):
        _fail(src, f"{where}.default", f"expected true or false, got {default!r}")
    words = d.get("words")
    if not isinstance(words, dict) or {str(k).lower() for k in words} != {"true", "false"}:
        _fail(src, f"{where}.words", 'expected a mapping with keys "true" and "false", each a list of words')
    parsed: dict[bool, tuple[str, ...]] = {}
    for k, ws in words.items():
        if not isinstance(ws, list) or not ws or not all(isinstance(w, str) and w.strip() for w in ws):
            _fail(src, f"{where}.words.{k}", f"expected a non-empty list of words, got {ws!r}")
        parsed[str(k).lower() == "true"] = tuple(ws)
    clash = set(parsed[True]) & set(parsed[False])
    if clash:
        _fail(src, f"{where}.words", f"word(s) {sorted(clash)} mean both true and false")
    return dict(default=default, words=parsed)


def _const_fields(src: str, where: str, d: dict) -> dict[str, Any]:
    if "value" not in d or not isinstance(d["value"], (str, int, float, bool)):
        _fail(src, f"{where}.value", f"expected a string, number or boolean, got {d.get('value')!r}")
    return dict(value=d["value"])


def _enum_fields(src: str, where: str, d: dict) -> dict[str, Any]:
    values = d.get("values")
    if not isinstance(values, list) or not values or not all(isinstance(v, str) and v.strip() for v in values):
        _fail(src, f"{where}.values", f"expected a non-empty list of strings, got {values!r}")
    if len(set(values)) != len(values):
        _fail(src, f"{where}.values", f"duplicate value(s) in {values!r}")
    syn: dict[Any, tuple[str, ...]] = {}
    for v, ws in (d.get("words") or {}).items():
        if v not in values:
            _fail(src, f"{where}.words.{v}", f"not one of the values {values}")
        if not isinstance(ws, list) or not all(isinstance(w, str) and w.strip() for w in ws):
            _fail(src, f"{where}.words.{v}", f"expected a list of words, got {ws!r}")
        syn[v] = tuple(ws)
    seen: dict[str, str] = {}
    for v in values:
        for w in (v, *syn.get(v, ())):
            if seen.setdefault(w, v) != v:
                _fail(src, f"{where}.words", f"word {w!r} means both {seen[w]!r} and {v!r}")
    default = d.get("default")
    if default is not None and default not in values:
        _fail(src, f"{where}.default", f"{default!r} is not one of {values}")
    return dict(values=tuple(values), words=syn, default=default)


def _tuple_fields(src: str, where: str, d: dict) -> dict[str, Any]:
    size = d.get("size", [2, 3])
    size = [size] if isinstance(size, int) else size
    if not isinstance(size, list) or not size or not all(isinstance(n, int) and 1 <= n <= 6 for n in size):
        _fail(src, f"{where}.size", f"expected a count or a list of counts from 1 to 6, got {d.get('size')!r}")
    return dict(size=tuple(sorted(set(size))))


def _wire_fields(src: str, where: str, d: dict, typ: str) -> dict[str, Any]:
    """``wire`` and ``optional``, for the types a wire value can be typed for (WIRE_TYPE)."""
    wire = d.get("wire", "typed" if typ == "tuple" else "plain")
    if wire not in WIRE_FORMS:
        _fail(src, f"{where}.wire", f"{wire!r} is not allowed; allowed: {', '.join(WIRE_FORMS)}")
    if wire == "none" and (typ != "quantity" or "default" in d):
        _fail(src, f"{where}.wire", "decode-only ('none') is for a quantity without a default")
    optional = d.get("optional", False)
    if not isinstance(optional, bool):
        _fail(src, f"{where}.optional", f"expected true or false, got {optional!r}")
    return dict(wire=wire, optional=optional)


# What each parameter type reads from its YAML mapping, besides name, type, description, extract_as.
_TYPE_FIELDS = {
    "quantity": _quantity_fields,
    "bool": _bool_fields,
    "const": _const_fields,
    "place": lambda src, where, d: {},
    "enum": _enum_fields,
    "tuple": _tuple_fields,
}


def _parse_action(src: str, i: int, d: Any) -> Action:
    where = f"actions[{i}]"
    if not isinstance(d, dict):
        _fail(src, where, f"expected a mapping with name, description, params, got {d!r}")
    unknown = set(d) - _ACTION_KEYS
    if unknown:
        _fail(src, where, f"unknown key(s) {sorted(unknown)}; allowed: {sorted(_ACTION_KEYS)}")
    name = d.get("name")
    if not isinstance(name, str) or not name.isidentifier():
        _fail(src, f"{where}.name", f"expected an identifier such as move or go_to_goal, got {name!r}")
    where = f"actions[{i}] ({name})"
    params = d.get("params")
    if not isinstance(params, list):
        _fail(src, f"{where}.params", "expected a list of parameters")
    ps = tuple(_parse_param(src, f"{where}.params[{j}]", p) for j, p in enumerate(params))
    names = [p.name for p in ps]
    keys = [p.key for p in ps if p.said]
    for lst, what in ((names, "name"), (keys, "extract_as/name")):
        dup = {n for n in lst if lst.count(n) > 1}
        if dup:
            _fail(src, f"{where}.params", f"duplicate parameter {what} {sorted(dup)}")
    if "action" in keys:
        _fail(src, f"{where}.params", "'action' is reserved and cannot be a parameter key")
    one_of = tuple(d.get("one_of", ()))
    for n in one_of:
        if n not in names or next(p for p in ps if p.name == n).type != "quantity":
            _fail(src, f"{where}.one_of", f"{n!r} is not a quantity parameter; parameters: {names}")
    rate = d.get("rate")
    if rate is not None:
        if not isinstance(rate, dict) or set(rate) != {"target", "numerator", "denominator"}:
            _fail(src, f"{where}.rate", "expected {target, numerator, denominator} parameter names")
        for k, n in rate.items():
            if n not in names:
                _fail(src, f"{where}.rate.{k}", f"{n!r} is not a parameter; parameters: {names}")
            if next(p for p in ps if p.name == n).type != "quantity":
                _fail(src, f"{where}.rate.{k}", f"{n!r} is not a quantity")
        if next(p for p in ps if p.name == rate["target"]).wire == "none":
            _fail(src, f"{where}.rate.target", f"{rate['target']!r} is decode-only (wire: none): the wire lacks it")
    for p in ps:  # a decode-only value must reach the wire through the rate, or it is lost silently
        if p.wire == "none" and p.name not in (rate or {}).values():
            _fail(src, f"{where}.params", f"{p.name!r} is decode-only (wire: none) but no rate uses it")
    phrasing = _parse_action_phrasing(src, f"{where}.phrasing", d.get("phrasing") or {}, ps)
    return Action(name, str(d.get("description", "")), ps, one_of, rate, phrasing)


def _strings(src, where, v, need: str | None = None) -> list[str]:
    if not isinstance(v, list) or not v or not all(isinstance(s, str) and s.strip() for s in v):
        _fail(src, where, f"expected a non-empty list of strings, got {v!r}")
    if need is not None:
        bad = [s for s in v if need not in s]
        if bad:
            _fail(src, where, f"every entry must contain {need}; these do not: {bad}")
    return list(v)


def _bool_lists(src, where, v, ps, want: set, owner: str = "this action") -> dict:
    if not isinstance(v, dict):
        _fail(src, where, 'expected a mapping from bool parameter names to {"true": [...], "false": [...]}')
    out = {}
    for name, vals in v.items():
        if name not in {p.name for p in ps if p.type == "bool"}:
            _fail(src, f"{where}.{name}", f"not a bool parameter of {owner}")
        if not isinstance(vals, dict) or not {str(k).lower() for k in vals} <= want:
            _fail(src, f"{where}.{name}", 'expected keys "true" and/or "false"')
        out[name] = {str(k).lower() == "true": _strings(src, f"{where}.{name}.{k}", ws) for k, ws in vals.items()}
    return out


def _value_lists(src, where, v, ps) -> dict:
    """``words``: per bool parameter {"true": [...], "false": [...]}, per enum {value: [...]}."""
    if not isinstance(v, dict):
        _fail(src, where, "expected a mapping from bool or enum parameter names to their words")
    by_name = {p.name: p for p in ps}
    bools = {k: w for k, w in v.items() if k in by_name and by_name[k].type == "bool"}
    out = _bool_lists(src, where, bools, ps, {"true", "false"}) if bools else {}
    for name, vals in v.items():
        if name in bools:
            continue
        p = by_name.get(name)
        if p is None or p.type != "enum":
            _fail(src, f"{where}.{name}", "not a bool or enum parameter of this action")
        if not isinstance(vals, dict) or not set(map(str, vals)) <= set(p.values):
            _fail(src, f"{where}.{name}", f"expected a mapping from values {list(p.values)} to words")
        out[name] = {str(k): _strings(src, f"{where}.{name}.{k}", ws) for k, ws in vals.items()}
    return out


def _check_slots(src, where, tpl: str, by_name: dict) -> None:
    """Every slot of a ``say`` template names a parameter; its values are the parameter's."""
    if tpl.count("[") != tpl.count("]") or re.search(r"\[[^\]]*\[", tpl):
        _fail(src, where, f"unbalanced or nested [...] in {tpl!r}")
    for m in re.finditer(r"\{[^}]*\}", tpl):
        slot = SLOT.fullmatch(m.group(0))
        p = by_name.get(slot.group(1)) if slot else None
        if slot is None or p is None or not p.said:
            known = sorted(n for n, q in by_name.items() if q.said)
            _fail(src, where, f"slot {m.group(0)} names no parameter; known: {known}")
        values = (slot.group(2) or slot.group(3) or "").split("|")
        allowed = p.slot_values
        if values != [""] and not set(values) <= set(allowed):
            _fail(src, where, f"slot {m.group(0)}: {p.name} takes {list(allowed) or 'no listed values'}")


def _parse_action_phrasing(src: str, where: str, d: Any, ps: tuple[Param, ...]) -> dict:
    if not isinstance(d, dict):
        _fail(src, where, f"expected a mapping, got {d!r}")
    unknown = set(d) - _ACTION_PHRASING
    if unknown:
        _fail(src, where, f"unknown key(s) {sorted(unknown)}; allowed: {sorted(_ACTION_PHRASING)}")
    by_name = {p.name: p for p in ps}
    out: dict[str, Any] = {}
    for k in ("verbs", "manner", "place", "no_article", "nouns"):
        if k in d:
            out[k] = _strings(src, f"{where}.{k}", d[k], {"place": "{name}", "nouns": "{q}"}.get(k))
    places = [p.name for p in ps if p.type == "place"]
    only_place = places and all(p.type in ("place", "const") for p in ps)
    if "say" in d:  # a place action's templates all name its place (the original form)
        out["say"] = _strings(src, f"{where}.say", d["say"], "{" + places[0] + "}" if only_place else None)
        for i, tpl in enumerate(out["say"]):
            _check_slots(src, f"{where}.say[{i}]", tpl, by_name)
    if "value_verbs" in d:
        out["value_verbs"] = _bool_lists(src, f"{where}.value_verbs", d["value_verbs"], ps, {"true", "false"})
    if "words" in d:  # bool words keyed "true"/"false", enum words keyed by value
        out["words"] = _value_lists(src, f"{where}.words", d["words"], ps)
    quantity = {}
    for name, q in (d.get("quantity") or {}).items():
        w = f"{where}.quantity.{name}"
        if name not in by_name or by_name[name].type != "quantity":
            _fail(src, w, "not a quantity parameter of this action")
        if not isinstance(q, dict) or set(q) - {"typical", "say", "with"} or "typical" not in q:
            _fail(src, w, "expected {typical: [lo, hi], say: [...], with: {param: [...]}} (say optional)")
        typ = q.get("typical")
        if not (
            isinstance(typ, list)
            and len(typ) == 2
            and all(isinstance(x, (int, float)) for x in typ)
            and 0 < typ[0] < typ[1]
        ):
            _fail(src, f"{w}.typical", f"expected [lo, hi] with 0 < lo < hi, got {typ!r}")
        with_ = {}
        for other, says in (q.get("with") or {}).items():
            if other not in by_name:
                _fail(src, f"{w}.with.{other}", "not a parameter of this action")
            with_[other] = _strings(src, f"{w}.with.{other}", says, "{q}")
        quantity[name] = {
            "typical": tuple(map(float, typ)),
            "say": _strings(src, f"{w}.say", q.get("say", ["{q}"]), "{q}"),
            "with": with_,
        }
    if quantity:
        out["quantity"] = quantity
    idioms = []
    for i, idiom in enumerate(d.get("idioms") or []):
        w = f"{where}.idioms[{i}]"
        if (
            not isinstance(idiom, dict)
            or not {"say", "set"} <= set(idiom) <= {"say", "set", "then"}
            or not isinstance(idiom["set"], dict)
        ):
            _fail(src, w, "expected {say: [...], set: {param: value}, then: {action: {param: words}}}")
        for name in idiom["set"]:
            if name not in by_name:
                _fail(src, f"{w}.set.{name}", "not a parameter of this action")
        parsed = {"say": _strings(src, f"{w}.say", idiom["say"]), "set": dict(idiom["set"])}
        for j, tpl in enumerate(parsed["say"]):  # "{n}" is the idiom's count; other slots as in say
            _check_slots(src, f"{w}.say[{j}]", tpl.replace("{n}", ""), by_name)
        then = idiom.get("then")
        if then is not None:  # words the *next* step may use ("turn around and go the other way")
            if not isinstance(then, dict) or not all(isinstance(v, dict) for v in then.values()):
                _fail(src, f"{w}.then", 'expected {action: {bool param: {"true": [...], "false": [...]}}}')
            parsed["then"] = dict(then)  # checked against the other actions in _check_then
        idioms.append(parsed)
    if idioms:
        out["idioms"] = idioms
    says = [(f"{where}.say[{i}]", t) for i, t in enumerate(out.get("say", []))]
    says += [(f"{where}.idioms[{i}].say[{j}]", t) for i, d in enumerate(idioms) for j, t in enumerate(d["say"])]
    for w, tpl in says:  # a said quantity needs the range to say it in
        for m in SLOT.finditer(tpl.replace("{n}", "")):
            if by_name[m.group(1)].type == "quantity" and not m.group(3) and m.group(1) not in quantity:
                _fail(src, w, f"slot {m.group(0)} needs quantity.{m.group(1)}.typical")
    return out


def _check_then(src: str, acts: tuple[Action, ...]) -> None:
    """An idiom's ``then`` names another action and its bool words: parsed once all actions are."""
    by_name = {a.name: a for a in acts}
    for i, a in enumerate(acts):
        for j, idiom in enumerate(a.phrasing.get("idioms", [])):
            for other, words in idiom.get("then", {}).items():
                w = f"actions[{i}] ({a.name}).phrasing.idioms[{j}].then.{other}"
                if other not in by_name:
                    _fail(src, w, f"no such action; known: {sorted(by_name)}")
                idiom["then"][other] = _bool_lists(
                    src, w, words, by_name[other].params, {"true", "false"}, f"action {other!r}"
                )


def _check_outside(src: str, onto: Ontology) -> None:
    """The slots of an outside part: ``{absent}`` (a place the world lacks), ``{n}`` (a number) or
    a dimension this ontology has a phrased quantity of ("retract {length}"), said as that quantity
    is. Endings take none: measured on the arm, endings with drawn times ("stay like this for
    {time}") taught the model to drop a grip's own "for 10 seconds" (force rows 37 -> 30 of 43)."""
    have = {p.dimension for a in onto.actions if a.phrasing for p in a.params if p.type == "quantity"}
    for i, s in enumerate(onto.phrasing.get("outside", [])):
        bad = set(re.findall(r"\{([^}]*)\}", s)) - {"absent", "n", *have}
        if bad:
            allowed = ", ".join(["absent", "n", *sorted(have)])
            _fail(src, f"phrasing.outside[{i}]", f"{s!r}: unknown slot(s) {sorted(bad)}; allowed: {allowed}")


def _parse_top_phrasing(src: str, d: Any) -> dict:
    if not isinstance(d, dict):
        _fail(src, "phrasing", f"expected a mapping, got {d!r}")
    unknown = set(d) - _TOP_PHRASING
    if unknown:
        _fail(src, "phrasing", f"unknown key(s) {sorted(unknown)}; allowed: {sorted(_TOP_PHRASING)}")
    out: dict[str, Any] = {k: _strings(src, f"phrasing.{k}", v) for k, v in d.items() if k != "outside_share"}
    if "outside_share" in d:
        share = _number(src, "phrasing.outside_share", d["outside_share"], allow_none=False)
        if not 0 <= share <= 0.5:
            _fail(src, "phrasing.outside_share", f"expected a share from 0 to 0.5, got {share}")
        out["outside_share"] = share
    for key, mark in (("repeat", "{n}"), ("leave", "{place}")):
        for i, s in enumerate(out.get(key, [])):
            if mark not in s:
                _fail(src, f"phrasing.{key}[{i}]", f"{s!r} has no {mark}")
    for i, s in enumerate(out.get("misheard", [])):
        if s.count("|") != 1 or not all(s.split("|")):
            _fail(src, f"phrasing.misheard[{i}]", f"{s!r} is not 'word|as written'")
    return out


def ontology_path(ref: str | Path | None = None) -> Path:
    """The file of ontology ``ref``: a path, or the name of one the package ships
    (``ground_robot`` -> grammars/ground_robot.yaml inside the package); None is the default."""
    if ref is None:
        return DEFAULT_ONTOLOGY_PATH
    p = Path(ref)
    if isinstance(ref, str) and p.name == ref and not p.suffix and not p.exists():
        packaged = GRAMMARS_DIR / f"{ref}.yaml"
        if packaged.is_file():
            return packaged
        shipped = sorted(f.stem for f in GRAMMARS_DIR.glob("*.yaml"))
        raise OntologyError(f"{ref}: no such ontology file, and not one the package ships ({', '.join(shipped)})")
    return p


@lru_cache(maxsize=1)
def default_ontology() -> Ontology:
    """The packaged default ontology, loaded once (an Ontology is frozen, and the package's files
    do not change while it runs): for callers that check many commands against it."""
    return load_ontology()


def packaged_robots() -> list[str]:
    """The robots the package ships an ontology for (grammars/*.yaml): the names ``--robot`` takes."""
    return sorted(f.stem for f in GRAMMARS_DIR.glob("*.yaml"))


def load_ontology(path: str | Path | None = None) -> Ontology:
    """Load and validate an ontology file (YAML or JSON), given by path or packaged name
    (:func:`ontology_path`). Raises OntologyError naming file and field."""
    path = ontology_path(path)
    src = str(path)
    try:
        text = limits.read_text(path, "ontology", OntologyError)
    except FileNotFoundError:
        raise OntologyError(f"{src}: ontology file not found") from None
    except (OSError, UnicodeDecodeError) as e:
        raise OntologyError(f"{src}: cannot read ({e})") from None
    fmt = "JSON" if path.suffix == ".json" else "YAML"
    try:
        data = json.loads(text) if path.suffix == ".json" else load_yaml(text)
    except (yaml.YAMLError, ValueError) as e:  # JSONDecodeError, or an integer of over 4300 digits
        raise OntologyError(f"{src}: not valid {fmt} ({e})") from None
    except RecursionError:
        raise OntologyError(f"{src}: the {fmt} is nested too deeply to be an ontology") from None
    limits.check_tree(data, src, OntologyError)
    if not isinstance(data, dict):
        _fail(src, "top level", "expected a mapping with name, actions, ...")
    unknown = set(data) - _TOP_KEYS
    if unknown:
        _fail(src, "top level", f"unknown key(s) {sorted(unknown)}; allowed: {sorted(_TOP_KEYS)}")
    name = data.get("name")
    if not isinstance(name, str) or not name.strip():
        _fail(src, "name", f"expected a non-empty string, got {name!r}")
    actions = data.get("actions")
    if not isinstance(actions, list) or not actions:
        _fail(src, "actions", "expected a non-empty list of actions")
    acts = tuple(_parse_action(src, i, a) for i, a in enumerate(actions))
    dup = {a.name for a in acts if [b.name for b in acts].count(a.name) > 1}
    if dup:
        _fail(src, "actions", f"duplicate action name(s) {sorted(dup)}")
    world_ref = data.get("world", "default")
    if not isinstance(world_ref, str):
        _fail(src, "world", f"expected 'default', a packaged world's name or a path, got {world_ref!r}")
    simulator = data.get("simulator", "ground_robot")
    if simulator not in SIMULATORS:
        _fail(src, "simulator", f"expected one of {', '.join(SIMULATORS)}, got {simulator!r}")
    try:
        packaged = world_path(world_ref)
        world = load_world(
            None if world_ref == "default" else packaged if packaged != Path(world_ref) else path.parent / world_ref
        )
    except Exception as e:  # WorldError carries its own details
        _fail(src, "world", str(e))
    max_steps = data.get("max_steps", 8)
    if not isinstance(max_steps, int) or isinstance(max_steps, bool) or not 1 <= max_steps <= 64:
        _fail(src, "max_steps", f"expected an integer in 1..64, got {max_steps!r}")
    examples = []
    for i, ex in enumerate(data.get("examples") or []):
        if not isinstance(ex, dict) or not isinstance(ex.get("text"), str) or not isinstance(ex.get("steps"), list):
            _fail(src, f"examples[{i}]", "expected {text: str, steps: [...]}")
        examples.append(Example(ex["text"], tuple(ex["steps"])))
    instructions = data.get("instructions") or []
    if not isinstance(instructions, list) or not all(isinstance(s, str) for s in instructions):
        _fail(src, "instructions", "expected a list of strings")
    onto = Ontology(
        name,
        str(data.get("description", "")),
        acts,
        world,
        max_steps,
        tuple(examples),
        tuple(instructions),
        src,
        _parse_top_phrasing(src, data.get("phrasing") or {}),
        simulator,
    )
    _check_then(src, acts)
    _check_outside(src, onto)
    return onto  # its examples are checked against the grammar when it is compiled (compiler.py)
