"""rosgpt-local: a thin command line over the Python API.

    rosgpt-local translate "TEXT" [--mode constrained|free] [--model M] [--ontology F]
    rosgpt-local translate --batch IN.txt --output OUT.jsonl
    rosgpt-local translate "TEXT" --backend openai --base-url http://HOST:PORT/v1 [--api-model NAME]
    rosgpt-local compile grammars/ground_robot.yaml
    rosgpt-local execute PLAN.json [--world F] [--png OUT.png] [--json]
    rosgpt-local run "TEXT" [--png OUT.png] [--mcap OUT.mcap] [--json]
    rosgpt-local serve [--host 127.0.0.1] [--port 5000] [--model M]
    rosgpt-local ros translator|executor|sim-robot [--ros 1|2] [ROS args: _param:=v topic:=/remap]
    rosgpt-local train --out DIR [--resume] [--samples N] [--install NAME]
    rosgpt-local soup --out DIR RUN RUN [...] [--install NAME]

Exit codes: 0 ok, 1 failure (model, plan, or a step that did not complete), 2 usage / bad input.
An unexpected error (a bug) is one line and exit 1; ``rosgpt-local --debug ...`` shows its traceback.
"""

from __future__ import annotations

import argparse
import errno
import json
import os
import stat
import sys
from pathlib import Path
from typing import Any, NoReturn

from . import __version__
from .backends import engine_help
from .wire import WIRE_FORMS
from .errors import (
    InputError,
    MissingExtraError,
    ModelError,
    ModelNotFoundError,
    OntologyError,
    PlanError,
    RosgptLocalError,
    WorldError,
)

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own usage errors also exit 2, with our prefix
        self.print_usage(sys.stderr)
        print(f"rosgpt-local: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(
        prog="rosgpt-local", description="Offline, ontology-constrained natural language -> ROSGPT robot commands."
    )
    p.add_argument("--debug", action="store_true", help="show the traceback of an unexpected error")
    p.add_argument("--version", action="version", version=f"rosgpt-local {__version__}")
    sub = p.add_subparsers(dest="cmd", required=True, parser_class=_Parser)
    _add_translate(sub)
    _add_compile(sub)
    _add_execute(sub)
    _add_run(sub)
    _add_serve(sub)
    _add_ros(sub)
    _add_train(sub)
    _add_soup(sub)
    _add_export(sub)
    _add_eval(sub)
    _add_new_robot(sub)
    return p


def _robot_opt(sp) -> None:
    from .ontology import packaged_robots  # the names --robot takes

    sp.add_argument("--robot", default=None, choices=packaged_robots(), help="a packaged robot (= --ontology NAME)")


def _model_opts(sp, robots: bool = False) -> None:
    """The options that choose the model and how it decodes (translate, run, serve). ``robots``
    (serve): ``--ontology`` is repeatable, each one more robot the server translates for."""
    sp.add_argument(
        "--model",
        default=None,
        help="registry name (default smollm2-135m-rosgpt, the tuned model; smollm2-135m-instruct is "
        "the base), model dir, .gguf file or hub id",
    )
    if robots:
        sp.add_argument(
            "--ontology",
            action="append",
            default=None,
            help="ontology file or packaged name (default ground_robot); repeatable: the first (or "
            "--robot) is the default robot, each other one a robot the server translates for too",
        )
    else:
        sp.add_argument("--ontology", default=None, help="ontology file or packaged name (default ground_robot)")
    _robot_opt(sp)
    sp.add_argument("--mode", default="constrained", help="constrained (default) or free")
    sp.add_argument("--threads", type=int, default=None, help="torch threads (default: torch's choice)")
    sp.add_argument(
        "--engine",
        default=None,
        help=engine_help(),
    )
    sp.add_argument(
        "--backend",
        choices=["local", "openai"],
        default="local",
        help="local (default: the model runs here) or openai: a remote OpenAI-compatible server "
        "(vLLM, llama.cpp server, Ollama, another rosgpt-local serve) decodes under our schema, "
        "and parsing, grounding and validation stay here",
    )
    sp.add_argument("--base-url", default=None, help="with --backend openai: the server's /v1 URL")
    sp.add_argument(
        "--api-model",
        default=None,
        help="with --backend openai: the model name (default: the server's first in /v1/models)",
    )
    sp.add_argument("--api-key", default=None, help="with --backend openai (default: $OPENAI_API_KEY, if set)")
    sp.add_argument(
        "--wire",
        choices=WIRE_FORMS,
        default="full",
        help="the commands' form: full (default: the ontology's wire schema, null where the text gave "
        "nothing) or rosgpt (what ROSGPT's own parsers read: a time-based step with the distance or "
        "angle it comes to, no null)",
    )
    sp.add_argument("--world", type=Path, default=None, help="a world file in place of the ontology's own (its places)")
    sp.add_argument(
        "--place-ids",
        action="store_true",
        help="place ids on the wire (living_room), as ROSGPT's TurtleBot3 parser reads them",
    )


