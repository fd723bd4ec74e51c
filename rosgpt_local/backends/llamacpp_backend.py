"""llama.cpp (llama-cpp-python) on the same GGUF file: the peer a user would pick instead of us.

The comparison in benchmarks/ is only fair if everything but the engine is the same, so this
backend renders the *same* chat prompt (the GGUF's own chat template, the same messages), and its
constraint is the GBNF grammar that llama.cpp's own converter builds from the *same* decode JSON
schema. Greedy decoding, like the transformers backend. llama.cpp keeps the evaluated prompt in
its KV cache and reuses the longest common prefix, so the few-shot prefix is not re-evaluated.

Optional extra: ``pip install llama-cpp-python`` (see DEVELOPERS.md for the build flags that work
on these CPUs).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import os
import time

from ..errors import ModelError, ModelNotFoundError
from ..extras import require
from ..registry import ModelSpec
from .generation import Generation

__all__ = ["LlamaCppBackend"]


class LlamaCppBackend:
    """One llama.cpp context. Not thread-safe: serialise calls."""

    def __init__(self, spec: ModelSpec, threads: int | None = None, n_ctx: int = 4096):
        # the llamacpp extra; its build flags for this CPU are in DEVELOPERS.md
        Llama = require("llama_cpp", "the llama.cpp backend").Llama
        if not spec.gguf_file:
            raise ModelNotFoundError(
                f"the llama.cpp backend needs a GGUF file; model {spec.name!r} is a {spec.origin} model at {spec.path}"
            )
        if spec.adapter:
            raise ModelNotFoundError(
                f"model {spec.name!r} is a base GGUF plus a LoRA adapter, which this "
                "backend does not apply; use the transformers backend, or the base model "
                "(--model smollm2-135m-instruct)"
            )
        self.spec = spec
        t0 = time.perf_counter()
        n = threads or os.cpu_count() or 1
        try:
            self.llm = Llama(
                model_path=os.path.join(spec.path, spec.gguf_file),
                n_ctx=n_ctx,
                n_threads=n,
                n_threads_batch=n,
                verbose=False,
                seed=0,
            )
        except (ValueError, RuntimeError) as e:
            raise ModelNotFoundError(f"llama.cpp cannot load {spec.gguf_file!r} from {spec.path}: {e}") from e
        self.load_seconds = time.perf_counter() - t0
        self.chat_template = self.llm.metadata.get("tokenizer.chat_template")
        self.eos_ids = {self.llm.token_eos(), *self._ids("<|im_end|>")}

    def _ids(self, text: str) -> list[int]:
        return self.llm.tokenize(text.encode("utf-8"), add_bos=False, special=True)

    def split_prompt(self, messages: list[dict]) -> tuple[list[int], list[int]]:
        """Same split as the transformers backend: the prefix ends where the last user text starts."""
        sentinel = "\u2063SENTINEL\u2063"
        msgs = messages[:-1] + [{"role": "user", "content": sentinel}]
        if self.chat_template:
            from jinja2 import Template

            rendered = Template(self.chat_template).render(
                messages=msgs, add_generation_prompt=True, bos_token="", eos_token=""
            )
        else:
            rendered = "".join(f"{m['role'].capitalize()}: {m['content']}\n" for m in msgs) + "Assistant: "
        head, tail = rendered.split(sentinel)
        return self._ids(head), self._ids(messages[-1]["content"] + tail)

    def compile_constraint(self, schema_json: str):
        """llama.cpp's own JSON-schema -> GBNF conversion of the decode schema."""
        from llama_cpp import LlamaGrammar

        return LlamaGrammar.from_json_schema(schema_json, verbose=False)

    def generate(
        self, prefix: list[int], suffix: list[int], grammar=None, max_new_tokens: int | None = None
    ) -> Generation:
        max_new = max_new_tokens or (4096 if grammar is not None else self.spec.max_new_tokens)
        out: list[int] = []
        finished = False
        try:
            for tok in self.llm.generate(
                prefix + suffix, temp=0.0, top_k=1, top_p=1.0, min_p=0.0, repeat_penalty=1.0, grammar=grammar
            ):
                if tok in self.eos_ids:
                    finished = True
                    break
                out.append(tok)
                if len(out) >= max_new:
                    break
        except (RuntimeError, ValueError) as e:
            raise ModelError(f"llama.cpp failed while generating with {self.spec.name!r}: {e}") from e
        text = self.llm.detokenize(out).decode("utf-8", errors="replace")
        return Generation(text, out, len(prefix) + len(suffix), finished)


if TYPE_CHECKING:  # mypy holds it to the engine contract (backends/base.py)
    from .base import Backend

    _contract: type[Backend] = LlamaCppBackend
