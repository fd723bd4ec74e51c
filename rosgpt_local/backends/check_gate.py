"""The fast engine's check gate: does the fp32 model check the int8 copy's reply, or does it stand?

The int8 copy's logits are off by about a logit (mean) from the fp32 model's, so a choice won by
a wide margin is the same choice in both. A reply stands unchecked only where every choice in
it, the choice to end included, was won by ``margin`` logits or more; a reply the token budget
cut off is always checked, and with no margin ("fast-exact") every reply is. The margin is one
per activation width of the int8 copy (``fast_backend.VERIFY_MARGINS``), measured by
``benchmarks/quantisation.py``: measured, not proven.

The check covers the whole reply, not just up to its last close choice: where an int8 reply
parts from the fp32 one, the int8 copy's own margin at that choice was up to 4.9 logits, though
every such reply also had a close choice somewhere; the reply, not the choice, is what the
margin vouches for.

    >>> gate = CheckGate(3.0)
    >>> gate.decide(True, [(0, True, None), (5, False, 4.2)], None, None)
    Verdict(check=False, why='every choice won by 3.0 or more', smallest=4.2)
    >>> gate.decide(True, [(0, False, 1.5)], 9, 6.0).why
    'a choice won by 1.5'
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["CheckGate", "Verdict"]

# per token of an int8 reply: (grammar state before it, forced, margin over the runner-up or None)
Trace = list[tuple[int, bool, float | None]]


@dataclass(frozen=True)
class Verdict:
    """The gate's answer for one int8 reply."""

    check: bool
    """Whether the fp32 model checks the reply."""
    why: str
    """The reason, for a person (logs, benchmarks)."""
    smallest: float | None
    """The smallest margin of the reply's choices and its choice to end (None: no choice)."""


@dataclass
class CheckGate:
    """``margin``: logits a choice must be won by for the reply to stand (None: check all)."""

    margin: float | None

    def decide(self, finished: bool, trace: Trace, eos_state: int | None, eos_margin: float | None) -> Verdict:
        """The verdict on a reply: ``trace`` per token as ``_decode`` wrote it, ``eos_state``
        the state where the model chose to end (None where the grammar or the budget ended
        it) and ``eos_margin`` the margin of that choice."""
        margins = [m for _, forced, m in trace if not forced and m is not None]
        if eos_state is not None and eos_margin is not None:
            margins.append(eos_margin)
        smallest = min(margins) if margins else None
        vm = self.margin
        if vm is None:
            return Verdict(True, "every reply is checked", smallest)
        if not finished:
            return Verdict(True, "the token budget cut it off", smallest)
        if eos_state is not None and (eos_margin is None or eos_margin < vm):
            return Verdict(True, f"the choice to end won by {eos_margin}", smallest)
        close = [m for _, forced, m in trace if not forced and (m is None or m < vm)]
        if close:
            return Verdict(True, f"a choice won by {close[0]}", smallest)
        return Verdict(False, f"every choice won by {vm} or more", smallest)
