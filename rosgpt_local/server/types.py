"""The server's request and reply schemas, and the limits they state.

The OpenAPI document (/openapi.json) is written from these, so a client's generated code and the
fuzzing tests (tests/fuzz/) see the same constraints the server applies.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from ..ontology import packaged_robots
from ..translator import MAX_TEXT_CHARS, MODES, NONBLANK_PATTERN

__all__ = [
    "MAX_BODY_BYTES",
    "MAX_PLAN_COMMANDS",
    "TEXT_SCHEMA",
    "ROSGPT_REQUEST_BODY",
    "Dropped",
    "RosgptReply",
    "TranslateRequest",
    "ExecuteRequest",
]

MAX_BODY_BYTES = 64 * 1024  # a spoken command is ~100 bytes; a plan of 50 commands ~10 KB
MAX_PLAN_COMMANDS = 50


class Dropped(BaseModel):
    text: str = Field(description="the part of the text, as written")
    reason: str = Field(description="why it became no step: no such action, no such place, ...")


class RosgptReply(BaseModel):
    text: str = Field(
        description="the returned commands as a person reads them, one numbered line each, then a "
        "'Not done:' line per part of the text that became no step; never a step that is not in json"
    )
    json_: str = Field(
        alias="json",
        description="ROSGPT's field: the JSON text of one object, the command "
        'itself for one step, {"action": "sequence", "params": '
        "[...]} for several, the empty sequence for none or a failure",
    )
    commands: list | None = Field(None, description="the command list (null when the translation failed)")
    valid: bool
    status: str
    error: str | None = None
    latency_ms: float
    warnings: list[str] = []
    dropped: list[Dropped] = Field([], description="the parts of the text that became no step, and why")


# What translator.check_text accepts, said in the schema (documented, not enforced by pydantic:
# check_text enforces it, so that a text over the limit is 413 and the message is ours).
TEXT_SCHEMA = {"type": "string", "minLength": 1, "maxLength": MAX_TEXT_CHARS, "pattern": NONBLANK_PATTERN}
_MODE_SCHEMA = {
    "anyOf": [{"type": "string", "enum": list(MODES)}, {"type": "null"}],
    "description": "constrained (default) or free; null means the server's default",
}
# /rosgpt reads its body itself (a form, as ROSGPT's client sends, or JSON), so its schema is stated.
_ROBOT = {"type": "string", "enum": packaged_robots(), "description": "the robot to translate for (default: --robot)"}
# A form has no null; a JSON body's null robot is the default, as a JSON field left out is.
_TEXT_COMMAND = {
    "type": "object",
    "required": ["text_command"],
    "properties": {"text_command": TEXT_SCHEMA, "robot": _ROBOT},
}
_TEXT_COMMAND_JSON = {
    **_TEXT_COMMAND,
    "properties": {"text_command": TEXT_SCHEMA, "robot": {"anyOf": [_ROBOT, {"type": "null"}]}},
}
ROSGPT_REQUEST_BODY = {
    "requestBody": {
        "required": True,
        "content": {
            "application/x-www-form-urlencoded": {"schema": _TEXT_COMMAND},
            "application/json": {"schema": _TEXT_COMMAND_JSON},
        },
    }
}


def _schema(**props):
    """Replace pydantic's property schemas with these: the constraints the server applies."""

    def fix(s: dict) -> None:
        for name, sch in props.items():
            desc = s["properties"][name].get("description") or sch.get("description", "")
            s["properties"][name] = {**sch, "description": desc}

    return fix


def _robot_field(description: str):
    return Field(None, description=description, json_schema_extra={"enum": [*packaged_robots(), None]})


class TranslateRequest(BaseModel):
    model_config = ConfigDict(json_schema_extra=_schema(text=TEXT_SCHEMA, mode=_MODE_SCHEMA))
    text: str = Field(description=f"the command: at least one non-space character, at most {MAX_TEXT_CHARS}")
    mode: str | None = None
    robot: str | None = _robot_field(
        "the robot to translate for, on its own tuned model (GET /api/world lists them); default: the "
        "server's --robot. A robot's first request loads its model (seconds)"
    )


def _execute_schema(s: dict) -> None:
    _schema(commands={"type": "array", "maxItems": MAX_PLAN_COMMANDS}, text=TEXT_SCHEMA, mode=_MODE_SCHEMA)(s)
    s.update(oneOf=[{"required": ["commands"]}, {"required": ["text"]}])


class ExecuteRequest(BaseModel):
    """Exactly one of ``commands`` and ``text``."""

    model_config = ConfigDict(json_schema_extra=lambda s: _execute_schema(s))
    commands: list | None = Field(None, description=f"ROSGPT command list to run, at most {MAX_PLAN_COMMANDS}")
    text: str | None = Field(None, description="or a text to translate first")
    mode: str | None = None
    robot: str | None = _robot_field(  # as the server checks it (Served.robot)
        "a packaged robot whose simulator runs the commands, and that a text is translated for "
        "(GET /api/world lists them); default: the server's --robot"
    )
