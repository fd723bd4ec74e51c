"""REPORT.md is generated from a results file: every configuration becomes a table row."""

from __future__ import annotations

import sys

from tests.conftest import REPO

sys.path.insert(0, str(REPO / "benchmarks"))
from devset import M, R  # noqa: E402
from metrics import summarise  # noqa: E402
from report import write_report  # noqa: E402


def _rec(id_, exact, valid=True, status="valid", lat=1000.0, cmds=None, exact_any=None):
    return {"id": id_, "text": f"text of {id_}", "parsed": status != "invalid_json", "valid": valid,
            "invented": status == "invented_action", "executable": valid, "exact": exact, "latency_ms": lat,
            "tokens": 30, "status": status, "commands": cmds, "fields": {"move.distance": [int(exact), 1]},
            "exact_any": exact if exact_any is None else exact_any, "clauses": 2, "clauses_valid": 2 * valid}


def test_report_has_every_configuration_machine_and_plots(tmp_path):
    a = [_rec("own-001", True, cmds=[M(0.5)]), _rec("own-019", False, cmds=[R(90)])]
    b = [_rec("own-001", False, False, "invented_action", 800.0, exact_any=True),
         _rec("own-019", False, False, "invalid_json", 900.0)]
    ev = _rec("eval-0036", False, cmds=[M(1)])
    del ev["text"]                       # evaluation rows carry no text (the file has no licence)
    quote = dict(ev, id="paper-05", line=1, after=" at 2 m/s.", text="text of paper-05")   # by reference
    a += [ev, quote]
    results = {
        "kind": "test", "dev_rows_total": 228, "dev_rows_scored": 2, "every": 1,
        "machine": {"cpus": 2, "cpu": "test cpu", "machine": "x86_64", "python": "3.11", "torch_threads": 2,
                    "versions": {"torch": "2.13.0"}, "date": "today"},
        "load_seconds": {"transformers": 1.0}, "cold_start_seconds": 5.0, "peak_rss_mb_transformers": 400,
        "peak_rss_mb_all": 500, "config_order": ["A constrained", "B free"],
        "models": {"default": "tuned", "recipe": {"samples": 4000, "steps": 500, "train_seconds": 2587,
                                                  "settings": {"rank": 16}, "command": "rosgpt-local train"},
                   "adapter_bytes": 9823672},
        "leakage": {"dev_rows": 228, "rows_with_a_clause_that_is_an_example": 0, "training_texts": 5000,
                    "rows_equal_to_a_training_text": 0, "rows_with_a_clause_that_is_a_training_text": 13,
                    "training_data_verified": False},
        "configs": {"A constrained": {"summary": summarise(a), "records": a},
                    "B free": {"summary": summarise(b), "records": b}},
    }
    out = write_report(results, tmp_path / "REPORT.md")
    text = out.read_text()
    # parse, valid, clause-valid, invented, exact, lenient, exact ignoring validity, executable
    assert "| A constrained | 4 | 100.0 | 100.0 | 100.0 | 0.0 | 25.0 | 25.0 | 25.0 | 100.0 |" in text
    assert "| B free | 2 | 50.0 | 0.0 | 0.0 | 50.0 | 0.0 | 0.0 | 50.0 | 0.0 |" in text
    assert "| eval-0036 | (evaluation line 36) |" in text and "text of eval" not in text
    assert "| paper-05 | (evaluation line 1 + ' at 2 m/s.') |" in text and "text of paper" not in text
    assert "| gold has move | 25.0 (4) |" in text          # exact by action: own-001 right, 3 wrong
    assert "0 dev rows equal a text of the tuned model's 5000 training texts" in text
    assert "13 have a clause that is a whole training text" in text
    assert "WARNING: the regenerated training set did not match" in text   # a stale recipe is said, not hidden
    # leakage sentences are computed: unverified data claims nothing, a leak is said
    assert "Training texts against dev rows: not measured in this run." in text
    assert "No training text equals" not in text
    assert "No clause of a dev row (split as the translator splits) is a few-shot example" in text
    results["leakage"].update(training_data_verified=True, rows_equal_to_a_training_text=3,
                              rows_with_a_clause_that_is_an_example=2)
    text = write_report(results, tmp_path / "REPORT.md").read_text()
    assert "WARNING: 3 dev rows equal a training text" in text
    assert "WARNING: 2 dev rows have a clause that is a few-shot example" in text
    assert "No clause of a dev row" not in text
    assert "228 labelled commands: 15 paper, 129 rosgpt_eval, 84 own" in text
    assert "4000 generated samples" in text and "43.1 min" in text and "9.8 MB" in text
    assert "torch.get_num_threads()` = 2" in text and "test cpu" in text
    assert "not valid (invented_action): 1" in text and "| own-019 |" in text
    assert (tmp_path / "results" / "latency_test.png").stat().st_size > 1000
    assert (tmp_path / "results" / "accuracy_test.png").stat().st_size > 1000


def test_readmes_numbers_are_the_committed_results(tmp_path):
    """README's headline table is generated from the results files REPORT.md is (report.py
    rewrites it with the committed run): a number typed by hand, or left behind when a benchmark
    moved it, fails here."""
    import json

    import report

    bench = json.loads((REPO / "benchmarks" / "results" / "bench_full.json").read_text(encoding="utf-8"))
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    copy = tmp_path / "README.md"
    copy.write_text(readme, encoding="utf-8")
    assert not report.update_readme(bench, readme=copy), "README.md's numbers are stale: run benchmarks/report.py"
    assert "| UAV / robotic arm dev sets" in readme and "| fast engine (default), p50 / p95" in readme


def test_report_md_rebuilds_from_the_committed_results(tmp_path):
    """REPORT.md is exactly what report.py writes from the committed results files, so every
    figure in it comes from a run's JSON."""
    import json
    import shutil

    from report import write_report

    results = REPO / "benchmarks" / "results"
    (tmp_path / "results").mkdir()
    for f in results.glob("*.json"):
        shutil.copy(f, tmp_path / "results" / f.name)
    bench = json.loads((results / "bench_full.json").read_text(encoding="utf-8"))
    out = write_report(bench, tmp_path / "REPORT.md")
    assert out.read_text(encoding="utf-8") == (REPO / "benchmarks" / "REPORT.md").read_text(encoding="utf-8")
