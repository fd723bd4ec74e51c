"""What every backend's ``generate`` returns."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Generation"]


@dataclass
class Generation:
    text: str
    token_ids: list[int]
    prompt_tokens: int
    finished: bool          # stopped on EOS / end of grammar (not on max_new_tokens)
