"""What the local engines share about the prompt: its split into token ids, the ids that end a
reply, and the key/value caches of its constant prefix.

The few-shot prompt is the same for every command, so its cache is computed once and reused
(only the user's text is new); a few prefixes are kept, so that interleaving two prompts (few-
shot and zero-shot, as the benchmarks do) does not recompute them.
"""

from __future__ import annotations

__all__ = ["PREFIX_CACHES", "PrefixCaches", "end_ids", "split_prompt"]

PREFIX_CACHES = 4  # prompt prefixes whose KV cache is kept (~18 MB each for SmolLM2-135M)
_SENTINEL = "\u2063SENTINEL\u2063"


def split_prompt(tokenizer, messages: list[dict]) -> tuple[list[int], list[int]]:
    """Token ids of (constant prefix, per-command suffix). The prefix ends right before the last
    user message's text, so consecutive commands share its cache."""
    msgs = messages[:-1] + [{"role": "user", "content": _SENTINEL}]
    if getattr(tokenizer, "chat_template", None):
        rendered = tokenizer.apply_chat_template(msgs, tokenize=False, add_generation_prompt=True)
    else:  # base models without a template: plain "User:/Assistant:" turns
        rendered = "".join(f"{m['role'].capitalize()}: {m['content']}\n" for m in msgs) + "Assistant: "
    head, tail = rendered.split(_SENTINEL)
    enc = lambda s: tokenizer(s, add_special_tokens=False)["input_ids"]  # noqa: E731
    return enc(head), enc(messages[-1]["content"] + tail)


def end_ids(tokenizer) -> set[int]:
    """The token ids that end a reply: the tokenizer's EOS and ChatML's ``<|im_end|>``."""
    got = (tokenizer.eos_token_id, tokenizer.convert_tokens_to_ids("<|im_end|>"))
    return {i for i in got if isinstance(i, int) and i >= 0}


class PrefixCaches:
    """The caches of the last ``keep`` prefixes, per body. ``get`` computes a missing one with
    ``prefill(prefix)`` (a ``Body``'s, or any function of the prefix) and marks it most recently used."""

    def __init__(self, keep: int = PREFIX_CACHES):
        self.keep = keep
        self._store: dict[tuple, object] = {}

    def get(self, prefix: list[int], prefill):
        key = tuple(prefix)
        cache = self._store.pop(key, None)
        if cache is None:
            cache = prefill(prefix)
        self._store[key] = cache  # most recently used last
        while len(self._store) > self.keep:
            self._store.pop(next(iter(self._store)))
        return cache

    def __getitem__(self, prefix: tuple):
        return self._store[prefix]

    def clear(self) -> None:
        self._store.clear()
