"""A soup (training/soup.py) of two real runs on the tiny model: its merged weights are the mean
of the runs' merged weights, it installs with the recipes of both runs, and bad input is refused
with the run named. Seconds, so it runs in CI."""

import dataclasses
import json

import pytest
import torch

from rosgpt_local import InputError
from rosgpt_local.training.soup import soup
from rosgpt_local.training.train import Recipe, install, train


@pytest.fixture(scope="module")
def runs(tiny_model_dir, tmp_path_factory):
    recipe = Recipe(base=str(tiny_model_dir), samples=24, epochs=2, batch=8, lr=2e-2, rank=4, alpha=8,
                    threads=1, checkpoint_every=50)
    out = []
    for seed in (1, 2):
        folder = tmp_path_factory.mktemp(f"run{seed}")
        train(dataclasses.replace(recipe, seed=seed), folder, progress=False)
        out.append(folder)
    return out


def _merged(tiny_model_dir, adapter):
    from rosgpt_local.backends.adapters import merge_adapter
    from rosgpt_local.backends.transformers_backend import TransformersBackend
    from rosgpt_local.registry import resolve_model

    model = TransformersBackend(resolve_model(str(tiny_model_dir))).model
    merge_adapter(model, adapter)
    return {k: v.detach().clone() for k, v in model.state_dict().items()}


def test_the_soups_weights_are_the_mean_of_the_runs_weights(runs, tmp_path, tiny_model_dir):
    log = soup(runs, tmp_path / "soup")
    assert (log["rank"], log["alpha"]) == (8, 16) and len(log["parts"]) == 2
    a, b, s = (_merged(tiny_model_dir, r / "adapter.safetensors") for r in (*runs, tmp_path / "soup"))
    changed = [k for k in s if not torch.equal(a[k], b[k])]
    assert changed, "the two runs differ"
    for k in changed:
        assert torch.allclose(s[k], (a[k] + b[k]) / 2, atol=2e-3), k  # fp16 factors in the file
        assert not torch.allclose(s[k], a[k], atol=1e-6), k


def test_a_soup_installs_with_every_runs_recipe_and_resolves(runs, tmp_path, monkeypatch):
    from rosgpt_local import registry

    monkeypatch.setenv("ROSGPT_LOCAL_MODELS", str(tmp_path / "user"))
    soup(runs, tmp_path / "soup")
    install(tmp_path / "soup", "tiny-soup")
    entry = registry.registry_entry("tiny-soup")
    assert (entry["adapter"]["r"], entry["adapter"]["lora_alpha"]) == (8, 16)
    parts = registry.recipe_parts(entry["recipe"])
    assert [p["settings"]["seed"] for p in parts] == [1, 2]
    assert all(p["data_sha256"] and p["command"].startswith("rosgpt-local train --out RUN_") for p in parts)
    assert entry["recipe"]["command"] == "rosgpt-local soup --out RUN RUN_1 RUN_2 --install tiny-soup"
    assert registry.resolve_model("tiny-soup").adapter["sha256"] == entry["adapter"]["sha256"]
    assert registry.resolve_model(str(tmp_path / "soup")).adapter  # the soup's folder, as a run's


def test_bad_soups_are_refused_naming_the_run(runs, tmp_path):
    with pytest.raises(InputError, match="two or more"):
        soup(runs[:1], tmp_path / "one")
    with pytest.raises(InputError, match="not a finished training run"):
        soup([runs[0], tmp_path], tmp_path / "none")
    other = tmp_path / "other"
    other.mkdir()
    (other / "adapter.safetensors").write_bytes((runs[1] / "adapter.safetensors").read_bytes())
    log = json.loads((runs[1] / "train_log.json").read_text())
    log["recipe"]["ontology"] = "uav"
    (other / "train_log.json").write_text(json.dumps(log))
    with pytest.raises(InputError, match=f"{other}: ontology 'uav'"):
        soup([runs[0], other], tmp_path / "mixed")
    soup(runs, tmp_path / "ab")
    with pytest.raises(InputError, match="a soup already"):
        soup([tmp_path / "ab", runs[0]], tmp_path / "aab")


def test_cli_soup_refuses_a_single_run(runs, tmp_path, capsys):
    from rosgpt_local.cli import main

    assert main(["soup", "--out", str(tmp_path / "s"), str(runs[0])]) == 2
    assert "two or more" in capsys.readouterr().err


def test_slot_forms_are_a_recipe_setting_that_old_recipes_lack():
    """A run records ``slot_forms``; a recipe from before the setting drew no slot forms, and its
    checkpoint key is what it was; ``--no-slot-forms`` is in the command of a run without them."""
    from rosgpt_local.training.data import from_recipe
    from rosgpt_local.training.train import _run_recipe

    st = {"ontology": "robotic_arm", "samples": 200, "seed": 3}
    plain, forms = from_recipe(st), from_recipe({**st, "slot_forms": True})
    said = " ".join(s.text for s in forms)
    assert plain != forms and "a period of" in said and "a period of" not in " ".join(s.text for s in plain)
    assert Recipe().slot_forms and Recipe().key() != Recipe(slot_forms=False).key()
    log = {"recipe": {**dataclasses.asdict(Recipe(ontology="robotic_arm")), "slot_forms": False}}
    assert _run_recipe(log, "RUN")["command"].endswith("--no-slot-forms")
    assert "slot" not in _run_recipe({"recipe": dataclasses.asdict(Recipe())}, "RUN")["command"]
