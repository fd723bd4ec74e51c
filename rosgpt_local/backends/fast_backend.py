"""The fast engine: the same model, grammar and greedy choices as the loop, without its waste.

Measured on the 2-core machine, a constrained command was ~30 output tokens, each a full forward
pass (~44 ms fp32, 85 % of it matrix products bound by memory bandwidth), about half of them
forced by the grammar. This engine (numbers: benchmarks/engine_latency.py, REPORT.md):

1. **jumps forward** over forced text (``grammar_walk.Walk``): tokens the grammar forces are
   appended without asking the model and fed to it in the next pass, with the token before them
   (a 16-token pass costs ~1.6x a 1-token one, not 16x);
2. **drafts and verifies**: the model's last choice at each grammar state is proposed, a chain of
   such drafts and forced tokens is checked in one pass, and kept up to the first token the model
   would not have chosen there (the model's own choice replaces it): lossless, fewer passes;
3. keeps **per-state masks** as cached id tensors, asks no logits where the grammar allows one
   token, and computes the LM head **only over the allowed rows** (the head is 49152 x 576);
4. with ``verify=True``, an **int8 copy** of the blocks (dynamic quantisation per output channel,
   the activations' full 8-bit range, ~2x cheaper per pass) writes the whole reply, and the fp32
   model checks it in one pass, decoding on by itself from the first disagreement: the answer is
   the fp32 model's. Engine "fast-exact" always checks. Engine "fast" (the default) checks only
   a reply in which some choice was close: where every choice the int8 model made beat the
   runner-up by ``VERIFY_MARGIN`` logits or more, its reply stands. ``quantize="int8"`` (engine
   "fast-int8") answers with the int8 blocks alone.
5. The int8 copy starts from the **fp32 model's key/value cache of the prompt prefix**: quantising
   activations over the whole few-hundred-token prefix at once (one scale for every token, its
   outliers included) was the largest int8 error here (benchmarks/quantisation.py measures it).

Why a margin, and why 3 logits: the int8 copy's logits are off by about 0.9 (mean) from the fp32
model's, so a choice won by a wide margin is the same choice in both. On 200 generated commands
(not the dev set; ``benchmarks/quantisation.py``) the int8 reply differed from the fp32 one on 11,
and each of those had a choice closer than 1.1 logits; at 3, no reply that differs stands, and
about half of the replies (107 of 200) stand unchecked. The margin is measured, not proven:
"fast-exact" is there for a user who needs the fp32 model's reply whatever it costs.

Same interface as ``TransformersBackend`` (split_prompt, compile_constraint, generate), so the
Translator does not know which engine it holds. ``jump``, ``draft`` and ``verify`` switch the parts
off one by one; tests/test_fast_engine.py holds each against the loop.
"""

from __future__ import annotations

import copy
import time
import warnings

import torch

from ..errors import ModelError
from .generation import Generation
from .transformers_backend import CONSTRAINED_MAX_TOKENS, TransformersBackend

__all__ = ["FastBackend", "QUANTIZE", "VERIFY_MARGIN"]

QUANTIZE = ("int8", None)
DRAFT = 8  # draft guesses per forward pass, at most
SMALL_HEAD = 4096  # allowed sets up to this size get a head over their rows only
VERIFY_MARGIN = 3.0  # logits; see the module docstring


