"""The int8 copy against the fp32 model, and the margin the "fast" engine's gate needs.

    python benchmarks/quantisation.py [--n 200] [--seed 4242] [--threads 2]

On ``--n`` commands from the training generator (``--seed`` is not the training seed; no dev-set
or evaluation text is used, since the margin is chosen from these numbers):

1. **Logit error**, teacher-forced on the fp32 model's own replies: mean |int8 - fp32| logit and
   how often the argmax agrees, for torch's ``DynamicQuantizedLinear`` (7-bit activations) with
   its own prefix cache (the engine before), the same with the fp32 prefix cache, our int8 copy
   with 8-bit activations forced, our int8 copy without smoothing, and our int8 copy as the
   engine runs it (8-bit activations where this CPU's kernel sums them without saturating, 7-bit
   otherwise: ``backends/int8.py``; smoothed on the ontology's examples: ``lean_llama.smoothed``),
   all from the fp32 prefix cache.
2. **The gate**: the int8 copy's reply and its margins (top choice minus runner-up, in logits,
   at every choice it made) against the fp32 model's reply, per command; for each threshold, how
   many replies would stand unchecked, how many of those differ from fp32's, and how many part
   from fp32's at a choice the int8 copy won by the threshold or more (the engine checks a reply
   up to its last close choice, so only those would come out wrong).

Writes results/quantisation_KIND.json, KIND being this CPU's int8 kernel ("vnni": 8-bit activations
summed without saturating; "avx2": 7-bit ones), so that a run on one kind of CPU keeps the other's:
the error and the margin differ between them, and REPORT.md shows each kind beside the other.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from run_benchmarks import machine  # noqa: E402

RESULTS = HERE / "results"
THRESHOLDS = (0.5, 1, 1.5, 2, 2.5, 3, 4, 5, 6)


def kind() -> str:
    """This CPU's kind of int8 kernel, as the results file names it."""
    from rosgpt_local.backends.int8 import full_range

    return "vnni" if full_range() else "avx2"


def margin_needed(gate: dict) -> float | None:
    """The smallest threshold from which on no reply that differs from fp32's would stand
    unchecked (None: not even the largest)."""
    ok = None
    for t in sorted(gate, key=float, reverse=True):
        if gate[t]["stand_but_differ"]:
            break
        ok = float(t)
    return ok


def _old_int8(body):
    """torch's dynamic int8 Linear as it comes (reduce_range=True), sharing the rest of ``body``."""
    import copy
    import warnings

    import torch
    from torch.ao.quantization import per_channel_dynamic_qconfig, quantize_dynamic

    shared = {id(t): t for t in body.parameters()}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return quantize_dynamic(copy.deepcopy(body, memo=shared), {torch.nn.Linear: per_channel_dynamic_qconfig})


