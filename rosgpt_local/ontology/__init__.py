"""Ontology files: a robot's actions and their parameters, as YAML or JSON data.

An ontology is everything the translator knows about a robot. Loading validates it fully, so a
typo fails here with the file, the field and the allowed values, not later as a strange grammar:
the file's schema is pydantic models (spec.py, a parameter's mapping read by the model its
``type`` names), the records the package reads are frozen dataclasses (model.py), and how people
say things, for the training-data generator, is ``phrasing`` (phrasing.py).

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
from functools import lru_cache
from pathlib import Path

import yaml

from .. import limits
from ..errors import OntologyError
from ..package_data import data_path, load_yaml
from ..params import Param
from .model import Action, Example, Ontology
from .phrasing import OUTSIDE_SLOT, SLOT
from .spec import SIMULATORS, parse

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
    "SLOT",
    "OUTSIDE_SLOT",
]

GRAMMARS_DIR = data_path("grammars")  # packaged ontologies (package_data.py)
DEFAULT_ONTOLOGY_PATH = GRAMMARS_DIR / "ground_robot.yaml"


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
    return parse(data, path)  # its examples are checked against the grammar when compiled (compiler.py)
