"""Commands in Spanish, French and German, scored beside English on each robot's default model.

    python benchmarks/languages.py [--langs en,es,fr,de] [--robots ...] [--every 1] [--threads 2]
                                   [--speech] [--model CANDIDATE --out results/languages_CANDIDATE.json]

The sets are ``benchmarks/data/<robot>_dev_<lang>.jsonl`` (LANGUAGES.md: written in each language,
gold in canonical form, frozen before any training in these languages); English is the robot's
own dev set. Row i of every language runs before row i + 1 of any, robot by robot, so a slow
minute of the machine falls on all languages alike. Each row is scored as the dev sets are
(``metrics.py``); beside the accuracy, the p50 latency and the text's length in the model's
tokens per language, since tokenisation makes some languages longer. Writes results/languages.json.
``--model`` scores a candidate beside each robot's default model, row by row in the same run.
With a candidate, "routed" is what a translator that sends English to the default model and
every other language to the candidate would answer (``rosgpt_local.langid.detect`` picks, from
the language data alone), row by row from the two models' records of the same run; ``--reroute
FILE`` adds it to an earlier results file without running a model.
``--speech`` scores each row's speech-style copy too, right after it, as "es-speech" and so on
(``speech_style.speech_style_in``: lowercase, no punctuation, numbers and units as words).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

OUT = HERE / "results" / "languages.json"
DATA = HERE / "data"
ROBOTS = ("ground_robot", "uav", "robotic_arm")
LANGS = ("en", "es", "fr", "de")


def language_rows(robot: str, lang: str) -> list[dict]:
    """The dev rows of ``robot`` in ``lang``: English is the robot's own dev set (its evaluation
    rows read from the shared data), the others the frozen files of LANGUAGES.md."""
    if lang == "en":
        from devset import load_dev
        from robot_devsets import load_robot_dev

        return list(load_dev() if robot == "ground_robot" else load_robot_dev(robot))
    path = DATA / f"{robot}_dev_{lang}.jsonl"
    if not path.is_file():
        raise SystemExit(f"no dev set {path.name} for {robot} in {lang!r} (LANGUAGES.md lists them)")
    return [json.loads(x) for x in path.read_text(encoding="utf-8").splitlines() if x.strip()]


def _tokens(tr, text: str) -> int | None:
    tok = getattr(tr.backend, "tokenizer", None)
    return len(tok(text, add_special_tokens=False)["input_ids"]) if tok is not None else None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--langs", default=",".join(LANGS), help="comma-separated (default en,es,fr,de)")
    ap.add_argument("--robots", default=",".join(ROBOTS), help="comma-separated (default all three)")
    ap.add_argument("--every", type=int, default=1, help="score every k-th row (default all)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--model", default=None, help="a candidate model, scored beside the default one")
    ap.add_argument("--speech", action="store_true", help="also each row's speech-style copy (LANG-speech)")
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--reroute", type=Path, default=None, help="add 'routed' to this results file and stop")
    a = ap.parse_args(argv)
    if a.reroute:
        res = json.loads(a.reroute.read_text(encoding="utf-8"))
        from metrics import summarise

        for robot, by in res["robots"].items():
            if "candidate" in by:
                texts = {lang: [x["text"] for x in language_rows(robot, lang)[:: res["every"]]] for lang in by["langs"]}
                by["routed"] = route(by, texts, summarise)
        a.reroute.write_text(json.dumps(res, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        _print(res)
        return 0
    langs, robots = a.langs.split(","), a.robots.split(",")
    bad = sorted(set(robots) - set(ROBOTS))
    if bad or not all(langs) or a.every < 1:
        ap.error(f"unknown robots {bad}" if bad else "--langs needs names, --every a positive number")
    import torch

    torch.set_num_threads(a.threads)
    from metrics import summarise
    from run_benchmarks import Executability, machine, run_config
    from speech_style import speech_style_in

    from rosgpt_local import Translator

    rows = {r: {lang: language_rows(r, lang)[:: a.every] for lang in langs} for r in robots}
    if a.speech:  # each row's speech-style copy right after it: made by code, never stored
        langs = [x for lang in langs for x in (lang, f"{lang}-speech")]
        for by in rows.values():
            for lang in list(by):
                by[f"{lang}-speech"] = [dict(x, text=speech_style_in(x["text"], lang)) for x in by[lang]]
    res: dict = {"machine": machine(), "every": a.every, "langs": langs, "speech": a.speech, "robots": {}}
    t0 = time.perf_counter()
    for r in robots:
        trs = {"default": Translator(r, threads=a.threads)}
        if a.model:
            trs["candidate"] = Translator(r, a.model, threads=a.threads)
        for tr in trs.values():
            tr.translate("stop")  # the prompt prefix cache, off the clock
        recs: dict[str, dict[str, list[dict]]] = {k: {lang: [] for lang in langs} for k in trs}
        for i in range(max(len(v) for v in rows[r].values())):
            for lang in langs:
                if i < len(rows[r][lang]):
                    row = rows[r][lang][i]
                    for k, tr in trs.items():  # each model's world reads the languages it was trained on
                        execute = Executability(tr.ontology.world, tr.ontology)
                        rec = run_config(tr, "constrained", row, tr.ontology.world, execute)
                        rec.update(tags=row.get("tags", []), text_tokens=_tokens(tr, row["text"]))
                        recs[k][lang].append(rec)
        res["robots"][r] = {
            "model": trs["default"].backend.spec.name,
            "engine": getattr(trs["default"].backend, "engine", "loop"),
            "langs": {lang: _summary(v, summarise) for lang, v in recs["default"].items()},
        }
        read_by = {lang: sum("model" in x for x in v) for lang, v in recs["default"].items()}
        if any(read_by.values()):  # rows its language_model translated (Translator.reader)
            res["robots"][r]["read_by"] = read_by
        if a.model:
            res["robots"][r]["candidate"] = {
                "model": a.model,
                "langs": {lang: _summary(v, summarise) for lang, v in recs["candidate"].items()},
            }
            texts = {lang: [x["text"] for x in v] for lang, v in rows[r].items()}
            res["robots"][r]["routed"] = route(res["robots"][r], texts, summarise)
    res["seconds"] = round(time.perf_counter() - t0, 1)
    a.out.write_text(json.dumps(res, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    _print(res)
    return 0


def route(by: dict, texts: dict[str, list[str]], summarise) -> dict:
    """Row by row, the default model's record where ``langid.detect`` finds English and the
    candidate's otherwise; with how many rows of each set were detected as which language."""
    from rosgpt_local.langid import detect

    out = {}
    for lang, v in by["langs"].items():
        recs, found = [], {}
        pairs = zip(texts[lang], v["records"], by["candidate"]["langs"][lang]["records"], strict=True)
        for text, d, c in pairs:
            said = detect(text)
            found[said] = found.get(said, 0) + 1
            recs.append(d if said == "en" else c)
        out[lang] = {"summary": summarise(recs), "detected": dict(sorted(found.items()))}
    return {"rule": "langid.detect: English to the default model, the others to the candidate", "langs": out}


