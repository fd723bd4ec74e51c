"""The benchmark suite: every configuration side by side, in one process, on the labelled dev set;
reference rows from ROSGPT's GPT-4/GPT-3.5 outputs; a stress run over all 1000 ground-robot
commands; then REPORT.md and the plots (report.py).

    python benchmarks/run_benchmarks.py            # quick: every 4th dev row, no stress (~12 min)
    python benchmarks/run_benchmarks.py --full     # all dev rows, ablation, stress run (~2 h)

Fairness: one process, torch on 2 threads, one loaded model shared by the transformers
configurations, and the configurations *interleaved per command* (command 1 in every
configuration, then command 2, ...) so that background load on a noisy machine hits them all
alike. Writes benchmarks/results/bench_{quick,full}.json.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))

from devset import EVAL_FILE, eval_dir, load_dev  # noqa: E402
from metrics import exact_match, field_scores, parse_gpt_line, summarise  # noqa: E402

from rosgpt_local.parsing import parse_reply  # noqa: E402

GPT_FILES = {"GPT-4 (ROSGPT outputs)": "ground_robot_gpt4_outputs.txt",
             "GPT-3.5 (ROSGPT outputs)": "ground_robot_gpt35_outputs.txt"}


def rss_mb() -> float:
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)


def machine() -> dict:
    import torch

    cpu = next((ln.split(":", 1)[1].strip() for ln in Path("/proc/cpuinfo").read_text().splitlines()
                if ln.startswith("model name")), platform.processor()) if Path("/proc/cpuinfo").exists() else ""
    from importlib.metadata import version

    vers = {p: version(p) for p in ("torch", "transformers", "outlines", "outlines-core")}
    try:
        vers["llama-cpp-python"] = version("llama-cpp-python")
    except Exception:  # noqa: BLE001 - optional extra
        pass
    flags = next((ln.split(":", 1)[1].split() for ln in Path("/proc/cpuinfo").read_text().splitlines()
                  if ln.startswith("flags")), []) if Path("/proc/cpuinfo").exists() else []
    # the int8 kernel's kind (backends/int8.py): VNNI sums 8-bit products, AVX2 alone saturates
    cpu += "" if not cpu else (" with AVX-512 VNNI" if "avx512_vnni" in flags else
                               " with AVX-VNNI" if "avx_vnni" in flags else ", AVX2, no VNNI" if "avx2" in flags else "")
    return {"cpus": os.cpu_count(), "cpu": cpu, "machine": platform.machine(), "python": platform.python_version(),
            "torch_threads": torch.get_num_threads(), "versions": vers,
            "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}


class Executability:
    """Runs each distinct plan once in the simulator (the same plan recurs a lot)."""

    def __init__(self, world, ontology=None):
        from rosgpt_local.sim.simulate import simulate

        self.world, self.memo = world, {}
        self.execute = lambda cmds, w: simulate(cmds, ontology, w)  # the simulator the ontology names

    def __call__(self, commands) -> tuple[bool, str | None]:
        if not isinstance(commands, list):
            return False, "no command list"
        key = json.dumps(commands, sort_keys=True)
        if key not in self.memo:
            try:
                rep = self.execute(commands, self.world)
                bad = [s for s in rep.steps if s.status == "rejected"]
                self.memo[key] = (not bad, bad[0].message if bad else None)
            except Exception as e:  # noqa: BLE001 - a crash is a finding, not a reason to stop
                self.memo[key] = (False, f"executor crashed: {type(e).__name__}: {e}")
        return self.memo[key]


def lenient_skip(text: str, onto) -> frozenset:
    """Speed parameters, when the text states no speed (see metrics.exact_match)."""
    from rosgpt_local.clauses import text_quantities

    dims = {"speed", "angular_speed"}
    if any(d in dims for d, _ in text_quantities(text)):
        return frozenset()
    return frozenset(p.name for a in onto.actions for p in a.params if p.type == "quantity" and p.dimension in dims)


def run_config(tr, mode: str, row: dict, world, executable) -> dict:
    from rosgpt_local.errors import ModelError

    # The evaluation file has no licence: its rows are identified by id (line number), never by text.
    rec = {"id": row.get("id")}
    if "line" in row:   # an evaluation row, or a paper quote that is an evaluation line
        rec["line"] = row["line"]
        if row.get("after"):
            rec["after"] = row["after"]   # the paper's own words after the evaluation line
    elif row.get("source") in ("paper", "own"):
        rec["text"] = row["text"]
    try:
        t = tr.translate(row["text"], mode=mode)
    except Exception as e:  # noqa: BLE001 - any failure is a scored finding; the run goes on
        status = "model_error" if isinstance(e, ModelError) else f"crash: {type(e).__name__}"
        rec.update(status=status, error=str(e), parsed=False, valid=False, invented=False,
                   executable=False, latency_ms=None, tokens=None, clauses=1, clauses_valid=0)
        if "gold" in row:
            rec.update(exact=False, exact_lenient=False, exact_any=False, fields=field_scores([], row["gold"]))
        return rec
    rec.update(status=t.status, parsed=t.status != "invalid_json", valid=t.valid,
               invented=t.status == "invented_action", latency_ms=round(t.latency_ms, 1),
               tokens=t.output_tokens, commands=t.commands,   # per clause, as the translator judged
               clauses=len(t.clause_statuses), clauses_valid=t.clause_statuses.count("valid"))
    if t.model:   # translated by the model's language_model (Translator.reader)
        rec["model"] = t.model
    if "text" in rec:   # an evaluation row's reply may echo its text: kept for our own rows only
        rec["raw"] = t.raw
    ok, why = executable(t.commands) if t.valid else (False, "not schema-valid")
    rec.update(executable=ok, exec_error=why)
    if "gold" in row:
        rec.update(exact=t.valid and exact_match(t.commands, row, world),
                   exact_lenient=t.valid and exact_match(t.commands, row, world, lenient_skip(row["text"], tr.ontology)),
                   fields=field_scores(t.commands if t.valid else [], row["gold"], world))
        anyway = t.commands if t.valid else _commands_anyway([parse_reply(r, tr.compiled) for r in t.raw], tr.ontology)
        rec["exact_any"] = anyway is not None and exact_match(anyway, row, world)
    return rec


def _commands_anyway(replies, onto) -> list | None:
    """The commands an invalid reply meant, for "exact ignoring validity": wire-format steps as
    written, decode-format steps converted one by one; None when some step cannot be read at all."""
    from rosgpt_local.convert import to_wire

    out: list = []
    for p in replies:
        if not isinstance(p.steps, list):
            return None
        for step in p.steps:
            if not isinstance(step, dict):
                return None
            if isinstance(step.get("params"), dict):
                out.append(step)
                continue
            try:
                out += to_wire(onto, [step])[0]
            except Exception:  # noqa: BLE001 - unreadable: this reply has no meaning to compare
                return None
    return out


def gpt_reference(world, compiled, onto, dev_by_line, executable) -> dict:
    """GPT-4/3.5 outputs from the ROSGPT evaluation, scored by the same checks."""
    from pydantic import ValidationError

    known = {a.name for a in onto.actions}
    out = {}
    for name, fname in GPT_FILES.items():
        f = eval_dir() / fname
        if not f.exists():
            out[name] = {"skipped": f"{f} not found"}
            continue
        all_recs, dev_recs = [], []
        for line_no, line in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
            text, cmds, err = parse_gpt_line(line)
            rec = {"line": line_no, "parsed": cmds is not None, "error": err}   # no text: unlicensed
            if cmds is not None:
                rec["invented"] = any(isinstance(c, dict) and c.get("action") not in known for c in cmds)
                try:
                    compiled.validate_wire(cmds)
                    rec["valid"] = True
                except (ValidationError, ValueError) as e:
                    rec["valid"], rec["error"] = False, str(e).splitlines()[0]
                rec["executable"], _ = executable(cmds)
                rec["status"] = "valid" if rec["valid"] else ("invented_action" if rec["invented"] else "schema_violation")
            else:
                rec.update(invented=False, valid=False, executable=False, status="invalid_json")
            all_recs.append(rec)
            row = dev_by_line.get(line_no)
            # the outputs file is aligned line by line with the commands file; check the text anyway
            if row is not None and text.strip().lower() == row["text"].strip().lower():
                # scored as ours are: an exact answer must also be valid; exact_any ignores validity
                d = dict(rec, id=row["id"], exact=rec["valid"] and exact_match(cmds, row, world),
                         exact_any=cmds is not None and exact_match(cmds, row, world),
                         exact_lenient=rec["valid"] and exact_match(cmds, row, world, lenient_skip(row["text"], onto)),
                         fields=field_scores(cmds or [], row["gold"], world))
                dev_recs.append(d)
        out[name] = {"all_1000": summarise(all_recs), "dev_rows": summarise(dev_recs),
                     "dev_rows_matched": len(dev_recs), "failures": [r for r in dev_recs if not r["exact"]][:40]}
    return out


def leakage(onto, dev, recipe: dict | None) -> dict:
    """Leakage measured at the level each configuration sees, by ``heldout.leak_key`` (case,
    punctuation, number words folded): whole dev texts against the tuned model's training texts
    (the default translates whole sentences; must be 0), clauses against the few-shot examples'
    clauses (the base model sees them; must be 0), and, for the split-on rows, how many dev rows
    have a clause that is also a whole training text ("turn right": the task's vocabulary, not an
    answer). The training set is regenerated from the recipe and checked against its recorded
    sha256; a mismatch is reported, not hidden."""
    import hashlib

    from rosgpt_local.training.data import from_recipe
    from rosgpt_local.training.heldout import clause_keys, heldout_texts, leak_key
    from rosgpt_local.training.train import data_jsonl

    out: dict = {"dev_rows": len(dev)}
    examples = set().union(*(clause_keys(e.text) for e in onto.examples))
    out["rows_with_a_clause_that_is_an_example"] = sum(bool(clause_keys(r["text"]) & examples) for r in dev)
    settings = (recipe or {}).get("settings")
    if settings:
        samples = from_recipe(settings, heldout_texts(require_eval=False))
        out["training_data_verified"] = (hashlib.sha256(data_jsonl(samples).encode("utf-8")).hexdigest()
                                         == recipe.get("data_sha256"))
        train = {leak_key(s.text) for s in samples}
        out["training_texts"] = len(train)
        out["rows_equal_to_a_training_text"] = sum(leak_key(r["text"]) in train for r in dev)
        out["rows_with_a_clause_that_is_a_training_text"] = sum(bool(clause_keys(r["text"]) & train) for r in dev)
    return out


def _switches(segment: bool, ground: bool) -> str:
    """How a configuration's name says its deterministic help: "split on, grounding off"."""
    return f"split {'on' if segment else 'off'}, grounding {'on' if ground else 'off'}"


