"""A tuned model in the formats the rest of the ecosystem runs: ``rosgpt-local export``.

    rosgpt-local export --gguf out/ground.gguf              # the default robot's model, for llama.cpp
    rosgpt-local export --gguf out/uav.gguf --robot uav     # another robot's
    rosgpt-local export --peft out/ground-peft              # the adapter in PEFT's layout

**GGUF.** The base GGUF's own metadata (architecture, tokenizer, chat template), its tensors
replaced by the weights this project serves: the base dequantised, the adapter merged in, in the
base file's tensor order. llama.cpp keeps q and k in a rotary-interleaved row order that
transformers undoes when it reads a GGUF; :func:`to_gguf_rows` puts it back. Beside the model go
``OUT.schema.json`` (the robot's decode schema: llama.cpp's ``-jf`` turns it into its grammar),
``OUT.gbnf`` (that grammar written out, where llama-cpp-python is installed to convert it),
``OUT.prompt.json`` (the system line the model was trained with) and ``OUT.Modelfile`` (ollama).
The model answers in the *decode* form ("distance": "3 meters"); ``rosgpt-local`` turns it into
the wire form the robot takes (docs/wire.md).

**PEFT.** ``adapter_config.json`` + ``adapter_model.safetensors``: the adapter's tensors already
carry peft's key names (``backends/adapters.py``), so this writes the config beside a copy.

Weights are written as ``q8_0`` (default; ~1/4 of f32, ~0.2 % relative error per weight), ``f16``
or ``f32`` (the weights served here, bit for bit); 1-D tensors (norms) stay f32, as llama.cpp's
converter keeps them.
"""

from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np

from .errors import InputError, ModelError
from .ontology import load_ontology
from .prompt import short_system_prompt
from .registry import PORTABLE_KEYS, TRANSLATOR_KEY, ModelSpec, default_model, resolve_model

__all__ = ["GGUF_TYPES", "export_gguf", "export_peft", "to_gguf_rows"]

GGUF_TYPES = ("q8_0", "f16", "f32")
_FILE_TYPE = {"f32": 0, "f16": 1, "q8_0": 7}  # llama.cpp's LLAMA_FTYPE_ALL_F32 / MOSTLY_F16 / MOSTLY_Q8_0


def _spec(robot: str | None, model: str | None) -> tuple[ModelSpec, object]:
    onto = load_ontology(robot)
    spec = resolve_model(model or default_model(onto.name))
    return spec, onto


def to_gguf_rows(w: np.ndarray, heads: int) -> np.ndarray:
    """q or k (out x in, transformers' order) in llama.cpp's row order: within each head, the
    rotary pairs (i, i + d/2) become neighbours (2i, 2i + 1). The inverse of what transformers
    does to a GGUF's q and k when it loads one."""
    d = w.shape[0] // heads
    return w.reshape(heads, 2, d // 2, *w.shape[1:]).swapaxes(1, 2).reshape(w.shape)


def _merged_state(spec: ModelSpec) -> dict[str, np.ndarray]:
    from .backends.transformers_backend import load_transformers

    _, model = load_transformers(spec)
    return {k: v.detach().float().numpy() for k, v in model.state_dict().items()}


def export_gguf(out: Path, robot: str | None = None, model: str | None = None, dtype: str = "q8_0") -> list[Path]:
    """Write the merged model as ``out`` (a .gguf file) and its side files; returns their paths."""
    import gguf

    if dtype not in GGUF_TYPES:
        raise InputError(f"--type must be one of {', '.join(GGUF_TYPES)}, not {dtype!r}")
    out = Path(out)
    if out.suffix != ".gguf":
        raise InputError(f"the export is a .gguf file; got {out}")
    spec, onto = _spec(robot, model)
    if not spec.gguf_file:
        raise ModelError(f"model {spec.name!r} has no GGUF base to take the metadata from")
    reader = gguf.GGUFReader(os.path.join(spec.path, spec.gguf_file))
    state = _merged_state(spec)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    try:
        # one file is one model: a language_model is another registry model, not in this file
        settings = {k: v for k, v in spec.translator.items() if k in PORTABLE_KEYS}
        _write_gguf(reader, state, spec.name, settings, dtype, tmp)
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)
    return [out, *_side_files(out, onto)]


def _field(reader, name: str):
    f = reader.fields.get(name)
    return None if f is None else f.contents()


