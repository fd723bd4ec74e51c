"""The engine contract, as code: what the Translator asks of every backend (``Backend``) and what
an engine may offer besides (``Primes``, ``Calibrates``). mypy holds each backend to it
(``load_backend`` returns a ``Backend``, and each engine module says it is one), and the Translator
asks ``isinstance(backend, Primes)`` rather than looking for a method by name.

The two prompt parts are each backend's own type: token ids for a local engine, chat messages for
a remote one (``openai_backend``); whatever ``split_prompt`` returns, ``generate`` takes
(positionally: each backend names its third argument after what its constraint is). The
constraint too is the backend's own: an outlines-core Index (loop), a grammar ``GrammarWalk`` (fast), a
GBNF grammar (llama.cpp) or the JSON schema itself (remote), built once by ``compile_constraint``
and then passed to every ``generate``.

    >>> from rosgpt_local.backends import load_backend                 # doctest: +SKIP
    >>> b = load_backend(resolve_model(None))                          # doctest: +SKIP
    >>> prefix, suffix = b.split_prompt(messages)                      # doctest: +SKIP
    >>> b.generate(prefix, suffix, b.compile_constraint(schema)).text  # doctest: +SKIP
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from .generation import Generation

__all__ = ["Backend", "Calibrates", "Primes"]


class Backend(Protocol):
    """A loaded model that turns a prompt into a reply, constrained or free."""

    spec: Any  # the resolved model (registry.ModelSpec, or the remote one): ``name``, ``translator``

    def split_prompt(self, messages: list[dict], /) -> tuple[Any, Any]:
        """(the prefix every command shares, this command's part) of the chat ``messages``, so
        that the prefix is computed once and reused."""
        ...

    def compile_constraint(self, schema_json: str, /) -> Any:
        """The decode schema in this backend's own form (built once per schema, then reused)."""
        ...

    def generate(self, prefix: Any, suffix: Any, constraint: Any = None, /) -> Generation:
        """Greedy decoding after ``prefix + suffix``: held to ``constraint`` (None: free)."""
        ...


@runtime_checkable
class Primes(Protocol):
    """An engine that drafts: its draft table seeded with well-formed replies (the ontology's
    examples), so that a process's first command has drafts too (fast_backend)."""

    def prime(self, constraint: Any, replies: list[str], /) -> int: ...


@runtime_checkable
class Calibrates(Protocol):
    """An engine with a quantised copy fitted on runs of the ontology's examples (fast_backend's
    smoothed int8 drafter); ``tokenizer`` encodes the examples' replies for those runs."""

    tokenizer: Any

    def calibrate(self, runs: list[tuple[list[int], list[int]]], /) -> None: ...
