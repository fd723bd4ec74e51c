"""The Llama decoder's forward pass without transformers' per-layer machinery: the fast engine's.

SmolLM2-135M is narrow (576 wide, 30 layers, matrices of 0.1-0.9 M weights): a one-token pass
through transformers' ``LlamaModel`` spent most of its time on per-operation overhead (seven
Linear modules, mask building and cache bookkeeping per layer), not on arithmetic. This module
runs the same arithmetic with fewer, larger operations:

- q, k and v share one int8 matrix, gate and up another: four products per layer, not seven.
  The int8 activations are quantised once per input (one scale per call) and the weights one
  scale per output row (``int8.py``), so the fused product gives the same numbers as the
  separate ones; the hidden states are those of transformers' blocks with ``Int8Linear``
  layers given this module's attention (``attend``), bit for bit in every pass, on every CPU
  and activation width (tests/test_lean_llama.py, tests/test_slow_default_model.py). With
  transformers' own attention, which sums in another order, they part: a last-bit difference
  takes an int8 activation to the next level now and then, and the layers after it amplify
  that to the size of the int8 error itself (``int8.py``);
- the key/value cache (``KV``) is one preallocated tensor per layer and a length: appending copies
  into place, cropping sets the length (``DynamicCache`` concatenates every layer every pass);
- the rotary table is computed once; the query heads that share a key/value head are attended
  together (grouped-query attention without repeating the keys).

``LeanLlama.supports(model)`` says which models qualify (plain Llama: no biases, SiLU, default
rotary); the fast engine keeps transformers' decoder for any other.

The fp32 ``LeanLlama`` (``int8=False``) is the fast engine's fp32 model wherever the weights can
be read straight from a safetensors file (``lean_load.py``: no transformers on the cold start).
It runs the file's own matrices product by product (fusing would hold a second copy of two
thirds of the weights: a one-shot process peaked at 978 MB so, at 709 MB without). Its
multi-token passes, the prompt's included, give transformers' numbers bit for bit; a one-token
pass differs in the last bits (~1e-5): BLAS sums a matrix-vector product in an order that
depends on the call and even on the weight's alignment in memory (transformers' own numbers
change with it). That is the kind of difference
a multi-token pass and one-token passes already have between them, which the engine's
loop-equality tests run in float64 to rule out (tests/test_fast_engine.py runs them on this
decoder, and on transformers' with ``lean=False``).

    >>> lean = LeanLlama(model, int8=True)                         # doctest: +SKIP
    >>> kv = KV.from_dynamic(fp32_prefix_cache)                    # the prompt prefix, once
    >>> h = lean([tok1, tok2], kv)  # (2, 576) final-normed hidden states; kv grew by 2
    >>> kv.crop(-1)                 # forget the last position again
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
import torch.nn.functional as F

from .int8 import Int8Matrix

__all__ = ["KV", "LeanLlama", "SMOOTH_ALPHA", "Weights", "attend", "causal_mask", "smoothed"]


class KV:
    """Keys and values of ``n`` positions, per layer ``(kv_heads, capacity, head_dim)``; the
    part of ``DynamicCache``'s interface the fast engine uses (``get_seq_length``, ``crop``)."""

    def __init__(self, layers: int, kv_heads: int, head_dim: int, capacity: int = 512, dtype=torch.float32):
        self.k = [torch.empty(kv_heads, capacity, head_dim, dtype=dtype) for _ in range(layers)]
        self.v = [torch.empty(kv_heads, capacity, head_dim, dtype=dtype) for _ in range(layers)]
        self.n = 0

    @classmethod
    def from_dynamic(cls, cache) -> KV:
        """A copy of a transformers ``DynamicCache`` (batch 1), with room to grow."""
        layers = cache.layers
        _, heads, n, dim = layers[0].keys.shape
        kv = cls(len(layers), heads, dim, capacity=n + 512, dtype=layers[0].keys.dtype)
        for i, layer in enumerate(layers):
            kv.k[i][:, :n] = layer.keys[0]
            kv.v[i][:, :n] = layer.values[0]
        kv.n = n
        return kv

    def get_seq_length(self) -> int:
        return self.n

    def clone(self) -> KV:
        """A copy of the ``n`` cached positions, with room to grow (as ``from_dynamic``)."""
        kv = KV(len(self.k), self.k[0].shape[0], self.k[0].shape[2], capacity=self.n + 512, dtype=self.k[0].dtype)
        for mine, theirs in ((kv.k, self.k), (kv.v, self.v)):
            for a, b in zip(mine, theirs, strict=True):
                a[:, : self.n] = b[:, : self.n]
        kv.n = self.n
        return kv

    def crop(self, m: int) -> None:
        """As ``DynamicCache.crop``: keep the first ``m`` positions, or drop the last ``-m``."""
        self.n = m if m >= 0 else max(0, self.n + m)

    def reserve(self, n: int) -> None:
        """Room for ``n`` positions in all (doubling, so that growth is rare)."""
        cap = self.k[0].shape[1]
        if n <= cap:
            return
        new = max(n, 2 * cap)
        for t in (self.k, self.v):
            for i, old in enumerate(t):
                grown = torch.empty(old.shape[0], new, old.shape[2], dtype=old.dtype)
                grown[:, : self.n] = old[:, : self.n]
                t[i] = grown


