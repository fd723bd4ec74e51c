"""The fair peer on the tuned model: llama.cpp + its grammar running our tuned weights, beside us.

    python benchmarks/llamacpp_tuned.py [--every 1] [--threads 2] [--types q8_0,f16]

engine_latency.py can put llama.cpp beside us only on the base model (llama.cpp applies no LoRA
adapter). ``rosgpt-local export --gguf`` writes the tuned model merged into one GGUF, so here
llama.cpp (llama-cpp-python, its GBNF converter on our decode schema, greedy) runs the *tuned*
model with its own prompt settings (read back from the file), against our default engine (``fast``)
on the same weights, interleaved row by row on the ground dev set, in one process. Each export type
is its own row: ``q8_0`` (the export's default: what a llama.cpp user would run) and ``f16``.

Writes results/llamacpp_tuned.json (REPORT.md shows it): p50/p95, exact accuracy, answers that
differ from ours, and the p50 ratios. Needs llama-cpp-python (``make test-llamacpp`` builds it).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from devset import load_dev  # noqa: E402
from metrics import exact_match, summarise  # noqa: E402
from run_benchmarks import machine  # noqa: E402

OUT = HERE / "results" / "llamacpp_tuned.json"


def _summary(recs: list[dict]) -> dict:
    """The benchmarks' own summary (metrics.summarise), under this table's column names."""
    s = summarise(recs)
    return {"n": s["n"], "valid_rate": s["schema_valid_rate"], "exact_accuracy": s["exact_accuracy"],
            "p50_ms": s["latency_ms_p50"], "p95_ms": s["latency_ms_p95"], "tokens_mean": s["tokens_mean"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="every Nth dev row (default 1)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--types", default="q8_0,f16", help="export types, comma-separated (default q8_0,f16)")
    a = ap.parse_args(argv)
    import torch

    torch.set_num_threads(a.threads)
    from rosgpt_local import Translator, load_ontology
    from rosgpt_local.backends.llamacpp_backend import LlamaCppBackend
    from rosgpt_local.export import export_gguf
    from rosgpt_local.registry import DEFAULT_MODEL, resolve_model

    onto = load_ontology(None)
    rows = load_dev()[:: a.every]
    res: dict = {"machine": machine(), "every": a.every, "model": DEFAULT_MODEL, "export_seconds": {},
                 "load_seconds": {}}
    trs = {"fast (ours)": Translator(onto, engine="fast", threads=a.threads)}
    with tempfile.TemporaryDirectory() as tmp:
        for kind in a.types.split(","):
            t = time.perf_counter()
            path = export_gguf(Path(tmp) / f"{DEFAULT_MODEL}.{kind}.gguf", None, DEFAULT_MODEL, kind)[0]
            res["export_seconds"][kind] = round(time.perf_counter() - t, 1)
            spec = resolve_model(str(path))   # the tuned prompt settings come back from the file
            t = time.perf_counter()
            trs[f"llama.cpp {kind}"] = Translator(onto, backend=LlamaCppBackend(spec, threads=a.threads))
            res["load_seconds"][kind] = round(time.perf_counter() - t, 2)
        for tr in trs.values():
            tr.constraint
            tr.translate("move forward 1 meter")   # first-call costs off the clock
            tr.translate("turn left")
        recs: dict[str, list[dict]] = {n: [] for n in trs}
        t0 = time.perf_counter()
        for row in rows:
            for n, tr in trs.items():
                r = tr.translate(row["text"])
                recs[n].append({"id": row["id"], "latency_ms": round(r.latency_ms, 1), "tokens": r.output_tokens,
                                "valid": r.valid, "exact": bool(r.valid and exact_match(r.commands, row, onto.world)),
                                "commands": r.commands})
        res["bench_seconds"] = round(time.perf_counter() - t0)
    ours = recs["fast (ours)"]
    res["engines"] = {n: _summary(r) for n, r in recs.items()}
    res["differ_from_ours"] = {n: [r["id"] for r, o in zip(rs, ours, strict=True) if r["commands"] != o["commands"]]
                               for n, rs in recs.items() if n != "fast (ours)"}
    p = res["engines"]
    res["ratios"] = {f"{n} / fast (p50)": round(p[n]["p50_ms"] / p["fast (ours)"]["p50_ms"], 2)
                     for n in p if n != "fast (ours)"}
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print(json.dumps({k: res[k] for k in ("engines", "ratios", "differ_from_ours")}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
