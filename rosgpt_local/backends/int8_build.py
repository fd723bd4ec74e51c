"""The fast engine's int8 copy: built from the fp32 blocks, smoothed on the ontology's examples.

The copy (``int8.py``: dynamic quantisation per output channel) is run by ``LeanLlama`` for a
plain Llama model and by transformers' blocks with ``Int8Linear`` layers for any other. Before
quantising, the weights are smoothed (``lean_llama.smoothed``) by the activations of calibration
runs: the Translator passes its ontology's examples, each as the prompt puts a command and its
reply (``calibrate``), so the same ontology and prompt always give the same copy. Measuring the
activations' maxima takes fp32 passes over ~300 tokens (~1.5 s here), so they are kept in the
disk cache under the model file's identity and the runs' tokens (~10 ms to read), and a cached
entry that does not fit the model (another model's, NaN) is measured afresh, never used.
"""

from __future__ import annotations

import io
from pathlib import Path

import torch

from .. import cache as disk_cache
from .body import Body
from .int8 import int8_copy
from .lean_llama import LeanLlama, Weights, smoothed
from .prefix import PrefixCaches

__all__ = ["Int8Builder"]

Runs = list[tuple[list[int], list[int]]]  # (prompt prefix, tokens after it)


class Int8Builder:
    """Builds the int8 copy of a model's blocks. ``lean``: run it with ``LeanLlama`` where the
    model allows; ``source``: the folder the fp32 weights were read from (the model's ready copy,
    which keys the calibration cache; None where they were not read from one); ``applied``: what
    is applied over them at run time (the adapters' sha256s, ``FastBackend(share=...)``), in the key too."""

    def __init__(self, lean: bool = True, source: Path | None = None, applied: tuple = ()):
        self.lean = lean
        self.source = source
        self.applied = applied
        self.runs: Runs = []

    def calibrate(self, runs: Runs) -> None:
        """The (prompt prefix, tokens after it) pairs to calibrate on, before the copy is built."""
        self.runs = [(list(p), list(t)) for p, t in runs if t]

    def build(self, body: Body, caches: PrefixCaches, transformers_model):
        """The int8 copy of ``body``'s blocks. ``caches``: ``body``'s prefix caches (calibration
        runs start from them); ``transformers_model()``: the model, where ``body`` is not lean."""
        try:
            return self._build(body, caches, transformers_model)
        finally:
            release_freed_memory()

    def _build(self, body: Body, caches: PrefixCaches, transformers_model):
        if body.lean:
            return LeanLlama(self.smoothed(body.module, caches), int8=True)
        model = transformers_model() if self.lean else None
        if model is not None and LeanLlama.supports(model):
            # transformers' model (the first run, before the ready copy exists): the same
            # smoothed copy, calibrated through an fp32 LeanLlama over its weights (no copies)
            return LeanLlama(self.smoothed(LeanLlama(model), PrefixCaches()), int8=True)
        return int8_copy(body.module)

    def smoothed(self, fp32: LeanLlama, caches: PrefixCaches) -> LeanLlama | Weights:
        """``fp32``'s weights smoothed by the calibration runs' activations (``caches``: ``fp32``'s
        prefix caches); ``fp32`` itself without any runs (a backend used alone)."""
        if not self.runs:
            return fp32
        path = self.maxima_path()
        maxima = None
        data = None if path is None else disk_cache.read_checked(path)  # None where absent or not whole
        if data is not None:
            try:
                maxima = torch.load(io.BytesIO(data), weights_only=True)
                if not plausible_maxima(maxima, fp32):
                    maxima = None
            except Exception:  # noqa: BLE001 - whole, yet foreign (another torch): measure afresh
                maxima = None
        if maxima is None:
            prefill = Body(fp32).prefill
            runs = [(t, caches.get(p, prefill).clone()) for p, t in self.runs]
            with torch.inference_mode():
                maxima = fp32.input_maxima(runs)
            if path is not None:
                buf = io.BytesIO()
                torch.save(maxima, buf)
                disk_cache.write_atomically(path, buf.getvalue())
        return smoothed(fp32, maxima)

    def maxima_path(self) -> Path | None:
        """Where the calibration's activation maxima are cached (None: cache off, or the model
        was not read from a file: the smoothing then runs on a LeanLlama only a test built)."""
        d = disk_cache.cache_dir("calibration")
        if d is None or self.source is None:
            return None
        st = (self.source / "model.safetensors").stat()
        parts = (self.source.resolve(), st.st_size, st.st_mtime_ns, torch.__version__, self.runs)
        k = disk_cache.key(*parts, *self.applied)  # no adapter applied: the key it always had
        return d / f"{k}.pt"


def plausible_maxima(maxima, model: LeanLlama) -> bool:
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


def release_freed_memory() -> None:
    """Give the memory the build freed back to the system. The smoothed fp32 weights (~430 MB,
    one tensor per product) are freed once quantised, but glibc keeps such blocks in its heap:
    measured on a server's warm-up, resident memory stayed at 1.39 GB; after ``malloc_trim`` it
    is 1.0 GB. Elsewhere than glibc (musl, macOS) this does nothing."""
    import ctypes

    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass
