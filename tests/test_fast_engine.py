"""The fast engine against the loop it replaces, on tiny random models (float64, so that a batched
forward pass and a one-token one cannot round an argmax differently)."""

import pytest
import torch
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rosgpt_local import InputError, Translator
from rosgpt_local.prompt import build_messages
from conftest import make_tiny_model

PROBES = ("turn left and move forward 2 meters", "go to the kitchen", "rotate 90 degrees")
texts = st.text(alphabet=st.characters(codec="utf-8", categories=("L", "N", "P", "Zs")), min_size=1,
                max_size=60).filter(lambda s: s.strip())


def _double(backend):
    """The backend's fp32 model in float64: transformers' model for the loop (and the fast engine
    with ``lean=False``), the fast engine's own ``LeanLlama`` otherwise (what it runs by default)."""
    from rosgpt_local.backends.body import Body
    from rosgpt_local.backends.lean_llama import LeanLlama

    fp32 = getattr(backend, "fp32", None)
    if fp32 is not None and fp32.lean:
        backend.fp32 = Body(LeanLlama(_with_weights(fp32.module, lambda w: w.double())))
        backend.head = backend.fp32.module.head
    else:
        backend.model.double()
        if fp32 is not None:
            backend.head = backend.model.get_output_embeddings().weight.detach()
            backend.fp32 = Body(backend.model.get_decoder())
    getattr(backend, "prefixes", getattr(backend, "_prefix_caches", None)).clear()
    return backend


def _with_weights(lean, change):
    """What ``LeanLlama`` builds from: ``lean``'s config, each of its weights through ``change``."""
    from rosgpt_local.backends.lean_llama import Weights

    return Weights(lean.config, {k: change(v) for k, v in lean.state_dict().items()})


def _talkative(tokenizer, path):
    """A tiny model whose head gives every token with "]" a logit of 0: random weights otherwise
    mostly close the list at once ("[]"), which would leave the comparisons nothing to compare."""
    from transformers import LlamaForCausalLM

    model = LlamaForCausalLM.from_pretrained(path)
    model.config.tie_word_embeddings = False
    head = torch.nn.Linear(model.config.hidden_size, model.config.vocab_size, bias=False)
    head.weight.data = model.get_output_embeddings().weight.detach().clone()
    head.weight.data[[i for i in range(len(tokenizer)) if "]" in tokenizer.decode([i])]] = 0
    model.lm_head = head
    model.save_pretrained(path)
    return path


@pytest.fixture(scope="module")
def engines(smollm2_tokenizer, tmp_path_factory):
    """For two seeds whose models write long replies: the loop, the fast engine without jumps,
    with jumps, and with jumps but no draft."""
    from rosgpt_local.backends.fast_backend import FastBackend
    from rosgpt_local.backends.transformers_backend import TransformersBackend
    from rosgpt_local.registry import resolve_model

    out = []
    for seed in range(4, 60):
        d = _talkative(smollm2_tokenizer, make_tiny_model(smollm2_tokenizer, tmp_path_factory.mktemp(f"t{seed}"), seed))
        spec = resolve_model(str(d))
        loop = _double(TransformersBackend(spec))
        if sum(len(_generate(loop, t)[0].token_ids) > 30 for t in PROBES) < 2:
            continue
        out.append({"loop": loop,
                    "nojump": _double(FastBackend(spec, jump=False)),
                    "jump": _double(FastBackend(spec)),
                    "jump-transformers": _double(FastBackend(spec, lean=False)),
                    "jump-nodraft": _double(FastBackend(spec, draft=False)),
                    "verify-close": _noisy_drafter(_double(FastBackend(spec)), 0.02),
                    "verify-far": _noisy_drafter(_double(FastBackend(spec)), 0.2)})
        if len(out) == 2:
            return out
    pytest.fail("no tiny model among 56 seeds writes replies longer than '[]'")


LENGTHS: list[int] = []


