"""The blocks a forward pass runs, whichever implementation holds them.

The fast engine runs its own decoder (``lean_llama.LeanLlama``: fp32, or the int8 copy) for a
plain Llama model and transformers' decoder module for any other, or before its model copy
exists. The two differ in how they are called and in their key/value caches (``KV`` against
transformers' ``DynamicCache``); a ``Body`` hides both, so the decoding loop has one way to feed
tokens, to fill a prompt prefix's cache and to hand a cache from the fp32 body to the int8 one.

    >>> body = Body(LeanLlama(weights))                 # doctest: +SKIP
    >>> cache = body.prefill(prefix_ids)                # doctest: +SKIP
    >>> hidden = body(suffix_ids, cache)                # one pass: a row per fed token
"""

from __future__ import annotations

import torch

from .lean_llama import KV, LeanLlama

__all__ = ["Body"]


class Body:
    """``module``: a ``LeanLlama``, or a transformers model or decoder taking ``input_ids``."""

    def __init__(self, module):
        self.module = module
        self.lean = isinstance(module, LeanLlama)

    def __call__(self, ids: list[int], cache) -> torch.Tensor:
        """Feed ``ids`` after what ``cache`` holds (one pass): the hidden state of each fed position."""
        if self.lean:
            return self.module(ids, cache)
        out = self.module(input_ids=torch.tensor([ids], dtype=torch.long), cache=cache, use_cache=True)
        return out.last_hidden_state[0]

    @torch.inference_mode()
    def prefill(self, prefix: list[int]):
        """A new cache holding ``prefix``."""
        if self.lean:
            cache = self.module.new_kv(len(prefix))
            self.module(prefix, cache)
            return cache
        from transformers import DynamicCache

        cache = DynamicCache()
        self.module(input_ids=torch.tensor([prefix], dtype=torch.long), cache=cache, use_cache=True)
        return cache

    def adopt(self, cache):
        """A copy of ``cache`` (another body's: the fp32 one's, for the int8 copy to start from)
        in the form this body reads."""
        if isinstance(cache, KV):
            return cache.clone()
        if self.lean:
            return KV.from_dynamic(cache)
        from transformers import DynamicCache

        copy = DynamicCache()
        for i, layer in enumerate(cache.layers):
            copy.update(layer.keys.clone(), layer.values.clone(), i)
        return copy