def _add_translate(sub) -> None:
    t = sub.add_parser("translate", help="text -> ROSGPT JSON command list")
    t.add_argument("text", nargs="?", help="the command text")
    t.add_argument("--batch", type=Path, help="file with one command per line")
    t.add_argument("--output", type=Path, help="JSONL output for --batch (default: stdout)")
    t.add_argument(
        "--resume", action="store_true", help="with --batch and --output: keep the lines OUT already has, do the rest"
    )
    t.add_argument(
        "--details", action="store_true", help="print the full translation record (raw reply, warnings, dropped parts)"
    )
    _model_opts(t)


def _add_compile(sub) -> None:
    c = sub.add_parser("compile", help="ontology -> checked-in JSON schemas")
    c.add_argument("file", help="ontology file, or the name of a packaged one (ground_robot)")
    c.add_argument("--check", action="store_true", help="only report whether the checked-in schemas are stale (exit 1)")


def _add_execute(sub) -> None:
    e = sub.add_parser("execute", help="run a command list on the simulated robot")
    e.add_argument("plan", type=Path, help="JSON array of ROSGPT commands, or a --batch JSONL file")
    e.add_argument("--world", type=Path, default=None)
    e.add_argument("--png", type=Path, default=None)
    e.add_argument("--gif", type=Path, default=None)
    e.add_argument(
        "--mcap",
        type=Path,
        default=None,
        help="record the run (pose, twists, plan, step results, the house) as MCAP for Foxglove",
    )
    _live_opts(e)
    e.add_argument("--json", action="store_true", help="print the execution report as JSON")
    e.add_argument("--ontology", default=None, help="ontology the commands are checked against (default ground_robot)")
    _robot_opt(e)
    e.add_argument(
        "--strict",
        action="store_true",
        help="refuse what the wire schema refuses (default: accept null speeds, bare place names)",
    )


def _port(text: str) -> int:
    try:
        port = int(text)
    except ValueError:
        port = -1
    if not 0 <= port < 65536:
        raise argparse.ArgumentTypeError(f"a port is 0-65535 (0: any free one), not {text!r}")
    return port


def _live_opts(p) -> None:
    p.add_argument(
        "--foxglove",
        type=_port,
        nargs="?",
        const=8765,
        default=None,
        metavar="PORT",
        help="show the run live in Foxglove over its WebSocket protocol (default port 8765; the --mcap channels)",
    )
    p.add_argument(
        "--foxglove-wait",
        type=float,
        default=60.0,
        metavar="S",
        help="with --foxglove: seconds to wait for Foxglove to connect before the run plays (default 60)",
    )


def _add_run(sub) -> None:
    r = sub.add_parser("run", help="translate TEXT and execute it on the simulated robot")
    r.add_argument("text")
    r.add_argument("--png", type=Path, default=None)
    r.add_argument("--gif", type=Path, default=None)
    r.add_argument(
        "--mcap",
        type=Path,
        default=None,
        help="record the run (pose, twists, plan, step results, the house) as MCAP for Foxglove",
    )
    _live_opts(r)
    r.add_argument("--json", action="store_true")
    _model_opts(r)


def _add_serve(sub) -> None:
    s = sub.add_parser("serve", help="REST server (ROSGPT-compatible POST /rosgpt) and the web page")
    s.add_argument(
        "--host",
        default="127.0.0.1",
        help="interface to bind (default 127.0.0.1, this machine only; 0.0.0.0 exposes it to the network)",
    )
    s.add_argument("--port", type=int, default=5000)
    s.add_argument(
        "--foxglove",
        type=_port,
        default=None,
        metavar="PORT",
        help="also show every /api/execute run live in Foxglove, on this WebSocket port",
    )
    s.add_argument("--max-pending", type=int, default=8, help="requests queued for the model before 503 (default 8)")
    s.add_argument("--timeout", type=float, default=60.0, help="seconds per request, queueing included (default 60)")
    s.add_argument(
        "--cors-origin",
        action="append",
        default=[],
        metavar="ORIGIN",
        help="let pages from ORIGIN (scheme://host[:port], or *) call the API from a browser; "
        "repeatable; off by default",
    )
    s.add_argument(
        "--separate-models",
        action="store_true",
        help="each other robot loads its own merged model (~420 MB more each) instead of applying its "
        "adapter at run time over the served robot's weights (the default, where both are on one base)",
    )
    _model_opts(s, robots=True)


def _add_ros(sub) -> None:
    ros = sub.add_parser("ros", help="run a ROS node (needs rospy or rclpy; docs/ros.md)")
    ros.add_argument("node", choices=["translator", "executor", "sim-robot"])
    ros.add_argument("--ros", type=int, choices=[1, 2], default=None, help="ROS version (default: what is importable)")
    ros.add_argument(
        "ros_args",
        nargs=argparse.REMAINDER,
        help="ROS 1: _param:=value and name:=remap; ROS 2: --ros-args -p param:=value -r name:=remap",
    )