def _noisy_drafter(backend, noise: float):
    """The verify engine with a drafter that often disagrees: a float64 copy of the blocks with
    noise on every weight (the shipped drafter is an int8 copy, whose kernels take float32 only)."""
    from rosgpt_local.backends.body import Body
    from rosgpt_local.backends.lean_llama import LeanLlama

    g = torch.Generator().manual_seed(0)
    noisy = lambda p: p + noise * p.std() * torch.randn(p.shape, generator=g, dtype=p.dtype)  # noqa: E731
    backend.int8 = Body(LeanLlama(_with_weights(backend.fp32.module, noisy)))
    backend.verify = True
    backend.verify_margin = None  # check every reply ("fast-exact"); the gate has its own test
    return backend


def _generate(backend, text, ontology=None):
    tr = Translator(ontology, backend=backend, segment=False, few_shot=False)
    prefix, suffix = backend.split_prompt(build_messages(tr.ontology, text, tr.few_shot, tr.prompt))
    return backend.generate(prefix, suffix, tr.constraint), tr


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=texts, seed=st.integers(0, 1))
def test_without_jumps_the_fast_engine_chooses_exactly_as_the_loop(engines, text, seed):
    """Draft-and-verify, cached masks and the head over allowed rows change no greedy choice."""
    ref, _ = _generate(engines[seed]["loop"], text)
    got, _ = _generate(engines[seed]["nojump"], text)
    assert got.token_ids == ref.token_ids and got.finished == ref.finished
    LENGTHS.append(len(ref.token_ids))


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=texts, seed=st.integers(0, 1))
def test_a_verified_draft_answers_exactly_as_the_checking_model(engines, text, seed):
    """Whatever the drafter writes, the reply is the checking model's own greedy reply."""
    want, _ = _generate(engines[seed]["jump"], text)
    for drafter in ("verify-close", "verify-far"):
        got, _ = _generate(engines[seed][drafter], text)
        assert got.token_ids == want.token_ids and got.finished == want.finished


def test_both_paths_of_the_check_were_taken(engines):
    """The equality above held on both paths: a close drafter (noise 2 %) is confirmed, a far one
    (20 %) is overruled and the checking model decodes on by itself."""
    for drafter, want_rejected in (("verify-close", False), ("verify-far", True)):
        b = engines[0][drafter]
        before = dict(b.stats)
        for text in PROBES + ("move back 3 feet", "go to the office then turn right", "hello"):
            assert _generate(b, text)[0].token_ids == _generate(engines[0]["jump"], text)[0].token_ids
        verifies = b.stats["verifies"] - before["verifies"]
        rejected = b.stats["verify_rejected"] - before["verify_rejected"]
        assert verifies == 6 and rejected == (verifies if want_rejected else 0), (drafter, rejected)


def test_the_comparison_saw_long_replies():
    """The loop-equivalence test above compared real replies, not just "[]"."""
    assert LENGTHS and sum(n > 30 for n in LENGTHS) >= len(LENGTHS) / 4, LENGTHS


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=texts, seed=st.integers(0, 1))
def test_the_engine_answers_alike_on_its_own_decoder_and_on_transformers(engines, text, seed):
    """By default the fast engine loads the weights itself and runs ``LeanLlama`` (no
    transformers on the cold start); with ``lean=False``, transformers' model. Same replies."""
    from rosgpt_local.backends.lean_llama import LeanLlama

    own, theirs = engines[seed]["jump"], engines[seed]["jump-transformers"]
    assert isinstance(own.fp32.module, LeanLlama) and not isinstance(theirs.fp32.module, LeanLlama)
    a, _ = _generate(own, text)
    b, _ = _generate(theirs, text)
    assert a.token_ids == b.token_ids and a.finished == b.finished


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=texts, seed=st.integers(0, 1))
def test_drafting_is_lossless(engines, text, seed):
    """Verifying drafts in one pass keeps exactly the tokens one-choice-per-pass decoding keeps."""
    a, _ = _generate(engines[seed]["jump"], text)
    b, _ = _generate(engines[seed]["jump-nodraft"], text)
    assert a.token_ids == b.token_ids


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=texts, seed=st.integers(0, 1))
def test_jumps_emit_only_what_the_grammar_allows_and_the_reply_validates(engines, text, seed):
    gen, tr = _generate(engines[seed]["jump"], text)
    index = tr.constraint.index
    state = index.get_initial_state()
    for t in gen.token_ids:
        assert t in index.get_allowed_tokens(state), (t, gen.text)
        state = index.get_next_state(state, t)
    assert gen.finished and index.is_final_state(state)
    r = tr.translate(text)
    assert r.valid, (text, r.raw)
    tr.compiled.validate_decoded(r.decoded)


