"""Model backends, one file each; importing this package is cheap (each file imports its engine).

Every backend offers the same small interface, which is all the Translator uses:

- ``spec`` (the resolved ``ModelSpec``) and ``load_seconds``;
- ``split_prompt(messages) -> (prefix_ids, suffix_ids)``: the rendered chat prompt as token ids,
  split where the per-command text starts, so the constant few-shot prefix can be cached;
- ``compile_constraint(schema_json)``: the decode schema in the engine's own constraint form, built
  once and reused;
- ``generate(prefix_ids, suffix_ids, constraint_or_None) -> Generation``: greedy decoding.

``transformers_backend``: our own greedy loop over a transformers model, constrained by an
outlines-core Index (``outlines_constraint``). ``llamacpp_backend``: llama.cpp through
llama-cpp-python on the same GGUF file, constrained by the GBNF grammar llama.cpp converts from
the same JSON schema; an optional extra, used by the benchmarks as the peer a user would pick.
"""