def _add_train(sub) -> None:
    tr = sub.add_parser("train", help="fine-tune the model on data generated from the ontology (LoRA, CPU)")
    tr.add_argument("--out", type=Path, required=True, help="run folder: checkpoint, adapter, log, loss curve")
    tr.add_argument("--resume", action="store_true", help="go on from the run folder's checkpoint")
    from .training.train import Recipe

    d = Recipe()
    tr.add_argument(
        "--samples",
        type=int,
        default=None,
        help=f"(default {d.samples}; with --ontology, sized by the ontology: its actions, values and places)",
    )
    for name, typ in (
        ("seed", int),
        ("epochs", int),
        ("batch", int),
        ("lr", float),
        ("rank", int),
        ("alpha", float),
        ("threads", int),
        ("phenomena", float),
        ("phenomena_mix", int),
        ("speech", float),
    ):
        flag, default = f"--{name.replace('_', '-')}", getattr(d, name)
        tr.add_argument(flag, type=typ, default=default, help=f"(default {default})")
    tr.add_argument("--base", default=d.base, help=f"base model (default {d.base})")
    tr.add_argument("--ontology", default=None, help="ontology file or packaged name (default ground_robot)")
    tr.add_argument("--init", default=None, help="a registry model whose adapter the run starts from")
    tr.add_argument("--max-steps", type=int, default=None, help="stop after this many steps (smoke runs)")
    tr.add_argument(
        "--languages",
        default=None,
        metavar="LANG=SHARE,...",
        help="the share of samples in other languages, e.g. es=0.2,fr=0.2,de=0.2 (default: English alone)",
    )
    tr.add_argument(
        "--no-slot-forms",
        dest="slot_forms",
        action="store_false",
        help="say no quantity's slot forms (the data of a recipe from before they existed)",
    )
    tr.add_argument(
        "--install",
        default=None,
        metavar="NAME",
        help="then install it as registry model NAME in the user's models folder ($ROSGPT_LOCAL_MODELS, "
        "default ~/.local/share/rosgpt_local/models): adapters/NAME.safetensors and NAME.yaml",
    )


def _add_soup(sub) -> None:
    so = sub.add_parser("soup", help="one adapter from several training runs: the mean of their LoRA deltas")
    so.add_argument("runs", nargs="+", type=Path, metavar="RUN", help="run folders of `train` (two or more)")
    so.add_argument("--out", type=Path, required=True, help="the soup's run folder: adapter and log")
    so.add_argument("--install", default=None, metavar="NAME", help="then install it as registry model NAME")


def _language_shares(given: str | None) -> dict[str, float] | None:
    """``--languages es=0.2,fr=0.2`` as {"es": 0.2, "fr": 0.2}; InputError naming what is wrong."""
    if not given:
        return None
    from .training.data import check_language_shares

    out: dict[str, float] = {}
    for part in given.split(","):
        lang, _, share = part.strip().partition("=")
        try:
            out[lang] = float(share)
        except ValueError:
            raise InputError(f"--languages: {part!r} is not LANG=SHARE (es=0.2)") from None
    try:
        return check_language_shares(out)
    except ValueError as e:
        raise InputError(f"--languages: {e}") from None


def _cmd_soup(args) -> int:
    from .training.soup import soup
    from .training.train import install, install_folder

    if args.install:
        install_folder(args.install)
    log = soup(args.runs, args.out)
    print(f"soup of {len(log['parts'])} runs, rank {log['rank']}: {args.out}/adapter.safetensors", file=sys.stderr)
    if args.install:
        for path in install(args.out, args.install):
            print(f"wrote {path}", file=sys.stderr)
    return 0


def _add_export(sub) -> None:
    from .export import GGUF_TYPES

    ex = sub.add_parser("export", help="a tuned model as GGUF (llama.cpp, ollama) or its adapter in PEFT's layout")
    what = ex.add_mutually_exclusive_group(required=True)
    what.add_argument("--gguf", type=Path, help="OUT.gguf: the merged model, with OUT.schema.json, OUT.prompt.json ...")
    what.add_argument("--peft", type=Path, help="a folder: adapter_config.json + adapter_model.safetensors")
    ex.add_argument("--model", default=None, help="registry name (default: the robot's tuned model)")
    ex.add_argument("--ontology", default=None, help="ontology file or packaged name (default ground_robot)")
    _robot_opt(ex)
    ex.add_argument("--type", choices=GGUF_TYPES, default="q8_0", help="GGUF weight type (default q8_0)")


