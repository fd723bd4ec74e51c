"""The shipped default model (SmolLM2-135M-Instruct + the LoRA adapter in models/) on the ROSGPT
paper's example commands.

Asserts what the grammar guarantees (every constrained reply is valid and executable) and what the
paper's headline example must give; accuracy over many commands is a measurement (benchmarks/)."""

import sys

import pytest

from tests.conftest import REPO, need_eval_data


@pytest.fixture(scope="module")
def paper() -> list[str]:
    """The 15 commands the paper quotes, from the dev set (two of them are lines of the evaluation
    file, stored there by reference, so the evaluation data is needed)."""
    need_eval_data()
    sys.path.insert(0, str(REPO / "benchmarks"))
    import devset

    texts = [r["text"] for r in devset.load_dev() if r["source"] == "paper"]
    assert len(texts) == 15
    return texts


@pytest.fixture(scope="module")
def real(real_translator):
    return real_translator


@pytest.mark.slow
def test_paper_commands_constrained_always_valid(real, paper):
    from rosgpt_local.sim.executor import execute_plan

    for text in paper:
        r = real.translate(text)
        assert r.valid, (text, r.raw)
        real.compiled.validate_wire(r.commands)
        assert all(s.status != "rejected" for s in execute_plan(r.commands).steps)
        print(f"{r.latency_ms:6.0f} ms  {text}\n          {r.commands}")


@pytest.mark.slow
def test_default_is_the_tuned_model(real):
    assert real.backend.spec.name == "smollm2-135m-rosgpt" and real.backend.spec.adapter
    assert real.prompt == "short" and not real.few_shot


@pytest.mark.slow
def test_pizza_example_is_exactly_the_rotate(real, paper):
    r = real.translate(next(t for t in paper if "pizza" in t))   # 60 degrees clockwise at 10 degrees/s
    assert r.commands == [{"action": "rotate", "params": {"is_clockwise": True, "angle": 60,
                                                           "angular_velocity": 10, "unit": "degrees"}}]


@pytest.mark.slow
def test_free_mode_status_agrees_with_the_grammar(real, paper):
    """Free replies are classified by parsing them; check that against the grammar directly."""
    from pydantic import ValidationError

    from rosgpt_local.parsing import _first_json

    for text in paper[:5]:
        r = real.translate(text, mode="free")
        grammatical = True
        for raw in r.raw:   # one reply per clause
            try:
                value = _first_json(raw)
                real.compiled.validate_decoded(value if isinstance(value, list) else [value])
            except (ValueError, ValidationError):
                grammatical = False
        assert (r.status == "valid") == grammatical, (text, r.raw, r.status)


@pytest.fixture(scope="module", params=["uav", "robotic_arm"])
def robot_model(request, robot_translators):
    return robot_translators(request.param)


@pytest.mark.slow
def test_each_robot_runs_its_own_tuned_model_and_every_reply_is_its_commands(robot_model):
    """The UAV and the arm default to their own adapters; on the dev set's own rows (ours, so
    their texts are in the repository) every constrained reply is valid and its simulator runs it."""
    sys.path.insert(0, str(REPO / "benchmarks"))
    import robot_devsets
    from metrics import exact_match

    from rosgpt_local.sim.simulate import simulate

    tr = robot_model
    name = tr.ontology.name
    assert tr.backend.spec.name == f"smollm2-135m-rosgpt-{'uav' if name == 'uav' else 'arm'}"
    assert tr.backend.spec.adapter and tr.prompt == "short" and not tr.few_shot
    own = [(t, g) for t, g, _ in robot_devsets.ROBOTS[name][2]]
    exact = 0
    for text, gold in own:
        r = tr.translate(text)
        assert r.valid, (text, r.raw)
        tr.compiled.validate_wire(r.commands)
        report = simulate(r.commands, tr.ontology)
        # every valid command reaches the simulator, and none is rejected as a command; the world may
        # still refuse a goal (a point outside the UAV's geofence, as "(37.77, -122.42)" is)
        assert len(report.steps) == len(r.commands), (text, report.steps)
        bad = [s for s in report.steps if s.status == "rejected" and "outside the geofence" not in s.message]
        assert not bad, (text, bad)
        exact += exact_match(r.commands, {"gold": gold})
    floor = ROBOT_OWN_FLOOR[name]
    assert exact >= floor, f"{exact}/{len(own)} exact, floor {floor}"


