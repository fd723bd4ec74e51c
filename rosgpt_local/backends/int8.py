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

Where the width does not saturate, the products are exact integer sums (int32), so the only
error is the rounding of both factors, and ``rounding_bound`` gives it per activation width: the
tests hold the kernel to it on every CPU, and find the saturating width outside it. Fusing
products (q, k and v as one matrix) changes nothing: the same input gets the same scale, each
output row its own, and the integer sums are the same sums. What *can* part two int8 pipelines
is a last-bit difference in their fp32 inputs: a value next to a rounding boundary goes to the
other level, one step of the activation scale, and the layers after it amplify that (measured on
SmolLM2 with transformers' attention beside ours, ~1e-6 apart: 53 of 100 one-token passes parted
by more than 1e-4 with 7-bit activations, 79 of 100 with 8, whose steps are half as wide). Two
int8 pipelines are equal only where they do the same fp32 arithmetic.

    >>> m = Int8Matrix(torch.randn(960, 576))                       # doctest: +SKIP
    >>> m(torch.randn(3, 576)).shape                                 # doctest: +SKIP
    torch.Size([3, 960])
"""

from __future__ import annotations

import copy
import functools
import warnings

import torch

__all__ = ["BITS", "Int8Linear", "Int8Matrix", "activation_bits", "full_range", "int8_copy", "rounding_bound"]

BITS = (7, 8)  # the activation widths the kernels offer: 7 (reduce_range) or 8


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


def _bits(bits: int | None) -> int:
    if bits is None:
        return activation_bits()
    if bits not in BITS:
        raise ValueError(f"activation bits must be one of {BITS}, not {bits!r}")
    return bits


def rounding_bound(w: torch.Tensor, x: torch.Tensor, bits: int) -> torch.Tensor:
    """The largest |int8 - fp32| that rounding alone can give ``x @ w.T`` (one bound per output).

    With x_j = s (q_j - z) + e_j (|e_j| <= s / 2: the range always holds x's min, max and 0, so
    nothing is clipped by more than the zero point's half-step nudge) and w_ij = t_i p_ij + f_ij
    (|f_ij| <= t_i / 2, symmetric per row), the error of one output is at most
    (s / 2) sum_j |w_ij| + (t_i / 2) sum_j |x_j| + K s t_i / 4, plus the fp32 sums' own rounding.
    ``s`` is the activation scale of ``bits``: the range over 2 ** bits - 1 levels."""
    x2 = x.reshape(-1, x.shape[-1]).double()
    w = w.double()
    s = (x2.max().clamp(min=0) - x2.min().clamp(max=0)) / (2**bits - 1)
    t = w.abs().amax(1) / 127.5  # the weight observer's symmetric per-row scale
    k = w.shape[1]
    bound = s / 2 * w.abs().sum(1) + x2.abs().sum(1, keepdim=True) * t / 2 + k * s * t / 4
    fp32 = 1e-5 * (x2.abs() @ w.abs().t())  # both sides' fp32 sums and the dequantisation
    return (bound + fp32).reshape(*x.shape[:-1], w.shape[0])


class Int8Matrix:
    """``x @ w.T`` in int8: the product every int8 layer of the fast engine runs, with ``bits``
    activation bits (default: this CPU's ``activation_bits()``; 8 where that saturates only to
    measure it, benchmarks/quantisation.py)."""

    def __init__(self, w: torch.Tensor, bits: int | None = None):
        self._packed = _pack(w.detach().float().contiguous())
        self.bits = _bits(bits)
        self._reduce = self.bits == 7

    def __call__(self, x: torch.Tensor) -> torch.Tensor:
        return torch.ops.quantized.linear_dynamic(x, self._packed, reduce_range=self._reduce)


class Int8Linear(torch.nn.Module):
    """A Linear module over an ``Int8Matrix`` (for transformers' blocks, any architecture)."""

    def __init__(self, linear: torch.nn.Linear, bits: int | None = None):
        super().__init__()
        self.in_features, self.out_features = linear.in_features, linear.out_features
        self._matrix = Int8Matrix(linear.weight, bits)
        self.bias = None if linear.bias is None else linear.bias.detach().float().clone()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self._matrix(x)
        return y if self.bias is None else y + self.bias


def int8_copy(body: torch.nn.Module, bits: int | None = None) -> torch.nn.Module:
    """A copy of ``body`` whose Linear layers are ``Int8Linear``, sharing every other tensor."""
    shared = {id(t): t for t in body.parameters()}
    copied = copy.deepcopy(body, memo=shared)
    for name, module in list(copied.named_modules()):
        if isinstance(module, torch.nn.Linear):
            parent, _, attr = name.rpartition(".")
            setattr(copied.get_submodule(parent) if parent else copied, attr, Int8Linear(module, bits))
    return copied