def test_cached_masks_equal_the_index_and_jumps_are_forced_text(engines):
    b = engines[0]["jump"]
    walk = Translator(backend=b).constraint
    # every state a well-formed reply passes through (random weights rarely write one)
    reply = ('[{"action":"move","direction":"forward","distance":"2 meters","duration":null,"speed":null},'
             '{"action":"rotate","direction":"left","angle":"90 degrees","duration":null,"speed":null},'
             '{"action":"go_to_goal","place":"kitchen"}]')
    state, states = walk.initial, []
    for t in b.tokenizer(reply, add_special_tokens=False)["input_ids"]:
        states.append(state)
        state = walk.next_state(state, t)
    assert walk.index.is_final_state(state)
    jumped = 0
    for state in states:
        info = walk.info(state)
        index_allowed = {a for a in walk.index.get_allowed_tokens(state) if a < b.vocab_size}
        assert set(info.allowed.tolist()) == index_allowed
        assert info.allowed.tolist() == sorted(index_allowed)
        # every character a jump writes is the only one the grammar allows at that point
        s = state
        for ch in b.tokenizer.decode(list(info.jump)):
            allowed = walk.index.get_allowed_tokens(s)
            assert {walk._first[a] for a in allowed} == {ch}, (ch, b.tokenizer.decode(list(info.jump)))
            s = walk.index.get_next_state(s, walk._char_token[ch])
        jumped += len(info.jump)
    assert jumped > 10   # key names and separators were jumped, not asked of the model


def test_the_fast_engine_asks_the_model_far_less_often(engines):
    b = engines[0]["jump"]
    before = dict(b.stats)
    gen, _ = _generate(b, "turn left then move forward 2 meters")
    forwards = b.stats["forwards"] - before["forwards"]
    assert forwards < len(gen.token_ids) / 2, (forwards, len(gen.token_ids))


def test_free_decoding_matches_the_loop(engines):
    for seed in (0, 1):
        tr_loop = Translator(backend=engines[seed]["loop"], segment=False, mode="free")
        tr_fast = Translator(backend=engines[seed]["jump"], segment=False, mode="free")
        for text in ("turn left", "go to the kitchen and stop"):
            assert tr_fast.translate(text).raw == tr_loop.translate(text).raw


def test_an_unknown_engine_is_refused_before_any_model_loads():
    with pytest.raises(InputError, match="unknown engine 'turbo'; allowed: fast, fast-exact, fast-fp32, fast-int8, loop"):
        Translator(model="no-such-model-either", engine="turbo")


