"""The field types an ontology file is written with, and how a refusal names its place.

Every mapping of the file is a pydantic model (``Spec``): no coercion (``"5"`` is not 5, ``true``
is not 1), an unknown key is refused with the keys allowed there. A rule that spans fields
raises ``problem(at, msg)``: ``at`` is the path below the model that holds the rule
("rate.target"), so the error still names the field. ``explain`` turns pydantic's errors into
the lines a person reads, the path written as the file is, with each listed item's name::

    ground_robot.yaml: actions[0] (move).params[1] (distance).dimension: 'volume' is not
    allowed; allowed: length, angle, time, speed, angular_speed, force
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Annotated, Any, ClassVar

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, ValidationError, model_validator
from pydantic_core import PydanticCustomError

__all__ = [
    "Spec",
    "problem",
    "explain",
    "Identifier",
    "Text",
    "Words",
    "words_with",
    "one_of",
    "keys_as_text",
    "MAX_LISTED",
]

MAX_LISTED = 10  # problems listed in one refusal; the rest are counted


def problem(at: str, msg: str) -> PydanticCustomError:
    """A refusal at ``at`` (a path below the model raising it, "" for the model itself)."""
    return PydanticCustomError("ontology", "{msg}", {"at": at, "msg": msg})


def _short(v: Any) -> str:
    r = repr(v)
    return r if len(r) <= 60 else r[:57] + "..."


class Spec(BaseModel):
    """A mapping of the ontology file: strict types, and only the keys its fields name."""

    model_config = ConfigDict(extra="forbid", strict=True, populate_by_name=False)
    kind: ClassVar[str] = ""  # said after unknown keys ("for type quantity"), where it helps

    @model_validator(mode="before")
    @classmethod
    def _known_keys(cls, data: Any) -> Any:
        if isinstance(data, dict):
            allowed = sorted(f.alias or n for n, f in cls.model_fields.items())
            unknown = sorted(str(k) for k in data if k not in allowed)
            if unknown:
                raise problem("", f"unknown key(s) {unknown}{cls.kind}; allowed: {allowed}")
        return data


def _identifier(v: str) -> str:
    if not v.isidentifier():
        raise problem("", f"expected an identifier (letters, digits, _), got {v!r}")
    return v


def _words(v: Any) -> Any:
    if not isinstance(v, list) or not v or not all(isinstance(s, str) and s.strip() for s in v):
        raise problem("", f"expected a non-empty list of strings, got {_short(v)}")
    return v


def _none_as_empty(v: Any) -> Any:
    return "" if v is None else v


Identifier = Annotated[str, AfterValidator(_identifier)]
Text = Annotated[str, BeforeValidator(_none_as_empty)]  # a description; null reads as ""
Words = Annotated[list[str], BeforeValidator(_words)]  # a non-empty list of non-blank strings


def words_with(mark: str) -> Any:
    """``Words`` of which every entry contains ``mark`` ("{q}": where the quantity is said)."""

    def check(v: list[str]) -> list[str]:
        bad = [s for s in v if mark not in s]
        if bad:
            raise problem("", f"every entry must contain {mark}; these do not: {bad}")
        return v

    return Annotated[Words, AfterValidator(check)]


def one_of(choices: Iterable[str]) -> Any:
    """A string that is one of ``choices``: refused with the list."""
    allowed = tuple(choices)

    def check(v: str) -> str:
        if v not in allowed:
            raise problem("", f"{v!r} is not allowed; allowed: {', '.join(allowed)}")
        return v

    return Annotated[str, AfterValidator(check)]


def keys_as_text(v: Any) -> Any:
    """A mapping's keys as text: YAML reads ``true:`` as a boolean key, ``1:`` as a number."""
    if not isinstance(v, dict):
        return v
    return {(str(k).lower() if isinstance(k, bool) else str(k)): x for k, x in v.items()}


_EXPECTED = {
    "string_type": "a string",
    "bool_type": "true or false",
    "int_type": "an integer",
    "float_type": "a number",
    "list_type": "a list",
    "dict_type": "a mapping",
    "model_type": "a mapping",
    "model_attributes_type": "a mapping",
}


def _path(loc: tuple, data: Any) -> str:
    """``loc`` as the file writes it: ``actions[0] (move).params[1] (distance).type``."""
    out, node = "", data
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
            node = node[part] if isinstance(node, list) and part < len(node) else None
            if isinstance(node, dict) and isinstance(node.get("name"), str):
                out += f" ({node['name']})"
        elif isinstance(node, dict) and part not in node and node.get("type") == part:
            continue  # the tag a parameter's type union adds: not a key of the file
        else:
            out += f".{part}" if out else str(part)
            node = node.get(part) if isinstance(node, dict) else None
    return out


def _line(err: Any, data: Any, tags: Callable[[], str]) -> str:
    kind, ctx, loc = err["type"], err.get("ctx") or {}, tuple(err["loc"])
    where = _path(loc, data)
    if kind == "ontology":
        where = ".".join(s for s in (where, ctx["at"]) if s).replace(".[", "[")
        return f"{where or 'top level'}: {ctx['msg']}"
    if kind in ("union_tag_invalid", "union_tag_not_found"):
        said = f"{ctx['tag']!r} is not allowed" if kind == "union_tag_invalid" else "required"
        return f"{where}.type: {said}; allowed: {tags()}"
    if kind == "missing":
        return f"{where}: required"
    if kind == "too_short":
        return f"{where}: expected a non-empty list"
    expected = _EXPECTED.get(kind)
    msg = f"expected {expected}, got {_short(err.get('input'))}" if expected else err["msg"]
    return f"{where or 'top level'}: {msg}"


def explain(e: ValidationError, src: str, data: Any, tags: Callable[[], str]) -> str:
    """The refusal for ``e``: one line per problem (the first ``MAX_LISTED``), each naming the
    file and the field. ``tags`` lists the parameter types, for a wrong or missing ``type``."""
    lines = list(dict.fromkeys(_line(err, data, tags) for err in e.errors()))
    if len(lines) == 1:
        return f"{src}: {lines[0]}"
    more = len(lines) - MAX_LISTED
    shown = [f"  {line}" for line in lines[:MAX_LISTED]] + ([f"  ... and {more} more"] if more > 0 else [])
    return f"{src}: {len(lines)} problems:\n" + "\n".join(shown)
