"""int8 matrix products for the fast engine's drafting copy: weights and activations in 8 bits.

Weights get one scale per output row; activations are quantised per call, one scale for the whole
input (torch's dynamic quantisation kernels, fbgemm/onednn, in the CPU wheel). How many bits the
activations may use depends on the CPU, and this module measures it rather than guessing:

- with VNNI (``vpdpbusd``: AVX-512 VNNI, AVX-VNNI) products are summed in 32 bits, and the full
  8-bit range of the activations halves the mean logit error of torch's default 7 bits;
- with AVX2 alone (``vpmaddubsw``) two u8 x s8 products are summed in a *saturating* 16-bit lane:
  255 x 127 x 2 overflows it, and 8-bit activations wreck the logits (measured here on an AMD EPYC
  without VNNI: argmax agreed with fp32 at 49 of 106 reply tokens, against 106 of 106 with 7 bits).
  That is why torch defaults to 7 bits (``reduce_range=True``) on x86.

``full_range()`` runs one product whose pairs would saturate (all activations at 255, all weights
at 127) and says whether it came out right; ``activation_bits()`` is 8 or 7 accordingly.

    >>> m = Int8Matrix(torch.randn(960, 576))                       # doctest: +SKIP
    >>> m(torch.randn(3, 576)).shape                                 # doctest: +SKIP
    torch.Size([3, 960])
"""

from __future__ import annotations

import copy
import functools
import warnings

import torch

__all__ = ["Int8Linear", "Int8Matrix", "activation_bits", "full_range", "int8_copy"]


def _pack(w: torch.Tensor):
    """``w`` (out x in) as a packed int8 weight, one scale per output row: what quantize_dynamic
    with ``per_channel_dynamic_qconfig`` packs, without building modules (~2x faster)."""
    from torch.ao.quantization import per_channel_dynamic_qconfig

    with warnings.catch_warnings():
        # torch marks the eager quantisation API deprecated in favour of torchao, which is not a
        # dependency here; the kernels are the same and ship in the CPU wheel.
        warnings.simplefilter("ignore")
        observer = per_channel_dynamic_qconfig.weight()
        observer(w)
        scale, zero = observer.calculate_qparams()
        q = torch.quantize_per_channel(w, scale.float(), zero.long(), 0, torch.qint8)
        return torch.ops.quantized.linear_prepack(q, None)


@functools.cache
def full_range() -> bool:
    """Whether this CPU's int8 kernel sums 8-bit activation products without saturating."""
    w = torch.ones(8, 64)  # quantised to 127 per row
    x = torch.ones(1, 64)  # quantised to 255 (zero point 0: the range always includes 0)
    y = torch.ops.quantized.linear_dynamic(x, _pack(w), reduce_range=False)
    return bool(torch.allclose(y, torch.full_like(y, 64.0), rtol=0.02))


def activation_bits() -> int:
    """The bits the int8 products give the activations on this CPU: 8, or 7 where 8 saturate."""
    return 8 if full_range() else 7


class Int8Matrix:
    """``x @ w.T`` in int8: the product every int8 layer of the fast engine runs."""

    def __init__(self, w: torch.Tensor):
        self._packed = _pack(w.detach().float().contiguous())
        self._reduce = not full_range()

    def __call__(self, x: torch.Tensor) -> torch.Tensor:
        return torch.ops.quantized.linear_dynamic(x, self._packed, reduce_range=self._reduce)


class Int8Linear(torch.nn.Module):
    """A Linear module over an ``Int8Matrix`` (for transformers' blocks, any architecture)."""

    def __init__(self, linear: torch.nn.Linear):
        super().__init__()
        self.in_features, self.out_features = linear.in_features, linear.out_features
        self._matrix = Int8Matrix(linear.weight)
        self.bias = None if linear.bias is None else linear.bias.detach().float().clone()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self._matrix(x)
        return y if self.bias is None else y + self.bias


def int8_copy(body: torch.nn.Module) -> torch.nn.Module:
    """A copy of ``body`` whose Linear layers are ``Int8Linear``, sharing every other tensor."""
    shared = {id(t): t for t in body.parameters()}
    copied = copy.deepcopy(body, memo=shared)
    for name, module in list(copied.named_modules()):
        if isinstance(module, torch.nn.Linear):
            parent, _, attr = name.rpartition(".")
            setattr(copied.get_submodule(parent) if parent else copied, attr, Int8Linear(module))
    return copied
