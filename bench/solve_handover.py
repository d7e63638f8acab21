#!/usr/bin/env python3
"""Solving in the caller's thread against clingo's asynchronous mode, on a loaded machine
(docs/PERFORMANCE.md, "The solver's time limit without a hand-over"). Measures, never asserts.

`check --kb` runs about 90 short solves, each with a time limit. Before, a time limit meant clingo's
asynchronous solve (the search in a thread of clingo's, every model and the result handed over);
now the search runs in the calling thread and one watchdog thread per process interrupts it at the
deadline. The difference shows when the CPUs are busy: this script starts --busy spinning
processes (default: one per core plus one), then runs the two binaries paired and interleaved
(bench/planner_bench.py's helpers), and `clingo 0` on the same paper program as the peer.

Usage: bench/solve_handover.py --before OLD_HUMANAV [--humanav build/humanav] [--runs 15] [--busy N]
Prints Markdown on standard output.
"""
import argparse
import multiprocessing
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from planner_bench import CLINGO, PAPER, ROOT, interleaved, load  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--humanav", default=os.path.join(ROOT, "build", "humanav"))
    parser.add_argument("--before", required=True, help="a humanav binary built before the change")
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--busy", type=int, default=multiprocessing.cpu_count() + 1)
    args = parser.parse_args()
    id1 = os.path.join(PAPER, "ID1.dl")
    program = os.path.join("/tmp", "humanav-handover-id1.lp")
    with open(program, "w") as out:
        subprocess.run([args.humanav, "plan", "--constraints", id1, "--horizon", "3", "--emit-program"],
                       stdout=out, check=True)
    cases = {
        "check --kb builtin ID1": ["check", "--kb", "builtin", id1],
        "verify ID1 (every route)": ["verify", "--constraints", id1, "--expect", "left,straight,right"],
        "gate ID1 --horizon 3": ["gate", "--constraints", id1, "--expect", "left,straight,right", "--horizon", "3"],
    }
    spinners = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.busy)]
    try:
        print(f"{args.busy} spinning processes on {multiprocessing.cpu_count()} cores; {args.runs} paired runs\n")
        print("| command | before (ms) | after (ms) | after / before | clingo 0 (ms) |")
        print("|---|---|---|---|---|")
        for name, argv in cases.items():
            medians, ratios, loadavg = interleaved(
                {"before": [args.before] + argv, "after": [args.humanav] + argv, "clingo": [CLINGO, "0", program]},
                args.runs)
            print(f"| {name} | {1000 * medians['before']:.1f} | {1000 * medians['after']:.1f} | "
                  f"{ratios['after']:.2f} | {1000 * medians['clingo']:.1f} |")
        print(f"\nload average at the end: {load()}")
    finally:
        for p in spinners:
            p.kill()


if __name__ == "__main__":
    main()