@pytest.mark.parametrize("engine", ["fast", "fast-exact", "fast-int8"])
def test_int8_engines_run_and_stay_inside_the_grammar(tiny_model_dir, engine):
    from rosgpt_local.backends import load_backend
    from rosgpt_local.backends.int8 import Int8Linear, Int8Matrix
    from rosgpt_local.backends.lean_llama import LeanLlama
    from rosgpt_local.registry import resolve_model

    b = load_backend(resolve_model(str(tiny_model_dir)), engine)
    assert b.engine == engine
    tr = Translator(backend=b)
    r = tr.translate("go to the kitchen")
    if engine != "fast-int8":   # the drafter is built at the second command, not for a one-shot run
        assert b.int8 is None and b.stats["verifies"] == 0
        tr.translate("turn right")
        assert b.stats["verifies"] + b.stats["verify_skipped"] == 1
        assert b.last_margin is not None
        assert b.last_verdict is not None and b.last_verdict.check == (b.stats["verifies"] == 1)
    # The tiny model is a plain Llama: the lean decoder with int8 products drafts.
    int8, fp32 = b.int8.module, b.fp32.module
    assert isinstance(int8, LeanLlama)
    assert all(isinstance(m, Int8Matrix) for _, _, mats in int8.layers for m in mats)
    # The fp32 blocks stay fp32 (they compute the prompt prefix and check); the copy shares the rest.
    assert isinstance(fp32, LeanLlama) and not fp32.int8 and fp32.embed.dtype == torch.float32
    assert not any(isinstance(m, (Int8Matrix, Int8Linear)) for _, _, mats in fp32.layers for m in mats)
    assert int8.embed.data_ptr() == fp32.embed.data_ptr()
    # ... and keeps no fp32 product weights once they are quantised (they were ~430 MB held for nothing)
    assert not [k for k in int8.state_dict() if k.endswith("_proj.weight")]
    assert "model.layers.0.input_layernorm.weight" in int8.state_dict()
    # The Translator calibrated it on the ontology's examples: the int8 copy is smoothed (its
    # norms' weights took the scales), while the fp32 model's own are as loaded.
    assert len(b.builder.runs) == len(tr.ontology.examples)
    assert not torch.equal(int8.layers[0][0], fp32.layers[0][0])
    assert fp32.layers[0][0].data_ptr() == fp32.state_dict()["model.layers.0.input_layernorm.weight"].data_ptr()
    r = tr.translate("rotate 90 degrees to the left")
    assert r.valid and r.status == "valid"


def test_without_a_translator_the_int8_copy_is_not_smoothed(tiny_model_dir):
    """Nothing calibrated it (a backend used on its own): the int8 copy quantises the weights
    as they are, with the fp32 model's norms."""
    from rosgpt_local.backends.fast_backend import FastBackend
    from rosgpt_local.registry import resolve_model

    b = FastBackend(resolve_model(str(tiny_model_dir)), quantize="int8")
    fp32 = b.fp32.module
    assert b.builder.runs == [] and b.builder.smoothed(fp32, b.prefixes) is fp32
    assert torch.equal(b._quantized().module.layers[0][0], fp32.layers[0][0])
    b.calibrate([([1, 2], [])])  # a run with no tokens after its prefix calibrates nothing
    assert b.builder.runs == []


def test_on_transformers_model_the_int8_copy_is_smoothed_alike(tiny_model_dir, monkeypatch):
    """The first run ever has no ready copy to read, so the engine runs transformers' model;
    its int8 copy is calibrated and smoothed all the same, to the copy a later run builds."""
    from rosgpt_local.backends import lean_load, load_backend
    from rosgpt_local.backends.lean_llama import LeanLlama
    from rosgpt_local.registry import resolve_model

    spec = resolve_model(str(tiny_model_dir))
    own = load_backend(spec, "fast-int8")
    Translator(backend=own).translate("go to the kitchen")
    monkeypatch.setattr(lean_load, "load", lambda d: None)
    theirs = load_backend(spec, "fast-int8")
    Translator(backend=theirs).translate("go to the kitchen")
    assert isinstance(own.fp32.module, LeanLlama) and not isinstance(theirs.fp32.module, LeanLlama)
    assert not torch.equal(theirs.int8.module.layers[0][0], theirs.model.model.layers[0].input_layernorm.weight)
    pairs = zip(own.int8.module.layers, theirs.int8.module.layers, strict=True)
    for (a_in, a_post, _), (b_in, b_post, _) in pairs:
        torch.testing.assert_close(b_in, a_in, rtol=1e-5, atol=0)
        torch.testing.assert_close(b_post, a_post, rtol=1e-5, atol=0)


