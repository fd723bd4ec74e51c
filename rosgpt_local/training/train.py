"""The training recipe: generated data -> LoRA fine-tune on the CPU -> an adapter in models/.

    rosgpt-local train --out out/train            # the shipped recipe (~40 min on 2 cores)
    rosgpt-local train --out out/train --resume   # go on from the last checkpoint

Loss is on the answer tokens only, with the one-line prompt the tuned model serves with
(``prompt.build_messages(..., few_shot=False, style="short")``), tokenised by the backend's own
``split_prompt`` so training and serving see the same tokens. Batches group samples of similar
length (less padding), the LM head runs only where a loss is taken, a checkpoint is written every
``checkpoint_every`` steps and the run resumes from it, bit for bit in its data order.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import random
import re
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from ..errors import InputError
from .data import Sample, data_files, generate

__all__ = ["Recipe", "train", "encode", "install", "install_folder", "data_jsonl", "suggested_samples"]


@dataclass(frozen=True)
class Recipe:
    base: str = "smollm2-135m-instruct"  # registry.BASE_MODEL
    ontology: str | None = None  # default: grammars/ground_robot.yaml
    samples: int = 5000
    seed: int = 0
    epochs: int = 1
    batch: int = 8
    lr: float = 1e-3
    warmup: float = 0.05  # share of the steps
    rank: int = 16
    alpha: float = 32
    threads: int = 2
    checkpoint_every: int = 20
    phenomena: float = 0.0  # share of samples rewritten as people talk (data.generate); 0: as before
    phenomena_mix: int = 3  # which rewrites (phenomena.MIXES; a test holds this to phenomena.MIX)
    init: str | None = None  # a registry model whose adapter the LoRA factors start from (None: fresh)
    slot_forms: bool = True  # say the ontology's slot forms (QuantityPhrasing.slot); False: as before them
    # the share of samples in each other language, e.g. {"es": 0.2, "fr": 0.2} (data.generate); None:
    # English alone. The model then reads those languages: install records them for the Translator
    languages: dict[str, float] | None = None
    speech: float = 0.0  # share of the other samples written speech-style too (data.generate); 0: as before

    def key(self) -> str:
        from ..cache import key

        # a recipe keeps its key (and so its checkpoints) from before a setting existed: without
        # phenomena, with mix 1 (the only mix then), without --init, without slot forms
        skip = ("phenomena", "phenomena_mix") if not self.phenomena else ("phenomena_mix",) * (self.phenomena_mix == 1)
        skip += ("init",) if self.init is None else ()
        skip += ("slot_forms",) if not self.slot_forms else ()
        skip += ("languages",) if not self.languages else ()
        skip += ("speech",) if not self.speech else ()
        return key(*sorted((k, v) for k, v in asdict(self).items() if k not in skip))


# Training speed measured here (2-core AMD EPYC, torch threads 2, SmolLM2-135M, LoRA r=16, batch 8):
# 217-235 tokens (prompt + answer) a second in the runs here (their logs). Only the estimate
# a run prints before it starts uses it.
TOKENS_PER_SECOND = 225.0


def suggested_samples(onto) -> int:
    """How many samples a run on ``onto`` needs when ``--samples`` is not given: enough for every
    action and for each value the model must learn to copy or choose (300 an action, 30 an enum
    value, 30 a place word per place action, 100 a quantity), from 800 to 5000. The vacuum robot of
    docs/new-robot.md gets ~1900; 400 samples (measured, issue 30) left it inventing steps."""
    from ..params import Enum, Quantity

    n = 0
    for a in onto.actions:
        n += 300 + 30 * len(onto.world.all_place_words()) * len(a.place_params)
        n += sum(30 * len(p.values) for p in a.params if isinstance(p, Enum))
        n += sum(100 for p in a.params if isinstance(p, Quantity))
    return max(800, min(5000, n))


def encode(backend, onto, sample: Sample) -> tuple[list[int], int]:
    """Token ids of prompt + answer + end-of-turn, and where the answer starts."""
    from ..prompt import build_messages, render_steps

    prefix, suffix = backend.split_prompt(build_messages(onto, sample.text, few_shot=False, style="short"))
    tok = backend.tokenizer
    answer = tok(render_steps(sample.steps), add_special_tokens=False)["input_ids"]
    end = tok.convert_tokens_to_ids("<|im_end|>")
    end = end if isinstance(end, int) and end >= 0 else tok.eos_token_id
    return prefix + suffix + answer + [end], len(prefix) + len(suffix)


def data_jsonl(samples: list[Sample]) -> str:
    """The training set as JSONL; its sha256 is recorded in the log and the registry entry."""
    return "".join(json.dumps({"text": s.text, "steps": list(s.steps)}, ensure_ascii=False) + "\n" for s in samples)


def _batches(lengths: list[int], batch: int, epochs: int, seed: int) -> list[list[int]]:
    """Deterministic batches of similar length: shuffle, sort within windows, shuffle batches."""
    rnd = random.Random(seed)
    out = []
    for _ in range(epochs):
        idx = list(range(len(lengths)))
        rnd.shuffle(idx)
        window = batch * 16
        epoch = []
        for i in range(0, len(idx), window):
            chunk = sorted(idx[i : i + window], key=lambda j: lengths[j])
            epoch += [chunk[k : k + batch] for k in range(0, len(chunk), batch)]
        rnd.shuffle(epoch)
        out += epoch
    return out


def _plot(losses: list[float], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.2), dpi=110)
    ax.plot(range(1, len(losses) + 1), losses, lw=0.7, alpha=0.5, label="per step")
    k = 20
    if len(losses) >= k:
        avg = [sum(losses[i - k : i]) / k for i in range(k, len(losses) + 1)]
        ax.plot(range(k, len(losses) + 1), avg, lw=1.6, label=f"mean of {k}")
    ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("loss (answer tokens)")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def train(
    recipe: Recipe, out: Path, exclude=(), resume: bool = False, progress: bool = True, max_steps: int | None = None
) -> dict:
    """Run the recipe; writes out/adapter.safetensors, out/train_log.json, out/loss.png.

    ``exclude``: held-out texts (dev set, evaluation data) that must not be generated.
    ``max_steps`` stops early (smoke tests); the log says so."""
    import torch

    from ..ontology import load_ontology
    from .lora import save_adapter

    out = Path(out)
    ckpt_path = _run_folder(out, resume)
    torch.manual_seed(recipe.seed)
    onto = load_ontology(recipe.ontology)
    samples, gen_seconds, data_sha = _training_data(recipe, onto, out, exclude)
    files = data_files(asdict(recipe))  # as they were when the data was drawn, not after the run
    backend, encoded, batches, wrapped = _set_up_model(recipe, onto, samples)
    total = len(batches) if max_steps is None else min(max_steps, len(batches))
    params = [p for m in wrapped.values() for p in (m.lora_A, m.lora_B)]
    opt, sched = _optimiser(recipe, params, len(batches))
    run = _Run(recipe, out, ckpt_path, wrapped, opt, sched)
    if ckpt_path.exists():
        run.resume()
    if progress and run.step < total:
        per_step = sum(len(ids) for ids, _ in encoded) * recipe.epochs / max(1, len(batches))
        tokens = per_step * (total - run.step)
        print(
            f"{len(samples)} samples, {total - run.step} steps to go: about {tokens / TOKENS_PER_SECOND / 60:.0f} min "
            f"on 2 cores ({tokens:.0f} tokens at the ~{TOKENS_PER_SECOND:.0f} tokens/s measured here)",
            file=sys.stderr,
        )
    tokens_run, t_this = _train_loop(run, backend, params, encoded, batches, total, progress)
    backend.model.eval()
    sha = save_adapter(wrapped, out / "adapter.safetensors", recipe.rank, recipe.alpha)
    log = {
        "recipe": asdict(recipe),
        "samples": len(samples),
        "steps": run.step,
        "planned_steps": len(batches),
        "stopped_early": run.step < len(batches),
        "train_tokens": sum(len(ids) for ids, _ in encoded),
        "answer_tokens": sum(len(ids) - s for ids, s in encoded),
        "train_seconds": round(run.seconds, 1),
        "generate_seconds": round(gen_seconds, 2),
        "tokens_per_second_this_run": round(tokens_run / max(time.perf_counter() - t_this, 1e-9), 1),
        "final_loss_mean20": round(sum(run.losses[-20:]) / max(1, len(run.losses[-20:])), 5),
        "first_loss": run.losses[0] if run.losses else None,
        "losses": run.losses,
        "data_sha256": data_sha,
        "data_files": files,
        "adapter_sha256": sha,
        "init_sha256": _init_sha(recipe),
        "adapter_bytes": (out / "adapter.safetensors").stat().st_size,
        "torch_threads": torch.get_num_threads(),
        "cpus": os.cpu_count(),
    }
    (out / "train_log.json").write_text(json.dumps(log, indent=1) + "\n", encoding="utf-8")
    return log


def _init_sha(recipe: Recipe) -> str | None:
    """The sha256 of the adapter a run started from (``Recipe.init``), for its registry entry."""
    from ..registry import resolve_model

    return (resolve_model(recipe.init).adapter or {}).get("sha256") if recipe.init else None


def _run_folder(out: Path, resume: bool) -> Path:
    """Create the run folder; return its checkpoint path, refusing to overwrite one unless resuming."""
    out.mkdir(parents=True, exist_ok=True)
    ckpt_path = out / "checkpoint.pt"
    if ckpt_path.exists() and not resume:
        raise InputError(f"{ckpt_path} exists: pass --resume to go on from it, or choose another --out")
    return ckpt_path


def _training_data(recipe: Recipe, onto, out: Path, exclude) -> tuple[list[Sample], float, str]:
    """Generate the samples and write them to out/data.jsonl; return them, the seconds it took and their sha256."""
    t0 = time.perf_counter()
    samples = generate(
        onto,
        recipe.samples,
        recipe.seed,
        exclude,
        recipe.phenomena,
        recipe.phenomena_mix,
        recipe.slot_forms,
        recipe.languages,
        recipe.speech,
    )
    gen_seconds = time.perf_counter() - t0
    data = data_jsonl(samples)
    (out / "data.jsonl").write_text(data, encoding="utf-8")  # what was trained on, for reading
    data_sha = hashlib.sha256(data.encode("utf-8")).hexdigest()
    return samples, gen_seconds, data_sha


def _set_up_model(recipe: Recipe, onto, samples: list[Sample]):
    """The base model with LoRA added, the encoded samples and their batches.

    ``add_lora`` comes last, as before the split: its initial weights draw from torch's generator,
    seeded in ``train``, so a recipe gives the same run every time."""
    import torch

    from ..backends.transformers_backend import TransformersBackend
    from ..registry import resolve_model
    from .lora import add_lora

    backend = TransformersBackend(resolve_model(recipe.base), threads=recipe.threads)
    torch.set_num_threads(recipe.threads)
    encoded = [encode(backend, onto, s) for s in samples]
    lengths = [len(ids) for ids, _ in encoded]
    batches = _batches(lengths, recipe.batch, recipe.epochs, recipe.seed)
    wrapped = add_lora(backend.model, recipe.rank, recipe.alpha)
    if recipe.init:
        _start_from(wrapped, recipe)
    return backend, encoded, batches, wrapped


def _start_from(wrapped: dict, recipe: Recipe) -> None:
    """Copy the adapter of the registry model ``recipe.init`` into the fresh LoRA factors: a run
    that adds to what a model knows, instead of learning it all again (the data is the recipe's)."""
    from safetensors import safe_open

    from ..backends.adapters import ADAPTER_PREFIX, sha256_file
    from ..registry import resolve_model

    adapter = resolve_model(recipe.init).adapter
    if not adapter:
        raise InputError(f"--init {recipe.init!r} has no adapter to start from")
    path = Path(adapter["path"])
    if adapter.get("sha256") and sha256_file(path) != adapter["sha256"]:
        raise InputError(f"--init {recipe.init!r}: {path} does not match its sha256")
    with safe_open(str(path), framework="pt") as f:
        meta = f.metadata() or {}
        if (int(meta.get("r", -1)), float(meta.get("lora_alpha", -1))) != (recipe.rank, float(recipe.alpha)):
            raise InputError(
                f"--init {recipe.init!r} has r={meta.get('r')}, alpha={meta.get('lora_alpha')}; "
                f"the recipe has r={recipe.rank}, alpha={recipe.alpha}"
            )
        for name, m in wrapped.items():
            m.lora_A.data.copy_(f.get_tensor(f"{ADAPTER_PREFIX}{name}.lora_A.weight").float())
            m.lora_B.data.copy_(f.get_tensor(f"{ADAPTER_PREFIX}{name}.lora_B.weight").float())


def _optimiser(recipe: Recipe, params: list, n_batches: int):
    """AdamW with a linear warm-up, then a cosine decay over all the planned batches."""
    import torch

    opt = torch.optim.AdamW(params, lr=recipe.lr, weight_decay=0.0)
    warm = max(1, int(recipe.warmup * n_batches))
    sched = torch.optim.lr_scheduler.LambdaLR(
        opt,
        lambda s: (
            min(1.0, (s + 1) / warm)
            * 0.5
            * (1 + math.cos(math.pi * min(1.0, max(0, s - warm) / max(1, n_batches - warm))))
        ),
    )
    return opt, sched


@dataclass
class _Run:
    """A training run's state: what a checkpoint saves and a resumed run loads."""

    recipe: Recipe
    out: Path
    ckpt_path: Path
    wrapped: dict
    opt: Any
    sched: Any
    step: int = 0
    losses: list[float] = field(default_factory=list)
    seconds: float = 0.0

    def resume(self) -> None:
        import torch

        ck = torch.load(self.ckpt_path, weights_only=False)
        if ck["recipe_key"] != self.recipe.key():
            raise InputError(f"{self.ckpt_path} was written by another recipe; choose another --out")
        for m_name, m in self.wrapped.items():
            m.lora_A.data.copy_(ck["lora"][m_name + ".A"])
            m.lora_B.data.copy_(ck["lora"][m_name + ".B"])
        self.opt.load_state_dict(ck["opt"])
        self.sched.load_state_dict(ck["sched"])
        self.step, self.losses, self.seconds = ck["step"], ck["losses"], ck["seconds"]

    def checkpoint(self) -> None:
        """Write the checkpoint atomically (a temporary file, then a rename) and redraw the loss curve."""
        import torch

        tmp = self.ckpt_path.with_suffix(".tmp")
        torch.save(
            {
                "recipe_key": self.recipe.key(),
                "step": self.step,
                "losses": self.losses,
                "seconds": self.seconds,
                "lora": {
                    f"{n}.{w}": getattr(m, f"lora_{w}").detach().clone() for n, m in self.wrapped.items() for w in "AB"
                },
                "opt": self.opt.state_dict(),
                "sched": self.sched.state_dict(),
            },
            tmp,
        )
        os.replace(tmp, self.ckpt_path)
        _plot(self.losses, self.out / "loss.png")


def _train_loop(run: _Run, backend, params: list, encoded, batches, total: int, progress: bool) -> tuple[int, float]:
    """Train from ``run.step`` to ``total``, checkpointing as the recipe says; return the tokens
    this run saw and when its loop started."""
    from tqdm import tqdm

    pad = backend.tokenizer.pad_token_id
    pad = pad if pad is not None else 0
    model = backend.model
    model.train()
    bar = tqdm(total=total, initial=run.step, disable=not progress, unit="step", desc="train")
    t_run = t_this = time.perf_counter()
    tokens_run = 0
    while run.step < total:
        loss, tokens = _train_step(model, run, params, [encoded[j] for j in batches[run.step]], pad)
        run.step += 1
        run.losses.append(loss)
        tokens_run += tokens
        bar.update(1)
        bar.set_postfix(loss=f"{sum(run.losses[-20:]) / len(run.losses[-20:]):.4f}")
        if run.step % run.recipe.checkpoint_every == 0 or run.step == total:
            run.seconds += time.perf_counter() - t_run
            t_run = time.perf_counter()
            run.checkpoint()
    bar.close()
    return tokens_run, t_this


def _train_step(model, run: _Run, params: list, ids_b: list[tuple[list[int], int]], pad: int) -> tuple[float, int]:
    """One optimiser step on one batch; return its loss (rounded as logged) and its token count."""
    import torch

    width = max(len(ids) for ids, _ in ids_b)
    ids = torch.full((len(ids_b), width), pad, dtype=torch.long)
    att = torch.zeros_like(ids)
    target = torch.full_like(ids, -100)
    for r, (seq, start) in enumerate(ids_b):
        ids[r, : len(seq)] = torch.tensor(seq)
        att[r, : len(seq)] = 1
        target[r, start : len(seq)] = torch.tensor(seq[start:])
    # position t predicts token t+1: keep the positions whose next token is an answer token
    nxt = target[:, 1:]
    where = nxt != -100
    hidden = model.model(input_ids=ids, attention_mask=att).last_hidden_state[:, :-1][where]
    logits = model.lm_head(hidden)
    loss = torch.nn.functional.cross_entropy(logits.float(), nxt[where])
    run.opt.zero_grad(set_to_none=True)
    loss.backward()
    torch.nn.utils.clip_grad_norm_(params, 1.0)
    run.opt.step()
    run.sched.step()
    return round(float(loss.detach()), 5), int(att.sum())


def install_folder(name: str, into: Path | None = None) -> Path:
    """The registry folder ``install`` would write ``name`` to; InputError for a name that is no
    file name or that a packaged model has (checked before a run, not after its hour of training)."""
    from .. import registry

    folder = Path(into) if into is not None else registry.user_models_dir()
    if not re.fullmatch(r"[A-Za-z0-9][\w.-]*", name):
        raise InputError(f"--install {name!r}: a model name is letters, digits, '.', '_' and '-'")
    packaged = (registry.MODELS_DIR / f"{name}.yaml").is_file()
    if packaged and folder.resolve() != registry.MODELS_DIR.resolve():
        raise InputError(
            f"--install {name!r}: a packaged model has that name; choose another (the packaged one "
            "would still be found first)"
        )
    return folder


def install(run: Path, name: str, into: Path | None = None) -> list[Path]:
    """Copy a run's adapter into a registry folder (``into``, default the user's models folder,
    ``registry.user_models_dir()``) as ``adapters/NAME.safetensors`` and write its entry
    ``NAME.yaml`` there; ``--model NAME`` finds it from then on. A soup's run folder (``soup.py``)
    installs the same way, its recipe the recipes of its parts."""
    import shutil

    import yaml

    from .. import registry
    from ..registry import registry_entry
    from ..backends.adapters import read_adapter_header, sha256_file

    run = Path(run)
    folder = install_folder(name, into)
    log = json.loads((run / "train_log.json").read_text(encoding="utf-8"))
    parts = log.get("parts") or [log]
    recipe = parts[0]["recipe"]
    base = registry_entry(recipe["base"])
    if base is None:  # a local transformers directory
        if not (Path(recipe["base"]) / "config.json").is_file():
            raise InputError(f"base model {recipe['base']!r} is neither a registry model nor a model directory")
        base = {"description": Path(recipe["base"]).name, "source": {"path": str(Path(recipe["base"]).resolve())}}
    dst = folder / "adapters" / f"{name}.safetensors"
    dst.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(run / "adapter.safetensors", dst)
    rank, alpha = read_adapter_header(dst)
    if "parts" in log:
        how = f"rosgpt-local soup --out RUN {' '.join(f'RUN_{i}' for i in range(1, len(parts) + 1))}"
        recipe_entry = {
            "soup": f"the mean of {len(parts)} runs' LoRA deltas (training/soup.py)",
            "train_seconds": round(sum(p["train_seconds"] for p in parts), 1),
            "parts": [_run_recipe(p, f"RUN_{i}") for i, p in enumerate(parts, 1)],
            "command": f"{how} --install {name}",
        }
    else:
        recipe_entry = _run_recipe(log, "RUN", install=name)
    entry = {
        "name": name,
        "description": f"{base['description']}, LoRA-specialised to the "
        f"{Path(recipe['ontology'] or 'ground_robot.yaml').stem} ontology"
        + (f" (a soup of {len(parts)} runs)" if "parts" in log else ""),
        "source": base["source"],
        "install": base.get("install"),
        "prompt_format": base.get("prompt_format", "chat_template"),
        "generation": base.get("generation", {}),
        "adapter": {
            "file": f"adapters/{name}.safetensors",
            "sha256": sha256_file(dst),
            "r": rank,
            "lora_alpha": alpha,
            "merge": "once at load",
        },
        "translator": dict(registry.TUNED_TRANSLATOR) | registry.languages_read(log),
        "recipe": recipe_entry,
    }
    path = folder / f"{name}.yaml"
    path.write_text(
        f"# Written by `rosgpt-local {'soup' if 'parts' in log else 'train'} --install {name}`; the recipe below "
        "rebuilds it.\n" + yaml.safe_dump(entry, sort_keys=False, width=100),
        encoding="utf-8",
    )
    return [dst, path]


def _run_recipe(log: dict, out: str, install: str | None = None) -> dict:
    """A training run's entry in a registry recipe: its figures, settings and command."""
    recipe = log["recipe"]
    flags = []
    for k, v in recipe.items():
        if v is None or k in ("base", "ontology", "checkpoint_every", "warmup", "slot_forms", "languages"):
            continue
        if (k == "phenomena_mix" and not recipe.get("phenomena")) or (k == "speech" and not v):
            continue
        flags.append(f"--{k.replace('_', '-')} {v}")
    if recipe.get("slot_forms") is False:
        flags.append("--no-slot-forms")
    if recipe.get("languages"):
        flags.append("--languages " + ",".join(f"{k}={v}" for k, v in recipe["languages"].items()))
    return {
        k: log[k]
        for k in (
            "samples",
            "steps",
            "train_tokens",
            "answer_tokens",
            "train_seconds",
            "final_loss_mean20",
            "torch_threads",
            "data_sha256",
            "data_files",
            "init_sha256",
        )
        if log.get(k) is not None
    } | {
        "settings": recipe,
        "command": f"rosgpt-local train --out {out} "
        + (f"--ontology {recipe['ontology']} " if recipe.get("ontology") else "")
        + " ".join(flags)
        + (f" --install {install}" if install else ""),
    }