class FastBackend(TransformersBackend):
    """``TransformersBackend`` with the fast decoding loop. Not thread-safe: serialise calls."""

    def __init__(
        self,
        spec,
        threads: int | None = None,
        quantize: str | None = None,
        jump: bool = True,
        draft: bool = True,
        verify: bool = False,
        verify_margin: float | None = None,
    ):
        if quantize not in QUANTIZE:
            raise ModelError(f"unknown quantisation {quantize!r}; allowed: int8, none")
        if verify and quantize:
            raise ModelError("verify drafts with an int8 copy and checks with the fp32 model: quantize must be None")
        t0 = time.perf_counter()
        super().__init__(spec, threads=threads)
        self.jump = jump
        self.draft = draft
        self.draft_max = DRAFT
        # The head's weight (tied to the embedding in SmolLM2) stays fp32 and is used directly.
        self._head = self.model.get_output_embeddings().weight.detach()
        self._body = self.model.get_decoder()  # fp32: the prompt prefix always, and checks
        self._draft_body = None  # the int8 copy, which drafts (verify) or answers (quantize)
        self._draft_caches: dict[tuple, object] = {}
        self._walks: dict[tuple, object] = {}
        self.quantize = quantize
        if quantize == "int8":
            self._draft_body = _int8_copy(self._body)
        self.verify = verify
        self.verify_margin = verify_margin  # None: check every reply
        self._constrained_calls = 0
        self._margin: float | None = None  # the smallest margin of the current int8 reply
        self.last_margin: float | None = None  # ... and of the last one (None: no int8 reply)
        self.load_seconds = time.perf_counter() - t0
        self.engine = (
            "fast-int8"
            if quantize == "int8"
            else ("fast" if verify_margin is not None else "fast-exact")
            if verify
            else "fast-fp32"
        )
        # Counters and seconds per phase, summed over calls (benchmarks/engine_latency.py reads them).
        self.stats: dict[str, float] = dict.fromkeys(
            (
                "model_tokens",
                "forced_tokens",
                "forwards",
                "fed_tokens",
                "drafted",
                "draft_kept",
                "verifies",
                "verify_rejected",
                "verify_skipped",
                "prefill_s",
                "forward_s",
                "head_s",
                "verify_s",
                "generate_s",
            ),
            0,
        )

    def compile_constraint(self, schema_json: str):
        """A ``Walk`` over the outlines-core Index: the Index plus its per-state cache."""
        from .grammar_walk import Walk

        index = super().compile_constraint(schema_json)
        key = (id(index), self.jump)
        if key not in self._walks:
            self._walks[key] = Walk(index, self.tokenizer, self.vocab_size, self.eos_ids, jump=self.jump)
        return self._walks[key]

    def prime(self, walk, replies: list[str]) -> int:
        """Seed the draft table with well-formed replies (the ontology's examples), so that a
        process's first command has drafts too: at each state where the model has a choice, the
        reply's token becomes the draft, which the model then confirms or overrules as usual.
        Returns how many states were seeded; a reply the grammar refuses seeds nothing more."""
        seeded = 0
        for reply in replies:
            state = walk.initial
            for tok in self.tokenizer(reply, add_special_tokens=False)["input_ids"]:
                info = walk.info(state)
                if not info.jump and len(info.allowed) > 1 and state not in walk.last_choice:
                    walk.last_choice[state] = tok
                    seeded += 1
                nxt = walk.next_state(state, tok)
                if nxt is None:
                    break
                state = nxt
        return seeded

    # -- decoding -------------------------------------------------------------------------------
    def _hidden(self, body, ids: list[int], cache, first: bool = False) -> torch.Tensor:
        """Feed ``ids`` to ``body`` (one forward pass); the hidden states of every fed position."""
        t = time.perf_counter()
        self.stats["forwards"] += 1
        self.stats["fed_tokens"] += len(ids)
        out = body(input_ids=torch.tensor([ids], dtype=torch.long), cache=cache, use_cache=True)
        self.stats["prefill_s" if first else "forward_s"] += time.perf_counter() - t
        return out.last_hidden_state[0]

    def _logits(self, h: torch.Tensor, rows: torch.Tensor | None) -> torch.Tensor:
        t = time.perf_counter()
        if rows is None:
            out = torch.mv(self._head, h)
        elif len(rows) <= SMALL_HEAD:
            out = torch.mv(self._head.index_select(0, rows), h)
        else:
            out = torch.mv(self._head, h).index_select(0, rows)
        self.stats["head_s"] += time.perf_counter() - t
        return out

    @torch.inference_mode()
    def generate(
        self, prefix: list[int], suffix: list[int], walk=None, max_new_tokens: int | None = None
    ) -> Generation:
        """Greedy decoding, constrained by a ``Walk`` (from compile_constraint) or free (None)."""
        max_new = max_new_tokens or (CONSTRAINED_MAX_TOKENS if walk is not None else self.spec.max_new_tokens)
        t0 = time.perf_counter()
        caches = []
        try:
            if walk is None:
                cache = self._cache_for(prefix, self._body)
                caches.append(cache)
                out, finished = self._free(suffix, cache, max_new)
            elif self.quantize:
                cache = self._draft_cache_for(prefix)
                caches.append(cache)
                out, finished, _, _ = self._decode(self._draft_body, list(suffix), cache, walk, walk.initial, max_new)
            elif self.verify and self._drafter() is not None:
                dcache = self._draft_cache_for(prefix)
                caches.append(dcache)
                self._margin = float("inf")
                try:
                    out, finished, trace, eos_state = self._decode(
                        self._draft_body, list(suffix), dcache, walk, walk.initial, max_new
                    )
                    self.last_margin = self._margin
                    wide = finished and self.verify_margin is not None and self._margin >= self.verify_margin
                finally:
                    self._margin = None
                if wide:
                    self.stats["verify_skipped"] += 1
                else:
                    cache = self._cache_for(prefix, self._body)
                    caches.append(cache)
                    out, finished = self._verify(suffix, cache, walk, out, finished, trace, eos_state, max_new)
            else:
                cache = self._cache_for(prefix, self._body)
                caches.append(cache)
                out, finished, _, _ = self._decode(self._body, list(suffix), cache, walk, walk.initial, max_new)
        except RuntimeError as e:
            raise ModelError(f"model {self.spec.name!r} failed while generating: {e}") from e
        finally:
            for c in caches:
                extra = c.get_seq_length() - len(prefix)
                if extra > 0:
                    c.crop(-extra)  # back to the shared prefix for the next command
            self.stats["generate_s"] += time.perf_counter() - t0
        text = self.tokenizer.decode(out, skip_special_tokens=False)
        return Generation(text, out, len(prefix) + len(suffix), finished)

    def _draft_cache_for(self, prefix: list[int]):
        """The int8 copy's cache of ``prefix``: a copy of the fp32 model's (see the docstring)."""
        from transformers import DynamicCache

        from .transformers_backend import PREFIX_CACHES

        key = tuple(prefix)
        cache = self._draft_caches.pop(key, None)
        if cache is None:
            cache = DynamicCache()
            for i, layer in enumerate(self._cache_for(prefix, self._body).layers):
                cache.update(layer.keys.clone(), layer.values.clone(), i)
        self._draft_caches[key] = cache  # most recently used last
        while len(self._draft_caches) > PREFIX_CACHES:
            self._draft_caches.pop(next(iter(self._draft_caches)))
        return cache

    def _drafter(self):
        """The int8 copy of the blocks that drafts for the fp32 model, built at the second
        constrained command: quantising takes ~1.5 s here, which a one-shot process (one
        translation, then exit) would spend for nothing; its first command decodes in fp32 alone,
        with the same answer."""
        self._constrained_calls += 1
        if self._draft_body is None and self._constrained_calls >= 2:
            self._draft_body = _int8_copy(self._body)
        return self._draft_body

    def _free(self, suffix: list[int], cache, max_new: int) -> tuple[list[int], bool]:
        out: list[int] = []
        pending = list(suffix)
        while len(out) < max_new:
            tok = int(torch.argmax(self._logits(self._hidden(self._body, pending, cache, first=not out)[-1], None)))
            self.stats["model_tokens"] += 1
            if tok in self.eos_ids:
                return out, True
            out.append(tok)
            pending = [tok]
        return out, False

    def _chain(self, walk, state: int, room: int) -> list[tuple[int, int, bool]]:
        """What follows ``state`` if the model chooses as it did last time at each state:
        (token, state before it, forced) per token, up to ``room`` tokens and DRAFT guesses."""
        chain: list[tuple[int, int, bool]] = []
        guesses = 0
        while len(chain) < room:
            info = walk.info(state)
            if info.jump:
                for t in info.jump[: room - len(chain)]:
                    chain.append((t, state, True))
                    state = walk.next_state(state, t)
                continue
            if info.only_eos:
                break
            if len(info.allowed) == 1:
                tok, forced = int(info.allowed[0]), True
            else:
                guess = walk.last_choice.get(state) if self.draft else None
                if guess is None or guesses >= self.draft_max:
                    break
                tok, forced = guess, False
                guesses += 1
            if tok in self.eos_ids:
                break
            chain.append((tok, state, forced))
            state = walk.next_state(state, tok)
        return chain

    def _choose(self, walk, state: int, h: torch.Tensor) -> int:
        info = walk.info(state)
        logits = self._logits(h, info.allowed)
        if self._margin is not None and len(logits) > 1:  # an int8 reply the gate may let stand
            top = torch.topk(logits, 2).values
            self._margin = min(self._margin, float(top[0] - top[1]))
        tok = int(info.allowed[int(torch.argmax(logits))])
        walk.last_choice[state] = tok
        self.stats["model_tokens"] += 1
        return tok

    def _decode(self, body, pending: list[int], cache, walk, state: int, max_new: int):
        """Rounds of: walk the chain (forced tokens, then last time's choices as a draft), feed
        pending + chain in one forward pass, keep the chain up to the first draft token the model
        would not have chosen, and take the model's own choice there (or after the chain).

        Returns (tokens, finished, trace, eos_state): ``trace`` holds (state before, forced) per
        token; ``eos_state`` is the state where the model itself chose to end (None when the
        grammar ended it, or the budget did)."""
        out: list[int] = []
        trace: list[tuple[int, bool]] = []
        first = True
        while True:
            chain = self._chain(walk, state, max_new - len(out))
            hs = self._hidden(body, pending + [t for t, _, _ in chain], cache, first=first)[-(len(chain) + 1) :]
            first = False
            kept = 0
            choice = None
            for i, (t, before, forced) in enumerate(chain):
                if not forced:
                    c = self._choose(walk, before, hs[i])
                    if c != t:
                        choice = c
                        break
                kept += 1
            self.stats["forced_tokens"] += sum(1 for t, _, f in chain[:kept] if f)
            self.stats["drafted"] += sum(1 for t, _, f in chain if not f)
            self.stats["draft_kept"] += sum(1 for t, _, f in chain[:kept] if not f)
            if kept < len(chain):
                cache.crop(-(len(chain) - kept))  # forget the rejected draft tokens
            for t, before, forced in chain[:kept]:
                out.append(t)
                trace.append((before, forced))
                state = walk.next_state(state, t)
            if len(out) >= max_new:
                return out, False, trace, None
            if choice is None:
                if walk.info(state).only_eos:
                    return out, True, trace, None
                choice = self._choose(walk, state, hs[len(chain)])
            if choice in self.eos_ids:
                return out, True, trace, state
            out.append(choice)
            trace.append((state, False))
            nxt = walk.next_state(state, choice)
            if nxt is None:  # cannot happen with a correct mask; guard anyway
                raise ModelError(f"grammar rejected token {choice} that the mask allowed")
            state = nxt
            pending = [choice]
            if walk.info(state).only_eos:
                return out, True, trace, None
            if len(out) >= max_new:
                return out, False, trace, None

    def _verify(self, suffix, cache, walk, out, finished, trace, eos_state, max_new) -> tuple[list[int], bool]:
        """The fp32 model checks the int8 model's reply in one forward pass: at every token the
        int8 model chose (and where it chose to end), the fp32 model's own masked argmax must agree.
        From the first disagreement on, the fp32 model decodes the rest itself, so the reply is
        the fp32 model's greedy reply whatever the int8 model wrote."""
        t = time.perf_counter()
        hs = self._hidden(self._body, list(suffix) + out, cache, first=True)[len(suffix) - 1 :]
        self.stats["verifies"] += 1
        at, choice = None, None
        for j, (tok, (before, forced)) in enumerate(zip(out, trace, strict=True)):
            if not forced:
                c = self._choose(walk, before, hs[j])
                if c != tok:
                    at, choice = j, c
                    break
        if at is None and finished and eos_state is not None:
            c = self._choose(walk, eos_state, hs[len(out)])
            if c not in self.eos_ids:
                at, choice = len(out), c
        self.stats["verify_s"] += time.perf_counter() - t
        if at is None:
            return out, finished
        self.stats["verify_rejected"] += 1
        if len(out) > at:
            cache.crop(-(len(out) - at))  # keep suffix + the agreed tokens
        state = trace[at][0] if at < len(trace) else eos_state
        kept = out[:at]
        assert choice is not None, "a disagreement always has the fp32 model's choice"
        if choice in self.eos_ids:
            return kept, True
        kept.append(choice)
        state = walk.next_state(state, choice)
        if walk.info(state).only_eos or len(kept) >= max_new:
            return kept, walk.info(state).only_eos
        rest, fin, _, _ = self._decode(self._body, [choice], cache, walk, state, max_new - len(kept))
        return kept + rest, fin