def test_the_calibration_is_measured_once_and_kept_in_the_disk_cache(tiny_model_dir):
    """The activations' maxima the smoothing needs are cached under the model file and the
    calibration's tokens; a damaged entry is measured afresh and replaced."""
    import io

    from rosgpt_local import cache as disk_cache
    from rosgpt_local.backends import load_backend
    from rosgpt_local.registry import resolve_model

    b = load_backend(resolve_model(str(tiny_model_dir)), "fast-int8")
    tr = Translator(backend=b)
    tr.translate("go to the kitchen")
    path = b.builder.maxima_path()
    assert path is not None and path.exists()
    fp32 = b.fp32.module
    runs = [(t, b.prefixes.get(p, b.fp32.prefill).clone()) for p, t in b.builder.runs]
    with torch.inference_mode():
        fresh = fp32.input_maxima(runs)
    kept = torch.load(io.BytesIO(disk_cache.read_checked(path)), weights_only=True)
    assert all(torch.equal(x, y) for a, c in zip(kept, fresh, strict=True) for x, y in zip(a, c, strict=True))
    path.write_bytes(b"not a tensor file")
    again = b.builder.smoothed(fp32, b.prefixes)
    assert torch.equal(again.state_dict()["model.layers.0.input_layernorm.weight"], b.int8.module.layers[0][0])
    rewritten = torch.load(io.BytesIO(disk_cache.read_checked(path)), weights_only=True)
    assert rewritten[0][0].shape == fresh[0][0].shape
    b.calibrate([([1, 2], [3, 4])])
    assert b.builder.maxima_path() != path  # other tokens, another entry


def test_the_int8_copy_starts_from_the_fp32_prefix_cache(tiny_model_dir):
    """The int8 copy's cache of the prompt prefix holds the fp32 model's keys and values (a copy:
    decoding appends to each cache on its own)."""
    from rosgpt_local.backends import load_backend
    from rosgpt_local.registry import resolve_model

    b = load_backend(resolve_model(str(tiny_model_dir)), "fast-int8")
    tr = Translator(backend=b)
    tr.translate("go to the kitchen")
    prefix, _ = b.split_prompt(build_messages(tr.ontology, "x", tr.few_shot, tr.prompt))
    fp32, int8 = b.prefixes[tuple(prefix)], b.int8_prefixes[tuple(prefix)]
    assert fp32.get_seq_length() == int8.get_seq_length() == len(prefix)
    n = len(prefix)
    for a, b_, k, v in zip(fp32.k, fp32.v, int8.k, int8.v, strict=True):  # both the engine's own KV
        assert torch.equal(a[:, :n], k[:, :n]) and torch.equal(b_[:, :n], v[:, :n])
        assert a.data_ptr() != k.data_ptr()


@pytest.mark.parametrize("text", PROBES)
def test_the_margin_gate_checks_exactly_the_replies_with_a_close_choice(engines, text):
    """A reply whose smallest margin is m stands at verify_margin = m (the drafter's reply) and is
    checked just above it, as above every choice's margin or with None (as fast-exact does): a
    checked reply is the checking model's."""
    b = engines[0]["verify-far"]
    want, _ = _generate(engines[0]["jump"], text)
    try:
        b.verify_margin = None
        assert _generate(b, text)[0].token_ids == want.token_ids
        m = b.last_margin
        assert m is not None and m >= 0
        b.verify_margin = m
        before = dict(b.stats)
        stood, _ = _generate(b, text)
        assert (b.stats["verify_skipped"] - before["verify_skipped"], b.stats["verifies"] - before["verifies"]) == (1, 0)
        b.verify_margin = m + 1e-6
        before = dict(b.stats)
        checked, _ = _generate(b, text)
        assert (b.stats["verify_skipped"] - before["verify_skipped"], b.stats["verifies"] - before["verifies"]) == (0, 1)
        assert checked.token_ids == want.token_ids
        b.verify_margin = 1e9
        before = dict(b.stats)
        checked, _ = _generate(b, text)
        assert (b.stats["verify_skipped"] - before["verify_skipped"], b.stats["verifies"] - before["verifies"]) == (0, 1)
        assert checked.token_ids == want.token_ids
        if stood.token_ids != want.token_ids:
            DRAFT_DIFFERED.append(text)
    finally:
        b.verify_margin = None


