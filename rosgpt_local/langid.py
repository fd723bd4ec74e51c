"""Which language a command is in, from the project's own language data, no model.

Each language's words are those its data already holds: the phrasing of every packaged robot
(``grammars/<robot>.yaml`` for English, ``grammars/phrasing/<robot>.<lang>.yaml`` for the others),
its number and unit words (``units.language``) and what each robot's world calls its places
(``World.all_place_words``, ``Place.names_in``). A
text's words vote for the languages that have them, a word shared by k languages with 1/k ("robot",
"base"); the language with most votes wins, English on a tie or where no word is known. A fourth
language's files make it detectable; nothing here names one.

    >>> detect("Ve a la cocina y gira a la izquierda")
    'es'
    >>> detect("Fahr ins Büro, bitte"), detect("go to the kitchen"), detect("12 m")
    ('de', 'en', 'en')
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable, Iterator

__all__ = ["detect", "scores"]

_WORD = re.compile(r"[^\W\d_]+")
_SLOT = re.compile(r"\{[^}]*\}")


def _strings(node) -> Iterator[str]:
    """Every string in a parsed YAML or JSON tree, keys too (phrasing keys are words: "outside")."""
    if isinstance(node, str):
        yield node
    elif isinstance(node, dict):
        for k, v in node.items():
            yield from _strings(k)
            yield from _strings(v)
    elif isinstance(node, list | tuple):
        for v in node:
            yield from _strings(v)


def words(text: str) -> list[str]:
    """The lowercase words of ``text``, template slots ("{location}") and digits left out."""
    return _WORD.findall(_SLOT.sub(" ", text).lower())


@functools.cache
def _vocabularies() -> dict[str, frozenset[str]]:
    import yaml

    from pathlib import Path

    from .ontology import load_ontology, packaged_robots
    from .ontology.languages import phrasing_path
    from .units import LANGUAGES, language

    texts: dict[str, list[str]] = {lang: [] for lang in LANGUAGES}
    for robot in packaged_robots():
        onto = load_ontology(robot)
        texts["en"] += _strings(yaml.safe_load(Path(onto.source).read_text(encoding="utf-8")))  # English phrasing
        texts["en"] += onto.world.all_place_words(("en",))
        for lang in LANGUAGES[1:]:
            path = phrasing_path(onto, lang)
            if path.is_file():
                texts[lang] += _strings(yaml.safe_load(path.read_text(encoding="utf-8")))
            texts[lang] += [w for p in onto.world.places for w in p.names_in((lang,))]
    for lang in LANGUAGES:
        spec = language(lang)
        texts[lang] += [*spec.numbers, *(u for by in spec.units.values() for u in by)]
    return {lang: frozenset(w for t in ts for w in words(t)) for lang, ts in texts.items()}


def scores(text: str, langs: Iterable[str] | None = None) -> dict[str, float]:
    """Each language's votes for ``text`` (of ``langs``, default all the project reads)."""
    vocab = _vocabularies()
    langs = list(langs or vocab)
    out = dict.fromkeys(langs, 0.0)
    for w in words(text):
        have = [lang for lang in langs if w in vocab.get(lang, ())]
        for lang in have:
            out[lang] += 1 / len(have)
    return out


def detect(text: str, langs: Iterable[str] | None = None) -> str:
    """The language of ``text`` among ``langs`` (default all): most votes, English on a tie."""
    s = scores(text, langs)
    best = max(s.values())
    return "en" if "en" in s and s["en"] == best else max(s, key=lambda lang: s[lang])
