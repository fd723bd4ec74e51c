"""No line of ROSGPT's evaluation data is in the repository (it has no licence: measurement only).

Every tracked text file is compared with every line of every file in the evaluation folder, as
word sequences (case and punctuation folded), so a line is found inside JSON, a table row or a
longer sentence. Lines of fewer than MIN_WORDS words are not searched: "Turn left." or
`"unit": "meter"` are the ontology's own vocabulary and appear in any command list.
In CI (ROSGPT_REQUIRE_EVAL set) a missing evaluation folder is a failure, not a skip.
"""

from __future__ import annotations

import subprocess
from collections import defaultdict

from rosgpt_local.training.data import normalise
from tests.conftest import REPO, need_eval_data

MIN_WORDS = 5


def _words(text: str) -> list[str]:
    return normalise(text).split()   # the generator's own folding of case and punctuation


def _evaluation_lines(folder) -> dict[tuple[str, ...], str]:
    lines: dict[tuple[str, ...], str] = {}
    for f in sorted(p for p in folder.iterdir() if p.is_file()):
        for n, line in enumerate(f.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            w = tuple(_words(line))
            if len(w) >= MIN_WORDS:
                lines.setdefault(w, f"{f.name}:{n}")
    return lines


def find_evaluation_text(texts: dict[str, str], lines: dict[tuple[str, ...], str]) -> list[str]:
    """``file: evaluation-file:line`` for every evaluation line found in one of ``texts``."""
    by_head = defaultdict(list)
    for w in lines:
        by_head[w[:MIN_WORDS]].append(w)
    hits = []
    for name, text in texts.items():
        w = _words(text)
        for i in range(len(w) - MIN_WORDS + 1):
            for cand in by_head.get(tuple(w[i:i + MIN_WORDS]), ()):
                if tuple(w[i:i + len(cand)]) == cand:
                    hits.append(f"{name}: {lines[cand]}")
    return sorted(set(hits))


def _tracked_texts() -> dict[str, str]:
    names = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True).stdout
    out = {}
    for name in filter(None, names.decode().split("\0")):
        path = REPO / name
        if not path.is_file():
            continue   # deleted in the work tree, not yet committed
        data = path.read_bytes()
        if b"\0" in data[:8192]:
            continue   # binary: images, the adapter
        try:
            out[name] = data.decode("utf-8")
        except UnicodeDecodeError:
            continue
    return out


def test_no_tracked_file_contains_an_evaluation_line():
    lines = _evaluation_lines(need_eval_data())
    assert len(lines) > 2900          # ~3000 commands of three robots, GPT outputs, the prompt
    texts = _tracked_texts()
    assert "benchmarks/REPORT.md" in texts and "benchmarks/results/bench_full.json" in texts
    hits = find_evaluation_text(texts, lines)
    assert not hits, "evaluation text in tracked files (line numbers, not text, belong here):\n" + "\n".join(hits)


def test_the_scan_finds_a_line_inside_other_text(tmp_path):
    lines = _evaluation_lines(need_eval_data())
    some = next(w for w in lines if len(w) >= 8)
    inside = '{"id": "x", "text": "' + " ".join(some).upper().replace(" ", ",  ") + '!", "ok": true}'
    assert find_evaluation_text({"a.json": inside, "b.md": "move forward please"}, lines) == [f"a.json: {lines[some]}"]
