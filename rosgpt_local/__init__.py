"""rosgpt_local: offline natural language -> ROSGPT robot commands, forced by a grammar compiled
from the robot's ontology, executed on a simulated robot.

Importing this package is cheap: torch and transformers load only when a Translator is built.
"""

from .compiler import CompiledOntology, compile_file, compile_ontology
from .errors import (InputError, ModelError, ModelNotFoundError, OntologyError, PlanError,
                     RosgptLocalError, WorldError)
from .ontology import Ontology, load_ontology
from .translator import MODES, Translation, Translator
from .world import Place, World, load_world

__all__ = [
    "Translator", "Translation", "MODES",
    "Ontology", "load_ontology", "CompiledOntology", "compile_ontology", "compile_file",
    "World", "Place", "load_world",
    "RosgptLocalError", "OntologyError", "WorldError", "ModelError", "ModelNotFoundError",
    "InputError", "PlanError",
]
__version__ = "0.1.0"
