"""Model backends, one file each; importing this package is cheap (each file imports its engine).

Every backend offers the same small interface, which is all the Translator uses:

- ``spec`` (the resolved ``ModelSpec``) and ``load_seconds``;
- ``split_prompt(messages) -> (prefix_ids, suffix_ids)``: the rendered chat prompt as token ids,
  split where the per-command text starts, so the constant few-shot prefix can be cached;
- ``compile_constraint(schema_json)``: the decode schema in the engine's own constraint form, built
  once and reused;
- ``generate(prefix_ids, suffix_ids, constraint_or_None) -> Generation``: greedy decoding;
- optional ``prime(constraint, replies)``: an engine that drafts (fast_backend) seeds its drafts
  from well-formed replies; the Translator passes the ontology's examples once;
- optional ``calibrate(runs)``: an engine with an int8 copy (fast_backend) calibrates it on
  (prefix_ids, ids) pairs; the Translator passes the same examples as the prompt puts them.

``fast_backend``: the same weights with jump-forward over forced text, draft-and-verify of
text copied from the command and of the model's own earlier choices, cached per-state masks and
a head over the allowed rows only (``grammar_walk``); for a plain Llama model it runs its own
decoder (``lean_llama``) over weights and tokenizer loaded without transformers (``lean_load``).
Engine "fast-exact" lets an int8 copy of the blocks (``int8``, run by ``lean_llama`` for plain
Llama models) write the reply and the fp32 model check it in one pass, so it answers exactly as
"fast-fp32" does; "fast" (the default) checks only replies with a close choice (a margin under
``fast_backend.verify_margin()`` logits, one per CPU kind), so it answers as "fast-fp32" does
wherever the int8 copy is sure;
"fast-int8" answers with the int8 copy alone (a few answers differ: benchmarks/REPORT.md). ``transformers_backend``
(engine "loop"): the plain one-token-per-pass greedy loop, constrained by an outlines-core Index
(``outlines_constraint``), kept as the reference the fast engine is tested against.
``llamacpp_backend``: llama.cpp through llama-cpp-python on the same GGUF file, constrained by the
GBNF grammar llama.cpp converts from the same JSON schema; an optional extra, used by the
benchmarks as the peer a user would pick.
"""

from __future__ import annotations

from .base import Backend

__all__ = ["ENGINES", "DEFAULT_ENGINE", "check_engine", "load_backend"]

ENGINES = ("fast", "fast-exact", "fast-fp32", "fast-int8", "loop")
DEFAULT_ENGINE = "fast"


def check_engine(engine: str | None) -> str:
    """The engine name to use (``engine`` or the default); an unknown one is an InputError."""
    from ..errors import InputError

    engine = engine or DEFAULT_ENGINE
    if engine not in ENGINES:
        raise InputError(f"unknown engine {engine!r}; allowed: {', '.join(ENGINES)}")
    return engine


def load_backend(spec, engine: str | None = None, threads: int | None = None) -> Backend:
    """The backend for ``engine`` (see ENGINES) over the resolved model ``spec``."""
    engine = check_engine(engine)
    if engine == "loop":
        from .transformers_backend import TransformersBackend

        return TransformersBackend(spec, threads=threads)
    from .fast_backend import FastBackend, verify_margin

    if engine in ("fast", "fast-exact"):
        margin = verify_margin() if engine == "fast" else None
        return FastBackend(spec, threads=threads, verify=True, verify_margin=margin)
    return FastBackend(spec, threads=threads, quantize="int8" if engine == "fast-int8" else None)
