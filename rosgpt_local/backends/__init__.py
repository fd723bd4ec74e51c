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

from dataclasses import dataclass

from .base import Backend

__all__ = ["ENGINES", "ENGINE_CONFIGS", "DEFAULT_ENGINE", "EngineConfig", "check_engine", "engine_help", "load_backend"]


@dataclass(frozen=True)
class EngineConfig:
    """What one engine name means: the one place names map to settings (``load_backend``) and
    back (``fast_backend.engine_name``), and where each is described (``engine_help``)."""

    name: str
    help: str
    """What it does, for ``--engine``'s help."""
    loop: bool = False
    """The one-token-per-pass reference (``transformers_backend``); the rest are the fast engine."""
    quantize: str | None = None
    """"int8": the int8 copy answers alone."""
    verify: bool = False
    """An int8 copy writes each reply and the fp32 model checks it in one pass."""
    gated: bool = False
    """... only a reply with a close choice (``fast_backend.verify_margin()``, per CPU kind)."""


ENGINE_CONFIGS = {
    c.name: c
    for c in (
        EngineConfig(
            "fast",
            "an int8 copy writes, the fp32 model checks in one pass any reply with a close choice",
            verify=True,
            gated=True,
        ),
        EngineConfig("fast-exact", "the fp32 model checks every reply; answers as fast-fp32 does", verify=True),
        EngineConfig("fast-fp32", "the fp32 model alone, the loop's answers"),
        EngineConfig("fast-int8", "int8 alone: a few answers differ; benchmarks/REPORT.md", quantize="int8"),
        EngineConfig("loop", "the one-token-per-pass reference", loop=True),
    )
}
ENGINES = tuple(ENGINE_CONFIGS)
DEFAULT_ENGINE = "fast"


def engine_help() -> str:
    """Every engine and what it does, the default first, as ``--engine`` describes them."""
    said = [f"{c.name} ({'default: ' if c.name == DEFAULT_ENGINE else ''}{c.help})" for c in ENGINE_CONFIGS.values()]
    return "decoding engine: " + ", ".join(said)


def check_engine(engine: str | None) -> str:
    """The engine name to use (``engine`` or the default); an unknown one is an InputError."""
    from ..errors import InputError

    engine = engine or DEFAULT_ENGINE
    if engine not in ENGINES:
        raise InputError(f"unknown engine {engine!r}; allowed: {', '.join(ENGINES)}")
    return engine


def load_backend(spec, engine: str | None = None, threads: int | None = None, share=None) -> Backend:
    """The backend for ``engine`` (see ENGINES) over the resolved model ``spec``. ``share``:
    another robot's loaded fast-engine backend whose weights this one uses, with the difference
    of the two adapters applied at run time (``FastBackend(share=...)``); where it cannot be
    shared (another base model, the loop engine), the model is loaded as usual."""
    c = ENGINE_CONFIGS[check_engine(engine)]
    if c.loop:
        from .transformers_backend import TransformersBackend

        return TransformersBackend(spec, threads=threads)
    from ..errors import ModelError
    from .fast_backend import FastBackend, verify_margin

    margin = verify_margin() if c.gated else None
    if isinstance(share, FastBackend):
        try:
            return FastBackend(
                spec, threads=threads, quantize=c.quantize, verify=c.verify, verify_margin=margin, share=share
            )
        except ModelError as e:
            import logging

            logging.getLogger("rosgpt_local").info("%s: loading %s's own copy", e, spec.name)
    return FastBackend(spec, threads=threads, quantize=c.quantize, verify=c.verify, verify_margin=margin)
