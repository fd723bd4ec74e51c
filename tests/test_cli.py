"""The CLI as a user runs it: a real subprocess, on the tiny model (fast) or no model at all."""

import json
import subprocess
import sys

import pytest

from conftest import REPO


def cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "rosgpt_local", *args], capture_output=True, text=True,
                          cwd=REPO, timeout=timeout)


def test_translate_text_prints_a_command_list(tiny_model_dir):
    r = cli("translate", "go to the kitchen", "--model", str(tiny_model_dir))
    assert r.returncode == 0, r.stderr
    from rosgpt_local import load_ontology
    from rosgpt_local.compiler import compile_ontology

    compile_ontology(load_ontology()).validate_wire(json.loads(r.stdout))   # ROSGPT's wire schema, or it raises


@pytest.mark.parametrize("engine", ["loop", "fast-int8"])
def test_translate_on_another_engine(tiny_model_dir, engine):
    r = cli("translate", "turn right", "--model", str(tiny_model_dir), "--engine", engine)
    assert r.returncode == 0, r.stderr
    from rosgpt_local import load_ontology
    from rosgpt_local.compiler import compile_ontology

    compile_ontology(load_ontology()).validate_wire(json.loads(r.stdout))


def test_batch_survives_bad_lines(tiny_model_dir, tmp_path):
    src = tmp_path / "in.txt"
    src.write_bytes(b"go to the kitchen\n\xff\xfe broken bytes\n   \nturn left\n" + b"y" * 1200 + b"\nrotate 90 degrees\n")
    out = tmp_path / "out.jsonl"
    r = cli("translate", "--batch", str(src), "--output", str(out), "--model", str(tiny_model_dir))
    assert r.returncode == 1, r.stderr    # three lines failed: the batch says so (docs/cli.md, "Exit codes")
    assert "6 lines, 3 valid, 3 not" in r.stderr
    recs = [json.loads(line) for line in out.read_text().splitlines()]
    assert [x["line"] for x in recs] == [1, 2, 3, 4, 5, 6]
    assert recs[0]["valid"] and recs[3]["valid"] and recs[5]["valid"]
    assert "not valid UTF-8" in recs[1]["error"] and recs[1]["commands"] is None
    assert "text is empty" in recs[2]["error"]
    assert "the limit is 1000" in recs[4]["error"]
    for x in recs:
        assert set(x) == {"line", "text", "commands", "valid", "error", "warnings", "latency_ms"}
    assert "translating" in r.stderr  # the progress bar


@pytest.mark.parametrize("args,code,msg", [
    (["translate", "   "], 2, "text is empty"),
    (["translate", "go home", "--mode", "fast"], 2, "unknown mode 'fast'"),
    (["translate", "--batch", "/nonexistent/in.txt"], 2, "does not exist"),
    (["translate"], 2, "give either TEXT or --batch"),
    (["translate", "go", "--model", "no-such-model"], 2, "unknown model 'no-such-model'"),
    (["translate", "go", "--engine", "turbo"], 2, "unknown engine 'turbo'; allowed: fast, fast-exact, fast-fp32, fast-int8, loop"),
    (["serve", "--engine", "turbo"], 2, "unknown engine 'turbo'"),
    (["bogus"], 2, "invalid choice"),
    (["execute", "/nonexistent/plan.json"], 2, "does not exist"),
])
def test_usage_errors_exit_2(args, code, msg):
    r = cli(*args)
    assert r.returncode == code, (r.stdout, r.stderr)
    assert msg in r.stderr


def test_compile_check_detects_fresh_schema():
    r = cli("compile", "--check", "grammars/ground_robot.yaml")
    assert r.returncode == 0, r.stdout