def logit_error(b, hf, seqs, variants) -> dict:
    import torch

    from rosgpt_local.backends.body import Body

    def run(body, prefix_body, pre, suf, rep):
        fed = Body(body)  # the prefix through ``prefix_body``'s cache (transformers'), the rest through ``body``
        h = fed(suf + rep, fed.adopt(Body(prefix_body).prefill(pre)))
        return h[len(suf) - 1 : -1] @ b.head.t()

    out = {}
    with torch.inference_mode():
        ref = [run(hf, hf, *s) for s in seqs]
        for name, (body, prefix_body) in variants.items():
            err = agree = n = 0.0
            for s, want in zip(seqs, ref, strict=True):
                got = run(body, prefix_body, *s)
                err += float((got - want).abs().mean()) * len(want)
                agree += int((got.argmax(1) == want.argmax(1)).sum())
                n += len(want)
            out[name] = {"mean_abs_logit_error": round(err / n, 3), "argmax_agrees": int(agree), "positions": int(n)}
            print(f"  {name}: mean |dlogit| {err / n:.3f}, argmax agrees {int(agree)}/{int(n)}", flush=True)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--seed", type=int, default=4242)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    import torch

    torch.set_num_threads(args.threads)
    from rosgpt_local import Translator, load_ontology
    from rosgpt_local.backends import load_backend
    from rosgpt_local.prompt import build_messages
    from rosgpt_local.registry import resolve_model
    from rosgpt_local.training.data import generate

    onto = load_ontology(None)
    texts = [s.text for s in generate(onto, args.n, seed=args.seed)]
    b = load_backend(resolve_model(None), "fast-exact", threads=args.threads)
    tr = Translator(onto, backend=b)
    tr.translate("move forward 1 meter")
    tr.translate("turn left")  # the second command builds the int8 copy
    res: dict = {"machine": machine(), "n": args.n, "seed": args.seed, "model": b.spec.name}
    t0 = time.perf_counter()
    rows = []
    for i, text in enumerate(texts):
        pre, suf = b.split_prompt(build_messages(onto, text, tr.few_shot, tr.prompt))
        b.verify_margin = 0.0  # every int8 reply stands: the int8 copy's answer, and its margins
        g8 = b.generate(pre, suf, tr.constraint)
        margin, margins = b.last_margin, list(b.last_margins)
        b.verify_margin = None  # every reply is checked: the fp32 model's answer
        g32 = b.generate(pre, suf, tr.constraint)
        part = next((j for j, (x, y) in enumerate(zip(g8.token_ids, g32.token_ids, strict=False)) if x != y),
                    min(len(g8.token_ids), len(g32.token_ids)))
        same = g8.token_ids == g32.token_ids
        # the int8 copy's margin at the choice where the two replies part (None: forced there)
        at = None if same or part >= len(margins) else margins[part]
        rows.append({"margin": margin, "same": same, "ids32": g32.token_ids, "parting_margin": at,
                     "part": None if same else part,
                     "margins": [m for m in margins if m is not None], "choice_at": [j for j, m in enumerate(margins) if m is not None]})
        if (i + 1) % 50 == 0:
            print(f"  {i + 1}/{len(texts)} {time.perf_counter() - t0:.0f} s", file=sys.stderr, flush=True)
    differ = sorted(r["margin"] for r in rows if not r["same"])
    res["replies_differ"] = len(differ)
    res["margins_of_differing_replies"] = [round(m, 3) for m in differ]
    parting = sorted(r["parting_margin"] for r in rows if not r["same"])
    res["parting_margins"] = [round(m, 3) if m is not None else None for m in parting]
    res["gate"] = {
        str(t): {"stand": sum(r["margin"] >= t for r in rows),
                 "stand_but_differ": sum(r["margin"] >= t and not r["same"] for r in rows),
                 # checked only up to its last choice closer than t, a reply would still come out
                 # wrong where the two replies part at a choice the int8 copy won by t or more
                 "parted_at_a_wide_choice": sum(not r["same"] and (r["parting_margin"] is None
                                                                   or r["parting_margin"] >= t) for r in rows),
                 # ... and after the reply's last close choice, where a check that stopped there
                 # would not reach
                 "parted_after_the_last_close_choice": sum(
                     not r["same"] and r["margin"] < t
                     and r["part"] > max(j for j, m in zip(r["choice_at"], r["margins"], strict=True) if m < t)
                     for r in rows)}
        for t in THRESHOLDS}
    print(f"int8 replies that differ from fp32: {len(differ)}/{len(rows)}; their smallest margins: {res['margins_of_differing_replies']}")
    print(f"  margins at the choice where they part: {res['parting_margins']}")
    for t, g in res["gate"].items():
        print(f"  gate at {t}: {g['stand']}/{len(rows)} stand unchecked, {g['stand_but_differ']} of them differ; "
              f"{g['parted_at_a_wide_choice']} part at a wide choice, "
              f"{g['parted_after_the_last_close_choice']} after the last close one")
    # Teacher-forced logit error on the first 40 commands' fp32 replies.
    seqs = []
    for text, r in zip(texts[:40], rows, strict=False):
        pre, suf = b.split_prompt(build_messages(onto, text, tr.few_shot, tr.prompt))
        seqs.append((pre, suf, r["ids32"]))
    from rosgpt_local.backends.int8 import activation_bits, full_range
    from rosgpt_local.backends.lean_llama import LeanLlama

    plain = LeanLlama(b.fp32.module, int8=True)  # the engine's int8 copy without smoothing
    hf = b.model.get_decoder()  # transformers' fp32 blocks: the reference, and what torch's int8 wraps
    old = _old_int8(hf)
    forced8 = LeanLlama(b.model, int8=True, bits=8)  # whatever this CPU's kernel does with them
    bits = activation_bits()
    res["activation_bits"], res["full_range_kernel"], res["kind"] = bits, full_range(), kind()
    from rosgpt_local.backends.fast_backend import verify_margin

    res["engine_margin"], res["margin_needed"] = verify_margin(bits), margin_needed(res["gate"])
    print(f"the engine's margin for {bits}-bit activations: {res['engine_margin']}; "
          f"no differing reply stands from {res['margin_needed']} on")
    res["logit_error"] = logit_error(b, hf, seqs, {
        "torch DynamicQuantizedLinear (7-bit activations), its own prefix cache (before)": (old, old),
        "torch DynamicQuantizedLinear (7-bit activations), fp32 prefix cache": (old, hf),
        "our int8 copy, 8-bit activations forced, fp32 prefix cache": (forced8, hf),
        f"our int8 copy, {bits}-bit activations, not smoothed, fp32 prefix cache": (plain, hf),
        f"our int8 copy as the engine runs it here ({bits}-bit activations, smoothed on the ontology's examples), "
        "fp32 prefix cache (now)":
            (b.int8.module, hf)})
    res["seconds"] = round(time.perf_counter() - t0)
    out = RESULTS / f"quantisation_{kind()}.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
