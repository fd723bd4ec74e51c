"""The fast engine's drafting policy: what to feed the model beside the token it must compute.

At each choice the grammar leaves the model, a guess is proposed: inside a value, the command's
own text after the part of it the reply has just copied ("2 meters", "kitchen"); elsewhere the
model's last choice at that grammar state (``GrammarWalk.last_choice``). A chain of guesses and the
forced tokens between them is checked in one pass and kept up to the first token the model
would not have chosen there, so drafting never changes an answer, only the number of passes.

Why a chain stops where it does: a pass costs about as much as ~14 more tokens fed in it
(``PASS_TOKENS``, SmolLM2-135M on 2 cores), so a guess is worth feeding while the odds that
every guess up to it is right (each kind of draft keeps its record in the ``GrammarWalk``) pay for the
tokens a wrong one would waste (``pays``).

    >>> pays(0.5, 10, PASS_TOKENS), pays(0.1, 10, PASS_TOKENS)   # an even bet pays for 10 tokens
    (True, False)
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["DraftPolicy", "DRAFT", "PASS_TOKENS", "command_text", "pays"]

DRAFT = 8  # draft guesses per forward pass, at most
# One int8 pass costs ~19 ms + ~1.4 ms per token fed (SmolLM2-135M, 2 cores): a pass saved is
# worth ~14 tokens fed for nothing (``pays``).
PASS_TOKENS = 14
COPY_TAIL = 8  # reply tokens whose text is looked up in the command
COPY_MATCH = 24  # characters of it, at most
COPY_SPAN = 40  # characters of the command copied as one draft

# one drafted token: (token, grammar state before it, forced by the grammar, copied from the command)
Link = tuple[int, int, bool, bool]


@dataclass
class DraftPolicy:
    """Which guesses a pass carries. ``draft=False`` feeds forced tokens only; ``copy=False``
    drafts from the model's earlier choices only (tests/test_fast_engine.py holds each against
    the loop)."""

    tokenizer: object
    eos_ids: frozenset[int]
    draft: bool = True
    copy: bool = True
    draft_max: int = DRAFT
    pass_tokens: float = PASS_TOKENS

    def tail(self, walk, written: list[int]) -> str:
        """The reply's last COPY_TAIL tokens as text (lower case): what a copy draft looks up."""
        return "".join(walk.text(t) for t in written[-COPY_TAIL:]).lower()

    def chain(self, walk, state: int, room: int, tail: str, source: str) -> list[Link]:
        """What probably follows ``state``, up to ``room`` tokens and ``draft_max`` guesses.
        Forced tokens are certain; at a choice the guess is the next token of text copied from
        the command (``source``) where the reply's ``tail`` is found in it, else the model's
        last choice at that state. A guess and the forced tokens after it are fed only while
        they pay (``pays``)."""
        chain: list[Link] = []
        guesses, odds, seg = 0, 1.0, -1  # seg: where the last guess's segment starts
        copy: list[int] = []
        while len(chain) < room:
            info = walk.info(state)
            if info.jump:
                for t in info.jump[: room - len(chain)]:
                    chain.append((t, state, True, False))
                    state = walk.next_state(state, t)
                copy = []
                continue
            if info.only_eos:
                break
            if len(info.allowed) == 1:
                tok = int(info.allowed[0])
                if tok in self.eos_ids:
                    break
                chain.append((tok, state, True, False))
                state = walk.next_state(state, tok)
                continue
            if seg >= 0 and not pays(odds, len(chain) - seg, self.pass_tokens):
                return chain[:seg]
            if guesses >= self.draft_max or not self.draft:
                break
            text = tail + "".join(walk.text(t) for t, *_ in chain)
            guess, p, copied = self.guess(walk, state, text, source, copy)
            if guess is None or guess in self.eos_ids:
                break
            seg, odds, guesses = len(chain), odds * p, guesses + 1
            chain.append((guess, state, False, copied))
            state = walk.next_state(state, guess)
        if seg >= 0 and not pays(odds, len(chain) - seg, self.pass_tokens):
            return chain[:seg]
        return chain

    def guess(self, walk, state: int, text: str, source: str, copy: list[int]):
        """(token, probability it is right, copied) for a choice at ``state``, or (None, 0, False).
        ``copy`` holds the rest of the copied text's tokens, consumed as they are guessed."""
        if self.copy and not copy:
            copy[:] = self.copy_tokens(text, source)
        if copy:
            tok = copy.pop(0)
            if walk.allows(state, tok):
                return tok, walk.odds("copy"), True
            copy.clear()
        tok = walk.last_choice.get(state)
        return (tok, walk.odds(state), False) if tok is not None else (None, 0.0, False)

    def copy_tokens(self, tail: str, source: str) -> list[int]:
        """Tokens of the command's text after the longest end of the reply (``tail``, at most
        COPY_MATCH characters) found in it: the values a reply copies ("2 meters", "kitchen")."""
        for n in range(min(COPY_MATCH, len(tail)), 0, -1):
            at = source.find(tail[-n:])
            if at >= 0:
                rest = source[at + n : at + n + COPY_SPAN]
                return self.tokenizer(rest, add_special_tokens=False)["input_ids"] if rest else []  # type: ignore[operator]
        return []


def pays(odds: float, tokens: int, pass_tokens: float) -> bool:
    """Whether feeding ``tokens`` more (a guess and the forced text after it) is worth it when
    all guesses up to it are right with probability ``odds``: a right guess saves a pass, which
    costs about ``pass_tokens`` (PASS_TOKENS) fed tokens; a wrong one wastes the tokens."""
    return odds * pass_tokens >= (1.0 - odds) * tokens


def command_text(walk, suffix: list[int]) -> str:
    """The command's text as the model saw it (the prompt's suffix), in lower case."""
    return "".join(walk.text(t) for t in suffix).lower()
