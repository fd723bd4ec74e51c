"""How people really talk, added to generated samples: repetition, self-correction, going back to
where the robot started, leaving a place, long sequences, parts another robot could do, and
speech-style text (what a recogniser writes: no capitals or punctuation, fillers, numbers as words,
misheard words, typos).

Each is a rewrite of a ``Sample`` that keeps it true: the text and its steps change together
("turn left, twice" gets the rotation twice, "go to the kitchen, no wait, the office" only the
office). The words come from the ontology's ``phrasing`` section (``repeat``, ``again``,
``correction``, ``return_home``, ``leave``, ``fillers``, ``misheard``; docs/ontology.md), the
start place from its world and the outside parts from the other packaged robots' phrasing, so a new
robot or language brings its own words and this code does not change. ``Phenomena`` draws from its
own random stream and its own ``Generator``: data made without it (``generate(...,
phenomena=0)``, every shipped recipe) is unchanged.

    >>> from rosgpt_local import load_ontology
    >>> from rosgpt_local.training.data import Sample
    >>> ph = Phenomena(load_ontology(), seed=1)
    >>> s = ph.repeat(n=3)
    >>> len(s.steps), len(set(map(str, s.steps)))           # one step, said once, done three times
    (3, 1)
"""

from __future__ import annotations

import dataclasses
import random
import re

from ..ontology import Ontology
from .data import ONES, Generator, Sample, int_words

__all__ = ["KINDS", "MIX", "MIXES", "Phenomena"]

# Rewrites and how often each is drawn; one that does not apply to a sample (no place action, too
# many steps) is skipped. Speech style is drawn on its own, after any of them. A mix, once a shipped
# model was trained on it, stays as it is (the registry regenerates every model's data from its
# recipe, ``phenomena_mix`` naming the mix); a change is a new mix.
#
# Mix 2 adds ``pair``, the contrast to ``correct``: the same two clauses of one action joined as a
# plain sequence, both kept. Without it (measured, a 40 % phenomena run of mix 1) the model learnt
# "two clauses of one action -> the second" and dropped the first of "go to the kitchen, then go to
# the office".
#
# Mix 3 draws repetition more often (5 of 17 instead of 3 of 15): a warm start of 2000 samples at
# 30 % of mix 2 saw about a hundred repetitions and got 1 of 8 of the phenomena set's right, the
# 40 % run of mix 1 (500 of them) 7 of 8.
MIXES = {
    1: {"repeat": 3, "correct": 3, "return_home": 1, "leave": 1, "long": 2, "other_robot": 2},
    2: {"repeat": 3, "correct": 3, "pair": 3, "return_home": 1, "leave": 1, "long": 2, "other_robot": 2},
    3: {"repeat": 5, "correct": 3, "pair": 3, "return_home": 1, "leave": 1, "long": 2, "other_robot": 2},
}
MIX = max(MIXES)  # what a new recipe uses
KINDS = MIXES[MIX]
SPEECH = 0.35  # share of rewritten samples also written speech-style
_END = re.compile(r"[.!?]*$")