@pytest.mark.slow
def test_a_robot_on_the_served_robots_weights_answers_as_its_own_model(real, robot_model):
    """A server's other robot (``load_backend(share=...)``): the UAV's or the arm's adapter applied
    at run time over the ground model's weights, with no fp32 weights of its own, gives the
    answers its own merged model gives, on its dev set's own rows (the first four)."""
    sys.path.insert(0, str(REPO / "benchmarks"))
    import robot_devsets

    from rosgpt_local import Translator

    name = robot_model.ontology.name
    shared = Translator(name, share=real.backend)
    lean, base = shared.backend.fp32.module, real.backend.fp32.module
    assert lean.low_rank and shared.backend.head is real.backend.head
    mine, theirs = lean.layers[5][2][3].parts[0], base.layers[5][2][3].parts[0]  # a down_proj weight
    assert mine.data_ptr() == theirs.data_ptr()
    for text, _, _ in robot_devsets.ROBOTS[name][2][:4]:
        assert shared.translate(text).raw == robot_model.translate(text).raw, text


# The shipped models on their dev sets' own rows (results/robots_accuracy.json, AMD EPYC): the UAV 24
# of 25, the arm 19 of 20 (its v2 model; v1 got 17). The floors sit two rows under: a model or
# engine change that loses accuracy fails in CI, not only in REPORT.md.
ROBOT_OWN_FLOOR = {"uav": 22, "robotic_arm": 17}


@pytest.mark.slow
def test_the_lean_int8_decoder_equals_transformers_int8_blocks(real, lean_attention):
    """On SmolLM2 the fast engine's int8 drafter (backends/lean_llama.py: fused products, its own
    cache and attention) gives the hidden states of transformers' blocks with Int8Linear layers
    bit for bit, in multi-token and one-token passes, at this CPU's activation width, once both
    attend with the same function. With transformers' own attention a last-bit difference
    becomes an activation level now and then, and the two part by the int8 error itself (on an
    Intel Xeon with VNNI: 0.58 in a one-token pass, which failed this test's old 1e-4 bound;
    int8.py): the float64 test below holds the attention to transformers'."""
    import torch
    from transformers import DynamicCache

    from rosgpt_local.backends.int8 import int8_copy
    from rosgpt_local.backends.lean_llama import KV, LeanLlama
    from rosgpt_local.prompt import build_messages

    b = real.backend
    body = b.model.get_decoder()  # transformers' blocks (the engine itself runs its own)
    hf, lean = lean_attention(int8_copy(body)), LeanLlama(b.model, int8=True)
    for text in ("Please roll ahead by exactly 3 meters.", "go 1 meter ahead", "Spin left a quarter turn, then head to the garage."):
        prefix, suffix = b.split_prompt(build_messages(real.ontology, text, real.few_shot, real.prompt))
        reply = b.generate(prefix, suffix, real.constraint).token_ids
        chunks = [suffix, reply[:5], reply[5:6], reply[6:7], reply[7:]]
        with torch.inference_mode():
            cache = DynamicCache()
            body(input_ids=torch.tensor([prefix]), cache=cache, use_cache=True)  # the fp32 prefix, as the engine
            kv = KV.from_dynamic(cache)
            for ids in chunks:
                w = hf(input_ids=torch.tensor([ids]), cache=cache, use_cache=True).last_hidden_state[0]
                g = lean(ids, kv)
                assert torch.equal(g, w), (text, len(ids), float((g - w).abs().max()))


@pytest.mark.slow
def test_the_lean_attention_is_transformers_attention_in_float64(real):
    """The attention the int8 test shares (``lean_llama.attend``) against transformers' sdpa
    call: in float64, where the order of the sums shows only at ~1e-16 relative, the lean decoder
    and transformers' blocks agree in every pass, one-token ones included."""
    import copy

    import torch
    from transformers import DynamicCache

    from rosgpt_local.backends.lean_llama import KV, LeanLlama
    from rosgpt_local.prompt import build_messages

    b = real.backend
    model = copy.deepcopy(b.model).double()
    body, lean = model.get_decoder(), LeanLlama(model)
    prefix, suffix = b.split_prompt(build_messages(real.ontology, "turn right, then go 2 meters forward", real.few_shot, real.prompt))
    reply = b.generate(prefix, suffix, real.constraint).token_ids
    with torch.inference_mode():
        cache = DynamicCache()
        body(input_ids=torch.tensor([prefix]), cache=cache, use_cache=True)
        kv = KV.from_dynamic(cache)
        for ids in (suffix, reply[:4], reply[4:5], reply[5:6], reply[6:]):
            w = body(input_ids=torch.tensor([ids]), cache=cache, use_cache=True).last_hidden_state[0]
            g = lean(ids, kv)
            assert g.dtype == torch.float64
            torch.testing.assert_close(g, w, rtol=0, atol=1e-9 * float(w.abs().max()))