def _print(res: dict) -> None:
    for r, by in res["robots"].items():
        for who, lang, v in [("", k, x) for k, x in by["langs"].items()] + [
            ("candidate ", k, x) for k, x in by.get("candidate", {}).get("langs", {}).items()
        ] + [("routed ", k, x) for k, x in by.get("routed", {}).get("langs", {}).items()]:
            s = v["summary"]
            print(
                f"{who}{r:12s} {lang}  exact {s['exact_accuracy']:.3f} of {s['n']:3d}  valid {s['schema_valid_rate']:.3f}  "
                f"invented {s['invented_action_rate']:.3f}  p50 {s['latency_ms_p50']:.0f} ms  "
                + (f"text tokens {v['text_tokens_mean']}" if "text_tokens_mean" in v else f"detected {v['detected']}")
            )


def _summary(recs: list[dict], summarise) -> dict:
    toks = [x["text_tokens"] for x in recs if x.get("text_tokens") is not None]
    tags: dict[str, list[int]] = {}
    for x in recs:
        for t in x["tags"]:
            n = tags.setdefault(t, [0, 0])
            n[0] += bool(x.get("exact"))
            n[1] += 1
    return {
        "summary": summarise(recs),
        "text_tokens_mean": round(statistics.mean(toks), 1) if toks else None,
        "by_tag": dict(sorted(tags.items())),
        "records": recs,
    }


if __name__ == "__main__":
    raise SystemExit(main())
