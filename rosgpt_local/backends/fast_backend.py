"""The fast engine: the same model, grammar and greedy choices as the loop, without its waste.

Measured on the 2-core machine, a constrained command was ~30 output tokens, each a full forward
pass (~44 ms fp32, 85 % of it matrix products bound by memory bandwidth), about half of them
forced by the grammar. This engine (numbers: benchmarks/engine_latency.py, REPORT.md):

1. **jumps forward** over forced text (``grammar_walk.Walk``): tokens the grammar forces are
   appended without asking the model and fed to it in the next pass, with the token before them
   (a 16-token pass costs ~1.6x a 1-token one, not 16x);
2. **drafts and verifies**: at each choice a guess is proposed (inside a value, the command's
   own text after the part of it the reply has just copied, "2 meters", "kitchen"; elsewhere the
   model's last choice at that grammar state), a chain of guesses and forced tokens is checked in
   one pass, and kept up to the first token the model would not have chosen there (the model's
   own choice replaces it): lossless, fewer passes. A pass costs ~19 ms and each token fed in it
   ~1.4 ms (int8), so the chain stops at the guess whose odds of surviving (each kind of draft
   keeps its record) no longer pay for the tokens it would waste;
3. keeps **per-state masks** as cached id tensors, asks no logits where the grammar allows one
   token, and computes the LM head **only over the allowed rows** (the head is 49152 x 576);
4. with ``verify=True``, an **int8 copy** of the blocks (``int8.py``: dynamic quantisation per
   output channel, activations in 8 bits where the CPU's kernel allows it and 7 where it would
   saturate; run by ``lean_llama.LeanLlama``, fused products and a preallocated cache, ~19 ms a
   one-token pass against ~34 through transformers' modules) writes the whole reply, and the fp32
   model checks it in one pass, decoding on by itself from the first disagreement: the answer is
   the fp32 model's. Engine "fast-exact" always checks. Engine "fast" (the default) checks only
   a reply in which some choice was close: where every choice the int8 model made beat the
   runner-up by ``verify_margin()`` logits or more, its reply stands. ``quantize="int8"`` (engine
   "fast-int8") answers with the int8 blocks alone.
5. The int8 copy starts from the **fp32 model's key/value cache of the prompt prefix**: quantising
   activations over the whole few-hundred-token prefix at once (one scale for every token, its
   outliers included) was the largest int8 error here (benchmarks/quantisation.py measures it).
6. It **loads without transformers** where it can (``lean_load``): the fp32 model is a
   ``LeanLlama`` over the weights of the model's ready copy (the dequantised or merged cache),
   and the tokenizer ``tokenizers`` itself. transformers' imports and objects took ~4 s of an
   8.5 s cold start here; ``model`` still gives transformers' model, loaded on first use.

Why a margin, and why 3 logits: the int8 copy's logits are off by about a logit (mean) from the
fp32 model's, so a choice won by a wide margin is the same choice in both. How far off depends
on the CPU, through the activation width its int8 kernel allows (``int8.activation_bits``), so
the margin is one per width (``VERIFY_MARGINS``), each measured by ``benchmarks/quantisation.py``
on a CPU of that kind. On 200 generated commands (not the dev set) the int8 reply differed from
the fp32 one on 11 with 8-bit activations (an Intel Xeon with VNNI, before smoothing) and on 30
with 7-bit ones (an AMD EPYC with AVX2 alone; 20 once smoothed on the ontology's examples), and
each of those had a choice closer than 1.1, 2.2 and 2.1 logits respectively; at 3, no reply that
differs stands on any, and about half of the replies (107, 102 and 104 of 200) stand unchecked.
REPORT.md has the current measurement of each kind. A reply with a
close choice is checked whole, not just up to that choice: where two replies part, the int8 copy
had won that choice by as much as 4.9 logits before smoothing, 2.8 after (REPORT.md lists them).
The margin is measured, not proven: "fast-exact" is there for a user who needs the fp32 model's
reply whatever it costs.

Same interface as ``TransformersBackend`` (split_prompt, compile_constraint, generate), so the
Translator does not know which engine it holds. ``jump``, ``draft`` and ``verify`` switch the parts
off one by one; tests/test_fast_engine.py holds each against the loop.
"""

