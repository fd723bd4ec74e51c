"""Per-state facts about a compiled grammar, computed once per state and shared by every command.

The old loop asked the outlines-core Index for a Python list of allowed tokens at every step and
built a fresh index tensor from it. A grammar state, though, means the same thing every time it is
reached, and a command visits the same few hundred states as the last one ("[{", "action", "\\",\\"",
key names, closing brackets). So a ``GrammarWalk`` keeps, per state it has seen:

- ``allowed``: the allowed token ids as a sorted LongTensor (argmax over them equals argmax over
  the masked full vocabulary, ties included: the first of equal logits wins in both);
- ``final`` / ``only_eos``: whether the grammar may end here, and whether it must;
- ``jump`` / ``after``: the *forced* text from here, as tokens to append without asking the model,
  and the state after them;
- ``last_choice`` (per GrammarWalk): the model's last choice at each state, the fast engine's draft.

Forced text is found character by character: a state forces character c when every allowed token
starts with c (then every completion does: any completion's first character is itself an allowed
single-character token) and the grammar may not end there. The forced string is then written as
the tokenizer writes it (the way the model saw answers in training), but only the tokens that the
tokenizer writes whatever follows: BPE may merge the last characters with the free text after them
(``":"`` before a value, ``":`` + ``null``), and forcing that split would put the model off its data,
so such a token stays with the model.

    >>> walk = GrammarWalk(index, tokenizer, vocab_size, eos_ids)               # doctest: +SKIP
    >>> s = walk.next_state(walk.info(walk.initial).after, tok("["))     # after "[" the model chose
    >>> tokenizer.convert_ids_to_tokens(walk.info(s).jump)               # doctest: +SKIP
    ['{"', 'action', '":"']                                              # forced, stable: jumped
"""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass
from pathlib import Path

import torch

from .. import cache as disk_cache

__all__ = ["GrammarWalk", "StateInfo", "token_texts", "cached_token_texts"]


def token_texts(tokenizer, vocab_size: int) -> list[str]:
    """Each token id's text, as ``tokenizer.decode([id])`` gives it. A byte-level BPE vocabulary
    (SmolLM2's, GPT-2's) is mapped through its byte alphabet in ~20 ms; decoding 49k ids one by
    one takes ~0.5 s of every cold start. Other tokenizers, and ids outside the alphabet, decode."""
    ids = list(range(vocab_size))
    decoder = getattr(getattr(tokenizer, "backend_tokenizer", None), "decoder", None)
    if not repr(decoder).startswith("ByteLevel("):
        return tokenizer.batch_decode([[i] for i in ids], skip_special_tokens=False, clean_up_tokenization_spaces=False)
    byte_of = {c: b for b, c in _bytes_to_unicode().items()}
    special = set(getattr(tokenizer, "all_special_ids", ()))
    out = []
    for i, tok in enumerate(tokenizer.convert_ids_to_tokens(ids)):
        if tok is None or i in special or any(c not in byte_of for c in tok):
            out.append(tokenizer.decode([i], skip_special_tokens=False, clean_up_tokenization_spaces=False))
        else:
            out.append(bytes(byte_of[c] for c in tok).decode("utf-8", errors="replace"))
    return out


def cached_token_texts(tokenizer, vocab_size: int, source: Path | None) -> list[str]:
    """``token_texts``, kept in the disk cache under the identity of the tokenizer file
    ``source`` (its path, size and mtime: the fast engine passes its model copy's, a sealed cache
    entry). Mapping 49k tokens costs ~0.1 s of every cold start; reading them back ~20 ms. No
    ``source`` (a tokenizer not read from a file), cache off or a damaged entry: computed."""
    path = _texts_entry(source, vocab_size)
    got = None if path is None else _read_texts(path, vocab_size)
    if got is not None:
        return got
    texts = token_texts(tokenizer, vocab_size)
    if path is not None:
        disk_cache.write_atomically(path, json.dumps(texts, ensure_ascii=False).encode("utf-8"))
    return texts


def _texts_entry(source: Path | None, vocab_size: int) -> Path | None:
    """Where ``cached_token_texts`` keeps the texts of the tokenizer file ``source`` (None: no file, cache off)."""
    d = None if source is None else disk_cache.cache_dir("index")
    if d is None or source is None:
        return None
    try:
        st = source.stat()
    except OSError:
        return None
    k = disk_cache.key("token_texts", 1, source.resolve(), st.st_size, st.st_mtime_ns, vocab_size)
    return d / f"texts-{k}.json"


def _read_texts(path: Path, vocab_size: int) -> list[str] | None:
    """The texts ``path`` holds, or None: absent, damaged (``read_checked`` removes it), or not
    ``vocab_size`` strings."""
    data = disk_cache.read_checked(path)
    try:
        got = None if data is None else json.loads(data)
    except ValueError:
        return None
    ok = isinstance(got, list) and len(got) == vocab_size and all(isinstance(t, str) for t in got)
    return got if ok else None


def _bytes_to_unicode() -> dict[int, str]:
    """GPT-2's byte-level BPE alphabet: each byte as the printable character its vocabulary
    writes it with (transformers' ``bytes_to_unicode``; importing that module costs ~1 s)."""
    printable = [*range(ord("!"), ord("~") + 1), *range(ord("\xa1"), ord("\xac") + 1), *range(ord("\xae"), 256)]
    out, extra = {}, 0
    for b in range(256):
        if b in printable:
            out[b] = chr(b)
        else:
            out[b] = chr(256 + extra)
            extra += 1
    return out


