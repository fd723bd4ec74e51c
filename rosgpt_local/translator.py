"""The translator: text -> ROSGPT command list, on a local model, constrained or free.

    >>> from rosgpt_local import Translator
    >>> t = Translator()                        # default ontology + SmolLM2-135M-Instruct
    >>> t.translate("turn left and go to the kitchen").commands
    [{'action': 'rotate', ...}, {'action': 'go_to_goal', ...}]

Pipeline per command: check the text -> (optionally) split into clauses -> for each clause, build
the prompt from the ontology and greedy-decode, constrained by the compiled grammar or free ->
parse/classify the reply -> (optionally) drop quantities the sentence never stated -> convert to
the wire format (units, defaults, aliases) -> validate against the wire schema.
"""

from __future__ import annotations

import re
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from . import cancel
from .backends.base import Backend, Calibrates, Primes
from .clauses import is_grounded, split_clauses, text_quantities
from .compiler import compile_ontology
from .convert import to_wire
from .dropped import dropped_parts
from .errors import InputError, ModelError, TextTooLong
from .ontology import Ontology, default_ontology, load_ontology
from .parsing import STATUSES, parse_reply
from .prompt import PROMPT_STYLES, build_messages, render_steps
from .registry import default_model, resolve_model
from .units import plain_numbers
from .wire import WIRE_FORMS, in_form

__all__ = [
    "Translator",
    "Translation",
    "MODES",
    "MAX_TEXT_CHARS",
    "REPLY_FIELDS",
    "BATCH_FIELDS",
    "check_text",
    "reader_of",
    "translator_settings",
]

MODES = ("constrained", "free")
MAX_TEXT_CHARS = 1000  # longer texts are refused: a spoken command is a sentence or three
# What counts as blank around a text: Python's whitespace (str.isspace) and the byte-order mark,
# spelled out so that the OpenAPI pattern (NONBLANK_PATTERN) means the same in every regex
# engine (ECMA's \s and Python's differ on U+001C-U+001F, U+0085 and U+FEFF).
BLANK = (
    "\t\n\x0b\x0c\r\x1c\x1d\x1e\x1f \x85\xa0\u1680\u2000\u2001\u2002\u2003\u2004\u2005\u2006\u2007\u2008"
    "\u2009\u200a\u2028\u2029\u202f\u205f\u3000\ufeff"
)
NONBLANK_PATTERN = "[^" + "".join(f"\\u{ord(c):04x}" for c in BLANK) + "]"
# What each surface sends of a Translation (Translation.reply): /api/translate everything a
# client can use, the others a subset.
REPLY_FIELDS = (
    "text",
    "mode",
    "commands",
    "valid",
    "status",
    "error",
    "latency_ms",
    "output_tokens",
    "raw",
    "warnings",
    "dropped",
    "language",
    "model",
)
BATCH_FIELDS = ("text", "commands", "valid", "error", "warnings", "latency_ms")


@dataclass
class Translation:
    """One translated text. ``commands`` is None when the reply was unusable (free mode only)."""

    text: str
    commands: list | None
    valid: bool
    status: str  # one of parsing.STATUSES
    error: str | None = None
    mode: str = "constrained"
    latency_ms: float = 0.0
    output_tokens: int = 0
    raw: list[str] = field(default_factory=list)  # the model's reply, per clause
    decoded: list | None = None  # the steps in the decoding format
    warnings: list[str] = field(default_factory=list)
    clause_statuses: list[str] = field(default_factory=list)  # one per reply in ``raw``
    prompt_tokens: int = 0  # prompt tokens, all clauses together
    # the parts of the text no step came from, and why: [{"text": "vacuum under the bed",
    # "reason": "no such action"}] (dropped.py); empty when every part became a step
    dropped: list[dict] = field(default_factory=list)
    # the language langid.detect found, where the model has a language_model to send texts to
    # (Translator.reader); None where no language was looked for
    language: str | None = None
    model: str | None = None  # the registry model that translated it, where that was the reader

    def to_dict(self) -> dict:
        return asdict(self)

    def reply(self, fields: tuple[str, ...] = REPLY_FIELDS) -> dict:
        """The JSON a client receives, for every surface (HTTP routes, ROS status, --batch):
        ``fields`` of this record, in that order, the latency rounded to 0.1 ms."""
        out = {k: getattr(self, k) for k in fields}
        if "latency_ms" in out:
            out["latency_ms"] = round(self.latency_ms, 1)
        return out

    def batch_record(self) -> dict:
        """The --batch JSONL record."""
        return self.reply(BATCH_FIELDS)


