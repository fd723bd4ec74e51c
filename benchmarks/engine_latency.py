"""Engine latency, side by side: the fast engine against the loop it replaces and the peers.

    python benchmarks/engine_latency.py [--every 1] [--peer-every 4] [--threads 2] [--no-llamacpp]

In one process, interleaved command by command, on the same dev rows, model file and prompt:

- the tuned default model (short prompt, its registry settings) on engines ``fast`` (the default:
  an int8 copy writes, the fp32 model checks the replies with a close choice), ``fast-exact`` (it
  checks every reply), ``fast-fp32``, ``fast-int8`` and ``loop`` (the previous
  one-token-per-pass loop), on every ``--every``-th row;
- **naive outlines**: outlines' own ``Generator`` over ``outlines.from_transformers(...)`` on the
  same merged weights, with the same decode JSON schema and the same compact-whitespace rule, as a
  user of outlines would write it (the Generator is built once, then called per command), on every
  ``--peer-every``-th row;
- the base model with the few-shot prompt on ``fast`` and on **llama.cpp + GBNF** (the existing
  backend; llama.cpp applies no LoRA adapter, so the base model is where the two engines run the
  same file and prompt), on every ``--peer-every``-th row.

Prints, and writes to results/engine_latency.json (engine_latency_vnni.json on a CPU with VNNI:
``out_path``; REPORT.md shows both): p50/p95 per command, output tokens per command, tokens the
model was asked for, forward passes, the forced share, seconds per phase, exact accuracy, every
answer that differs from the loop's, cold start (new process to first result, warm disk cache)
and peak RSS per engine, and the ratios ours/peer.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

from devset import load_dev  # noqa: E402
from metrics import exact_match, percentile  # noqa: E402
from run_benchmarks import machine, rss_mb  # noqa: E402

RESULTS = HERE / "results"


def out_path() -> Path:
    """This CPU kind's results file: results/engine_latency.json where the int8 kernel is AVX2's
    (the machine REPORT.md's main engine section has always been measured on), engine_latency_vnni.json
    on a CPU with VNNI (8-bit activations, a margin of their own: backends/int8.py), so that a run on
    one kind keeps the other's and REPORT.md shows both."""
    from rosgpt_local.backends.int8 import full_range

    return RESULTS / ("engine_latency_vnni.json" if full_range() else "engine_latency.json")


class NaiveOutlines:
    """The backend interface over outlines' own Generator, so that the Translator around it (parse,
    convert, validate) is the same as around our engines; only ``generate`` is outlines."""

    engine = "naive outlines"

    def __init__(self, loop_backend):
        import outlines

        self._outlines = outlines
        self.spec = loop_backend.spec
        self.tokenizer = loop_backend.tokenizer
        self.model = outlines.from_transformers(loop_backend.model, loop_backend.tokenizer)
        self.split_prompt = loop_backend.split_prompt

    def compile_constraint(self, schema_json: str):
        from outlines.types import JsonSchema

        # The same compact-whitespace rule as our grammar (outlines_constraint.build_index).
        return self._outlines.Generator(self.model, JsonSchema(schema_json, whitespace_pattern=""))

    def generate(self, prefix, suffix, generator=None, max_new_tokens=None):
        from rosgpt_local.backends.generation import Generation

        if generator is None:
            raise ValueError("naive outlines runs constrained only")
        prompt = self.tokenizer.decode(prefix + suffix, skip_special_tokens=False)
        text = generator(prompt, max_new_tokens=max_new_tokens or 512, do_sample=False)
        ids = self.tokenizer(text, add_special_tokens=False)["input_ids"]
        return Generation(text, ids, len(prefix) + len(suffix), True)


def cold(engine: str, model: str | None = None) -> dict:
    """A new process: import, load, grammar, first translation; its peak RSS. ``total_s`` runs
    from the process's start to its first result (the clock both processes share), so the
    interpreter's teardown after it (``exit_s``: ~0.5 s with torch loaded) is not counted;
    ``cli_cold`` gives the console script's whole run, which ends without that teardown."""
    code = ("import time; w = time.time; t0 = time.perf_counter()\n"
            "from rosgpt_local import Translator; t1 = time.perf_counter()\n"
            f"tr = Translator(model={model!r}, engine={engine!r}); t2 = time.perf_counter()\n"
            "tr.constraint; t3 = time.perf_counter()\n"
            "r = tr.translate('go to the kitchen'); t4 = time.perf_counter(); done = w()\n"
            "assert r.valid\n"
            # VmHWM, not ru_maxrss: Linux carries ru_maxrss over exec from the forked parent (this
            # process, with every engine loaded)
            "hwm = int(open('/proc/self/status').read().split('VmHWM:')[1].split()[0]) // 1024\n"
            "print(round(t1 - t0, 2), round(t2 - t1, 2), round(t3 - t2, 2), round(t4 - t3, 2), hwm, repr(done))")
    t = time.time()
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True, cwd=ROOT)
    end = time.time()
    imp, load, grammar, first, rss, done = out.stdout.split()
    return {"total_s": round(float(done) - t, 2), "import_s": float(imp), "load_s": float(load),
            "grammar_s": float(grammar), "first_translation_s": float(first), "peak_rss_mb": int(rss),
            "exit_s": round(end - float(done), 2)}