DRAFT_DIFFERED: list[str] = []


def test_the_gate_checks_a_reply_with_any_close_choice(tiny_model_dir):
    """The fp32 model checks an int8 reply with any choice (or the choice to end) won by less
    than the margin, every reply without a margin or when the budget cut it off, and none whose
    every choice was wide."""
    from rosgpt_local.backends.check_gate import CheckGate
    from rosgpt_local.backends.fast_backend import FastBackend
    from rosgpt_local.registry import resolve_model

    gate = CheckGate(3.0)
    close = [(0, True, None), (1, False, 5.0), (2, False, 0.5), (3, False, 4.0)]
    wide = [(0, True, None), (1, False, 5.0), (2, False, 3.0), (3, False, 4.0)]
    assert gate.decide(True, close, None, None).check
    assert gate.decide(True, close, None, None).smallest == 0.5
    assert not gate.decide(True, wide, None, None).check
    assert gate.decide(False, wide, None, None).check  # cut off by the budget
    assert gate.decide(True, wide, 7, 1.0).check  # the choice to end was close
    assert gate.decide(True, wide, 7, None).check  # ... or has no margin
    assert not gate.decide(True, wide, 7, 9.0).check
    assert gate.decide(True, [(1, False, None)], None, None).check  # a choice with no margin
    assert CheckGate(None).decide(True, wide, 7, 9.0).check
    # the engine's own gate is the one its margin names
    b = FastBackend(resolve_model(str(tiny_model_dir)), verify=True, verify_margin=3.0)
    assert b.gate.margin == b.verify_margin == 3.0 and b.engine == "fast"
    b.verify_margin = None
    assert b.gate.margin is None


def test_the_gate_test_saw_a_draft_the_check_would_overrule():
    """The far drafter's own reply differed from the checker's at least once above, so letting a
    reply stand was a real choice, not one that could only ever agree."""
    assert DRAFT_DIFFERED


def test_token_texts_equal_decoding_each_id(smollm2_tokenizer):
    from rosgpt_local.backends.grammar_walk import token_texts

    tok = smollm2_tokenizer
    fast = token_texts(tok, len(tok))
    slow = tok.batch_decode([[i] for i in range(len(tok))], skip_special_tokens=False,
                            clean_up_tokenization_spaces=False)
    assert fast == slow


def test_token_texts_are_cached_under_the_tokenizer_file_and_a_damaged_entry_is_remade(
        smollm2_tokenizer, tmp_path, monkeypatch):
    from rosgpt_local.backends import grammar_walk
    from rosgpt_local.backends.grammar_walk import cached_token_texts, token_texts

    monkeypatch.setenv("ROSGPT_LOCAL_CACHE", str(tmp_path / "cache"))
    tok, source = smollm2_tokenizer, tmp_path / "tokenizer.json"
    source.write_text("{}", encoding="utf-8")  # only its identity is read
    want = token_texts(tok, len(tok))
    assert cached_token_texts(tok, len(tok), source) == want
    (entry,) = (tmp_path / "cache" / "index").glob("texts-*.json")
    entry.write_bytes(entry.read_bytes()[:-40])  # truncated: found, not used, remade
    assert cached_token_texts(tok, len(tok), source) == want
    with monkeypatch.context() as m:  # read back whole: nothing computed
        m.setattr(grammar_walk, "token_texts", lambda *a: pytest.fail("computed, not read from the cache"))
        assert cached_token_texts(tok, len(tok), source) == want
    source.write_text("{ }", encoding="utf-8")  # another file: another entry
    assert cached_token_texts(tok, len(tok), source) == want
    assert len(list((tmp_path / "cache" / "index").glob("texts-*.json"))) == 2
    assert cached_token_texts(tok, len(tok), None) == want  # not read from a file: computed


