"""Parameter types as a discriminated union: each type knows its own rules.

An ontology's parameter is one of ``Quantity``, ``Bool``, ``Enum``, ``Tuple``, ``Place`` and
``Const`` (``PARAM_CLASSES``, by the YAML's ``type``). Each one knows, for itself:

* ``decode_type``: what the model may write in the decoding grammar (``compiler.py``);
* ``wire_field``: its field in ROSGPT's wire schema (``compiler.py``);
* ``from_decoded`` / ``wire_value``: the conversion from what the model wrote (``convert.py``);
* ``required`` / ``check``: the executor's check of a wire value (``sim/executor.py``);
* ``prompt_line``: its line in the system prompt (``prompt.py``);
* ``describe``: how a wire value reads to a person (``wire.py``).

So a new type is one class here (and its YAML mapping in ``ontology/spec.py``), not a branch in every
module. The shared fields are the dataclass ``Param``; the YAML loader checks them.

    >>> from rosgpt_local import load_ontology
    >>> speed = load_ontology().action("move").param("linear_speed")
    >>> speed.type, speed.said, speed.from_decoded("36 km/h", None)
    ('quantity', True, 10.0)
    >>> speed.prompt_line(None)
    '"speed": a speed as the text says it, e.g. "2 meters per second", or null'
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Annotated, Any, ClassVar, Literal

from pydantic import ConfigDict, Field, StringConstraints, create_model

from .errors import CommandRejected, WorldError
from .units import DIMENSIONS, parse_quantity, quantity_regex

if TYPE_CHECKING:
    from .world import World

__all__ = [
    "Param",
    "Quantity",
    "Bool",
    "Enum",
    "Tuple",
    "Place",
    "Const",
    "PARAM_CLASSES",
    "WIRE_TYPE",
    "AMOUNTS",
    "tuple_regex",
    "round_number",
]

AMOUNTS = ("length", "angle", "time")  # dimensions that say how much a step does (not how fast)
_NUMBER = r"-?[0-9]+(?:\.[0-9]+)?"


def tuple_regex(size: tuple[int, ...]) -> str:
    """``(a, b[, c])``: ``size`` numbers in parentheses, as a text writes coordinates."""
    return "|".join(rf"\({_NUMBER}(?:, {_NUMBER}){{{n - 1}}}\)" for n in size)


def round_number(x: float) -> float | int:
    """4 decimals, and an int when whole: how the wire writes a number."""
    r = round(x, 4)
    return int(r) if r == int(r) else r


def _lit(values):
    return Literal[tuple(values)]


@dataclass(frozen=True)
class Param:
    """What every parameter has; a subclass per ``type`` adds its rules. Fields a type does not
    use keep their defaults (the YAML loader refuses them for that type)."""

    type: ClassVar[str] = ""
    said: ClassVar[bool] = True  # the model writes it (a const it never does)
    wire_tag: ClassVar[str | None] = None  # the "type" of ROSGPT's typed wire value, if it can be typed

    name: str
    description: str = ""
    dimension: str = ""  # a quantity's (units.DIMENSIONS); "" for other types
    minimum: float | None = None
    maximum: float | None = None
    default: Any = None
    optional: bool = False  # wire key omitted when no value (e.g. duration)
    value: Any = None  # const only
    words: dict[Any, tuple[str, ...]] = field(default_factory=dict)  # bool: True/False; enum: value -> synonyms
    extract_as: str | None = None  # key in the decoding grammar (default: name)
    values: tuple[str, ...] = ()  # enum only: the wire values
    size: tuple[int, ...] = ()  # tuple only: how many numbers it may have
    wire: str = "plain"  # "typed": {"type": WIRE_TYPE[type], "value": v} on the wire; "none": decode only
    unit: str = ""  # quantity only: the unit of its wire value and range ("" = the dimension's base)

    @property
    def key(self) -> str:
        return self.extract_as or self.name

    @property
    def unit_factor(self) -> float:
        """Base units per wire unit (100 cm -> 1 m: 0.01); 1 for the base unit."""
        return float(DIMENSIONS[self.dimension]["units"][self.unit]) if self.unit else 1.0

    @property
    def unit_symbol(self) -> str:
        return self.unit or DIMENSIONS[self.dimension]["symbol"]

    @property
    def value_words(self) -> tuple[str, ...]:
        """Words the model may write for a value (bool and enum); () for the others."""
        return ()

    @property
    def slot_values(self) -> tuple[str, ...]:
        """What a phrasing slot may fix it to ("{direction:up|down}", "{is_forward=true}")."""
        return ()

    def slot_word(self, value: str) -> str:
        """What the model writes for a slot's fixed value ("{is_forward=true}" -> "forward")."""
        raise ValueError(f"{self.name}: a {self.type} takes no fixed slot value")

    # -- the decoding grammar and the wire schema ------------------------------------------------
    def decode_type(self, world: World) -> Any:
        raise NotImplementedError

    def wire_type(self, action, world: World) -> Any:
        """The wire value's type, typed as ROSGPT's structure writes it where ``wire: typed``."""
        raise NotImplementedError

    def wire_field(self, action, world: World) -> tuple[Any, Any]:
        """(annotation, Field) of its wire schema field: required, or null and left out if optional."""
        typ, desc = self.wire_type(action, world), self.description or None
        if self.optional:
            return typ | None, Field(None, description=desc)
        return typ, Field(..., description=desc)

    def _typed(self, action, value_type: Any) -> Any:
        """ROSGPT's typed wire value: {"type": "float" | "str" | "tuple", "value": ...}."""
        if self.wire != "typed":
            return value_type
        return create_model(
            f"Typed_{action.name}_{self.name}",
            __config__=ConfigDict(extra="forbid"),
            type=(_lit([self.wire_tag]), ...),
            value=(value_type, ...),
        )

    # -- conversion: decoded step -> wire --------------------------------------------------------
    def from_decoded(self, said, world: World) -> Any:
        """The value for what the model wrote (``said``; None where it wrote null)."""
        raise NotImplementedError

    def clamp(self, v) -> tuple[Any, str | None]:
        """The value inside the ontology's range, and what was clamped (a number type only)."""
        return v, None

    def wire_value(self, v) -> Any:
        return {"type": self.wire_tag, "value": v} if self.wire == "typed" and v is not None else v

    # -- the executor's check of a wire command --------------------------------------------------
    def required(self, action, strict: bool) -> bool:
        """Whether a command must carry it: strict wants all but optional ones and one_of members."""
        return strict and not self.optional and self.name not in action.one_of

    def check(self, where: str, v, present: bool, action, world: World, strict: bool) -> dict[str, Any]:
        """Raise CommandRejected for a bad value ``v`` (``present``: the command has the key);
        return the entries it adds to the normalised params (a default, the resolved place)."""
        return {}

    def defaulted(self, v, action) -> bool:
        """Whether ``check`` filled in the ontology's default for ``v`` (a speed; said in a warning)."""
        return False

    def unwrap(self, where: str, v) -> tuple[Any, bool]:
        """(the value of ROSGPT's typed form {"type", "value"}, checked; True), or (``v``, False)."""
        if self.wire_tag is None or not isinstance(v, dict):
            return v, False
        if set(v) - {"type", "value"} or v.get("type", self.wire_tag) != self.wire_tag:
            want = f"{{'type': {self.wire_tag!r}, 'value': ...}}"
            raise CommandRejected(f"{where}: {self.name} must be {want}, got {v!r}")
        return v.get("value"), True

    # -- for people and for the model ------------------------------------------------------------
    def prompt_line(self, world: World) -> str:
        raise NotImplementedError

    def describe(self, v, label: str, world: World) -> tuple[str | None, str | None]:
        """(word for the head, "label value" for the rest) of a wire value, as it reads."""
        if self.wire == "typed" and isinstance(v, dict):
            v = v.get("value")
            return None, f"{label} {v:g}{self._unit_suffix}" if isinstance(v, (int, float)) else f"{label} {v}"
        return None, f"{label} {v}"

    _unit_suffix = ""


