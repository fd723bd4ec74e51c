"""The constraint backend: a JSON Schema compiled by outlines-core into a token-level Index.

Compiling walks the whole vocabulary through the grammar's automaton, the expensive part, so an
Index is built once per (tokenizer, schema) per process and reused for every command.
"""

from __future__ import annotations

import hashlib
import threading

__all__ = ["build_index"]

_CACHE: dict[tuple[int, str], object] = {}
_LOCK = threading.Lock()


def build_index(tokenizer, schema_json: str, whitespace_pattern: str = ""):
    """outlines_core.Index for ``schema_json`` over ``tokenizer``'s vocabulary (memoised).

    ``whitespace_pattern=""``: compact JSON only, the format the few-shot examples show; free
    whitespace would let a small model wander into long runs of spaces.
    """
    key = (id(tokenizer), hashlib.sha256((schema_json + "\0" + whitespace_pattern).encode()).hexdigest())
    with _LOCK:
        if key not in _CACHE:
            from outlines.backends.outlines_core import OutlinesCoreBackend
            from outlines.models.transformers import TransformerTokenizer
            from outlines_core import Index
            from outlines_core.json_schema import build_regex_from_schema

            tt = TransformerTokenizer(tokenizer)
            vocab = OutlinesCoreBackend.create_outlines_core_vocabulary(
                tt.get_vocab(), tt.eos_token_id, tt.eos_token, tt.convert_token_to_string
            )
            regex = build_regex_from_schema(schema_json, whitespace_pattern)
            _CACHE[key] = Index(regex, vocab)
        return _CACHE[key]