from __future__ import annotations

import io
import time

import torch

from .. import cache as disk_cache
from ..errors import ModelError
from .generation import Generation
from .int8 import activation_bits, int8_copy
from .lean_llama import KV, LeanLlama, smoothed
from .transformers_backend import CONSTRAINED_MAX_TOKENS, TransformersBackend

__all__ = ["FastBackend", "QUANTIZE", "VERIFY_MARGINS", "verify_margin"]

QUANTIZE = ("int8", None)
DRAFT = 8  # draft guesses per forward pass, at most
SMALL_HEAD = 4096  # allowed sets up to this size get a head over their rows only
# The gate's margin in logits per activation width of the int8 copy (see the module docstring):
# 7 bits measured smoothed on an AMD EPYC (AVX2, no VNNI), 8 bits unsmoothed on an Intel Xeon with
# VNNI, where every differing reply had a choice closer than 1.1; kept at 3 until a smoothed
# measurement on such a CPU says how far it may come down (benchmarks/quantisation.py).
VERIFY_MARGINS = {7: 3.0, 8: 3.0}
# One int8 pass costs ~19 ms + ~1.4 ms per token fed (SmolLM2-135M, 2 cores): a pass saved is
# worth ~14 tokens fed for nothing (``_pays``).
PASS_TOKENS = 14
COPY_TAIL = 8  # reply tokens whose text is looked up in the command
COPY_MATCH = 24  # characters of it, at most
COPY_SPAN = 40  # characters of the command copied as one draft


