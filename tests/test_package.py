"""The package as a user meets it: one public surface, one exception root, one version, the
extras named where an import fails, packaged data found through importlib.resources.

After httpx's tests/test_exported_members.py: what ``__all__`` promises imports and is
documented, and nothing public is exported by accident.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
import subprocess
import sys
import tomllib
from importlib.metadata import version
from pathlib import Path

import pytest

import rosgpt_local
from rosgpt_local import errors, extras
from rosgpt_local.errors import RosgptLocalError

REPO = Path(__file__).resolve().parents[1]
# Modules that import ROS (rospy/rclpy and the message packages), present only in .venv-ros:
# tests/ros covers them there.
ROS_ONLY = {"rosgpt_local.ros.ros1", "rosgpt_local.ros.ros2", "rosgpt_local.ros.messages"}


def _modules():
    for m in pkgutil.walk_packages(rosgpt_local.__path__, "rosgpt_local."):
        if m.name not in ROS_ONLY and not m.name.endswith("__main__"):
            yield importlib.import_module(m.name)


def test_the_root_exports_exactly_its_all():
    public = {n for n in dir(rosgpt_local) if not n.startswith("_")
              and not inspect.ismodule(getattr(rosgpt_local, n))}
    assert public == set(rosgpt_local.__all__) - {"__version__"}


@pytest.mark.parametrize("mod", list(_modules()), ids=lambda m: m.__name__)
def test_every_name_in_all_imports_and_is_documented(mod):
    for name in getattr(mod, "__all__", ()):
        assert hasattr(mod, name), f"{mod.__name__}.__all__ lists {name!r}, which it does not define"
        obj = getattr(mod, name)
        if inspect.isclass(obj) or inspect.isfunction(obj):
            assert inspect.getdoc(obj), f"{mod.__name__}.{name} has no docstring"


def test_every_exception_the_package_defines_derives_from_the_root():
    found = []
    for mod in _modules():
        for name, obj in vars(mod).items():
            if inspect.isclass(obj) and issubclass(obj, BaseException) and obj.__module__ == mod.__name__:
                found.append(obj)
                assert issubclass(obj, RosgptLocalError), f"{mod.__name__}.{name} is outside RosgptLocalError"
    # ... and the tree in errors.py's docstring names every one of them
    tree = errors.__doc__
    missing = [c.__name__ for c in found if c.__name__ not in tree and c.__module__ == "rosgpt_local.errors"]
    assert not missing, f"errors.py's tree lacks {missing}"
    assert len([c for c in found if c.__module__ == "rosgpt_local.errors"]) == len(errors.__all__)


def test_one_version_everywhere(tmp_path):
    meta = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["version"]
    assert rosgpt_local.__version__ == version("rosgpt_local") == meta
    out = subprocess.run([sys.executable, "-m", "rosgpt_local", "--version"], capture_output=True, text=True,
                         cwd=tmp_path, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == f"rosgpt-local {meta}"
    from rosgpt_local.server import ServerConfig, create_app

    assert create_app(ServerConfig()).openapi()["info"]["version"] == meta


def test_extras_mirror_pyproject():
    """extras.EXTRAS (module names) names every optional dependency pyproject declares."""
    declared = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    dist_of = {"multipart": "python-multipart", "llama_cpp": "llama-cpp-python", "foxglove": "foxglove-sdk"}
    for extra, modules in extras.EXTRAS.items():
        names = {d.split("[")[0].split(">")[0].split("=")[0].split("<")[0].strip() for d in declared[extra]}
        assert {dist_of.get(m, m) for m in modules} == names, extra


def test_a_missing_extra_names_it():
    extras._EXTRA_OF["rosgpt_no_such_module"] = "server"
    try:
        with pytest.raises(errors.MissingExtraError, match=r"pip install 'rosgpt_local\[server\]'"):
            extras.require("rosgpt_no_such_module", "serve")
    finally:
        del extras._EXTRA_OF["rosgpt_no_such_module"]


def test_packaged_data_is_found_through_the_package():
    from rosgpt_local import ontology, registry, world
    from rosgpt_local.package_data import data_path

    root = Path(rosgpt_local.__file__).parent
    for name in ("grammars", "models", "worlds"):
        assert data_path(name) == root / name and data_path(name).is_dir()
    assert ontology.DEFAULT_ONTOLOGY_PATH.parent == root / "grammars"
    assert registry.MODELS_DIR == root / "models" and world.DEFAULT_WORLD_PATH.parent == root / "worlds"
    with pytest.raises(ValueError, match="unknown package data"):
        data_path("tests")


def test_a_packaged_ontology_by_name():
    from rosgpt_local.errors import OntologyError
    from rosgpt_local.ontology import ontology_path

    assert rosgpt_local.load_ontology("ground_robot").name == "ground_robot"
    assert ontology_path("ground_robot").name == "ground_robot.yaml"
    with pytest.raises(OntologyError, match=r"not one the package ships \(ground_robot"):
        ontology_path("submarine")


def test_translations_are_serialised_in_one_place():
    from rosgpt_local.translator import BATCH_FIELDS, REPLY_FIELDS, Translation

    t = Translation("go", [], True, "ok", latency_ms=12.345, warnings=["w"])
    assert list(t.reply()) == list(REPLY_FIELDS) and t.reply()["latency_ms"] == 12.3
    assert t.batch_record() == t.reply(BATCH_FIELDS) == {"text": "go", "commands": [], "valid": True,
                                                       "error": None, "warnings": ["w"], "latency_ms": 12.3}


def test_every_server_facing_error_has_its_status():
    from rosgpt_local.server.http import status_of

    assert status_of(errors.TextTooLong("x")) == 413 and status_of(errors.InputError("x")) == 422
    assert status_of(errors.Busy("x")) == 503 and status_of(errors.TimedOut("x")) == 504
    assert status_of(errors.ModelNotFoundError("x")) == 503 and status_of(errors.PlanError("x")) == 422


def test_no_function_in_the_package_is_longer_than_80_lines():
    """Small units (issue 29): a function that outgrows a screen is split where it is written."""
    import ast

    long = []
    for path in sorted((REPO / "rosgpt_local").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                n = node.end_lineno - node.lineno + 1
                if n > 80:
                    long.append(f"{path.relative_to(REPO)}:{node.lineno} {node.name} ({n} lines)")
    assert long == []


def test_parameter_types_keep_their_rules_in_their_classes():
    """Parameter types are a union of classes (params.py), each with its schema, conversion,
    check, prompt line and description; elsewhere few modules ask which type a parameter is, so
    a new type is a class, not a branch in every module (issue 29: at most 20)."""
    import doctest
    import re

    from rosgpt_local import params

    assert doctest.testmod(params).failed == 0
    asks = re.compile(r"\.type (==|!=|in|not in) |isinstance\([^)]*\b(Quantity|Bool|Enum|Tuple|Place|Const)\)")
    branches = [f"{path.relative_to(REPO)}:{i}" for path in sorted((REPO / "rosgpt_local").rglob("*.py"))
                if path.name != "params.py"
                for i, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1) if asks.search(line)]
    assert len(branches) <= 20, branches
    for cls in params.PARAM_CLASSES.values():
        own = {n for n in ("decode_type", "wire_type", "from_decoded", "prompt_line") if n in vars(cls)}
        want = {"wire_type", "from_decoded"} if not cls.said else {"decode_type", "wire_type", "from_decoded",
                                                                   "prompt_line"}
        assert own == want, (cls.type, own)


@pytest.mark.parametrize("name", ["limits", "wire", "units", "dropped", "geometry", "package_data", "backends.check_gate",
                                  "ontology.spec",
                                  "backends.drafting",
                                  "training.data", "training.heldout", "training.phenomena", "translator"])
def test_the_worked_examples_in_docstrings_run(name):
    """A module's docstring example is documentation a reader copies: it must still be true."""
    import doctest
    import importlib

    mod = importlib.import_module(f"rosgpt_local.{name}")
    result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
    assert result.attempted and result.failed == 0, result
