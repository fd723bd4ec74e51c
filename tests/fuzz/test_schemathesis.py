"""schemathesis against the live server (tiny model, loopback), every check on: no 5xx, responses
match the OpenAPI document, status codes documented, schema-valid requests accepted and
schema-violating ones refused (tests/fuzz/schemathesis.toml says which statuses, and why).
Seeded and bounded: ~600 generated requests, a few seconds."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from rosgpt_local.server import ServerConfig, create_app
from tests.server.live import LiveServer

CONFIG = Path(__file__).with_name("schemathesis.toml")


def _cli() -> str:
    exe = Path(sys.executable).parent / "schemathesis"
    found = str(exe) if exe.exists() else shutil.which("schemathesis")
    if not found:
        pytest.fail("schemathesis is not installed: it is in the test extra (pip install -e '.[test]')")
    return found


def test_schemathesis_finds_nothing(tiny_translator, tiny_robots):
    cfg = ServerConfig(translator_factory=lambda: tiny_translator, robot_factory=tiny_robots, max_pending=64)
    s = LiveServer(create_app(cfg)).start()
    try:
        r = subprocess.run([_cli(), "--no-color", "--config-file", str(CONFIG), "run", s.url + "/openapi.json",
                            "--max-examples", "40", "--seed", "7", "--request-timeout", "30"],
                           capture_output=True, text=True, timeout=600)
    finally:
        s.stop()
    tail = r.stdout[-6000:] + r.stderr[-2000:]
    assert r.returncode == 0, tail
    assert " passed" in r.stdout and "generated" in r.stdout, tail