def test_execute_plan_file_and_png(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([
        {"action": "rotate", "params": {"angular_velocity": 30, "angle": 90, "is_clockwise": False, "unit": "degrees"}},
        {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "kitchen"}}},
    ]))
    png = tmp_path / "out.png"
    r = cli("execute", str(plan), "--png", str(png), "--json")
    assert r.returncode == 0, r.stderr
    rep = json.loads(r.stdout)
    assert rep["ok"] and [s["status"] for s in rep["steps"]] == ["done", "done"]
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_execute_batch_jsonl_and_malformed_plan(tmp_path):
    good = tmp_path / "b.jsonl"
    good.write_text(json.dumps({"text": "go home", "commands": [
        {"action": "go_to_goal", "params": {"location": {"type": "str", "value": "living room"}}}]}) + "\n")
    assert cli("execute", str(good)).returncode == 0
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    r = cli("execute", str(bad))
    assert r.returncode == 2 and "line 1: not JSON" in r.stderr
    rejected = tmp_path / "rej.json"
    rejected.write_text(json.dumps([{"action": "take_picture", "params": {}}]))
    r = cli("execute", str(rejected))
    assert r.returncode == 1 and "unknown action 'take_picture'" in r.stdout


def test_a_clean_batch_exits_0(tiny_model_dir, tmp_path):
    src, out = tmp_path / "in.txt", tmp_path / "out.jsonl"
    src.write_text("go home\nturn left\n")
    r = cli("translate", "--batch", str(src), "--output", str(out), "--model", str(tiny_model_dir))
    assert r.returncode == 0 and "2 lines, 2 valid, 0 not" in r.stderr, r.stderr


@pytest.mark.parametrize("target,msg", [
    ("/nonexistent/o.jsonl", "cannot write --output '/nonexistent/o.jsonl': No such file or directory"),
    ("DIR", "is a directory; give a file path"),
    ("/dev/full", "cannot write the output after 0 of 1 lines: No space left on device"),
])
def test_batch_output_errors_are_usage_errors_not_tracebacks(tiny_model_dir, tmp_path, target, msg):
    src = tmp_path / "in.txt"
    src.write_text("go home\n")
    target = str(tmp_path) if target == "DIR" else target
    r = cli("translate", "--batch", str(src), "--output", target, "--model", str(tiny_model_dir))
    assert r.returncode == 2, r.stderr
    assert msg in r.stderr and "Traceback" not in r.stderr


def test_batch_goes_on_after_a_model_failure(tiny_model_dir, tmp_path, monkeypatch):
    """Fault injection: the model fails on one line; that line gets an error record, the rest run."""
    from rosgpt_local import ModelError, Translator
    from rosgpt_local.cli import main

    real = Translator.translate

    def flaky(self, text, mode=None):
        if text == "explode":
            raise ModelError("model 'tiny' failed while generating: injected")
        return real(self, text, mode)

    monkeypatch.setattr(Translator, "translate", flaky)
    src, out = tmp_path / "in.txt", tmp_path / "out.jsonl"
    src.write_text("go home\nexplode\nturn left\n")
    assert main(["translate", "--batch", str(src), "--output", str(out), "--model", str(tiny_model_dir)]) == 1
    recs = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["valid"] for r in recs] == [True, False, True]
    assert recs[1]["error"] == "line 2: model 'tiny' failed while generating: injected"


@pytest.mark.parametrize("content,msg", [
    ('"move"', "expected a command list, a command, ROSGPT's sequence or its {\"text\", \"json\"} envelope, got str"),
    ('{"action": "sequence", "params": {"action": "move"}}', "a sequence's 'params' must be a list of commands, got dict"),
    ('{"text": "1. move", "json": ""}', "the envelope's 'json' is empty: no command in it"),
    ('{"text": "x", "commands": null, "error": "boom"}\n', "line 1: commands is null (translation failed: boom)"),
    ("", "is empty"),
    ('[{"action": "move", "params": {"distance": NaN, "is_forward": true, "linear_speed": 0.5}}]',
     "non-finite number (nan) at [0].params.distance; JSON numbers must be finite"),
    ('[{"action": "rotate", "params": {"angle": Infinity, "is_clockwise": true, "angular_velocity": 30}}]',
     "non-finite number (inf) at [0].params.angle"),
    ('[{"action": "move", "params": {"distance": 1e999, "is_forward": true, "linear_speed": 0.5}}]',
     "non-finite number (inf) at [0].params.distance"),
    ('{"text": "x", "commands": [{"action": "move", "params": {"distance": -Infinity}}], "error": null}\n',
     "non-finite number (-inf) at [0].params.distance"),
    ("[" * 100000 + "]" * 100000, "nested too deeply to be a plan"),
])
def test_execute_rejects_bad_plan_files(tmp_path, content, msg):
    p = tmp_path / "plan.json"
    p.write_text(content)
    r = cli("execute", str(p))
    assert r.returncode == 2 and msg in r.stderr, r.stderr


