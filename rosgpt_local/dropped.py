"""Which parts of a text became no step, and why: a cheap second pass after the model.

The grammar makes the model unable to invent an action, so the part of "go to the bedroom and
vacuum under the bed" that the robot cannot do simply leaves no step. A person should still hear
that it was not done. This pass splits the text into clauses (``clauses.split_clauses``), gives
each decoded step the clause that says it (its place, its quantities, its action's words) and
reports the clauses that no step took, with a reason:

    >>> from rosgpt_local import load_ontology
    >>> onto = load_ontology()
    >>> dropped_parts(onto, "Go to the bedroom and vacuum under the bed",
    ...               [{"action": "go_to_goal", "place": "bedroom"}])
    [Dropped(text='vacuum under the bed', reason='no such action')]

Why code and not the model: it costs well under a millisecond, the grammar and the decode format
stay as they are, and a span tag in the decode format would cost output tokens on every command.
Every word it knows comes from the ontology (its actions' phrasing, the world's places, the
sentence phrasing: fillers, politeness, repetition, corrections), so a new robot or language
brings its own. Words that ask for nothing ("please", "um", "three times", "do that again",
"thanks", "and stop") are never reported. Measured on the dev sets: benchmarks/dropped_parts.py.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass

from .clauses import is_grounded, split_clauses, text_quantities
from .ontology import Ontology
from .units import DIMENSIONS, NUMBER_WORDS, parse_quantity

__all__ = ["Dropped", "dropped_parts", "REASONS"]

REASONS = {
    "action": "no such action",
    "question": "a question, not a command",
    "corrected": "taken back by a correction",
    "left": "a place to leave, not a goal",
    "place": "no such place",
    "missed": "not recognised as a command",
}

# Words that carry no request on their own, in any robot's commands (English). The ontology's
# sentence phrasing adds its own (politeness, fillers, joiners, repetition, corrections).
_STOP = set(
    "a an the to of for by at in on into onto with and or then than so it its this that these those there here "
    "me my you your yourself i we us our let's lets please now just also too very really okay ok alright right "
    "away when can could would will should want need like be is are am was do does did go get make".split()
)
_WORD = re.compile(r"[a-z][a-z'-]*")


@dataclass(frozen=True)
class Dropped:
    """A part of the text that no step came from: the clause as written, and why."""

    text: str
    reason: str

    def to_dict(self) -> dict:
        return asdict(self)


def dropped_parts(onto: Ontology, text: str, steps: list[dict]) -> list[Dropped]:
    """The clauses of ``text`` that none of ``steps`` (decoded, in text order) came from."""
    vocab = _vocab(onto)
    clauses = split_clauses(text)
    if not clauses:
        return []
    words = [set(_WORD.findall(c.lower())) for c in clauses]
    stated = [text_quantities(c) for c in clauses]
    # A clause is a step's when it says something of it: "move forward, covering 2 meters, at
    # 0.5 m/s" is one step in three clauses. Only a clause that says nothing of any step is reported.
    said = [[_score(onto, vocab, st, *cwq) for cwq in zip(clauses, words, stated, strict=True)] for st in steps]
    out = []
    for i, clause in enumerate(clauses):
        if not (words[i] - vocab.ignorable):
            continue
        why = _why(onto, vocab, text, clauses, i)
        if why != "corrected" and any(row[i] >= 1 for row in said):
            continue
        if why == "corrected" and any(row[i] >= 1 and row[i] > max(row[i + 1 :], default=0) for row in said):
            continue  # "turn left 90 degrees, no wait, slowly": the step is still this clause's
        out.append(Dropped(clause, REASONS[why]))
    return out


# -- what each step's clause looks like ----------------------------------------------------------
def _score(onto: Ontology, vocab: _Vocab, step: dict, clause: str, words: set[str], stated) -> float:
    """How surely ``clause`` says ``step``: its place named (3), its quantities stated (2 each),
    its value words (1 each) and its action's words (1 each, half for a word that also starts
    something outside the ontology; at most 2 in all)."""
    action = onto.action(step["action"])
    low = f" {clause.lower()} "
    score = 0.0
    for p in action.params:
        v = step.get(p.key)
        if v is None:
            continue
        if p.type == "place":
            place = onto.world.resolve(str(v)).name
            if any(f" {w} " in low for w in vocab.place_words.get(place, ())):
                score += 3
        elif p.type == "quantity":
            score += 2 * _stated(str(v), p.dimension, stated)
        elif isinstance(v, str) and f" {v.lower()} " in low:
            score += 1
    full, half = vocab.actions[action.name]
    return score + min(2.0, len(words & full) + 0.5 * len(words & half))


def _stated(quantity: str, dimension: str, stated) -> bool:
    """``clauses.is_grounded`` to within 0.1 %: a wire value ("22.2222 m/s") is rounded."""
    if is_grounded(quantity, dimension, stated):
        return True
    try:
        v = parse_quantity(quantity, dimension)
    except ValueError:
        return False
    return any(d == dimension and abs(x - v) <= 1e-3 * max(1.0, abs(x)) for d, x in stated)


def _why(onto: Ontology, vocab: _Vocab, text: str, clauses: list[str], i: int) -> str:
    clause, low = clauses[i], clauses[i].lower()
    after = text[text.find(clause) + len(clause) :].lstrip(" ,;:.!-").lower()
    if any(after.startswith(c) for c in vocab.corrections):
        return "corrected"
    if any(low.startswith(p) for p in vocab.leave):
        return "left"
    if after.startswith("?") or low.endswith("?"):
        return "question"
    for prefix in vocab.go:
        if low.startswith(prefix) or f" {prefix}" in low:
            # a place this world has: the robot could have gone there, the model did not see it
            named = any(f" {w} " in f" {low} " for ws in vocab.place_words.values() for w in ws)
            return "missed" if named else "place"
    return "action"


# -- the words, from the ontology ----------------------------------------------------------------
@dataclass(frozen=True)
class _Vocab:
    actions: dict[str, tuple[frozenset[str], frozenset[str]]]  # per action: its words, and those counting half
    ignorable: frozenset[str]  # words that ask for nothing
    place_words: dict[str, tuple[str, ...]]  # per place: every word naming it
    corrections: tuple[str, ...]  # "no wait", "actually", ...
    leave: tuple[str, ...]  # "leave", "get out of", ...
    go: tuple[str, ...]  # "go to", "head to", ... : a place action's words before its place


def _vocab(onto: Ontology) -> _Vocab:
    cached = onto.__dict__.get("_dropped_vocab")
    if cached is None:
        cached = _build(onto)
        object.__setattr__(onto, "_dropped_vocab", cached)
    return cached


def _said(items) -> set[str]:
    """Every word of phrases and templates, slots ({place}) and brackets left out."""
    out: set[str] = set()
    for item in items:
        if isinstance(item, str):
            out |= set(_WORD.findall(re.sub(r"\{[^}]*\}", " ", item).lower()))
        elif isinstance(item, dict):
            out |= _said(item.values())
        elif isinstance(item, (list, tuple)):
            out |= _said(item)
    return out


def _phrases(items) -> tuple[str, ...]:
    """Phrases stripped and lowercased, longest first (so "no wait" is tried before "no")."""
    return tuple(sorted({s.strip(" ,.").lower() for s in items if s.strip(" ,.")}, key=len, reverse=True))


def _build(onto: Ontology) -> _Vocab:
    ph = onto.phrasing
    units = {u for d in DIMENSIONS.values() for u in d["units"]}
    ignorable = _STOP | units | set(NUMBER_WORDS) | {"times", "twice", "once", "thrice"}
    for key in (
        "prefix",
        "suffix",
        "fillers",
        "joiners",
        "first",
        "last",
        "arrived",
        "repeat",
        "again",
        "ending",
        "correction",
    ):
        ignorable |= _said(ph.get(key, []))
    ignorable -= {"stop"} if "stop" in _said(ph.get("outside", [])) else set()
    outside_firsts = {o.split()[0].lower() for o in ph.get("outside", []) if o.split()}
    actions = {}
    for a in onto.actions:
        verbs = _said(a.phrasing.get(k, []) for k in ("verbs", "value_verbs")) | set(a.name.split("_"))
        verbs |= _said(i.get("say", []) for i in a.phrasing.get("idioms", []))
        verbs |= {t.split()[0].lower() for t in a.phrasing.get("say", []) if t.split() and "{" not in t.split()[0]}
        words = verbs | _said(a.phrasing.get(k, []) for k in ("say", "nouns"))
        for p in a.params:
            words |= _said(p.value_words)
        words = words - _STOP - (units - verbs)  # "turn" is a verb and a unit
        # A word that also starts something outside the ontology ("take" me to / "take a photo")
        # counts half: alone it does not make a clause the action's.
        half = (words & outside_firsts) - set(a.name.split("_"))  # its own name ("fly") is never half
        actions[a.name] = (frozenset(words - half), frozenset(half))
    world = onto.world
    place_words: dict[str, list[str]] = {}
    for w in world.all_place_words():
        place_words.setdefault(world.resolve(w).name, []).append(w.lower())
    go = []
    for a in onto.actions:
        for p in a.place_params:
            go += [t.split("{")[0].strip().lower() for t in a.phrasing.get("say", []) if "{" + p.name + "}" in t]
    return _Vocab(
        actions,
        frozenset(ignorable),
        {k: tuple(v) for k, v in place_words.items()},
        _phrases(ph.get("correction", [])),
        _phrases(p.split("{")[0] for p in ph.get("leave", [])),
        _phrases(go),
    )