@dataclass(frozen=True)
class StateInfo:
    allowed: torch.Tensor  # sorted allowed token ids (EOS included where the grammar may end)
    final: bool  # the grammar may end here
    only_eos: bool  # ... and nothing else is allowed
    jump: tuple[int, ...]  # tokens to append without the model
    after: int  # the state after ``jump``


class GrammarWalk:
    """The Index plus its per-state cache. Thread-safe: a lock guards the cache's writes."""

    def __init__(
        self, index, tokenizer, vocab_size: int, eos_ids: set[int], jump: bool = True, texts: list[str] | None = None
    ):
        self.index = index
        self.tokenizer = tokenizer
        self.vocab_size = vocab_size
        self.eos_ids = frozenset(eos_ids)
        self.use_jump = jump
        self.initial = index.get_initial_state()
        self._info: dict[int, StateInfo] = {}
        self._lock = threading.Lock()
        # Every token's text, decoded once (or given: ``cached_token_texts``): the first character
        # decides forcing, and a token that is exactly one character is how the walk steps one
        # character at a time.
        texts = token_texts(tokenizer, vocab_size) if texts is None else texts
        self._texts = texts
        self._first = [t[:1] for t in texts]
        self._char_token: dict[str, int] = {}
        for i, t in enumerate(texts):
            if len(t) == 1 and t not in self._char_token:
                self._char_token[t] = i
        # The model's last greedy choice at each state: the draft that the fast engine verifies,
        # and how often each kind of draft was right (per state, and "copy" for copied text).
        self.last_choice: dict[int, int] = {}
        self._record: dict[object, list[int]] = {}

    def info(self, state: int) -> StateInfo:
        got = self._info.get(state)
        if got is None:
            got = self._build(state)
            with self._lock:
                self._info[state] = got
        return got

    def next_state(self, state: int, token: int) -> int | None:
        return self.index.get_next_state(state, token)

    def allows(self, state: int, token: int) -> bool:
        return self.index.get_next_state(state, token) is not None

    def text(self, token: int) -> str:
        return self._texts[token] if 0 <= token < len(self._texts) else ""

    def record(self, key, right: bool) -> None:
        """Count a draft at ``key`` (a state, or "copy") as right or wrong."""
        tried_right = self._record.setdefault(key, [0, 0])
        tried_right[0] += 1
        tried_right[1] += right

    def odds(self, key) -> float:
        """The chance a draft at ``key`` is right: its record so far, with one right and one
        wrong added (Laplace), so that an untried draft counts as an even bet."""
        tried, right = self._record.get(key, (0, 0))
        return (right + 1) / (tried + 2)

    # -- building one state's facts ------------------------------------------------------------
    def _allowed(self, state: int) -> tuple[list[int], bool]:
        allowed = sorted(a for a in self.index.get_allowed_tokens(state) if a < self.vocab_size)
        return allowed, self.index.is_final_state(state)

    def _forced_char(self, state: int) -> str | None:
        allowed, final = self._allowed(state)
        if final or not allowed:  # EOS is allowed exactly where the grammar may end
            return None
        firsts = {self._first[a] for a in allowed}
        if len(firsts) != 1:
            return None
        (c,) = firsts
        return c if c and c != "\ufffd" and c in self._char_token else None

    def _build(self, state: int) -> StateInfo:
        allowed, final = self._allowed(state)
        only_eos = final and set(allowed) <= self.eos_ids
        jump: tuple[int, ...] = ()
        after = state
        if self.use_jump:
            jump, after = self._jump_from(state)
        return StateInfo(torch.tensor(allowed, dtype=torch.long), final, only_eos, jump, after)

    def _jump_from(self, state: int) -> tuple[tuple[int, ...], int]:
        text, s = "", state
        while (c := self._forced_char(s)) is not None:
            nxt = self.index.get_next_state(s, self._char_token[c])
            if nxt is None:
                break
            text, s = text + c, nxt
        if not text:
            return (), state
        stable = self._stable_tokens(text, s_end=s)
        s, taken = state, []
        for t in stable:
            nxt = self.index.get_next_state(s, t)
            if nxt is None:  # the tokenizer's split must walk the grammar; stop where it would not
                break
            taken.append(t)
            s = nxt
        return tuple(taken), s

    def _stable_tokens(self, text: str, s_end: int) -> list[int]:
        """The tokens of ``text`` that the tokenizer writes whatever follows it: the common prefix
        of its splits of ``text + c`` for every character ``c`` the grammar allows next (and of
        ``text`` alone where the grammar may end), cut to tokens that lie inside ``text``."""
        allowed, final = self._allowed(s_end)
        nexts = {self._first[a] for a in allowed if a not in self.eos_ids}
        variants = [text + c for c in sorted(nexts)] + ([text] if final else [])
        enc = lambda v: self.tokenizer(v, add_special_tokens=False)["input_ids"]  # noqa: E731
        splits = [enc(v) for v in variants]
        out, used = [], 0
        for column in zip(*splits, strict=False):  # the common prefix: up to the shortest
            t = column[0]
            if any(x != t for x in column) or used + len(self._texts[t]) > len(text):
                break
            out.append(t)
            used += len(self._texts[t])
        return out