def cold_start() -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "rosgpt_local", "translate", "go to the kitchen"], check=True,
                   capture_output=True, cwd=ROOT)
    return round(time.perf_counter() - t, 2)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--full", action="store_true", help="all dev rows, the ablation and the 1000-command stress run")
    ap.add_argument("--every", type=int, default=None, help="score every Nth dev row (quick default 4, full 1)")
    ap.add_argument("--stress", type=int, default=None, help="stress-run this many evaluation lines (full: 1000)")
    ap.add_argument("--stress-only", action="store_true",
                    help="only the stress run (writes bench_stress.json; REPORT.md merges it into the full report)")
    ap.add_argument("--stress-every", type=int, default=1,
                    help="stress-run every Nth evaluation line (free decoding: every 4N-th)")
    ap.add_argument("--no-llamacpp", action="store_true", help="skip the llama.cpp peer even if installed")
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    kind = "stress" if args.stress_only else "full" if args.full else "quick"
    every = args.every or (1 if args.full else 4)
    stress_n = args.stress if args.stress is not None else (1000 if args.full or args.stress_only else 0)

    import torch

    torch.set_num_threads(args.threads)
    from rosgpt_local import Translator, load_ontology
    from rosgpt_local.backends import DEFAULT_ENGINE, load_backend
    from rosgpt_local.compiler import compile_ontology
    from rosgpt_local.registry import BASE_MODEL, resolve_model

    dev = load_dev()
    if dev.missing:
        print(f"warning: {dev.missing} dev rows need {eval_dir() / EVAL_FILE} and are left out", file=sys.stderr)
    rows = dev[::every]
    onto = load_ontology(None)
    world = onto.world
    compiled = compile_ontology(onto)
    executable = Executability(world)
    results: dict = {"kind": kind, "machine": machine(), "engine": DEFAULT_ENGINE, "dev_rows_total": len(dev), "dev_rows_scored": len(rows),
                     "every": every}

    # Two models side by side: the tuned default (base + LoRA adapter, short prompt, its registry
    # settings) and the base model with the few-shot prompt, the previous default.
    spec = resolve_model(None)
    base_spec = resolve_model(BASE_MODEL)
    t0 = time.perf_counter()
    # Every configuration runs on the default engine (benchmarks/engine_latency.py compares engines).
    tuned_b = load_backend(spec, DEFAULT_ENGINE, threads=args.threads)
    results["load_seconds"] = {"transformers_tuned": round(time.perf_counter() - t0, 2)}
    t0 = time.perf_counter()
    tf = load_backend(base_spec, DEFAULT_ENGINE, threads=args.threads)
    results["load_seconds"]["transformers_base"] = round(time.perf_counter() - t0, 2)
    from rosgpt_local.registry import _registry

    entry = _registry().get(spec.name, {})
    results["models"] = {"default": spec.name, "base": base_spec.name, "default_translator": dict(spec.translator),
                         "recipe": entry.get("recipe"), "adapter": entry.get("adapter"),
                         "adapter_bytes": os.path.getsize(spec.adapter["path"]) if spec.adapter else None}
    results["leakage"] = leakage(onto, dev, entry.get("recipe"))
    tuned = Translator(onto, backend=tuned_b)
    few = Translator(onto, backend=tf, few_shot=True)
    zero = Translator(onto, backend=tf, few_shot=False)
    t0 = time.perf_counter()
    few.constraint
    results["load_seconds"]["grammar_index"] = round(time.perf_counter() - t0, 2)
    # Same schema, same backend: the same compiled grammar (and, on the fast engine, one draft
    # table per model: a draft learnt from one model's choices would mostly be rejected by the other).
    zero._constraint = few.constraint
    tuned.constraint
    d, bd = _switches(tuned.segment, tuned.ground), _switches(few.segment, few.ground)
    whole = Translator(onto, backend=tf, few_shot=True, segment=False)   # free decoding, whole sentence
    whole._constraint = few.constraint
    configs = [
        (f"tuned constrained ({d}; default)", tuned, "constrained"),
        (f"tuned free ({d})", tuned, "free"),
        (f"base constrained, few-shot ({bd}; previous default)", few, "constrained"),
        (f"base free, few-shot ({bd})", few, "free"),
        (f"base free, few-shot, whole sentence ({_switches(False, few.ground)})", whole, "free"),
        ("base constrained, zero-shot", zero, "constrained"),
    ]
    # Rows scored by configurations that are not the point of the run, every k-th only (the report
    # also gives every configuration on exactly those rows), so a full run fits a session.
    sparse: dict[str, int] = {configs[3][0]: 4, configs[4][0]: 4, configs[5][0]: 4} \
        if args.full else {}
    if args.full:
        # the deterministic help, re-measured on the tuned model: each switch flipped alone
        for seg, gr in ((not tuned.segment, tuned.ground), (tuned.segment, not tuned.ground)):
            v = Translator(onto, backend=tuned_b, segment=seg, ground=gr)
            v._constraint = tuned.constraint
            name = f"tuned constrained, {_switches(seg, gr)}"
            configs.append((name, v, "constrained"))
            sparse[name] = 2
    results["peak_rss_mb_transformers"] = rss_mb()
    if args.stress_only:
        configs = []
    if not args.no_llamacpp and not args.stress_only:
        try:
            from rosgpt_local.backends.llamacpp_backend import LlamaCppBackend

            t0 = time.perf_counter()
            lb = LlamaCppBackend(base_spec, threads=args.threads)   # the base GGUF: it applies no adapter
            results["load_seconds"]["llama.cpp"] = round(time.perf_counter() - t0, 2)
            lfew = Translator(onto, backend=lb, few_shot=True)
            t0 = time.perf_counter()
            lfew.constraint
            results["load_seconds"]["llama.cpp_grammar"] = round(time.perf_counter() - t0, 2)
            configs.append(("llama.cpp grammar, few-shot", lfew, "constrained"))
            configs.append(("llama.cpp free, few-shot", lfew, "free"))
        except Exception as e:  # noqa: BLE001 - the peer is optional; say why it is missing
            results["llamacpp_skipped"] = f"{type(e).__name__}: {e}"
            print(f"llama.cpp peer skipped: {results['llamacpp_skipped']}", file=sys.stderr)

    # One warm-up command per configuration (first-call costs: prompt-prefix cache, allocator) so
    # that the first scored command is not charged for them; the prefix costs are in load_seconds.
    t0 = time.perf_counter()
    for _, tr, mode in configs or [("", tuned, "constrained"), ("", tuned, "free")]:
        tr.translate("move forward 1 meter", mode=mode)
    results["load_seconds"]["warmup_all_configs"] = round(time.perf_counter() - t0, 2)
    print(f"{kind}: {len(rows)} dev rows x {len(configs)} configurations, interleaved", file=sys.stderr)
    recs: dict[str, list] = {name: [] for name, _, _ in configs}
    t_start = time.perf_counter()
    for i, row in enumerate(rows if configs else [], 1):  # --stress-only has no dev configurations
        for name, tr, mode in configs:
            if (i - 1) % sparse.get(name, 1) == 0:
                recs[name].append(run_config(tr, mode, row, world, executable))
        if i % 10 == 0 or i == len(rows):
            partial = HERE / "results" / f".bench_{kind}.partial.json"  # insurance for long runs
            partial.write_text(json.dumps({n: r for n, r in recs.items()}) + "\n", encoding="utf-8")
            el = time.perf_counter() - t_start
            print(f"  dev {i}/{len(rows)}  {el:.0f} s elapsed, ~{el / i * (len(rows) - i):.0f} s left", file=sys.stderr)
    results["configs"] = {name: {"summary": summarise(r), "records": r} for name, r in recs.items()}
    results["sparse_configs"] = sparse
    # for each sparseness k: every configuration on exactly the rows scored by those every k-th
    results["configs_on_sparse_rows"] = {}
    for k in sorted(set(sparse.values())):
        ids = {r["id"] for r in recs[next(n for n, v in sparse.items() if v == k)]}
        results["configs_on_sparse_rows"][str(k)] = {name: summarise([x for x in r if x["id"] in ids])
                                                     for name, r in recs.items() if sparse.get(name, 1) <= k}
    results["config_order"] = [name for name, _, _ in configs]

    if not args.stress_only:
        dev_by_line = {r["line"]: r for r in dev if r["source"] == "rosgpt_eval"}
        results["gpt_reference"] = gpt_reference(world, compiled, onto, dev_by_line, executable)

    if stress_n:
        lines = (eval_dir() / EVAL_FILE).read_text(encoding="utf-8").splitlines()[:stress_n]
        # free decoding on every 4th line: validity rates need no more, and the run fits a session
        k = args.stress_every
        stress = {"tuned constrained (default)": (tuned, "constrained", k), "tuned free": (tuned, "free", 4 * k)}
        srecs: dict[str, list] = {k: [] for k in stress}
        t_start = time.perf_counter()
        for i, text in enumerate(lines, 1):
            for name, (tr, mode, every_n) in stress.items():
                if (i - 1) % every_n == 0:
                    row = {"id": f"line-{i}", "text": text, "source": "rosgpt_eval"}
                    srecs[name].append(run_config(tr, mode, row, world, executable))
            if i % 50 == 0:
                el = time.perf_counter() - t_start
                print(f"  stress {i}/{len(lines)}  {el:.0f} s elapsed, ~{el / i * (len(lines) - i):.0f} s left",
                      file=sys.stderr)
        results["stress"] = {name: {"summary": summarise(r),
                                    "latencies_ms": [x["latency_ms"] for x in r],
                                    "failures": [x for x in r if not x["executable"]][:60]}
                             for name, r in srecs.items()}
        results["stress_lines"] = len(lines)
        results["stress_every"] = {name: e for name, (_, _, e) in stress.items()}
    results["peak_rss_mb_all"] = rss_mb()
    results["cold_start_seconds"] = cold_start()
    out = HERE / "results" / f"bench_{kind}.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(results, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {out.relative_to(ROOT)}", file=sys.stderr)
    from report import write_report

    if args.stress_only:
        full = HERE / "results" / "bench_full.json"
        if full.exists():
            write_report(json.loads(full.read_text(encoding="utf-8")))
    else:
        write_report(results)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
