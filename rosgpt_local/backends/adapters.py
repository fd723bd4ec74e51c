"""A LoRA adapter file as serving reads it: safetensors with peft's key names
(``base_model.model.<module>.lora_A.weight``) and its r and alpha in the header, merged into the
weights once at start-up (:func:`merge_adapter`), so a tuned model costs exactly what the base model
costs per token. Training writes the same format (``training/lora.py``).
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import torch
from torch import nn

from ..errors import ModelError

__all__ = ["ADAPTER_PREFIX", "merge_adapter", "sha256_file"]

ADAPTER_PREFIX = "base_model.model."  # peft's prefix of every adapted module's name


def sha256_file(path: Path) -> str:
    """The sha256 of a file, read in 1 MiB blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


@torch.no_grad()
def merge_adapter(model: nn.Module, path: Path, sha256: str | None = None) -> int:
    """Add ``scale * B @ A`` into each adapted weight of ``model``; returns how many layers.
    ModelError names the file when it is missing, altered (sha256) or does not fit the model."""
    from safetensors import safe_open

    path = Path(path)
    if not path.is_file():
        raise ModelError(f"adapter file {path} is missing")
    if sha256 and sha256_file(path) != sha256:
        raise ModelError(
            f"adapter file {path} does not match its sha256 {sha256[:12]}...: it was altered "
            "or truncated; restore it from the repository"
        )
    with safe_open(str(path), framework="pt") as f:
        meta = f.metadata() or {}
        try:
            scale = float(meta["lora_alpha"]) / float(meta["r"])
        except (KeyError, ValueError):
            raise ModelError(f"adapter file {path} has no r / lora_alpha in its header") from None
        names = sorted({k[len(ADAPTER_PREFIX) :].rsplit(".lora_", 1)[0] for k in f.keys()})
        for name in names:
            try:
                layer = model.get_submodule(name)
            except AttributeError:
                raise ModelError(f"adapter {path.name} adapts {name!r}, which this model does not have") from None
            a = f.get_tensor(f"{ADAPTER_PREFIX}{name}.lora_A.weight").float()
            b = f.get_tensor(f"{ADAPTER_PREFIX}{name}.lora_B.weight").float()
            shape = tuple(layer.get_parameter("weight").shape)
            if (b.shape[0], a.shape[1]) != shape:
                raise ModelError(f"adapter {path.name}: {name} is {b.shape[0]}x{a.shape[1]}, the model's is {shape}")
            layer.weight += scale * (b @ a)
    return len(names)