_NORMS = ("input_layernorm", "post_attention_layernorm")  # a layer's norms, before attention and the MLP
# a layer's four products and the matrices of each, side by side: q/k/v, o, gate/up, down
PRODUCTS = (
    ("self_attn.q_proj", "self_attn.k_proj", "self_attn.v_proj"),
    ("self_attn.o_proj",),
    ("mlp.gate_proj", "mlp.up_proj"),
    ("mlp.down_proj",),
)


class LeanLlama:
    """The decoder blocks of a ``LlamaForCausalLM``, int8 (``int8=True``) or fp32, sharing the
    embedding and norms with it. ``lean(ids, kv)`` feeds ``ids`` after the ``kv.n`` cached
    positions and returns their final-normed hidden states (the LM head's input).

    ``model``: anything with transformers' ``config`` and a ``state_dict()`` under its names
    ("model.layers.0.self_attn.q_proj.weight", ...): a ``LlamaForCausalLM``, a ``lean_load``
    checkpoint, or another ``LeanLlama`` (which keeps both, so an int8 copy can be made of it)."""

    @staticmethod
    def supports(model) -> bool:
        c = model.config
        rope = getattr(c, "rope_parameters", None) or getattr(c, "rope_scaling", None) or {}
        return (
            c.model_type == "llama"
            and not getattr(c, "attention_bias", False)
            and not getattr(c, "mlp_bias", False)
            and c.hidden_act == "silu"
            and rope.get("rope_type", "default") == "default"
            and getattr(c, "pretraining_tp", 1) == 1
        )

    def __init__(self, model, int8: bool = False, bits: int | None = None, low_rank=None):
        """``low_rank`` (fp32 only): {module name: (A, B)} added to those products at run time,
        ``x W^T + (x A^T) B^T``: another adapter over ``model``'s weights, which are not copied
        (``adapters.adapter_difference``); ``state_dict()`` then gives the weights with ``B @ A``
        merged in, a layer at a time, which an int8 copy is built from."""
        if not self.supports(model):
            raise ValueError(f"not a plain Llama model: {model.config.model_type}")
        c = self.config = model.config
        # an int8 copy reads its source layer by layer (``smoothed`` computes each layer when it
        # is asked for it) and keeps no fp32 product: never the whole smoothed model at once
        sd = model.state_dict() if int8 else {k: v.detach() for k, v in model.state_dict().items()}
        self.heads, self.kv_heads = c.num_attention_heads, c.num_key_value_heads
        self.head_dim = getattr(c, "head_dim", None) or c.hidden_size // self.heads
        self.eps = c.rms_norm_eps
        rope = getattr(c, "rope_parameters", None) or {}
        self.theta = rope.get("rope_theta", getattr(c, "rope_theta", 10000.0))
        self.embed = sd["model.embed_tokens.weight"].detach()
        self.norm = sd["model.norm.weight"].detach()
        # the LM head: its own matrix, or the embedding where they are tied (and the file omits it)
        self.head = sd["lm_head.weight"].detach() if "lm_head.weight" in sd else self.embed
        kept = {"model.embed_tokens.weight": self.embed, "model.norm.weight": self.norm}
        self.layers = []
        for i in range(c.num_hidden_layers):
            w = lambda name: sd[f"model.layers.{i}.{name}.weight"].detach()  # noqa: B023, E731
            mats = [[w(n) for n in ns] for ns in PRODUCTS]
            # int8: one fused matrix per product (quantising makes a copy anyway); fp32: the
            # weights as they are, product by product, so that no weight is held twice
            lr = [[(low_rank or {}).get(f"model.layers.{i}.{n}") for n in ns] for ns in PRODUCTS]
            products = [Int8Matrix(torch.cat(m), bits) if int8 else _Fp32(m, r) for m, r in zip(mats, lr, strict=True)]
            norms = w("input_layernorm"), w("post_attention_layernorm")
            self.layers.append((*norms, products))
            kept.update({f"model.layers.{i}.{n}.weight": t for n, t in zip(_NORMS, norms, strict=True)})
        if "lm_head.weight" in sd:
            kept["lm_head.weight"] = self.head
        # fp32: every weight, as loaded; int8: all but the quantised products (their fp32 weights,
        # held on, were ~430 MB for nothing: an int8 copy is built from smoothed, fresh tensors)
        self._state: Mapping[str, torch.Tensor] = kept if int8 else sd
        if low_rank:
            if int8:
                raise ValueError("low_rank is for an fp32 LeanLlama (an int8 copy is built from its state_dict)")
            # the factors as views of the products' own (the given ones are let go)
            held = {
                f"model.layers.{i}.{n}": f
                for i, (*_, products) in enumerate(self.layers)
                for ns, fp in zip(PRODUCTS, products, strict=True)
                if isinstance(fp, _Fp32)
                for n, f in zip(ns, fp.factors(), strict=True)
                if f is not None
            }
            self._state = _Merged(sd, held)
        self.low_rank = bool(low_rank)
        self.int8 = int8
        self._cos = self._sin = torch.empty(0, self.head_dim)
        self._maxima: list[list[torch.Tensor | None]] | None = None  # see input_maxima

    def state_dict(self) -> Mapping[str, torch.Tensor]:
        """The weights it was built from, under transformers' names (not copies); for an int8 copy,
        all but the quantised products' (norms, embedding, head); with ``low_rank``, the merged
        weights, each computed when it is read."""
        return self._state if self.low_rank else dict(self._state)

    def new_kv(self, n: int) -> KV:
        """An empty cache with room for ``n`` positions and more."""
        return KV(len(self.layers), self.kv_heads, self.head_dim, capacity=n + 512, dtype=self.embed.dtype)

    def input_maxima(self, runs) -> list[list[torch.Tensor]]:
        """Per layer, the largest |input| per channel of its q/k/v, gate/up and down products over
        ``runs``: (ids, kv) pairs, fed as ``self(ids, kv)`` (``smoothed`` scales by them)."""
        self._maxima = [[None, None, None] for _ in self.layers]
        try:
            for ids, kv in runs:
                self(ids, kv)
            maxima = self._maxima
        finally:
            self._maxima = None
        if any(m is None for layer in maxima for m in layer):
            raise ValueError("input_maxima needs at least one run")
        return maxima  # type: ignore[return-value]

    def _note(self, li: int, slot: int, x: torch.Tensor) -> None:
        assert self._maxima is not None
        a, old = x.abs().amax(0), self._maxima[li][slot]
        self._maxima[li][slot] = a if old is None else torch.maximum(old, a)

    def _rotary(self, start: int, n: int) -> tuple[torch.Tensor, torch.Tensor]:
        if start + n > len(self._cos):  # as transformers computes it: fp32, cos/sin of pos * freq
            size = max(start + n, 2 * len(self._cos), 1024)
            inv = 1.0 / (self.theta ** (torch.arange(0, self.head_dim, 2, dtype=torch.int64).float() / self.head_dim))
            freqs = torch.outer(torch.arange(size, dtype=torch.float32), inv)
            emb = torch.cat((freqs, freqs), dim=-1)
            self._cos, self._sin = emb.cos().to(self.embed.dtype), emb.sin().to(self.embed.dtype)
        return self._cos[start : start + n], self._sin[start : start + n]

    def __call__(self, ids: list[int], kv: KV) -> torch.Tensor:
        n, start = len(ids), kv.n
        end = start + n
        kv.reserve(end)
        h = self.embed[torch.tensor(ids, dtype=torch.long)]
        cos, sin = (t[:, None] for t in self._rotary(start, n))  # broadcast over the heads
        d, nq, nk = self.head_dim, self.heads * self.head_dim, self.kv_heads * self.head_dim
        groups = self.heads // self.kv_heads
        mask = causal_mask(n, end, groups)
        record = self._maxima is not None
        for li, (w_in, w_post, (qkv_w, o_w, gu_w, down_w)) in enumerate(self.layers):
            x = _rms(h, w_in, self.eps)
            if record:
                self._note(li, 0, x)
            qkv = qkv_w(x)
            # rotary on the query and key heads at once: (n, heads + kv_heads, d)
            qk = qkv[:, : nq + nk].view(n, self.heads + self.kv_heads, d)
            qk = qk * cos + _rotate_half(qk) * sin
            kv.k[li][:, start:end] = qk[:, self.heads :].transpose(0, 1)
            kv.v[li][:, start:end] = qkv[:, nq + nk :].view(n, self.kv_heads, d).transpose(0, 1)
            att = attend(qk[:, : self.heads].transpose(0, 1), kv.k[li][:, :end], kv.v[li][:, :end], mask)
            h = h + o_w(att)
            x = _rms(h, w_post, self.eps)
            if record:
                self._note(li, 1, x)
            gu = gu_w(x)
            half = gu.shape[1] // 2
            x = F.silu(gu[:, :half]) * gu[:, half:]
            if record:
                self._note(li, 2, x)
            h = h + down_w(x)
        kv.n = end
        return _rms(h, self.norm, self.eps)


