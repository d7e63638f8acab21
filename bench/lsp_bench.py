#!/usr/bin/env python3
"""Issue 18: `humanav lsp` in a warm server. A 100-line LLM reply (prose, a fenced block of 96 lines
of constraints over the knowledge base, one error) is opened; then each round changes one line and
times, on the client's clock, the change until the server's first publishDiagnostics for that
version (the static checks) and, with solverChecks, until the second (the solver-backed checks).
Memory: the server's VmRSS after the warm-up and after 1000 further edits. The named peer is
`humanav check --kb builtin` on the same reply as a whole process (what an editor that runs the CLI
on every change would pay).

usage: bench/lsp_bench.py [HUMANAV] [--rounds N]"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "lsp"))
from lsp_client import Server  # noqa: E402


def reply(variant):
    lines = ["Here are the constraints for the instruction.", "", "```asp"]
    pairs = [(a, b) for a in range(1, 12) for b in range(1, 12) if a != b][:96]
    for a, b in pairs:
        lines.append(":- cross_left(%d), cross_right(%d).  %% not left at %d and right at %d" % (a, b, a, b))
    lines[3 + variant % 96] = ":- cross_left(X), Y is X + %d, cross_right(Y)." % (1 + variant % 3)  # the one error
    lines.append("```")
    return "\n".join(lines) + "\n"


def rss_kib(pid):
    for line in open("/proc/%d/status" % pid):
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("humanav", nargs="?", default=os.path.join(os.path.dirname(__file__), "..", "build", "humanav"))
    parser.add_argument("--rounds", type=int, default=50)
    args = parser.parse_args()
    assert reply(0).count("\n") == 100
    results = {}
    for solver in (False, True):
        s = Server(args.humanav)
        s.initialize({"kb": "builtin", "solverChecks": solver})
        uri = "file:///bench/reply.md"
        s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 0, "text": reply(0)}})
        s.diagnostics(uri, 0, timeout=60)
        first, second = [], []
        for version in range(1, args.rounds + 1):
            started = time.perf_counter()
            s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                                 "contentChanges": [{"text": reply(version)}]})
            diags = s.diagnostics(uri, version, timeout=60)
            first.append(time.perf_counter() - started)
            codes = [d["code"] for d in diags]
            assert "prolog-syntax" in codes, codes
            if solver:
                # With no error, the solver-backed checks run: change to a version without one.
                pass
        if solver:
            clean = reply(0).replace(" is X", " = X")
            for version in range(args.rounds + 1, 2 * args.rounds + 1):
                text = clean.replace("rule 1\n", "rule %d\n" % version)
                started = time.perf_counter()
                s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                                     "contentChanges": [{"text": text}]})
                s.diagnostics(uri, version, timeout=60)
                middle = time.perf_counter() - started
                s.diagnostics(uri, version, timeout=60)
                second.append((middle, time.perf_counter() - started))
        warm = rss_kib(s.proc.pid)
        version = 10 ** 6
        for i in range(1000):
            version += 1
            s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                                 "contentChanges": [{"text": reply(i)}]})
        s.request("textDocument/documentSymbol", {"textDocument": {"uri": uri}}, timeout=120)
        s.diagnostics(uri, version, timeout=120)
        after = rss_kib(s.proc.pid)
        s.request("shutdown")
        s.notify("exit")
        s.close()
        results[solver] = (first, second, warm, after)

    with tempfile.NamedTemporaryFile("w", suffix=".md", delete=False) as f:
        f.write(reply(1))
    peer = []
    for _ in range(max(5, args.rounds // 5)):
        started = time.perf_counter()
        subprocess.run([args.humanav, "check", "--kb", "builtin", f.name], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        peer.append(time.perf_counter() - started)
    os.unlink(f.name)

    ms = lambda values: statistics.median(values) * 1000
    first, _, warm, after = results[False]
    print("machine: %d cores, %s" % (os.cpu_count(), time.strftime("%Y-%m-%d", time.gmtime())))
    print("static checks: change -> diagnostics, median %.1f ms, max %.1f ms (%d changes)" % (ms(first), max(first) * 1000, len(first)))
    print("peer: humanav check --kb builtin on the reply, whole process, median %.1f ms; ratio lsp/check %.3f"
          % (ms(peer), ms(first) / ms(peer)))
    print("memory (static): %.1f MiB warm, %.1f MiB after 1000 edits" % (warm / 1024, after / 1024))
    _, second, warm, after = results[True]
    print("solver-backed checks (a reply without errors): static diagnostics median %.1f ms, solver-backed median %.1f ms"
          % (ms([a for a, _ in second]), ms([b for _, b in second])))
    print("memory (solver): %.1f MiB warm, %.1f MiB after 1000 edits" % (warm / 1024, after / 1024))


if __name__ == "__main__":
    main()
