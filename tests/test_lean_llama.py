"""The lean Llama decoder and the int8 products against transformers' own, on the tiny model."""

import pytest
import torch

from rosgpt_local.backends.int8 import BITS, Int8Matrix, activation_bits, full_range, int8_copy, rounding_bound
from rosgpt_local.backends.lean_llama import KV, LeanLlama

PREFIX = list(range(300, 340))
CHUNKS = ([500], [501, 502, 503], list(range(600, 608)), [700])


@pytest.fixture(scope="module")
def tiny(tiny_model_dir):
    from transformers import LlamaForCausalLM

    return LlamaForCausalLM.from_pretrained(tiny_model_dir).eval()


def _hf_run(body, chunks, prefix=PREFIX, crop_after: int | None = None, prefix_body=None):
    """``body``'s hidden states over ``chunks`` after ``prefix``, fed by ``prefix_body`` (default
    ``body``; the fp32 blocks for an int8 one, as the engine and ``_lean_run`` do)."""
    from transformers import DynamicCache

    cache, outs = DynamicCache(), []
    with torch.inference_mode():
        (prefix_body or body)(input_ids=torch.tensor([prefix]), cache=cache, use_cache=True)
        for i, ids in enumerate(chunks):
            outs.append(body(input_ids=torch.tensor([ids]), cache=cache, use_cache=True).last_hidden_state[0])
            if i == crop_after:
                cache.crop(-(len(ids) - 1))
    return torch.cat(outs)


def _lean_run(lean, body, chunks, crop_after: int | None = None):
    from transformers import DynamicCache

    cache = DynamicCache()
    with torch.inference_mode():
        body(input_ids=torch.tensor([PREFIX]), cache=cache, use_cache=True)
        kv = KV.from_dynamic(cache)
        outs = []
        for i, ids in enumerate(chunks):
            outs.append(lean(ids, kv))
            if i == crop_after:
                kv.crop(-(len(ids) - 1))
    return torch.cat(outs), kv


@pytest.mark.parametrize("bits", BITS)
@pytest.mark.parametrize("crop_after", [None, 1, 2])
def test_the_int8_lean_decoder_computes_what_transformers_int8_blocks_do(tiny, lean_attention, crop_after, bits):
    """Fused q/k/v and gate/up products, the preallocated cache and grouped attention give the
    numbers of transformers' blocks with Int8Linear layers, bit for bit after every pass and every
    crop, at either activation width (8 bits saturates on AVX2 without VNNI, alike on both
    sides), once both attend with the same function (conftest.lean_attention: with transformers'
    own, a last-bit difference can become a quantisation step; the float64 tests below hold the
    attention to transformers')."""
    body = tiny.get_decoder()
    want = _hf_run(lean_attention(int8_copy(body, bits)), CHUNKS, crop_after=crop_after, prefix_body=body)
    got, kv = _lean_run(LeanLlama(tiny, int8=True, bits=bits), body, CHUNKS, crop_after=crop_after)
    assert torch.equal(got, want), float((got - want).abs().max())
    dropped = len(CHUNKS[crop_after]) - 1 if crop_after is not None else 0
    assert kv.get_seq_length() == len(PREFIX) + sum(map(len, CHUNKS)) - dropped


def test_the_float_lean_decoder_equals_transformers(tiny):
    got, _ = _lean_run(LeanLlama(tiny), tiny.get_decoder(), CHUNKS)
    torch.testing.assert_close(got, _hf_run(tiny.get_decoder(), CHUNKS), rtol=0, atol=1e-6)


def test_the_float64_lean_decoder_equals_transformers(tiny):
    import copy

    model = copy.deepcopy(tiny).double()
    got, _ = _lean_run(LeanLlama(model), model.get_decoder(), CHUNKS)
    want = _hf_run(model.get_decoder(), CHUNKS)
    assert got.dtype == torch.float64
    torch.testing.assert_close(got, want, rtol=0, atol=1e-12)


def test_the_cache_grows_crops_and_copies():
    kv = KV(layers=2, kv_heads=1, head_dim=2, capacity=2)
    kv.k[0][:, :2] = torch.tensor([[1.0, 1.0], [2.0, 2.0]])
    kv.n = 2
    kv.reserve(5)  # doubles past what is asked, and keeps what was there
    assert kv.k[0].shape[1] == 5 and torch.equal(kv.k[0][0, :2], torch.tensor([[1.0, 1.0], [2.0, 2.0]]))
    kv.crop(-1)
    assert kv.get_seq_length() == 1
    kv.crop(-5)
    assert kv.get_seq_length() == 0
    kv.n = 2
    kv.crop(1)
    assert kv.get_seq_length() == 1


def test_the_cache_copied_from_transformers_does_not_alias_it(tiny):
    from transformers import DynamicCache

    cache = DynamicCache()
    with torch.inference_mode():
        tiny.get_decoder()(input_ids=torch.tensor([PREFIX]), cache=cache, use_cache=True)
    kv = KV.from_dynamic(cache)
    layer = cache.layers[0]
    assert torch.equal(kv.k[0][:, : kv.n], layer.keys[0]) and torch.equal(kv.v[0][:, : kv.n], layer.values[0])
    kv.k[0].zero_()
    assert layer.keys.abs().sum() > 0


