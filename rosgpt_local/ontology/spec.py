"""The ontology file's schema: pydantic models, one per mapping, parameters a tagged union.

A parameter's mapping is read by the model its ``type`` names (``ParamSpec``, discriminated on
``type``, as xgrammar's structural tags are), so each type says its own keys and rules and
``build()`` makes the runtime ``params.Param`` that knows its grammar, conversion and check.
Rules across fields (a minimum over its maximum, a rate naming a decode-only parameter) are the
models' validators; rules across actions (an idiom's ``then``, outside parts' slots) are the
ontology's. ``parse`` returns the frozen ``Ontology``, or raises ``OntologyError`` with a line per
problem, each naming the file and the field (fields.explain).

    >>> from rosgpt_local.ontology.spec import OntologySpec
    >>> spec = OntologySpec.model_validate({"name": "lamp", "actions": [{"name": "dim", "params": [
    ...     {"name": "seconds", "type": "quantity", "dimension": "time", "maximum": 60}]}]})
    >>> p = spec.actions[0].action.param("seconds")
    >>> type(p).__name__, p.maximum, p.wire
    ('Quantity', 60.0, 'plain')
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any, ClassVar, Literal

from pydantic import AfterValidator, BeforeValidator, Field, PrivateAttr, ValidationError, model_validator

from ..errors import OntologyError
from ..params import PARAM_CLASSES, Param, Quantity
from ..units import DIMENSIONS
from ..world import World, load_world, world_path
from .fields import Identifier, Spec, Text, explain, keys_as_text, one_of, problem
from .model import Action, Example, Ontology
from .phrasing import ActionPhrasing, TopPhrasing, action_phrasing, check_outside, check_then

__all__ = [
    "ParamSpec",
    "QuantitySpec",
    "BoolSpec",
    "ConstSpec",
    "PlaceSpec",
    "EnumSpec",
    "TupleSpec",
    "ActionSpec",
    "OntologySpec",
    "SIMULATORS",
    "WIRE_FORMS",
    "parse",
]

SIMULATORS = ("ground_robot", "uav", "robotic_arm", "none")  # sim/simulate.py runs each
WIRE_FORMS = ("plain", "typed", "none")


class _ParamSpec(Spec):
    """What every parameter's mapping has."""

    type: str  # each type's model narrows it to its name: the union's tag
    name: Identifier
    """The wire key ("distance")."""
    description: Text = ""

    def build(self) -> Param:
        """The runtime parameter: this mapping's fields, in the class its type names."""
        kw = self.model_dump(exclude={"type"})
        kw.update(self._fields())
        return PARAM_CLASSES[self.type](**kw)

    def _fields(self) -> dict[str, Any]:
        return {}


class _Said(_ParamSpec):
    """A parameter the model writes (all but a const)."""

    extract_as: Identifier | None = None
    """Its key in the decoding grammar, where that differs from the wire's ("speed")."""


class _Wired(_Said):
    """A type whose wire value may be typed (params.WIRE_TYPE): ``wire`` and ``optional``."""

    default_wire: ClassVar[str] = "plain"
    decode_only: ClassVar[bool] = False  # "wire: none" allowed (a quantity a rate turns into another)
    wire: one_of(WIRE_FORMS) | None = None  # type: ignore[valid-type]
    """"plain" (the bare value), "typed" ({"type": ..., "value": ...}) or "none" (decode only)."""
    optional: bool = False
    """The wire key is left out when there is no value."""

    @model_validator(mode="after")
    def _decode_only(self) -> _Wired:
        if self.wire == "none" and (not self.decode_only or "default" in self.model_fields_set):
            raise problem("wire", "decode-only ('none') is for a quantity without a default")
        return self

    def _fields(self) -> dict[str, Any]:
        return {"wire": self.wire or self.default_wire}


class QuantitySpec(_Wired):
    """A number with a unit: the model writes it as the text says it ("2 feet")."""

    kind: ClassVar[str] = " for type quantity"
    decode_only: ClassVar[bool] = True
    type: Literal["quantity"]
    dimension: one_of(DIMENSIONS)  # type: ignore[valid-type]
    minimum: float | None = None
    maximum: float | None = None
    default: float | None = None
    unit: str = ""
    """The unit of its wire value and range, when not the dimension's base unit."""

    @model_validator(mode="after")
    def _range(self) -> QuantitySpec:
        lo, hi, default = self.minimum, self.maximum, self.default
        if lo is not None and hi is not None and lo > hi:
            raise problem("", f"minimum {float(lo)} exceeds maximum {float(hi)}")
        if default is not None and ((lo is not None and default < lo) or (hi is not None and default > hi)):
            raise problem("default", f"{float(default)} is outside [{_f(lo)}, {_f(hi)}]")
        units = DIMENSIONS[self.dimension]["units"]
        if self.unit and self.unit not in units:
            raise problem("unit", f"{self.unit!r} is not a unit of {self.dimension}; allowed: {', '.join(units)}")
        return self

    def _fields(self) -> dict[str, Any]:
        floats = {k: _f(getattr(self, k)) for k in ("minimum", "maximum", "default")}
        return {**super()._fields(), **floats}


