"""LoRA, small enough to read: low-rank updates ``W + (alpha/r) * B @ A`` on chosen Linear layers.

Training wraps the layers (:func:`add_lora`), so only A and B learn; the result is saved as
safetensors with peft's key names (``base_model.model.<module>.lora_A.weight``). Serving merges
the update into the weights once at start-up (``backends/adapters.py``, which owns the file format),
so a tuned model costs exactly what the base model costs per token.
"""

from __future__ import annotations

import math
from pathlib import Path

import torch
from torch import nn

from ..backends.adapters import ADAPTER_PREFIX, sha256_file
from ..errors import ModelError

__all__ = [
    "LoRALinear",
    "add_lora",
    "adapter_tensors",
    "save_adapter",
    "DEFAULT_TARGETS",
]

DEFAULT_TARGETS = ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj")


class LoRALinear(nn.Module):
    """``base(x) + scale * x A^T B^T``; B starts at zero, so training starts from the base model."""

    def __init__(self, base: nn.Linear, r: int, alpha: float):
        super().__init__()
        self.base, self.scale = base, alpha / r
        self.lora_A = nn.Parameter(torch.empty(r, base.in_features))
        self.lora_B = nn.Parameter(torch.zeros(base.out_features, r))
        nn.init.kaiming_uniform_(self.lora_A, a=math.sqrt(5))

    def forward(self, x):
        return self.base(x) + (x @ self.lora_A.t() @ self.lora_B.t()) * self.scale


def add_lora(model: nn.Module, r: int, alpha: float, targets=DEFAULT_TARGETS) -> dict[str, LoRALinear]:
    """Freeze ``model`` and wrap every Linear whose name ends in one of ``targets``."""
    for p in model.parameters():
        p.requires_grad_(False)
    wrapped: dict[str, LoRALinear] = {}
    for name, module in list(model.named_modules()):
        if isinstance(module, nn.Linear) and name.rsplit(".", 1)[-1] in targets:
            parent_name, _, attr = name.rpartition(".")
            lora = LoRALinear(module, r, alpha)
            setattr(model.get_submodule(parent_name), attr, lora)
            wrapped[name] = lora
    if not wrapped:
        raise ModelError(f"no Linear layer named {list(targets)} in {type(model).__name__}")
    return wrapped


def adapter_tensors(wrapped: dict[str, LoRALinear], dtype=torch.float16) -> dict[str, torch.Tensor]:
    """The LoRA factors of ``wrapped`` as named tensors (peft's key names), ready for safetensors."""
    out = {}
    for name, m in wrapped.items():
        out[f"{ADAPTER_PREFIX}{name}.lora_A.weight"] = m.lora_A.detach().to(dtype).contiguous()
        out[f"{ADAPTER_PREFIX}{name}.lora_B.weight"] = m.lora_B.detach().to(dtype).contiguous()
    return out


def save_adapter(wrapped: dict[str, LoRALinear], path: Path, r: int, alpha: float) -> str:
    """Write the adapter (fp16) with its r and alpha in the header; returns its sha256."""
    from safetensors.torch import save_file

    path.parent.mkdir(parents=True, exist_ok=True)
    save_file(
        adapter_tensors(wrapped), str(path), metadata={"r": str(r), "lora_alpha": str(alpha), "format": "peft-lora"}
    )
    return sha256_file(path)
