"""CI's form of the faults benchmark (issue 31 item 7): the odd numbers and the oversized or
broken input files, each a new CLI process (one on the real model), every one recovered or
refused with one clear line. The cache, batch and shutdown faults have their own tests
(tests/test_cache_faults.py, test_cli.py, server/test_shutdown.py)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow
def test_the_quick_faults_are_each_recovered_or_refused(tmp_path):
    out = tmp_path / "faults.json"
    p = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "faults.py"), "--quick", "--out", str(out)],
                       capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    res = json.loads(out.read_text())
    cases = res["numbers"] + res["files"]
    assert res["quick"] and "cache" not in res and len(cases) >= 12
    assert {c["outcome"] for c in cases} <= {"recovered", "refused"}
    assert any("minus one hundred and twenty meters" in c["fault"] and c["outcome"] == "refused" for c in cases)
