"""Optional dependencies: an import that an extra provides fails with one line naming the extra.

    >>> uvicorn = require("uvicorn", "serve")          # the module, or MissingExtraError:
    ... # serve needs the optional package 'uvicorn': pip install 'rosgpt_local[server]'

``EXTRAS`` mirrors pyproject.toml's ``[project.optional-dependencies]`` (module names, not
distribution names); tests/test_exported_members.py checks that the two agree.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from .errors import MissingExtraError

__all__ = ["EXTRAS", "require"]

EXTRAS = {
    "server": ("fastapi", "uvicorn", "multipart"),
    "mcap": ("mcap",),
    "foxglove": ("foxglove",),
    "llamacpp": ("llama_cpp",),
}
_EXTRA_OF = {m: extra for extra, mods in EXTRAS.items() for m in mods}


def require(module: str, purpose: str) -> ModuleType:
    """Import ``module`` (a top-level module or a dotted one below it) for ``purpose``."""
    top = module.split(".")[0]
    extra = _EXTRA_OF[top]  # a KeyError here is a bug: every optional module has its extra
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise MissingExtraError(
            f"{purpose} needs the optional package {top!r}: pip install 'rosgpt_local[{extra}]' ({e})"
        ) from None