def test_execute_writes_a_gif(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([{"action": "move", "params": {"linear_speed": 0.5, "distance": 0.5,
                                                               "is_forward": True, "unit": "meter"}}]))
    gif = tmp_path / "run.gif"
    r = cli("execute", str(plan), "--gif", str(gif))
    assert r.returncode == 0, r.stderr
    assert gif.read_bytes()[:6] in (b"GIF87a", b"GIF89a")


def test_serve_refuses_a_bad_cors_origin_before_loading_anything():
    r = cli("serve", "--cors-origin", "http://page.example/", "--port", "1", timeout=60)
    assert r.returncode == 2 and "CORS origin 'http://page.example/'" in r.stderr and "Traceback" not in r.stderr


def test_an_unexpected_error_is_one_line_unless_debug(tmp_path, monkeypatch, capsys):
    """A bug anywhere (here injected into the executor) reaches the user as one line and exit 1;
    --debug shows the traceback."""
    import rosgpt_local.sim.executor as ex
    from rosgpt_local.cli import main

    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps([{"action": "rotate", "params": {"is_clockwise": True, "angle": 10,
                                                                 "angular_velocity": 30, "unit": "degrees"}}]))

    def broken(*a, **k):
        raise RuntimeError("injected bug")

    monkeypatch.setattr(ex, "execute_plan", broken)
    assert main(["execute", str(plan)]) == 1
    err = capsys.readouterr().err
    assert err.strip().splitlines() == ["rosgpt-local: internal error: RuntimeError: injected bug (a bug; run again "
                                        "with --debug for the traceback, and please report it)"]
    with pytest.raises(RuntimeError, match="injected bug"):
        main(["--debug", "execute", str(plan)])


def test_batch_refuses_its_own_input_as_output(tiny_model_dir, tmp_path):
    src = tmp_path / "in.txt"
    src.write_text("go home\nturn left\n")
    r = cli("translate", "--batch", str(src), "--output", str(src), "--model", str(tiny_model_dir))
    assert r.returncode == 2 and "is the --batch input" in r.stderr, r.stderr
    assert src.read_text() == "go home\nturn left\n"   # nothing lost


