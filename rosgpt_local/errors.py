"""The one exception root of rosgpt_local, and its hierarchy.

    RosgptLocalError                  every error this package raises on purpose
    ├── OntologyError                 a malformed ontology file (names file, field, allowed values)
    ├── WorldError                    a malformed world (house) file
    ├── ModelError                    the model could not be loaded or run
    │   └── ModelNotFoundError        unknown model name / missing weights (says how to install)
    ├── InputError                    bad user input: empty text, unknown mode, a bad option
    │   └── TextTooLong               a text over the limit (HTTP 413, not 422)
    ├── MissingExtraError             an optional dependency is not installed (names the extra)
    ├── PlanError                     a malformed command list or plan file
    │   └── CommandRejected           one command breaks the ontology (the step is "rejected")
    ├── StepError                     a step could not be carried out; the report says how
    │   ├── Blocked                   wall contact, no progress, stale odometry ("blocked")
    │   ├── StepTimeout               the step, or the plan's time budget, ran out ("timeout")
    │   └── NoPathError               no collision-free path to the goal ("blocked")
    ├── ServiceError                  the model service could not take or finish a request
    │   ├── NotReady                  the model is loading or failed to load (HTTP 503)
    │   ├── Busy                      the queue is full or would not drain in time (HTTP 503)
    │   ├── TimedOut                  no result within the timeout (HTTP 504)
    │   └── ClientGone                the client disconnected first (HTTP 499, logged)
    └── Cancelled                     work stopped because its request timed out or its client left

Catch ``RosgptLocalError`` to handle anything the package reports as a user-facing
problem; anything else escaping is a bug. The executor turns ``CommandRejected`` and every
``StepError`` into a step status of its report; they reach a caller only from a "run" that
raises them itself (``sim.executor.Run``).
"""

from __future__ import annotations

__all__ = [
    "RosgptLocalError",
    "OntologyError",
    "WorldError",
    "ModelError",
    "ModelNotFoundError",
    "InputError",
    "TextTooLong",
    "MissingExtraError",
    "PlanError",
    "CommandRejected",
    "StepError",
    "Blocked",
    "StepTimeout",
    "NoPathError",
    "ServiceError",
    "NotReady",
    "Busy",
    "TimedOut",
    "ClientGone",
    "Cancelled",
]


class RosgptLocalError(Exception):
    """Root of every error rosgpt_local raises on purpose."""


class OntologyError(RosgptLocalError):
    """An ontology file is malformed; the message names the file, the field and what is allowed."""


class WorldError(RosgptLocalError):
    """A world file is malformed or a place is unknown."""


class ModelError(RosgptLocalError):
    """The language model could not be loaded or failed while generating."""


class ModelNotFoundError(ModelError):
    """The requested model is unknown or its weights are not installed."""


class InputError(RosgptLocalError):
    """The text (or mode, or an option) given by the user is unusable."""


class TextTooLong(InputError):
    """The text is longer than the translator accepts (``translator.MAX_TEXT_CHARS``)."""


class MissingExtraError(RosgptLocalError):
    """An optional dependency is missing; the message names the extra that provides it."""


class PlanError(RosgptLocalError):
    """A command list or plan file is malformed."""


class CommandRejected(PlanError):
    """One command of a plan breaks the ontology; the message names the command and field."""


class StepError(RosgptLocalError):
    """A step of a plan could not be carried out."""


class Blocked(StepError):
    """The robot touched a wall, made no progress, or lost its odometry: it stopped."""


class StepTimeout(StepError):
    """The step ran past its timeout, or the plan's simulated-time budget ran out."""


class NoPathError(StepError):
    """The planner found no collision-free path (or the start or goal is in a wall)."""


class ServiceError(RosgptLocalError):
    """The model service (service/worker.py) could not take or finish a request."""


class NotReady(ServiceError):
    """The model is still loading, or failed to load."""


class Busy(ServiceError):
    """The queue is full, or its expected wait is longer than the timeout."""


class TimedOut(ServiceError):
    """The request waited or ran longer than the timeout."""


class ClientGone(ServiceError):
    """The client disconnected before its result was ready."""


class Cancelled(RosgptLocalError):
    """The work was stopped at a safe point (between clauses, at a simulation step) because the
    request it served timed out or its client went away (cancel.py)."""