SMOOTH_ALPHA = 0.6  # benchmarks/quantisation.py; 0.7 measured alike, 0.3 and 0.85 worse


class Weights:
    """What ``LeanLlama`` reads from a model: transformers' ``config`` and ``state_dict()``."""

    def __init__(self, config, tensors: Mapping[str, torch.Tensor]):
        self.config, self._tensors = config, tensors

    def state_dict(self) -> Mapping[str, torch.Tensor]:
        return self._tensors


def smoothed(lean: LeanLlama, maxima, alpha: float = SMOOTH_ALPHA) -> Weights:
    """``lean``'s weights with the activations' outlier channels moved into the weights
    (SmoothQuant, Xiao et al. 2023), for an int8 copy: in fp32 the same function.

    Per input channel j of a product, s_j = max|x_j| ** alpha / max|W[:, j]| ** (1 - alpha); the
    product's weight columns are multiplied by s and its input divided by s, where that costs
    nothing: in the RMS norm's weight before q/k/v and gate/up, in up's rows before down (whose
    input is silu(gate) * up). Per-tensor 7-bit activations (AVX2 without VNNI, ``int8.py``)
    then spend their levels on every channel, not on a few outliers. Calibrated on the
    ontology's own ten examples (benchmarks/quantisation.py, 200 generated commands, AMD EPYC
    without VNNI): the mean logit error fell from 1.81 to 0.97, argmax agreement rose from 1682
    to 1691 of 1699 reply tokens, and the int8 reply differs from the fp32 one on 20 commands,
    not 30. Smoothing o's input too (in v's rows) gained nothing measurable and would have to
    rescale the fp32 prompt cache's values: left out. ``maxima``: from ``input_maxima``."""
    return Weights(lean.config, _SmoothedLayers(lean.state_dict(), maxima, alpha))


