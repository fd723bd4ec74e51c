"""Bring your own robot, as a path (docs/new-robot.md): ``new-robot`` scaffolds an ontology that
compiles as written, ``train --ontology`` runs on it, ``eval`` scores a user's labelled commands
with the benchmarks' rules, and the run serves from its folder and, installed, from the user's
models folder by name. The tiny model stands in for the 135M one (the path, not the accuracy)."""

from __future__ import annotations

import json

import pytest

from rosgpt_local.cli import main


@pytest.fixture(scope="module")
def robot(tmp_path_factory):
    folder = tmp_path_factory.mktemp("robot")
    assert main(["new-robot", "vacuum", "--dir", str(folder)]) == 0
    return folder / "vacuum.yaml"


def test_the_scaffold_compiles_and_refuses_to_overwrite(robot, capsys):
    from rosgpt_local.convert import to_wire
    from rosgpt_local.ontology import load_ontology

    assert main(["compile", str(robot)]) == 0
    assert robot.with_suffix(".schema.json").is_file() and robot.with_suffix(".decode.schema.json").is_file()
    onto = load_ontology(robot)
    assert [a.name for a in onto.actions] == ["go_to", "clean", "move", "dock"]
    assert to_wire(onto, list(onto.examples[0].steps))[0] == [
        {"action": "clean", "params": {"room": {"type": "str", "value": "kitchen"}, "mode": "normal"}}
    ]
    capsys.readouterr()
    assert main(["new-robot", "vacuum", "--dir", str(robot.parent)]) == 2
    assert "already exist(s); nothing was written" in capsys.readouterr().err
    assert main(["new-robot", "Bad-Name", "--dir", str(robot.parent)]) == 2


def test_a_template_article_before_a_place_is_not_doubled(robot, tmp_path):
    """Issue 30: "vacuum the the toilet" (a template's "the" and the place form's)."""
    import re

    from rosgpt_local.ontology import load_ontology
    from rosgpt_local.training.data import generate

    text = robot.read_text().replace('say: ["clean {room}"', 'say: ["clean the {room}"')
    (tmp_path / "vacuum.yaml").write_text(text)
    (tmp_path / "vacuum_world.json").write_text((robot.parent / "vacuum_world.json").read_text())
    texts = [s.text for s in generate(load_ontology(tmp_path / "vacuum.yaml"), 300, seed=0)]
    assert any(re.search(r"clean the \w", t, re.I) for t in texts)
    assert not [t for t in texts if re.search(r"\b(the|a|an) (the|a|an)\b", t, re.I)]


def test_samples_are_sized_by_the_ontology(robot):
    from rosgpt_local.ontology import load_ontology
    from rosgpt_local.training.train import suggested_samples

    vacuum, ground = suggested_samples(load_ontology(robot)), suggested_samples(load_ontology("ground_robot"))
    assert 1500 <= vacuum <= 2500 and 800 <= ground <= 5000
    small = robot.read_text().split("  - name: clean")[0] + "\nexamples: []\n"
    assert suggested_samples(load_ontology(_write(robot.parent / "one.yaml", small))) == 800   # the floor


