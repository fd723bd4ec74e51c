"""Compile an ontology into pydantic models and JSON Schemas: the wire format and the grammar.

Two schemas come out of one ontology:

* the **wire schema** — ROSGPT's JSON, what a robot receives:
  ``{"action": "move", "params": {"linear_speed": 0.5, "distance": 1.0, "is_forward": true, "unit": "meter"}}``
* the **decoding schema** — what the model is constrained to write. It is flat and copy-friendly:
  ``{"action": "move", "direction": "forward", "distance": "1 meter", "duration": null, "speed": null}``.
  Quantities are strings "NUMBER UNIT" as the sentence wrote them, booleans are the words people use
  (left/right/forward/back), places include aliases. ``convert.py`` turns one into the other.

Why two: a 135M model copies "20 km per hour" reliably but computes 5.56 m/s badly; the grammar makes
it copy and deterministic code converts (measured in benchmarks/).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    TypeAdapter,
    ValidationError,
    create_model,
    model_validator,
)

from .errors import OntologyError
from .ontology import Action, Ontology, load_ontology
from .params import tuple_regex

__all__ = ["CompiledOntology", "compile_ontology", "compile_file", "schema_paths", "stale_schemas", "tuple_regex"]


def _lit(values):
    return Literal[tuple(values)]


def _decode_step_model(action: Action, onto: Ontology) -> type[BaseModel]:
    fields: dict[str, Any] = {"action": (_lit([action.name]), ...)}
    for p in action.params:
        if p.said:
            fields[p.key] = (p.decode_type(onto.world), Field(..., description=p.description or None))
    return create_model(f"Decode_{action.name}", __config__=ConfigDict(extra="forbid"), **fields)


def _wire_models(action: Action, onto: Ontology) -> type[BaseModel]:
    fields: dict[str, Any] = {p.name: p.wire_field(action, onto.world) for p in action.wire_params}
    one_of = action.one_of

    class _Base(BaseModel):
        model_config = ConfigDict(extra="forbid")

        @model_validator(mode="after")
        def _one_of(self):
            if one_of and all(getattr(self, n) is None for n in one_of):
                raise ValueError(f"{action.name}: at least one of {list(one_of)} must be given")
            return self

    params = create_model(f"{action.name}_params", __base__=_Base, **fields)
    return create_model(
        f"{action.name}_command",
        __config__=ConfigDict(extra="forbid"),
        action=(_lit([action.name]), ...),
        params=(params, ...),
    )


@dataclass
class CompiledOntology:
    """The products of compiling one ontology; build with :func:`compile_ontology` (cached)."""

    ontology: Ontology
    decode_models: dict[str, type[BaseModel]]
    wire_models: dict[str, type[BaseModel]]

    def __post_init__(self):
        n = self.ontology.max_steps
        dec = Union[tuple(self.decode_models.values())]  # noqa: UP007 - a union of a runtime tuple
        wire = Union[tuple(self.wire_models.values())]  # noqa: UP007 - same
        self._decode_adapter = TypeAdapter(Annotated[list[dec], Field(max_length=n)])
        self._wire_adapter = TypeAdapter(Annotated[list[wire], Field(max_length=n)])

    def decode_schema(self) -> dict:
        """JSON Schema of the grammar the model decodes (a list of flat steps)."""
        s = self._decode_adapter.json_schema()
        s["title"] = f"{self.ontology.name} decoding grammar"
        return s

    def wire_schema(self) -> dict:
        """JSON Schema of ROSGPT's command list for this ontology."""
        s = self._wire_adapter.json_schema()
        s["title"] = f"{self.ontology.name} command list (ROSGPT format)"
        return s

    def validate_decoded(self, data: Any) -> list:
        """Validate model output in the decoding format; raises pydantic.ValidationError."""
        return self._decode_adapter.validate_python(data)

    def validate_wire(self, data: Any) -> list:
        """Validate a ROSGPT command list; raises pydantic.ValidationError."""
        return self._wire_adapter.validate_python(data)

    def decode_schema_json(self) -> str:
        return json.dumps(self.decode_schema(), separators=(",", ":"), sort_keys=False)


def compile_ontology(onto: Ontology) -> CompiledOntology:
    """Compile once per ontology object: the result is memoised on the (frozen) ontology.
    The ontology's examples must be valid in the decoding grammar (OntologyError otherwise): a
    stale example would teach the model a format the grammar then forbids."""
    cached = onto.__dict__.get("_compiled")
    if cached is None:
        cached = CompiledOntology(
            onto,
            {a.name: _decode_step_model(a, onto) for a in onto.actions},
            {a.name: _wire_models(a, onto) for a in onto.actions},
        )
        for i, ex in enumerate(onto.examples):
            try:
                cached.validate_decoded(list(ex.steps))
            except ValidationError as e:
                raise OntologyError(
                    f"{onto.source}: examples[{i}] ({ex.text!r}): does not match the decoding grammar: {e}"
                ) from None
        object.__setattr__(onto, "_compiled", cached)
    return cached


def schema_paths(ontology_path: str | Path) -> tuple[Path, Path]:
    """Where the checked-in schemas of an ontology live: NAME.schema.json, NAME.decode.schema.json."""
    p = Path(ontology_path)
    return p.with_suffix(".schema.json"), p.with_suffix(".decode.schema.json")


def _render(schema: dict) -> str:
    return json.dumps(schema, indent=2, ensure_ascii=False) + "\n"


def compile_file(ontology_path: str | Path) -> tuple[Path, Path]:
    """Compile an ontology file and write both schemas beside it; returns their paths."""
    onto = load_ontology(ontology_path)
    c = compile_ontology(onto)
    wire_p, dec_p = schema_paths(ontology_path)
    wire_p.write_text(_render(c.wire_schema()), encoding="utf-8")
    dec_p.write_text(_render(c.decode_schema()), encoding="utf-8")
    return wire_p, dec_p


def stale_schemas(ontology_path: str | Path) -> list[Path]:
    """The checked-in schema files that differ from what compiling the ontology now gives."""
    c = compile_ontology(load_ontology(ontology_path))
    stale = []
    for path, schema in zip(schema_paths(ontology_path), (c.wire_schema(), c.decode_schema()), strict=True):
        if not path.exists() or path.read_text(encoding="utf-8") != _render(schema):
            stale.append(path)
    return stale