def _langs(world) -> tuple[str, ...]:
    """The languages a world's model reads (``World.langs``); English without a world."""
    return world.langs if world is not None else ("en",)


@dataclass(frozen=True)
class Quantity(Param):
    """A number with a unit; the model copies it as the text says it ("20 km per hour")."""

    type: ClassVar[str] = "quantity"
    wire_tag: ClassVar[str | None] = "float"

    def decode_type(self, world):
        pattern = quantity_regex(self.dimension, _langs(world))  # English alone unless the model reads more
        return Annotated[str, StringConstraints(pattern=f"^{pattern}$")] | None

    def wire_type(self, action, world):
        return self._typed(action, Annotated[float, Field(ge=self.minimum, le=self.maximum)])

    def wire_field(self, action, world):
        if not self.optional and self.name in action.one_of:  # null allowed, the key required
            return self.wire_type(action, world) | None, Field(..., description=self.description or None)
        return super().wire_field(action, world)

    def from_decoded(self, said, world):
        return None if said is None else parse_quantity(said, self.dimension, _langs(world)) / self.unit_factor

    def clamp(self, v):
        if v is None:
            return v, None
        lo, hi = self.minimum, self.maximum
        clamped = min(max(v, lo if lo is not None else v), hi if hi is not None else v)
        note = None
        if clamped != v:
            note = (
                f"{self.name} {round_number(v)} is outside the ontology range [{lo}, {hi}]; "
                f"clamped to {round_number(clamped)}"
            )
        return round_number(clamped), note

    def check(self, where, v, present, action, world, strict):
        if v is not None:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise CommandRejected(f"{where}: {self.name} must be a non-negative number, got {v!r}")
            if self.maximum is not None and v > self.maximum and (strict or self.dimension in AMOUNTS):
                raise CommandRejected(f"{where}: {self.name} {v:g} is above the ontology's maximum {self.maximum:g}")
            if strict and self.minimum is not None and v < self.minimum:
                raise CommandRejected(f"{where}: {self.name} {v:g} is below the ontology's minimum {self.minimum:g}")
            return {}
        if self.defaulted(v, action):
            return {self.name: float(self.default)}  # a speed left null or out: the ontology's default
        return {}

    def defaulted(self, v, action):
        unsaid = v is None and self.name not in action.one_of
        return unsaid and self.default is not None and self.dimension not in AMOUNTS

    def prompt_line(self, world):
        units = list(DIMENSIONS[self.dimension]["units"])[:3]
        return f'"{self.key}": a {self.dimension.replace("_", " ")} as the text says it, e.g. "2 {units[0]}", or null'

    @property
    def _unit_suffix(self) -> str:  # type: ignore[override]
        return f" {self.unit_symbol}"

    def describe(self, v, label, world):
        if self.wire == "typed" and isinstance(v, dict):
            return super().describe(v, label, world)
        return None, f"{label} {v:g} {self.unit_symbol}"


