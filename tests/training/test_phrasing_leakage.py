"""No phrasing the generator learns from is dev or evaluation text (train/dev discipline).

Whole sentences are kept out of the training data by ``generate(exclude=...)``; this looks where
the generator looks: every phrase of an ontology's ``phrasing`` (templates split at their slots
and brackets) of MIN_WORDS words or more must not occur, as a run of words, in any dev row or
ROSGPT evaluation line, unless it is in the reviewed allow-list beside this file (``robot |
phrase``: common phrases that predate this check, each one read and kept on purpose).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml

from rosgpt_local.ontology import GRAMMARS_DIR
from rosgpt_local.training.data import normalise
from rosgpt_local.training.heldout import EVAL_COMMAND_FILES
from tests.conftest import REPO, need_eval_data

MIN_WORDS = 4
ROBOTS = ("ground_robot", "uav", "robotic_arm")
ALLOWED = Path(__file__).with_name("phrasing_allowlist.txt")


def _strings(x):
    if isinstance(x, str):
        yield x
    elif isinstance(x, dict):
        for v in x.values():
            yield from _strings(v)
    elif isinstance(x, list):
        for v in x:
            yield from _strings(v)


def phrases(robot: str) -> set[str]:
    """Every literal run of MIN_WORDS or more words in the ontology's phrasing, folded."""
    d = yaml.safe_load((GRAMMARS_DIR / f"{robot}.yaml").read_text(encoding="utf-8"))
    out = set()
    for s in _strings([d.get("phrasing", {})] + [a.get("phrasing", {}) for a in d["actions"]]):
        for seg in re.split(r"\{[^}]*\}|\[|\]", s):
            words = normalise(seg).split()
            if len(words) >= MIN_WORDS:
                out.add(" ".join(words))
    return out


def texts(eval_dir: Path) -> list[str]:
    """The dev rows that carry their text (our own) and every evaluation line, folded."""
    out = [normalise(line) for f in EVAL_COMMAND_FILES for line in (eval_dir / f).read_text(encoding="utf-8").splitlines()]
    for robot in ROBOTS:
        for line in (REPO / "benchmarks" / "data" / f"{robot}_dev.jsonl").read_text(encoding="utf-8").splitlines():
            row = json.loads(line)
            if "text" in row:
                out.append(normalise(row["text"]))
    return [f" {t} " for t in out if t]


def found(eval_dir: Path) -> set[str]:
    """``robot | phrase`` for each phrase that occurs in a dev row or evaluation line."""
    corpus = texts(eval_dir)
    return {f"{r} | {p}" for r in ROBOTS for p in phrases(r) if any(f" {p} " in t for t in corpus)}


def test_no_phrase_of_the_generator_is_dev_or_evaluation_text_beyond_the_reviewed_list():
    allowed = {line.strip() for line in ALLOWED.read_text(encoding="utf-8").splitlines()
               if line.strip() and not line.startswith("#")}
    new = found(need_eval_data()) - allowed
    assert not new, f"phrasing that is dev or evaluation text (write your own words): {sorted(new)}"


LANG_ALLOWED = Path(__file__).with_name("phrasing_allowlist_languages.txt")


def language_phrases() -> set[str]:
    """``file | phrase`` for every literal run of MIN_WORDS or more words in the phrasing files of
    other languages (grammars/phrasing/*.yaml), folded."""
    out = set()
    for f in sorted((GRAMMARS_DIR / "phrasing").glob("*.yaml")):
        d = yaml.safe_load(f.read_text(encoding="utf-8"))
        for s in _strings([d.get("phrasing", {}), d.get("actions", {})]):
            for seg in re.split(r"\{[^}]*\}|\[|\]", s):
                words = normalise(seg).split()
                if len(words) >= MIN_WORDS:
                    out.add(f"{f.name} | {' '.join(words)}")
    return out


def test_no_phrase_of_another_language_is_a_language_dev_row_beyond_the_reviewed_list():
    """The same rule for Spanish, French and German: the language dev sets (LANGUAGES.md) and
    the phrasing files were written apart, and the phrases both have are the languages' own
    common ones ("dans le sens des aiguilles d'une montre", "s'il te plaît"), each reviewed."""
    corpus = [
        f" {normalise(json.loads(x)['text'])} "
        for f in sorted((REPO / "benchmarks" / "data").glob("*_dev_??.jsonl"))
        for x in f.read_text(encoding="utf-8").splitlines()
    ]
    allowed = {x.strip() for x in LANG_ALLOWED.read_text(encoding="utf-8").splitlines() if x.strip() and x[0] != "#"}
    shared = {p for p in language_phrases() if any(f" {p.split(' | ', 1)[1]} " in t for t in corpus)}
    assert sorted(shared - allowed) == []
    assert sorted(allowed - language_phrases()) == []  # the list names only phrasing that exists
