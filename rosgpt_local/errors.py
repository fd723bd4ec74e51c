"""The one exception root of rosgpt_local, and its hierarchy.

    RosgptLocalError                  every error this package raises on purpose
    ├── OntologyError                 a malformed ontology file (names file, field, allowed values)
    ├── WorldError                    a malformed world (house) file
    ├── ModelError                    the model could not be loaded or run
    │   └── ModelNotFoundError        unknown model name / missing weights (says how to install)
    ├── InputError                    bad user text: empty, too long, unknown mode
    ├── PlanError                     a malformed command list or plan file
    └── Cancelled                     work stopped because its request timed out or its client left

Catch ``RosgptLocalError`` to handle anything the package reports as a user-facing
problem; anything else escaping is a bug.
"""

from __future__ import annotations

__all__ = [
    "RosgptLocalError",
    "OntologyError",
    "WorldError",
    "ModelError",
    "ModelNotFoundError",
    "InputError",
    "PlanError",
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
    """The text (or mode) given to the translator is unusable."""


class PlanError(RosgptLocalError):
    """A command list or plan file is malformed."""


class Cancelled(RosgptLocalError):
    """The work was stopped at a safe point (between clauses, at a simulation step) because the
    request it served timed out or its client went away (cancel.py)."""