def _records(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_a_killed_batch_resumes_where_it_stopped(tiny_model_dir, tmp_path):
    """A batch cut off mid-write (two whole records and half a third) goes on with --resume: the
    whole records are kept as they are, the half one is redone, every line ends with one record."""
    src, out = tmp_path / "in.txt", tmp_path / "out.jsonl"
    src.write_text("go home\nturn left\nmove forward 1 meter\nrotate 90 degrees\n")
    assert cli("translate", "--batch", str(src), "--output", str(out), "--model", str(tiny_model_dir)).returncode == 0
    whole = out.read_bytes().split(b"\n")
    out.write_bytes(b"\n".join(whole[:2]) + b"\n" + whole[2][:20])   # as a kill mid-write leaves it
    kept = out.read_bytes()[: len(whole[0]) + len(whole[1]) + 2]
    r = cli("translate", "--batch", str(src), "--output", str(out), "--resume", "--model", str(tiny_model_dir))
    assert r.returncode == 0, r.stderr
    assert "resuming: 2 of 4 lines already in" in r.stderr and "4 lines, 4 valid, 0 not" in r.stderr
    assert out.read_bytes().startswith(kept)
    assert [x["line"] for x in _records(out)] == [1, 2, 3, 4]
    other = tmp_path / "other.txt"
    other.write_text("stop\nturn right\nstop\nstop\n")
    r = cli("translate", "--batch", str(other), "--output", str(out), "--resume", "--model", str(tiny_model_dir))
    assert r.returncode == 2 and "is not a record of this input" in r.stderr, r.stderr
    assert [x["line"] for x in _records(out)] == [1, 2, 3, 4]   # refused before anything was written


def test_two_batches_cannot_write_one_output(tiny_model_dir, tmp_path):
    import fcntl

    src, out = tmp_path / "in.txt", tmp_path / "out.jsonl"
    src.write_text("go home\n")
    with open(out, "wb") as held:   # another batch holds the file
        fcntl.flock(held.fileno(), fcntl.LOCK_EX)
        r = cli("translate", "--batch", str(src), "--output", str(out), "--model", str(tiny_model_dir))
    assert r.returncode == 2 and "is being written by another batch" in r.stderr, r.stderr


def test_a_write_that_fails_mid_batch_leaves_only_whole_records(tiny_model_dir, tmp_path):
    """A real write failure (the process's file size limit, as a full disk would) partway through
    a record: the file is cut back to its whole records and the message counts exactly those."""
    import re
    import resource
    import signal

    src, out = tmp_path / "in.txt", tmp_path / "out.jsonl"
    src.write_text("go home\nturn left\nmove forward 1 meter\nrotate 90 degrees\ngo to the kitchen\n")
    cli("translate", "go home", "--model", str(tiny_model_dir))   # the model's caches written, unlimited

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # EFBIG instead of a signal
        resource.setrlimit(resource.RLIMIT_FSIZE, (700, 700))

    r = subprocess.run([sys.executable, "-m", "rosgpt_local", "translate", "--batch", str(src), "--output", str(out),
                        "--model", str(tiny_model_dir)], capture_output=True, text=True, cwd=REPO, timeout=300,
                       preexec_fn=limit)
    assert r.returncode == 2, r.stderr
    m = re.search(r"cannot write the output after (\d+) of 5 lines", r.stderr)
    assert m, r.stderr
    data = out.read_bytes()
    assert data.endswith(b"\n") or data == b""
    assert len(_records(out)) == int(m.group(1)) < 5


def test_batch_records_carry_the_translations_warnings(tiny_model_dir, tmp_path):
    from rosgpt_local import Translator
    from rosgpt_local.cli import main

    texts = ["move forward 9000 meters", "turn left 7000 degrees", "go home"]
    src, out = tmp_path / "in.txt", tmp_path / "out.jsonl"
    src.write_text("\n".join(texts) + "\n")
    main(["translate", "--batch", str(src), "--output", str(out), "--model", str(tiny_model_dir)])
    tr = Translator(model=str(tiny_model_dir))
    assert [x["warnings"] for x in _records(out)] == [tr.translate(t).warnings for t in texts]


@pytest.mark.parametrize("argv, fast", [(["translate", "x"], True), (["run", "x"], True), (["eval", "f"], True),
                                        (["serve"], False), (["compile"], False), ([], False)])
def test_the_console_script_ends_a_one_shot_command_without_teardown(monkeypatch, argv, fast):
    """After translate, run and eval the process ends at once (``os._exit``, skipping ~0.5 s of
    torch's teardown) with main's exit code and both streams flushed; other commands exit as
    Python does. main itself is what the subprocess tests above run end to end."""
    from rosgpt_local import cli as cli_module

    ended = []
    monkeypatch.setattr(sys, "argv", ["rosgpt-local", *argv])
    monkeypatch.setattr(cli_module, "main", lambda a: 3 if a == argv else pytest.fail(f"main got {a}"))
    monkeypatch.setattr(cli_module.os, "_exit", lambda code: ended.append(("_exit", code)) or sys.exit(code))
    monkeypatch.setattr(sys.stdout, "flush", lambda: ended.append(("flush", "stdout")))
    with pytest.raises(SystemExit) as e:
        cli_module.console()
    assert e.value.code == 3
    assert ended == ([("flush", "stdout"), ("_exit", 3)] if fast else [])


def test_serve_takes_more_robots_by_repeating_ontology_and_refuses_a_bad_one_before_loading(tmp_path, capsys):
    """``serve --ontology A --ontology B`` (or ``--robot R --ontology B``): the first (or R) is the
    default robot, the rest are more robots; a missing file or a robot name taken twice stops the
    server before any model loads, naming the file."""
    from rosgpt_local.cli import main

    assert main(["serve", "--ontology", "ground_robot", "--ontology", str(tmp_path / "nope.yaml")]) == 2
    assert "nope.yaml: ontology file not found" in capsys.readouterr().err
    twin = tmp_path / "uav2.yaml"
    twin.write_text((REPO / "rosgpt_local" / "grammars" / "uav.yaml").read_text(encoding="utf-8"), encoding="utf-8")
    assert main(["serve", "--robot", "uav", "--ontology", str(twin)]) == 2
    assert "names its robot 'uav', as uav does" in capsys.readouterr().err
