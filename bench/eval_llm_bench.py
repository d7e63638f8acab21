#!/usr/bin/env python3
"""Issue 11 benchmark: `humanav eval --llm` against a model that takes LATENCY seconds per reply.

A model is simulated by the test server of tests/llm/run_llm_tests.py on 127.0.0.1 (never the
network), answering every request after LATENCY seconds with a good reply written for tests
(tests/data/replies/fixture-good, tests/llm/replies/good-positional.md). The suite is the paper's
ID0-ID2 (tests/data/paper-suite.tsv without ID3) times MODELS models. Paired, interleaved runs:
each round runs --jobs 1, 2 and 4 (so a change in the machine's load hits all three), then the
same rows from --replay of the transcript and from --responses of the saved replies (no network,
no latency: what the repair loop costs next to a plain assessment). Prints medians.

Usage: bench/eval_llm_bench.py HUMANAV [--runs N] [--models N] [--latency SECONDS]
"""
import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "llm"))
import run_llm_tests as t  # noqa: E402  (the server, the routing, the fixtures)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("humanav")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--models", type=int, default=2)
    parser.add_argument("--latency", type=float, default=0.5)
    a = parser.parse_args()
    t.HUMANAV = str(pathlib.Path(a.humanav).resolve())
    suite_text = "".join(line + "\n" for line in (ROOT / "tests/data/paper-suite.tsv").read_text().splitlines()
                         if line.startswith(("ID0", "ID1", "ID2")))
    t.EVAL_IDS = {line.split("\t")[0]: line.split("\t")[1] for line in suite_text.splitlines()}
    models = [f"model-{i}" for i in range(a.models)]
    good = "../../data/replies/fixture-good/"
    routes = {(m, i): [("slow", a.latency, good + f"{i}.md")] for m in models for i in t.EVAL_IDS}
    rows = len(routes)
    times = {key: [] for key in ("jobs 1", "jobs 2", "jobs 4", "replay", "responses")}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        suite = tmp / "suite.tsv"
        suite.write_text(suite_text)
        model_flags = [f for m in models for f in ("--model", m)]

        def timed(key, args):
            start = time.monotonic()
            result = subprocess.run([t.HUMANAV, "eval", str(suite), *args, "--format", "csv"], capture_output=True,
                                    text=True, env=t.environment())
            times[key].append(time.monotonic() - start)
            assert result.returncode == 0 and result.stdout.count(",assessed,1,1,correct,") == rows, result.stderr
            return result.stdout

        with t.Server(t.RoutedScript(routes)) as server:
            for _ in range(a.runs):
                for jobs in (1, 2, 4):
                    extra = ["--transcript", str(tmp / "t.jsonl"), "--save-responses", str(tmp / "saved")]
                    timed(f"jobs {jobs}", ["--llm", server.url, *model_flags, "--jobs", str(jobs), *extra])
                timed("replay", ["--replay", str(tmp / "t.jsonl"), "--jobs", "2"])
                timed("responses", ["--responses", str(tmp / "saved"), "--to", "dlv", "--jobs", "2"])
    print(f"{rows} rows ({a.models} models x {len(t.EVAL_IDS)} instructions), latency {a.latency} s per reply, "
          f"{a.runs} interleaved rounds")
    print("| eval | median wall | rows/s |")
    print("|---|---|---|")
    for key, samples in times.items():
        median = statistics.median(samples)
        print(f"| {key} | {median:.2f} s | {rows / median:.1f} |")


if __name__ == "__main__":
    main()
