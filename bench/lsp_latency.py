#!/usr/bin/env python3
"""Issue 18, item "solver-backed diagnostics never hold the static ones back": in a warm
`humanav lsp` with the solver-backed checks on, times on the client's clock, for the 100-line reply
of bench/lsp_bench.py without its error (so that the solver-backed checks run):

  edit: a change -> the static publication of that version, and -> the solver-backed one;
  cancel: a change while the previous version's solver-backed run is under way (sent 50 ms after
    that version's static publication) -> the new version's static publication, and whether any
    publication of the old version came after it (a stale result shown: must be 0).

The named peer is `humanav check --kb builtin` on the same reply as a whole process.

usage: bench/lsp_latency.py [HUMANAV] [--rounds N]"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "lsp"))
sys.path.insert(0, HERE)
from lsp_client import Server  # noqa: E402
from lsp_bench import reply  # noqa: E402


def clean(round_number):
    # The reply without its Prolog error, one comment changed per round (a real edit each time).
    return reply(0).replace(" is X", " = X").replace("not left at 1 ", "not left at %d " % round_number, 1)


def publications(s, uri, version):
    return [m for m in s.notifications
            if m.get("method") == "textDocument/publishDiagnostics" and m["params"]["uri"] == uri
            and m["params"].get("version") == version]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("humanav", nargs="?", default=os.path.join(HERE, "..", "build", "humanav"))
    parser.add_argument("--rounds", type=int, default=10)
    args = parser.parse_args()
    s = Server(args.humanav)
    s.initialize({"kb": "builtin", "solverChecks": True})
    uri = "file:///bench/reply.md"
    s.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": 0, "text": clean(0)}})
    s.diagnostics(uri, 0, timeout=60)
    s.diagnostics(uri, 0, timeout=60)
    static, solved = [], []
    version = 0
    for _ in range(args.rounds):
        version += 1
        started = time.perf_counter()
        s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                             "contentChanges": [{"text": clean(version)}]})
        s.diagnostics(uri, version, timeout=60)
        static.append(time.perf_counter() - started)
        s.diagnostics(uri, version, timeout=60)
        solved.append(time.perf_counter() - started)
    cancel_static, stale = [], 0
    for _ in range(args.rounds):
        version += 1
        s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                             "contentChanges": [{"text": clean(version)}]})
        s.diagnostics(uri, version, timeout=60)
        time.sleep(0.05)  # the solver-backed run of `version` is under way
        old = version
        version += 1
        started = time.perf_counter()
        s.notify("textDocument/didChange", {"textDocument": {"uri": uri, "version": version},
                                             "contentChanges": [{"text": clean(version)}]})
        s.diagnostics(uri, version, timeout=60)
        cancel_static.append(time.perf_counter() - started)
        s.diagnostics(uri, version, timeout=60)   # the new version's solver-backed publication
        stale += len(publications(s, uri, old))   # anything of the old version after the new one's
        s.notifications.clear()
    s.request("shutdown")
    s.notify("exit")
    s.close()

    with tempfile.NamedTemporaryFile("w", suffix=".md", delete=False) as f:
        f.write(clean(1))
    peer = []
    for _ in range(max(5, args.rounds // 2)):
        started = time.perf_counter()
        subprocess.run([args.humanav, "check", "--kb", "builtin", f.name], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        peer.append(time.perf_counter() - started)
    os.unlink(f.name)
    ms = lambda values: statistics.median(values) * 1000  # noqa: E731
    print("machine: %d cores, %s; %d rounds each" % (os.cpu_count(), time.strftime("%Y-%m-%d", time.gmtime()), args.rounds))
    print("edit: change -> static diagnostics median %.1f ms (max %.1f); -> solver-backed median %.1f ms"
          % (ms(static), max(static) * 1000, ms(solved)))
    print("cancel: change during a solver-backed run -> static diagnostics median %.1f ms (max %.1f); "
          "stale publications after the newer version's: %d" % (ms(cancel_static), max(cancel_static) * 1000, stale))
    print("peer: humanav check --kb builtin, whole process, median %.1f ms; static/peer %.3f, solver-backed/peer %.3f"
          % (ms(peer), ms(static) / ms(peer), ms(solved) / ms(peer)))


if __name__ == "__main__":
    main()