def _f(v: float | None) -> float | None:
    return None if v is None else float(v)


class BoolSpec(_Said):
    """True or false, said with words ("left" / "right")."""

    kind: ClassVar[str] = " for type bool"
    type: Literal["bool"]
    default: bool
    words: Annotated[dict[str, list[str]], BeforeValidator(keys_as_text)]
    """``{"true": [...], "false": [...]}``: the words the model copies for each value."""

    @model_validator(mode="after")
    def _two_sides(self) -> BoolSpec:
        if {k.lower() for k in self.words} != {"true", "false"}:
            raise problem("words", 'expected a mapping with keys "true" and "false", each a list of words')
        for k, ws in self.words.items():
            if not ws or not all(w.strip() for w in ws):
                raise problem(f"words.{k}", f"expected a non-empty list of words, got {ws!r}")
        clash = {w for k, ws in self.words.items() if k.lower() == "true" for w in ws}
        clash &= {w for k, ws in self.words.items() if k.lower() == "false" for w in ws}
        if clash:
            raise problem("words", f"word(s) {sorted(clash)} mean both true and false")
        return self

    def _fields(self) -> dict[str, Any]:
        return {"words": {k.lower() == "true": tuple(ws) for k, ws in self.words.items()}}


def _scalar(v: Any) -> Any:
    if not isinstance(v, (str, int, float, bool)):
        raise problem("", f"expected a string, number or boolean, got {v!r}")
    return v


class ConstSpec(_ParamSpec):
    """A fixed wire value (ROSGPT's ``"unit": "meter"``); the model never writes it."""

    kind: ClassVar[str] = " for type const"
    type: Literal["const"]
    value: Annotated[Any, AfterValidator(_scalar)]


class PlaceSpec(_Said):
    """A named place of the robot's world; aliases accepted and canonicalised."""

    kind: ClassVar[str] = " for type place"
    type: Literal["place"]


class EnumSpec(_Wired):
    """One of ``values`` (a joint, a direction); ``words`` adds synonyms per value."""

    kind: ClassVar[str] = " for type enum"
    type: Literal["enum"]
    values: list[str]
    words: Annotated[dict[str, list[str]], BeforeValidator(keys_as_text)] = Field(default_factory=dict)
    default: str | None = None

    @model_validator(mode="after")
    def _values(self) -> EnumSpec:
        values = self.values
        if not values or not all(v.strip() for v in values):
            raise problem("values", f"expected a non-empty list of strings, got {values!r}")
        if len(set(values)) != len(values):
            raise problem("values", f"duplicate value(s) in {values!r}")
        seen: dict[str, str] = {}
        for v, ws in self.words.items():
            if v not in values:
                raise problem(f"words.{v}", f"not one of the values {values}")
            if not all(w.strip() for w in ws):
                raise problem(f"words.{v}", f"expected a list of words, got {ws!r}")
        for v in values:
            for w in (v, *self.words.get(v, ())):
                if seen.setdefault(w, v) != v:
                    raise problem("words", f"word {w!r} means both {seen[w]!r} and {v!r}")
        if self.default is not None and self.default not in values:
            raise problem("default", f"{self.default!r} is not one of {values}")
        return self

    def _fields(self) -> dict[str, Any]:
        words = {v: tuple(ws) for v, ws in self.words.items()}
        return {**super()._fields(), "values": tuple(self.values), "words": words}


def _sizes(v: Any) -> tuple[int, ...]:
    size = [v] if isinstance(v, int) and not isinstance(v, bool) else v
    ok = isinstance(size, list) and size and all(isinstance(n, int) and not isinstance(n, bool) for n in size)
    if not ok or not all(1 <= n <= 6 for n in size):
        raise problem("", f"expected a count or a list of counts from 1 to 6, got {v!r}")
    return tuple(sorted(set(size)))


class TupleSpec(_Wired):
    """Numbers in parentheses ("(40.71, -74.0, 100)"): coordinates."""

    kind: ClassVar[str] = " for type tuple"
    default_wire: ClassVar[str] = "typed"
    type: Literal["tuple"]
    size: Annotated[Any, AfterValidator(_sizes)] = (2, 3)
    """How many numbers: a count or a list of counts, each 1 to 6."""


ParamSpec = Annotated[
    QuantitySpec | BoolSpec | ConstSpec | PlaceSpec | EnumSpec | TupleSpec, Field(discriminator="type")
]


class RateSpec(Spec):
    """``target = numerator / denominator`` (duration = distance / speed), by parameter name."""

    target: str
    numerator: str
    denominator: str