def test_only_plain_llama_models_are_taken(tiny):
    import copy

    assert LeanLlama.supports(tiny)
    biased = copy.deepcopy(tiny)
    biased.config.attention_bias = True
    assert not LeanLlama.supports(biased)
    with pytest.raises(ValueError, match="not a plain Llama model"):
        LeanLlama(biased)


def test_the_fast_engine_falls_back_to_transformers_blocks_for_other_models(tiny_model_dir):
    from rosgpt_local.backends.fast_backend import FastBackend
    from rosgpt_local.backends.int8 import Int8Linear
    from rosgpt_local.registry import resolve_model

    b = FastBackend(resolve_model(str(tiny_model_dir)), quantize="int8", lean=False)
    assert any(isinstance(m, Int8Linear) for m in b._quantized().module.modules())
    lean = FastBackend(resolve_model(str(tiny_model_dir)), quantize="int8")
    assert isinstance(lean._quantized().module, LeanLlama)


def test_the_int8_product_is_right_where_8_bit_pairs_would_saturate():
    """All activations at 255 and weights at 127: an AVX2 kernel without VNNI sums two such
    products in a saturating 16-bit lane, and 8-bit activations would come out at half the sum.
    ``Int8Matrix`` asks for 7 bits exactly where the kernel saturates, so it is right everywhere."""
    y = Int8Matrix(torch.ones(8, 64))(torch.ones(2, 64))
    torch.testing.assert_close(y, torch.full((2, 8), 64.0), rtol=0.02, atol=0)
    assert activation_bits() == (8 if full_range() else 7)


def _product_inputs():
    """A layer-like product (outlier channels, a common offset) and one whose 8-bit codes sit
    near 255 against weights near +-127, where adjacent pairs overflow a 16-bit lane."""
    g = torch.Generator().manual_seed(0)
    w, x = torch.randn(96, 64, generator=g) * 0.1, torch.randn(5, 64, generator=g) + 2.0
    x[:, 3] *= 8
    sign = torch.sign(torch.randn(96, 64, generator=g))
    yield "layer-like", w, x
    yield "near full range", sign * (0.5 + 0.5 * torch.rand(96, 64, generator=g)), 1 + 0.1 * torch.rand(5, 64, generator=g)


@pytest.mark.parametrize("bits", BITS)
def test_the_int8_product_stays_inside_the_rounding_bound_of_its_activation_width(bits):
    """Where the width does not saturate, the kernel's only error is the rounding of its two
    factors: inside ``rounding_bound``, under a tenth of the largest output. Where it does
    (8 bits on AVX2 without VNNI), pairs clipped in 16 bits land far outside it, which is why
    ``activation_bits`` picks 7 there."""
    exact = bits == 7 or full_range()
    for name, w, x in _product_inputs():
        want, bound = x @ w.t(), rounding_bound(w, x, bits)
        err = (Int8Matrix(w, bits)(x) - want).abs()
        assert float(bound.max()) < 0.1 * float(want.abs().max()), name  # a bound worth holding it to
        if exact or name == "near full range":
            assert bool((err <= bound).all()) == exact, (name, float((err - bound).max()))


def test_the_activation_width_is_checked():
    with pytest.raises(ValueError, match="activation bits must be one of"):
        Int8Matrix(torch.ones(2, 2), bits=6)
    assert Int8Matrix(torch.ones(2, 2)).bits == activation_bits()


def test_smoothing_keeps_the_fp32_function_and_moves_the_scales_into_the_weights(tiny):
    from rosgpt_local.backends.lean_llama import smoothed

    lean = LeanLlama(tiny)
    kv = lean.new_kv(len(PREFIX))
    lean(PREFIX, kv)
    maxima = lean.input_maxima([(list(range(500, 520)), kv.clone()), ([9, 10], kv.clone())])
    c = tiny.config
    assert [[len(m) for m in layer] for layer in maxima] == [[c.hidden_size, c.hidden_size,
                                                              c.intermediate_size]] * c.num_hidden_layers
    smooth = LeanLlama(smoothed(lean, maxima))
    torch.testing.assert_close(smooth(CHUNKS[2], kv.clone()), lean(CHUNKS[2], kv.clone()), rtol=1e-4, atol=1e-5)
    assert not torch.equal(smooth.layers[0][0], lean.layers[0][0])  # the norm's weight took 1/s
    assert smooth.embed.data_ptr() == lean.embed.data_ptr()  # shared, not copied
    with pytest.raises(ValueError, match="at least one run"):
        lean.input_maxima([])
    assert lean._maxima is None  # recording is off again, after a failure too