def cli_cold() -> dict:
    """``rosgpt-local translate 'go to the kitchen'`` in a new process, start to end (what a
    person waits for one translation from the shell), on the default engine."""
    t = time.time()
    subprocess.run([sys.executable, "-m", "rosgpt_local", "translate", "go to the kitchen"], check=True,
                   capture_output=True, text=True, cwd=ROOT)
    return {"total_s": round(time.time() - t, 2)}


def _cold_starts(runs: int) -> dict:
    """Median of ``runs`` cold starts per engine and of the console script, interleaved."""
    got: dict[str, list] = {"fast": [], "loop": [], "rosgpt-local translate": []}
    for _ in range(runs):
        for e in got:
            got[e].append(cli_cold() if e == "rosgpt-local translate" else cold(e))
    return {e: {k: statistics.median(x[k] for x in v) for k in v[0]} for e, v in got.items()}


def summary(recs: list[dict]) -> dict:
    lat = [r["latency_ms"] for r in recs]
    out = {"n": len(recs), "p50_ms": round(percentile(lat, 0.5), 1), "p95_ms": round(percentile(lat, 0.95), 1),
           "mean_ms": round(statistics.mean(lat), 1), "tokens_per_cmd": round(statistics.mean(r["tokens"] for r in recs), 1),
           "exact": round(sum(r["exact"] for r in recs) / len(recs), 4),
           "valid": round(sum(r["valid"] for r in recs) / len(recs), 4)}
    if recs and "stats" in recs[0]:
        tot = {k: sum(r["stats"][k] for r in recs) for k in recs[0]["stats"]}
        n = len(recs)
        out.update(model_tokens_per_cmd=round(tot["model_tokens"] / n, 1),
                   forwards_per_cmd=round(tot["forwards"] / n, 1),
                   fed_tokens_per_cmd=round(tot["fed_tokens"] / n, 1),
                   forced_share=round(tot["forced_tokens"] / max(1, sum(r["tokens"] for r in recs)), 3),
                   draft_kept_share=round(tot["draft_kept"] / max(1, tot["drafted"]), 3),
                   verify_rejected=f"{tot['verify_rejected']:.0f} of {tot['verifies']:.0f}",
                   verify_skipped=int(tot.get("verify_skipped", 0)),
                   phase_ms_per_cmd={k[:-2]: round(1000 * tot[k] / n, 1)
                                     for k in ("prefill_s", "forward_s", "verify_s", "head_s", "generate_s")})
        gen = out["phase_ms_per_cmd"]
        # verify_s holds the checking pass (counted in prefill_s too) and its argmaxes (in head_s too)
        gen["mask_and_loop"] = round(gen["generate"] - gen["prefill"] - gen["forward"] - gen["head"], 1)
        gen["outside_generate"] = round(out["mean_ms"] - gen["generate"], 1)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--every", type=int, default=1, help="our engines on every Nth dev row (default 1)")
    ap.add_argument("--peer-every", type=int, default=4, help="naive outlines and llama.cpp on every Nth row")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--no-llamacpp", action="store_true")
    ap.add_argument("--cold-runs", type=int, default=3)
    ap.add_argument("--cold-only", action="store_true",
                    help="only re-measure cold start and peak RSS, into the existing results file")
    args = ap.parse_args(argv)
    out = out_path()
    if args.cold_only:
        res = json.loads(out.read_text(encoding="utf-8"))
        res["cold_start"] = _cold_starts(args.cold_runs)
        res["cold_start_machine"] = machine()
        out.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
        print(json.dumps(res["cold_start"], indent=1))
        return 0
    import torch

    torch.set_num_threads(args.threads)
    from rosgpt_local import Translator, load_ontology
    from rosgpt_local.backends import load_backend
    from rosgpt_local.registry import BASE_MODEL, resolve_model

    onto = load_ontology(None)
    dev = load_dev()
    rows = dev[:: args.every]
    spec, base = resolve_model(None), resolve_model(BASE_MODEL)
    res: dict = {"machine": machine(), "every": args.every, "peer_every": args.peer_every,
                 "dev_rows_total": len(dev), "load_seconds": {}}
    backends = {}
    for name, sp, engine in (("fast", spec, "fast"), ("fast-exact", spec, "fast-exact"),
                             ("fast-fp32", spec, "fast-fp32"), ("fast-int8", spec, "fast-int8"),
                             ("loop", spec, "loop"), ("base fast", base, "fast")):
        t = time.perf_counter()
        backends[name] = load_backend(sp, engine, threads=args.threads)
        res["load_seconds"][name] = round(time.perf_counter() - t, 2)
    trs = {n: Translator(onto, backend=b, few_shot=True if n.startswith("base") else None) for n, b in backends.items()}
    trs["naive outlines"] = Translator(onto, backend=NaiveOutlines(backends["loop"]))
    peers = {"naive outlines", "base fast"}
    if not args.no_llamacpp:
        try:
            from rosgpt_local.backends.llamacpp_backend import LlamaCppBackend

            t = time.perf_counter()
            trs["base llama.cpp"] = Translator(onto, backend=LlamaCppBackend(base, threads=args.threads), few_shot=True)
            res["load_seconds"]["base llama.cpp"] = round(time.perf_counter() - t, 2)
            peers.add("base llama.cpp")
        except Exception as e:  # noqa: BLE001 - the peer is optional; say why it is missing
            res["llamacpp_skipped"] = f"{type(e).__name__}: {e}"
    for n, tr in trs.items():
        t = time.perf_counter()
        tr.constraint
        tr.translate("move forward 1 meter")   # first-call costs (prefix cache, allocator) off the clock
        tr.translate("turn left")  # ... and the fast engines' int8 copy, built at the second command
        res["load_seconds"][f"{n}: grammar + warm-up"] = round(time.perf_counter() - t, 2)
    res["peak_rss_mb_all_loaded"] = rss_mb()
    recs: dict[str, list] = {n: [] for n in trs}
    t0 = time.perf_counter()
    for i, row in enumerate(rows):
        for n, tr in trs.items():
            if n in peers and i % args.peer_every:
                continue
            b = tr.backend
            before = dict(getattr(b, "stats", {}))
            r = tr.translate(row["text"])
            rec = {"id": row["id"], "_quote": row.get("source") in ("paper", "own") and "line" not in row,
                   "latency_ms": round(r.latency_ms, 1), "tokens": r.output_tokens, "valid": r.valid,
                   "exact": bool(r.valid and exact_match(r.commands, row, onto.world)), "raw": r.raw}
            if before:
                rec["stats"] = {k: b.stats[k] - before[k] for k in before}
            recs[n].append(rec)
        if (i + 1) % 20 == 0:
            el = time.perf_counter() - t0
            print(f"  {i + 1}/{len(rows)}  {el:.0f} s, ~{el / (i + 1) * (len(rows) - i - 1):.0f} s left", file=sys.stderr)
    res["engines"] = {n: summary(r) for n, r in recs.items() if r}
    # Answers that differ from the loop's, per engine (ids; the loop is the reference).
    loop = {r["id"]: r for r in recs["loop"]}
    res["changed_vs_loop"] = {
        n: [{"id": r["id"], "loop_exact": loop[r["id"]]["exact"], "exact": r["exact"]}
            for r in rs if r["id"] in loop and r["raw"] != loop[r["id"]]["raw"]]
        for n, rs in recs.items() if n not in ("loop",) and not n.startswith("base")}
    # On the peer rows: every configuration of the tuned model, and the ratios.
    peer_ids = {r["id"] for r in recs["naive outlines"]}
    res["on_peer_rows"] = {n: summary([r for r in rs if r["id"] in peer_ids]) for n, rs in recs.items() if rs}
    p = res["on_peer_rows"]
    ratios = {"loop / fast (p50)": p["loop"]["p50_ms"] / p["fast"]["p50_ms"],
              "fast-exact / fast (p50)": p["fast-exact"]["p50_ms"] / p["fast"]["p50_ms"],
              "fast-fp32 / fast (p50)": p["fast-fp32"]["p50_ms"] / p["fast"]["p50_ms"],
              "naive outlines / fast (p50)": p["naive outlines"]["p50_ms"] / p["fast"]["p50_ms"],
              "loop / fast-int8 (p50)": p["loop"]["p50_ms"] / p["fast-int8"]["p50_ms"]}
    if "base llama.cpp" in p:
        ratios["base llama.cpp / base fast (p50)"] = p["base llama.cpp"]["p50_ms"] / p["base fast"]["p50_ms"]
        ratios["base llama.cpp / tuned fast (p50, each engine's best model)"] = (
            p["base llama.cpp"]["p50_ms"] / p["fast"]["p50_ms"])
    res["ratios"] = {k: round(v, 2) for k, v in ratios.items()}
    res["bench_seconds"] = round(time.perf_counter() - t0)
    del trs, backends
    res["cold_start"] = _cold_starts(args.cold_runs)
    # The evaluation file has no licence: its rows keep no reply text (a reply may echo the command).
    res["records"] = {n: [{k: v for k, v in r.items() if k != "_quote" and (k != "raw" or r["_quote"])}
                          for r in rs] for n, rs in recs.items()}
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print(json.dumps({k: res[k] for k in ("engines", "ratios", "cold_start", "changed_vs_loop")}, indent=1))
    print(f"wrote {out.relative_to(ROOT)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
