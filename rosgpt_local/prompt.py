"""System prompt and few-shot turns, generated from the ontology (never hand-written per robot)."""

from __future__ import annotations

import json

from .ontology import Ontology

__all__ = ["system_prompt", "short_system_prompt", "build_messages", "render_steps", "PROMPT_STYLES"]

PROMPT_STYLES = ("full", "short")


def render_steps(steps) -> str:
    """The exact text the grammar allows: compact JSON, keys in ontology order."""
    return json.dumps(list(steps), separators=(",", ":"), ensure_ascii=False)


def system_prompt(onto: Ontology) -> str:
    """The system prompt for ontology ``onto``: its actions, parameters and places."""
    lines = [
        f"You translate a command for {onto.description or 'a robot'} into a JSON list of steps.",
        "The robot can only do these actions:",
    ]
    for a in onto.actions:
        keys = "; ".join(p.prompt_line(onto.world) for p in a.params if p.said)
        lines.append(f'- "{a.name}": {a.description}. Keys: {keys}.')
    lines += [
        "Write one step per action, in the order the text says them.",
        "Copy numbers and units exactly as written in the text. Use null for anything the text does not say.",
        "Ignore anything that is not one of these actions. If the text asks for none of them, answer [].",
        "Answer with the JSON list only.",
        *onto.instructions,
    ]
    return "\n".join(lines)


def short_system_prompt(onto: Ontology) -> str:
    """One line for a model trained on this ontology (training/): it knows the format already, so
    the prompt only names the task; ~30 tokens instead of ~400 with the few-shot turns."""
    return (
        f"Translate the command for {onto.description or 'a robot'} into a JSON list of "
        f"{', '.join(onto.action_names)} steps; answer [] if it asks for none of them."
    )


def build_messages(onto: Ontology, text: str, few_shot: bool = True, style: str = "full") -> list[dict]:
    """Chat messages: system, then (few-shot) user/assistant pairs from the ontology, then the text.
    ``style`` "short" is the one-line prompt a specialised model was trained with."""
    if style not in PROMPT_STYLES:
        raise ValueError(f"unknown prompt style {style!r}; allowed: {', '.join(PROMPT_STYLES)}")
    system = short_system_prompt(onto) if style == "short" else system_prompt(onto)
    msgs = [{"role": "system", "content": system}]
    if few_shot:
        for ex in onto.examples:
            msgs.append({"role": "user", "content": ex.text})
            msgs.append({"role": "assistant", "content": render_steps(ex.steps)})
    msgs.append({"role": "user", "content": text})
    return msgs
