"""What every backend's ``generate`` returns."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Generation"]


@dataclass
class Generation:
    text: str
    token_ids: list[int]
    prompt_tokens: int
    finished: bool  # stopped on EOS / end of grammar (not on max_new_tokens)
    counted: int | None = None  # the reply's token count where the ids are not known (a remote server)

    @property
    def reply_tokens(self) -> int:
        return len(self.token_ids) if self.counted is None else self.counted
