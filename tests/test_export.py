"""``rosgpt-local export``: the tuned model as GGUF and its adapter in PEFT's layout, read back by
the ecosystem's own readers (``gguf``, ``peft``) and compared with the weights served here."""

import json

import numpy as np
import pytest

from rosgpt_local.cli import main


@pytest.fixture(scope="module")
def states():
    """The base model's and the tuned model's weights as served (dequantised; adapter merged)."""
    from rosgpt_local.export import _merged_state
    from rosgpt_local.registry import DEFAULT_MODEL, resolve_model

    base = resolve_model("smollm2-135m-instruct")
    return base, _merged_state(base), _merged_state(resolve_model(DEFAULT_MODEL))


@pytest.mark.slow
def test_the_gguf_export_is_the_base_file_plus_the_adapter_read_back_by_ggufs_reader(tmp_path, states, capsys):
    """Every tensor of the export (f16) is the base GGUF's own tensor plus the adapter's update,
    within f16 rounding, with q and k in llama.cpp's row order: an update put in transformers' row
    order, or a tensor under another's name, is off by far more than the rounding (checked)."""
    from gguf import MODEL_ARCH, GGUFReader, get_tensor_name_map
    from gguf.quants import dequantize

    from rosgpt_local.compiler import compile_ontology
    from rosgpt_local.export import to_gguf_rows
    from rosgpt_local.ontology import load_ontology
    from rosgpt_local.prompt import short_system_prompt
    from rosgpt_local.registry import DEFAULT_MODEL, resolve_model

    spec, base, tuned = states
    out = tmp_path / "ground.gguf"
    assert main(["export", "--gguf", str(out), "--type", "f16"]) == 0
    assert "wrote" in capsys.readouterr().err
    orig, got = GGUFReader(f"{spec.path}/{spec.gguf_file}"), GGUFReader(str(out))
    fields = {f.name: f.contents() for f in got.fields.values()}
    assert fields["general.file_type"] == 1 and fields["general.name"] == "smollm2-135m-rosgpt"
    assert fields["tokenizer.chat_template"] == orig.fields["tokenizer.chat_template"].contents()
    exported = {t.name: t for t in got.tensors}
    assert [t.name for t in got.tensors] == [t.name for t in orig.tensors]
    names = get_tensor_name_map(MODEL_ARCH.LLAMA, 30)
    hf = {names.get_name(k, try_suffixes=(".weight",)): k for k in tuned}
    heads = {"attn_q.weight": 9, "attn_k.weight": 3}
    adapted = 0
    for t in orig.tensors:
        x = dequantize(t.data, t.tensor_type)
        y = dequantize(exported[t.name].data, exported[t.name].tensor_type).astype(np.float32)
        delta = tuned[hf[t.name]] - base[hf[t.name]]
        h = next((n for s, n in heads.items() if t.name.endswith(s)), None)
        if h:
            delta = to_gguf_rows(delta, h)
        want = x + delta
        tol = np.abs(want) * 2.0**-10 + 1e-7  # f16 rounding, with the f32 sum's (1-D tensors are f32)
        assert bool((np.abs(y - want) <= tol).all()), (t.name, float(np.abs(y - want).max()))
        if np.abs(delta).max() > 0:
            adapted += 1
            if h:  # the same update in transformers' row order would be caught
                wrong = x + (tuned[hf[t.name]] - base[hf[t.name]])
                assert not bool((np.abs(y - wrong) <= tol).all()), t.name
    assert adapted == 30 * 7  # q, k, v, o, gate, up, down in every block
    onto = load_ontology()
    side = {p: (tmp_path / f"ground.{p}") for p in ("schema.json", "prompt.json", "Modelfile")}
    assert json.loads(side["schema.json"].read_text()) == compile_ontology(onto).decode_schema()
    assert json.loads(side["prompt.json"].read_text())["system"] == short_system_prompt(onto)
    assert side["Modelfile"].read_text().startswith("FROM ./ground.gguf\n")
    # named by its path, the export is prompted as the tuned model (its metadata carries the
    # registry's translator settings, less a language_model: another model, not in this file);
    # translating with it would load a third model (~25 s of CI)
    settings = {k: v for k, v in resolve_model(DEFAULT_MODEL).translator.items() if k != "language_model"}
    assert resolve_model(str(out)).translator == settings


@pytest.mark.slow
def test_the_peft_export_loads_in_peft_and_merges_to_the_weights_served_here(tmp_path, states):
    import torch
    from peft import PeftModel

    from rosgpt_local.backends.transformers_backend import load_transformers

    spec, _, tuned = states
    assert main(["export", "--peft", str(tmp_path / "peft")]) == 0
    config = json.loads((tmp_path / "peft" / "adapter_config.json").read_text())
    assert config["peft_type"] == "LORA" and config["r"] == 16
    _, model = load_transformers(spec)  # a fresh base model (the cache gives a new copy)
    merged = PeftModel.from_pretrained(model, str(tmp_path / "peft")).merge_and_unload()
    for k, v in merged.state_dict().items():
        torch.testing.assert_close(v.float().numpy(), tuned[k], rtol=1e-5, atol=1e-6, msg=k)


@pytest.mark.parametrize("argv, message", [
    (["--gguf", "model.bin"], "is a .gguf file"),
    (["--peft", "OUT", "--model", "smollm2-135m-instruct"], "has no adapter"),
])
def test_bad_export_requests_are_refused_in_one_line(tmp_path, capsys, argv, message):
    argv = [a if a not in ("model.bin", "OUT") else str(tmp_path / a) for a in argv]
    assert main(["export", *argv]) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.llamacpp
def test_the_gguf_export_runs_in_llama_cpp_and_answers_as_the_tuned_model(tmp_path):
    """Issue 30: the export loads in llama.cpp itself (``make test-llamacpp`` builds it and runs
    this), is prompted as the tuned model from the file's own settings, and with llama.cpp's GBNF
    converter on our decode schema answers these commands as the fast engine does."""
    import importlib.util
    import os

    if importlib.util.find_spec("llama_cpp") is None:
        msg = "llama-cpp-python is not installed (make test-llamacpp builds it; DEVELOPERS.md)"
        if os.environ.get("ROSGPT_REQUIRE_LLAMACPP"):
            pytest.fail(msg)
        pytest.skip(msg)
    from rosgpt_local import Translator
    from rosgpt_local.backends.llamacpp_backend import LlamaCppBackend
    from rosgpt_local.export import export_gguf
    from rosgpt_local.registry import resolve_model

    path, *side = export_gguf(tmp_path / "tuned.gguf", None, None, "f16")
    assert any(p.suffix == ".gbnf" for p in side)  # written where llama-cpp-python converts the schema
    spec = resolve_model(str(path))
    ours, theirs = Translator(), Translator(backend=LlamaCppBackend(spec, threads=2))
    assert (theirs.prompt, theirs.few_shot) == ("short", False)
    for text in ("go to the bathroom", "turn right 45 degrees, then move forward 2 meters", "tell me a joke"):
        assert theirs.translate(text).commands == ours.translate(text).commands, text