def check_text(text) -> str:
    """The text as the translator takes it (stripped); InputError (TextTooLong) if unusable."""
    if not isinstance(text, str):
        raise InputError(f"text must be a string, got {type(text).__name__}")
    stripped = text.strip(BLANK)
    if not stripped:
        raise InputError("text is empty; give a robot command such as 'move forward 1 meter'")
    if len(text) > MAX_TEXT_CHARS:  # as given, spaces included: what a client's schema can check
        raise TextTooLong(f"text is {len(text)} characters; the limit is {MAX_TEXT_CHARS}")
    # A lone surrogate (JSON "\ud800", or undecodable bytes in argv) is no character: the
    # tokenizer cannot encode it, so say where it is instead of failing inside the model.
    at = next((i for i, c in enumerate(stripped) if 0xD800 <= ord(c) <= 0xDFFF), None)
    if at is not None:
        raise InputError(
            f"text has a lone surrogate U+{ord(stripped[at]):04X} at character {at}, which is not "
            "valid Unicode; send the text as UTF-8"
        )
    plain_numbers(stripped)  # a number that cannot be read right is refused here, before any model
    return stripped


def check_mode(mode: str) -> str:
    if mode not in MODES:
        raise InputError(f"unknown mode {mode!r}; allowed: {', '.join(MODES)}")
    return mode


_SETTING_DEFAULTS = {"few_shot": True, "segment": True, "ground": True, "prompt": "full"}  # registry.TRANSLATOR_KEYS


def translator_settings(tuned: dict | None, **given) -> dict:
    """A Translator's prompt settings: each one ``given`` (not None), else the model's registry
    entry's (``tuned``: a tuned model says how it was trained to be prompted), else the default.
    /v1/models lists them for a robot whose Translator is not built yet (server/openai_api.py)."""
    tuned = tuned or {}
    out = {k: given[k] if given.get(k) is not None else tuned.get(k, d) for k, d in _SETTING_DEFAULTS.items()}
    settings: dict = {k: (str(v) if k == "prompt" else bool(v)) for k, v in out.items()}
    settings["languages"] = list(tuned.get("languages") or ["en"])  # what it was trained to read
    return settings


def reader_of(tuned: dict | None, owner: str) -> tuple[str | None, tuple[str, ...]]:
    """(name, languages) of the ``language_model`` of registry settings ``tuned`` (model
    ``owner``'s), the languages being those it reads and the owner does not; ``(None, ())``
    without one. ModelError for a name that is no registry model: a Translator checks at load,
    not at the first text in another language."""
    name = (tuned or {}).get("language_model")
    if name is None:
        return None, ()
    from .registry import registry_translator

    theirs = registry_translator(name)
    if theirs is None:
        raise ModelError(f"model {owner!r}: its language_model {name!r} is no registry model")
    own = set((tuned or {}).get("languages") or ["en"])
    return name, tuple(x for x in theirs.get("languages") or ["en"] if x not in own)