def verify_margin(bits: int | None = None) -> float:
    """The gate's margin for ``bits``-bit activations (default: this CPU's)."""
    return VERIFY_MARGINS[bits or activation_bits()]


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
        lean: bool = True,
        copy: bool = True,
    ):
        if quantize not in QUANTIZE:
            raise ModelError(f"unknown quantisation {quantize!r}; allowed: int8, none")
        if verify and quantize:
            raise ModelError("verify drafts with an int8 copy and checks with the fp32 model: quantize must be None")
        t0 = time.perf_counter()
        self.lean = lean
        self._model = None
        super().__init__(spec, threads=threads)  # sets _head and _body (_load_model)
        self.jump = jump
        self.draft = draft
        self.draft_max = DRAFT
        self.copy = copy
        self.pass_tokens: float = PASS_TOKENS
        self._calibration: list[tuple[list[int], list[int]]] = []
        self._draft_body = None  # the int8 copy, which drafts (verify) or answers (quantize)
        self._draft_caches: dict[tuple, object] = {}
        self._walks: dict[tuple, object] = {}
        self.quantize = quantize
        self.verify = verify
        self.verify_margin = verify_margin  # None: check every reply
        self._constrained_calls = 0
        self._margin: float | None = None  # the smallest margin of the current int8 reply
        self._choice_margin: float | None = None  # ... of the last choice in it
        self._eos_margin: float | None = None  # ... of its choice to end
        self.last_margin: float | None = None  # ... and of the last one (None: no int8 reply)
        # per token of the last int8 reply (None where forced), then its choice to end, if it chose
        self.last_margins: list[float | None] = []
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
                "copied",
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

    def _load_model(self) -> None:
        """The fp32 model: a ``LeanLlama`` read from the model's ready copy without transformers
        (``lean_load``: ~0.3 s, where transformers' imports and objects took ~4 s of a cold start),
        or transformers' model where there is no such copy yet (the first run after install
        makes it) or the model is not a plain Llama. ``_body`` runs the blocks (the prompt
        prefix, fp32 decoding, checks); ``_head`` is the LM head's weight, used directly."""
        from .transformers_backend import ready_copy

        got = None
        self._ready = ready_copy(self.spec) if self.lean else None  # where a LeanLlama was read from
        if self._ready is not None:
            from . import lean_load

            got = lean_load.load(self._ready)
        if got is None:
            self._ready = None
            super()._load_model()
            self._head = self.model.get_output_embeddings().weight.detach()
            self._body = self.model.get_decoder()
        else:
            self.tokenizer, self._body = got
            self._head = self._body.head
        self.vocab_size = self._head.shape[0]

    @property
    def model(self):
        """transformers' model (training, the outlines peer, tests). Where the engine runs a
        ``LeanLlama`` it is loaded on first use (~4 s) and the engine goes on with its own."""
        if self._model is None:
            from .transformers_backend import load_transformers

            _, self._model = load_transformers(self.spec)
        return self._model

    @model.setter
    def model(self, value) -> None:
        self._model = value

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
        if isinstance(body, LeanLlama):
            hs = body(ids, cache)
        else:
            hs = body(input_ids=torch.tensor([ids], dtype=torch.long), cache=cache, use_cache=True).last_hidden_state[0]
        self.stats["prefill_s" if first else "forward_s"] += time.perf_counter() - t
        return hs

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
                body = self._quantized()
                cache = self._draft_cache_for(prefix)
                caches.append(cache)
                out, finished, _, _ = self._decode(
                    body, list(suffix), cache, walk, walk.initial, max_new, _source(walk, suffix)
                )
            elif self.verify and self._drafter() is not None:
                dcache = self._draft_cache_for(prefix)
                caches.append(dcache)
                self._margin = float("inf")
                try:
                    out, finished, trace, eos_state = self._decode(
                        self._draft_body, list(suffix), dcache, walk, walk.initial, max_new, _source(walk, suffix)
                    )
                    self.last_margin = self._margin
                    self.last_margins = [m for _, _, m in trace] + ([self._eos_margin] if eos_state is not None else [])
                    check = self._must_check(finished, trace, eos_state)
                finally:
                    self._margin = self._eos_margin = None
                if check:
                    cache = self._cache_for(prefix, self._body)
                    caches.append(cache)
                    out, finished = self._verify(suffix, cache, walk, out, finished, trace, eos_state, max_new)
                else:
                    self.stats["verify_skipped"] += 1
            else:
                cache = self._cache_for(prefix, self._body)
                caches.append(cache)
                out, finished, _, _ = self._decode(
                    self._body, list(suffix), cache, walk, walk.initial, max_new, _source(walk, suffix)
                )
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
        from .transformers_backend import PREFIX_CACHES

        key = tuple(prefix)
        cache = self._draft_caches.pop(key, None)
        if cache is None:
            fp32 = self._cache_for(prefix, self._body)
            if isinstance(fp32, KV):
                cache = fp32.clone()
            elif isinstance(self._draft_body, LeanLlama):
                cache = KV.from_dynamic(fp32)
            else:
                from transformers import DynamicCache

                cache = DynamicCache()
                for i, layer in enumerate(fp32.layers):
                    cache.update(layer.keys.clone(), layer.values.clone(), i)
        self._draft_caches[key] = cache  # most recently used last
        while len(self._draft_caches) > PREFIX_CACHES:
            self._draft_caches.pop(next(iter(self._draft_caches)))
        return cache

    def _int8(self):
        """The int8 copy: ``LeanLlama`` for a plain Llama model (SmolLM2), the numbers of
        transformers' int8 blocks at ~0.6x the time per pass; transformers' blocks with
        ``Int8Linear`` layers for any other architecture (or ``lean=False``)."""
        if isinstance(self._body, LeanLlama):
            return LeanLlama(self._smoothed(self._body), int8=True)
        if self.lean and LeanLlama.supports(self.model):
            # transformers' model (the first run, before the ready copy exists): the same
            # smoothed copy, calibrated through an fp32 LeanLlama over its weights (no copies)
            return LeanLlama(self._smoothed(LeanLlama(self.model)), int8=True)
        return int8_copy(self._body)

    def calibrate(self, runs: list[tuple[list[int], list[int]]]) -> None:
        """(prompt prefix, tokens after it) pairs to calibrate the int8 copy on, before it is
        built: the Translator passes its ontology's examples, each as the prompt puts a command
        and its reply. Deterministic: the same ontology and prompt give the same int8 copy."""
        self._calibration = [(list(p), list(t)) for p, t in runs if t]

    def _smoothed(self, fp32: LeanLlama):
        """``fp32``'s weights, smoothed for quantising (``lean_llama.smoothed``) by the activations
        of the calibration runs; as they are without any (a backend used alone). The activations'
        maxima take fp32 passes over ~300 tokens (~1.5 s here), so they are kept in the disk
        cache under the model file's identity and the runs' tokens (~10 ms to read)."""
        if not self._calibration:
            return fp32
        path = self._maxima_path()
        maxima = None
        data = None if path is None else disk_cache.read_checked(path)  # None where absent or not whole
        if data is not None:
            try:
                maxima = torch.load(io.BytesIO(data), weights_only=True)
                if not _plausible_maxima(maxima, fp32):
                    maxima = None
            except Exception:  # noqa: BLE001 - whole, yet foreign (another torch): measure afresh
                maxima = None
        if maxima is None:
            store: dict | None = None if fp32 is self._body else {}  # the engine's prefix caches, or its own
            runs = [(t, self._cache_for(p, fp32, store).clone()) for p, t in self._calibration]
            with torch.inference_mode():
                maxima = fp32.input_maxima(runs)
            if path is not None:
                buf = io.BytesIO()
                torch.save(maxima, buf)
                disk_cache.write_atomically(path, buf.getvalue())
        return smoothed(fp32, maxima)

    def _maxima_path(self):
        """Where the calibration's activation maxima are cached (None: cache off, or the model
        was not read from a file: the smoothing then runs on a LeanLlama only a test built)."""
        d = disk_cache.cache_dir("calibration")
        if d is None or self._ready is None:
            return None
        st = (self._ready / "model.safetensors").stat()
        k = disk_cache.key(self._ready.resolve(), st.st_size, st.st_mtime_ns, torch.__version__, self._calibration)
        return d / f"{k}.pt"

    def _quantized(self):
        """The int8 copy that answers (engine "fast-int8"), built at its first command: after the
        Translator has calibrated it (``calibrate``), never before."""
        if self._draft_body is None:
            self._draft_body = self._int8()
        return self._draft_body

    def _drafter(self):
        """The int8 copy of the blocks that drafts for the fp32 model, built at the second
        constrained command: quantising takes ~2 s here, which a one-shot process (one
        translation, then exit) would spend for nothing; its first command decodes in fp32 alone,
        with the same answer."""
        self._constrained_calls += 1
        if self._draft_body is None and self._constrained_calls >= 2:
            self._draft_body = self._int8()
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

    def _chain(self, walk, state: int, room: int, tail: str, source: str) -> list[tuple[int, int, bool, bool]]:
        """What probably follows ``state``: (token, state before it, forced, copied) per token, up
        to ``room`` tokens and DRAFT guesses. Forced tokens are certain; at a choice the guess is
        the next token of text copied from the command (``source``) where the reply's ``tail``
        is found in it, else the model's last choice at that state. A guess and the forced
        tokens after it are fed only while they pay: while the odds that every guess so far is
        right, times a pass's cost in fed tokens (PASS_TOKENS), exceed the tokens that would be
        fed for nothing if one is wrong."""
        chain: list[tuple[int, int, bool, bool]] = []
        guesses, odds, seg = 0, 1.0, -1  # seg: where the last guess's segment starts
        copy: list[int] = []
        while len(chain) < room:
            info = walk.info(state)
            if info.jump:
                for t in info.jump[: room - len(chain)]:
                    chain.append((t, state, True, False))
                    state = walk.next_state(state, t)
                copy = []
                continue
            if info.only_eos:
                break
            if len(info.allowed) == 1:
                tok = int(info.allowed[0])
                if tok in self.eos_ids:
                    break
                chain.append((tok, state, True, False))
                state = walk.next_state(state, tok)
                continue
            if seg >= 0 and not _pays(odds, len(chain) - seg, self.pass_tokens):
                return chain[:seg]
            if guesses >= self.draft_max or not self.draft:
                break
            text = tail + "".join(walk.text(t) for t, *_ in chain)
            guess, p, copied = self._guess(walk, state, text, source, copy)
            if guess is None or guess in self.eos_ids:
                break
            seg, odds, guesses = len(chain), odds * p, guesses + 1
            chain.append((guess, state, False, copied))
            state = walk.next_state(state, guess)
        if seg >= 0 and not _pays(odds, len(chain) - seg, self.pass_tokens):
            return chain[:seg]
        return chain

    def _guess(self, walk, state: int, text: str, source: str, copy: list[int]):
        """(token, probability it is right, copied) for a choice at ``state``, or (None, 0, False).
        ``copy`` holds the rest of the copied text's tokens, consumed as they are guessed."""
        if self.copy and not copy:
            copy[:] = _copy_tokens(self.tokenizer, text, source)
        if copy:
            tok = copy.pop(0)
            if walk.allows(state, tok):
                return tok, walk.odds("copy"), True
            copy.clear()
        tok = walk.last_choice.get(state)
        return (tok, walk.odds(state), False) if tok is not None else (None, 0.0, False)

    def _choose(self, walk, state: int, h: torch.Tensor) -> int:
        info = walk.info(state)
        logits = self._logits(h, info.allowed)
        self._choice_margin = None
        if self._margin is not None and len(logits) > 1:  # an int8 reply the gate may let stand
            top = torch.topk(logits, 2).values
            self._choice_margin = float(top[0] - top[1])
            self._margin = min(self._margin, self._choice_margin)
        tok = int(info.allowed[int(torch.argmax(logits))])
        walk.last_choice[state] = tok
        self.stats["model_tokens"] += 1
        return tok

    def _decode(self, body, pending: list[int], cache, walk, state: int, max_new: int, source: str, written=()):
        """Rounds of: walk the chain (forced tokens and guesses, ``_chain``), feed pending + chain
        in one forward pass, keep the chain up to the first guess the model would not have
        chosen, and take the model's own choice there (or after the chain).

        Returns (tokens, finished, trace, eos_state): ``trace`` holds (state before, forced,
        margin) per token, the margin being the int8 copy's lead over its runner-up at a choice
        (None elsewhere); ``eos_state`` is the state where the model itself chose to end (None
        when the grammar ended it, or the budget did). ``source`` is the command's text (lower
        case), which copy drafts come from; ``written``, the reply's tokens before this call."""
        out: list[int] = []
        trace: list[tuple[int, bool, float | None]] = []
        first = True
        while True:
            tail = "".join(walk.text(t) for t in (list(written) + out)[-COPY_TAIL:]).lower()
            chain = self._chain(walk, state, max_new - len(out), tail, source)
            hs = self._hidden(body, pending + [t for t, *_ in chain], cache, first=first)[-(len(chain) + 1) :]
            first = False
            kept = 0
            choice = None
            margins: list[float | None] = []
            for i, (t, before, forced, copied) in enumerate(chain):
                if not forced:
                    c = self._choose(walk, before, hs[i])
                    walk.record("copy" if copied else before, c == t)
                    if c != t:
                        choice = c
                        break
                margins.append(None if forced else self._choice_margin)
                kept += 1
            self.stats["forced_tokens"] += sum(1 for t, _, f, _ in chain[:kept] if f)
            self.stats["drafted"] += sum(1 for t, _, f, _ in chain if not f)
            self.stats["draft_kept"] += sum(1 for t, _, f, _ in chain[:kept] if not f)
            self.stats["copied"] += sum(1 for t, _, f, c in chain[:kept] if c)
            if kept < len(chain):
                cache.crop(-(len(chain) - kept))  # forget the rejected draft tokens
            for (t, before, forced, _), m in zip(chain[:kept], margins, strict=True):
                out.append(t)
                trace.append((before, forced, m))
                state = walk.next_state(state, t)
            if len(out) >= max_new:
                return out, False, trace, None
            if choice is None:
                if walk.info(state).only_eos:
                    return out, True, trace, None
                choice = self._choose(walk, state, hs[len(chain)])
            if choice in self.eos_ids:
                self._eos_margin = self._choice_margin
                return out, True, trace, state
            out.append(choice)
            trace.append((state, False, self._choice_margin))
            nxt = walk.next_state(state, choice)
            if nxt is None:  # cannot happen with a correct mask; guard anyway
                raise ModelError(f"grammar rejected token {choice} that the mask allowed")
            state = nxt
            pending = [choice]
            if walk.info(state).only_eos:
                return out, True, trace, None
            if len(out) >= max_new:
                return out, False, trace, None

    def _must_check(self, finished: bool, trace, eos_state) -> bool:
        """Whether the fp32 model checks the int8 reply: unless every choice (the choice to end
        included) was won by ``self.verify_margin`` or more, always without a margin
        ("fast-exact"), and for a reply the budget cut off. The check covers the whole reply, not just up to its last
        close choice: where an int8 reply parts from the fp32 one, the int8 copy's own margin was
        up to 4.9 logits (benchmarks/quantisation.py), though every such reply also had a close
        choice somewhere; the reply, not the choice, is what the margin vouches for."""
        vm = self.verify_margin
        if vm is None or not finished:
            return True
        if eos_state is not None and (self._eos_margin is None or self._eos_margin < vm):
            return True
        return any(not forced and (m is None or m < vm) for _, forced, m in trace)

    def _verify(self, suffix, cache, walk, out, finished, trace, eos_state, max_new) -> tuple[list[int], bool]:
        """The fp32 model checks the int8 model's reply in one forward pass: at every token the
        int8 model chose (and where it chose to end), the fp32 model's own masked argmax must agree.
        From the first disagreement on, the fp32 model decodes the rest itself, so the reply is
        the fp32 model's greedy reply whatever the int8 model wrote."""
        t = time.perf_counter()
        hs = self._hidden(self._body, list(suffix) + out, cache, first=True)[len(suffix) - 1 :]
        self.stats["verifies"] += 1
        at, choice = None, None
        for j, (tok, (before, forced, _)) in enumerate(zip(out, trace, strict=True)):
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
        source = _source(walk, suffix)
        rest, fin, _, _ = self._decode(self._body, [choice], cache, walk, state, max_new - len(kept), source, kept)
        return kept + rest, fin