def _add_new_robot(sub) -> None:
    nr = sub.add_parser("new-robot", help="write a commented ontology and world to start a robot from")
    nr.add_argument("name", help="the robot's name: NAME.yaml and NAME_world.json")
    nr.add_argument("--dir", type=Path, default=Path("."), help="where to write them (default: here)")


def _cmd_new_robot(args) -> int:
    from .scaffold import new_robot

    for path in new_robot(args.name, args.dir):
        print(f"wrote {path}", file=sys.stderr)
    print(
        f"next: edit them, then `rosgpt-local compile {args.dir / (args.name + '.yaml')}` (docs/new-robot.md)",
        file=sys.stderr,
    )
    return 0


def _add_eval(sub) -> None:
    ev = sub.add_parser("eval", help="score a model on your own labelled commands (JSONL; docs/new-robot.md)")
    ev.add_argument("file", type=Path, help='JSON lines: {"text": ..., "steps": [...]} or {"text": ..., "gold": [...]}')
    _model_opts(ev)
    ev.add_argument("--output", type=Path, default=None, help="each row's record, JSONL")
    ev.add_argument("--show", type=int, default=20, help="misses printed on stderr (default 20)")


def _cmd_eval(args) -> int:
    from .evaluate import evaluate, load_labelled
    from .ontology import load_ontology

    if args.show < 0:
        raise InputError(f"--show must be >= 0, got {args.show}")
    if args.wire != "full":  # the labels are in the full form (or converted to it from steps)
        raise InputError("eval scores the full wire form; --wire rosgpt is for consumers, not for scoring")
    onto = load_ontology(args.ontology).with_world(args.world, args.place_ids)
    rows = load_labelled(args.file, onto)  # a bad line fails here, before the model loads
    if args.output is not None and args.output.resolve() == args.file.resolve():
        raise InputError("--output is the labelled file itself; choose another path")
    if args.output is not None and not args.output.parent.is_dir():
        raise InputError(f"--output {str(args.output)!r}: its folder does not exist")
    from tqdm import tqdm

    bar = tqdm(total=len(rows), desc="scoring", unit="cmd", file=sys.stderr)
    score = evaluate(_translator(args), rows, progress=lambda i, n: bar.update(1))
    bar.close()
    if args.output is not None:
        lines = [json.dumps(r, ensure_ascii=False) + "\n" for r in score.records]
        args.output.write_text("".join(lines), encoding="utf-8")
    misses = [r for r in score.records if not r["exact"]]
    for r in misses[: args.show]:
        print(
            f"miss {r['id']}: {r['text']!r}\n  got  {json.dumps(r['commands'])}\n  want {json.dumps(r['gold'])}",
            file=sys.stderr,
        )
    summary = score.to_dict()
    print(
        f"{summary['exact']} of {summary['n']} exact ({100 * summary['exact_rate']:.1f} %), "
        f"{100 * summary['valid_rate']:.1f} % valid, p50 {summary['latency_ms_p50']} ms",
        file=sys.stderr,
    )
    print(json.dumps(summary))
    return 0


def _cmd_export(args) -> int:
    from .export import export_gguf, export_peft

    if args.gguf:
        paths = export_gguf(args.gguf, args.ontology, args.model, args.type)
    else:
        paths = export_peft(args.peft, args.ontology, args.model)
    for path in paths:
        print(f"wrote {path}", file=sys.stderr)
    return 0


def _cmd_train(args) -> int:
    from .training.heldout import heldout_texts
    from .training.train import Recipe, install, install_folder, train

    if args.samples is None:
        args.samples = Recipe.samples
        if args.ontology:
            from .ontology import load_ontology
            from .training.train import suggested_samples

            args.samples = suggested_samples(load_ontology(args.ontology))
            print(f"--samples {args.samples}: sized for {args.ontology} (give --samples to choose)", file=sys.stderr)
    for name in ("samples", "epochs", "batch", "rank", "threads"):
        if getattr(args, name) < 1:
            raise InputError(f"--{name} must be >= 1, got {getattr(args, name)}")
    if not (args.lr > 0 and args.alpha > 0):
        raise InputError("--lr and --alpha must be > 0")
    from .training.data import check_share
    from .training.phenomena import MIXES

    for name in ("phenomena", "speech"):
        try:
            check_share(f"--{name}", getattr(args, name))
        except ValueError as e:
            raise InputError(str(e)) from None

    if args.phenomena_mix not in MIXES:
        raise InputError(f"--phenomena-mix must be one of {sorted(MIXES)}, got {args.phenomena_mix}")
    recipe = Recipe(
        base=args.base,
        ontology=args.ontology,
        samples=args.samples,
        seed=args.seed,
        epochs=args.epochs,
        batch=args.batch,
        lr=args.lr,
        rank=args.rank,
        alpha=args.alpha,
        threads=args.threads,
        phenomena=args.phenomena,
        phenomena_mix=args.phenomena_mix,
        init=args.init,
        slot_forms=args.slot_forms,
        languages=_language_shares(args.languages),
        speech=args.speech,
    )
    if args.install:
        install_folder(args.install)  # a name that cannot be installed fails now, not after the run
    log = train(recipe, args.out, exclude=heldout_texts(), resume=args.resume, max_steps=args.max_steps)
    print(
        f"{log['samples']} samples, {log['steps']} steps, {log['train_seconds']:.0f} s, "
        f"final loss {log['final_loss_mean20']}; {args.out}/adapter.safetensors",
        file=sys.stderr,
    )
    if args.install:
        for path in install(args.out, args.install):
            print(f"wrote {path}", file=sys.stderr)
    return 0


