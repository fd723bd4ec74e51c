"""The training recipe end to end on the tiny random model: it learns, saves, resumes, installs,
and the installed entry loads with the adapter merged. Seconds, so it runs in CI."""

import pytest
import torch

from rosgpt_local import ModelError
from rosgpt_local.training.train import Recipe, install, train


@pytest.fixture(scope="module")
def recipe(tiny_model_dir):
    return Recipe(base=str(tiny_model_dir), samples=48, epochs=4, batch=8, lr=2e-2, rank=4, alpha=8,
                  threads=1, checkpoint_every=5)


@pytest.fixture(scope="module")
def run(recipe, tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    return out, train(recipe, out, progress=False)


def test_loss_goes_down_and_everything_is_written(run):
    out, log = run
    assert log["steps"] == log["planned_steps"] == 24 and not log["stopped_early"]
    first, last = sum(log["losses"][:3]) / 3, sum(log["losses"][-3:]) / 3
    assert last < 0.8 * first, (first, last)
    for f in ("adapter.safetensors", "checkpoint.pt", "loss.png", "train_log.json", "data.jsonl"):
        assert (out / f).stat().st_size > 0, f
    assert len((out / "data.jsonl").read_text().splitlines()) == 48


def test_a_run_stopped_and_resumed_ends_where_an_unbroken_one_does(recipe, run, tmp_path):
    from safetensors.torch import load_file

    train(recipe, tmp_path, progress=False, max_steps=7)
    with pytest.raises(Exception, match="--resume"):
        train(recipe, tmp_path, progress=False)
    log = train(recipe, tmp_path, progress=False, resume=True)
    assert log["steps"] == 24
    a, b = load_file(run[0] / "adapter.safetensors"), load_file(tmp_path / "adapter.safetensors")
    assert a.keys() == b.keys() and all(torch.allclose(a[k].float(), b[k].float(), atol=1e-3) for k in a)


def test_installed_entry_resolves_and_merges(run, tmp_path, monkeypatch, tiny_model_dir):
    from rosgpt_local import Translator, registry
    from rosgpt_local.backends.transformers_backend import TransformersBackend

    monkeypatch.setenv("ROSGPT_LOCAL_MODELS", str(tmp_path / "user"))   # the user's folder: the default
    paths = install(run[0], "tiny-tuned")
    assert paths == [tmp_path / "user" / "adapters" / "tiny-tuned.safetensors", tmp_path / "user" / "tiny-tuned.yaml"]
    assert not (registry.MODELS_DIR / "tiny-tuned.yaml").exists()
    entry = (tmp_path / "user" / "tiny-tuned.yaml").read_text()
    assert "sha256" in entry and "rosgpt-local train" in entry
    spec = registry.resolve_model("tiny-tuned")
    assert spec.adapter and spec.translator == {"prompt": "short", "few_shot": False, "segment": False,
                                                "ground": False}
    tuned = TransformersBackend(spec)
    base = TransformersBackend(registry.resolve_model(str(tiny_model_dir)))
    ids = torch.tensor([[1, 2, 3, 4]])
    with torch.no_grad():
        assert not torch.allclose(tuned.model(ids).logits, base.model(ids).logits)   # the adapter is in
    tr = Translator(backend=tuned)
    assert (tr.prompt, tr.few_shot) == ("short", False)        # the registry's settings apply
    assert Translator(backend=tuned, prompt="full").prompt == "full"   # explicit arguments win
    assert tr.translate("turn left").valid
    # an altered adapter is refused by its sha256, naming the file
    paths[0].write_bytes(paths[0].read_bytes()[:-8] + b"\0" * 8)
    with pytest.raises(ModelError, match="does not match its sha256"):
        TransformersBackend(registry.resolve_model("tiny-tuned"))


def test_merge_equals_the_wrapped_model(run, tiny_model_dir):
    """Serving merges B @ A into W; it must compute what training's LoRA layers computed."""
    from safetensors.torch import load_file

    from rosgpt_local.backends.transformers_backend import TransformersBackend
    from rosgpt_local.registry import resolve_model
    from rosgpt_local.backends.adapters import merge_adapter
    from rosgpt_local.training.lora import add_lora

    wrapped_b = TransformersBackend(resolve_model(str(tiny_model_dir)))
    layers = add_lora(wrapped_b.model, 4, 8)
    t = load_file(run[0] / "adapter.safetensors")
    for name, m in layers.items():
        m.lora_A.data.copy_(t[f"base_model.model.{name}.lora_A.weight"].float())
        m.lora_B.data.copy_(t[f"base_model.model.{name}.lora_B.weight"].float())
    merged_b = TransformersBackend(resolve_model(str(tiny_model_dir)))
    assert merge_adapter(merged_b.model, run[0] / "adapter.safetensors") == len(layers)
    ids = torch.tensor([[5, 6, 7, 8, 9]])
    with torch.no_grad():
        assert torch.allclose(wrapped_b.model(ids).logits, merged_b.model(ids).logits, atol=1e-4)


def test_adapter_for_another_model_is_refused(run, tmp_path):
    from rosgpt_local.backends.adapters import merge_adapter

    with pytest.raises(ModelError, match="which this model does not have"):
        merge_adapter(torch.nn.Sequential(torch.nn.Linear(2, 2)), run[0] / "adapter.safetensors")
    with pytest.raises(ModelError, match="is missing"):
        merge_adapter(torch.nn.Linear(2, 2), tmp_path / "none.safetensors")


def test_cli_train_refuses_bad_numbers(capsys):
    from rosgpt_local.cli import main

    assert main(["train", "--out", "/tmp/x", "--samples", "0"]) == 2
    assert "--samples must be >= 1" in capsys.readouterr().err


def test_a_run_can_start_from_an_installed_adapter(run, recipe, tmp_path, monkeypatch):
    """``--init NAME``: the LoRA factors start as that model's adapter (a run of no step saves it
    back unchanged), its sha256 goes into the log and the entry; another rank is refused."""
    import dataclasses

    from safetensors.torch import load_file

    from rosgpt_local import InputError, registry

    models = tmp_path / "models"
    monkeypatch.setenv("ROSGPT_LOCAL_MODELS", str(models))
    install(run[0], "tiny-tuned")
    warm = dataclasses.replace(recipe, init="tiny-tuned")
    assert warm.key() != recipe.key()
    log = train(warm, tmp_path / "warm", progress=False, max_steps=0)
    a, b = load_file(run[0] / "adapter.safetensors"), load_file(tmp_path / "warm" / "adapter.safetensors")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    assert log["init_sha256"] == registry.resolve_model("tiny-tuned").adapter["sha256"]
    install(tmp_path / "warm", "tiny-warm")
    assert "--init tiny-tuned" in (models / "tiny-warm.yaml").read_text()
    with pytest.raises(InputError, match="r=4"):
        train(dataclasses.replace(warm, rank=8), tmp_path / "other", progress=False, max_steps=0)


def test_a_run_folder_is_a_model_without_installing_it(run, tiny_model_dir):
    """``--model RUN``: a run folder anywhere serves as its installed entry would (its recipe's
    base, its adapter merged, the tuned prompt); an altered adapter is refused by the log's sha256."""
    import shutil

    from rosgpt_local import Translator, registry
    from rosgpt_local.backends.transformers_backend import TransformersBackend

    spec = registry.resolve_model(str(run[0]))
    assert spec.origin == "run" and spec.adapter and spec.translator == registry.TUNED_TRANSLATOR
    tuned, base = TransformersBackend(spec), TransformersBackend(registry.resolve_model(str(tiny_model_dir)))
    ids = torch.tensor([[1, 2, 3, 4]])
    with torch.no_grad():
        assert not torch.allclose(tuned.model(ids).logits, base.model(ids).logits)
    assert Translator(backend=tuned).prompt == "short"
    bad = run[0].parent / "bad-run"
    shutil.copytree(run[0], bad)
    (bad / "adapter.safetensors").write_bytes((bad / "adapter.safetensors").read_bytes()[:-8] + b"\0" * 8)
    with pytest.raises(ModelError, match="does not match its sha256"):
        TransformersBackend(registry.resolve_model(str(bad)))


def test_a_run_on_four_languages_installs_a_model_whose_translator_reads_them(recipe, tmp_path, monkeypatch):
    """``--languages``: the data mixes Spanish, French and German in (regenerated from the recipe
    as every shipped model's is), and the installed model tells its Translator to read them.
    ``--speech`` rides along: the recipe records it and its data regenerates with it."""
    import dataclasses
    import hashlib
    import json

    from rosgpt_local import Translator, registry
    from rosgpt_local.training.data import from_recipe
    from rosgpt_local.training.train import data_jsonl

    shares = {"es": 0.3, "fr": 0.2, "de": 0.2}
    multi = dataclasses.replace(recipe, samples=24, epochs=1, languages=shares, speech=0.3)
    plain = dataclasses.replace(recipe, samples=24, epochs=1)
    assert multi.key() != dataclasses.replace(multi, speech=0.0).key() != plain.key()
    assert dataclasses.replace(multi, languages=None, speech=0.0).key() == plain.key()
    log = train(multi, tmp_path / "run", progress=False)
    settings = json.loads((tmp_path / "run" / "train_log.json").read_text())["recipe"]
    assert settings["languages"] == shares and settings["speech"] == 0.3
    regenerated = data_jsonl(from_recipe(settings))
    assert hashlib.sha256(regenerated.encode()).hexdigest() == log["data_sha256"]
    monkeypatch.setenv("ROSGPT_LOCAL_MODELS", str(tmp_path / "user"))
    install(tmp_path / "run", "tiny-four")
    spec = registry.resolve_model("tiny-four")
    assert spec.translator["languages"] == ["en", "de", "es", "fr"]
    entry = (tmp_path / "user" / "tiny-four.yaml").read_text()
    assert "--languages es=0.3,fr=0.2,de=0.2" in entry and "--speech 0.3" in entry
    assert registry.run_folder(tmp_path / "run").translator["languages"] == ["en", "de", "es", "fr"]
    tr = Translator(model="tiny-four")
    assert tr.ontology.world.langs == ("en", "de", "es", "fr") and "metros" in tr.compiled.decode_schema_json()
    assert "metros" not in Translator(model=recipe.base).compiled.decode_schema_json()


@pytest.mark.parametrize(
    ("given", "match"),
    [
        ("es=0.7,fr=0.5", "leave some English"),
        ("it=0.2", "'it' is not one of de, es, fr"),
        ("es:0.2", "is not LANG=SHARE"),
        ("en=0.2", "'en' is not one of"),
    ],
)
def test_bad_language_shares_are_refused_before_any_training(given, match, tmp_path, capsys):
    from rosgpt_local.cli import main

    assert main(["train", "--out", str(tmp_path / "run"), "--languages", given]) == 2
    assert match in capsys.readouterr().err and not (tmp_path / "run").exists()