class ActionSpec(Spec):
    """An action: its parameters and how people say it."""

    name: Identifier
    description: Text = ""
    params: list[ParamSpec]
    one_of: list[str] = Field(default_factory=list)
    """Quantities of which the text gives one (a move by distance or by time)."""
    rate: RateSpec | None = None
    phrasing: ActionPhrasing | None = None
    _action: Action = PrivateAttr()

    @model_validator(mode="after")
    def _consistent(self) -> ActionSpec:
        ps = tuple(p.build() for p in self.params)
        names, keys = [p.name for p in ps], [p.key for p in ps if p.said]
        for lst, what in ((names, "name"), (keys, "extract_as/name")):
            dup = {n for n in lst if lst.count(n) > 1}
            if dup:
                raise problem("params", f"duplicate parameter {what} {sorted(dup)}")
        if "action" in keys:
            raise problem("params", "'action' is reserved and cannot be a parameter key")
        by_name = {p.name: p for p in ps}
        for n in self.one_of:
            if not isinstance(by_name.get(n), Quantity):
                raise problem("one_of", f"{n!r} is not a quantity parameter; parameters: {names}")
        self._check_rate(by_name)
        phrasing = action_phrasing(self.phrasing, ps)
        rate = self.rate.model_dump() if self.rate else None
        self._action = Action(self.name, self.description, ps, tuple(self.one_of), rate, phrasing)
        return self

    def _check_rate(self, by_name: dict[str, Param]) -> None:
        rate = self.rate.model_dump() if self.rate else {}
        for k, n in rate.items():
            if n not in by_name:
                raise problem(f"rate.{k}", f"{n!r} is not a parameter; parameters: {list(by_name)}")
            if not isinstance(by_name[n], Quantity):
                raise problem(f"rate.{k}", f"{n!r} is not a quantity")
        if rate and by_name[rate["target"]].wire == "none":
            raise problem("rate.target", f"{rate['target']!r} is decode-only (wire: none): the wire lacks it")
        for p in by_name.values():  # a decode-only value must reach the wire through the rate, or it is lost
            if p.wire == "none" and p.name not in rate.values():
                raise problem("params", f"{p.name!r} is decode-only (wire: none) but no rate uses it")

    @property
    def action(self) -> Action:
        return self._action


class ExampleSpec(Spec):
    """A command and the steps it means: the prompt's few-shot examples, checked when compiled."""

    text: str
    steps: list[Any]


def _steps_range(v: int) -> int:
    if not 1 <= v <= 64:
        raise problem("", f"expected an integer in 1..64, got {v!r}")
    return v


def _nonblank(v: str) -> str:
    if not v.strip():
        raise problem("", f"expected a non-empty string, got {v!r}")
    return v


class OntologySpec(Spec):
    """An ontology file."""

    name: Annotated[str, AfterValidator(_nonblank)]
    description: Text = ""
    world: str = "default"
    """"default", a packaged world's name, or a world file's path (relative to this file)."""
    simulator: one_of(SIMULATORS) = "ground_robot"  # type: ignore[valid-type]
    """Which simulated robot executes its commands (sim/simulate.py); "none" runs nothing."""
    max_steps: Annotated[int, AfterValidator(_steps_range)] = 8
    actions: Annotated[list[ActionSpec], Field(min_length=1)]
    examples: list[ExampleSpec] | None = None
    instructions: list[str] | None = None
    phrasing: TopPhrasing | None = None

    @model_validator(mode="after")
    def _across_actions(self) -> OntologySpec:
        acts = [a.action for a in self.actions]
        names = [a.name for a in acts]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise problem("actions", f"duplicate action name(s) {sorted(dup)}")
        check_then(acts)
        check_outside((self.phrasing.outside if self.phrasing else None) or [], acts)
        return self


def _param_types() -> str:
    return ", ".join(PARAM_CLASSES)


def _world(spec: OntologySpec, path: Path, src: str) -> World:
    try:
        ref, packaged = spec.world, world_path(spec.world)
        return load_world(None if ref == "default" else packaged if packaged != Path(ref) else path.parent / ref)
    except Exception as e:  # WorldError carries its own details
        raise OntologyError(f"{src}: world: {e}") from None


def parse(data: Any, path: Path) -> Ontology:
    """The ontology ``data`` (the file at ``path``, parsed) describes; OntologyError if it is not one."""
    src = str(path)
    if not isinstance(data, dict):
        raise OntologyError(f"{src}: top level: expected a mapping with name, actions, ...")
    try:
        spec = OntologySpec.model_validate(data)
    except ValidationError as e:
        raise OntologyError(explain(e, src, data, _param_types)) from None
    top = spec.phrasing.as_dict(list(data.get("phrasing") or {})) if spec.phrasing else {}
    examples = tuple(Example(ex.text, tuple(ex.steps)) for ex in spec.examples or [])
    acts = tuple(a.action for a in spec.actions)
    world = _world(spec, path, src)
    return Ontology(
        spec.name,
        spec.description,
        acts,
        world,
        spec.max_steps,
        examples,
        tuple(spec.instructions or []),
        src,
        top,
        spec.simulator,
    )
