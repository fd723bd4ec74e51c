"""Dev-set accuracy for ROSGPT's UAV and robotic arm, every configuration side by side.

    python benchmarks/robots_accuracy.py [--every 1] [--threads 2]

The labelled rows of ``benchmarks/robot_devsets.py`` (≥ 100 per robot) scored as the ground set is
(``metrics.py``: exact, lenient, validity, actions outside the ontology, executability in the
robot's own simulator, latency), for four configurations per robot: the model specialised to that
robot (its registry default, short prompt) constrained and free, and the base model few-shot with
the ontology's examples, constrained and free. One process, torch on ``--threads`` threads, the
base model loaded once for both robots, and rows interleaved: row i of each robot in every
configuration, then row i + 1; free decoding on every 4th row only (REPORT.md also gives every
configuration on exactly those rows). ROSGPT's evaluation data has GPT-4 and GPT-3.5 outputs for the
ground robot only; for these robots it has the paper's mean scores (0-5, rated by GPT-4 and by
people), which REPORT.md quotes beside, not as, an accuracy. Writes results/robots_accuracy.json
(partial results every 20 rows, so a cut-off run keeps them).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from metrics import summarise  # noqa: E402
import devset  # noqa: E402
from robot_devsets import ROBOTS, load_robot_dev  # noqa: E402
from run_benchmarks import Executability, machine, run_config  # noqa: E402

OUT = HERE / "results" / "robots_accuracy.json"
FREE_EVERY = 4  # free decoding runs to its token limit on a bad reply: the slow half of the run
SUMMARY_FILE = "summary_results.txt"  # in the evaluation data: ROSGPT's mean scores out of 5
_SUMMARY_MODELS = {"GPT-4": "GPT-4", "GP3.5": "GPT-3.5"}  # the file's section names (sic)
_SUMMARY_ROBOTS = {"UAV": "uav", "Robotic arm": "robotic_arm"}
_SUMMARY_RATERS = {"GPT-4": "rated by GPT-4", "GPT4": "rated by GPT-4", "Human": "rated by people"}


def rosgpt_scores(text: str) -> dict[str, dict[str, float]]:
    """ROSGPT's own mean scores (0-5) for the UAV and the arm, read from its summary file:
    ``{"uav": {"GPT-4, rated by GPT-4": 3.12, ...}, "robotic_arm": {...}}``. Sections are model
    names ending in a colon, then robot names, then "rater: score" lines; other models (LLaMA) and
    the ground robot are not quoted here."""
    out: dict[str, dict[str, float]] = {r: {} for r in _SUMMARY_ROBOTS.values()}
    model = robot = None
    for line in text.splitlines():
        head = line.split("//")[0].strip()
        if head.endswith(":") and (head[:-1] in _SUMMARY_MODELS or head.startswith("LLaMA")):
            model, robot = _SUMMARY_MODELS.get(head[:-1]), None
        elif head.rstrip(":") in _SUMMARY_ROBOTS or head.rstrip(":") == "Ground robot":
            robot = _SUMMARY_ROBOTS.get(head.rstrip(":"))
        elif ":" in head and model and robot:
            rater, score = (x.strip() for x in head.split(":", 1))
            if rater in _SUMMARY_RATERS:
                out[robot][f"{model}, {_SUMMARY_RATERS[rater]}"] = float(score)
    return out


def _scores() -> dict:
    f = devset.eval_dir() / SUMMARY_FILE
    if not f.exists():
        print(f"warning: {f} not found: ROSGPT's own scores are left out", file=sys.stderr)
        return {}
    return rosgpt_scores(f.read_text(encoding="utf-8"))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="score every k-th dev row (default all)")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args(argv)
    import torch

    torch.set_num_threads(a.threads)
    from rosgpt_local import Translator
    from rosgpt_local.registry import BASE_MODEL, default_model

    rows = {r: load_robot_dev(r) for r in ROBOTS}
    missing = {r: v.missing for r, v in rows.items() if v.missing}
    if missing:
        print(f"warning: rows left out without the evaluation data: {missing}", file=sys.stderr)
    base = Translator(next(iter(ROBOTS)), model=BASE_MODEL, threads=a.threads).backend
    configs: dict[str, list] = {}
    models = {}
    for r in ROBOTS:
        name = default_model(r)
        tuned = Translator(r, threads=a.threads)  # the robot's default model and settings
        models[r] = {"tuned": name, "base": BASE_MODEL, "tuned_translator": tuned.backend.spec.translator}
        few = Translator(r, backend=base, few_shot=True)
        tag = "tuned" if name != BASE_MODEL else "default (base)"
        configs[r] = [(f"{tag} constrained (default)", tuned, "constrained"), (f"{tag} free", tuned, "free"),
                      ("base constrained, few-shot", few, "constrained"), ("base free, few-shot", few, "free")]
        if name == BASE_MODEL:
            configs[r] = configs[r][2:]  # nothing trained for this robot: the base rows are the default
    for cs in configs.values():  # warm-up off the clock (prompt prefix caches)
        for _, tr, mode in cs:
            tr.translate("stop", mode=mode)
    execs = {r: Executability(cs[0][1].ontology.world, cs[0][1].ontology) for r, cs in configs.items()}
    recs = {r: {name: [] for name, _, _ in cs} for r, cs in configs.items()}
    res: dict = {"machine": machine(), "models": models, "every": a.every, "free_every": FREE_EVERY,
                 "rosgpt_scores": _scores(),
                 "dev_rows": {r: len(v) for r, v in rows.items()}}
    t0 = time.perf_counter()
    n = max(len(v) for v in rows.values())
    for i in range(0, n, a.every):
        for r, cs in configs.items():
            if i >= len(rows[r]):
                continue
            row = rows[r][i]
            for name, tr, mode in cs:
                if mode == "free" and (i // a.every) % FREE_EVERY:
                    continue  # free decoding on every 4th row: its validity needs no more
                recs[r][name].append(run_config(tr, mode, row, tr.ontology.world, execs[r]))
        if (i // a.every) % 20 == 19 or i + a.every >= n:
            res["robots"] = {r: {"order": [c[0] for c in cs],
                                 "configs": {k: {"summary": summarise(v), "records": v} for k, v in recs[r].items()}}
                             for r, cs in configs.items()}
            res["seconds"] = round(time.perf_counter() - t0, 1)
            OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
            print(f"  row {i + 1}/{n}  {res['seconds']:.0f} s", file=sys.stderr)
    for r in configs:
        for k, v in res["robots"][r]["configs"].items():
            s = v["summary"]
            print(f"{r:12s} {k:40s} exact {s['exact_accuracy']:.3f} valid {s['schema_valid_rate']:.3f} "
                  f"p50 {s.get('latency_ms_p50')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
