"""rosgpt_local: offline natural language -> ROSGPT robot commands, forced by a grammar compiled
from the robot's ontology, executed on a simulated robot.

Importing this package is cheap: torch and transformers load only when a Translator is built.
"""

from importlib.metadata import PackageNotFoundError as _PackageNotFoundError
from importlib.metadata import version as _version

from .compiler import CompiledOntology, compile_file, compile_ontology
from .errors import (
    Cancelled,
    CommandRejected,
    InputError,
    MissingExtraError,
    ModelError,
    ModelNotFoundError,
    OntologyError,
    PlanError,
    RosgptLocalError,
    StepError,
    TextTooLong,
    WorldError,
)
from .ontology import Ontology, load_ontology
from .translator import MODES, Translation, Translator
from .world import Place, World, load_world

__all__ = [
    "Translator",
    "Translation",
    "MODES",
    "Ontology",
    "load_ontology",
    "CompiledOntology",
    "compile_ontology",
    "compile_file",
    "World",
    "Place",
    "load_world",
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
    "Cancelled",
    "__version__",
]

try:  # one version: pyproject.toml's, read from the installed package's metadata
    __version__ = _version("rosgpt_local")
except _PackageNotFoundError:  # a source tree on sys.path that was never installed
    __version__ = "0+unknown"