def _check_model_args(args) -> None:
    """Refuse a contradictory model choice before anything loads."""
    from .backends import check_engine
    from .translator import check_mode

    check_mode(args.mode)
    check_engine(args.engine)
    remote = {"--base-url": args.base_url, "--api-model": args.api_model, "--api-key": args.api_key}
    local = {"--model": args.model, "--engine": args.engine, "--threads": args.threads}
    if args.backend == "openai":
        if not args.base_url:
            raise InputError("--backend openai needs --base-url, e.g. --base-url http://127.0.0.1:5000/v1")
        if any(v is not None for v in local.values()):
            raise InputError(
                f"{', '.join(k for k, v in local.items() if v is not None)}: for the local backend only; "
                "with --backend openai the server chooses (--api-model names its model)"
            )
    elif any(v is not None for v in remote.values()):
        raise InputError(f"{', '.join(k for k, v in remote.items() if v is not None)}: only with --backend openai")


def _service_config(args, **more):
    """The model settings of ``args`` (``_model_opts``) as the service's record: the CLI, the
    server and the ROS node build a Translator from the same one (``service.build_translator``)."""
    from .service import ServiceConfig

    return ServiceConfig(
        model=args.model,
        ontology=args.ontology,
        mode=args.mode,
        threads=args.threads,
        engine=args.engine,
        backend=args.backend,
        base_url=args.base_url,
        api_model=args.api_model,
        api_key=args.api_key or os.environ.get("OPENAI_API_KEY"),
        wire=args.wire,
        world=str(args.world) if args.world else None,
        place_ids=args.place_ids,
        **more,
    )


def _translator(args):
    from .service import build_translator

    _check_model_args(args)
    return build_translator(_service_config(args))


def _notes(r) -> None:
    """A translation's warnings and the parts of its text that became no step, on stderr."""
    for w in r.warnings:
        print(f"warning: {w}", file=sys.stderr)
    for d in r.dropped:
        print(f"not done: {d['text']} ({d['reason']})", file=sys.stderr)


def _cmd_translate(args) -> int:
    from .translator import check_text

    if (args.text is None) == (args.batch is None):
        raise InputError("give either TEXT or --batch FILE (not both)")
    if args.text is not None:
        check_text(args.text)  # fail fast, before loading the model
        r = _translator(args).translate(args.text)
        print(json.dumps(r.to_dict() if args.details else r.commands, ensure_ascii=False))
        _notes(r)
        return 0 if r.valid else 1
    if not args.batch.is_file():
        raise InputError(f"batch file {str(args.batch)!r} does not exist")
    if args.resume and not args.output:
        raise InputError("--resume needs --output: the file whose lines are kept")
    lines = args.batch.read_bytes().split(b"\n")
    if lines and lines[-1] == b"":
        lines.pop()
    out = BatchOutput.open(args.output, args.batch, lines, args.resume) if args.output else BatchOutput(None)
    try:
        tr = _translator(args)  # after the output is checked and locked: a bad path costs no load
        from tqdm import tqdm

        if out.done:
            print(f"resuming: {len(out.done)} of {len(lines)} lines already in {args.output}", file=sys.stderr)
        n_bad = out.bad
        for lineno, raw in enumerate(tqdm(lines, desc="translating", unit="cmd", file=sys.stderr), 1):
            if lineno not in out.done:
                rec = _batch_record(tr, lineno, raw)
                n_bad += not rec["valid"]
                out.write(rec, len(lines))
    finally:
        out.close()
    print(f"{len(lines)} lines, {len(lines) - n_bad} valid, {n_bad} not", file=sys.stderr)
    return 1 if n_bad else 0  # docs/cli.md, exit codes: a line that did not translate is a failure


def _batch_record(tr, lineno: int, raw: bytes) -> dict[str, Any]:
    """One line's record; a line that cannot be translated gets its error (the batch goes on)."""
    rec: dict[str, Any] = {"line": lineno}
    try:
        r = tr.translate(raw.decode("utf-8").rstrip("\r"))
        rec.update(r.batch_record())
    except (UnicodeDecodeError, InputError, ModelError) as e:  # a model failure included
        why = f"not valid UTF-8 ({e.reason} at byte {e.start})" if isinstance(e, UnicodeDecodeError) else str(e)
        rec.update(
            text=_line_text(raw), commands=None, valid=False, error=f"line {lineno}: {why}", warnings=[], latency_ms=0.0
        )
    return rec


