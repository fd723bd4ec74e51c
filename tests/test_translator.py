"""Translator on the tiny random model: the grammar's guarantee holds even with random weights."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosgpt_local import InputError, Translator
from rosgpt_local.translator import MAX_TEXT_CHARS
from conftest import make_tiny_model

def _accepted(text: str) -> bool:
    """Texts the translator takes: not blank, and no number it refuses ("1E10", "-3 m": test_units)."""
    from rosgpt_local.errors import InputError
    from rosgpt_local.translator import check_text

    try:
        check_text(text)
    except InputError:
        return False
    return True


texts = st.text(alphabet=st.characters(codec="utf-8", categories=("L", "N", "P", "Zs")), min_size=1, max_size=60).filter(_accepted)


@pytest.fixture(scope="module")
def seeded_backends(smollm2_tokenizer, tmp_path_factory):
    """Three differently seeded tiny models, loaded once (the grammar Index is shared)."""
    from rosgpt_local.backends.transformers_backend import TransformersBackend
    from rosgpt_local.registry import resolve_model

    out = []
    for seed in (1, 2, 3):
        d = make_tiny_model(smollm2_tokenizer, tmp_path_factory.mktemp(f"tiny{seed}"), seed)
        out.append(TransformersBackend(resolve_model(str(d))))
    return out


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=texts, which=st.integers(0, 2), segment=st.booleans())
def test_constrained_output_always_validates(seeded_backends, text, which, segment):
    tr = Translator(backend=seeded_backends[which], segment=segment)
    r = tr.translate(text)
    assert r.status == "valid" and r.valid, (text, r.raw, r.error)
    tr.compiled.validate_wire(r.commands)          # the wire format a robot receives
    tr.compiled.validate_decoded(r.decoded)        # the grammar the model was held to


def test_free_output_from_random_weights_usually_fails(seeded_backends):
    from collections import Counter

    from rosgpt_local.parsing import parse_reply

    statuses = Counter()
    for b in seeded_backends:
        tr = Translator(backend=b, mode="free", segment=False)
        for text in ("move forward 2 meters", "turn left", "go to the kitchen", "rotate 90 degrees", "go home"):
            r = tr.translate(text)
            statuses[r.status] += 1
            # the status is what the reply's own text is, and a failure says why
            assert r.status == parse_reply(r.raw, tr.compiled).status, (text, r.raw)
            assert (r.status == "valid") == (r.error is None) == r.valid, (text, r.status, r.error)
    assert statuses["valid"] < sum(statuses.values()) / 2, statuses


def test_greedy_decoding_is_deterministic(tiny_translator):
    a = tiny_translator.translate("go to the kitchen then turn left")
    b = tiny_translator.translate("go to the kitchen then turn left")
    assert a.raw == b.raw and a.commands == b.commands


def test_prompt_cache_does_not_leak_between_commands(tiny_translator):
    first = tiny_translator.translate("turn right")
    tiny_translator.translate("a different sentence entirely, about the bedroom")
    assert tiny_translator.translate("turn right").raw == first.raw


@pytest.mark.parametrize("text,match", [
    ("", "text is empty"), ("   \n\t", "text is empty"), ("x" * (MAX_TEXT_CHARS + 1), "the limit is 1000"),
    ("turn left \ud800", "lone surrogate U\\+D800 at character 10"),
])
def test_bad_text(tiny_translator, text, match):
    with pytest.raises(InputError, match=match):
        tiny_translator.translate(text)


def test_unknown_mode(tiny_translator):
    with pytest.raises(InputError, match="unknown mode 'fast'; allowed: constrained, free"):
        tiny_translator.translate("go home", mode="fast")


@pytest.mark.llamacpp
def test_llamacpp_backend_same_gguf_same_grammar():
    """The llama.cpp peer (optional extra, `make test-llamacpp` builds it and runs this): its
    grammar, converted by llama.cpp from our decode schema, must hold the base GGUF (llama.cpp
    applies no adapter) to valid output too."""
    import importlib.util
    import os

    if importlib.util.find_spec("llama_cpp") is None:
        msg = "llama-cpp-python is not installed (make test-llamacpp builds it; DEVELOPERS.md)"
        if os.environ.get("ROSGPT_REQUIRE_LLAMACPP"):
            pytest.fail(msg)
        pytest.skip(msg)
    from rosgpt_local import Translator
    from rosgpt_local.backends.llamacpp_backend import LlamaCppBackend
    from rosgpt_local.registry import BASE_MODEL, resolve_model

    tr = Translator(backend=LlamaCppBackend(resolve_model(BASE_MODEL), threads=2), few_shot=True)
    for text in ("go to the bathroom", "Move backward 15 meters at 20 km per hour", "tell me a joke"):
        r = tr.translate(text)
        assert r.valid and r.status == "valid", (text, r.raw)


def test_grounding_compares_canonical_places(tiny_translator):
    """"Return to your docking station" -> the model writes "dock": the text names that place
    (by another of its words), so the step stays; a place the text never names is dropped."""
    tr, w = tiny_translator, []
    dock = [{"action": "go_to_goal", "place": "dock"}]
    assert tr._ground("Return to your docking station", dock, w) == dock and not w
    assert tr._ground("go home", [{"action": "go_to_goal", "place": "docking station"}], w)
    assert tr._ground("Turn left and move 5 meters", [{"action": "go_to_goal", "place": "bedroom"}], w) == []
    assert "place 'bedroom' is not named in the text" in w[-1]


def test_clause_work_is_bounded_by_the_step_bound(tiny_translator):
    """40 short clauses do not cost 40 generations: translation stops at the ontology's step
    bound (twice it in clauses at most), and says what it left out."""
    from rosgpt_local import Translator

    b = tiny_translator.backend
    calls = []
    real = b.generate

    def counting(*a, **k):
        calls.append(1)
        return real(*a, **k)

    b.generate = counting
    try:
        tr = Translator(backend=b, segment=True)
        text = " and ".join(["move forward 1 meter"] * 40)
        r = tr.translate(text)
    finally:
        del b.generate
    bound = tr.ontology.max_steps
    assert len(calls) <= 2 * bound, len(calls)
    assert r.valid and len(r.commands) <= bound
    assert any("clauses not translated" in w for w in r.warnings), r.warnings


def test_a_whole_text_reply_over_the_step_bound_says_so(tiny_translator):
    """One reply for the whole text (the tuned models' way): the grammar stops it at max_steps
    steps, so a text of more clauses than that gets a warning, whatever the model wrote; a text
    within the bound gets none."""
    from rosgpt_local import Translator

    tr = Translator(backend=tiny_translator.backend, segment=False)
    most = tr.ontology.max_steps
    r = tr.translate(", ".join(["turn left"] * 40))
    assert r.valid and len(r.commands) <= most
    assert [w for w in r.warnings if w.startswith("the text has 40 clauses, more than the "
                                                  f"{most} steps the ontology allows: ")], r.warnings
    short = tr.translate(", ".join(["turn left"] * most))
    assert not [w for w in short.warnings if "clauses, more than" in w], short.warnings


def test_a_merged_repeat_is_reported(tiny_translator):
    """Driving to where the robot already is does nothing, so an identical repeat is done once;
    the warning says so (it was silent). A repeat of another action is two steps."""
    kitchen = {"action": "go_to_goal", "place": "kitchen"}
    turn = {"action": "rotate", "direction": "left", "angle": "90 degrees", "duration": None, "speed": None}
    w: list[str] = []
    got = tiny_translator._collapse_repeats([kitchen, kitchen, turn, turn], w)
    assert got == [kitchen, turn, turn]
    assert w == ["step 2 (go_to_goal) repeats the step before it: done once (it would do nothing)"]


def test_blank_is_pythons_whitespace_and_the_bom_and_the_schema_pattern_agrees():
    """The OpenAPI text pattern and check_text agree on every character (schemathesis found
    U+001E: ECMA's \\S took it for a character, Python's strip() for a space)."""
    import re

    from rosgpt_local.errors import InputError
    from rosgpt_local.translator import BLANK, NONBLANK_PATTERN, check_text

    assert set(BLANK) == {chr(c) for c in range(0x110000) if chr(c).isspace()} | {"\ufeff"}
    for c in [*BLANK, "\u200b", "a", "\x00", "\ud7ff"]:
        in_schema = re.search(NONBLANK_PATTERN, c) is not None
        try:
            check_text(c)
            accepted = True
        except InputError:
            accepted = False
        assert in_schema == accepted, repr(c)