@dataclass(frozen=True)
class Bool(Param):
    """A yes/no the text says in words (left/right, forward/back): ``words`` maps True and False."""

    type: ClassVar[str] = "bool"

    @property
    def value_words(self):
        return tuple(w for ws in (self.words[True], self.words[False]) for w in ws)

    @property
    def slot_values(self):
        return ("true", "false")

    def slot_word(self, value):
        return self.words[value == "true"][0]

    def decode_type(self, world):
        return _lit(self.value_words) | None

    def wire_type(self, action, world):
        return bool

    def from_decoded(self, said, world):
        return self.default if said is None else said in self.words[True]

    def required(self, action, strict):
        return True

    def check(self, where, v, present, action, world, strict):
        if not isinstance(v, bool):
            raise CommandRejected(f"{where}: {self.name} must be true or false, got {v!r}")
        return {}

    def prompt_line(self, world):
        return f'"{self.key}": one of {", ".join(self.words[True] + self.words[False])}, or null'

    def describe(self, v, label, world):
        if self.words.get(bool(v)):
            return self.words[bool(v)][0], None
        return super().describe(v, label, world)


@dataclass(frozen=True)
class Enum(Param):
    """One of ``values`` (or a synonym from ``words``, which the model may write instead)."""

    type: ClassVar[str] = "enum"
    wire_tag: ClassVar[str | None] = "str"

    def enum_word(self, word: str) -> str:
        """The enum value a decoded word stands for (a value, or one of its synonyms)."""
        if word in self.values:
            return word
        return next(v for v, ws in self.words.items() if word in ws)

    @property
    def enum_words(self) -> list[str]:
        """Every word the grammar lets the model write for this enum: the values, then synonyms."""
        return [*self.values, *(w for v in self.values for w in self.words.get(v, ()) if w not in self.values)]

    @property
    def value_words(self):
        return tuple(self.enum_words)

    @property
    def slot_values(self):
        return self.values

    def slot_word(self, value):
        return value

    def decode_type(self, world):
        typ = _lit(self.enum_words)
        return typ | None if self.optional or self.default is not None else typ

    def wire_type(self, action, world):
        return self._typed(action, _lit(self.values))

    def from_decoded(self, said, world):
        return self.default if said is None else self.enum_word(said)

    def required(self, action, strict):
        return not self.optional and self.default is None or super().required(action, strict)

    def check(self, where, v, present, action, world, strict):
        if v is None:
            return {self.name: self.default} if self.default is not None else {}
        if v not in self.values:
            raise CommandRejected(f"{where}: {self.name} {v!r} is not allowed; allowed: {', '.join(self.values)}")
        return {}

    def prompt_line(self, world):
        nullable = ", or null" if self.optional or self.default is not None else ""
        return f'"{self.key}": one of {", ".join(self.enum_words)}{nullable}'


