"""The constraint backend: a JSON Schema compiled by outlines-core into a token-level Index.

Compiling walks the whole vocabulary through the grammar's automaton, the expensive part (~6 s
for the ground-robot grammar over SmolLM2's 49k tokens), so an Index is built once per
(tokenizer, schema), memoised in the process and pickled to the disk cache (cache.py).
"""

from __future__ import annotations

import hashlib
import pickle
import threading

from .. import cache

__all__ = ["build_index", "grammar_regex"]

_MEMO: dict[tuple[int, str], object] = {}
_LOCK = threading.Lock()


def grammar_regex(schema_json: str, whitespace_pattern: str = "") -> str:
    """The regular expression outlines-core compiles from a JSON Schema (the decode grammar)."""
    from outlines_core.json_schema import build_regex_from_schema

    return build_regex_from_schema(schema_json, whitespace_pattern)


def _vocab_fingerprint(tokenizer) -> str:
    items = sorted(tokenizer.get_vocab().items())
    return hashlib.sha256(repr((items, tokenizer.eos_token_id)).encode()).hexdigest()


def build_index(tokenizer, schema_json: str, whitespace_pattern: str = ""):
    """outlines_core.Index for ``schema_json`` over ``tokenizer``'s vocabulary (memoised, cached).

    ``whitespace_pattern=""``: compact JSON only, the format the few-shot examples show; free
    whitespace would let a small model wander into long runs of spaces.
    """
    memo_key = (id(tokenizer), schema_json + "\0" + whitespace_pattern)
    with _LOCK:
        if memo_key in _MEMO:
            return _MEMO[memo_key]
        from importlib.metadata import version

        d = cache.cache_dir("index")
        path = None
        if d is not None:
            # The installed outlines-core version is part of the key: a pickled Index from another
            # release may not load, or may load and mean something else.
            k = cache.key(_vocab_fingerprint(tokenizer), schema_json, whitespace_pattern, version("outlines-core"))
            path = d / f"{k}.pickle"
            data = cache.read_checked(path)  # None: absent, or not whole (then removed, and rebuilt)
            if data is not None:
                try:
                    _MEMO[memo_key] = pickle.loads(data)
                    return _MEMO[memo_key]
                except Exception:  # noqa: BLE001 - whole, yet not an Index this version reads: rebuild it
                    pass
        from outlines.backends.outlines_core import OutlinesCoreBackend
        from outlines.models.transformers import TransformerTokenizer
        from outlines_core import Index

        from .lean_load import LeanTokenizer

        # outlines reads transformers' tokenizer; the fast engine's own loads it for this only
        tt = TransformerTokenizer(tokenizer.hf if isinstance(tokenizer, LeanTokenizer) else tokenizer)
        vocab = OutlinesCoreBackend.create_outlines_core_vocabulary(
            tt.get_vocab(), tt.eos_token_id, tt.eos_token, tt.convert_token_to_string
        )
        index = Index(grammar_regex(schema_json, whitespace_pattern), vocab)
        if path is not None:
            cache.write_atomically(path, pickle.dumps(index))
        _MEMO[memo_key] = index
        return index
