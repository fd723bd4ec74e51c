"""Would 4-bit weights pay? One product at a time: the int8 copy's product against torch's CPU
int4 kernel (``_weight_int4pack_mm_for_cpu``, weights in groups of 32 with a scale and a zero
each), with fp32 and bf16 activations, and fp32 itself (issue 28, item 2: "int4 with a measured
margin"). The matrices are the tuned ground model's own (layer 10: q/k/v side by side, o,
gate/up side by side, down), fed random activations of one row (a one-token pass) and of 16 (a
checked chain); kernels interleaved round by round, the median of the rounds. The error is the
mean absolute difference from the fp32 product over its mean absolute value.

    python benchmarks/int4_products.py [--rounds 7]

Writes results/int4_products.json (REPORT.md shows it beside the engines).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import torch
import torch.nn.functional as F

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from run_benchmarks import machine  # noqa: E402

GROUP = 32
NAMES = ("q/k/v", "o", "gate/up", "down")


def int4(w: torch.Tensor):
    """``w`` as torch's CPU int4 kernel takes it: packed 4-bit codes, per group of GROUP a scale
    and a zero (asymmetric, the zero at the group's minimum)."""
    out, inp = w.shape
    g = w.reshape(out, inp // GROUP, GROUP)
    lo, hi = g.amin(-1, keepdim=True), g.amax(-1, keepdim=True)
    scale = ((hi - lo) / 15).clamp(min=1e-8)
    codes = ((g - lo) / scale).round().clamp(0, 15).to(torch.int32).reshape(out, inp)
    packed = torch.ops.aten._convert_weight_to_int4pack_for_cpu(codes, 1)
    # the kernel computes (code - 8) * scale + zero: its zero is the group's minimum + 8 scales
    sz = torch.stack([scale.squeeze(-1), (lo + 8 * scale).squeeze(-1)], -1).transpose(0, 1).contiguous()
    return packed, sz


def kernels(w: torch.Tensor) -> dict:
    from rosgpt_local.backends.int8 import Int8Matrix

    m8 = Int8Matrix(w.clone())
    packed, sz = int4(w)
    szb = sz.bfloat16()
    return {
        "fp32": lambda x: F.linear(x, w),
        "int8 (the engine's)": m8,
        "int4, fp32 activations": lambda x: torch.ops.aten._weight_int4pack_mm_for_cpu(x, packed, GROUP, sz),
        "int4, bf16 activations": lambda x: torch.ops.aten._weight_int4pack_mm_for_cpu(
            x.bfloat16(), packed, GROUP, szb
        ).float(),
    }


def timed(f, x, n: int) -> float:
    t = time.perf_counter()
    for _ in range(n):
        f(x)
    return (time.perf_counter() - t) / n * 1e6


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    from rosgpt_local import Translator

    layer = Translator().backend.fp32.module.layers[10][2]
    mats = [torch.cat(p.parts) for p in layer]
    g = torch.Generator().manual_seed(0)
    res: dict = {"machine": machine(), "rounds": a.rounds, "group": GROUP, "products": []}
    with torch.inference_mode():
        for name, w in zip(NAMES, mats, strict=True):
            ks = kernels(w)
            for rows in (1, 16):
                x = torch.randn(rows, w.shape[1], generator=g)
                want = F.linear(x, w)
                err = {k: float((f(x) - want).abs().mean() / want.abs().mean()) for k, f in ks.items()}
                n = 400 if rows == 1 else 100
                for f in ks.values():
                    timed(f, x, 20)  # warm
                us: dict = {k: [] for k in ks}
                for _ in range(a.rounds):  # interleaved: each round times every kernel once
                    for k, f in ks.items():
                        us[k].append(timed(f, x, n))
                row = {"product": name, "shape": list(w.shape), "rows": rows,
                       "us": {k: round(statistics.median(v), 1) for k, v in us.items()},
                       "rel_error": {k: round(v, 4) for k, v in err.items()}}
                res["products"].append(row)
                print(json.dumps(row), flush=True)
    (HERE / "results" / "int4_products.json").write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