@dataclass(frozen=True)
class Tuple(Param):
    """Numbers in parentheses ("(40.71, -74.0, 120)"), copied from the text: coordinates."""

    type: ClassVar[str] = "tuple"
    wire_tag: ClassVar[str | None] = "tuple"

    def _pattern(self) -> Any:
        return Annotated[str, StringConstraints(pattern=f"^(?:{tuple_regex(self.size)})$")]

    def decode_type(self, world):
        return self._pattern() | None if self.optional else self._pattern()

    def wire_type(self, action, world):
        return self._typed(action, self._pattern())

    def from_decoded(self, said, world):
        if said is None:
            return None
        nums = [float(x) for x in said.strip("() ").split(",")]  # "(40.71280, -74.0060,100)"
        return "(" + ", ".join(str(round_number(x)) for x in nums) + ")"  # digits only, as the wire wants

    def required(self, action, strict):
        return not self.optional and self.default is None or super().required(action, strict)

    def check(self, where, v, present, action, world, strict):
        if v is None:
            return {self.name: self.default} if self.default is not None else {}
        if not isinstance(v, str) or not re.fullmatch(tuple_regex(self.size), v):
            raise CommandRejected(
                f"{where}: {self.name} must be {' or '.join(map(str, self.size))} numbers as '(a, b, ...)', got {v!r}"
            )
        return {}

    def prompt_line(self, world):
        n = " or ".join(str(k) for k in self.size)
        return f'"{self.key}": {n} numbers in parentheses as the text says them, e.g. "(40.7, -74.0, 100)"' + (
            ", or null" if self.optional else ""
        )


@dataclass(frozen=True)
class Place(Param):
    """A place of the world, by name or alias; the wire carries its id ({"type": "str", "value"})."""

    type: ClassVar[str] = "place"

    def decode_type(self, world):
        return _lit(world.all_place_words())

    def wire_type(self, action, world):
        return create_model(
            f"Place_{action.name}_{self.name}",
            __config__=ConfigDict(extra="forbid"),
            type=(_lit(["str"]), ...),
            value=(_lit(world.wire_values), ...),
        )

    def from_decoded(self, said, world):
        return {"type": "str", "value": world.wire_value(world.resolve(said))}

    def required(self, action, strict):
        return True

    def check(self, where, v, present, action, world, strict):
        name = v.get("value") if isinstance(v, dict) else v
        form = isinstance(v, dict) and not (set(v) - {"type", "value"}) and v.get("type", "str") == "str"
        if isinstance(v, dict) and not form or strict and not isinstance(v, dict):
            raise CommandRejected(f"{where}: location must be {{'type': 'str', 'value': PLACE}}, got {v!r}")
        if not isinstance(name, str):
            raise CommandRejected(f"{where}: location value must be a place name, got {name!r}")
        try:
            return {"place": world.resolve(name)}
        except WorldError as e:
            raise CommandRejected(f"{where}: {e}") from None

    def prompt_line(self, world):
        return f'"{self.key}": one of {", ".join(world.all_place_words())}'

    def describe(self, v, label, world):
        if not isinstance(v, dict):
            return super().describe(v, label, world)
        try:  # the place's name as people say it ("living room"), whatever id form the wire uses
            name = world.resolve(v.get("value")).name
        except WorldError:
            name = str(v.get("value"))
        return None, f"{label} {name}"


@dataclass(frozen=True)
class Const(Param):
    """A fixed value the wire always carries ("unit": "meter"); the model never writes it."""

    type: ClassVar[str] = "const"
    said: ClassVar[bool] = False

    def wire_type(self, action, world):
        return _lit([self.value])

    def from_decoded(self, said, world):
        return self.value

    def check(self, where, v, present, action, world, strict):
        if present and v != self.value:
            raise CommandRejected(f"{where}: {self.name} {v!r} is not allowed; allowed: {self.value!r}")
        return {}

    def describe(self, v, label, world):
        return None, None


PARAM_CLASSES: dict[str, type[Param]] = {c.type: c for c in (Quantity, Bool, Const, Place, Enum, Tuple)}
WIRE_TYPE = {t: c.wire_tag for t, c in PARAM_CLASSES.items() if c.wire_tag}  # the "type" of a typed wire value
