"""A ready copy of a plain Llama model, loaded without transformers: the fast engine's cold start.

Measured on the 2-core AMD EPYC, a fast-engine process took 8.5 s from start to its first
translation, 6.2 s of it loading: importing torch (1.4 s), transformers (0.8 s, and ~2 s more as
its model and tokenizer classes import torch.distributed and torch._dynamo), then building its
tokenizer (~1 s beyond those imports) and model objects. Yet the weights are a safetensors file,
which maps into memory in ~10 ms, and the tokenizer a tokenizer.json that ``tokenizers`` reads in
0.16 s. The fast engine needs neither transformers' modules (``LeanLlama`` runs the decoder) nor
more of a tokenizer than ``LeanTokenizer`` gives: encode, decode, the vocabulary and the chat
template (rendered by jinja2 in the sandbox transformers uses, with the same settings). Loaded
this way, the same process takes 3.2 s, 1.7 s of it loading, and peaks at 707 MB, not 869
(benchmarks/engine_latency.py).

``load(directory)`` reads a model directory as transformers saves one (the dequantised or
adapter-merged copy in the disk cache, or a local model): config.json, model.safetensors,
tokenizer.json, tokenizer_config.json and the chat template. It returns None, and the engine
loads through transformers as before, whenever anything is outside what it can reproduce: another
architecture (``LeanLlama.supports``), weights not fp32 or split in shards, a tokenizer setting
that changes decoding (``clean_up_tokenization_spaces``), a template that needs transformers'
extensions. transformers is imported later only if something asks for it: ``LeanTokenizer.hf``
(building a grammar index that is not cached yet) or ``FastBackend.model``.

    >>> tok, lean = load(cache_dir)                                   # doctest: +SKIP
    >>> tok("go to the kitchen", add_special_tokens=False)["input_ids"]  # doctest: +SKIP
    [2074, 288, 260, 6350]
"""

from __future__ import annotations

import json
import types
from pathlib import Path

import torch

from .lean_llama import LeanLlama, Weights

__all__ = ["LeanTokenizer", "load"]

FILES = ("config.json", "model.safetensors", "tokenizer.json", "tokenizer_config.json")
SPECIAL = ("bos_token", "eos_token", "unk_token", "pad_token")


class LeanTokenizer:
    """The part of a transformers fast tokenizer that the engines use, over ``tokenizers``.

    Raises ValueError for a directory whose tokenizer it would not reproduce exactly."""

    def __init__(self, directory: str | Path):
        import jinja2
        import jinja2.ext
        import jinja2.sandbox
        from tokenizers import Tokenizer

        self.directory = Path(directory)
        self.backend_tokenizer = Tokenizer.from_file(str(self.directory / "tokenizer.json"))
        cfg = json.loads((self.directory / "tokenizer_config.json").read_text(encoding="utf-8"))
        if cfg.get("clean_up_tokenization_spaces"):
            raise ValueError("clean_up_tokenization_spaces changes decoding")
        self.special_tokens_map = {k: _content(cfg[k]) for k in SPECIAL if cfg.get(k)}
        for k, v in self.special_tokens_map.items():
            setattr(self, k, v)
        eos = self.special_tokens_map.get("eos_token")
        self.eos_token_id = self.backend_tokenizer.token_to_id(eos) if eos else None
        extra = cfg.get("extra_special_tokens") or cfg.get("additional_special_tokens") or []
        named = list(self.special_tokens_map.values()) + [_content(t) for t in extra]
        self.all_special_ids = [i for i in map(self.backend_tokenizer.token_to_id, named) if i is not None]
        template = self.directory / "chat_template.jinja"
        self.chat_template = template.read_text(encoding="utf-8") if template.exists() else cfg.get("chat_template")
        self._template = None
        if self.chat_template is not None:
            if not isinstance(self.chat_template, str):
                raise ValueError("a tokenizer with several named chat templates")
            # transformers' environment (chat_template_utils), less its {% generation %} tag
            env = jinja2.sandbox.ImmutableSandboxedEnvironment(
                trim_blocks=True, lstrip_blocks=True, extensions=[jinja2.ext.loopcontrols]
            )
            env.globals["raise_exception"] = _raise
            try:
                self._template = env.from_string(self.chat_template)
            except jinja2.TemplateError as e:
                raise ValueError(f"chat template needs transformers: {e}") from e
        self._hf = None

    def __call__(self, text: str, add_special_tokens: bool = True) -> dict[str, list[int]]:
        if not isinstance(text, str):
            raise TypeError(f"text must be a string, got {type(text).__name__}")
        return {"input_ids": self.backend_tokenizer.encode(text, add_special_tokens=add_special_tokens).ids}

    def __len__(self) -> int:
        return self.backend_tokenizer.get_vocab_size(with_added_tokens=True)

    def decode(self, ids, skip_special_tokens: bool = False, clean_up_tokenization_spaces: bool = False) -> str:
        return self.backend_tokenizer.decode(list(ids), skip_special_tokens=skip_special_tokens)

    def batch_decode(self, seqs, skip_special_tokens: bool = False, clean_up_tokenization_spaces: bool = False):
        return self.backend_tokenizer.decode_batch([list(s) for s in seqs], skip_special_tokens=skip_special_tokens)

    def convert_ids_to_tokens(self, ids):
        if isinstance(ids, int):
            return self.backend_tokenizer.id_to_token(ids)
        return [self.backend_tokenizer.id_to_token(i) for i in ids]

    def convert_tokens_to_ids(self, token: str):
        got = self.backend_tokenizer.token_to_id(token)
        unk = self.special_tokens_map.get("unk_token")
        return got if got is not None else (self.backend_tokenizer.token_to_id(unk) if unk else None)

    def get_vocab(self) -> dict[str, int]:
        return self.backend_tokenizer.get_vocab(with_added_tokens=True)

    def apply_chat_template(self, messages, tokenize: bool = False, add_generation_prompt: bool = False) -> str:
        if tokenize:
            raise ValueError("LeanTokenizer renders the template only (tokenize=False)")
        if self._template is None:
            raise ValueError("this tokenizer has no chat template")
        plain = [dict(m) for m in messages]
        return self._template.render(
            messages=plain, add_generation_prompt=add_generation_prompt, **self.special_tokens_map
        )

    @property
    def hf(self):
        """transformers' tokenizer for the same directory, loaded on first use (~2 s)."""
        if self._hf is None:
            from transformers import AutoTokenizer

            self._hf = AutoTokenizer.from_pretrained(self.directory)
        return self._hf


def _content(v) -> str:
    return v["content"] if isinstance(v, dict) else str(v)


def _raise(message):
    import jinja2

    raise jinja2.TemplateError(message)


def load(directory: str | Path) -> tuple[LeanTokenizer, LeanLlama] | None:
    """(tokenizer, fp32 ``LeanLlama``) from a saved model directory, or None when it is not one
    this module reproduces exactly (see the module docstring): the caller loads it otherwise."""
    d = Path(directory)
    if not all((d / f).is_file() for f in FILES):
        return None
    try:
        config = types.SimpleNamespace(**json.loads((d / "config.json").read_text(encoding="utf-8")))
        if not hasattr(config, "num_hidden_layers") or not LeanLlama.supports(Weights(config, {})):
            return None
        from safetensors import SafetensorError
        from safetensors.torch import load_file

        try:
            tensors = load_file(str(d / "model.safetensors"))
        except SafetensorError:  # damaged: transformers' load reports it
            return None
        if any(t.dtype != torch.float32 for t in tensors.values()):
            return None
        tok = LeanTokenizer(d)
        return tok, LeanLlama(Weights(config, tensors))
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None