class Int8Linear(torch.nn.Module):
    """A Linear with int8 weights (one scale per output row) and int8 activations quantised per
    call (fbgemm/onednn, in the CPU wheel), over the activations' full 8-bit range: torch's
    ``DynamicQuantizedLinear`` asks for 7 bits (``reduce_range=True``), which here doubled the
    mean logit error (benchmarks/quantisation.py)."""

    def __init__(self, dynamic):  # a torch.ao.nn.quantized.dynamic.Linear
        super().__init__()
        self.in_features, self.out_features = dynamic.in_features, dynamic.out_features
        self._packed = dynamic._packed_params._packed_params

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.ops.quantized.linear_dynamic(x, self._packed, reduce_range=False)


def _int8_copy(body: torch.nn.Module) -> torch.nn.Module:
    """An int8 copy of ``body`` sharing every tensor but the Linear weights with it. torch marks
    the eager quantisation API deprecated in favour of torchao, which is not a dependency here;
    the kernels are the same and ship in the CPU wheel."""
    from torch.ao.nn.quantized.dynamic import Linear as DynamicQuantizedLinear
    from torch.ao.quantization import per_channel_dynamic_qconfig, quantize_dynamic

    shared = {id(t): t for t in body.parameters()}
    copied = copy.deepcopy(body, memo=shared)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        warnings.simplefilter("ignore", UserWarning)
        # One scale per output row: per-tensor scales changed 2 of 29 dev answers here.
        quantize_dynamic(copied, {torch.nn.Linear: per_channel_dynamic_qconfig}, inplace=True)
    for name, module in list(copied.named_modules()):
        if isinstance(module, DynamicQuantizedLinear):
            parent, _, attr = name.rpartition(".")
            setattr(copied.get_submodule(parent), attr, Int8Linear(module))
    return copied