def test_the_merged_adapter_is_cached_and_an_altered_adapter_is_still_refused(tmp_path, monkeypatch):
    """The cached merged copy is keyed by the adapter file: change the file and it is merged (and
    its sha256 checked) again."""
    import shutil
    from dataclasses import replace

    from rosgpt_local import ModelError
    from rosgpt_local.backends.transformers_backend import _gguf_cache_dir, _load_merged
    from rosgpt_local.registry import resolve_model

    spec = resolve_model(None)
    base = _gguf_cache_dir(spec)   # the real cache's dequantised base, if there (saves ~18 s)
    monkeypatch.setenv("ROSGPT_LOCAL_CACHE", str(tmp_path / "cache"))
    if base is not None and (base / "config.json").exists():
        (tmp_path / "cache" / "models").mkdir(parents=True)
        (tmp_path / "cache" / "models" / base.name).symlink_to(base)
    adapter = tmp_path / "a.safetensors"
    shutil.copy(spec.adapter["path"], adapter)
    spec = replace(spec, adapter=dict(spec.adapter, path=str(adapter)))
    _, m1 = _load_merged(spec)
    merged = [p for p in (tmp_path / "cache" / "models").iterdir() if not p.name.startswith(".")]
    assert len(merged) == 2            # the dequantised base and the merged copy
    files_before = sorted(p.name for p in merged)
    _, m2 = _load_merged(spec)         # from the cache: nothing new written
    assert sorted(p.name for p in (tmp_path / "cache" / "models").iterdir() if not p.name.startswith(".")) == files_before
    w = "model.layers.0.self_attn.q_proj.weight"
    assert torch.equal(m1.state_dict()[w], m2.state_dict()[w])
    data = bytearray(adapter.read_bytes())
    data[-1] ^= 1
    adapter.write_bytes(bytes(data))
    with pytest.raises(ModelError, match="does not match its sha256"):
        _load_merged(spec)


def test_priming_seeds_drafts_from_the_examples_and_changes_no_answer(engines):
    """The Translator primes a drafting engine with the ontology's example replies; the drafts
    are then checked like any other, so a primed and an unprimed engine answer alike."""
    from rosgpt_local.backends.grammar_walk import GrammarWalk
    from rosgpt_local.prompt import render_steps

    b = engines[1]["jump-nodraft"]
    primed = Translator(backend=engines[1]["jump"])
    walk = primed.constraint
    assert walk.last_choice, "the examples seeded no draft"
    fresh = GrammarWalk(walk.index, b.tokenizer, b.vocab_size, b.eos_ids)
    replies = [render_steps(ex.steps) for ex in primed.ontology.examples]
    assert engines[1]["jump"].prime(fresh, replies) == len(fresh.last_choice) > 0
    assert engines[1]["jump"].prime(fresh, ["not json"]) == 0     # refused at once, seeds nothing
    for text in PROBES:
        assert _generate(engines[1]["jump"], text)[0].token_ids == _generate(b, text)[0].token_ids


def test_the_default_engine_gates_on_this_cpus_margin(tiny_model_dir):
    """The "fast" engine's margin is the one measured for the activation width this CPU's int8
    kernel gives (int8.activation_bits): every width has one, and "fast-exact" has none."""
    from rosgpt_local.backends import load_backend
    from rosgpt_local.backends.fast_backend import VERIFY_MARGINS, verify_margin
    from rosgpt_local.backends.int8 import BITS, activation_bits
    from rosgpt_local.registry import resolve_model

    assert set(VERIFY_MARGINS) == set(BITS)
    spec = resolve_model(str(tiny_model_dir))
    assert load_backend(spec, "fast").verify_margin == verify_margin() == VERIFY_MARGINS[activation_bits()]
    assert load_backend(spec, "fast-exact").verify_margin is None
