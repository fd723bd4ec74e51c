"""Where the data the package ships lives: ontologies (grammars/) and the model registry (models/).

    >>> from rosgpt_local.package_data import data_path
    >>> (data_path("grammars") / "ground_robot.yaml").is_file()
    True

The repository keeps ``grammars/`` and ``models/`` at its top level (they are the project's
face). ``rosgpt_local/grammars`` and ``rosgpt_local/models`` are symlinks to them, so in an
editable checkout and in an installed wheel (the build copies the files in: pyproject's
package-data) they sit at the same place inside the package, found through
``importlib.resources``, never through the source tree. Worlds live in the package itself.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

import yaml

from .errors import RosgptLocalError

__all__ = ["data_path", "load_yaml", "DATA_DIRS"]

DATA_DIRS = ("grammars", "models", "worlds")


def data_path(name: str) -> Path:
    """The directory of packaged data ``name`` (one of DATA_DIRS) as a file-system path."""
    if name not in DATA_DIRS:
        raise ValueError(f"unknown package data {name!r}; known: {', '.join(DATA_DIRS)}")
    p = files(__package__) / name
    # A zipped install would give a Traversable that is not a Path; we read these files with
    # ordinary I/O (and the model loader memory-maps them), so an unpacked install is required.
    if not isinstance(p, Path) or not p.is_dir():
        raise RosgptLocalError(
            f"the package's {name}/ data is missing ({p}); reinstall rosgpt_local from a wheel "
            "or a checkout (pip install .)"
        )
    return p


# libyaml's loader when PyYAML was built with it (the wheels are): the same objects as the pure
# Python one at ~1/12 of the time (the ground ontology: 5 ms, not 60), and a cold start reads
# the ontology and every registry entry.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(text: str):
    """``yaml.safe_load(text)``, faster. Nesting too deep to load is a RecursionError whichever
    loader runs: the Python one hits the interpreter's limit, libyaml refuses flow nesting past
    its own (1000 levels) with a ScannerError that callers would otherwise take for a typo."""
    try:
        return yaml.load(text, Loader=_LOADER)  # noqa: S506 - a safe loader
    except yaml.YAMLError as e:
        if "maximum nesting depth" in str(e):
            raise RecursionError(str(e).replace("\n", " ")) from None
        raise