class Phenomena:
    """Rewrites of one ontology's samples; ``apply(sample)`` picks one (or none) and maybe speech.
    ``mix`` picks the kinds and their weights (``MIXES``)."""

    def __init__(self, onto: Ontology, seed: int = 0, mix: int = MIX, slot_forms: bool = True, lang: str = "en"):
        if mix not in MIXES:
            raise ValueError(f"phenomena mix must be one of {sorted(MIXES)}, not {mix!r}")
        self.onto, self.kinds, self.lang = onto, MIXES[mix], lang
        self.rnd = random.Random(f"phenomena-{seed}")
        self.gen = Generator(onto, seed + 7919, slot_forms, lang)  # clauses of its own, off the base stream
        self.ph = self.gen.ph  # the ontology's phrasing, or its phrasing file in ``lang``
        self.place = next(((a, p) for a in onto.actions for p in a.place_params), None)
        self._others: list[Generator] | None = None

    # -- the rewrites ------------------------------------------------------------------------------
    def apply(self, s: Sample) -> Sample:
        """``s`` rewritten by one kind of the mix (some make a new sample), maybe speech-style."""
        kinds = [k for k in self.kinds if self._applies(k, s)]
        if kinds:
            kind = self.rnd.choices(kinds, [self.kinds[k] for k in kinds])[0]
            s = getattr(self, kind)(s)
        return self.speech(s) if self.rnd.random() < SPEECH else s

    def _applies(self, kind: str, s: Sample) -> bool:
        ph, n, most = self.ph, len(s.steps), self.onto.max_steps
        return {
            "repeat": bool(ph.get("repeat")) and most >= 2,
            "correct": bool(ph.get("correction")),
            "pair": most >= 2,
            "return_home": bool(ph.get("return_home")) and self.place is not None and n < most,
            "leave": bool(ph.get("leave")) and self.place is not None and n == 1,
            "long": 0 < n < most,
            "other_robot": bool(self.others()),
        }[kind]

    def repeat(self, s: Sample | None = None, n: int | None = None) -> Sample:
        """A new sample whose words repeat its steps, so that what they cover is never in doubt:
        one step and a count ("turn left, three times"), or two steps and "again" ("go to the
        kitchen and turn left. Repeat that."), which covers both. ``s`` is not used."""
        rnd, ph, gen = self.rnd, self.ph, self.gen
        text, step = gen.step_clause(rnd.choice(gen.actions))
        steps: tuple[dict, ...] = (step,)
        if ph.get("again") and n in (None, 2) and rnd.random() < 0.4:
            if rnd.random() < 0.5 and self.onto.max_steps >= 4:
                more, other = gen.step_clause(rnd.choice(gen.actions))
                text, steps = text + rnd.choice(ph.get("joiners", [" and "])) + more, (step, other)
            said, n = rnd.choice(ph["again"]), 2
        else:
            n = n or rnd.randint(2, min(4, self.onto.max_steps))
            if self.lang == "en":
                count = "twice" if n == 2 and rnd.random() < 0.5 else f"{ONES[n] if rnd.random() < 0.7 else n} times"
                said = rnd.choice(ph["repeat"]).replace("{n} times", count).replace("{n}", ONES[n])
            else:  # "{n} veces": the count in words or digits
                said = rnd.choice(ph["repeat"]).replace("{n}", gen._count(n) if rnd.random() < 0.7 else str(n))
        joint = "" if said[:1] in ",." else rnd.choice([", ", " "])
        return Sample(gen.decorate(f"{text}{joint}{said}"), steps * n)

    def correct(self, s: Sample | None = None) -> Sample:
        """ "A, no wait, B": a new sample of two clauses of one action whose only step is B's (the
        correction right after the step it takes back, so nothing else can be meant)."""
        gen = self.gen
        a = self.rnd.choice([x for x in gen.actions if any(q.said for q in x.params)] or gen.actions)
        said, step = gen.step_clause(a)
        for _ in range(20):
            fixed, other = gen.step_clause(a)
            if other != step:
                fix = self.rnd.choice(self.ph["correction"])
                return Sample(gen.decorate(f"{said}, {fix}{fixed}"), (other,))
        return Sample(gen.decorate(said), (step,))

    def pair(self, s: Sample | None = None) -> Sample:
        """ "A, then B": a new sample of two clauses of one action, as ``correct`` makes them, joined
        by an ordinary joiner, so both steps are kept, in order. ``s`` is not used."""
        gen = self.gen
        a = self.rnd.choice(gen.actions)
        said, step = gen.step_clause(a)
        more, other = gen.step_clause(a)
        for _ in range(20):  # two different steps, as in a correction ("go there, then there")
            if other != step:
                break
            more, other = gen.step_clause(a)
        joiner = self.rnd.choice(self.ph.get("joiners", [", then "]))
        return Sample(gen.decorate(f"{said}{joiner}{more}"), (step, other))

    def return_home(self, s: Sample) -> Sample:
        """ "..., then go back to where you started": the world's start place, by its name."""
        a, p = self.place  # type: ignore[misc]
        step = {"action": a.name, **{q.key: None for q in a.params if q.said}}
        step[p.key] = self.onto.world.start_place.name
        back = self.rnd.choice(self.ph["return_home"])
        if not s.steps or self.rnd.random() < 0.3:
            return Sample(back[:1].upper() + back[1:], (step,))
        joiner = self.rnd.choice(self.ph.get("joiners", [", then "]))
        return Sample(f"{_END.sub('', s.text)}{joiner}{back}", (*s.steps, step))

    def leave(self, s: Sample) -> Sample:
        """ "Leave the kitchen and A": the place left is no goal, A stays the only step."""
        world, (a, p) = self.onto.world, self.place  # type: ignore[misc]
        goals = {st.get(p.key) for st in s.steps if st["action"] == a.name}
        left = self.rnd.choice([w for w in self.gen._place_words() if world.resolve(w).name not in goals])
        said = self.rnd.choice(self.ph["leave"]).replace("{place}", self.gen._the + left)
        return Sample(f"{said}{s.text[:1].lower()}{s.text[1:]}", s.steps)

    def long(self, s: Sample) -> Sample:
        """Two samples said one after the other, as one sequence of up to ``max_steps`` steps."""
        for _ in range(10):
            t = self.gen.sample()
            if t.steps and len(s.steps) + len(t.steps) <= self.onto.max_steps:
                joiner = self.rnd.choice(self.ph.get("joiners", [", then "]))
                return Sample(f"{_END.sub('', s.text)}{joiner}{t.text[:1].lower()}{t.text[1:]}", s.steps + t.steps)
        return s

    def other_robot(self, s: Sample) -> Sample:
        """A clause only another robot could act on, before or after this one's: it leaves no step."""
        g = self.rnd.choice(self.others())
        said, _ = g.step_clause(self.rnd.choice(g.actions))
        joiner = self.rnd.choice(self.ph.get("joiners", [", then "]))
        if not s.steps or self.rnd.random() < 0.5:
            return Sample(f"{said[:1].upper()}{said[1:]}{joiner}{s.text[:1].lower()}{s.text[1:]}", s.steps)
        return Sample(f"{_END.sub('', s.text)}{joiner}{said}", s.steps)

    def others(self) -> list[Generator]:
        """Generators for the other packaged robots' actions that share no action name and no
        verb with this ontology (a drone's "fly up", an arm's "open the gripper", not "turn")."""
        if self._others is None:
            from ..ontology import load_ontology, packaged_robots

            mine = {a.name for a in self.onto.actions}
            words = {w for a in self.onto.actions for w in _verbs(a)}
            self._others = []
            for name in packaged_robots():
                other = load_ontology(name)
                if other.name == self.onto.name:
                    continue
                g = Generator(other, self.rnd.randrange(1 << 30), lang=self.lang)
                shared = [_shared(a) for a in g.actions]  # its say_own stays its own
                g.actions = [a for a in shared if a.name not in mine and not (_verbs(a) & words)]
                if g.actions:
                    self._others.append(g)
        return self._others

    # -- speech style ------------------------------------------------------------------------------
    def speech(self, s: Sample) -> Sample:
        """The text as a recogniser writes it: lowercase, no punctuation, numbers as words, now
        and then a filler, a misheard word ("to" for "two") or a letter-level typo."""
        rnd, ph = self.rnd, self.ph
        text = re.sub(r"\d+(?:\.\d+)?", lambda m: self._said(m.group(0)), s.text.lower())
        words = re.sub(r"[^\w\s'/-]|(?<!\w)'|'(?!\w)", " ", text).split()
        misheard = dict(m.split("|", 1) for m in ph.get("misheard", []))
        out = []
        for w in words:
            if w in misheard and rnd.random() < 0.3:
                w = misheard[w]
            elif len(w) > 4 and w.isalpha() and rnd.random() < 0.03:
                w = _typo(w, rnd)
            out.append(w)
        fillers = ph.get("fillers", [])
        for _ in range(rnd.choice([0, 1, 1, 2]) if fillers else 0):
            out.insert(rnd.randrange(len(out) + 1), rnd.choice(fillers))
        return Sample(" ".join(out), s.steps)

    def _said(self, digits: str) -> str:
        """Digits as a recogniser writes them said: "120" -> "one hundred and twenty", "2.75" ->
        "two point seven five"; most of the time, as recognisers do."""
        whole, _, frac = digits.partition(".")
        if self.rnd.random() < 0.15 or int(whole) >= 10000 or len(frac) > 4:
            return digits
        if self.gen.speech is not None:  # another language: its words for a whole number, else digits
            words = self.gen.speech.said(float(digits)) if not frac else []
            return words[0] if words else digits
        said = int_words(int(whole), self.rnd)
        return f"{said} point {' '.join(ONES[int(d)] for d in frac)}" if frac else said


