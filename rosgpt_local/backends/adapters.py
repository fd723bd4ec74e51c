"""A LoRA adapter file as serving reads it: safetensors with peft's key names
(``base_model.model.<module>.lora_A.weight``) and its r and alpha in the header, merged into the
weights once at start-up (:func:`merge_adapter`), so a tuned model costs exactly what the base model
costs per token. Training writes the same format (``training/lora.py``). A server's other robots,
adapters on the same base, apply theirs at run time instead (:func:`adapter_difference`,
``FastBackend(share=...)``): one copy of the weights for every robot.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import torch
from torch import nn

from ..errors import ModelError

__all__ = [
    "ADAPTER_PREFIX",
    "Factors",
    "adapter_difference",
    "merge_adapter",
    "read_adapter",
    "read_adapter_header",
    "sha256_file",
]

ADAPTER_PREFIX = "base_model.model."  # peft's prefix of every adapted module's name


def sha256_file(path: Path) -> str:
    """The sha256 of a file, read in 1 MiB blocks."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


Factors = dict[str, tuple[torch.Tensor, torch.Tensor]]  # module name -> (A, B): its weight + B @ A


def read_adapter_header(path: Path) -> tuple[int, float]:
    """An adapter file's (r, lora_alpha), from its header; ModelError where it has none."""
    from safetensors import safe_open

    with safe_open(str(path), framework="pt") as f:
        meta = f.metadata() or {}
    try:
        alpha = float(meta["lora_alpha"])
        return int(meta["r"]), int(alpha) if alpha.is_integer() else alpha
    except (KeyError, ValueError):
        raise ModelError(f"adapter file {path} has no r / lora_alpha in its header") from None


def read_adapter(path: Path, sha256: str | None = None) -> tuple[float, Factors]:
    """An adapter file's scale (lora_alpha / r) and its (A, B) per adapted module, fp32.
    ModelError names the file when it is missing, altered (sha256) or has no r / lora_alpha."""
    from safetensors import safe_open

    path = Path(path)
    if not path.is_file():
        raise ModelError(f"adapter file {path} is missing")
    if sha256 and sha256_file(path) != sha256:
        raise ModelError(
            f"adapter file {path} does not match its sha256 {sha256[:12]}...: it was altered "
            "or truncated; restore it from the repository"
        )
    r, alpha = read_adapter_header(path)
    scale = alpha / r
    with safe_open(str(path), framework="pt") as f:
        names = sorted({k[len(ADAPTER_PREFIX) :].rsplit(".lora_", 1)[0] for k in f.keys()})
        factors = {
            n: (
                f.get_tensor(f"{ADAPTER_PREFIX}{n}.lora_A.weight").float(),
                f.get_tensor(f"{ADAPTER_PREFIX}{n}.lora_B.weight").float(),
            )
            for n in names
        }
    return scale, factors


@torch.no_grad()
def merge_adapter(model: nn.Module, path: Path, sha256: str | None = None) -> int:
    """Add ``scale * B @ A`` into each adapted weight of ``model``; returns how many layers.
    ModelError names the file when it is missing, altered (sha256) or does not fit the model."""
    path = Path(path)
    scale, factors = read_adapter(path, sha256)
    for name, (a, b) in factors.items():
        try:
            layer = model.get_submodule(name)
        except AttributeError:
            raise ModelError(f"adapter {path.name} adapts {name!r}, which this model does not have") from None
        shape = tuple(layer.get_parameter("weight").shape)
        if (b.shape[0], a.shape[1]) != shape:
            raise ModelError(f"adapter {path.name}: {name} is {b.shape[0]}x{a.shape[1]}, the model's is {shape}")
        layer.get_parameter("weight").add_(scale * (b @ a))
    return len(factors)


def adapter_difference(have: dict | None, want: dict | None) -> Factors:
    """Low-rank factors that take a model with adapter ``have`` merged in to one with ``want``
    merged in (each a ModelSpec's ``adapter``, None for the bare base): per module, A stacks
    want's A over have's and B puts ``scale * B`` of want beside ``-scale * B`` of have, so
    ``W + B @ A`` is the base weight plus want's update less have's (rank r of each, summed).
    A robot's fast engine applies them at run time over another robot's weights
    (``FastBackend(share=...)``) instead of holding a merged copy of its own."""
    sides = []
    for adapter, sign in ((want, 1.0), (have, -1.0)):
        if adapter is not None:
            scale, factors = read_adapter(Path(adapter["path"]), adapter.get("sha256"))
            sides.append((sign * scale, factors))
    out: Factors = {}
    for name in sorted({n for _, f in sides for n in f}):
        parts = [(f[name][0], s * f[name][1]) for s, f in sides if name in f]
        out[name] = (torch.cat([a for a, _ in parts]), torch.cat([b for _, b in parts], dim=1))
    return out
