"""transformers on the CPU: load a model, then greedy-decode with or without a token constraint.

Why our own decoding loop instead of ``model.generate``: the few-shot prompt is the same for every
command, so its key/value cache is computed once and reused (only the user's text is new), and the
same loop runs constrained and free decoding, so the two modes differ in the mask alone.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from typing import TYPE_CHECKING

import torch

from .. import cache as disk_cache
from ..errors import ModelError, ModelNotFoundError
from ..registry import ModelSpec
from .body import Body
from .generation import Generation
from .prefix import PrefixCaches, end_ids, split_prompt

__all__ = ["TransformersBackend", "Generation", "CONSTRAINED_MAX_TOKENS"]

CONSTRAINED_MAX_TOKENS = 4096
# model copies the disk cache keeps (dequantised or merged, ~540 MB each for SmolLM2-135M): the
# three robots' tuned models and their base, and two more
MODEL_COPIES = 6


class TransformersBackend:
    """One loaded model + tokenizer. Thread-compatible, not thread-safe: serialise calls."""

    engine = "loop"

    def __init__(self, spec: ModelSpec, threads: int | None = None):
        self.spec = spec
        if threads:
            torch.set_num_threads(threads)
        t0 = time.perf_counter()
        self._load_model()
        self.load_seconds = time.perf_counter() - t0
        self.eos_ids = end_ids(self.tokenizer)
        self._prefix_caches = PrefixCaches()

    def _load_model(self) -> None:
        """Sets ``tokenizer``, ``model`` and ``vocab_size``."""
        self.tokenizer, self.model = load_transformers(self.spec)
        self.vocab_size = self.model.get_output_embeddings().weight.shape[0]

    # -- prompt ---------------------------------------------------------------------------
    def split_prompt(self, messages: list[dict]) -> tuple[list[int], list[int]]:
        """Token ids of (constant prefix, per-command suffix): ``prefix.split_prompt``."""
        return split_prompt(self.tokenizer, messages)

    def compile_constraint(self, schema_json: str):
        """The decode schema as an outlines-core Index over this tokenizer (memoised, disk-cached)."""
        from .outlines_constraint import build_index

        return build_index(self.tokenizer, schema_json)

    # -- decoding -------------------------------------------------------------------------
    @torch.inference_mode()
    def generate(
        self, prefix: list[int], suffix: list[int], index=None, max_new_tokens: int | None = None
    ) -> Generation:
        """Greedy decoding. ``index``: an outlines_core Index (constrained) or None (free).

        Constrained decoding gets a budget of CONSTRAINED_MAX_TOKENS: the grammar is finite
        (bounded steps, enums and bounded numbers), so a run always reaches its end and the
        reply always parses, even from random weights; real models stop after ~30 tokens a step.
        """
        max_new = max_new_tokens or (CONSTRAINED_MAX_TOKENS if index is not None else self.spec.max_new_tokens)
        cache = self._cache_for(prefix)
        ids = torch.tensor([suffix], dtype=torch.long)
        out_ids: list[int] = []
        state = index.get_initial_state() if index is not None else None
        finished = False
        mask = torch.empty(self.vocab_size, dtype=torch.bool)
        try:
            for _ in range(max_new):
                logits = self.model(input_ids=ids, cache=cache, use_cache=True).logits[0, -1]
                if index is not None:
                    allowed = index.get_allowed_tokens(state)
                    mask.fill_(True)
                    mask[torch.tensor([a for a in allowed if a < self.vocab_size], dtype=torch.long)] = False
                    logits = logits.masked_fill(mask, float("-inf"))
                tok_id = int(torch.argmax(logits))
                if tok_id in self.eos_ids:
                    finished = True
                    break
                out_ids.append(tok_id)
                if index is not None:
                    state = index.get_next_state(state, tok_id)
                    if state is None:  # cannot happen with a correct mask; guard anyway
                        raise ModelError(f"grammar rejected token {tok_id} that the mask allowed")
                    # The grammar is complete and allows only EOS: stop without another forward pass.
                    if index.is_final_state(state) and set(index.get_allowed_tokens(state)) <= self.eos_ids:
                        finished = True
                        break
                ids = torch.tensor([[tok_id]], dtype=torch.long)
        except RuntimeError as e:
            raise ModelError(f"model {self.spec.name!r} failed while generating: {e}") from e
        finally:
            extra = cache.get_seq_length() - len(prefix)
            if extra > 0:
                cache.crop(-extra)  # back to the shared prefix for the next command
        text = self.tokenizer.decode(out_ids, skip_special_tokens=False)
        return Generation(text, out_ids, len(prefix) + len(suffix), finished)

    def _cache_for(self, prefix: list[int]):
        """The KV cache of ``prefix``, computed once (``prefix.PrefixCaches``)."""
        return self._prefix_caches.get(prefix, Body(self.model).prefill)


def _prepare(spec: ModelSpec) -> None:
    # Quiet the GGUF dequantisation progress bars and hub telemetry; never reach a hub for a
    # local model (nothing can be downloaded at run time here).
    os.environ.setdefault("HF_HUB_DISABLE_TELEMETRY", "1")
    if spec.origin != "hub":
        os.environ.setdefault("HF_HUB_OFFLINE", "1")
    from transformers.utils import logging as hf_logging

    hf_logging.set_verbosity_error()
    hf_logging.disable_progress_bar()


def _from_cache(d):
    """(tokenizer, model) from a cached copy in ``d``, or None when there is none, it is damaged
    (its manifest, ``cache.check``) or it is unreadable: the caller then rebuilds it."""
    if d is None or not d.exists() or not disk_cache.usable(d):
        return None
    from transformers import AutoModelForCausalLM, AutoTokenizer

    try:
        got = AutoTokenizer.from_pretrained(d), AutoModelForCausalLM.from_pretrained(d, dtype=torch.float32)
    except Exception as e:  # noqa: BLE001 - whole by its manifest yet unreadable (another version): rebuild
        disk_cache.warn_once(str(d), f"the cache entry {d} cannot be read ({type(e).__name__}): rebuilding it")
        return None
    disk_cache.touch(d)
    return got


def _check_gguf(spec: ModelSpec) -> None:
    """A GGUF with a recorded sha256 is checked before it is dequantised (~0.2 s, once: the
    dequantised copy is cached under the file's size and mtime): a damaged or other file would
    otherwise become a model that answers wrongly, silently."""
    if not (spec.gguf_file and spec.gguf_sha256):
        return
    from .adapters import sha256_file

    f = Path(spec.path) / spec.gguf_file
    if sha256_file(f) != spec.gguf_sha256:
        raise ModelError(
            f"model {spec.name!r}: {f} does not match its sha256 (damaged, or another version of the file); "
            "reinstall it (models/*.yaml, install:)"
        )


def load_transformers(spec: ModelSpec):
    """(tokenizer, model in eval mode) through transformers: the base model, or the base with
    the spec's adapter merged in; from the disk cache where it holds them."""
    tok, model = _load_merged(spec) if spec.adapter else _load(spec)
    model.eval()
    return tok, model


def _load(spec: ModelSpec):
    _prepare(spec)
    from transformers import AutoModelForCausalLM, AutoTokenizer

    kw = {"gguf_file": spec.gguf_file} if spec.gguf_file else {}
    try:
        cached = _gguf_cache_dir(spec)
        got = _from_cache(cached)
        if got is not None:
            return got
        _check_gguf(spec)
        tok = AutoTokenizer.from_pretrained(spec.path, **kw)
        model = AutoModelForCausalLM.from_pretrained(spec.path, dtype=torch.float32, **kw)
        if cached is not None:
            _save_atomically(cached, tok, model)
    except (OSError, ValueError) as e:
        hint = (
            " (a hub id needs network access; offline, pass a local directory or .gguf file)"
            if spec.origin == "hub"
            else ""
        )
        raise ModelNotFoundError(f"cannot load model {spec.name!r} from {spec.path}: {e}{hint}") from e
    return tok, model


def _load_merged(spec: ModelSpec):
    """Base weights with the adapter merged in, once, not per token. The merged copy is cached
    beside the dequantised one (merging pages in and rewrites every adapted weight: ~1 s of each
    cold start); its key holds the adapter's expected sha256 and the file's size and mtime, so an
    altered file is merged afresh, which checks its sha256 and refuses it."""
    from .adapters import merge_adapter

    _prepare(spec)
    adapter = spec.adapter
    assert adapter is not None, "only called for a spec with an adapter"
    target = _merged_cache_dir(spec)
    if target is not None:
        got = _from_cache(target)
        if got is not None:
            return got
    tok, model = _load(spec)
    with torch.no_grad():
        merge_adapter(model, adapter["path"], adapter.get("sha256"))
    if target is not None:
        _save_atomically(target, tok, model)
    return tok, model


def _merged_cache_dir(spec: ModelSpec):
    """Where the adapter-merged copy of ``spec`` lives (None: no GGUF base, or cache off)."""
    adapter = spec.adapter
    assert adapter is not None, "only for a spec with an adapter"
    base_dir = _gguf_cache_dir(spec)
    if base_dir is None:
        return None
    st = os.stat(adapter["path"])
    return base_dir.parent / disk_cache.key(
        base_dir.name, adapter.get("sha256"), os.path.realpath(adapter["path"]), st.st_size, st.st_mtime_ns, "merged"
    )


def ready_copy(spec: ModelSpec):
    """The directory that holds ``spec``'s model as transformers saves one, ready to load as it
    is (the dequantised or merged copy in the cache, or a local model without an adapter), or
    None where there is none yet; ``lean_load`` reads it without transformers."""
    if spec.gguf_file:
        d = _merged_cache_dir(spec) if spec.adapter else _gguf_cache_dir(spec)
    elif spec.origin != "hub" and not spec.adapter and os.path.isdir(spec.path):
        d = Path(spec.path)
    else:
        return None
    if d is None or not (d / "config.json").exists():
        return None
    if spec.gguf_file:
        if not disk_cache.usable(d):  # damaged: the caller loads through transformers, which rebuilds it
            return None
        disk_cache.touch(d)  # a use, for the cache's least-recently-used order
    return d


def _gguf_cache_dir(spec: ModelSpec):
    """Where the dequantised copy of a GGUF model lives (None: not a GGUF model, or cache off)."""
    if not spec.gguf_file:
        return None
    d = disk_cache.cache_dir("models")
    if d is None:
        return None
    f = os.path.join(spec.path, spec.gguf_file)
    st = os.stat(f)
    # the version from the package metadata: importing transformers takes ~1 s of a cold start
    from importlib.metadata import version

    return d / disk_cache.key(
        os.path.realpath(f), st.st_size, st.st_mtime_ns, version("transformers"), torch.__version__
    )


def _save_atomically(target, tok, model) -> None:
    import shutil
    import tempfile

    tmp = None
    try:
        tmp = tempfile.mkdtemp(dir=target.parent, prefix=".tmp-")
        # The weights are already plain fp32 after dequantisation; only the "gguf" marker
        # stops save_pretrained, so the copy is saved as the ordinary model it now is.
        if hasattr(model.config, "quantization_config"):
            del model.config.quantization_config
        model.hf_quantizer = None
        model.is_quantized = False
        tok.save_pretrained(tmp)
        model.save_pretrained(tmp)
        disk_cache.seal(Path(tmp))
        disk_cache.replace_dir(Path(tmp), target)
    except Exception as e:  # noqa: BLE001 - caching is an optimisation: never fail a load because of it
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
        disk_cache.warn_once(str(target.parent), f"cannot write the cache at {target.parent} ({e}): going on uncached")
        return
    disk_cache.prune(target.parent, MODEL_COPIES, protect=target)


if TYPE_CHECKING:  # mypy holds it to the engine contract (backends/base.py)
    from .base import Backend

    _contract: type[Backend] = TransformersBackend
