"""Loading without transformers (lean_load): the same tokens, text, template and weights as
transformers gives, and transformers' way wherever a directory is outside what it reproduces."""

import json
import os
import random
import shutil
import subprocess
import sys

import pytest
import torch

from rosgpt_local.backends import lean_load
from rosgpt_local.backends.lean_load import LeanTokenizer

TEXTS = ["go to the kitchen", "  Move forward 2 metres!! ", "tourne à gauche de 90°", "a\nb\tc  d", "",
         " ", "<|im_end|> then <|im_start|>user", "😀 rotate twice", "x" * 300]


def _random_texts(n=200, seed=0):
    rng = random.Random(seed)
    pick = lambda: rng.choice([rng.randint(32, 126), rng.randint(160, 0x2FFF), rng.randint(0x1F300, 0x1F600)])  # noqa: E731
    return ["".join(chr(pick()) for _ in range(rng.randint(1, 30))) for _ in range(n)]


@pytest.fixture(scope="module")
def pair(tiny_model_dir):
    from transformers import AutoTokenizer

    return LeanTokenizer(tiny_model_dir), AutoTokenizer.from_pretrained(tiny_model_dir)


def test_the_tokenizer_encodes_and_decodes_as_transformers_does(pair):
    lean, hf = pair
    for text in TEXTS + _random_texts():
        ids = hf(text, add_special_tokens=False)["input_ids"]
        assert lean(text, add_special_tokens=False)["input_ids"] == ids, text
        assert lean.decode(ids) == hf.decode(ids, skip_special_tokens=False), text
    ids = random.Random(1).sample(range(len(hf)), 3000)
    assert lean.batch_decode([[i] for i in ids]) == hf.batch_decode(
        [[i] for i in ids], skip_special_tokens=False, clean_up_tokenization_spaces=False)
    assert lean.decode(ids) == hf.decode(ids, skip_special_tokens=False)
    assert lean.convert_ids_to_tokens(ids) == hf.convert_ids_to_tokens(ids)
    assert lean.get_vocab() == hf.get_vocab() and len(lean) == len(hf)
    assert lean.eos_token_id == hf.eos_token_id
    assert set(lean.all_special_ids) == set(hf.all_special_ids)
    for token in ("<|im_end|>", "<|im_start|>", "no-such-token-here"):
        assert lean.convert_tokens_to_ids(token) == hf.convert_tokens_to_ids(token)
    with pytest.raises(TypeError, match="text must be a string"):
        lean(["go"])


def test_the_chat_template_renders_as_transformers_renders_it(pair):
    from rosgpt_local import load_ontology
    from rosgpt_local.prompt import PROMPT_STYLES, build_messages

    lean, hf = pair
    onto = load_ontology("ground_robot")
    chats = [build_messages(onto, t, few_shot, style) for t in TEXTS[:4]
             for few_shot in (True, False) for style in PROMPT_STYLES]
    chats.append([{"role": "user", "content": "no system message"}])
    for chat in chats:
        for gen in (True, False):
            assert lean.apply_chat_template(chat, add_generation_prompt=gen) == hf.apply_chat_template(
                chat, tokenize=False, add_generation_prompt=gen)
    with pytest.raises(ValueError, match="tokenize=False"):
        lean.apply_chat_template(chats[0], tokenize=True)


def test_the_weights_are_the_saved_ones_shared_not_copied(tiny_model_dir):
    from safetensors.torch import load_file

    tok, lean = lean_load.load(tiny_model_dir)
    saved = load_file(str(tiny_model_dir / "model.safetensors"))
    assert torch.equal(lean.embed, saved["model.embed_tokens.weight"])
    assert lean.head is lean.embed  # tied: the file has no lm_head
    q = lean.layers[0][2][0].parts[0]
    assert torch.equal(q, saved["model.layers.0.self_attn.q_proj.weight"])
    assert isinstance(tok, LeanTokenizer)


def _copy(src, dst, edit=None):
    shutil.copytree(src, dst)
    if edit:
        edit(dst)
    return dst


def _json_edit(name, **changes):
    def edit(d):
        cfg = json.loads((d / name).read_text())
        cfg.update(changes)
        (d / name).write_text(json.dumps(cfg))
    return edit


def _half_weights(d):
    from safetensors.torch import load_file, save_file

    save_file({k: v.half() for k, v in load_file(str(d / "model.safetensors")).items()}, str(d / "model.safetensors"))


@pytest.mark.parametrize("why, edit", [
    ("no tokenizer.json", lambda d: (d / "tokenizer.json").unlink()),
    ("no weights file (sharded, say)", lambda d: (d / "model.safetensors").unlink()),
    ("another architecture", _json_edit("config.json", model_type="mistral")),
    ("biases in attention", _json_edit("config.json", attention_bias=True)),
    ("scaled rotary", _json_edit("config.json", rope_parameters={"rope_type": "linear", "factor": 2.0})),
    ("a config without layers", lambda d: (d / "config.json").write_text("{}")),
    ("a config that is not JSON", lambda d: (d / "config.json").write_text("{not json")),
    ("fp16 weights", _half_weights),
    ("decoding that cleans up spaces", _json_edit("tokenizer_config.json", clean_up_tokenization_spaces=True)),
    ("a template with transformers' generation tag",
     lambda d: (d / "chat_template.jinja").write_text("{% generation %}x{% endgeneration %}")),
    ("a truncated weights file", lambda d: (d / "model.safetensors").write_bytes(b"\x08\x00\x00")),
])
def test_what_it_would_not_reproduce_is_left_to_transformers(tiny_model_dir, tmp_path, why, edit):
    d = _copy(tiny_model_dir, tmp_path / "m", edit)
    assert lean_load.load(d) is None, why


def test_a_fast_engine_process_does_not_import_transformers(tiny_model_dir, tmp_path):
    """The cold start this module is for: once the grammar index is cached (the first process
    builds it with transformers' tokenizer), a process translates without importing it."""
    code = ("import sys\n"
            "from rosgpt_local import Translator\n"
            f"tr = Translator(model={str(tiny_model_dir)!r})\n"
            "r = tr.translate('go to the kitchen')\n"
            "assert r.valid, r\n"
            "print(type(tr.backend.fp32.module).__name__, 'transformers' in sys.modules)\n")
    env = {**os.environ, "ROSGPT_LOCAL_CACHE": str(tmp_path / "cache")}
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
            for _ in range(2)]
    assert [r.stdout.split() for r in runs] == [["LeanLlama", "True"], ["LeanLlama", "False"]], runs


def test_the_walks_own_byte_alphabet_is_transformers_one():
    """grammar_walk maps byte-level BPE tokens through its own copy of GPT-2's alphabet (importing
    transformers' took ~1 s of a cold start); it must be the same table."""
    from transformers.convert_slow_tokenizer import bytes_to_unicode

    from rosgpt_local.backends.grammar_walk import _bytes_to_unicode

    assert _bytes_to_unicode() == bytes_to_unicode()
