"""A soup: one adapter that is the mean of several training runs' LoRA deltas.

Two runs of one recipe that differ only in a seed or a few phrasing lines get different rows of a
dev set right: on the arm, 21 rows gained and 11 lost from one run to the next, 9 and 11 from that
one to a third, each run about as good as the last (benchmarks/results/robot_candidates_*). The mean
of the runs' weight deltas (a uniform "model soup", Wortsman et al., 2022: fine-tunes of one base
averaged in weight space) keeps what they agree on and damps what each learnt by chance; it costs
no training and no time per command, since the engine merges it into the weights once at load
like any adapter. It is stored exactly, as the runs' factors side by side:

    delta = (1/k) * sum_i (alpha/r) * B_i @ A_i
          = (k*alpha / (k*r)) * [B_1 ... B_k] / k @ [A_1; ...; A_k]

so the soup is an ordinary LoRA file of rank k*r and alpha k*alpha (the same alpha/r scale).

    >>> soup([Path("runs/a"), Path("runs/b")], Path("runs/ab"))      # doctest: +SKIP
    {'parts': [...], 'rank': 32, 'alpha': 64, ...}
"""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import InputError

__all__ = ["soup"]


def soup(runs: list[Path], out: Path) -> dict:
    """Write ``out/adapter.safetensors``, the mean of the runs' deltas, and ``out/train_log.json``
    with each run's log (its recipe, data sha256 and files: what ``install`` records). The runs
    must share a base model, an ontology, a rank and alpha, and adapt the same modules."""
    import torch
    from safetensors import safe_open
    from safetensors.torch import save_file

    from ..backends.adapters import read_adapter_header, sha256_file
    from ..errors import ModelError

    runs = [Path(r) for r in runs]
    if len(runs) < 2:
        raise InputError(f"a soup needs two or more run folders, got {len(runs)}")
    logs, heads = [], []
    for r in runs:
        log_file, adapter = r / "train_log.json", r / "adapter.safetensors"
        if not (log_file.is_file() and adapter.is_file()):
            raise InputError(f"{r}: not a finished training run (no train_log.json and adapter.safetensors)")
        logs.append(json.loads(log_file.read_text(encoding="utf-8")))
        if "parts" in logs[-1]:
            raise InputError(f"{r}: a soup already; give the runs it was made of")
        try:
            heads.append(read_adapter_header(adapter))
        except ModelError as e:
            raise InputError(str(e)) from None
    first = logs[0]["recipe"]
    for r, log, head in zip(runs[1:], logs[1:], heads[1:], strict=True):
        for key in ("base", "ontology"):
            if log["recipe"][key] != first[key]:
                raise InputError(f"{r}: {key} {log['recipe'][key]!r}, not {first[key]!r} as {runs[0]}'s")
        if head != heads[0]:
            raise InputError(f"{r}: rank and alpha {head}, not {heads[0]} as {runs[0]}'s")
    files = [safe_open(str(r / "adapter.safetensors"), framework="pt") for r in runs]
    names = [sorted(f.keys()) for f in files]
    for r, n in zip(runs[1:], names[1:], strict=True):
        if n != names[0]:
            raise InputError(f"{r}: adapts other modules than {runs[0]}")
    k = len(runs)
    tensors = {}
    for name in names[0]:
        parts = [f.get_tensor(name) for f in files]
        if name.endswith("lora_A.weight"):
            tensors[name] = torch.cat(parts, 0).contiguous()
        else:  # lora_B: the 1/k of the mean
            tensors[name] = (torch.cat(parts, 1) / k).contiguous()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rank, alpha = heads[0]
    meta = {"r": str(rank * k), "lora_alpha": str(float(alpha * k)), "format": "peft-lora"}
    save_file(tensors, str(out / "adapter.safetensors"), metadata=meta)
    made = {
        "parts": logs,
        "runs": [str(x) for x in runs],
        "rank": rank * k,
        "alpha": alpha * k,
        "adapter_sha256": sha256_file(out / "adapter.safetensors"),
    }
    (out / "train_log.json").write_text(json.dumps(made, indent=1) + "\n", encoding="utf-8")
    return made