def test_the_smoothed_weights_are_made_a_layer_at_a_time_and_equal_in_any_order(tiny):
    """``smoothed`` computes a layer when one of its weights is asked for and keeps that layer
    only (the int8 copy never holds the whole smoothed model): every access order gives the same
    tensors, and an int8 copy built from it equals one built from all of it materialised."""
    import copy

    from transformers import LlamaForCausalLM

    from rosgpt_local.backends.lean_llama import Weights, smoothed

    cfg = copy.deepcopy(tiny.config)
    cfg.num_hidden_layers = 3  # layers to hold one of at a time
    torch.manual_seed(3)
    lean = LeanLlama(LlamaForCausalLM(cfg).eval())
    kv = lean.new_kv(len(PREFIX))
    lean(PREFIX, kv)
    maxima = lean.input_maxima([(list(range(500, 520)), kv.clone())])
    forward = dict(smoothed(lean, maxima).state_dict().items())
    lazy = smoothed(lean, maxima).state_dict()
    for k in reversed(list(forward)):  # the other way round: every layer is recomputed
        assert torch.equal(lazy[k], forward[k]), k
    n = cfg.num_hidden_layers
    assert lazy._layer is not None and lazy._layer[0] == 0 and len(lazy._layer[1]) == 8  # one layer held (o is not smoothed)
    assert n == 3 and len(lean.layers) == 3
    eager = LeanLlama(Weights(cfg, forward), int8=True)
    streamed = LeanLlama(smoothed(lean, maxima), int8=True)
    assert torch.equal(eager(CHUNKS[2], kv.clone()), streamed(CHUNKS[2], kv.clone()))
    assert not [k for k in streamed.state_dict() if k.endswith("_proj.weight")]



def _adapter_file(path, model, rank: int, seed: int, modules=("q_proj", "v_proj", "gate_proj", "down_proj")):
    """A LoRA file in peft's layout for ``model`` (random A and B on some of its modules)."""
    from safetensors.torch import save_file

    from rosgpt_local.backends.adapters import ADAPTER_PREFIX

    g = torch.Generator().manual_seed(seed)
    tensors = {}
    for name, mod in model.named_modules():
        if name.rsplit(".", 1)[-1] in modules:
            out, inp = mod.weight.shape
            tensors[f"{ADAPTER_PREFIX}{name}.lora_A.weight"] = torch.randn(rank, inp, generator=g) * 0.3
            tensors[f"{ADAPTER_PREFIX}{name}.lora_B.weight"] = torch.randn(out, rank, generator=g) * 0.3
    save_file(tensors, str(path), metadata={"format": "peft-lora", "r": str(rank), "lora_alpha": str(2 * rank)})
    return {"path": str(path)}


def test_another_adapter_applied_at_run_time_computes_its_merged_model(tiny_model_dir, tmp_path):
    """A robot that shares another's weights (FastBackend(share=...)): the difference of the two
    adapters (rank 4 and 2, on different modules) applied at run time over the first one's merged
    weights gives, in float64, the hidden states of the second one merged on its own, and its
    state_dict() those merged weights (which its int8 copy is built from); neither model's
    weights are copied. (Merged here in float64: merge_adapter's float32 product alone parts the
    two by ~4e-7.)"""
    import copy

    from transformers import LlamaForCausalLM

    from rosgpt_local.backends.adapters import adapter_difference, read_adapter

    base = LlamaForCausalLM.from_pretrained(tiny_model_dir).eval().double()
    have = _adapter_file(tmp_path / "have.safetensors", base, 4, seed=1)
    want = _adapter_file(tmp_path / "want.safetensors", base, 2, seed=2, modules=("k_proj", "o_proj", "up_proj"))
    models = {}
    for key, adapter in (("have", have), ("want", want)):
        models[key] = copy.deepcopy(base)
        scale, factors = read_adapter(adapter["path"])
        with torch.no_grad():
            for name, (a, b) in factors.items():
                models[key].get_submodule(name).weight += scale * (b.double() @ a.double())
    theirs = LeanLlama(models["have"])
    delta = {k: (a.double(), b.double()) for k, (a, b) in adapter_difference(have, want).items()}
    shared = LeanLlama(theirs, low_rank=delta)
    own = LeanLlama(models["want"])
    with torch.inference_mode():
        got = shared(PREFIX, shared.new_kv(len(PREFIX)))
        torch.testing.assert_close(got, own(PREFIX, own.new_kv(len(PREFIX))), rtol=0, atol=1e-12)
        assert not torch.allclose(got, theirs(PREFIX, theirs.new_kv(len(PREFIX))), atol=1e-3)
    sd, wanted = shared.state_dict(), models["want"].state_dict()
    for key in ("model.layers.0.self_attn.q_proj.weight", "model.layers.0.self_attn.k_proj.weight"):
        torch.testing.assert_close(sd[key], wanted[key], rtol=0, atol=1e-12)
    emb = "model.embed_tokens.weight"
    assert sd[emb].data_ptr() == theirs.state_dict()[emb].data_ptr()  # not copied
    assert shared.layers[0][2][0].parts[0].data_ptr() == theirs.layers[0][2][0].parts[0].data_ptr()
    with pytest.raises(ValueError, match="fp32"):
        LeanLlama(theirs, int8=True, low_rank=delta)