def _write(path, text):
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def run(robot, tiny_model_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "vacuum-run"
    args = ["train", "--out", str(out), "--ontology", str(robot), "--base", str(tiny_model_dir),
            "--samples", "24", "--batch", "4", "--rank", "4", "--alpha", "8", "--max-steps", "2"]
    assert main(args) == 0
    return out


def test_eval_scores_labelled_commands_with_the_benchmarks_rules(robot, run, tmp_path, capsys):
    """Labelled with what the model itself answers, every row is exact; the same rows with a
    wrong answer are not. Both forms of label (decoding ``steps``, wire ``gold``) are read."""
    from rosgpt_local import Translator

    texts = ["vacuum the kitchen", "dock", "drive back 2 meters"]
    tr = Translator(ontology=str(robot), model=str(run))
    own = [tr.translate(t).commands for t in texts]
    rows = [{"text": t, "gold": c} for t, c in zip(texts, own, strict=True)]
    rows.append({"text": "go to the bedroom", "steps": [{"action": "go_to", "room": "bedroom"}]})
    labelled = tmp_path / "mine.jsonl"
    labelled.write_text("".join(json.dumps(r) + "\n" for r in rows))
    capsys.readouterr()
    out = tmp_path / "records.jsonl"
    assert main(["eval", str(labelled), "--ontology", str(robot), "--model", str(run), "--output", str(out)]) == 0
    summary = json.loads(capsys.readouterr().out)
    records = [json.loads(x) for x in out.read_text().splitlines()]
    assert summary["n"] == 4 and summary["valid_rate"] == 1.0
    assert [r["exact"] for r in records[:3]] == [True, True, True]
    assert records[3]["gold"] == [{"action": "go_to", "params": {"room": {"type": "str", "value": "bedroom"}}}]
    assert records[3]["exact"] == (records[3]["commands"] == records[3]["gold"])
    wrong = [{"text": t, "gold": [{"action": "dock", "params": {}}] if c != [{"action": "dock", "params": {}}] else []}
             for t, c in zip(texts, own, strict=True)]
    labelled.write_text("".join(json.dumps(r) + "\n" for r in wrong))
    assert main(["eval", str(labelled), "--ontology", str(robot), "--model", str(run)]) == 0
    assert json.loads(capsys.readouterr().out)["exact"] == 0


@pytest.mark.parametrize(
    "line, message",
    [
        ("not json", "mine.jsonl:1: not JSON"),
        ('{"steps": []}', 'expected an object with a "text" string'),
        ('{"text": "dock"}', 'give the answer as "steps"'),
        ('{"text": "dock", "steps": [{"action": "fly"}]}', "the answer is not one 'vacuum' can give"),
        ('{"text": "x", "gold": [{"action": "go_to", "params": {"room": {"type": "str", "value": "attic"}}}]}',
         "the answer is not one 'vacuum' can give"),
    ],
)
def test_eval_refuses_a_bad_line_by_number_before_loading_a_model(robot, tmp_path, capsys, line, message):
    labelled = tmp_path / "mine.jsonl"
    labelled.write_text(line + "\n")
    assert main(["eval", str(labelled), "--ontology", str(robot), "--model", "no-such-model"]) == 2
    assert message in capsys.readouterr().err


def test_eval_refuses_what_it_cannot_score(robot, tmp_path, capsys):
    labelled = tmp_path / "mine.jsonl"
    labelled.write_text('{"text": "dock", "steps": [{"action": "dock"}]}\n')
    for extra, message in ((["--wire", "rosgpt"], "eval scores the full wire form"),
                           (["--output", str(labelled)], "--output is the labelled file itself"),
                           (["--output", str(tmp_path / "no" / "r.jsonl")], "its folder does not exist"),
                           (["--show", "-1"], "--show must be >= 0")):
        assert main(["eval", str(labelled), "--ontology", str(robot), *extra]) == 2, extra
        assert message in capsys.readouterr().err, extra


def test_an_installed_run_is_found_by_name_in_the_users_folder(robot, run, tmp_path, monkeypatch, capsys):
    from rosgpt_local import registry
    from rosgpt_local.training.train import install

    monkeypatch.setenv("ROSGPT_LOCAL_MODELS", str(tmp_path / "models"))
    install(run, "vacuum-tiny")
    assert (tmp_path / "models" / "vacuum-tiny.yaml").is_file() and not (registry.MODELS_DIR / "vacuum-tiny.yaml").exists()
    capsys.readouterr()
    assert main(["translate", "--ontology", str(robot), "--model", "vacuum-tiny", "clean the kitchen"]) == 0
    assert isinstance(json.loads(capsys.readouterr().out), list)