def _line_text(raw: bytes) -> str:
    return raw.decode("utf-8", "replace").rstrip("\r")


class BatchOutput:
    """Where a batch's records go: stdout, or an ``--output`` file that is checked and locked
    before the model loads (not the input itself, not a directory, one writer at a time), that
    never ends in half a record (a failed write is cut back to the last whole one, and the
    message counts what the file holds), and that ``--resume`` continues."""

    def __init__(self, f, path: Path | None = None):
        self.f, self.path = f, path
        self.done: set[int] = set()  # line numbers the file already holds (--resume)
        self.bad = 0  # of those, the records that are not valid
        self.size = 0  # bytes of whole records in the file
        self.regular = False  # a regular file (cut back and resumed); a device is only written

    @classmethod
    def open(cls, path: Path, src: Path, lines: list[bytes], resume: bool) -> BatchOutput:
        import fcntl

        if path.is_dir():
            raise InputError(f"--output {str(path)!r} is a directory; give a file path")
        if path.exists() and os.path.samefile(path, src):
            raise InputError(f"--output {str(path)!r} is the --batch input; writing it would destroy the input")
        try:
            f = open(path, "r+b" if path.exists() else "w+b", buffering=0)
        except OSError as e:
            raise InputError(f"cannot write --output {str(path)!r}: {e.strerror or e}") from None
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            raise InputError(f"--output {str(path)!r} is being written by another batch") from None
        out = cls(f, path)
        out.regular = stat.S_ISREG(os.fstat(f.fileno()).st_mode)  # not a device such as /dev/full
        if resume and out.regular:
            out._keep(lines)
        if out.regular:
            os.ftruncate(f.fileno(), out.size)  # a fresh batch starts empty; a resumed one loses a half record
            f.seek(out.size)
        return out

    def _keep(self, lines: list[bytes]) -> None:
        """Read the whole records already written; refuse a file written from another input."""
        data = self.f.read()
        for raw in data.split(b"\n")[:-1]:  # the part after the last newline is half a record
            try:
                rec = json.loads(raw)
                n = rec["line"]
            except (ValueError, KeyError, TypeError):
                raise InputError(f"--resume: {str(self.path)!r} has a line that is no batch record") from None
            said = str(rec.get("text", "")).strip()
            if not isinstance(n, int) or not 1 <= n <= len(lines) or said != _line_text(lines[n - 1]).strip():
                where = f"{str(self.path)!r} line {len(self.done) + 1}"
                raise InputError(f"--resume: {where} is not a record of this input (another --batch file?)")
            self.done.add(n)
            self.bad += not rec.get("valid")
            self.size += len(raw) + 1

    def write(self, rec: dict, total: int) -> None:
        text = json.dumps(rec, ensure_ascii=False) + "\n"
        if self.f is None:
            try:
                sys.stdout.write(text)
                sys.stdout.flush()
            except OSError as e:  # a closed pipe
                raise InputError(f"cannot write the output after {rec['line'] - 1} of {total} lines: {e}") from None
            return
        data, sent = text.encode("utf-8"), 0
        try:
            while sent < len(data):  # an unbuffered write may take part of it
                sent += self.f.write(data[sent:])
        except OSError as e:  # a full disk, a file size limit: cut back to the last whole record
            if self.regular:
                os.ftruncate(self.f.fileno(), self.size)
            n = len(self.done)
            raise InputError(f"cannot write the output after {n} of {total} lines: {e.strerror or e}") from None
        self.size += len(data)
        self.done.add(rec["line"])

    def close(self) -> None:
        if self.f is not None:
            try:
                self.f.close()  # the lock goes with it
            except OSError:
                pass


def _cmd_compile(args) -> int:
    from .compiler import compile_file, stale_schemas
    from .ontology import ontology_path

    file = ontology_path(args.file)
    if args.check:
        stale = stale_schemas(file)
        for s in stale:
            print(f"stale: {s}")
        if not stale:
            print(f"up to date: {file}")
        return 1 if stale else 0
    for path in compile_file(file):
        print(f"wrote {path}")
    return 0


def _open_mcap(args):
    """--mcap, opened before the model loads or the robot moves (a bad path is exit 2 at once)."""
    if not getattr(args, "mcap", None):
        return None
    from .extras import require

    require("mcap", "--mcap")
    if args.mcap.is_dir():
        raise InputError(f"--mcap {str(args.mcap)!r} is a directory; give a file path")
    try:
        return open(args.mcap, "wb")
    except OSError as e:
        raise InputError(f"cannot write --mcap {str(args.mcap)!r}: {e.strerror or e}") from None