class _SmoothedLayers(Mapping):
    """``smoothed``'s state dict, computed a layer at a time when a layer's weight is asked for,
    and only that layer kept: an int8 copy built from it quantises each layer and lets it go,
    so the whole smoothed model (~430 MB beside the fp32 one) never exists at once. Each layer
    is computed by the same operations as a whole-model pass would, so the weights are equal."""

    def __init__(self, sd: Mapping[str, torch.Tensor], maxima, alpha: float):
        self._sd, self._maxima, self._alpha = sd, maxima, alpha
        self._layer: tuple[int, dict[str, torch.Tensor]] | None = None

    def __iter__(self):
        return iter(self._sd)

    def __len__(self) -> int:
        return len(self._sd)

    def __getitem__(self, key: str) -> torch.Tensor:
        if not key.startswith("model.layers."):
            return self._sd[key]
        i = int(key.split(".")[2])
        if self._layer is None or self._layer[0] != i:
            self._layer = (i, self._smooth(i))
        return self._layer[1].get(key, self._sd[key])

    def _smooth(self, i: int) -> dict[str, torch.Tensor]:
        sd, (a_in, a_post, a_down), alpha = self._sd, self._maxima[i], self._alpha
        p, out = f"model.layers.{i}.", dict[str, torch.Tensor]()
        get = lambda k: out.get(k, sd[k])  # noqa: E731 - this layer's weights, smoothed so far

        def scale(amax, weights):
            w = torch.cat(weights).abs().amax(0)
            return (amax.clamp(min=1e-5) ** alpha / w.clamp(min=1e-5) ** (1 - alpha)).clamp(min=1e-4)

        for norm, names, amax in (
            ("input_layernorm", ("self_attn.q_proj", "self_attn.k_proj", "self_attn.v_proj"), a_in),
            ("post_attention_layernorm", ("mlp.gate_proj", "mlp.up_proj"), a_post),
        ):
            s = scale(amax, [get(p + n + ".weight") for n in names])
            out[p + norm + ".weight"] = get(p + norm + ".weight") / s
            for n in names:
                out[p + n + ".weight"] = get(p + n + ".weight") * s
        s = scale(a_down, [get(p + "mlp.down_proj.weight")])
        out[p + "mlp.up_proj.weight"] = get(p + "mlp.up_proj.weight") / s[:, None]
        out[p + "mlp.down_proj.weight"] = get(p + "mlp.down_proj.weight") * s
        return out