def _write_gguf(reader, state: dict[str, np.ndarray], name: str, translator: dict, dtype: str, path: Path) -> None:
    import gguf

    arch = _field(reader, "general.architecture")
    if arch != "llama":
        raise ModelError(f"only llama-architecture GGUF bases are exported; this one is {arch!r}")
    blocks = int(_field(reader, "llama.block_count"))
    heads, kv_heads = (
        int(_field(reader, "llama.attention.head_count")),
        int(_field(reader, "llama.attention.head_count_kv")),
    )
    names = gguf.get_tensor_name_map(gguf.MODEL_ARCH.LLAMA, blocks)
    by_gguf = {names.get_name(k, try_suffixes=(".weight", ".bias")): k for k in state}
    w = gguf.GGUFWriter(str(path), arch)
    for f in reader.fields.values():
        if f.name.startswith("GGUF.") or f.name in ("general.architecture", "general.file_type", "general.name"):
            continue
        sub = f.types[1] if len(f.types) > 1 else None
        w.add_key_value(f.name, f.contents(), f.types[0], sub_type=sub)
    w.add_name(name)
    w.add_file_type(_FILE_TYPE[dtype])
    # how this project prompts the model (its registry entry's translator settings), so that
    # ``--model OUT.gguf`` serves it as it was trained (registry.gguf_translator reads it back)
    w.add_string(TRANSLATOR_KEY, json.dumps(translator, sort_keys=True))
    for t in reader.tensors:
        hf = by_gguf.get(t.name)
        if hf is None:
            raise ModelError(f"the merged model has no tensor for the base GGUF's {t.name}")
        a = state[hf]
        if t.name.endswith("attn_q.weight"):
            a = to_gguf_rows(a, heads)
        elif t.name.endswith("attn_k.weight"):
            a = to_gguf_rows(a, kv_heads)
        _add_tensor(w, t.name, a, dtype)
    w.write_header_to_file()
    w.write_kv_data_to_file()
    w.write_tensors_to_file()
    w.close()


def _add_tensor(w, name: str, a: np.ndarray, dtype: str) -> None:
    import gguf

    if a.ndim == 1 or dtype == "f32":
        w.add_tensor(name, a.astype(np.float32))
    elif dtype == "f16":
        w.add_tensor(name, a.astype(np.float16))
    else:
        q = gguf.quants.quantize(a.astype(np.float32), gguf.GGMLQuantizationType.Q8_0)
        w.add_tensor(name, q, raw_shape=q.shape, raw_dtype=gguf.GGMLQuantizationType.Q8_0)


def _side_files(out: Path, onto) -> list[Path]:
    from .compiler import compile_ontology

    base = out.with_suffix("")
    schema = compile_ontology(onto).decode_schema_json()
    system = short_system_prompt(onto)
    paths = [base.with_suffix(".schema.json"), base.with_suffix(".prompt.json"), base.with_suffix(".Modelfile")]
    paths[0].write_text(schema + "\n", encoding="utf-8")
    prompt = {"system": system, "user": "{text}", "answer": "the decode form of the schema; rosgpt-local converts it"}
    paths[1].write_text(json.dumps(prompt, indent=1) + "\n", encoding="utf-8")
    paths[2].write_text(_modelfile(out.name, system), encoding="utf-8")
    gbnf = _gbnf(schema)
    if gbnf is not None:
        paths.append(base.with_suffix(".gbnf"))
        paths[-1].write_text(gbnf, encoding="utf-8")
    return paths


def _gbnf(schema: str) -> str | None:
    """llama.cpp's own grammar for the schema, through llama-cpp-python's converter (None where it is
    not installed: llama.cpp builds the same grammar from OUT.schema.json with ``-jf``)."""
    try:
        from llama_cpp.llama_grammar import json_schema_to_gbnf
    except ImportError:
        return None
    return json_schema_to_gbnf(schema)


def _modelfile(gguf_name: str, system: str) -> str:
    # SmolLM2's chat template is ChatML; ollama wants it as a Go template. Greedy, as served here.
    return (
        f"FROM ./{gguf_name}\n"
        f'SYSTEM """{system}"""\n'
        'TEMPLATE """{{ if .System }}<|im_start|>system\n{{ .System }}<|im_end|>\n{{ end }}'
        '<|im_start|>user\n{{ .Prompt }}<|im_end|>\n<|im_start|>assistant\n"""\n'
        'PARAMETER stop "<|im_end|>"\n'
        "PARAMETER temperature 0\n"
    )


def export_peft(out: Path, robot: str | None = None, model: str | None = None) -> list[Path]:
    """The model's adapter as a PEFT folder (``PeftModel.from_pretrained(base, out)`` loads it)."""
    from safetensors import safe_open

    spec, _ = _spec(robot, model)
    if not spec.adapter:
        raise InputError(f"model {spec.name!r} has no adapter to export (it is a base model)")
    src = Path(spec.adapter["path"])
    with safe_open(str(src), framework="pt") as f:
        meta = f.metadata() or {}
        modules = sorted({k.rsplit(".lora_", 1)[0].rsplit(".", 1)[-1] for k in f.keys()})
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    config = {
        "peft_type": "LORA",
        "task_type": "CAUSAL_LM",
        "base_model_name_or_path": "HuggingFaceTB/SmolLM2-135M-Instruct",
        "r": int(meta["r"]),
        "lora_alpha": float(meta["lora_alpha"]),
        "lora_dropout": 0.0,
        "target_modules": modules,
        "bias": "none",
        "fan_in_fan_out": False,
        "inference_mode": True,
    }
    paths = [out / "adapter_config.json", out / "adapter_model.safetensors"]
    paths[0].write_text(json.dumps(config, indent=1) + "\n", encoding="utf-8")
    shutil.copyfile(src, paths[1])
    return paths