def _pays(odds: float, tokens: int, pass_tokens: float) -> bool:
    """Whether feeding ``tokens`` more (a guess and the forced text after it) is worth it when
    all guesses up to it are right with probability ``odds``: a right guess saves a pass, which
    costs about ``pass_tokens`` (PASS_TOKENS) fed tokens; a wrong one wastes the tokens."""
    return odds * pass_tokens >= (1.0 - odds) * tokens


def _source(walk, suffix: list[int]) -> str:
    """The command's text as the model saw it (the prompt's suffix), in lower case."""
    return "".join(walk.text(t) for t in suffix).lower()


def _copy_tokens(tokenizer, tail: str, source: str) -> list[int]:
    """Tokens of the command's text after the longest end of the reply (``tail``, at most
    COPY_MATCH characters) found in it: the values a reply copies ("2 meters", "kitchen")."""
    for n in range(min(COPY_MATCH, len(tail)), 0, -1):
        at = source.find(tail[-n:])
        if at >= 0:
            rest = source[at + n : at + n + COPY_SPAN]
            return tokenizer(rest, add_special_tokens=False)["input_ids"] if rest else []
    return []


def _plausible_maxima(maxima, model: LeanLlama) -> bool:
    """Whether cached calibration maxima fit ``model``: three finite, non-negative vectors per
    layer (whole by its header yet another model's, or NaN, they would make every int8 command fail)."""
    try:
        return len(maxima) == len(model.layers) and all(
            len(layer) == 3
            and all(
                isinstance(m, torch.Tensor) and m.dim() == 1 and bool(torch.isfinite(m).all()) and bool((m >= 0).all())
                for m in layer
            )
            for layer in maxima
        )
    except TypeError:
        return False
