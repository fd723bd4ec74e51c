"""The lean Llama decoder and the int8 products against transformers' own, on the tiny model."""

import pytest
import torch

from rosgpt_local.backends.int8 import Int8Matrix, activation_bits, full_range, int8_copy
from rosgpt_local.backends.lean_llama import KV, LeanLlama

PREFIX = list(range(300, 340))
CHUNKS = ([500], [501, 502, 503], list(range(600, 608)), [700])


@pytest.fixture(scope="module")
def tiny(tiny_model_dir):
    from transformers import LlamaForCausalLM

    return LlamaForCausalLM.from_pretrained(tiny_model_dir).eval()


def _hf_run(body, chunks, prefix=PREFIX, crop_after: int | None = None):
    from transformers import DynamicCache

    cache, outs = DynamicCache(), []
    with torch.inference_mode():
        body(input_ids=torch.tensor([prefix]), cache=cache, use_cache=True)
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


@pytest.mark.parametrize("crop_after", [None, 1, 2])
def test_the_int8_lean_decoder_computes_what_transformers_int8_blocks_do(tiny, crop_after):
    """Fused q/k/v and gate/up products, the preallocated cache and grouped attention give the
    numbers of transformers' blocks with Int8Linear layers, after every pass and every crop. On
    this 16-wide model transformers' attention rounds differently in the last bits (~1e-9), which
    an 8-bit activation scale can turn into one quantisation step; on SmolLM2 the two agree to
    ~1e-6 (test_slow_default_model.py)."""
    body = tiny.get_decoder()
    want = _hf_run(int8_copy(body), CHUNKS, crop_after=crop_after)
    got, kv = _lean_run(LeanLlama(tiny, int8=True), body, CHUNKS, crop_after=crop_after)
    torch.testing.assert_close(got, want, rtol=0, atol=2e-3)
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
    assert any(isinstance(m, Int8Linear) for m in b._quantized().modules())
    lean = FastBackend(resolve_model(str(tiny_model_dir)), quantize="int8")
    assert isinstance(lean._quantized(), LeanLlama)


def test_the_int8_product_is_right_where_8_bit_pairs_would_saturate():
    """All activations at 255 and weights at 127: an AVX2 kernel without VNNI sums two such
    products in a saturating 16-bit lane, and 8-bit activations would come out at half the sum.
    ``Int8Matrix`` asks for 7 bits exactly where the kernel saturates, so it is right everywhere."""
    y = Int8Matrix(torch.ones(8, 64))(torch.ones(2, 64))
    torch.testing.assert_close(y, torch.full((2, 8), 64.0), rtol=0.02, atol=0)
    assert activation_bits() == (8 if full_range() else 7)


def test_the_int8_product_is_close_to_the_float_one():
    g = torch.Generator().manual_seed(0)
    w, x = torch.randn(96, 64, generator=g), torch.randn(5, 64, generator=g)
    want = x @ w.t()
    got = Int8Matrix(w)(x)
    assert float((got - want).abs().max()) < 0.05 * float(want.abs().max())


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

