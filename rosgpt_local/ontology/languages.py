"""How a robot's commands are said in other languages: one file per language beside the ontology.

``<folder>/phrasing/<robot>.<lang>.yaml`` (the packaged ones in ``grammars/phrasing/``) holds, for
one language of ``units.LANGUAGES``, the same phrasing an ontology file holds in English: per
action its ``say`` templates, value words, quantity forms and idioms (``ActionPhrasing``), and the
sentence-level words (``TopPhrasing``: joiners, corrections, "{n} veces"...). It is checked as the
English phrasing is, against the ontology's own actions and parameters; a quantity's ``typical``
range comes from the English file, so the numbers drawn do not depend on the language. Only the
words change: the parameters, the wire format and the values the model writes (canonical English
place names and enum values) are the ontology's.

    >>> from rosgpt_local import load_ontology
    >>> sorted(language_phrasing(load_ontology("ground_robot"), "es")["actions"])  # doctest: +SKIP
    ['go_to_goal', 'move', 'rotate']
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from pydantic import ValidationError
from pydantic_core import PydanticCustomError

from ..errors import OntologyError
from ..units import LANGUAGES
from .fields import Spec, explain
from .model import Ontology
from .phrasing import ActionPhrasing, TopPhrasing, action_phrasing, check_outside, check_then

__all__ = ["LanguageFile", "phrasing_path", "phrasing_languages", "language_phrasing"]


class LanguageFile(Spec):
    """A ``phrasing/<robot>.<lang>.yaml`` file."""

    language: str
    """The language it is in: a name of ``units.LANGUAGES`` other than "en", as in the file name."""
    actions: dict[str, ActionPhrasing]
    """Per action of the ontology (by name), how it is said in this language."""
    phrasing: TopPhrasing | None = None
    """The sentence-level words in this language."""


def phrasing_path(onto: Ontology, lang: str) -> Path:
    """Where the ontology's phrasing in ``lang`` lives: ``phrasing/<stem>.<lang>.yaml`` beside it."""
    src = Path(onto.source)
    return src.parent / "phrasing" / f"{src.stem}.{lang}.yaml"


def phrasing_languages(onto: Ontology) -> list[str]:
    """The languages the ontology has phrasing files for, besides English (sorted)."""
    return sorted(lang for lang in LANGUAGES if lang != "en" and phrasing_path(onto, lang).is_file())


def language_phrasing(onto: Ontology, lang: str) -> dict[str, Any]:
    """``{"actions": {name: phrasing}, "phrasing": top}`` in ``lang``, as the generator reads the
    English ones; OntologyError naming the file and the field for anything wrong."""
    import yaml

    path = phrasing_path(onto, lang)
    src = str(path)
    if lang == "en" or lang not in LANGUAGES:
        others = ", ".join(x for x in LANGUAGES if x != "en")
        raise OntologyError(f"{lang!r}: not a language with phrasing files (one of: {others})")
    if not path.is_file():
        raise OntologyError(f"{src}: no {lang} phrasing for {onto.name} (languages: {phrasing_languages(onto)})")
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as e:
        raise OntologyError(f"{src}: not valid YAML: {e}") from None
    if not isinstance(data, dict):
        raise OntologyError(f"{src}: top level: expected a mapping with language, actions, phrasing")
    _inherit_typical(data, onto)
    try:
        spec = LanguageFile.model_validate(data)
    except ValidationError as e:
        raise OntologyError(explain(e, src, data, lambda: "")) from None
    if spec.language != lang:
        raise OntologyError(f"{src}: language: {spec.language!r}, but the file name says {lang!r}")
    actions = {}
    for name, ph in spec.actions.items():
        if name not in onto.action_names:
            raise OntologyError(
                f"{src}: actions.{name}: {onto.name} has no such action ({', '.join(onto.action_names)})"
            )
        try:
            actions[name] = action_phrasing(ph, onto.action(name).params)
        except PydanticCustomError as e:  # the refusal names its field; say the file and the action too
            raise OntologyError(f"{src}: actions.{name}.{_at(e)}: {e.message()}") from None
    top = spec.phrasing.as_dict(list(data.get("phrasing") or {})) if spec.phrasing else {}
    said = [dataclasses.replace(a, phrasing=actions.get(a.name, {})) for a in onto.actions]
    try:
        check_then(said)  # an idiom's "then" words, as the English ones are turned into bool keys
        check_outside(top.get("outside") or [], list(onto.actions))
    except PydanticCustomError as e:
        raise OntologyError(f"{src}: {_at(e)}: {e.message()}") from None
    return {"language": lang, "actions": actions, "phrasing": top}


def _at(e: PydanticCustomError) -> str:
    return str((e.context or {}).get("at") or "phrasing")


def _inherit_typical(data: dict, onto: Ontology) -> None:
    """A quantity's ``typical`` range, where the language file leaves it out, is the English one."""
    for name, ph in (data.get("actions") or {}).items():
        if not (isinstance(ph, dict) and isinstance(ph.get("quantity"), dict) and name in onto.action_names):
            continue
        english = onto.action(name).phrasing.get("quantity", {})
        for q, block in ph["quantity"].items():
            if isinstance(block, dict) and "typical" not in block and q in english:
                block["typical"] = list(english[q]["typical"])
