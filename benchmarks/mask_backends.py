"""Per-step cost of choosing a constrained token, three ways, on the real grammar and model head.

    python benchmarks/mask_backends.py [--repeats 200]

Walks the grammar states of well-formed replies (the ontology's examples) and, at every state
where the model has a choice, times (interleaved, same hidden state):

- **walk**: the fast engine's way: the state's cached allowed-id tensor, the head over those rows
  only, argmax (``grammar_walk.GrammarWalk`` + ``FastBackend._logits``);
- **bitmask**: outlines-core's own kernels: ``fill_next_token_bitmask`` from a ``Guide``, the full
  49152-row head, ``apply_token_bitmask_inplace``, argmax;
- **list**: the old loop's way: the Index's Python list, a bool mask built from it, the full head,
  ``masked_fill``, argmax.

Prints median microseconds per step and checks that all three pick the same token.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=200)
    ap.add_argument("--threads", type=int, default=2)
    args = ap.parse_args(argv)
    import torch
    from outlines_core import Guide
    from outlines_core.kernels.torch import allocate_token_bitmask, apply_token_bitmask_inplace, fill_next_token_bitmask

    from rosgpt_local import Translator
    from rosgpt_local.backends.fast_backend import FastBackend
    from rosgpt_local.prompt import render_steps
    from rosgpt_local.registry import resolve_model

    torch.set_num_threads(args.threads)
    b = FastBackend(resolve_model(None))
    tr = Translator(backend=b)
    walk = tr.constraint
    head, vocab = b.head, b.vocab_size
    h = torch.randn(head.shape[1])
    times: dict[str, list[float]] = {"walk": [], "bitmask": [], "list": []}
    steps = disagreements = 0
    with torch.inference_mode():
        for reply in (render_steps(ex.steps) for ex in tr.ontology.examples):
            guide = Guide(walk.index)
            state = walk.initial
            for tok in b.tokenizer(reply, add_special_tokens=False)["input_ids"]:
                info = walk.info(state)
                if len(info.allowed) > 1:
                    steps += 1
                    mask = allocate_token_bitmask(vocab)
                    picks = {}
                    for _ in range(args.repeats // 10):
                        t = time.perf_counter()
                        picks["walk"] = int(info.allowed[int(torch.argmax(b._logits(h, info.allowed)))])
                        times["walk"].append(time.perf_counter() - t)
                        t = time.perf_counter()
                        fill_next_token_bitmask(guide, mask)
                        logits = torch.mv(head, h)
                        apply_token_bitmask_inplace(logits.unsqueeze(0), mask)
                        picks["bitmask"] = int(torch.argmax(logits))
                        times["bitmask"].append(time.perf_counter() - t)
                        t = time.perf_counter()
                        allowed = walk.index.get_allowed_tokens(state)
                        m = torch.ones(vocab, dtype=torch.bool)
                        m[torch.tensor([a for a in allowed if a < vocab], dtype=torch.long)] = False
                        picks["list"] = int(torch.argmax(torch.mv(head, h).masked_fill(m, float("-inf"))))
                        times["list"].append(time.perf_counter() - t)
                    disagreements += len(set(picks.values())) > 1
                guide.advance(tok, return_tokens=False)
                state = walk.next_state(state, tok)
    print(f"{steps} choice states from {len(tr.ontology.examples)} example replies; torch threads "
          f"{torch.get_num_threads()}; disagreements between the three: {disagreements}")
    for k, v in times.items():
        print(f"{k:8s} median {1e6 * statistics.median(v):8.0f} us per step   p95 "
              f"{1e6 * sorted(v)[int(0.95 * len(v))]:8.0f} us")
    return 1 if disagreements else 0


if __name__ == "__main__":
    raise SystemExit(main())