# Verbs too general to tell one robot's actions from another's ("make a turn", "set the
# orientation", "go to"): the overlap test looks past them.
_GENERAL = {
    "be",
    "bring",
    "come",
    "find",
    "get",
    "go",
    "hold",
    "i",
    "i'd",
    "keep",
    "make",
    "move",
    "perform",
    "put",
    "set",
    "take",
    "use",
    "apply",
    "change",
    "do",
}


def _shared(a):
    """``a`` as other robots' data may say it: its ``say`` without the templates of ``say_own``,
    its quantities without their ``slot`` forms (both are its own data's)."""
    ph = a.phrasing
    n = ph.get("say_shared")
    own_slots = any("slot" in q for q in ph.get("quantity", {}).values())
    if (n is None or n == len(ph["say"])) and not own_slots:
        return a
    shared = dict(ph)
    if n is not None:
        shared["say"] = ph["say"][:n]
    if own_slots:
        shared["quantity"] = {k: {f: v for f, v in q.items() if f != "slot"} for k, q in ph["quantity"].items()}
    return dataclasses.replace(a, phrasing=shared)


def _verbs(a) -> set[str]:
    """The distinctive verbs an action is said with (its verbs and its templates' first words)."""
    ph = a.phrasing
    said = [*ph.get("verbs", []), *(t.split()[0] for t in ph.get("say", []) if t.split())]
    return {w.lower().strip("[") for w in said if "{" not in w} - _GENERAL


def _typo(word: str, rnd: random.Random) -> str:
    """One slip of the fingers: a letter dropped, doubled or swapped with the next."""
    i = rnd.randrange(1, len(word) - 1)
    kind = rnd.choice(["drop", "double", "swap"])
    if kind == "drop":
        return word[:i] + word[i + 1 :]
    if kind == "double":
        return word[:i] + word[i] + word[i:]
    return word[:i] + word[i + 1] + word[i] + word[i + 2 :]