class Translator:
    """Holds one model, one ontology and its compiled grammar; reuse it for many commands.

    Options (all measured in benchmarks/): ``few_shot`` puts the ontology's examples in the
    prompt; ``prompt`` is "full" (the ontology spelt out) or "short" (the one line a specialised
    model was trained with); ``segment`` translates clause by clause; ``ground`` drops quantities
    the text never stated. Left as None, each takes the model's registry setting (models/*.yaml,
    ``translator:``), else the base model's defaults (few-shot, full prompt, segment, ground).
    ``engine`` picks the decoding engine (backends.ENGINES; default "fast"); ``backend`` lets
    several Translators share one loaded model. ``wire``: the form of the returned commands
    (``wire.WIRE_FORMS``): "full", the ontology's wire schema, or "rosgpt", what ROSGPT's own
    parsers read (a time-based step with the amount it comes to, no ``null``). ``world`` and
    ``place_ids``: the ontology in another world, with place ids on the wire (``Ontology.with_world``).
    ``share``: another Translator's backend whose weights this one's model uses where both are
    adapters on one base (a server's robots: ``backends.load_backend``); its model is loaded
    apart where they are not.

    A model whose registry entry names a ``language_model`` (``translator:`` in models/*.yaml)
    reads only its own languages; a text ``langid.detect`` finds in one the language model reads
    and it does not goes to that model (``reader``, built at the first such text on this one's
    weights, ``share``). English keeps the model measured on it, the others get one trained on
    them (benchmarks/REPORT.md, languages).
    """

    def __init__(
        self,
        ontology: Ontology | str | Path | None = None,
        model: str | None = None,
        *,
        mode: str = "constrained",
        few_shot: bool | None = None,
        segment: bool | None = None,
        ground: bool | None = None,
        prompt: str | None = None,
        threads: int | None = None,
        backend=None,
        engine: str | None = None,
        wire: str = "full",
        world: str | Path | None = None,
        place_ids: bool = False,
        share=None,
    ):
        if wire not in WIRE_FORMS:
            raise InputError(f"unknown wire form {wire!r}; allowed: {', '.join(WIRE_FORMS)}")
        self.wire = wire
        if ontology is None:  # the packaged default, parsed once per process (the registry reads it too)
            ontology = default_ontology()
        self.ontology = ontology if isinstance(ontology, Ontology) else load_ontology(ontology)
        self.ontology = self.ontology.with_world(world, place_ids)
        self.compiled = compile_ontology(self.ontology)
        self.mode = check_mode(mode)
        self._given = (self.ontology, mode, engine, threads)  # what a reader is built with
        if backend is None:
            from .backends import check_engine, load_backend

            engine = check_engine(engine)  # before resolving the model: a typo costs no load
            # a model specialised to another robot is no default for this one (registry.default_model)
            resolved = resolve_model(model or default_model(self.ontology.name))
            backend = load_backend(resolved, engine, threads=threads, share=share)
        self.backend: Backend = backend
        spec = getattr(backend, "spec", None)
        given = {"few_shot": few_shot, "segment": segment, "ground": ground, "prompt": prompt}
        settings = translator_settings(getattr(spec, "translator", None), **given)
        self.few_shot, self.segment, self.ground = settings["few_shot"], settings["segment"], settings["ground"]
        self.prompt: str = settings["prompt"]
        if settings["languages"] != ["en"]:  # a model trained on other languages too: its grammar
            self.ontology = self.ontology.with_languages(settings["languages"])  # lets it copy their words
            self.compiled = compile_ontology(self.ontology)
        if self.prompt not in PROMPT_STYLES:
            raise InputError(f"unknown prompt style {self.prompt!r}; allowed: {', '.join(PROMPT_STYLES)}")
        self._constraint = None
        self._examples_checked = False  # _check_examples, at the first command that gives no step
        self._reader_name, self._reader_langs = reader_of(getattr(spec, "translator", None), getattr(spec, "name", ""))
        self._reader: Translator | None = None

    @property
    def languages(self) -> list[str]:
        """The languages it reads (registry ``translator.languages``): English alone, or those a
        ``train --languages`` run added, and those of its ``language_model``; /v1/models tells
        remote clients, the web page warns for the others."""
        return [*self.ontology.world.langs, *self._reader_langs]

    def reader(self, text: str) -> tuple[str | None, Translator | None]:
        """(the language of ``text``, the Translator that reads it where that is not this one):
        ``(None, None)`` for a model with no ``language_model``, where no language is looked for."""
        if not self._reader_langs:
            return None, None
        from .langid import detect

        lang = detect(text, self.languages)
        if lang not in self._reader_langs:
            return lang, None
        if self._reader is None:
            onto, mode, engine, threads = self._given
            # on this one's weights where the engine can share them (load_backend), else its own copy
            self._reader = Translator(
                onto, self._reader_name, mode=mode, wire=self.wire, engine=engine, threads=threads, share=self.backend
            )
        return lang, self._reader

    @property
    def constraint(self):
        """The compiled grammar in the backend's own form (an outlines-core Index for transformers,
        a GBNF grammar for llama.cpp), built from the decode schema on first use, then reused."""
        if self._constraint is None:
            self._constraint = self.backend.compile_constraint(self.compiled.decode_schema_json())
            if isinstance(self.backend, Primes):  # optional (backends/base.py): engines that draft
                self.backend.prime(self._constraint, [render_steps(ex.steps) for ex in self.ontology.examples])
            if isinstance(self.backend, Calibrates):  # optional: engines with an int8 copy
                self.backend.calibrate([self._example_run(self.backend, ex) for ex in self.ontology.examples])
        return self._constraint

    def _check_examples(self) -> None:
        """Run once, at the first command that gives no step: a tuned local model must give at
        least one of the ontology's own examples its steps. Weights damaged in a way no file check
        sees (same size, loadable) answered ``[]`` to every command, ``valid: true`` (issue 31).
        The examples are tried in order until one is right (a healthy model pays one short
        translation, and only after an empty answer: checked at load, the fast engine's first
        result came 3.4 s later, measured, its int8 build moved into it). ``[]`` to every one is
        ModelError, on this command and every later one until a check passes; other wrong answers
        give one warning (a model trained for another robot, or too little). Untuned models (a
        base model few-shot, tiny test models) are not checked: they answer a new robot's
        examples weakly by nature."""
        from .cache import warn_once
        from .registry import ModelSpec
        from .scoring import exact_match

        self._examples_checked = True  # also keeps the examples' own translations from checking
        spec = getattr(self.backend, "spec", None)
        with_steps = [ex for ex in self.ontology.examples if ex.steps]
        if not isinstance(spec, ModelSpec) or not spec.translator or not with_steps:
            return  # remote (its operator's to check), untuned, or no example to check with
        answers = []
        for ex in with_steps:
            got = self.translate(ex.text).commands
            want = in_form(self.ontology, to_wire(self.ontology, list(ex.steps))[0], self.wire)  # as ``got`` is
            if exact_match(got, {"gold": want}, self.ontology.world):
                return
            answers.append(got)
        message = (
            f"model {spec.name!r} gives none of the {len(with_steps)} examples of {self.ontology.name!r} their steps"
        )
        if all(a == [] for a in answers):
            self._examples_checked = False  # the next command checks again: none is served unchecked
            raise ModelError(
                f"{message}: it answered [] to every one, so its weights are damaged; delete the "
                "model cache (ROSGPT_LOCAL_CACHE, default ~/.cache/rosgpt_local) to rebuild it"
            )
        warn_once(f"examples:{spec.name}:{self.ontology.name}", f"{message}; was it trained for this robot?")

    def _example_run(self, backend: Calibrates, ex) -> tuple[list[int], list[int]]:
        """An ontology example as the prompt puts it: (prefix, the command and its reply)."""
        prefix, suffix = self.backend.split_prompt(build_messages(self.ontology, ex.text, self.few_shot, self.prompt))
        return prefix, suffix + backend.tokenizer(render_steps(ex.steps), add_special_tokens=False)["input_ids"]

    def translate(self, text: str, mode: str | None = None) -> Translation:
        text = check_text(text)
        lang, reader = self.reader(text)
        if reader is None:
            return self._translate(text, mode, lang)
        out = reader.translate(text, mode)
        out.language, out.model = lang, self._reader_name
        return out

    def _translate(self, text: str, mode: str | None, lang: str | None) -> Translation:
        said = plain_numbers(text)  # "1e3 meters" as the grammar's digits can copy it: "1000 meters"
        mode = check_mode(mode or self.mode)
        t0 = time.perf_counter()
        clauses = split_clauses(said) if self.segment else [said]
        n_clauses = len(clauses)
        # Bounded work: a clause gives a step or two, so no more clauses are translated than twice
        # the ontology's step bound, and none once that bound is reached (those steps would be cut).
        bound = 2 * self.ontology.max_steps
        skipped = max(0, len(clauses) - bound)
        clauses = clauses[:bound]
        constraint = self.constraint if mode == "constrained" else None
        steps: list = []
        raws: list[str] = []
        statuses: list[str] = []
        tokens = prompt_tokens = 0
        worst = "valid"
        errors: list[str] = []
        for n, clause in enumerate(clauses or [said]):
            cancel.check()  # a server job nobody waits for stops here (cancel.py)
            if len(steps) >= self.ontology.max_steps:
                skipped += len(clauses) - n
                break
            prefix, suffix = self.backend.split_prompt(
                build_messages(self.ontology, clause, self.few_shot, self.prompt)
            )
            gen = self.backend.generate(prefix, suffix, constraint)
            raws.append(gen.text)
            tokens += gen.reply_tokens
            prompt_tokens += gen.prompt_tokens
            parsed = parse_reply(gen.text, self.compiled)
            if parsed.status == "valid" and parsed.format == "wire":
                parsed.status, parsed.error = "schema_violation", "reply is ROSGPT wire JSON, not the prompted format"
            if parsed.status != "valid" and mode == "constrained":
                # The grammar makes this impossible unless generation hit max_new_tokens.
                raise ModelError(f"constrained reply failed to parse ({parsed.error}); finished={gen.finished}")
            statuses.append(parsed.status)
            if STATUSES.index(parsed.status) > STATUSES.index(worst):
                worst = parsed.status
            if parsed.status == "valid":
                steps.extend(parsed.steps or [])
            else:
                errors.append(f"clause {clause!r}: {parsed.status}: {parsed.error}")
        most = self.ontology.max_steps
        warnings = self._cut(said, n_clauses, skipped, len(steps))
        commands = None
        dropped: list[dict] = []
        if worst == "valid":
            if self.ground:
                steps = self._ground(said, steps, warnings)
            steps = self._collapse_repeats(steps, warnings)
            if len(steps) > most:
                warnings.append(f"{len(steps)} steps; kept the first {most} (max_steps)")
                steps = steps[:most]
            commands, conv_warnings = to_wire(self.ontology, steps)
            commands = in_form(self.ontology, commands, self.wire)
            warnings += conv_warnings
            dropped = [d.to_dict() for d in dropped_parts(self.ontology, said, steps)]
            if commands == [] and not self._examples_checked:
                self._check_examples()
        latency = (time.perf_counter() - t0) * 1000
        return Translation(
            text,
            commands,
            commands is not None,
            worst,
            "; ".join(errors) or None,
            mode,
            latency,
            tokens,
            raws,
            steps if worst == "valid" else None,
            warnings,
            statuses,
            prompt_tokens,
            dropped,
            lang,
        )

    def _ground(self, text: str, steps: list[dict], warnings: list[str]) -> list[dict]:
        """Drop quantities the text never stated (they become defaults) and steps whose place the
        text never names (ROSGPT's "locations copied from the examples" failure)."""
        stated = text_quantities(text)
        named = self._named_places(text)
        out = []
        for i, step in enumerate(steps):
            step = dict(step)
            keep = True
            for p in self.ontology.action(step["action"]).params:
                v = step.get(p.key)
                if p.type == "quantity" and v is not None and not is_grounded(v, p.dimension, stated):
                    warnings.append(f"step {i + 1} ({step['action']}): dropped {p.key}={v!r}, not stated in the text")
                    step[p.key] = None
                if p.type == "place" and self.ontology.world.resolve(str(v)).name not in named:
                    warnings.append(f"step {i + 1} ({step['action']}): dropped, place {v!r} is not named in the text")
                    keep = False
            if keep:
                out.append(step)
        return out

    def _named_places(self, text: str) -> set[str]:
        """Canonical names of the places the text names, by name or alias: "return to your
        docking station" names the docking station whether the model wrote "dock" or not."""
        words = " " + " ".join(re.findall(r"[a-z]+", text.lower())) + " "
        world = self.ontology.world
        return {
            world.resolve(w).name
            for w in world.all_place_words()
            if " " + " ".join(re.findall(r"[a-z]+", w.lower())) + " " in words
        }

    def _cut(self, said: str, n_clauses: int, skipped: int, n_steps: int) -> list[str]:
        """The warning when the step bound cut the text: clauses not translated (split on), or a
        whole-text reply (split off, the tuned models') for more clauses than the bound, which
        the grammar stops at max_steps steps, silently."""
        most = self.ontology.max_steps
        if skipped:
            return [f"{skipped} of {n_clauses} clauses not translated: the ontology allows {most} steps"]
        if not self.segment and (said_clauses := len(split_clauses(said))) > most:
            return [
                f"the text has {said_clauses} clauses, more than the {most} steps the ontology allows: "
                f"{min(n_steps, most)} translated, the rest not done"
            ]
        return []

    def _collapse_repeats(self, steps: list[dict], warnings: list[str]) -> list[dict]:
        """ "go to the kitchen ... when you reach the kitchen" yields the same goal twice in a row.
        An action whose only parameters are places is idempotent (driving to where the robot
        already is does nothing), so an identical repeat of it is dropped, with a warning; the
        ontology, not a hard-coded action name, says which actions those are."""
        idempotent = {a.name for a in self.ontology.actions if a.params and len(a.place_params) == len(a.params)}
        out: list[dict] = []
        for i, s in enumerate(steps):
            if out and s == out[-1] and s["action"] in idempotent:
                said = f"step {i + 1} ({s['action']}) repeats the step before it"
                warnings.append(f"{said}: done once (it would do nothing)")
                continue
            out.append(s)
        return out