def causal_mask(n: int, end: int, groups: int) -> torch.Tensor | None:
    """``attend``'s mask for ``n`` new positions of ``end``: position ``end - n + i`` sees keys
    ``0 .. end - n + i``, one row per (group, position). None for one position, which sees all."""
    if n == 1:
        return None
    return torch.ones(n, end, dtype=torch.bool).tril(diagonal=end - n).repeat(groups, 1)


def attend(q: torch.Tensor, keys: torch.Tensor, values: torch.Tensor, mask: torch.Tensor | None) -> torch.Tensor:
    """Causal grouped-query attention of the last ``n`` positions: ``q`` (heads, n, d), ``keys``
    and ``values`` (kv_heads, end, d), views allowed; returns (n, heads * d), o's input.

    Query head j uses key/value head j // groups (transformers' ``repeat_kv``): the groups of
    each key/value head are attended together as (groups * n) rows, without repeating the keys.
    The kernel sums in an order that depends on these shapes, so transformers' own call (one with
    ``enable_gqa`` for one position, repeated keys for more) differs in the last bits;
    an int8 copy turns such a bit into a whole quantisation step now and then, which is why the
    tests give transformers' int8 blocks this function when they hold the two equal."""
    heads, n, d = q.shape
    kv_heads = keys.shape[0]
    rows = q.reshape(1, kv_heads, heads // kv_heads * n, d)
    att = F.scaled_dot_product_attention(rows, keys[None], values[None], attn_mask=mask)
    return att.view(heads, n, d).transpose(0, 1).reshape(n, heads * d)


def _rotate_half(x: torch.Tensor) -> torch.Tensor:
    half = x.shape[-1] // 2
    return torch.cat((-x[..., half:], x[..., :half]), dim=-1)


def _rms(x: torch.Tensor, w: torch.Tensor, eps: float) -> torch.Tensor:
    """transformers' LlamaRMSNorm: the statistics in fp32 whatever the model's dtype."""
    if x.dtype == torch.float32:
        return F.rms_norm(x, x.shape[-1:], w, eps)
    y = x.float()
    return w * (y * torch.rsqrt(y.pow(2).mean(-1, keepdim=True) + eps)).to(x.dtype)


class _Fp32:
    """fp32 products with matrices side by side (q, k and v), as one product's output; with
    low-rank factors per matrix (None: none), their ``(x A^T) B^T`` is added: the A of every
    matrix in one product, the B in one block-diagonal one (two small products, not two each)."""

    def __init__(self, parts: list[torch.Tensor], low_rank=None):
        self.parts = parts
        self.a = self.b = None
        low_rank = low_rank or [None] * len(parts)
        # each matrix's (A, B) as views of the held a and b (None: it has none)
        self._factors: list[tuple[torch.Tensor, torch.Tensor] | None] = [None] * len(parts)
        if any(f is not None for f in low_rank):
            ranks = [0 if f is None else f[0].shape[0] for f in low_rank]
            a = [f[0] if f is not None else w.new_zeros(0, w.shape[1]) for f, w in zip(low_rank, parts, strict=True)]
            self.a = torch.cat(a).to(parts[0].dtype).contiguous()
            self.b = parts[0].new_zeros(sum(w.shape[0] for w in parts), sum(ranks))
            row = col = 0
            for i, (f, w, r) in enumerate(zip(low_rank, parts, ranks, strict=True)):
                if f is not None:
                    self.b[row : row + w.shape[0], col : col + r] = f[1]
                    self._factors[i] = (self.a[col : col + r], self.b[row : row + w.shape[0], col : col + r])
                row, col = row + w.shape[0], col + r

    def factors(self) -> list[tuple[torch.Tensor, torch.Tensor] | None]:
        """Each matrix's (A, B), as views of the held ones (None: it has none)."""
        return self._factors

    def __call__(self, x: torch.Tensor) -> torch.Tensor:
        if len(self.parts) == 1:
            y = F.linear(x, self.parts[0])
        else:
            y = torch.cat([F.linear(x, w) for w in self.parts], dim=1)
        if self.a is not None and self.b is not None:
            y = y + F.linear(F.linear(x, self.a), self.b)
        return y


class _Merged(Mapping):
    """A state dict with ``B @ A`` added to the weights of the modules in ``low_rank``, computed
    when asked for, one layer's kept at a time: the int8 copy of a ``LeanLlama`` with run-time
    factors quantises these, and the merged model never exists whole."""

    def __init__(self, sd: Mapping[str, torch.Tensor], low_rank):
        self._sd, self._low_rank = sd, low_rank
        self._layer: tuple[str, dict[str, torch.Tensor]] = ("", {})

    def __iter__(self):
        return iter(self._sd)

    def __len__(self) -> int:
        return len(self._sd)

    def __getitem__(self, key: str) -> torch.Tensor:
        module = key.removesuffix(".weight")
        f = self._low_rank.get(module)
        if f is None:
            return self._sd[key]
        layer = module.rsplit(".", 2)[0]  # model.layers.N
        if self._layer[0] != layer:
            self._layer = (layer, {})
        got = self._layer[1]
        if key not in got:
            got[key] = self._sd[key] + f[1] @ f[0]
        return got[key]
