"""The package as a wheel: built from this checkout, installed into a new virtual environment,
and run from a directory outside the checkout, so nothing can come from the source tree.

The new environment sees the already installed dependencies through one .pth file (the same
trick as make ros-setup), and the wheel goes in with --no-deps: seconds, not a reinstall of torch.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _run(cmd, cwd, env, timeout=300):
    r = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    return r


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    r = _run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "-q",
            "--no-deps",
            "--no-build-isolation",
            str(REPO),
            "-w",
            tmp / "wheel",
        ],
        tmp,
        None,
    )
    assert r.returncode == 0, r.stderr
    wheel = next((tmp / "wheel").glob("rosgpt_local-*.whl"))
    venv = tmp / "venv"
    assert _run([sys.executable, "-m", "venv", "--without-pip", venv], tmp, None).returncode == 0
    py = venv / "bin" / "python"
    site = _run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], tmp, None).stdout.strip()
    Path(site, "rosgpt_deps.pth").write_text(f"import site; site.addsitedir({sysconfig.get_paths()['purelib']!r})\n")
    r = _run(
        [sys.executable, "-m", "pip", "--python", py, "install", "-q", "--no-deps", "--no-index", wheel], tmp, None
    )
    assert r.returncode == 0, r.stderr
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = f"{venv / 'bin'}:{env.get('PATH', '')}"
    work = tmp / "elsewhere"
    work.mkdir()
    return {
        "wheel": wheel,
        "venv": venv,
        "py": py,
        "cli": venv / "bin" / "rosgpt-local",
        "env": env,
        "cwd": work,
        "site": Path(site),
    }


def test_wheel_contents(installed):
    names = set(zipfile.ZipFile(installed["wheel"]).namelist())
    for f in (
        "rosgpt_local/grammars/ground_robot.yaml",
        "rosgpt_local/grammars/ground_robot.schema.json",
        "rosgpt_local/grammars/ground_robot.decode.schema.json",
        "rosgpt_local/models/smollm2-135m-rosgpt.yaml",
        "rosgpt_local/models/adapters/smollm2-135m-rosgpt.safetensors",
        "rosgpt_local/worlds/default_house.json",
        "rosgpt_local/languages/es.yaml",
        "rosgpt_local/server/static/index.html",
    ):
        assert f in names, f
    # every language's data: what the checkout has, the wheel has (a glob missing from
    # pyproject.toml's package data would leave an installed model English-only)
    package = REPO / "rosgpt_local"
    data = [*package.glob("grammars/phrasing/*.yaml"), *package.glob("languages/*.yaml"),
            *package.glob("server/static/i18n/*.json")]
    assert len(data) >= 9 + 3 + 4
    for f in data:
        assert f"rosgpt_local/{f.relative_to(package).as_posix()}" in names, f
    assert not any(n.startswith(("tests/", "benchmarks/", "grammars/", "models/")) for n in names)


def test_the_installed_package_is_the_wheel(installed):
    r = _run(
        [
            installed["py"],
            "-c",
            "import rosgpt_local, rosgpt_local.ontology as o; "
            "print(rosgpt_local.__file__); print(o.DEFAULT_ONTOLOGY_PATH)",
        ],
        installed["cwd"],
        installed["env"],
    )
    assert r.returncode == 0, r.stderr
    pkg, onto = r.stdout.split()
    assert Path(pkg).is_relative_to(installed["site"]) and Path(onto).is_relative_to(installed["site"])
    assert not Path(onto).is_symlink() and Path(onto).is_file()


def test_version_compile_execute_outside_the_checkout(installed):
    cli, cwd, env = installed["cli"], installed["cwd"], installed["env"]
    r = _run([cli, "--version"], cwd, env)
    assert r.returncode == 0 and r.stdout.startswith("rosgpt-local ")
    r = _run([cli, "compile", "--check", "ground_robot"], cwd, env)
    assert r.returncode == 0 and "up to date" in r.stdout and str(installed["site"]) in r.stdout, r.stderr
    plan = cwd / "plan.json"
    plan.write_text(
        json.dumps(
            [
                {
                    "action": "rotate",
                    "params": {"angular_velocity": 30, "angle": 90, "is_clockwise": False, "unit": "degrees"},
                },
                {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}},
            ]
        )
    )
    r = _run([cli, "execute", plan, "--json"], cwd, env)
    assert r.returncode == 0, r.stderr
    assert [s["status"] for s in json.loads(r.stdout)["steps"]] == ["done", "done"]


@pytest.mark.slow
def test_a_translation_on_the_default_model_outside_the_checkout(installed):
    cli, cwd, env = installed["cli"], installed["cwd"], installed["env"]
    r = _run([cli, "run", "go to the kitchen", "--png", cwd / "out.png"], cwd, env, timeout=600)
    assert r.returncode == 0, r.stderr
    assert (cwd / "out.png").stat().st_size > 10_000
    assert '"go_to_goal"' in r.stdout + r.stderr and "kitchen" in r.stdout + r.stderr
