"""Faults a user meets outside the happy path, each run for real and counted (issue 31): a damaged,
read-only or full model cache, a batch cut by a full disk or killed, numbers written oddly, input
files far too large, an output that cannot be written, a SIGTERM held by a slow client.

    python benchmarks/faults.py [--threads 2]
    python benchmarks/faults.py --quick --out RESULT.json     # CI's form: the numbers and the files (~20 s)

Every case runs the CLI (or the server) as a new process on the real default model, as a user's
next command would, and is judged by what came back: *recovered* (the same answers as a whole run,
with at most a warning line), *refused* (exit 2 and one clear line), or *lost* / *wrong* (records
gone, a wrong command without a word: each a defect). Writes results/faults.json; REPORT.md shows
it. The tests hold each case too (tests/test_cache_faults.py, test_limits.py, test_cli.py, ...).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT))

OUT = HERE / "results" / "faults.json"
TEXTS = ["turn left 90 degrees", "go to the kitchen", "move forward 2 meters"]
CODE = ("import json\nfrom rosgpt_local import Translator\ntr = Translator()\n"
        f"print(json.dumps([tr.translate(t).commands for t in {TEXTS!r}]))\n")


def _env(cache=None, **extra) -> dict:
    env = {**os.environ, **extra}
    if cache is not None:
        env["ROSGPT_LOCAL_CACHE"] = str(cache)
    return env


def _answers(cache) -> tuple[list | None, list[str], int]:
    p = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, env=_env(cache), cwd=ROOT)
    said = [ln for ln in p.stderr.splitlines() if ln.startswith("rosgpt-local: ")]
    try:
        return json.loads(p.stdout.splitlines()[-1]), said, p.returncode
    except (IndexError, ValueError):
        return None, said or p.stderr.splitlines()[-3:], p.returncode


def _cli(*args, stdout=subprocess.PIPE, env=None, preexec_fn=None):
    return subprocess.run([sys.executable, "-m", "rosgpt_local", *args], stdout=stdout, stderr=subprocess.PIPE,
                          text=True, cwd=ROOT, env=env, preexec_fn=preexec_fn, timeout=600)


def _flip(path: Path, at: int) -> None:
    data = bytearray(path.read_bytes())
    data[at] ^= 0x55
    path.write_bytes(bytes(data))


def _entries(cache: Path):
    models = sorted((p for p in (cache / "models").iterdir() if not p.name.startswith(".")),
                    key=lambda p: p.stat().st_mtime)
    return models, sorted((cache / "calibration").glob("*.pt"), key=lambda p: p.stat().st_mtime), \
        sorted((cache / "index").glob("*.pickle"))


def _mount(*args) -> bool:
    return subprocess.run(["mount", *args], capture_output=True).returncode == 0


def cache_faults(tmp: Path) -> list[dict]:
    cache = tmp / "cache"
    want, _, _ = _answers(cache)
    _answers(cache)  # the second run writes the calibration
    out = []

    def case(fault, damage):
        damage()
        got, said, code = _answers(cache)
        ok = got == want and code == 0
        out.append({"fault": fault, "outcome": "recovered" if ok else ("wrong" if got else "failed"),
                    "message": said[0] if said else "", "warnings": len(said)})

    def merged():
        return _entries(cache)[0][-1]

    case("model copy garbled inside its data (same size)",
         lambda: _flip(merged() / "model.safetensors", (merged() / "model.safetensors").stat().st_size // 2))
    case("model copy truncated", lambda: os.truncate(merged() / "model.safetensors", 4096))
    _answers(cache)  # the rebuilt copy's calibration
    case("calibration garbled", lambda: _flip(_entries(cache)[1][-1], _entries(cache)[1][-1].stat().st_size - 20))
    case("grammar index garbled (its header)", lambda: _flip(_entries(cache)[2][0], 40))
    case("tokenizer truncated", lambda: (merged() / "tokenizer.json").write_text(
        (merged() / "tokenizer.json").read_text(encoding="utf-8")[:-10], encoding="utf-8"))
    case("config and chat template edited", lambda: [
        (merged() / n).write_text((merged() / n).read_text(encoding="utf-8") + " ", encoding="utf-8")
        for n in ("config.json", "chat_template.jinja")])
    for c in _entries(cache)[1]:
        c.unlink()
    if _mount("--bind", str(cache), str(cache)) and _mount("-o", "remount,bind,ro", str(cache)):
        try:
            case("read-only cache (calibration not there yet)", lambda: None)
        finally:
            subprocess.run(["umount", str(cache)], check=False)
    small = tmp / "small"
    small.mkdir()
    if _mount("-t", "tmpfs", "-o", "size=4m", "tmpfs", str(small)):
        try:
            got, said, code = _answers(small)
            out.append({"fault": "full cache (4 MB free)", "outcome": "recovered" if got == want and code == 0
                        else "failed", "message": said[0] if said else "", "warnings": len(said)})
        finally:
            subprocess.run(["umount", str(small)], check=False)
    return out


def batch_faults(tmp: Path) -> list[dict]:
    src = tmp / "in.txt"
    lines = ["go home", "turn left", "move forward 1 meter", "rotate 90 degrees", "go to the kitchen"] * 2
    src.write_text("\n".join(lines) + "\n")
    out = []
    dst = tmp / "full.jsonl"

    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (900, 900))

    r = _cli("translate", "--batch", str(src), "--output", str(dst), preexec_fn=limit)
    kept = [ln for ln in dst.read_text().splitlines() if ln.strip()]
    whole = all(json.loads(ln) for ln in kept) and dst.read_bytes().endswith(b"\n")
    said = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
    out.append({"fault": "full disk in the middle of a batch", "outcome": "refused" if whole and r.returncode == 2
                else "lost", "message": said, "records_whole": len(kept)})
    r2 = _cli("translate", "--batch", str(src), "--output", str(dst), "--resume")
    recs = [json.loads(ln) for ln in dst.read_text().splitlines() if ln.strip()]
    done = sorted(x["line"] for x in recs)
    out.append({"fault": "the same batch resumed after the cut", "outcome": "recovered"
                if done == list(range(1, len(lines) + 1)) and r2.returncode == 0 else "lost",
                "message": r2.stderr.strip().splitlines()[0] if r2.stderr.strip() else "", "records": len(recs)})
    r3 = _cli("translate", "--batch", str(src), "--output", str(src))
    out.append({"fault": "--output is the input", "outcome": "refused" if r3.returncode == 2 and
                src.read_text().splitlines() == lines else "lost", "message": r3.stderr.strip().splitlines()[-1]})
    import fcntl

    other = tmp / "shared.jsonl"
    with open(other, "wb") as held:  # another batch writes it (its lock is an flock on the file)
        fcntl.flock(held.fileno(), fcntl.LOCK_EX)
        r4 = _cli("translate", "--batch", str(src), "--output", str(other))
    out.append({"fault": "a second batch writing the same --output", "outcome": "refused" if r4.returncode == 2
                and other.read_bytes() == b"" else "lost", "message": r4.stderr.strip().splitlines()[-1]})
    clamp = tmp / "clamp.txt"
    clamp.write_text("move forward 9 km\n")
    r5 = _cli("translate", "--batch", str(clamp), "--output", str(tmp / "clamp.jsonl"))
    rec = json.loads((tmp / "clamp.jsonl").read_text().splitlines()[0]) if r5.returncode == 0 else {}
    warned = [w for w in rec.get("warnings", []) if "clamped" in w]
    out.append({"fault": "a clamped value in a batch record", "outcome": "recovered" if warned else "wrong",
                "message": warned[0] if warned else r5.stderr.strip()[-200:]})
    return out


def text_faults(quick: bool = False) -> list[dict]:
    """The odd numbers. ``quick`` (CI) runs one of the three cases that load the real model, not
    all three: the other two (a second exponent form, forty clauses) are held by unit tests on the
    tiny model (tests/test_units.py, tests/test_translator.py), and each costs a model load."""
    out = []
    sci = (("move forward 1e3 meters", 1000),) + ((("move forward 2.5e2 meters", 250),) if not quick else ())
    for text, want in sci:
        r = _cli("translate", text)
        got = json.loads(r.stdout)[0]["params"].get("distance") if r.returncode == 0 else None
        out.append({"fault": f"scientific notation: {text!r}", "outcome": "recovered" if got == want else "wrong",
                    "message": f"distance {got}"})
    if not quick:
        r = _cli("translate", "--details", ", ".join(["turn left"] * 40))
        said = [w for w in (json.loads(r.stdout).get("warnings", []) if r.returncode == 0 else []) if "clauses" in w]
        out.append({"fault": "forty 'turn left' clauses (more than max_steps)", "outcome": "recovered" if said
                    else "wrong", "message": said[0] if said else r.stderr.strip()[-200:]})
    for text in ("move forward -3 meters", "move forward minus three meters", "move forward 1e308 meters",
                 "move forward minus one hundred and twenty meters", "move forward 12345678901234567890 meters"):
        r = _cli("translate", text)
        out.append({"fault": f"no command can carry it: {text!r}", "outcome": "refused" if r.returncode == 2
                    and len(r.stderr.strip().splitlines()) == 1 else "wrong",
                    "message": r.stderr.strip().splitlines()[-1] if r.stderr.strip() else r.stdout.strip()})
    return out


def file_faults(tmp: Path) -> list[dict]:
    import yaml

    from rosgpt_local.ontology import ontology_path
    from rosgpt_local.world import DEFAULT_WORLD_PATH

    out = []

    def refused(fault, *args, stdout=subprocess.PIPE):
        r = _cli(*args, stdout=stdout)
        lines = r.stderr.strip().splitlines()
        out.append({"fault": fault, "outcome": "refused" if r.returncode == 2 and len(lines) == 1 else "failed",
                    "message": lines[-1][:200] if lines else ""})

    onto = yaml.safe_load(ontology_path("ground_robot").read_text(encoding="utf-8"))
    onto["world"] = str(DEFAULT_WORLD_PATH)
    onto["description"] = "x" * 1_000_000
    (tmp / "big.yaml").write_text(yaml.safe_dump(onto))
    refused("an ontology description of 1 MB", "compile", "--check", str(tmp / "big.yaml"))
    deep = tmp / "deep.yaml"
    deep.write_text("name: x\nactions: " + "[" * 100_000 + "]" * 100_000 + "\n")
    refused("actions nested 100,000 deep", "compile", "--check", str(deep))
    bomb = ["name: x", 'a0: &a0 ["lol"]'] + [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 9)]
    (tmp / "bomb.yaml").write_text("\n".join(bomb + ["examples: [*a8]", "actions: []"]) + "\n")
    refused("a YAML alias bomb in examples", "compile", "--check", str(tmp / "bomb.yaml"))
    world = json.loads(DEFAULT_WORLD_PATH.read_text())
    world["bounds"] = [0, 0, 1e9, 10]
    (tmp / "huge.json").write_text(json.dumps(world))
    (tmp / "plan_ok.json").write_text('[{"action": "move", "params": {"is_forward": true, "distance": 1, '
                                      '"linear_speed": 0.5, "unit": "meter"}}]')
    refused("world bounds of 1e9 m", "execute", str(tmp / "plan_ok.json"), "--world", str(tmp / "huge.json"))
    world["bounds"] = [-150, -150, 150, 150]  # 300 m: 2.6 GB of 5 cm cells once; a coarser grid now
    (tmp / "large.json").write_text(json.dumps(world))
    r = _cli("execute", str(tmp / "plan_ok.json"), "--world", str(tmp / "large.json"), "--json")
    rep = json.loads(r.stdout) if r.returncode == 0 else {}
    out.append({"fault": "world bounds of 300 m", "outcome": "recovered" if rep.get("ok") else "failed",
                "message": f"exit {r.returncode}, {len(rep.get('steps', []))} step(s) done"})
    (tmp / "digits.json").write_text('[{"action": "move", "params": {"distance": ' + "9" * 5000 + "}}]")
    refused("a 5000-digit integer in a plan", "execute", str(tmp / "digits.json"))
    with open("/dev/full", "w") as full:
        refused("standard output on a full device", "compile", "--check", "ground_robot", stdout=full)
    return out


def shutdown_fault(tmp: Path) -> list[dict]:
    import requests

    from rosgpt_local.service import SHUTDOWN_S

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    log = open(tmp / "serve.log", "w")
    p = subprocess.Popen([sys.executable, "-m", "rosgpt_local", "serve", "--port", str(port)], stdout=log,
                         stderr=subprocess.STDOUT, cwd=ROOT)
    try:
        t0 = time.time()
        while time.time() - t0 < 300:
            try:
                if requests.get(f"http://127.0.0.1:{port}/healthz", timeout=2).json()["status"] == "ready":
                    break
            except requests.ConnectionError:
                time.sleep(0.2)
        slow = socket.create_connection(("127.0.0.1", port))
        slow.sendall(b"POST /api/translate HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n\r\n{")
        time.sleep(1.0)
        t = time.time()
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=SHUTDOWN_S + 30)
        took = time.time() - t
        slow.close()
    finally:
        if p.poll() is None:
            p.kill()
        log.close()
    return [{"fault": "SIGTERM while a client sends a slow body", "outcome": "recovered" if took < SHUTDOWN_S + 5
             else "failed", "message": f"exited after {took:.1f} s (deadline {SHUTDOWN_S} s)"}]


QUICK = ("numbers", "files")  # the kinds that need no copied cache, full disk or server: CI runs them


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--quick", action="store_true", help=f"only {' and '.join(QUICK)} (CI; tests/benchmarks)")
    ap.add_argument("--out", type=Path, default=OUT, help="results file (default results/faults.json)")
    a = ap.parse_args(argv)
    from run_benchmarks import machine

    res: dict = {"machine": machine(), "quick": a.quick}
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        kinds = {"cache": lambda: cache_faults(tmp), "batch": lambda: batch_faults(tmp), "numbers": lambda: text_faults(a.quick),
                 "files": lambda: file_faults(tmp), "shutdown": lambda: shutdown_fault(tmp)}
        for name, run in kinds.items():
            if a.quick and name not in QUICK:
                continue
            res[name] = run()
            for c in res[name]:
                print(f"{name:8s} {c['outcome']:9s} {c['fault']}: {c['message'][:110]}")
    res["seconds"] = round(time.perf_counter() - t0, 1)
    a.out.write_text(json.dumps(res, indent=1) + "\n", encoding="utf-8")
    bad = [c for k in kinds if k in res for c in res[k] if c["outcome"] not in ("recovered", "refused")]
    print(f"{len(bad)} faults not recovered or refused")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