def _open_live(args):
    """--foxglove: the live view, started before the model loads (a port in use is exit 2 at once)."""
    if getattr(args, "foxglove", None) is None:
        return None
    if not args.foxglove_wait >= 0:
        raise InputError(f"--foxglove-wait must be 0 or more seconds, got {args.foxglove_wait}")
    from .sim.live import LiveView

    return LiveView(args.foxglove)


def _show_live(view, world, report, commands, text, wait: float) -> None:
    """Play the run on the live view once a client is there; close the view either way."""
    try:
        print(f"live view: {view.url} (in Foxglove: Open connection -> Foxglove WebSocket)", file=sys.stderr)
        if not view.wait_for_client(wait):
            print(f"rosgpt-local: no Foxglove client subscribed in {wait:g} s; the run was not shown", file=sys.stderr)
            return
        n = view.play(world, report, commands, text)
        print(f"live view: played {n} messages", file=sys.stderr)
    finally:
        view.close()


def _execute_and_report(commands, args, mcap=None, text=None, live=None) -> int:
    from .ontology import load_ontology
    from .sim.simulate import simulate
    from .world import load_world

    onto = load_ontology(args.ontology)
    world = load_world(args.world) if args.world else onto.world  # the robot's own world by default
    report = simulate(commands, onto, world, strict=getattr(args, "strict", False))
    if mcap is not None:
        from .sim.mcap_record import write_mcap

        try:
            write_mcap(mcap, world, report, commands, text)
        except OSError as e:
            raise InputError(f"cannot write --mcap {str(args.mcap)!r}: {e.strerror or e}") from None
        print(f"recording: {args.mcap}", file=sys.stderr)
    if args.json:
        print(json.dumps(report.to_dict(), indent=2, allow_nan=False))  # strict JSON, never NaN
    else:
        print(report.summary())
    if args.png or args.gif:
        from .sim.render import render_gif, render_png

        if args.png:
            render_png(world, report, args.png)
            print(f"picture: {args.png}", file=sys.stderr)
        if args.gif:
            render_gif(world, report, args.gif)
            print(f"animation: {args.gif}", file=sys.stderr)
    if live is not None:
        _show_live(live, world, report, commands, text, args.foxglove_wait)
    return 0 if report.ok else 1


def _cmd_execute(args) -> int:
    from .plans import load_plan

    plan = load_plan(args.plan)
    return _execute_and_report(plan, args, _open_mcap(args), live=_open_live(args))


def _cmd_run(args) -> int:
    from .translator import check_text

    check_text(args.text)
    mcap = _open_mcap(args)
    live = _open_live(args)
    try:
        r = _translator(args).translate(args.text)
    except BaseException:
        _drop(mcap, args, live)
        raise
    print(f"text: {r.text}\ncommands ({r.latency_ms:.0f} ms): {json.dumps(r.commands)}", file=sys.stderr)
    _notes(r)
    if not r.valid:
        print(f"rosgpt-local: translation failed: {r.status}: {r.error}", file=sys.stderr)
        _drop(mcap, args, live)
        return 1
    return _execute_and_report(r.commands, args, mcap, r.text, live)


def _drop(mcap, args, live=None) -> None:
    """Nothing ran: leave no empty recording behind, and no live view open."""
    if mcap is not None:
        mcap.close()
        os.unlink(args.mcap)
    if live is not None:
        live.close()


def _cmd_serve(args) -> int:
    import ipaddress
    import logging

    from .extras import EXTRAS, require

    for module in EXTRAS["server"]:
        require(module, "serve")
    import uvicorn

    from .server import SHUTDOWN_S, ServerConfig, create_app
    from .server.app import check_origin

    if not 0 < args.port < 65536:
        raise InputError(f"--port must be 1-65535, got {args.port}")
    if args.max_pending < 1 or args.timeout <= 0:
        raise InputError(f"--max-pending must be >= 1 and --timeout > 0 (got {args.max_pending}, {args.timeout})")
    _check_model_args(args)
    origins = tuple(check_origin(o) for o in args.cors_origin)
    try:
        loopback = args.host == "localhost" or ipaddress.ip_address(args.host).is_loopback
    except ValueError:
        loopback = False
    if not loopback:
        print(
            f"rosgpt-local: warning: binding {args.host}: the API is reachable from the network and has no "
            "authentication",
            file=sys.stderr,
        )
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s: %(message)s")
    live = None
    if args.foxglove is not None:
        from .sim.live import LiveView

        live = LiveView(args.foxglove)
        print(f"rosgpt-local: live view of every /api/execute run: {live.url}", file=sys.stderr)
    app = create_app(
        ServerConfig.of(
            _service_config(
                args, max_pending=args.max_pending, timeout_s=args.timeout, share_weights=not args.separate_models
            ),
            cors_origins=origins,
            live=live,
            ontologies=tuple(args.more_ontologies),
        )
    )
    print(
        f"rosgpt-local: serving on http://{args.host}:{args.port}/ (model loading; GET /healthz for readiness)",
        file=sys.stderr,
    )
    uvicorn.run(app, host=args.host, port=args.port, log_level="info", timeout_graceful_shutdown=SHUTDOWN_S)
    return 0