@pytest.mark.slow
def test_the_int8_products_stay_inside_the_rounding_bound_on_the_models_own_activations(real):
    """The int8 copy's fused q/k/v products on the normed hidden states the model feeds them for
    a real command, at this CPU's activation width (the one ``activation_bits`` picked): inside
    ``int8.rounding_bound``, so nothing saturates on real weights either."""
    import torch

    from rosgpt_local.backends.int8 import activation_bits, rounding_bound
    from rosgpt_local.backends.lean_llama import LeanLlama
    from rosgpt_local.prompt import build_messages

    b = real.backend
    lean = LeanLlama(b.model, int8=True)
    prefix, suffix = b.split_prompt(build_messages(real.ontology, "reverse 3 meters and rotate 90 degrees", real.few_shot, real.prompt))
    with torch.inference_mode():
        out = b.model.get_decoder()(input_ids=torch.tensor([prefix + suffix]), output_hidden_states=True)
        for li in (0, 14, 29):
            layer = b.model.get_decoder().layers[li]
            x = layer.input_layernorm(out.hidden_states[li][0, -len(suffix):])
            a = layer.self_attn
            w = torch.cat([a.q_proj.weight, a.k_proj.weight, a.v_proj.weight])
            qkv = lean.layers[li][2][0]
            assert qkv.bits == activation_bits()
            err, bound = (qkv(x) - x @ w.t()).abs(), rounding_bound(w, x, qkv.bits)
            assert bool((err <= bound).all()), (li, float((err - bound).max()))


@pytest.mark.slow
def test_the_smoothed_int8_copy_is_closer_to_fp32_than_the_plain_one(real):
    """The Translator calibrates the engine on its ontology's examples, and the int8 copy it
    builds (smoothed: lean_llama.smoothed) has a smaller logit error than the same copy without
    smoothing, teacher-forced on the fp32 model's own reply to our own command."""
    import torch

    from rosgpt_local.backends.lean_llama import LeanLlama
    from rosgpt_local.prompt import build_messages

    b = real.backend
    real.translate("go to the kitchen")
    real.translate("turn right")  # the second command builds the int8 copy
    assert len(b.builder.runs) == len(real.ontology.examples)
    # the engine's fp32 model: its own LeanLlama, or transformers' on the first run ever (the
    # ready copy not written yet), whose weights an fp32 LeanLlama then runs
    fp32 = b.fp32.module if b.fp32.lean else LeanLlama(b.model)
    prefix, suffix = b.split_prompt(build_messages(real.ontology, "Spin left a quarter turn, then head to the garage.",
                                                   real.few_shot, real.prompt))
    reply = b.generate(prefix, suffix, real.constraint).token_ids
    assert len(reply) > 10
    with torch.inference_mode():
        kv = fp32.new_kv(len(prefix))
        fp32(prefix, kv)

        def logits(body):
            return body(suffix + reply, kv.clone())[len(suffix) - 1 : -1] @ b.head.t()

        want = logits(fp32)
        smooth = (logits(b.int8.module) - want).abs().mean()
        plain = (logits(LeanLlama(fp32, int8=True)) - want).abs().mean()
    assert smooth < 0.8 * plain, (float(smooth), float(plain))


@pytest.fixture(scope="module")
def own_ground_rows() -> list[dict]:
    """A fixed subset of the ground dev set: its first 24 rows of our own (their text is in the
    repository, so no evaluation data is needed)."""
    sys.path.insert(0, str(REPO / "benchmarks"))
    import devset

    rows = [r for r in devset.load_dev() if r["source"] == "own"][:24]
    assert len(rows) == 24
    return rows


@pytest.mark.slow
def test_the_default_engine_answers_as_the_fp32_loop_on_the_shipped_model(real, own_ground_rows):
    """The default engine (int8 drafts, the margin gate on, fp32 checks) against the plain fp32
    loop on the real tuned model: the same commands on every row (REPORT.md's claim, in CI)."""
    from rosgpt_local import Translator

    loop = Translator(engine="loop")
    rows = own_ground_rows[:12]  # the loop costs ~2 s a row here: half the accuracy subset, for CI time
    differ = [r["text"] for r in rows if real.translate(r["text"]).commands != loop.translate(r["text"]).commands]
    assert not differ, differ


# The shipped ground model gets 24 of these 24 rows (results/bench_full.json, AMD EPYC). The floor sits
# two rows under, so a model or engine change that loses accuracy fails here, not only in REPORT.md.
GROUND_OWN_FLOOR = 22


@pytest.mark.slow
def test_the_shipped_ground_model_keeps_its_accuracy_on_a_fixed_subset(real, own_ground_rows):
    sys.path.insert(0, str(REPO / "benchmarks"))
    from metrics import exact_match

    exact = sum(exact_match(real.translate(r["text"]).commands, r) for r in own_ground_rows)
    assert exact >= GROUND_OWN_FLOOR, f"{exact}/{len(own_ground_rows)} exact, floor {GROUND_OWN_FLOOR}"
