"""The fast engine: the same model, grammar and greedy choices as the loop, without its waste.

Measured on the 2-core machine, a constrained command was ~30 output tokens, each a full forward
pass (~44 ms fp32, 85 % of it matrix products bound by memory bandwidth), about half of them
forced by the grammar. This engine (numbers: benchmarks/engine_latency.py, REPORT.md):

1. **jumps forward** over forced text (``grammar_walk.GrammarWalk``): tokens the grammar forces are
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

The engine is composed of parts, each in its own module: the blocks a pass runs, lean or
transformers' (``body.Body``); the prompt prefixes' caches (``prefix.PrefixCaches``); the
drafting policy (``drafting.DraftPolicy``); the int8 copy and its calibration (``int8_build``);
the gate that decides whether a reply is checked (``check_gate.CheckGate``). This class holds
the decoding loop that uses them, and the counters. It offers the contract every backend does
(``base.Backend``: split_prompt, compile_constraint, generate; and ``Primes``, ``Calibrates``), so
the Translator does not know which engine it holds. ``jump``, ``draft`` and ``verify`` switch the
parts off one by one; tests/test_fast_engine.py holds each against the loop.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

import torch

from ..errors import ModelError
from ..registry import ModelSpec
from .body import Body
from .check_gate import CheckGate, Verdict
from .drafting import DraftPolicy, command_text
from .generation import Generation
from .int8 import activation_bits
from .int8_build import Int8Builder
from .prefix import PrefixCaches, end_ids, split_prompt
from .transformers_backend import CONSTRAINED_MAX_TOKENS

__all__ = ["FastBackend", "QUANTIZE", "VERIFY_MARGINS", "verify_margin"]

QUANTIZE = ("int8", None)
SMALL_HEAD = 4096  # allowed sets up to this size get a head over their rows only
# The gate's margin in logits per activation width of the int8 copy (see the module docstring):
# 7 bits measured smoothed on an AMD EPYC (AVX2, no VNNI), 8 bits unsmoothed on an Intel Xeon with
# VNNI, where every differing reply had a choice closer than 1.1; kept at 3 until a smoothed
# measurement on such a CPU says how far it may come down (benchmarks/quantisation.py).
VERIFY_MARGINS = {7: 3.0, 8: 3.0}
STATS = (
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
)


def verify_margin(bits: int | None = None) -> float:
    """The gate's margin for ``bits``-bit activations (default: this CPU's)."""
    return VERIFY_MARGINS[bits or activation_bits()]


def engine_name(quantize: str | None, verify: bool, margin: float | None) -> str:
    """The engine name (``backends.ENGINE_CONFIGS``) that these settings make."""
    from . import ENGINE_CONFIGS

    for c in ENGINE_CONFIGS.values():
        if not c.loop and (c.quantize, c.verify, c.gated) == (quantize, verify, verify and margin is not None):
            return c.name
    raise ModelError(f"no engine has quantize={quantize!r}, verify={verify!r}, margin={margin!r}")


class FastBackend:
    """One loaded model and the fast decoding loop. Not thread-safe: serialise calls."""

    def __init__(
        self,
        spec: ModelSpec,
        threads: int | None = None,
        quantize: str | None = None,
        jump: bool = True,
        draft: bool = True,
        verify: bool = False,
        verify_margin: float | None = None,
        lean: bool = True,
        copy: bool = True,
        share: FastBackend | None = None,
    ):
        if quantize not in QUANTIZE:
            raise ModelError(f"unknown quantisation {quantize!r}; allowed: int8, none")
        if verify and quantize:
            raise ModelError("verify drafts with an int8 copy and checks with the fp32 model: quantize must be None")
        self.spec = spec
        if threads:
            torch.set_num_threads(threads)
        t0 = time.perf_counter()
        self.lean = lean
        self._model = None
        # each sets tokenizer, fp32, head, vocab_size, _ready, _tokens_from, shares
        if share is not None:
            self._share(share)
        else:
            self._load_model()
        self.eos_ids = end_ids(self.tokenizer)
        self.prefixes = PrefixCaches()  # the fp32 body's
        self.int8_prefixes = PrefixCaches()  # the int8 copy's: copies of the fp32 ones (docstring, 5.)
        self.jump = jump
        self.policy = DraftPolicy(self.tokenizer, frozenset(self.eos_ids), draft=draft, copy=copy)
        # the calibration cache's key: the weights' file, and the adapters applied over them
        self.builder = Int8Builder(lean, self._ready if share is None else share._ready, self.shares)
        self.int8: Body | None = None  # the int8 copy, which drafts (verify) or answers (quantize)
        self._walks: dict[tuple, object] = {}
        self.quantize = quantize
        self.verify = verify
        self.gate = CheckGate(verify_margin)  # margin None: check every reply
        self.engine = engine_name(quantize, verify, verify_margin)
        self._constrained_calls = 0
        self._margin: float | None = None  # the smallest margin of the current int8 reply
        self._choice_margin: float | None = None  # ... of the last choice in it
        self._eos_margin: float | None = None  # ... of its choice to end
        self.last_margin: float | None = None  # ... and of the last one (None: no int8 reply)
        # per token of the last int8 reply (None where forced), then its choice to end, if it chose
        self.last_margins: list[float | None] = []
        self.last_verdict: Verdict | None = None  # the gate's, on the last int8 reply it saw
        self.load_seconds = time.perf_counter() - t0
        # Counters and seconds per phase, summed over calls (benchmarks/engine_latency.py reads them).
        self.stats: dict[str, float] = dict.fromkeys(STATS, 0)

    @property
    def verify_margin(self) -> float | None:
        """The gate's margin (``check_gate``); None: every int8 reply is checked."""
        return self.gate.margin

    @verify_margin.setter
    def verify_margin(self, value: float | None) -> None:
        self.gate.margin = value

    def _load_model(self) -> None:
        """The fp32 model: a ``LeanLlama`` read from the model's ready copy without transformers
        (``lean_load``: ~0.3 s, where transformers' imports and objects took ~4 s of a cold start),
        or transformers' model where there is no such copy yet (the first run after install
        makes it) or the model is not a plain Llama. ``fp32`` runs the blocks (the prompt
        prefix, fp32 decoding, checks); ``head`` is the LM head's weight, used directly."""
        from .transformers_backend import ready_copy

        got = None
        self._ready = ready_copy(self.spec) if self.lean else None  # where a LeanLlama was read from
        if self._ready is not None:
            from . import lean_load

            got = lean_load.load(self._ready)
        if got is None:
            self._ready = None
            from .transformers_backend import load_transformers

            self.tokenizer, self._model = load_transformers(self.spec)
            self.head = self._model.get_output_embeddings().weight.detach()
            self.fp32 = Body(self._model.get_decoder())
        else:
            self.tokenizer, lean_model = got
            self.fp32 = Body(lean_model)
            self.head = lean_model.head
        self.vocab_size = self.head.shape[0]
        self._tokens_from = None if self._ready is None else self._ready / "tokenizer.json"
        self.shares: tuple = ()

    def _share(self, other: FastBackend) -> None:
        """The fp32 model as ``other``'s weights with the difference of the two adapters applied
        at run time (``adapters.adapter_difference``): another robot's tuned model on the same
        base, without a merged copy of its own (~420 MB of weights each, measured on a server's
        second robot). ``other``'s tokenizer, embedding and head are used as they are (adapters
        change none of them). ModelError where ``other`` cannot be shared: another base, or no
        lean fp32 model of its own weights."""
        from .adapters import adapter_difference, sha256_file
        from .lean_llama import LeanLlama

        mine, theirs = self.spec, other.spec
        if (mine.path, mine.gguf_file) != (theirs.path, theirs.gguf_file):
            raise ModelError(f"model {mine.name!r} is not on {theirs.name!r}'s base: it cannot share its weights")
        base = other.fp32.module
        if not other.fp32.lean or base.low_rank or not self.lean:
            raise ModelError(f"model {theirs.name!r} has no lean fp32 model of its own weights to share")
        delta = adapter_difference(theirs.adapter, mine.adapter)
        self.fp32 = Body(LeanLlama(base, low_rank=delta))
        self.tokenizer, self.head, self.vocab_size = other.tokenizer, other.head, other.vocab_size
        self._ready, self._tokens_from = None, other._tokens_from
        self.shares = tuple(a and (a.get("sha256") or sha256_file(a["path"])) for a in (theirs.adapter, mine.adapter))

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

    # -- prompt and grammar ---------------------------------------------------------------------
    def split_prompt(self, messages: list[dict]) -> tuple[list[int], list[int]]:
        """Token ids of (constant prefix, per-command suffix): ``prefix.split_prompt``."""
        return split_prompt(self.tokenizer, messages)

    def compile_constraint(self, schema_json: str):
        """A ``GrammarWalk`` over the outlines-core Index: the Index plus its per-state cache."""
        from .grammar_walk import GrammarWalk, cached_token_texts
        from .outlines_constraint import build_index

        index = build_index(self.tokenizer, schema_json)
        key = (id(index), self.jump)
        if key not in self._walks:
            texts = cached_token_texts(self.tokenizer, self.vocab_size, self._tokens_from)
            self._walks[key] = GrammarWalk(
                index, self.tokenizer, self.vocab_size, self.eos_ids, jump=self.jump, texts=texts
            )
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

    def calibrate(self, runs: list[tuple[list[int], list[int]]]) -> None:
        """(prompt prefix, tokens after it) pairs to calibrate the int8 copy on, before it is
        built (``int8_build``): the Translator passes its ontology's examples."""
        self.builder.calibrate(runs)

    # -- the parts' caches and the int8 copy ------------------------------------------------------
    def _fp32_cache(self, prefix: list[int]):
        return self.prefixes.get(prefix, self.fp32.prefill)

    def _int8_cache(self, prefix: list[int]):
        """The int8 copy's cache of ``prefix``: a copy of the fp32 model's (see the docstring)."""
        assert self.int8 is not None, "built before its first use"
        int8 = self.int8
        return self.int8_prefixes.get(prefix, lambda p: int8.adopt(self._fp32_cache(p)))

    def _build_int8(self) -> Body:
        return Body(self.builder.build(self.fp32, self.prefixes, lambda: self.model))

    def _quantized(self) -> Body:
        """The int8 copy that answers (engine "fast-int8"), built at its first command: after the
        Translator has calibrated it (``calibrate``), never before."""
        if self.int8 is None:
            self.int8 = self._build_int8()
        return self.int8

    def _drafter(self) -> Body | None:
        """The int8 copy of the blocks that drafts for the fp32 model, built at the second
        constrained command: quantising takes ~2 s here, which a one-shot process (one
        translation, then exit) would spend for nothing; its first command decodes in fp32 alone,
        with the same answer."""
        self._constrained_calls += 1
        if self.int8 is None and self._constrained_calls >= 2:
            self.int8 = self._build_int8()
        return self.int8

    # -- decoding -------------------------------------------------------------------------------
    def _hidden(self, body: Body, ids: list[int], cache, first: bool = False) -> torch.Tensor:
        """Feed ``ids`` to ``body`` (one forward pass); the hidden states of every fed position."""
        t = time.perf_counter()
        self.stats["forwards"] += 1
        self.stats["fed_tokens"] += len(ids)
        hs = body(ids, cache)
        self.stats["prefill_s" if first else "forward_s"] += time.perf_counter() - t
        return hs

    def _logits(self, h: torch.Tensor, rows: torch.Tensor | None) -> torch.Tensor:
        t = time.perf_counter()
        if rows is None:
            out = torch.mv(self.head, h)
        elif len(rows) <= SMALL_HEAD:
            out = torch.mv(self.head.index_select(0, rows), h)
        else:
            out = torch.mv(self.head, h).index_select(0, rows)
        self.stats["head_s"] += time.perf_counter() - t
        return out

    @torch.inference_mode()
    def generate(
        self, prefix: list[int], suffix: list[int], walk=None, max_new_tokens: int | None = None
    ) -> Generation:
        """Greedy decoding, constrained by a ``GrammarWalk`` (from compile_constraint) or free (None)."""
        max_new = max_new_tokens or (CONSTRAINED_MAX_TOKENS if walk is not None else self.spec.max_new_tokens)
        t0 = time.perf_counter()
        caches = []
        try:
            if walk is None:
                cache = self._fp32_cache(prefix)
                caches.append(cache)
                out, finished = self._free(suffix, cache, max_new)
            elif self.quantize:
                body = self._quantized()
                cache = self._int8_cache(prefix)
                caches.append(cache)
                out, finished, _, _ = self._decode(
                    body, list(suffix), cache, walk, walk.initial, max_new, command_text(walk, suffix)
                )
            elif self.verify and self._drafter() is not None:
                out, finished = self._drafted(prefix, suffix, walk, max_new, caches)
            else:
                cache = self._fp32_cache(prefix)
                caches.append(cache)
                out, finished, _, _ = self._decode(
                    self.fp32, list(suffix), cache, walk, walk.initial, max_new, command_text(walk, suffix)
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

    def _drafted(self, prefix, suffix, walk, max_new: int, caches: list) -> tuple[list[int], bool]:
        """The int8 copy writes the reply; the gate decides whether the fp32 model checks it."""
        assert self.int8 is not None, "the drafter is built"
        dcache = self._int8_cache(prefix)
        caches.append(dcache)
        self._margin = float("inf")
        try:
            out, finished, trace, eos_state = self._decode(
                self.int8, list(suffix), dcache, walk, walk.initial, max_new, command_text(walk, suffix)
            )
            self.last_margin = self._margin
            self.last_margins = [m for _, _, m in trace] + ([self._eos_margin] if eos_state is not None else [])
            self.last_verdict = self.gate.decide(finished, trace, eos_state, self._eos_margin)
        finally:
            self._margin = self._eos_margin = None
        if not self.last_verdict.check:
            self.stats["verify_skipped"] += 1
            return out, finished
        cache = self._fp32_cache(prefix)
        caches.append(cache)
        return self._verify(suffix, cache, walk, out, finished, trace, eos_state, max_new)

    def _free(self, suffix: list[int], cache, max_new: int) -> tuple[list[int], bool]:
        out: list[int] = []
        pending = list(suffix)
        while len(out) < max_new:
            tok = int(torch.argmax(self._logits(self._hidden(self.fp32, pending, cache, first=not out)[-1], None)))
            self.stats["model_tokens"] += 1
            if tok in self.eos_ids:
                return out, True
            out.append(tok)
            pending = [tok]
        return out, False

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
            tail = self.policy.tail(walk, list(written) + out)
            chain = self.policy.chain(walk, state, max_new - len(out), tail, source)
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

    def _verify(self, suffix, cache, walk, out, finished, trace, eos_state, max_new) -> tuple[list[int], bool]:
        """The fp32 model checks the int8 model's reply in one forward pass: at every token the
        int8 model chose (and where it chose to end), the fp32 model's own masked argmax must agree.
        From the first disagreement on, the fp32 model decodes the rest itself, so the reply is
        the fp32 model's greedy reply whatever the int8 model wrote."""
        t = time.perf_counter()
        hs = self._hidden(self.fp32, list(suffix) + out, cache, first=True)[len(suffix) - 1 :]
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
        source = command_text(walk, suffix)
        rest, fin, _, _ = self._decode(self.fp32, [choice], cache, walk, state, max_new - len(kept), source, kept)
        return kept + rest, fin


if TYPE_CHECKING:  # mypy holds it to the engine contract and its two options (backends/base.py)
    from .base import Backend, Calibrates, Primes

    _contract: type[Backend] = FastBackend
    _primes: type[Primes] = FastBackend
    _calibrates: type[Calibrates] = FastBackend