def _cmd_ros(args) -> int:
    from .ros.adapter import make_adapter

    node_names = {"translator": "rosgpt_translator", "executor": "rosgpt_executor", "sim-robot": "rosgpt_sim_robot"}
    ad = make_adapter(node_names[args.node], args.ros, [sys.argv[0], *args.ros_args])
    if args.node == "sim-robot":
        from .ros.sim_robot_node import SimRobotNode

        SimRobotNode(ad).run()
        return 0
    if args.node == "executor":
        from .ros.executor_node import ExecutorNode

        ExecutorNode(ad)
    else:
        from .ros.translator_node import TranslatorNode
        from .server import ServerConfig, create_app

        def rest_app(service, worker, on_rosgpt):  # the node's REST API: the server's app over its service
            return create_app(ServerConfig.of(service, on_rosgpt=on_rosgpt), worker=worker)

        TranslatorNode(ad, rest_app)
    ad.spin()
    return 0


# Commands that load a model, do one job and end: the console script leaves them without the
# interpreter's teardown (``console``).
_ONE_SHOT = ("translate", "run", "eval")


def console() -> NoReturn:
    """The ``rosgpt-local`` console script: ``main``, then the exit. After a one-shot command the
    process ends at once (``os._exit``): tearing down torch and a loaded model costs ~0.5 s of
    the wall time a person waits for one translation, and nothing is left to do then (every
    file the command wrote is closed, both output streams are flushed here). Other commands
    (a server, a training run) exit as Python does."""
    argv = sys.argv[1:]
    code = main(argv)
    if argv and argv[0] in _ONE_SHOT:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):  # closed, or a reader gone: nothing more can be said there
                pass
        os._exit(code)
    sys.exit(code)


def main(argv: list[str] | None = None) -> int:
    """The ``rosgpt-local`` command line; returns the exit code (docs/cli.md, "Exit codes")."""
    args = _parser().parse_args(argv)
    if args.cmd == "serve":  # --ontology repeated: the default robot (--robot, else the first), then the others
        given = args.ontology or []
        default = args.robot or (given[0] if given else None)
        args.ontology, args.more_ontologies = default, given if args.robot else given[1:]
    elif getattr(args, "robot", None):
        if args.ontology:
            print("rosgpt-local: error: give --robot or --ontology, not both", file=sys.stderr)
            return 2
        args.ontology = args.robot
    try:
        code = {
            "translate": _cmd_translate,
            "compile": _cmd_compile,
            "execute": _cmd_execute,
            "run": _cmd_run,
            "serve": _cmd_serve,
            "ros": _cmd_ros,
            "train": _cmd_train,
            "soup": _cmd_soup,
            "export": _cmd_export,
            "eval": _cmd_eval,
            "new-robot": _cmd_new_robot,
        }[args.cmd](args)
        sys.stdout.flush()  # a full or closed stdout fails here, not at exit as an ignored exception
        return code
    except OSError as e:
        if e.errno not in _OUTPUT_ERRNOS or e.filename is not None:
            return _internal_error(args, e)
        _drop_stdout()  # nothing more can be written there, and exiting must not try again
        if e.errno == errno.EPIPE:  # the reader went away (``| head``): quiet, as a tool SIGPIPE ends
            return 141
        print(f"rosgpt-local: error: cannot write the output ({e.strerror})", file=sys.stderr)
        return 2  # as a batch's --output that cannot be written (docs/cli.md)
    except RosgptLocalError as e:
        print(f"rosgpt-local: error: {e}", file=sys.stderr)
        # Bad input of any kind (text, files, model name) is a usage error; a model that fails
        # while running is not.
        usage = (InputError, PlanError, OntologyError, WorldError, ModelNotFoundError, MissingExtraError)
        return 2 if isinstance(e, usage) else 1
    except KeyboardInterrupt:
        return 130
    except Exception as e:  # noqa: BLE001 - a bug: one line for the user, the traceback on request
        return _internal_error(args, e)


# A write to stdout that cannot succeed: a full disk, a closed pipe, a device error.
_OUTPUT_ERRNOS = {errno.ENOSPC, errno.EPIPE, errno.EIO, errno.EFBIG, errno.EDQUOT}


def _drop_stdout() -> None:
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _internal_error(args, e: Exception) -> int:
    if args.debug or os.environ.get("ROSGPT_DEBUG"):
        raise e
    print(
        f"rosgpt-local: internal error: {type(e).__name__}: {e} (a bug; run again with --debug for the "
        "traceback, and please report it)",
        file=sys.stderr,
    )
    return 1
